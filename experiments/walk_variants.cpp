// The walk under the other readings of the paper and with parts of the controller removed.
//
// Each variant is a [[variant]] of data/params/variants.toml: the parameter file plus a few
// overrides (its comments group them: the readings of paper/ambiguities.md, the ablations of
// the ablations, the C9 walks with and without the limits, the frictions of A11 and of the
// planted-walk criteria); each walks `--duration` s from standing (in parallel, one Walker per
// thread).
//
// data/walk-variants.csv               one row per variant: name, outcome word, reason, measures
// data/walk-variants.json              the same, read by claims (report/outcomes.hpp)
// data/walk-variant-<name>.csv         trunk x, z, pitch, roll every 10 ms; its sidecar holds the
//                                      variant's parameters, and its rerun line (--trace NAME)
//                                      walks that variant alone from them: the same bytes
// figures/walk-variants.pdf|png        small multiples, one panel per group of variants: the
//                                      trunk's forward position, the parameter file's walk in
//                                      black in every panel, falls and divergences marked with
//                                      their time

#include <fmt/format.h>

#include <algorithm>

#include "gait/gait.hpp"
#include "gait/measures.hpp"
#include "gait/walk_result.hpp"
#include "harness.hpp"
#include "report/outcomes.hpp"
#include "report/variant_runs.hpp"
#include "report/variants.hpp"

using namespace cpgwalk;

namespace {

// the panels of the figure: a title and the variants it shows (names of getVariants())
struct Panel {
  const char* title;
  std::vector<std::string> variants;
};
// (built at run time: a bad data/params/variants.toml is a one-line error, not a crash)
std::vector<Panel> makePanels() {
  return {
      {"readings of the paper (paper/ambiguities.md)",
       {"literal-scale", "literal-scale-no-feedback", "time-constants-swapped", "adaptation-by-u",
        "eq7-as-printed", "posture-on-roll", "single-support-ankle"}},
      {"joint limits (A9, C9)",
       {"limits-reference-only", "limits-stops-only", "no-joint-limits", "paper-limits-off",
        "no-knee-stop"}},
      {"where the paper's limits engage, with and without them (C9)",
       [] {
         std::vector<std::string> v;  // the C9 pairs other than the reference's
         for (const auto& pair : getLimitPairs())
           if (pair.with != "paper-toml") v.insert(v.end(), {pair.with, pair.without});
         return v;
       }()},
      {"ablations (C6, C8, C11)",
       {"no-feedback", "no-ankle-controller", "no-cross-inhibition", "no-lateral-pd"}},
      {"friction (A11, A12)",
       {"friction-0.6", "friction-1.5", "friction-2", "friction-3", "friction-regularised"}},
      {"readings of the planted walk (A13-A16)",
       {"gains-as-printed", "trunk-inertia-box", "standing-straight", "one-output-scale"}},
  };
}
const std::string kReference = "paper-toml";

size_t variantIndex(const std::string& name) {
  return size_t(&getVariant(name) - getVariants().data());
}

}  // namespace

