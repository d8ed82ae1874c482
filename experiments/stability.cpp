// The limit cycle's stability (issue 12): the Floquet multipliers of the stride map at the
// walk's fixed point (analysis/stability.hpp), at three perturbation sizes a decade apart, for
// the parameter file's walk and with the feedback gains k_h, k_k scaled by 0, 0.5, 1 and 2
// (a quantitative C8), and the decay of a perturbation along the dominant eigenvector.
//
// data/analysis/stability.csv   gain_scale, eps, rank, re, im, abs (every multiplier)
// data/analysis/stability.md    the report's fragment (### Limit-cycle stability)
// figures/analysis-floquet.pdf|png  the multipliers in the complex plane, with the unit circle

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/stability.hpp"
#include "harness.hpp"

using namespace cpgwalk;

namespace {

// the main components of an eigenvector (scaled units): "name (value)", largest first
std::string mainComponents(const std::vector<std::string>& names, const Eigen::VectorXcd& v,
                           int count) {
  std::vector<int> order(v.size());
  for (int i = 0; i < int(v.size()); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
  std::string out;
  for (int i = 0; i < std::min(count, int(v.size())); ++i)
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
        app.add_option("--threads", threads, "threads for the Jacobian's columns")
            ->check(CLI::Range(1, 64))
            ->capture_default_str();
        app.add_option("--eps", eps, "relative perturbation sizes of the Jacobian")
            ->check(CLI::Range(1e-9, 0.1))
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
            "| feedback gains x | stride [s] | fixed-point residual | largest \\|multiplier\\| "
            "(eps " +
            fmt::format("{:g}", o.eps.front());
        for (size_t i = 1; i < o.eps.size(); ++i) table += fmt::format(", {:g}", o.eps[i]);
        table += ") | spread | its eigenvector (main components) | decay of its component per stride: "
                 "simulated (|multiplier|) | of the norm: simulated (J^n) |\n"
                 "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
        std::string main_text;
        for (double g : gains) {
          Params p = e.params;
          p.feedback.k_h *= g;
          p.feedback.k_k *= g;
          const StabilityResult r = calcStability(
              p, o, [&](const std::string& m) { e.say(fmt::format("gains x {}: {}", g, m)); });
          if (!r.walks) {
            e.say(fmt::format("gains x {}: {}", g, r.reason));
            table += fmt::format("| {:g} | - | - | {} | - | - | - | - |\n", g, r.reason);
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
          std::string sizes;
          for (size_t k = 0; k < largest.size(); ++k)
            sizes += fmt::format("{}{:.4f}", k ? ", " : "", largest[k]);
          e.say(fmt::format(
              "gains x {}: largest |multiplier| {} (eps {}), {:.4f}{:+.4f}i; eigenvector: {}; "
              "over {} strides its component shrinks by {:.4f} per stride (|multiplier| {:.4f}), "
              "the norm by {:.4f} (J^n {:.4f})",
              g, sizes, fmt::join(r.eps, ", "), lead.real(), lead.imag(), comps,
              r.decay_strides, r.measured_ratio, r.predicted_ratio, r.norm_simulated,
              r.norm_linear));
          table += fmt::format(
              "| {:g} | {:.4f} | {:.1e} | {} | {:.1e} ({:.2f} %) | {} | {:.4f} ({:.4f}) | {:.4f} "
              "({:.4f}) |\n",
              g, r.period, r.residual, sizes, *hi - *lo, 100 * (*hi - *lo) / *hi, comps,
              r.measured_ratio, r.predicted_ratio, r.norm_simulated, r.norm_linear);
          if (g == 1.0)
            main_text = fmt::format(
                "For the parameter file's walk the largest |multiplier| is {:.4f} "
                "({:.4f}{:+.4f}i, of {} multipliers); its eigenvector lies mostly along {} "
                "(components in units of each one's range over the stride; anchors in mm). The "
                "three perturbation sizes give {} for it. A perturbation along it, simulated {} "
                "strides, keeps a component along it that shrinks by {:.4f} per stride, against "
                "{:.4f} predicted.",
                std::abs(lead), lead.real(), lead.imag(), r.multipliers[mid].values.size(), comps,
                sizes, r.decay_strides, r.measured_ratio, r.predicted_ratio);
        }
        e.writeTable("stability.csv", csv);
        const std::string md = fmt::format(
            "### Limit-cycle stability\n\n"
            "The stride map is taken at the downward zero crossing of the left hip's NO output "
            "(65-70 ms from any touchdown or lift-off), interpolated between the two samples "
            "around it, on the full state without the forward and lateral position and the "
            "heading; its Jacobian by central differences at the fixed point, with steps of eps "
            "times each component's range over the stride; its eigenvalues are the Floquet "
            "multipliers (one is near 0: the direction along the cycle). {}\n\n{}\n"
            "Produced by `stability` ({}); multipliers in `data/analysis/stability.csv`, figure "
            "`figures/analysis-floquet.png`.\n",
            main_text, table, e.quick ? "--quick" : "full run");
        writeTextFile(e.dataPath("stability.md"), md);
        e.say(fmt::format("wrote {}", e.dataPath("stability.md").string()));

        // the multipliers of the middle size, one colour per gain scale
        const double eps_mid = o.eps[o.eps.size() / 2];
        std::string plots = "plot cos(t), sin(t) with lines lc rgb '#888888' dt 2 title 'unit circle'";
        const int styles[] = {6, 2, 1, 3};
        for (size_t i = 0; i < gains.size(); ++i)
          plots += fmt::format(
              ", \\\n     {file} using (column('gain_scale') == {g} && abs(column('eps') / {eps} - 1) "
              "< 1e-6 ? column('re') : NaN):\"im\" with points ls {ls} pt 7 ps 1.1 title 'feedback "
              "gains x {g}'",
              fmt::arg("file", gpQuote(e.dataPath("stability.csv"))), fmt::arg("g", gains[i]),
              fmt::arg("eps", eps_mid), fmt::arg("ls", styles[i % 4]));
        const std::string script = fmt::format(
            R"gp(set parametric
set trange [0:2*pi]
set size ratio -1
set xrange [-1.2:1.2]
set yrange [-1.2:1.2]
set xlabel 'Re {{/Symbol l}}'
set ylabel 'Im {{/Symbol l}}'
set title "Floquet multipliers of the walk's stride map (eps = {eps:g}; gain scales without a limit cycle have none)"
set key outside right top
{plots}
)gp",
            fmt::arg("eps", eps_mid), fmt::arg("plots", plots));
        e.render({"analysis-floquet", script, 8.0, 5.6});
      });
}
