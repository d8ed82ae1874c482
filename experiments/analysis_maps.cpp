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
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "analysis/map.hpp"
#include "gait/criteria.hpp"
#include "gait/stats.hpp"
#include "harness.hpp"
#include "report/analysis_section.hpp"
#include "report/claims.hpp"
#include "sim/walker.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

// the walk measures of every walk map, in this order after the map's own columns
const std::vector<std::string> kWalkColumns = {
    "outcome",         "outcome_code",     "t_end_s",         "walks",
    "speed_mps",       "stride_length_m",  "stride_period_s", "entrainment_step",
    "entrained_as_c2", "cost_of_transport"};
// outcome words and their codes (the colour of the figures)
constexpr int kFalls = 0, kCompletes = 1, kWalks = 2;
constexpr int kRecovers = 2, kWalksOn = 1;

std::string num(double x) {
  return std::isfinite(x) ? formatNumber(x) : "nan";
}
// a time or a difference of sample times, rounded to 1 ns (no float noise in the CSV)
std::string numTime(double t) {
  return num(std::round(t * 1e9) / 1e9);
}

// one walk with parameters p for `duration` s, measured (kWalkColumns)
std::vector<std::string> calcWalkRow(const Params& p, double duration) {
  Walker w(p);
  WalkOptions o(p);
  o.duration = duration;
  o.log_every = duration;  // the maps need no log
  const WalkResult r = w.run(o);
  const GaitSummary& g = r.gait;
  const bool completed = r.outcome == Outcome::kCompleted;
  const bool walks = r.verdict.walks();  // by the parameters' criteria
  const int code = !completed ? kFalls : walks ? kWalks : kCompletes;
  const char* word = code == kWalks ? "walks" : code == kCompletes ? "completes" : "falls";
  return {
      word, std::to_string(code), num(r.t_end), walks ? "1" : "0", num(g.speed_mps),
      num(g.footfall.stride_length), num(g.stride_period_s),
      g.entrainment_step > 0 ? std::to_string(g.entrainment_step) : "nan",
      // C2's own measure on every sample: the CPG locked to the body by step 4
      isEntrainedAsPaper(calcEntrainment(r.no_up_crossings, g, r.t_end, calcEntrainmentOptions(p)))
          ? "1"
          : "0",
      num(calcClaimCostOfTransport(g))};
}

// one axis of a walk map: a parameter key and its values (file units)
struct Axis {
  std::string key;    // "cpg.u0"
  std::string label;  // for the figure (gnuplot enhanced text)
  std::vector<double> values;
  double file = NAN;  // the parameter file's value (file units), marked in the figure
};

// the index of the file's value on an axis, -10 (off the plot) when it is not a cell
double calcFileIndex(const Axis& x) {
  for (size_t i = 0; i < x.values.size(); ++i)
    if (std::fabs(x.values[i] - x.file) <= 1e-9 * std::max(1.0, std::fabs(x.file))) return i;
  return -10;
}

// what a map's figure and fragment show
enum class Colour { kSpeed, kEntrainment };

struct WalkMap {
  std::string name, title;
  Axis a;
  std::optional<Axis> b;  // none: a one-dimensional map
  Colour colour = Colour::kSpeed;
  std::string about;  // the fragment's first sentence
};

// the column of an axis: its key's last part ("u0", "k_h", "slope_deg")
std::string axisColumn(const Axis& x) {
  return x.key.substr(x.key.find('.') + 1);
}

std::vector<double> calcSteps(double from, double to, double step) {
  std::vector<double> v;
  for (int i = 0; from + i * step <= to + 1e-9; ++i) v.push_back(from + i * step);
  return v;
}