int main(int argc, char** argv) {
  double duration = 30.0;
  int threads = 2;
  std::string trace_only;
  return runExperiment(
      argc, argv, "walk_variants", "the walk under other readings and ablations",
      [&](CLI::App& app) {
        app.add_option("--duration", duration, "walk per variant [s]")
            ->check(kFinite & CLI::Range(0.5, 3600.0))
            ->capture_default_str();
        app.add_option("--trace", trace_only,
                       "only variant NAME's trunk trace, from parameters that are already that "
                       "variant's (its trace's sidecar: the trace's rerun line)");
        app.add_option("--threads", threads, "parallel walks")
            ->check(CLI::Range(1, 64))
            ->capture_default_str();
      },
      [&](Experiment& e) {
        if (e.quick) duration = 1.0;
        // the trunk every kTraceEvery samples; its sidecar says that interval and the run's
        // length, and its rerun line makes it again from that sidecar alone (--trace)
        constexpr size_t kTraceEvery = 20;
        const auto writeTrace = [&](const std::string& name, const Params& vp,
                                    const WalkResult& r) {
          CsvTable trace({"t", "trunk_x", "trunk_z", "trunk_pitch", "trunk_roll"});
          for (size_t k = 0; k < r.samples.size(); k += kTraceEvery) {
            const auto& s = r.samples[k];
            trace.addRow({s.t, s.x, s.z, s.pitch, s.roll});
          }
          const std::string file = "walk-variant-" + name + ".csv";
          Params variant = vp;
          variant.sim.duration = duration;
          variant.sim.log_every = double(kTraceEvery) * variant.sim.ts;
          // --trace NAME last, whether given or not: a rerun's sidecar has its first run's line
          Provenance own = e.provenance;
          if (const auto it = std::find(own.rerun.begin(), own.rerun.end(), "--trace");
              it != own.rerun.end() && it + 1 != own.rerun.end())
            own.rerun.erase(it, it + 2);
          own.rerun.insert(own.rerun.end(), {"--trace", name});
          writeTable(trace, e.dataPath(file), variant, own, findColumnUnit);
          e.say(fmt::format("wrote {} ({} rows)", e.dataPath(file).string(), trace.rows()));
          return file;
        };
        if (!trace_only.empty()) {
          getVariant(trace_only);  // a variant of variants.toml (else a one-line error)
          const std::vector<WalkResult> one = runVariantWalks({e.params}, duration, 0.01, 1);
          writeTrace(trace_only, e.params, one.front());
          return;
        }
        const auto& variants = getVariants();
        const std::vector<Panel> panels = makePanels();
        const std::vector<Params> params = calcVariantParams(e.params, variants);
        const std::vector<WalkResult> results = runVariantWalks(params, duration, 0.01, threads);

        std::vector<WalkOutcome> outcomes;
        std::vector<std::string> files;
        for (size_t i = 0; i < variants.size(); ++i) {
          const auto& r = results[i];
          const auto& g = r.gait;
          const auto& v = variants[i];
          const WalkOutcome o = calcVariantOutcome(v, e.params, params[i], r);
          const double max_hip = o.getMeasure("max_abs_hip_pitch_deg"),
                       max_knee = o.getMeasure("max_knee_deg"),
                       at_limits = o.getMeasure("t_at_paper_limits_s");
          outcomes.push_back(o);
          if (r.outcome == Outcome::kDiverged)  // its numbers mean nothing: when and why only
            e.say(fmt::format("{:>30}: {}", v.name, calcOutcomeText(o)));
          else
            e.say(
                fmt::format("{:>30}: {}, {:.2f} m, {:.3f} m/s, {} steps, max |hip| {:.1f} deg, "
                            "max knee {:.1f} deg, {:.2f} s at the limits",
                            v.name, calcOutcomeText(o), g.distance_m, g.speed_mps, g.steps, max_hip,
                            max_knee, at_limits));
          files.push_back(writeTrace(variants[i].name, params[i], r));
        }
        // the sidecars record the run's length (--duration), not the walk's default
        Params run = e.params;
        run.sim.duration = duration;
        const std::string csv = writeOutcomesCsv(outcomes);
        writeWithSidecar(e.dataPath("walk-variants.csv"), csv, run, e.provenance,
                         calcHeaderUnits(csv, findColumnUnitOrDimensionless));
        writeWithSidecar(e.dataPath("walk-variants.json"), writeOutcomesJson(outcomes), run,
                         e.provenance);
        e.say("wrote " + e.dataPath("walk-variants.csv").string() + " and .json (" +
              std::to_string(outcomes.size()) + " variants)");
        // one panel per group; a fall or divergence is a cross at its time and position. Time
        // on a log scale from kLogFrom: most falls come within the first two seconds, the walks
        // go on to the end; the legend below each panel, off the data
        constexpr double kLogFrom = 0.1;  // [s]
        std::string script = fmt::format(
            "set multiplot layout {},2 title 'the walk under other readings and ablations "
            "({} s from standing; time on a log scale, so that the falls of the first seconds "
            "spread out; x: fell, +: diverged)'\nset key below maxcols 2 font ',8' "
            "noenhanced\nset logscale x\nset xrange [{}:{}]\nset xtics ('0.1' 0.1, '0.2' 0.2, "
            "'0.5' 0.5, '1' 1, '2' 2, '5' 5, '10' 10, '20' 20, '30' 30, '60' 60)\n"
            // (the label's second, empty line keeps the key below clear of it)
            "set xlabel \"time t [s] (log scale)\\n\"\nset ylabel 'trunk forward position x [m]'\n",
            (panels.size() + 1) / 2, duration, kLogFrom, duration);
        int label = 1;
        for (const auto& panel : panels) {
          std::string marks, plots = fmt::format(
                                 "{} using \"t\":\"trunk_x\" with lines ls 7 lw 2 title "
                                 "{}",
                                 gpQuote(e.dataPath(files[variantIndex(kReference)])),
                                 gpQuote(variants[variantIndex(kReference)].label));
          int style = 1;
          for (const auto& name : panel.variants) {
            const size_t i = variantIndex(name);
            const auto& r = results[i];
            std::string title = variants[i].label;
            if (r.outcome != Outcome::kCompleted) {
              const bool fell = r.outcome == Outcome::kFell;
              title += fmt::format(": {} at {:.2f} s", fell ? "fell" : "diverged", r.t_end);
              // the time is in the key; the cross marks where the walk ended
              // (an end before the axis's start at its start)
              marks += fmt::format("set label {} '' at {},{} point pt {} ps 1.8 lc rgb '#000000'\n",
                                   label++, std::max(r.t_end, kLogFrom),
                                   r.samples.empty() ? 0.0 : r.samples.back().x, fell ? 2 : 1);
            }
            plots += fmt::format(", {} using \"t\":\"trunk_x\" with lines ls {} title {}",
                                 gpQuote(e.dataPath(files[i])), style++, gpQuote(title));
          }
          script += fmt::format("set title {}\n{}plot {}\nunset label\n", gpQuote(panel.title),
                                marks, plots);
        }
        script += "unset multiplot\n";
        e.render({"walk-variants", script, 12.0, 5.2 * double((panels.size() + 1) / 2)});
      });
}
