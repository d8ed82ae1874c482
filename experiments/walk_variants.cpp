// The walk under the other readings of the paper and with parts of the controller removed.
//
// Each variant is the parameter file plus a few overrides; each walks `--duration` s from
// standing (in parallel, one Walker per thread). Readings (paper/ambiguities.md): the literal
// output scale of eqs. 8-9 (A7), with and without feedback; the literal order of Table II's time
// constants (A1); eq. 2 driven by u (A3); eq. 7 as printed (A2); the posture controller on the
// ankle roll (A4); the joint limits as reference clip only, stops only, or off (A9); a higher
// friction coefficient (A11).
// Ablations (issue 5): no stretch reflex, no ankle posture controller, no cross-oscillator
// inhibition, no joint limits, no lateral PD.
//
// data/walk-variants.csv               one row per variant: outcome and gait measures
// data/walk-variant-<name>.csv         trunk x, z, pitch, roll every 10 ms
// figures/walk-variants.pdf|png        trunk height and forward position of every variant

#include <fmt/format.h>

#include <atomic>
#include <thread>

#include "gait/criteria.hpp"
#include "harness.hpp"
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
        std::atomic<size_t> next{0};
        auto worker = [&] {
          for (size_t i; (i = next++) < kVariants.size();) {
            Walker w(params[i]);
            WalkOptions o;
            o.duration = duration;
            o.log_every = 0.01;
            results[i] = w.run(o);
          }
        };
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
        for (auto& t : pool) t.join();

        CsvTable table({"variant", "completed", "fell", "t_end", "distance_m", "speed_mps",
                        "flight_fraction", "steps", "stride_period_s", "entrainment_step",
                        "lateral_drift_m", "max_abs_trunk_roll_deg", "walks"});
        std::string plot_z, plot_x;
        for (size_t i = 0; i < kVariants.size(); ++i) {
          const auto& r = results[i];
          const auto& g = r.gait;
          const bool completed = r.outcome == Outcome::kCompleted;
          table.addRow({double(i), double(completed), double(r.outcome == Outcome::kFell), r.t_end,
                        g.distance_m, g.speed_mps, g.flight_fraction, double(g.steps),
                        g.stride_period_s, double(g.entrainment_step), g.lateral_drift_m,
                        g.max_abs_roll_rad * 180 / M_PI,
                        double(calcWalkVerdict(g, completed).walks())});
          e.say(
              fmt::format("{:>26}: {} at {:.2f} s{}, {:.2f} m, {:.3f} m/s, {} steps, flight "
                          "{:.1f} %",
                          kVariants[i].name, outcomeName(r.outcome), r.t_end,
                          r.reason.empty() ? "" : " (" + r.reason + ")", g.distance_m, g.speed_mps,
                          g.steps, 100 * g.flight_fraction));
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
        e.writeTable("walk-variants.csv", table);
        const std::string script = fmt::format(
            "set multiplot layout 2,1\nset key outside right top vertical font ',8'\n"
            "set ylabel 'trunk height [m]'\nset xrange [0:{0}]\nplot {1}\n"
            "set xlabel 'time t [s]'\nset ylabel 'trunk forward position [m]'\n"
            "set key off\nplot {2}\nunset multiplot\n",
            duration, plot_z, plot_x);
        e.render({"walk-variants", script, 10.0, 6.5});
      });
}