// the walk maps of the parameter file p; quick: a few cells of each
std::vector<WalkMap> makeWalkMaps(const Params& p, bool quick) {
  auto pick = [&](std::vector<double> v) {
    if (!quick) return v;
    return std::vector<double>{v.front(), v.back()};
  };
  // feedback gains as multiples of the file's (0: no feedback, C8)
  auto gains = [&](double g) {
    std::vector<double> v;
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0}) v.push_back(f * g);
    return pick(v);
  };
  const Axis kh{"feedback.k_h", "hip feedback gain k_h [1/rad]", gains(p.feedback.k_h),
                p.feedback.k_h};
  return {
      {"slope",
       "Slopes",
       {"ground.slope_deg", "ground slope [deg] (> 0 uphill)", pick(calcSteps(-10, 10, 1))},
       std::nullopt,
       Colour::kSpeed,
       "The walk from standing on a ground inclined about the lateral axis (ground.slope_deg, "
       "gravity tilted in the ground frame; > 0 uphill). The robot starts in the standing "
       "posture of the parameter file square to the ground, so it starts leaning back by the "
       "slope on an uphill and forward on a downhill one."},
      {"friction",
       "Friction",
       {"ground.mu", "friction coefficient {/Symbol m} [-]",
        pick({0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0})},
       std::nullopt,
       Colour::kSpeed,
       "The walk from standing at friction coefficients from 0.3 to 3 (ground.mu)."},
      {"u0-kh",
       "Tonic input and hip feedback",
       {"cpg.u0", "tonic input u_0 [-]", pick({2, 3, 4, 5, 6, 7, 8}), p.cpg.u0},
       kh,
       Colour::kSpeed,
       "The walk over the CPG's tonic input u0 (Table II: 5) and the hip feedback gain k_h "
       "(chosen; 0 is no hip feedback)."},
      {"tau-beta",
       "Time constant and self-adaptation",
       {"cpg.tau", "membrane time constant {/Symbol t} [s]",
        pick({0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2}), p.cpg.tau},
       Axis{"cpg.beta", "self-adaptation rate {/Symbol b} [-]", pick({1, 1.5, 2, 2.5, 3, 4, 5}),
            p.cpg.beta},
       Colour::kSpeed,
       "The walk over the membrane time constant tau (Table II: 0.1 s, reading A1; tau' held at "
       "the file's value) and the self-adaptation rate beta (Table II: 3)."},
      {"kh-kk", "Feedback gains and entrainment", kh,
       Axis{"feedback.k_k", "knee feedback gain k_k [1/rad]", gains(p.feedback.k_k),
            p.feedback.k_k},
       Colour::kEntrainment,
       "The stride period's settling step (C2's third measure: the first step after which every "
       "stride period stays within analysis.stride_tolerance of the final one) over the hip and "
       "knee feedback gains, as multiples 0-2 of the file's (0, 0: no feedback, C8); a cross "
       "marks the cells where C2 holds on its own measure (the CPG entrained: its NO period and "
       "the touchdowns' phase in its cycle settled by step 4)."},
  };
}

size_t cellCount(const WalkMap& m) {
  return m.a.values.size() * (m.b ? m.b->values.size() : 1);
}

std::vector<std::string> walkMapColumns(const WalkMap& m) {
  std::vector<std::string> c = {axisColumn(m.a)};
  if (m.b) c.push_back(axisColumn(*m.b));
  c.insert(c.end(), {"ia", "ib"});
  c.insert(c.end(), kWalkColumns.begin(), kWalkColumns.end());
  return c;
}

std::vector<std::string> calcWalkMapRow(const WalkMap& m, const Params& base, double duration,
                                        size_t cell) {
  const size_t na = m.a.values.size(), ia = cell % na, ib = cell / na;
  Params p = base;
  std::vector<std::string> row = {num(m.a.values[ia])};
  std::vector<std::string> sets = {m.a.key + "=" + fmt::format("{}", m.a.values[ia])};
  if (m.b) {
    row.push_back(num(m.b->values[ib]));
    sets.push_back(m.b->key + "=" + fmt::format("{}", m.b->values[ib]));
  }
  applyOverrides(p, sets);
  row.push_back(std::to_string(ia));
  row.push_back(std::to_string(ib));
  const auto walk = calcWalkRow(p, duration);
  row.insert(row.end(), walk.begin(), walk.end());
  return row;
}

// gnuplot tics at the cell indices, labelled with the values
std::string indexTics(const std::vector<double>& v) {
  std::string t;
  for (size_t i = 0; i < v.size(); ++i) t += fmt::format("{}'{:.3g}' {}", i ? ", " : "", v[i], i);
  return "(" + t + ")";
}

