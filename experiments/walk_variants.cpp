// The walk under the other readings of the paper and with parts of the controller removed.
//
// Each variant is the parameter file plus a few overrides; each walks `--duration` s from
// standing (in parallel, one Walker per thread). Readings (paper/ambiguities.md): the literal
// output scale of eqs. 8-9 (A7), with and without feedback; the literal order of Table II's time
// constants (A1); eq. 2 driven by u (A3); eq. 7 as printed (A2); the posture controller on the
// ankle roll (A4); the joint limits as reference clip only, stops only, or off (A9); a higher
// friction coefficient (A11).
// Ablations (issue 5): no stretch reflex, no ankle posture controller, no cross-oscillator
// inhibition, no joint limits, no lateral PD; the paper's 30/50 deg limits and cpgwalk's knee
// hyperextension stop each removed alone, and walks in which the limits engage (output scale 1
// or 0.5, u0 = 12) with and without them (C9).
//
// data/walk-variants.csv               one row per variant: name, outcome word, reason, measures
// data/walk-variants.json              the same, read by claims (report/outcomes.hpp)
// data/walk-variant-<name>.csv         trunk x, z, pitch, roll every 10 ms
// figures/walk-variants.pdf|png        trunk height and forward position of every variant

#include <fmt/format.h>


#include "gait/cadence.hpp"
#include "gait/gait.hpp"
#include "app/parallel.hpp"
#include "harness.hpp"
#include "io/walk_log.hpp"
#include "report/limit_use.hpp"
#include "report/log_access.hpp"
#include "report/outcomes.hpp"
#include "sim/walker.hpp"
#include "variants.hpp"

using namespace cpgwalk;

int main(int argc, char** argv) {
  double duration = 30.0;
  int threads = 2;
  return runExperiment(
      argc, argv, "walk_variants", "the walk under other readings and ablations",
      [&](CLI::App& app) {
        app.add_option("--duration", duration, "walk per variant [s]")
            ->check(kFinite & CLI::Range(0.5, 3600.0))
            ->capture_default_str();
        app.add_option("--threads", threads, "parallel walks")
            ->check(CLI::Range(1, 64))
            ->capture_default_str();
      },
      [&](Experiment& e) {
        if (e.quick) duration = 1.0;
        std::vector<Params> params;
        for (const auto& v : kVariants) {
          Params p = e.params;
          applyOverrides(p, v.sets);
          params.push_back(p);
        }
        std::vector<WalkResult> results(kVariants.size());
        runParallel(kVariants.size(), threads, [&](size_t i) {
          Walker w(params[i]);
          WalkOptions o(params[i]);
          o.duration = duration;
          o.log_every = 0.01;
          results[i] = w.run(o);
        });

        std::vector<WalkOutcome> outcomes;
        std::string plot_z, plot_x;
        for (size_t i = 0; i < kVariants.size(); ++i) {
          const auto& r = results[i];
          const auto& g = r.gait;
          const auto& v = kVariants[i];
          WalkOutcome o{v.name,   v.label, v.sets, v.about, outcomeName(r.outcome),
                        r.reason, r.t_end, false,  {}};
          o.walks = calcWalkVerdict(g, r.outcome == Outcome::kCompleted).walks();
          // the limits measured against the parameter file's (the paper's 30/50 deg)
          const DataTable log = DataTable::parse(r.log.str(), v.name);
          const LimitUse lu = calcLimitUse(log, e.params.limits, params[i].torque.output_scale);
          o.measures = {{"distance_m", g.distance_m},
                        {"speed_mps", g.speed_mps},
                        {"flight_fraction", g.flight_fraction},
                        {"steps", double(g.steps)},
                        {"stride_period_s", g.stride_period_s},
                        {"hip_period_s", calcRhythmPeriod(getLogColumn(log, walklog::time()),
                                                          getLogColumn(log, walklog::thetaHat(kLeftHip)))},
                        {"entrainment_step", g.entrainment_step > 0 ? g.entrainment_step : NAN},
                        {"lateral_drift_m", g.lateral_drift_m},
                        {"max_abs_trunk_roll_deg", g.max_abs_roll_rad * 180 / M_PI},
                        {"max_abs_hip_pitch_deg", lu.max_abs_hip_deg},
                        {"max_knee_deg", lu.max_knee_deg},
                        {"min_knee_deg", lu.min_knee_deg},
                        {"t_at_paper_limits_s", lu.t_at_limit_s},
                        {"t_past_knee_stop_s", lu.t_knee_stop_s}};
          outcomes.push_back(o);
          e.say(
              fmt::format("{:>30}: {}, {:.2f} m, {:.3f} m/s, {} steps, max |hip| {:.1f} deg, "
                          "max knee {:.1f} deg, {:.2f} s at the limits",
                          v.name, calcOutcomeText(o), g.distance_m, g.speed_mps, g.steps,
                          lu.max_abs_hip_deg, lu.max_knee_deg, lu.t_at_limit_s));
          CsvTable trace({"t", "trunk_x", "trunk_z", "trunk_pitch", "trunk_roll"});
          for (size_t k = 0; k < r.samples.size(); k += 20) {
            const auto& s = r.samples[k];
            trace.addRow({s.t, s.x, s.z, s.pitch, s.roll});
          }
          const std::string file = "walk-variant-" + kVariants[i].name + ".csv";
          e.writeTable(file, trace, params[i]);
          const std::string sep = i ? ", " : "";
          const std::string style = fmt::format("ls {} dt {}", 1 + i % 8, 1 + int(i / 8));
          plot_z += fmt::format("{}{} using \"t\":\"trunk_z\" with lines {} title {}", sep,
                                gpQuote(e.dataPath(file)), style, gpQuote(kVariants[i].label));
          plot_x += fmt::format("{}{} using \"t\":\"trunk_x\" with lines {} notitle", sep,
                                gpQuote(e.dataPath(file)), style);
        }
        writeSidecar(e.dataPath("walk-variants.csv"), e.params, e.provenance);
        writeTextFile(e.dataPath("walk-variants.csv"), writeOutcomesCsv(outcomes));
        writeTextFile(e.dataPath("walk-variants.json"), writeOutcomesJson(outcomes));
        e.say("wrote " + e.dataPath("walk-variants.csv").string() + " and .json (" +
              std::to_string(outcomes.size()) + " variants)");
        const std::string script = fmt::format(
            "set multiplot layout 2,1\nset key outside right top vertical font ',8'\n"
            "set ylabel 'trunk height [m]'\nset xrange [0:{0}]\nplot {1}\n"
            "set xlabel 'time t [s]'\nset ylabel 'trunk forward position [m]'\n"
            "set key off\nplot {2}\nunset multiplot\n",
            duration, plot_z, plot_x);
        e.render({"walk-variants", script, 10.0, 6.5});
      });
}
