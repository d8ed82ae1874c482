// Period and amplitude of one Matsuoka oscillator against u0, beta and the time constants,
// simulated, beside Matsuoka's (2011) approximation of the natural frequency
//   omega_n = (1/tau') sqrt(((tau + tau') beta - tau w_ef) / (tau w_ef)),  period = 2 pi/omega_n
// and, for the amplitude against u0, the exact scaling A(u0) = A(u0_ref) u0/u0_ref (the
// equations are homogeneous of degree one in (u, v, u0)). All other values from the parameter
// file (Table II, reading A1).
//
// data/cpg-sweep-<u0|beta|ratio|timescale>.csv   value, period_s, period_matsuoka_s, amplitude,
//                                                amplitude_scaled, oscillating
// figures/cpg-period-amplitude.pdf|png

#include <fmt/format.h>

#include <cmath>

#include "cpg/network.hpp"
#include "gait/measures.hpp"
#include "harness.hpp"

using namespace cpgwalk;

namespace {

struct Sweep {
  std::string name;   // file suffix
  std::string label;  // x axis label (gnuplot enhanced text)
  double lo, hi;      // range of the swept value
  void (*apply)(CpgParams&, double);
};

}  // namespace

int main(int argc, char** argv) {
  return runExperiment(
      argc, argv, "cpg_period_amplitude",
      "period and amplitude of one NO against u0, beta and the time constants", nullptr,
      [](Experiment& e) {
        const CpgParams base = isolateOscillators(e.params.cpg);
        const int n = e.quick ? 4 : 28;
        const double duration = e.quick ? 6.0 : 20.0, t_from = duration / 2, dt = 5e-4;
        const std::vector<Sweep> sweeps = {
            {"u0", "tonic input u_0 [-]", 1.0, 10.0, [](CpgParams& p, double x) { p.u0 = x; }},
            {"beta", "self-adaptation rate {/Symbol b} [-]", 1.3, 8.0,
             [](CpgParams& p, double x) { p.beta = x; }},
            {"ratio", "{/Symbol t}'/{/Symbol t} at {/Symbol t} fixed [-]", 1.05, 6.0,
             [](CpgParams& p, double x) { p.tau_adapt = x * p.tau; }},
            {"timescale", "both time constants scaled by s [-]", 0.25, 3.0,
             [](CpgParams& p, double x) {
               p.tau *= x;
               p.tau_adapt *= x;
             }},
        };
        const auto ref = measureOscillation(base, kLeftHip, duration, t_from, dt);
        for (const auto& sw : sweeps) {
          CsvTable t({"value", "period_s", "period_matsuoka_s", "amplitude", "amplitude_scaled",
                      "oscillating"});
          double worst = 0.0;
          for (int i = 0; i < n; ++i) {
            const double x = sw.lo + (sw.hi - sw.lo) * i / (n - 1);
            CpgParams p = base;
            sw.apply(p, x);
            const auto s = measureOscillation(p, kLeftHip, duration, t_from, dt);
            const double w = calcMatsuokaFrequency(p.w_ef, p.beta, p.tau, p.tau_adapt);
            const double approx = 2 * M_PI / w;
            t.addRow({x, s.oscillating ? s.period : NAN, approx, s.amplitude,
                      ref.amplitude * p.u0 / base.u0, double(s.oscillating)});
            if (s.oscillating) worst = std::max(worst, std::fabs(approx / s.period - 1));
          }
          // every swept value is dimensionless (the labels' [-]), as the CPG's states
          e.writeTable("cpg-sweep-" + sw.name + ".csv", t.setUnits(findColumnUnitOrDimensionless));
          e.say(
              fmt::format("{}: Matsuoka's approximation is within {:.1f} % of the simulated "
                          "period",
                          sw.name, 100 * worst));
        }

        auto file = [&](const std::string& s) {
          return gpQuote(e.dataPath("cpg-sweep-" + s + ".csv"));
        };
        std::string script =
            R"gp(set multiplot layout 2,3 title "one Matsuoka NO: simulated (points) and Matsuoka's (2011) approximation (lines)"
set key bottom right
set ylabel 'period [s]'
)gp";
        for (const auto& sw : sweeps) {
          script += fmt::format(
              "set xlabel \"{}\"\nset yrange [0:*]\nplot {} using \"value\":\"period_s\" with "
              "points ls 1 pt 7 ps 0.7 title 'simulated', '' using \"value\":\"period_matsuoka_s\" "
              "with lines ls 2 title 'Matsuoka 2011'\n",
              sw.label, file(sw.name));
          if (sw.name == "u0") {
            script += fmt::format(
                "set ylabel 'amplitude of θ̂ [-]'\nplot {} using \"value\":\"amplitude\" with "
                "points ls 1 pt 7 ps 0.7 title 'simulated', '' using "
                "\"value\":\"amplitude_scaled\" with lines ls 3 title 'A(u_0) = A({}) u_0/{}'\n"
                "set ylabel 'period [s]'\n",
                file("u0"), base.u0, base.u0);
          }
        }
        script += fmt::format(
            "set ylabel 'amplitude of θ̂ [-]'\nset xlabel \"{}\"\nplot {} using "
            "\"value\":\"amplitude\" with points ls 1 pt 7 ps 0.7 title 'simulated'\n"
            "unset multiplot\n",
            sweeps[1].label, file("beta"));
        e.render({"cpg-period-amplitude", script, 10.0, 6.0});
      });
}
