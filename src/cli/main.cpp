// cpgwalk: the command-line entry point. Subcommands:
//   cpgwalk cpg    --duration S --out FILE.csv   the four-oscillator CPG alone (eqs. 1-3, 8-9)
//                  [--summary] [--single]        period, amplitude, lags, Matsuoka's prediction
//   cpgwalk walk   --duration S --out log.csv --summary summary.json   the walking robot
//   cpgwalk info                                 the robot model as JSON
//   cpgwalk params [--out FILE.toml]             the resolved parameters
//   cpgwalk lab    [--out run/lab.html]          the CPG lab: one self-contained HTML page
// Every subcommand takes --params FILE and --set section.key=value.

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "app/cpg_table.hpp"
#include "app/options.hpp"
#include "cli/coursework.hpp"
#include "cpg/network.hpp"
#include "cpg/summary.hpp"
#include "cpgwalk/version.hpp"
#include "files/output.hpp"
#include "gait/measures.hpp"
#include "gait/walk_result.hpp"
#include "lab/lab.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  CLI::App app{"cpgwalk: replication of Feng, Chew, Hong, Zielinska (ICMA 2005)", "cpgwalk"};
  app.set_version_flag("--version", std::string("cpgwalk ") + kVersion);
  app.require_subcommand(1);

  ParamOptions popts;
  auto* cpg = app.add_subcommand("cpg", "run the four-oscillator CPG alone (zero feedback)");
  double duration = kCpgRunDuration, log_every = -1.0;
  std::string out, stepper_name = "rk4";
  addParamOptions(*cpg, popts);
  cpg->add_option("--duration", duration, "simulated time [s]")
      ->check(kFinite & CLI::Range(1e-3, 3600.0))
      ->capture_default_str();
  bool cpg_summary = false, cpg_single = false;
  cpg->add_option("--out", out, "CSV file to write (FILE.params.toml is written beside it)");
  cpg->add_flag("--summary", cpg_summary,
                "print period, amplitude and phase lags of the four NOs beside Matsuoka's "
                "prediction");
  cpg->add_flag("--single", cpg_single,
                "one NO alone (cross weights zero): its Matsuoka region, frequency, simulation");
  cpg->add_option("--log-every", log_every,
                  "time between rows [s] (a multiple of sim.cpg_dt; default: sim.log_every)")
      ->check(kFinite & CLI::Range(1e-5, 10.0));
  cpg->add_option("--stepper", stepper_name, "odeint stepper: rk4 (fixed sim.cpg_dt) or dopri5")
      ->check(CLI::IsMember({"rk4", "dopri5"}))
      ->capture_default_str();

  auto* params = app.add_subcommand("params", "print or write the resolved parameters");
  std::string params_out;
  addParamOptions(*params, popts);
  params->add_option("--out", params_out, "TOML file to write instead of standard output");

  auto* walk = app.add_subcommand("walk", "walk the robot from standing (Sec. IV)");
  double walk_duration = -1.0, walk_log_every = -1.0;
  std::string walk_out, walk_summary, walk_samples;
  bool walk_quiet = false;
  addParamOptions(*walk, popts);
  walk->add_option("--duration", walk_duration, "simulated time [s] (default: sim.duration)")
      ->check(kFinite & CLI::Range(1e-3, 3600.0));
  walk->add_option("--out", walk_out, "log CSV (FILE.params.toml is written beside it)");
  walk->add_option("--summary", walk_summary, "summary JSON (with its own FILE.params.toml)");
  walk->add_option("--samples", walk_samples,
                   "the gait record: every sample's gait quantities as CSV (what the summary and "
                   "the claims measure the gait on)");
  walk->add_option("--log-every", walk_log_every,
                   "time between log rows [s] (a multiple of sim.ts; default: sim.log_every)")
      ->check(kFinite & CLI::Range(1e-4, 10.0));
  walk->add_flag("--quiet", walk_quiet, "no progress lines");

  auto* info = app.add_subcommand("info", "print the robot model as JSON");
  addParamOptions(*info, popts);

  auto* lab = app.add_subcommand(
      "lab", "the CPG lab: one self-contained HTML page running the CPG code in the browser");
  std::string lab_out = "run/lab.html";
  double lab_duration = kCpgRunDuration;
  addParamOptions(*lab, popts);
  bool lab_force = false;
  lab->add_option("--out", lab_out, "HTML file to write; open it in a browser")
      ->capture_default_str();
  lab->add_flag("--force", lab_force,
                "replace --out even when it is not a lab page cpgwalk wrote (without it such a "
                "file is never replaced)");
  lab->add_option("--duration", lab_duration,
                  "the run the page measures its periods on [s] (as cpg --duration)")
      ->check(kFinite & CLI::Range(1e-3, 3600.0))
      ->capture_default_str();

  CourseworkCommands coursework;
  coursework.add(app, popts);

  return parseAndRun(app, argc, argv, [&]() -> int {
    const Provenance prov = makeProvenance(app, argc, argv);
    Params p = resolveParams(popts);
    // --duration and --log-every are sim.duration and sim.log_every: the sidecar records them
    setRunLength(p,
                 *walk  ? walk_duration
                 : *cpg ? duration
                        : -1.0,
                 *walk ? walk_log_every : log_every);
    RunFiles files;
    files.addInput(popts.params_file, "--params");
    if (*cpg) files.addOutput(out, "--out");
    if (*walk)
      files.addOutput(walk_out, "--out")
          .addOutput(walk_summary, "--summary")
          .addOutput(walk_samples, "--samples");
    if (*params) files.addOutput(params_out, "--out", false);
    if (*lab) files.addOutput(lab_out, "--out", false);
    files.check();
    // an existing page is replaced only when it is one this program wrote
    if (*lab && !lab_force) refuseForeignFile(lab_out, "--out", kLabPageStart);
    if (*cpg) {
      if (out.empty() && !cpg_summary && !cpg_single)
        throw ParamError("cpg: --out FILE.csv, --summary or --single is required");
      bool diverged = false;
      if (!out.empty()) {
        const fs::path path(out);
        ensureWritableDir(path.parent_path());
        const Stepper st = stepper_name == "rk4" ? Stepper::kRk4 : Stepper::kDopri5;
        const CpgParams cp = cpg_single ? isolateOscillators(p.cpg) : p.cpg;
        const auto trace = simulateCpg(cp, duration, p.sim.cpg_dt, p.sim.log_every, st);
        writeTable(calcCpgTable(trace, cpg_single), path, p, prov);
        fmt::print("cpg: {} rows, {} s simulated -> {}\n", trace.t.size(),
                   trace.diverged() ? trace.diverged_at : duration, path.string());
        if (trace.diverged()) {
          fmt::print(stderr, "cpg: {}; the log ends there\n",
                     formatCpgDivergence(trace.diverged_at, cp));
          diverged = true;
        }
      }
      if (cpg_single) {
        const auto s = calcSingleNo(p.cpg, duration, p.sim.cpg_dt);
        fmt::print("{}", formatSingleNo(s, p.cpg));
        diverged = diverged || std::isfinite(s.diverged_at);
      } else if (cpg_summary) {
        const auto s = calcCpgSummary(p.cpg, duration, p.sim.cpg_dt);
        fmt::print("{}", formatCpgSummary(s, p.cpg));
        diverged = diverged || std::isfinite(s.diverged_at) || std::isfinite(s.single.diverged_at);
      }
      return diverged ? kExitDiverged : kExitOk;
    } else if (coursework.parsed()) {
      return coursework.run(p, prov);
    } else if (*walk) {
      for (const auto& f : {walk_out, walk_summary, walk_samples})
        if (!f.empty()) ensureWritableDir(fs::path(f).parent_path());
      const double duration = p.sim.duration;
      WalkOptions opts(p);
      if (!walk_quiet)
        opts.progress = [&](double t) {
          if (std::fmod(t + 1e-9, 10.0) < 1e-6 || t < 1.0 + 1e-9)
            fmt::print(stderr, "walk: {:.0f} / {:.0f} s simulated\n", t, duration);
        };
      const WalkResult r = runWalk(p, opts);
      // the outputs' sidecars say how the walk ended (`cpgwalk plot` and `compare` show it)
      Provenance wp = prov;
      wp.outcome = fmt::format("{} at t = {:.3f} s{}", outcomeName(r.outcome), r.t_end,
                               r.reason.empty() ? "" : " (" + r.reason + ")");
      // every output written whole before any is renamed into place
      OutputSet outputs;
      if (!walk_out.empty()) addTable(outputs, r.log, walk_out, p, wp);
      if (!walk_summary.empty()) outputs.addWithSidecar(walk_summary, r.summaryJson(), p, wp);
      if (!walk_samples.empty())
        addTable(outputs, calcGaitSampleTable(r.samples), walk_samples, p, wp);
      outputs.commit();
      // a diverged walk's numbers mean nothing: when and why only (a fall's gait up to the
      // fall is a measure: exercise 6 asks for it)
      if (r.outcome != Outcome::kDiverged)
        fmt::print(
            "walk: {} at t = {:.3f} s{}: distance {:.3f} m, speed {:.3f} m/s, {} steps, "
            "stride {:.3f} s, flight {:.1f} %, {:.1f}x real time\n",
            outcomeName(r.outcome), r.t_end, r.reason.empty() ? "" : " (" + r.reason + ")",
            r.gait.distance_m, r.gait.speed_mps, r.gait.steps, r.gait.stride_period_s,
            100 * r.gait.flight_fraction, r.wall_s > 0 ? r.t_end / r.wall_s : 0.0);
      else
        fmt::print("walk: {} at t = {:.3f} s ({}): no gait measures for a diverged walk\n",
                   outcomeName(r.outcome), r.t_end, r.reason);
    } else if (*lab) {
      const fs::path path(lab_out);
      LabOptions lo;
      lo.duration = lab_duration;
      lo.title = fmt::format("cpgwalk {}; parameters: {}", kVersion,
                             popts.params_file.empty() ? "built in" : popts.params_file);
      for (const auto& s : popts.sets) lo.title += " --set " + s;
      const std::string page = makeLabHtml(p, lo);
      ensureWritableDir(path.parent_path());
      writeTextFile(path, page);
      fmt::print("wrote {}: open it in a browser (file://{})\n", path.string(),
                 fs::absolute(path).string());
    } else if (*info) {
      const RobotModel model(p);
      std::cout << model.calcInfoJson();
    } else if (*params) {
      Provenance file_prov = prov;  // the file is the parameters themselves: no sidecar to rerun
      file_prov.rerun.clear();
      if (params_out.empty()) {
        std::cout << formatParams(p, file_prov.header("stdout"));
      } else {
        const fs::path path(params_out);
        ensureWritableDir(path.parent_path());
        writeTextFile(path, formatParams(p, file_prov.header(path)));
      }
    }
    return 0;
  });
}
