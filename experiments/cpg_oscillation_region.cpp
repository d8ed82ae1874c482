// Where one Matsuoka oscillator oscillates: a simulated map over (tau'/tau, w_ef) at the
// parameter file's beta and tau, with Matsuoka's analytic boundary 1 + tau/tau' < w_ef < 1 + beta
// drawn on it and Table II's point marked under both readings of its time constants.
//
// data/cpg-oscillation-region.csv   ratio, w_ef, amplitude, period_s, oscillating, analytic_inside
// figures/cpg-oscillation-region.pdf|png

#include <fmt/format.h>

#include "cpg/network.hpp"
#include "gait/measures.hpp"
#include "harness.hpp"

using namespace cpgwalk;

int main(int argc, char** argv) {
  return runExperiment(
      argc, argv, "cpg_oscillation_region", "simulated oscillation region of one Matsuoka NO",
      nullptr, [](Experiment& e) {
        const CpgParams base = isolateOscillators(e.params.cpg);
        const int n_ratio = e.quick ? 7 : 36, n_w = e.quick ? 7 : 36;
        const double ratio_min = 0.25, ratio_max = 4.0, w_min = 0.2, w_max = 5.5;
        const double duration = e.quick ? 6.0 : 24.0, t_from = duration / 2, dt = 1e-3;
        CsvTable map({"ratio", "w_ef", "amplitude", "period_s", "oscillating", "analytic_inside"});
        int agree = 0, total = 0;
        for (int i = 0; i < n_ratio; ++i) {
          for (int j = 0; j < n_w; ++j) {
            CpgParams p = base;
            const double ratio = ratio_min + (ratio_max - ratio_min) * i / (n_ratio - 1);
            p.w_ef = w_min + (w_max - w_min) * j / (n_w - 1);
            p.tau_adapt = ratio * p.tau;
            const auto s = measureOscillation(p, kLeftHip, duration, t_from, dt);
            const bool osc = s.oscillating && s.amplitude > 0.01 * p.u0;
            const auto region = calcMatsuokaRegion(p.w_ef, p.beta, p.tau, p.tau_adapt);
            map.addRow({ratio, p.w_ef, osc ? s.amplitude : 0.0, osc ? s.period : 0.0, double(osc),
                        double(region.inside)});
            agree += osc == region.inside;
            ++total;
          }
          e.say(fmt::format("tau'/tau row {}/{}", i + 1, n_ratio));
        }
        e.say(fmt::format("simulation and analytic region agree at {} of {} grid points", agree,
                          total));
        // the CPG's quantities are dimensionless but for time
        e.writeTable("cpg-oscillation-region.csv", map.setUnits(findColumnUnitOrDimensionless));

        const CpgParams& c = e.params.cpg;
        const double ra = c.tau_adapt / c.tau, rb = c.tau / c.tau_adapt;
        const double cell_x = (ratio_max - ratio_min) / (n_ratio - 1),
                     cell_y = (w_max - w_min) / (n_w - 1);
        const std::string script = fmt::format(
            R"gp(set xlabel "time-constant ratio {{/Symbol t}}'/{{/Symbol t}} [-]"
set ylabel 'inhibition within the NO w_{{ef}} [-]'
set title "oscillation of one Matsuoka NO ({{/Symbol b}} = {beta}, u_0 = {u0}, {{/Symbol t}} = {tau} s): simulated amplitude of θ̂ and the analytic region"
set xrange [{x0}:{x1}]
set yrange [{y0}:{y1}]
set cblabel 'amplitude of θ̂ [-] (0: no sustained oscillation)'
set palette defined (0 '#f7f7f7', 0.001 '#c6dbef', 1 '#2171b5', 2 '#08306b')
set key inside top right opaque
set samples 400
lower(x) = 1 + 1/x
plot {file} using "ratio":"w_ef":({hx}):({hy}):"amplitude" with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     lower(x) with lines ls 2 lw 2 title "Matsuoka: w_{{ef}} = 1 + {{/Symbol t}}/{{/Symbol t}}'", \
     {wmax} with lines ls 5 lw 2 title 'Matsuoka: w_{{ef}} = 1 + {{/Symbol b}}', \
     '+' using ({ra}):({wef}) every ::0::0 with points pt 7 ps 1.6 lc rgb '#000000' title "Table II, reading A ({{/Symbol t}}'/{{/Symbol t}} = {ra:.3g})", \
     '+' using ({rb}):({wef}) every ::0::0 with points pt 6 ps 1.6 lw 2 lc rgb '#000000' title "Table II, reading B ({{/Symbol t}}'/{{/Symbol t}} = {rb:.3g})"
)gp",
            fmt::arg("beta", c.beta), fmt::arg("u0", c.u0), fmt::arg("tau", c.tau),
            fmt::arg("x0", ratio_min - cell_x / 2), fmt::arg("x1", ratio_max + cell_x / 2),
            fmt::arg("y0", w_min - cell_y / 2), fmt::arg("y1", w_max + cell_y / 2),
            fmt::arg("file", gpQuote(e.dataPath("cpg-oscillation-region.csv"))),
            fmt::arg("hx", cell_x / 2), fmt::arg("hy", cell_y / 2), fmt::arg("wmax", 1 + c.beta),
            fmt::arg("ra", ra), fmt::arg("rb", rb), fmt::arg("wef", c.w_ef));
        e.render({"cpg-oscillation-region", script, 7.5, 5.6});
      });
}
