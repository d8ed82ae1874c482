// Beyond the paper: basin and robustness maps of the parameter file's walk.
//
//   analysis_maps --map NAME [--jobs N] [--shard i/n | --merge A.csv B.csv ...] [common flags]
//
// NAME is one of the maps below; each is a list of cells (src/analysis/map.hpp), run in
// parallel, one walk per cell:
//   push         a 50 ms horizontal force on the trunk's centre of mass (forward, backward,
//                sideways to the left) at 12 phases of the stride x 10 impulses, applied once
//                the walk has converged (--converge s); the phase is measured from a left
//                touchdown (gait/footfall.hpp) in stride periods of the unpushed walk. Outcome:
//                recovers (every stride period from some touchdown on, within 10 strides of the
//                push, stays within 1 % of the unpushed walk's; never falls), walks-on (does not
//                fall, not back), falls (and when, after the push)
//   slope        ground.slope_deg from -10 to +10 in 1 deg steps (> 0 uphill), from standing
//   friction     ground.mu from 0.3 to 3
//   u0-kh        cpg.u0 x feedback.k_h                         colour: speed
//   tau-beta     cpg.tau x cpg.beta (tau' held)                colour: speed
//   kh-kk        feedback.k_h x feedback.k_k                   colour: the stride's settling step
//   (C2's third measure)
// Every walk map reports the walk's outcome, speed, stride, the step from which the stride
// period settles (C2's third measure), whether C2 holds on its own measure (the CPG entrained:
// NO period and touchdown phase settled by step 4, on every sample) and the cost of transport
// (C12's measure).
//
// Outputs (data dir, e.g. data/analysis; fig dir):
//   <map>.csv + .csv.params.toml  one row per cell, in cell order (any --jobs: the same bytes)
//   <map>.md                      the report's fragment: "### title", sentences, numbers
//   analysis-<map>.pdf|png        the figure
// --shard i/n writes <map>.part-i-of-n.csv (its cells only) and nothing else; --merge reads
// such parts, checks that every cell is there once, and writes what the single run writes.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "analysis/map.hpp"
#include "analysis/push.hpp"
#include "analysis/walk_maps.hpp"
#include "gait/criteria.hpp"
#include "gait/stats.hpp"
#include "harness.hpp"
#include "io/temp_file.hpp"
#include "report/analysis_section.hpp"
#include "report/claims.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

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

// gnuplot tics at the cell indices, labelled with the values
std::string indexTics(const std::vector<double>& v) {
  std::string t;
  for (size_t i = 0; i < v.size(); ++i) t += fmt::format("{}'{:.3g}' {}", i ? ", " : "", v[i], i);
  return "(" + t + ")";
}