// the figure of a walk map: 1-D: speed and cost of transport against the value, outcome as
// the marker; 2-D: heat maps of the colour measure and of the cost of transport
Figure walkMapFigure(const Experiment& e, const WalkMap& m, double duration) {
  const std::string file = gpQuote(e.dataPath(m.name + ".csv"));
  const std::string title = fmt::format(
      "{} ({} s walks from standing; the parameter file's walk otherwise)", m.title, duration);
  if (!m.b) {
    const std::string x = axisColumn(m.a);
    // the same range in both panels, half a step beyond the ends
    const auto& v = m.a.values;
    const double margin = v.size() > 1 ? 0.5 * (v[1] - v[0]) : 0.5;
    const double x0 = v.front() - margin, x1 = v.back() + margin;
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
  const std::string cb = entrain ? "stride settling step (C2's third measure; blank: never)"
                                 : "forward speed [m/s] (blank: does not complete)";
  const std::string script = fmt::format(
      R"gp(set multiplot layout 1,2 title {title}
set xlabel {xl}
set ylabel {yl}
set xtics {xt}
set ytics {yt}
set xrange [-0.5:{xmax}]
set yrange [-0.5:{ymax}]
set key below font ',9'
set palette defined (0 '#fde725', 0.5 '#21918c', 1 '#440154')
set cblabel {cb}
set title {t1}
plot {f} using "ia":"ib":(0.5):(0.5):(column("outcome_code")>0 ? column("{m}") : NaN) with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     {f} using (column("outcome_code")==2 ? column("ia") : NaN):"ib" with points pt 6 ps 1.6 lc rgb '#000000' title 'walks (the planted-walk criteria)', \
     {f} using (column("outcome_code")==0 ? column("ia") : NaN):"ib" with points pt 2 ps 1.6 lw 2 lc rgb '#d55e00' title 'falls', \
     {f} using (column("entrained_as_c2")==1 ? column("ia") : NaN):"ib" with points pt 1 ps 1.2 lw 2 lc rgb '#cc79a7' title 'C2 holds: the CPG entrained by step {c2}', \
     '+' using ({fa}):({fb}) every ::0::0 with points pt 4 ps 2.6 lw 2 lc rgb '#000000' title 'the parameter file'
set cblabel 'cost of transport (C12) [-]'
set title 'cost of transport (walks that complete)'
plot {f} using "ia":"ib":(0.5):(0.5):(column("outcome_code")>0 ? column("cost_of_transport") : NaN) with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     '+' using ({fa}):({fb}) every ::0::0 with points pt 4 ps 2.6 lw 2 lc rgb '#000000' title 'the parameter file'
unset multiplot
)gp",
      fmt::arg("title", gpQuote(title)), fmt::arg("xl", gpQuote(m.a.label)),
      fmt::arg("yl", gpQuote(m.b->label)), fmt::arg("xt", indexTics(m.a.values)),
      fmt::arg("yt", indexTics(m.b->values)), fmt::arg("xmax", m.a.values.size() - 0.5),
      fmt::arg("ymax", m.b->values.size() - 0.5), fmt::arg("cb", gpQuote(cb)),
      fmt::arg("t1", gpQuote(entrain ? "stride settling step" : "forward speed")),
      fmt::arg("f", file), fmt::arg("m", measure), fmt::arg("c2", getEntrainedByStep()),
      fmt::arg("fa", calcFileIndex(m.a)), fmt::arg("fb", calcFileIndex(*m.b)));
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
      "Of {} cells, {} walk (the walking criteria of the parameter file, criteria.*, in every "
      "cell: slide up to {:g} % of the stride, where C1's robustness check allows {:g} % away "
      "from the file's friction), {} complete without walking and {} fall.",
      t.cells.size(), walks, 100 * p.criteria.max_slide_ratio, 100 * p.criteria.robust_slide_ratio,
      t.cells.size() - walks - falls, falls);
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

// --- push recovery ---

struct PushDirection {
  const char* name;
  SimTK::Vec3 unit;  // ground frame
};
const PushDirection kDirections[] = {
    {"forward", {1, 0, 0}}, {"backward", {-1, 0, 0}}, {"sideways", {0, 1, 0}}};
constexpr double kPushDuration = 0.05;      // [s] chosen for the push map
constexpr double kRecoverTolerance = 0.01;  // stride period within 1 % of the limit cycle's
constexpr int kRecoverStrides = 10;         // ... within 10 strides of the push
constexpr int kConfirmStrides = 5;          // strides walked after that window

struct PushMap {
  int phases = 12, magnitudes = 10;
  double max_impulse = 1.5;  // [N s]
  double converge = 10.0;    // [s] before the first push
};

