// The two readings of Table II's time constants, side by side (paper/ambiguities.md A1).
//
// Table II prints "tau_i = 0.15, tau_i = 0.10" with the prime of tau'_i lost. Reading A (used):
// membrane tau = 0.10 s, adaptation tau' = 0.15 s. Reading B (literal order): tau = 0.15 s,
// tau' = 0.10 s. Both run the full network with zero feedback; the summary says which one
// oscillates, its period and amplitude, and what Matsuoka's condition predicts for one isolated
// oscillator. Its third row is the printed form: the literal order with eq. 2 driven by u (A3),
// not drawn.
//
// data/cpg-time-constants.csv          t, theta_hat_<osc>_a, theta_hat_<osc>_b
// data/cpg-time-constants-summary.csv  one row per reading
// figures/cpg-time-constants.pdf|png

#include <fmt/format.h>

#include "cpg/network.hpp"
#include "cpg/summary.hpp"
#include "gait/measures.hpp"
#include "harness.hpp"

using namespace cpgwalk;

int main(int argc, char** argv) {
  return runExperiment(
      argc, argv, "cpg_time_constants", "the CPG under both readings of Table II's time constants",
      nullptr, [](Experiment& e) {
        const double duration = e.quick ? 2.0 : 8.0, t_from = duration / 2;
        const double dt = e.params.sim.cpg_dt, every = 0.002;
        // reading A: as in the parameter file; B: the two constants swapped; the printed form
        const auto readings = calcTimeConstantParams(e.params.cpg);
        const CpgParams &a = readings[0], &b = readings[1], &printed = readings[2];

        const auto ta = simulateCpg(a, duration, dt, every);
        const auto tb = simulateCpg(b, duration, dt, every);
        std::vector<std::string> cols = {"t"};
        for (const char* r : {"a", "b"})
          for (const char* n : kOscNames) cols.push_back(fmt::format("theta_hat_{}_{}", n, r));
        CsvTable series(cols);
        for (size_t k = 0; k < ta.t.size(); ++k) {
          std::vector<double> row = {ta.t[k]};
          for (const auto* tr : {&ta, &tb}) {
            const auto th = CpgNetwork::calcThetaHat(tr->x[k]);
            row.insert(row.end(), th.begin(), th.end());
          }
          series.addRow(row);
        }
        e.writeTable("cpg-time-constants.csv", series.setUnits(findColumnUnitOrDimensionless));

        CsvTable summary(getTimeConstantColumns());
        const auto tp = simulateCpg(printed, duration, dt, every);
        int reading = 0;
        for (const auto* cp : {&a, &b, &printed}) {
          const auto& tr = reading == 0 ? ta : reading == 1 ? tb : tp;
          const std::vector<double> row =
              calcTimeConstantReading(reading, *cp, tr, duration, t_from, dt);
          summary.addRow(row);
          const double w_ef_min = row[3], period = row[6], amplitude = row[7];
          const bool net_osc = row[5] > 0.5, iso_osc = row[8] > 0.5;
          e.say(fmt::format(
              "reading {}: tau = {} s, tau' = {} s, eq. 2 by {}: Matsuoka needs w_ef > {:.3f} "
              "(w_ef = {}), network {} (period {:.3f} s, amplitude {:.3f}), isolated NO {}",
              reading == 0   ? "A"
              : reading == 1 ? "B"
                             : "as printed",
              cp->tau, cp->tau_adapt,
              cp->adaptation_input == AdaptationInput::kPotential ? "u" : "y", w_ef_min, cp->w_ef,
              net_osc ? "oscillates" : "is at rest", period, amplitude,
              iso_osc ? "oscillates" : "is at rest"));
          ++reading;
        }
        e.writeTable("cpg-time-constants-summary.csv",
                     summary.setUnits(findColumnUnitOrDimensionless));

        const std::string file = gpQuote(e.dataPath("cpg-time-constants.csv"));
        std::string script = R"(set multiplot layout 1,2
set xlabel 'time t [s]'
set ylabel 'NO output θ̂ = y_e - y_f [-]'
set key outside right top vertical
)";
        for (int r = 0; r < 2; ++r) {
          const CpgParams& cp = r == 0 ? a : b;
          script += fmt::format("set title \"{} {{/Symbol t}} = {} s, {{/Symbol t}}' = {} s\"\n",
                                r == 0 ? "reading A (used):" : "reading B (literal order):", cp.tau,
                                cp.tau_adapt);
          script += "plot ";
          for (int i = 0; i < 4; ++i)
            script += fmt::format(
                "{}{} using \"t\":\"theta_hat_{}_{}\" with lines ls {} title '{}'", i ? ", " : "",
                file, kOscNames[i], r == 0 ? "a" : "b", i + 1, kOscNames[i]);
          script += "\n";
        }
        script += "unset multiplot\n";
        e.render({"cpg-time-constants", script, 9.0, 3.6});
      });
}