// the figure of a walk map: 1-D: speed and cost of transport against the value, outcome as
// the marker; 2-D: heat maps of the colour measure and of the cost of transport, the cells that
// fall grey. Speed has a sign (< 0: the robot goes backward), so it is drawn on a diverging
// map centred on 0 (red backward, blue forward, symmetric range); the settling step and the cost
// of transport only grow, on a sequential one.
// the figure of a walk map drawn from its CSV `csv`
Figure walkMapFigure(const WalkMap& m, const MapTable& t, double duration, const fs::path& csv) {
  const std::string file = gpQuote(csv);
  const std::string title = fmt::format(
      "{} ({} s walks from standing; the parameter file's walk otherwise)", m.title, duration);
  if (!m.b) {
    const std::string x = axisColumn(m.a);
    // the same range in both panels, half a step beyond the ends
    const auto& v = m.a.values;
    const double margin = v.size() > 1 ? 0.5 * (v[1] - v[0]) : 0.5;
    const double x0 = v.front() - margin, x1 = v.back() + margin;
    size_t completing = 0;
    for (size_t c : t.cells) completing += t.getNumber(c, "outcome_code") > 0;
    if (completing == 0) {  // a result too: the figure says so (nothing to draw a speed of)
      const std::string script = fmt::format(
          R"gp(set multiplot layout 1,2 title {title}
set xlabel {xl}
set xrange [{x0}:{x1}]
set key below font ',9'
set bmargin 7
set ylabel 'forward speed, second half [m/s]'
set yrange [-1:1]
set label 1 'every cell falls' at graph 0.5,0.75 center font ',12'
plot {f} using (column("outcome_code")==0 ? column("{x}") : NaN):(0) with points ls 6 pt 2 ps 1.8 lw 2 title 'falls (at speed 0)'
unset label 1
set ylabel 'cost of transport (C12) [-]'
set yrange [0:1]
set label 2 'every cell falls: no walk to measure' at graph 0.5,0.5 center font ',12'
plot NaN notitle
unset multiplot
)gp",
          fmt::arg("title", gpQuote(title)), fmt::arg("xl", gpQuote(m.a.label)),
          fmt::arg("f", file), fmt::arg("x", x), fmt::arg("x0", x0), fmt::arg("x1", x1));
      return {"analysis-" + m.name, script, 12.0, 4.6};
    }
    const std::string script = fmt::format(
        R"gp(set multiplot layout 1,2 title {title}
set xlabel {xl}
set xrange [{x0}:{x1}]
set key below font ',9'
set bmargin 7
set ylabel 'forward speed, second half [m/s]'
set yrange [*:*]
plot {f} using (column("outcome_code")==2 ? column("{x}") : NaN):"speed_mps" with linespoints ls 1 pt 7 title 'walks (the planted-walk criteria)', \
     {f} using (column("outcome_code")==1 ? column("{x}") : NaN):"speed_mps" with points ls 2 pt 5 ps 1.3 title 'completes, does not walk', \
     {f} using (column("outcome_code")==0 ? column("{x}") : NaN):(0) with points ls 6 pt 2 ps 1.8 lw 2 title 'falls (at speed 0)'
set ylabel 'cost of transport (C12) [-]'
plot {f} using (column("outcome_code")==2 ? column("{x}") : NaN):"cost_of_transport" with linespoints ls 1 pt 7 title 'walks', \
     {f} using (column("outcome_code")==1 ? column("{x}") : NaN):"cost_of_transport" with points ls 2 pt 5 ps 1.3 title 'completes, does not walk'
unset multiplot
)gp",
        fmt::arg("title", gpQuote(title)), fmt::arg("xl", gpQuote(m.a.label)), fmt::arg("f", file),
        fmt::arg("x", x), fmt::arg("x0", x0), fmt::arg("x1", x1));
    return {"analysis-" + m.name, script, 12.0, 4.6};
  }
  const bool entrain = m.colour == Colour::kEntrainment;
  const std::string measure = entrain ? "entrainment_step" : "speed_mps";
  const std::string cb =
      entrain ? "stride settling step (C2's third measure; blank: never, grey: falls)"
              : "forward speed [m/s] (< 0: backward; grey: falls)";
  const std::string sequential = "set palette defined (0 '#fde725', 0.5 '#21918c', 1 '#440154')";
  std::string palette = sequential + "\nset cbrange [*:*]";
  if (!entrain) {
    double top = 0.05;  // [m/s] the range: +-(the largest |speed| of a cell that completes)
    for (size_t c : t.cells)
      if (t.getNumber(c, "outcome_code") > 0 && std::isfinite(t.getNumber(c, measure)))
        top = std::max(top, std::fabs(t.getNumber(c, measure)));
    top = std::ceil(top / 0.05) * 0.05;
    palette = fmt::format(
        "set palette defined (-1 '#d73027', -0.5 '#fc8d59', 0 '#ffffbf', 0.5 '#91bfdb', 1 "
        "'#4575b4')\nset cbrange [{0:.2f}:{1:.2f}]",
        -top, top);
  }
  // the cells that fall, grey under both panels
  const std::string grey = fmt::format(
      "{} using (column(\"outcome_code\")==0 ? column(\"ia\") : NaN):\"ib\":(0.5):(0.5) with "
      "boxxyerror fs solid 1.0 noborder lc rgb '#d0d0d0' notitle",
      file);
  const std::string script = fmt::format(
      R"gp(set multiplot layout 1,2 title {title}
set xlabel {xl}."\n"
set ylabel {yl}
set xtics {xt}
set ytics {yt}
set xrange [-0.5:{xmax}]
set yrange [-0.5:{ymax}]
set key below font ',9'
{palette}
set cblabel {cb}
set title {t1}
plot {grey}, \
     {f} using (column("outcome_code")>0 ? column("ia") : NaN):"ib":(0.5):(0.5):"{m}" with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     {f} using (column("outcome_code")==2 ? column("ia") : NaN):"ib" with points pt 6 ps 1.6 lc rgb '#000000' title 'walks (the planted-walk criteria)', \
     {f} using (column("outcome_code")==0 ? column("ia") : NaN):"ib" with points pt 2 ps 1.6 lw 2 lc rgb '#d55e00' title 'falls', \
     {f} using (column("entrained_as_c2")==1 ? column("ia") : NaN):"ib" with points pt 1 ps 1.2 lw 2 lc rgb '#cc79a7' title 'C2 holds: the CPG entrained by step {c2}', \
     '+' using ({fa}):({fb}) every ::0::0 with points pt 4 ps 2.6 lw 2 lc rgb '#000000' title 'the parameter file'
{sequential}
set cbrange [*:*]
set cblabel 'cost of transport (C12) [-] (grey: falls; blank: no forward progress)'
set title 'cost of transport (walks that complete)'
plot {grey}, \
     {f} using (column("outcome_code")>0 ? column("ia") : NaN):"ib":(0.5):(0.5):"cost_of_transport" with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     '+' using ({fa}):({fb}) every ::0::0 with points pt 4 ps 2.6 lw 2 lc rgb '#000000' title 'the parameter file'
unset multiplot
)gp",
      fmt::arg("title", gpQuote(title)), fmt::arg("xl", gpQuote(m.a.label)),
      fmt::arg("yl", gpQuote(m.b->label)), fmt::arg("xt", indexTics(m.a.values)),
      fmt::arg("yt", indexTics(m.b->values)), fmt::arg("xmax", m.a.values.size() - 0.5),
      fmt::arg("ymax", m.b->values.size() - 0.5), fmt::arg("cb", gpQuote(cb)),
      fmt::arg("t1", gpQuote(entrain ? "stride settling step" : "forward speed")),
      fmt::arg("f", file), fmt::arg("m", measure), fmt::arg("c2", getEntrainedByStep()),
      fmt::arg("fa", calcFileIndex(m.a)), fmt::arg("fb", calcFileIndex(*m.b)),
      fmt::arg("palette", palette), fmt::arg("sequential", sequential), fmt::arg("grey", grey));
  return {"analysis-" + m.name, script, 13.0, 5.6};
}