// the unpushed walk: its stride period and its first left touchdown after `converge`
struct PushReference {
  double stride_s = NAN;  // median stride period after converge [s]
  double t_left = NAN;    // the first left touchdown at or after converge [s]
  double spread = NAN;    // largest |stride / stride_s - 1| after converge
  std::string outcome;    // of the unpushed walk
};

PushReference calcPushReference(const Params& p, const PushMap& pm) {
  Walker w(p);
  WalkOptions o(p);
  o.duration = pm.converge + 3.0 + (kRecoverStrides + kConfirmStrides) * 1.2;
  o.log_every = o.duration;
  const WalkResult r = w.run(o);
  PushReference ref;
  ref.outcome = r.outcome == Outcome::kCompleted ? "completed" : outcomeName(r.outcome);
  std::vector<double> strides;
  for (const auto& td : r.gait.touchdowns) {
    if (td.t < pm.converge) continue;
    if (td.side == 0 && !std::isfinite(ref.t_left)) ref.t_left = td.t;
    if (td.stride_period > 0) strides.push_back(td.stride_period);
  }
  if (strides.empty() || !std::isfinite(ref.t_left)) return ref;
  ref.stride_s = calcMedian(strides);
  ref.spread = 0;
  for (double s : strides) ref.spread = std::max(ref.spread, std::fabs(s / ref.stride_s - 1));
  return ref;
}

const std::vector<std::string> kPushColumns = {
    "direction",    "direction_code",    "phase",          "impulse_Ns",
    "force_N",      "t_push_s",          "outcome",        "outcome_code",
    "fall_after_s", "recovered_after_s", "limit_stride_s", "limit_spread"};

std::vector<std::string> calcPushRow(const Params& p, const PushMap& pm, const PushReference& ref,
                                     size_t cell) {
  const size_t per_dir = size_t(pm.phases * pm.magnitudes);
  const int d = int(cell / per_dir), phase_i = int(cell % per_dir) / pm.magnitudes,
            mag_i = int(cell % per_dir) % pm.magnitudes;
  const double phase = double(phase_i) / pm.phases;
  const double impulse = pm.max_impulse * (mag_i + 1) / pm.magnitudes;
  const double force = impulse / kPushDuration;
  std::vector<std::string> row = {kDirections[d].name, std::to_string(d), num(phase), num(impulse),
                                  num(force)};
  if (!std::isfinite(ref.stride_s)) {  // the unpushed walk has no stride to return to
    row.insert(row.end(), {"nan", "no-limit-cycle", "nan", "nan", "nan", "nan", "nan"});
    return row;
  }
  // the push at a sample time (the walker rounds it so too)
  const double t_push = std::round((ref.t_left + phase * ref.stride_s) / p.sim.ts) * p.sim.ts;
  Walker w(p);
  WalkOptions o(p);
  o.duration = t_push + (kRecoverStrides + kConfirmStrides) * ref.stride_s;
  o.log_every = o.duration;
  o.push = {t_push, kPushDuration, force * kDirections[d].unit};
  const WalkResult r = w.run(o);
  row.push_back(num(t_push));
  if (r.outcome != Outcome::kCompleted) {
    row.insert(row.end(), {"falls", std::to_string(kFalls), numTime(r.t_end - t_push), "nan"});
  } else {
    // the first touchdown after the push from which every stride stays within the tolerance
    double back = NAN;
    for (const auto& td : r.gait.touchdowns) {
      if (td.t <= t_push) continue;
      const bool in = td.stride_period > 0 &&
                      std::fabs(td.stride_period / ref.stride_s - 1) <= kRecoverTolerance;
      if (!in)
        back = NAN;
      else if (!std::isfinite(back))
        back = td.t;
    }
    const bool recovers = std::isfinite(back) && back <= t_push + kRecoverStrides * ref.stride_s;
    row.insert(row.end(),
               {recovers ? "recovers" : "walks-on", std::to_string(recovers ? kRecovers : kWalksOn),
                "nan", recovers ? numTime(back - t_push) : "nan"});
  }
  row.push_back(numTime(ref.stride_s));
  row.push_back(num(ref.spread));
  return row;
}

