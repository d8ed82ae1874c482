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
// figures/walk-variants.pdf|png        small multiples, one panel per group of variants: the
//                                      trunk's forward position, the parameter file's walk in
//                                      black in every panel, falls and divergences marked with
//                                      their time

#include <fmt/format.h>

#include <atomic>
#include <thread>

#include "gait/gait.hpp"
#include "harness.hpp"
#include "sim/walker.hpp"
#include "variants.hpp"

using namespace cpgwalk;

namespace {

// the panels of the figure: a title and the variants it shows (names of kVariants)
struct Panel {
  const char* title;
  std::vector<std::string> variants;
};
const std::vector<Panel> kPanels = {
    {"readings of the paper (paper/ambiguities.md)",
     {"literal-scale", "literal-scale-no-feedback", "time-constants-swapped", "adaptation-by-u",
      "eq7-as-printed", "posture-on-roll"}},
    {"joint limits (A9, C9)", {"limits-reference-only", "limits-stops-only", "no-joint-limits"}},
    {"ablations (C6, C8, C11)",
     {"no-feedback", "no-ankle-controller", "no-cross-inhibition", "no-lateral-pd"}},
    {"friction (A11)", {"friction-1.5", "friction-3"}},
};
const std::string kReference = "paper-toml";

size_t variantIndex(const std::string& name) {
  for (size_t i = 0; i < kVariants.size(); ++i)
    if (kVariants[i].name == name) return i;
  throw std::logic_error("walk_variants: no variant " + name);
}

}  // namespace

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
        std::vector<std::string> files;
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
          files.push_back(file);
        }
        e.writeTable("walk-variants.csv", table);
        // one panel per group; a fall or divergence is a cross at its time and position
        std::string script = fmt::format(
            "set multiplot layout 2,2 title 'the walk under other readings and ablations "
            "({} s from standing; x: fell, +: diverged)'\nset key top left font ',8' "
            "noenhanced\nset xrange [0:{}]\nset xlabel 'time t [s]'\nset ylabel 'trunk "
            "forward position x [m]'\n",
            duration, duration);
        int label = 1;
        for (const auto& panel : kPanels) {
          std::string marks, plots = fmt::format(
                                 "{} using \"t\":\"trunk_x\" with lines ls 7 lw 2 title "
                                 "{}",
                                 gpQuote(e.dataPath(files[variantIndex(kReference)])),
                                 gpQuote(kVariants[variantIndex(kReference)].label));
          int style = 1;
          for (const auto& name : panel.variants) {
            const size_t i = variantIndex(name);
            const auto& r = results[i];
            std::string title = kVariants[i].label;
            if (r.outcome != Outcome::kCompleted) {
              const bool fell = r.outcome == Outcome::kFell;
              title += fmt::format(": {} at {:.2f} s", fell ? "fell" : "diverged", r.t_end);
              // the time is in the key; the cross marks where the walk ended
              marks += fmt::format("set label {} '' at {},{} point pt {} ps 1.8 lc rgb '#000000'\n",
                                   label++, r.t_end, r.samples.empty() ? 0.0 : r.samples.back().x,
                                   fell ? 2 : 1);
            }
            plots += fmt::format(", {} using \"t\":\"trunk_x\" with lines ls {} title {}",
                                 gpQuote(e.dataPath(files[i])), style++, gpQuote(title));
          }
          script += fmt::format("set title {}\n{}plot {}\nunset label\n", gpQuote(panel.title),
                                marks, plots);
        }
        script += "unset multiplot\n";
        e.render({"walk-variants", script, 12.0, 8.0});
      });
}