// a cell named by its axes: "u0 = 5, k_h = 7.43"
std::string cellText(const WalkMap& m, const MapTable& t, size_t c) {
  std::string s = fmt::format("{} = {:.3g}", axisColumn(m.a), t.getNumber(c, axisColumn(m.a)));
  if (m.b) s += fmt::format(", {} = {:.3g}", axisColumn(*m.b), t.getNumber(c, axisColumn(*m.b)));
  return s;
}

std::string walkMapFragment(const WalkMap& m, const MapTable& t, const Params& p, double duration) {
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
        getEntrainedByStep(),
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

// --- push recovery (analysis/push.hpp) ---

// the push map's figure drawn from its CSV `csv`
Figure pushFigure(const PushMap& pm, const fs::path& csv) {
  const std::string file = gpQuote(csv);
  // three outcomes, three colours: a key of three boxes below the panels (no colour scale)
  struct Category {
    int code;
    const char* colour;
    std::string text;
  };
  const std::vector<Category> categories = {{kPushRecovers, "#009e73", "recovers"},
                                            {kPushWalksOn, "#f0e442", "walks on"},
                                            {kPushFalls, "#d55e00", "falls"}};
  std::string colour = "0x000000", key;
  for (const auto& c : categories) {
    colour =
        fmt::format("(column(\"outcome_code\")=={} ? 0x{} : {})", c.code, c.colour + 1, colour);
    key += fmt::format(", keyentry with boxes fs solid 1.0 fc rgb '{}' title {}", c.colour,
                       gpQuote(c.text));
  }
  std::string script = fmt::format(
      "set multiplot layout 1,3 title {}\nset xlabel 'phase of the push [stride from left "
      "touchdown]'\nset ylabel 'impulse [N s]'\nset xrange [{}:{}]\nset yrange [{}:{}]\n"
      "unset key\nset bmargin 6\n",
      gpQuote(fmt::format("push recovery: a {:.0f} ms force on the trunk after {} s of walking "
                          "(recovers: within {} strides of the push every stride period back "
                          "within {:.0f} % of the unpushed walk's; walks on: does not fall, does "
                          "not come back)",
                          kPushDuration * 1000, pm.converge, kRecoverStrides,
                          kRecoverTolerance * 100)),
      -0.5 / pm.phases, 1 - 0.5 / pm.phases, 0.5 * pm.max_impulse / pm.magnitudes,
      pm.max_impulse * (1 + 0.5 / pm.magnitudes));
  for (int d = 0; d < 3; ++d) {
    // the key once, centred below the three panels
    if (d == 1)
      script +=
          "set key at screen 0.5,0.03 center bottom horizontal maxrows 1 nobox noopaque "
          "width 3\n";
    script += fmt::format(
        "set title '{}'\nplot {} using (column(\"direction_code\")=={} ? column(\"phase\") : "
        "NaN):\"impulse_Ns\":({}):({}):{} with boxxyerror fs solid 1.0 noborder "
        "lc rgb variable notitle{}\n",
        getPushDirections()[d].name, file, d, 0.5 / pm.phases, 0.5 * pm.max_impulse / pm.magnitudes,
        colour, d == 1 ? key : "");
    if (d == 1) script += "unset key\n";
  }
  script += "unset multiplot\n";
  return {"analysis-push", script, 15.0, 5.0};
}

std::string pushFragment(const MapTable& t, const PushMap& pm) {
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

// the maps in the report's order (`--list` prints them; `make analysis` and the per-map ctests
// run the build's list of them)
const std::vector<std::string> kMapNames = {"push",  "slope",    "friction",
                                            "u0-kh", "tau-beta", "kh-kk"};

// the analysis section of `report` from the fragments in the data dir: the stability
// analysis's first (stability*.md), then the maps', then any other, by name
void writeReportSection(const Experiment& e, const std::string& report, const std::string& readme) {
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(e.data_dir))
    if (f.path().extension() == ".md") names.push_back(f.path().stem().string());
  auto rank = [](const std::string& n) {
    if (n.rfind("stability", 0) == 0) return -1;
    const auto it = std::find(kMapNames.begin(), kMapNames.end(), n);
    return it == kMapNames.end() ? int(kMapNames.size()) : int(it - kMapNames.begin());
  };
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    return std::make_pair(rank(a), a) < std::make_pair(rank(b), b);
  });
  std::string body = fmt::format(
      "Generated by `make analysis` (`build/experiments/analysis_maps --report`) from the "
      "fragments in `{}/`: the parameter file's walk under disturbances and other parameters; "
      "each map's CSV has a `<map>.csv.params.toml` sidecar naming its parameters and "
      "program version.\n\n",
      e.data_dir.string());
  for (const auto& n : names) {
    std::string text = readTextFile(e.data_dir / (n + ".md"));
    body += text + (text.size() > 1 && text.substr(text.size() - 2) == "\n\n" ? "" : "\n");
  }
  if (names.empty()) body += "No fragments: the maps have not been run.\n\n";
  const std::string old = fs::exists(report) ? readTextFile(report) : "";
  writeTextFile(report, calcReportWithAnalysis(old, body));
  e.say(fmt::format("wrote the analysis section of {} from {} fragments", report, names.size()));
  if (readme.empty() || !fs::exists(e.dataPath("push.md"))) return;
  // README's copy of the push map's table: its lines of push.md
  std::string table, line;
  std::istringstream in(readTextFile(e.dataPath("push.md")));
  while (std::getline(in, line))
    if (line.rfind("|", 0) == 0) table += line + "\n";
  const auto text = calcTextWithBlock(readTextFile(readme), kPushTableBegin, kPushTableEnd, table);
  if (!text) throw OutputError(readme + ": no push-table markers");
  writeTextFile(readme, *text);
  e.say("updated the push table of " + readme);
}

}  // namespace