Figure pushFigure(const Experiment& e, const PushMap& pm) {
  const std::string file = gpQuote(e.dataPath("push.csv"));
  std::string script = fmt::format(
      "set multiplot layout 1,3 title {}\nset xlabel 'phase of the push [stride from left "
      "touchdown]'\nset ylabel 'impulse [N s]'\nset xrange [{}:{}]\nset yrange [{}:{}]\nset "
      "cbrange [0:2]\nunset key\nset palette defined (0 '#d55e00', 1 '#f0e442', 2 '#009e73')\nset "
      "cbtics "
      "('falls' 0, 'walks on' 1, 'recovers' 2)\nunset colorbox\n",
      gpQuote(fmt::format("push recovery: a {:.0f} ms force on the trunk after {} s of walking "
                          "(green: recovers within {} strides to 1 % of the stride period; "
                          "yellow: walks on; red: falls)",
                          kPushDuration * 1000, pm.converge, kRecoverStrides)),
      -0.5 / pm.phases, 1 - 0.5 / pm.phases, 0.5 * pm.max_impulse / pm.magnitudes,
      pm.max_impulse * (1 + 0.5 / pm.magnitudes));
  for (int d = 0; d < 3; ++d) {
    if (d == 2) script += "set colorbox\n";
    script += fmt::format(
        "set title '{}'\nplot {} using (column(\"direction_code\")=={} ? column(\"phase\") : "
        "NaN):\"impulse_Ns\":({}):({}):\"outcome_code\" with boxxyerror fs solid 1.0 noborder "
        "lc palette notitle\n",
        kDirections[d].name, file, d, 0.5 / pm.phases, 0.5 * pm.max_impulse / pm.magnitudes);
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
    b.fell = b.fell || code == kFalls;
    b.missed = b.missed || code != kRecovers;
    if (!b.fell) b.survived = j;
    if (!b.missed) b.recovered = j;
  }
  md += fmt::format(
      "Of {} pushes {} recover, {} walk on and {} fall. The largest impulse up to "
      "which no push falls / all recover, at each phase [N s] (0: the smallest "
      "already fails; {} N s, the largest pushed: the limit lies beyond the map):\n\n"
      "| phase [stride] |",
      t.cells.size(), counts[kRecovers], counts[kWalksOn], counts[kFalls], pm.max_impulse);
  for (const auto& dir : kDirections) md += fmt::format(" {} |", dir.name);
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
        size_t n_cells = 0;
        MapCellFunction cell;
        std::function<void(const MapTable&)> finish;
        PushReference ref;
        const std::vector<WalkMap> walk_maps = makeWalkMaps(e.params, e.quick);
        if (map_name == "push") {
          columns = kPushColumns;
          n_cells = size_t(3 * pm.phases * pm.magnitudes);
          cell = [&](size_t c) { return calcPushRow(e.params, pm, ref, c); };
          finish = [&](const MapTable& t) {
            e.render(pushFigure(e, pm));
            writeTextFile(e.dataPath("push.md"), pushFragment(t, pm));
          };
        } else {
          const auto it = std::find_if(walk_maps.begin(), walk_maps.end(),
                                       [&](const WalkMap& m) { return m.name == map_name; });
          if (it == walk_maps.end()) throw std::logic_error("map " + map_name + " is not defined");
          const WalkMap& m = *it;
          columns = walkMapColumns(m);
          n_cells = cellCount(m);
          cell = [&, m](size_t c) { return calcWalkMapRow(m, e.params, duration, c); };
          finish = [&, m](const MapTable& t) {
            e.render(walkMapFigure(e, m, duration));
            writeTextFile(e.dataPath(m.name + ".md"), walkMapFragment(m, t, e.params, duration));
          };
        }
        MapTable table;
        if (!merge.empty()) {
          const std::vector<MapTable> parts = readMapParts(merge, e.params, e.provenance);
          table = mergeMapParts(parts, n_cells);
          if (table.columns != columns)
            throw ParamError("--merge: the parts' columns are not those of map " + map_name);
          validateMapValues(table, "--merge");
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
        e.writeText(stem + ".csv", table.str());
        e.say(fmt::format("wrote {} ({} cells)", e.dataPath(stem + ".csv").string(),
                          table.cells.size()));
        if (shard.whole()) finish(table);
      },
      {"print the maps' names (one per line, in the report's order), then exit",
       [] { return kMapNames; }});
}
