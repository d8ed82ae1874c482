#include "report/map_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "gait/criteria.hpp"
#include "gait/stats.hpp"
#include "report/claims.hpp"

namespace cpgwalk {

namespace {

// the robustness frictions other than the file's, "0.6, 1.5, 2"
std::string calcRobustFrictionText(const Params& p) {
  std::vector<std::string> mus;
  for (double mu : p.criteria.robust_mu) {
    Params q = p;
    q.ground.mu = mu;
    if (isRobustnessFriction(q)) mus.push_back(fmt::format("{:g}", mu));
  }
  return fmt::format("{}", fmt::join(mus, ", "));
}

// a cell named by its axes: "u0 = 5, k_h = 7.43"
std::string cellText(const WalkMap& m, const MapTable& t, size_t c) {
  std::string s = fmt::format("{} = {:.3g}", axisColumn(m.a), t.getNumber(c, axisColumn(m.a)));
  if (m.b) s += fmt::format(", {} = {:.3g}", axisColumn(*m.b), t.getNumber(c, axisColumn(*m.b)));
  return s;
}

}  // namespace

std::string calcWalkMapFragment(const WalkMap& m, const MapTable& t, const Params& p,
                                double duration) {
  size_t walks = 0, falls = 0, entrained = 0, fastest = t.cells.size();
  double cot_lo = INFINITY, cot_hi = -INFINITY;
  std::vector<std::string> c2_cells, walking;
  int e_lo = 1 << 30, e_hi = -1;
  for (size_t c : t.cells) {
    const int code = int(t.getNumber(c, "outcome_code"));
    walks += code == kWalks;
    falls += code == kFalls;
    if (code == kWalks) {
      walking.push_back(fmt::format("{} ({:.3f} m/s, stride {:.3f} m)", cellText(m, t, c),
                                    t.getNumber(c, "speed_mps"),
                                    t.getNumber(c, "stride_length_m")));
      const double cot = t.getNumber(c, "cost_of_transport");
      cot_lo = std::min(cot_lo, cot);
      cot_hi = std::max(cot_hi, cot);
      if (fastest == t.cells.size() ||
          t.getNumber(c, "speed_mps") > t.getNumber(fastest, "speed_mps"))
        fastest = c;
    }
    const double es = t.getNumber(c, "entrainment_step");
    if (code > kFalls && std::isfinite(es)) {
      ++entrained;
      e_lo = std::min(e_lo, int(es));
      e_hi = std::max(e_hi, int(es));
    }
    if (code > kFalls && t.get(c, "entrained_as_c2") == "1") c2_cells.push_back(cellText(m, t, c));
  }
  std::string md = fmt::format(
      "### {}\n\n{} Each cell is a {} s walk (`{}.csv`, figure "
      "`figures/analysis-{}.png`).\n\n",
      m.title, m.about, duration, m.name, m.name);
  md += fmt::format(
      "Of {} cells, {} walk (the planted-walk criteria by the rule that judges every walk of the "
      "package: slide up to {:g} % of the stride, {:g} % at a robustness friction other than the "
      "file's, mu = {}), {} complete without walking and {} fall.",
      t.cells.size(), walks, 100 * p.criteria.max_slide_ratio, 100 * p.criteria.robust_slide_ratio,
      calcRobustFrictionText(p), t.cells.size() - walks - falls, falls);
  if (walks > 0)
    md += fmt::format(
        " The fastest walk is {:.3f} m/s at {}; the cost of transport of the "
        "walks ranges {:.2f}-{:.2f}.",
        t.getNumber(fastest, "speed_mps"), cellText(m, t, fastest), cot_lo, cot_hi);
  if (!m.b && walks > 0 && walks <= 12)
    md += fmt::format(" It walks at {}.", fmt::join(walking, "; "));
  if (!m.b && falls > 0) {
    std::vector<std::string> fell;
    for (size_t c : t.cells)
      if (int(t.getNumber(c, "outcome_code")) == kFalls)
        fell.push_back(fmt::format("{} ({:.2f} s)", cellText(m, t, c), t.getNumber(c, "t_end_s")));
    md += fmt::format(" It falls at {}.", fmt::join(fell, "; "));
  }
  if (m.colour == Colour::kEntrainment || m.b) {
    md += fmt::format(" The stride period settles in {} of the cells that do not fall", entrained);
    if (entrained > 0) md += fmt::format(" (from step {} to {})", e_lo, e_hi);
    md += fmt::format(
        "; C2's \"fully entrained after three steps\" on its own measure (the CPG's "
        "NO period and the touchdowns' phase in its cycle settled by step {}) holds "
        "in {}.",
        kEntrainedByStep,
        c2_cells.empty() ? std::string("none")
                         : fmt::format("{} ({})", c2_cells.size(), fmt::join(c2_cells, "; ")));
  }
  if (m.colour == Colour::kEntrainment) {
    // the no-feedback cell (both gains 0) and the file's gains: C8
    for (size_t c : t.cells)
      if (t.getNumber(c, "k_h") == 0 && t.getNumber(c, "k_k") == 0)
        md += fmt::format(" Without feedback (k_h = k_k = 0) the walk {} (t = {:.2f} s).",
                          t.get(c, "outcome"), t.getNumber(c, "t_end_s"));
    md += fmt::format(" The file's gains are k_h = {:.4g}, k_k = {:.4g}.", p.feedback.k_h,
                      p.feedback.k_k);
  }
  return md + fmt::format("\n\n![{}](../figures/analysis-{}.png)\n\n", m.title, m.name);
}

std::string calcPushFragment(const MapTable& t, const PushMap& pm) {
  std::string md = fmt::format(
      "### Push recovery\n\nA {:.0f} ms horizontal force on the trunk's centre of "
      "mass (forward, backward, sideways to the left), at {} phases of the stride "
      "(from a left touchdown) and {} impulses up to {} N s, after {} s of walking "
      "(`push.csv`, figure `figures/analysis-push.png`). A cell recovers when every "
      "stride period from a touchdown within {} strides of the push on stays within "
      "{:.0f} % of the unpushed walk's and it never falls; it walks on when it does "
      "not fall but does not come back so.",
      kPushDuration * 1000, pm.phases, pm.magnitudes, pm.max_impulse, pm.converge, kRecoverStrides,
      kRecoverTolerance * 100);
  if (t.cells.empty() || t.get(t.cells.front(), "outcome") == "no-limit-cycle")
    return md + " The unpushed walk has no stride period to return to: no map.\n\n";
  const size_t c0 = t.cells.front();
  md += fmt::format(
      " The unpushed walk's stride period is {:.3f} s; its own strides stay "
      "within {:.2f} % of it.\n\n",
      t.getNumber(c0, "limit_stride_s"), 100 * t.getNumber(c0, "limit_spread"));
  // per direction and phase (cells in increasing impulse): the largest impulse up to which
  // none falls, and up to which all recover
  struct Best {
    double survived = 0, recovered = 0;
    bool fell = false, missed = false;
  };
  std::map<std::pair<int, int>, Best> best;
  std::array<int, 3> counts{};
  for (size_t c : t.cells) {
    const int d = int(t.getNumber(c, "direction_code"));
    const int ph = int(std::lround(t.getNumber(c, "phase") * pm.phases));
    Best& b = best[{d, ph}];
    const int code = int(t.getNumber(c, "outcome_code"));
    ++counts[size_t(code)];
    const double j = t.getNumber(c, "impulse_Ns");
    b.fell = b.fell || code == kPushFalls;
    b.missed = b.missed || code != kPushRecovers;
    if (!b.fell) b.survived = j;
    if (!b.missed) b.recovered = j;
  }
  md += fmt::format(
      "Of {} pushes {} recover, {} walk on and {} fall. The largest impulse up to "
      "which no push falls / all recover, at each phase [N s] (0: the smallest "
      "already fails; {} N s, the largest pushed: the limit lies beyond the map):\n\n"
      "| phase [stride] |",
      t.cells.size(), counts[kPushRecovers], counts[kPushWalksOn], counts[kPushFalls],
      pm.max_impulse);
  for (const auto& dir : getPushDirections()) md += fmt::format(" {} |", dir.name);
  md += "\n| --- | --- | --- | --- |\n";
  for (int ph = 0; ph < pm.phases; ++ph) {
    md += fmt::format("| {:.3f} |", double(ph) / pm.phases);
    for (int d = 0; d < 3; ++d) {
      const Best b = best[{d, ph}];
      md += fmt::format(" {:.2f} / {:.2f} |", b.survived, b.recovered);
    }
    md += "\n";
  }
  return md + "\n![push recovery](../figures/analysis-push.png)\n\n";
}

}  // namespace cpgwalk