int main(int argc, char** argv) {
  std::string map_name, shard_text = "0/1", report, readme;
  bool redraw = false;
  std::vector<std::string> merge;
  int jobs = 0;
  double duration = 20.0;
  PushMap pm;
  return runExperiment(
      argc, argv, "analysis_maps", "basin and robustness maps of the walk",
      [&](CLI::App& app) {
        app.add_option("--map", map_name, fmt::format("{}", fmt::join(kMapNames, ", ")))
            ->check(CLI::IsMember(kMapNames));
        app.add_option("--report", report,
                       "instead of a map: write the data dir's fragments (*.md) into this "
                       "report's analysis section");
        app.add_option("--readme", readme, "with --report: update this README's push table");
        app.add_flag("--redraw", redraw,
                     "with --map: instead of running the map, draw its figure again from the "
                     "data dir's <map>.csv (give the options of the run that made it, e.g. "
                     "--duration: the figure's title names them)");
        addRangeOption(app, "--jobs", jobs, "parallel cells (0: every core)", 0, 256);
        app.add_option("--shard", shard_text, "run the cells with index % n == i only: i/n")
            ->capture_default_str();
        app.add_option("--merge", merge, "join these partial CSVs instead of running cells")
            ->check(CLI::ExistingFile);
        addRangeOption(app, "--duration", duration, "walk per cell of the walk maps [s]", 1.0,
                       600.0);
        addRangeOption(app, "--converge", pm.converge, "push map: walking before the pushes [s]",
                       1.0, 120.0);
        addRangeOption(app, "--phases", pm.phases, "push map: phases of the stride", 1, 100);
        addRangeOption(app, "--magnitudes", pm.magnitudes,
                       "push map: impulses, up to --max-impulse", 1, 100);
        addRangeOption(app, "--max-impulse", pm.max_impulse, "push map: the largest impulse [N s]",
                       0.001, 100.0);
      },
      [&](Experiment& e) {
        if (!report.empty()) return writeReportSection(e, report, readme);
        if (map_name.empty()) throw ParamError("--map: missing (or give --report FILE)");
        const MapShard shard = parseMapShard(shard_text);
        if (!merge.empty() && !shard.whole())
          throw ParamError("--merge and --shard: give one of them");
        for (const auto& part : merge) declareRunInput(part, "--merge");
        if (e.quick) {
          duration = std::min(duration, 2.0);
          pm = {2, 2, pm.max_impulse, 2.0};
        }
        MapRunOptions ro;
        ro.jobs = jobs;
        ro.shard = shard;
        ro.label = "analysis_maps " + map_name;
        // the map: its columns, cells and row function; its figure and fragment
        std::vector<std::string> columns;
        ColumnUnits units = {{"cell", "-"}};
        size_t n_cells = 0;
        MapCellFunction cell;
        // the map's figure from a CSV of its table, and its fragment of the report
        std::function<Figure(const MapTable&, const fs::path&)> figure;
        std::function<std::string(const MapTable&)> fragment;
        PushReference ref;
        const std::vector<WalkMap> walk_maps = makeWalkMaps(e.params, e.quick);
        if (map_name == "push") {
          columns = getPushColumns();
          units.insert(units.end(), getPushColumnUnits().begin(), getPushColumnUnits().end());
          n_cells = pm.cellCount();
          cell = [&](size_t c) { return calcPushRow(e.params, pm, ref, c); };
          figure = [&](const MapTable&, const fs::path& csv) { return pushFigure(pm, csv); };
          fragment = [&](const MapTable& t) { return pushFragment(t, pm); };
        } else {
          const auto it = std::find_if(walk_maps.begin(), walk_maps.end(),
                                       [&](const WalkMap& m) { return m.name == map_name; });
          if (it == walk_maps.end()) throw std::logic_error("map " + map_name + " is not defined");
          const WalkMap& m = *it;
          columns = walkMapColumns(m);
          const ColumnUnits mu = walkMapUnits(m);
          units.insert(units.end(), mu.begin(), mu.end());
          n_cells = cellCount(m);
          cell = [&, m](size_t c) { return calcWalkMapRow(m, e.params, duration, c); };
          figure = [&, m](const MapTable& t, const fs::path& csv) {
            return walkMapFigure(m, t, duration, csv);
          };
          fragment = [&, m](const MapTable& t) {
            return walkMapFragment(m, t, e.params, duration);
          };
        }
        if (redraw) {  // the committed CSV, drawn again: nothing else is written
          const fs::path csv = e.dataPath(map_name + ".csv");
          if (!fs::is_regular_file(csv))
            throw ParamError(fmt::format("--redraw: {}: no such map CSV", csv.string()));
          const MapTable t = parseMapTable(readTextFile(csv), csv.string());
          if (t.columns != columns)
            throw ParamError(fmt::format("--redraw: {}: its columns are not those of map {}",
                                         csv.string(), map_name));
          return e.render(figure(t, csv));
        }
        MapTable table;
        if (!merge.empty()) {
          const std::vector<MapTable> parts = readMapParts(merge, e.params, e.provenance);
          table = mergeMapParts(parts, n_cells);
          if (table.columns != columns)
            throw ParamError("--merge: the parts' columns are not those of map " + map_name);
          validateMapValues(table, "--merge",
                            map_name == "push" ? getPushLabels() : getWalkMapLabels());
          e.say(fmt::format("merged {} parts: {} cells", parts.size(), n_cells));
        } else {
          if (map_name == "push") {
            ref = calcPushReference(e.params, pm);
            e.say(
                fmt::format("unpushed walk: {}, stride period {:.4f} s (spread {:.2f} %), "
                            "first left touchdown after {} s at {:.3f} s",
                            ref.outcome, ref.stride_s, 100 * ref.spread, pm.converge, ref.t_left));
          }
          size_t mine = 0;
          for (size_t c = 0; c < n_cells; ++c) mine += shard.holds(c);
          e.say(fmt::format("{} of {} cells on {} jobs", mine, n_cells, calcMapJobs(jobs)));
          table = runMap(columns, n_cells, cell, ro);
        }
        const std::string stem =
            shard.whole() ? map_name
                          : fmt::format("{}.part-{}-of-{}", map_name, shard.index, shard.count);
        const fs::path csv = e.dataPath(stem + ".csv");
        const std::string text = table.str();
        if (!shard.whole()) {
          e.writeText(stem + ".csv", text, units);
        } else {
          // the CSV and the fragment written whole, the figure drawn from a copy of the CSV, then
          // the CSV and the fragment renamed into place: a failure anywhere leaves the old ones
          OutputSet outputs;
          outputs.addWithSidecar(csv, text, e.params, e.provenance, units);
          outputs.addText(e.dataPath(map_name + ".md"), fragment(table));
          {
            TempPath copy;
            FdBuffer buf;
            buf.adopt(createTempFile(csv, copy, ".csv"));
            std::ostream out(&buf);
            out << text;
            out.flush();
            if (!buf.close() || !out)
              throw WriteError(fmt::format("{}: write failed ({})", copy.path().string(),
                                           std::strerror(buf.error() != 0 ? buf.error() : EIO)));
            e.render(figure(table, copy.path()));
          }
          outputs.commit();
        }
        e.say(fmt::format("wrote {} ({} cells)", csv.string(), table.cells.size()));
      },
      {"print the maps' names (one per line, in the report's order), then exit",
       [] { return kMapNames; }});
}
