// The limit cycle's stability: the Floquet multipliers of the stride map at the
// walk's fixed point (analysis/stability.hpp), at three perturbation sizes a decade apart, for
// the parameter file's walk and with the feedback gains k_h, k_k scaled by 0, 0.5, 1 and 2
// (a quantitative C8), and the decay of a perturbation along the dominant eigenvector.
//
// data/analysis/stability.csv   gain_scale, eps, rank, re, im, abs (every multiplier)
// data/analysis/stability.md    the report's fragment (### Limit-cycle stability)
// figures/analysis-floquet.pdf|png  the multipliers in the complex plane, with the unit circle

#include "analysis/stability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "harness.hpp"

using namespace cpgwalk;

namespace {

// the main components of an eigenvector (scaled units): "name (value)", largest first; with
// anchors = false without the friction anchors
std::string mainComponents(const std::vector<std::string>& names, const Eigen::VectorXcd& v,
                           int count, bool anchors = true) {
  std::vector<int> order;
  for (int i = 0; i < int(v.size()); ++i)
    if (anchors || names[i].rfind("anchor_", 0) != 0) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
  std::string out;
  for (int i = 0; i < std::min(count, int(order.size())); ++i)
    out += fmt::format("{}{} ({:.2f})", i ? ", " : "", names[order[i]], std::abs(v[order[i]]));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2;
  std::vector<double> eps = StabilityOptions().eps;
  return runExperiment(
      argc, argv, "stability", "Floquet multipliers of the walk's limit cycle",
      [&](CLI::App& app) {
        addRangeOption(app, "--threads", threads, "threads for the Jacobian's columns", 1, 64);
        app.add_option("--eps", eps, "relative perturbation sizes of the Jacobian")
            ->check(CLI::PositiveNumber)
            ->check(CLI::Range(0.0, 0.1))
            ->capture_default_str();
      },
      [&](Experiment& e) {
        StabilityOptions o;
        o.threads = threads;
        o.eps = eps;
        std::vector<double> gains = {0.0, 0.5, 1.0, 2.0};
        if (e.quick) {  // the parameter file's walk, one size, a short settle
          gains = {1.0};
          o.eps = {eps[eps.size() / 2]};
          o.settle_s = 8.0;
          o.iterate = 3;
          o.decay_strides = 2;
        }
        CsvTable csv({"gain_scale", "eps", "rank", "re", "im", "abs"});
        std::string table =
            "| feedback gains x | stride [s] | section to a contact change [ms] | fixed-point "
            "residual | largest \\|multiplier\\| "
            "(eps " +
            fmt::format("{:g}", o.eps.front());
        for (size_t i = 1; i < o.eps.size(); ++i) table += fmt::format(", {:g}", o.eps[i]);
        table +=
            ") | spread | its eigenvector (main components) | decay of its component per stride: "
            "simulated (\\|multiplier\\|) | of the norm: simulated (J^n) |\n"
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
        std::string main_text;
        std::vector<std::string> fell(gains.size());  // why a gain scale has no cycle
        for (size_t gi = 0; gi < gains.size(); ++gi) {
          const double g = gains[gi];
          Params p = e.params;
          p.feedback.k_h *= g;
          p.feedback.k_k *= g;
          const StabilityResult r = calcStability(
              p, o, [&](const std::string& m) { e.say(fmt::format("gains x {}: {}", g, m)); });
          if (!r.walks) {
            e.say(fmt::format("gains x {}: {}", g, r.reason));
            table += fmt::format("| {:g} | - | - | - | {} | - | - | - | - |\n", g, r.reason);
            fell[gi] = r.t_fell >= 0 ? fmt::format("fell at {:.2f} s", r.t_fell) : "none found";
            continue;
          }
          std::vector<double> largest;
          for (size_t k = 0; k < r.eps.size(); ++k) {
            const Multipliers& m = r.multipliers[k];
            largest.push_back(std::abs(m.values[0]));
            for (int i = 0; i < int(m.values.size()); ++i)
              csv.addRow({g, r.eps[k], double(i), m.values[i].real(), m.values[i].imag(),
                          std::abs(m.values[i])});
          }
          const auto [lo, hi] = std::minmax_element(largest.begin(), largest.end());
          const size_t mid = r.eps.size() / 2;
          const std::complex<double> lead = r.multipliers[mid].values[0];
          const std::string comps = mainComponents(r.names, r.multipliers[mid].vectors.col(0), 4);
          const std::string body =
              mainComponents(r.names, r.multipliers[mid].vectors.col(0), 4, false);
          std::string sizes;
          for (size_t k = 0; k < largest.size(); ++k)
            sizes += fmt::format("{}{:.5f}", k ? ", " : "", largest[k]);
          e.say(fmt::format(
              "gains x {}: largest |multiplier| {} (eps {}), {:.4f}{:+.4f}i; eigenvector: {}; "
              "over {} strides its component shrinks by {:.4f} per stride (|multiplier| {:.4f}), "
              "the norm by {:.4f} (J^n {:.4f})",
              g, sizes, fmt::join(r.eps, ", "), lead.real(), lead.imag(), comps, r.decay_strides,
              r.measured_ratio, r.predicted_ratio, r.norm_simulated, r.norm_linear));
          table += fmt::format(
              "| {:g} | {:.4f} | {:.0f} | {:.1e} | {} | {:.1e} ({:.2f} %) | {} | {:.5f} ({:.5f}) | "
              "{:.5f} "
              "({:.5f}) |\n",
              g, r.period, 1e3 * r.section_clearance, r.residual, sizes, *hi - *lo,
              100 * (*hi - *lo) / *hi, comps, r.measured_ratio, r.predicted_ratio, r.norm_simulated,
              r.norm_linear);
          if (g == 1.0)
            main_text = fmt::format(
                "For the parameter file's walk the largest |multiplier| is {:.4f} "
                "({:.4f}{:+.4f}i, of {} multipliers); its eigenvector lies mostly along {} "
                "(components in units of each one's range over the stride; anchors in mm); of the "
                "robot's and the CPG's own states, along {}. The three perturbation sizes give {} "
                "for it. A perturbation along it, simulated {} "
                "strides, keeps a component along it that shrinks by {:.5f} per stride, against "
                "{:.5f} predicted.",
                std::abs(lead), lead.real(), lead.imag(), r.multipliers[mid].values.size(), comps,
                body, sizes, r.decay_strides, r.measured_ratio, r.predicted_ratio);
        }
        e.writeTable("stability.csv", csv);
        const std::string sidecar = sidecarPath(e.dataPath("stability.csv")).filename().string();
        const std::string md = fmt::format(
            "### Limit-cycle stability\n\n"
            "The stride map is taken at the downward zero crossing of the left hip's NO output "
            "(of the eight zero crossings of the four NO outputs the farthest from a sole corner "
            "touching down or lifting off, where the contact set and the friction anchors make "
            "the map non-smooth; the table gives the shortest time between them), interpolated "
            "between the two samples "
            "around it, on the full state without the forward and lateral position and the "
            "heading; its Jacobian by central differences at the fixed point, with steps of eps "
            "times each component's range over the stride; its eigenvalues are the Floquet "
            "multipliers (most are near 0: the fast modes of the contacts and the CPG, and the "
            "direction along the cycle, which the section projects out). {}\n\n{}\n"
            "Multipliers in `data/analysis/stability.csv` (parameters and program version in "
            "`{}`), figure `figures/analysis-floquet.png`; made by `stability`{}.\n",
            main_text, table, sidecar, e.quick ? " --quick" : "");
        writeTextFile(e.dataPath("stability.md"), md);
        e.say(fmt::format("wrote {}", e.dataPath("stability.md").string()));

        // left: the multipliers of the middle size, one colour per gain scale; right: the
        // largest |multiplier| against the gain scale at every size (C8), falls marked
        const double eps_mid = o.eps[o.eps.size() / 2];
        const std::string file = gpQuote(e.dataPath("stability.csv"));
        const int styles[] = {4, 2, 1, 3};
        std::string plane = "plot cos(t), sin(t) with lines ls 8 title 'unit circle'";
        for (size_t i = 0; i < gains.size(); ++i)
          plane += fmt::format(
              ", \\\n     {file} using (column('gain_scale') == {g} && abs(column('eps') / {eps} - "
              "1) < 1e-6 ? column('re') : NaN):\"im\" with points ls {ls} pt 7 ps 1.1 title "
              "'feedback gains x {g}{none}'",
              fmt::arg("file", file), fmt::arg("g", gains[i]), fmt::arg("eps", eps_mid),
              fmt::arg("ls", styles[i % 4]),
              fmt::arg("none", fell[i].empty() ? "" : " (no cycle)"));
        std::string labels;
        for (size_t i = 0; i < gains.size(); ++i)
          if (!fell[i].empty())
            labels += fmt::format(
                "set label {} \"no limit cycle: {}\" at {}, 0.05 left rotate by 90 front\n", i + 1,
                fell[i], gains[i]);
        std::string largest = "plot 1 with lines ls 8 title '|{/Symbol l}| = 1'";
        const int points[] = {7, 5, 9, 11};
        for (size_t k = 0; k < o.eps.size(); ++k)
          largest += fmt::format(
              ", \\\n     {file} using (column('rank') == 0 && abs(column('eps') / {eps} - 1) < "
              "1e-6 ? column('gain_scale') : NaN):\"abs\" with points ls {ls} pt {pt} "
              "ps 1.4 title 'eps = {eps:g}'",
              fmt::arg("file", file), fmt::arg("eps", o.eps[k]), fmt::arg("ls", k + 1),
              fmt::arg("pt", points[k % 4]));
        const std::string script = fmt::format(
            R"gp(set multiplot layout 1,2 title "Floquet multipliers of the walk's stride map"
set parametric
set trange [0:2*pi]
set size ratio -1
set xrange [-1.2:1.2]
set yrange [-1.2:1.2]
set xlabel 'Re {{/Symbol l}}'
set ylabel 'Im {{/Symbol l}}'
set title 'in the complex plane (eps = {eps:g})'
set key below font ',9' maxrows 3
{plane}
unset parametric
set size noratio
set xrange [-0.25:2.25]
set yrange [0:1.2]
set xlabel 'feedback gains k_h, k_k x [-]'
set ylabel 'largest |{{/Symbol l}}| [-]'
set title 'largest |multiplier| against the feedback gains (C8)'
set key below font ',9' maxrows 3
set xtics (0, 0.5, 1, 2)
{labels}{largest}
unset multiplot
)gp",
            fmt::arg("eps", eps_mid), fmt::arg("plane", plane), fmt::arg("labels", labels),
            fmt::arg("largest", largest));
        e.render({"analysis-floquet", script, 11.0, 6.0});
      });
}
