// The figures of the paper, numbered as in the paper, regenerated from the simulation.
//
//   paper_figures --figure N [--walk data/walk.csv]      N = 1 .. 13, or "animation"
//
// 1, 2 and 4 are diagrams drawn from the parameter file (4 from the weight matrix the code
// uses); 3 is drawn from the Simbody model's own geometry; 5-13 and the animation read the main
// walk's log (`cpgwalk walk`, simulated once by `make figures`). Each figure writes the data it
// plots to data/figNN-<name>.csv (a header row, re-plottable) and figures/figNN-<name>.pdf|png.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "cpg/network.hpp"
#include "gait/cadence.hpp"
#include "gait/gait.hpp"
#include "gait/measures.hpp"
#include "harness.hpp"
#include "io/table.hpp"
#include "params/units.hpp"
#include "plot/walk_animation.hpp"
#include "robot/model.hpp"
#include "robot/walk_log.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

// what a figure function gets: the experiment, its parameters, the main walk's log (empty for
// the figures that do not read it), the output stem, the quoted data file and the figure id
struct FigureContext {
  Experiment& e;
  const Params& p;
  const DataTable& log;
  const std::string stem, file, figure;
};

// the part of the walk shown in the time-series figures (the start-up and the settled gait)
constexpr double kShowSeconds = 10.0;

std::string num(double x) {
  return fmt::format("{:.4g}", x);
}

// columns of the log copied into a figure's own data file, rows with t <= t_max
CsvTable extract(const DataTable& log, const std::vector<std::string>& cols, double t_max,
                 size_t stride = 1) {
  CsvTable out(cols);
  const auto& t = log.col(walklog::time());
  std::vector<const std::vector<double>*> src;
  for (const auto& c : cols) src.push_back(&log.col(c));
  std::vector<double> row(cols.size());
  for (size_t k = 0; k < log.rows() && t[k] <= t_max + 1e-9; k += stride) {
    for (size_t c = 0; c < cols.size(); ++c) row[c] = (*src[c])[k];
    out.addRow(row);
  }
  return out;
}

// left/right time series of one joint: two panels sharing the time axis
// The start-up of a torque: at t = 0 the PD of eqs. 6-7 meets the standing angle with the
// first reference, a torque far outside the gait's range. The axis shows the gait: its range
// from kStartUpSeconds on (with 10 % margin), and a label names the start-up's extremes when
// they lie beyond it.
constexpr double kStartUpSeconds = 0.05;  // [s]

struct StartUp {
  double lo = 0.0, hi = 0.0;  // the gait's range after the start-up (scaled)
  std::string label;          // "" when the start-up stays within it
};

StartUp calcStartUp(const DataTable& log, const std::string& left, const std::string& right,
                    double scale) {
  const auto& t = log.col(walklog::time());
  StartUp s{1e300, -1e300, ""};
  double first_lo = 1e300, first_hi = -1e300;
  for (const std::string& c : {left, right}) {
    const auto& x = log.col(c);
    for (size_t k = 0; k < t.size() && t[k] <= kShowSeconds; ++k) {
      const double v = x[k] * scale;
      if (t[k] < kStartUpSeconds)
        first_lo = std::min(first_lo, v), first_hi = std::max(first_hi, v);
      else
        s.lo = std::min(s.lo, v), s.hi = std::max(s.hi, v);
    }
  }
  if (!(s.hi > s.lo)) return {0.0, 0.0, ""};
  const double margin = 0.1 * (s.hi - s.lo);
  s.lo -= margin;
  s.hi += margin;
  if (first_lo >= s.lo && first_hi <= s.hi) return {0.0, 0.0, ""};
  s.label = fmt::format(
      "off the axis: the start-up in the first {:.0f} ms, {:.0f} .. {:.0f} N m (the standing "
      "angle against the first reference)",
      1000 * kStartUpSeconds, first_lo, first_hi);
  return s;
}

std::string leftRightScript(const std::string& file, const std::string& left,
                            const std::string& right, const std::string& ylabel,
                            const std::string& title, double scale = 1.0,
                            const StartUp& start = {}) {
  const std::string range =
      start.label.empty() ? std::string()
                          : fmt::format(
                                "set yrange [{}:{}]\nset label 1 \"{}\" at graph 0.01, graph 0.93 "
                                "font ',9'\n",
                                start.lo, start.hi, start.label);
  return fmt::format(
      "set multiplot layout 2,1 title \"{0}\"\nset ylabel \"{1}\"\nset key top right\n{8}"
      "set xrange [0:{2}]\nplot {3} using \"{7}\":(column(\"{4}\")*{6}) with lines ls 1 title "
      "'left'\nset xlabel 'time t [s]'\nplot {3} using \"{7}\":(column(\"{5}\")*{6}) with lines "
      "ls 2 title 'right'\nunset multiplot\n",
      title, ylabel, kShowSeconds, file, left, right, scale, walklog::time(), range);
}

// the frame of the drawn diagrams (figures 1, 2, 4): no axes, equal scales
constexpr const char* kDiagram = "unset border\nunset tics\nunset key\nset size ratio -1\n";

void drawOscillator(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  // a neural oscillator: extensor and flexor, mutual inhibition, adaptation, inputs
  const auto& c = p.cpg;
  CsvTable t({"u0", "beta", "tau_s", "tau_adapt_s", "w_ef"});
  t.addRow({c.u0, c.beta, c.tau, c.tau_adapt, c.w_ef});
  e.writeTable(stem + ".csv", t.setUnits(findColumnUnitOrDimensionless));
  const std::string script = fmt::format(
      R"gp({diagram}set xrange [0:12]
set yrange [0:7.6]
set object 1 circle at 3.5,3.5 size 1.1 fc rgb '#0072B2' fs transparent solid 0.25 border lc rgb '#0072B2'
set object 2 circle at 8.5,3.5 size 1.1 fc rgb '#D55E00' fs transparent solid 0.25 border lc rgb '#D55E00'
set label 1 "extensor\nu_e, v_e" at 3.5,3.5 center
set label 2 "flexor\nu_f, v_f" at 8.5,3.5 center
set arrow 1 from 4.6,3.9 to 7.4,3.9 nohead lw 1.5
set object 3 circle at 7.4,3.9 size 0.12 fc rgb '#000000' fs solid
set arrow 2 from 7.4,3.1 to 4.6,3.1 nohead lw 1.5
set object 4 circle at 4.6,3.1 size 0.12 fc rgb '#000000' fs solid
set label 3 "w_{{ef}} = {w_ef}\n(mutual inhibition:\ny_f -| e, y_e -| f)" at 6,2.5 center
set arrow 3 from 3.5,6.3 to 3.5,4.6 head filled lw 1.5
set arrow 4 from 8.5,6.3 to 8.5,4.6 head filled lw 1.5
set label 4 "tonic input u_0 = {u0}" at 6,6.6 center
set arrow 5 from 2.2,4.3 to 1.4,4.3 nohead lw 1
set arrow 6 from 1.4,4.3 to 1.4,2.7 nohead lw 1
set arrow 7 from 1.4,2.7 to 2.4,2.7 nohead lw 1
set object 5 circle at 2.4,2.7 size 0.12 fc rgb '#000000' fs solid
set label 5 "self-adaptation\n{{/Symbol b}} = {beta}" at 1.2,1.8 center
set arrow 8 from 9.8,4.3 to 10.6,4.3 nohead lw 1
set arrow 9 from 10.6,4.3 to 10.6,2.7 nohead lw 1
set arrow 10 from 10.6,2.7 to 9.6,2.7 nohead lw 1
set object 6 circle at 9.6,2.7 size 0.12 fc rgb '#000000' fs solid
set label 6 "self-adaptation\n{{/Symbol b}} = {beta}" at 10.8,1.8 center
set arrow 11 from 3.5,0.6 to 3.5,2.4 head filled lw 1 dt 2
set arrow 12 from 8.5,0.6 to 8.5,2.4 head filled lw 1 dt 2
set label 7 "sensory feedback feed_e, feed_f (eqs. 4-5) and inhibition from other NOs" at 6,0.3 center
set label 8 "{{/Symbol t}} = {tau} s (membrane), {{/Symbol t}}' = {tau_adapt} s (adaptation); output θ̂ = y_e - y_f, y = max(0, u)" at 6,7.3 center
plot NaN notitle
)gp",
      fmt::arg("diagram", kDiagram), fmt::arg("w_ef", num(c.w_ef)), fmt::arg("u0", num(c.u0)),
      fmt::arg("beta", num(c.beta)), fmt::arg("tau", num(c.tau)),
      fmt::arg("tau_adapt", num(c.tau_adapt)));
  e.render({stem, script, 7.5, 4.4});
}

void drawSingleJoint(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  // one joint: NO -> torque generator -> joint, joint angle fed back
  const auto& t = p.torque;
  CsvTable tab({"kp_h", "kd_h", "output_scale", "k_h"});
  tab.addRow({t.kp_h, t.kd_h, t.output_scale, p.feedback.k_h});
  // each column's unit is its parameter's
  for (const char* key : {"torque.kp_h", "torque.kd_h", "torque.output_scale", "feedback.k_h"}) {
    const std::string k = key;
    tab.setUnit(k.substr(k.find('.') + 1), getKeyDoc(k).unit);
  }
  e.writeTable(stem + ".csv", tab.setUnits(findColumnUnitOrDimensionless));
  const std::string script = fmt::format(
      R"gp({diagram}set xrange [0:14]
set yrange [0:6]
set object 1 rect from 0.5,2.5 to 3.5,4.5 fc rgb '#0072B2' fs transparent solid 0.2 border lc rgb '#0072B2'
set label 1 "neural\noscillator\n(eqs. 1-3)" at 2,3.5 center
set object 2 rect from 5,2.5 to 9,4.5 fc rgb '#009E73' fs transparent solid 0.2 border lc rgb '#009E73'
set label 2 "torque generator (eq. 6)\n{{/Symbol t}} = k_p (θ̂ - θ) - k_d dθ/dt\nk_p = {kp}, k_d = {kd}" at 7,3.5 center
set arrow 1 from 3.5,3.5 to 5,3.5 head filled lw 1.5
set label 3 "θ̂ = {scale} (y_e - y_f)" at 4.25,4.0 center font ',8'
set arrow 2 from 9,3.5 to 10.5,3.5 head filled lw 1.5
set object 3 circle at 11,3.5 size 0.35 fc rgb '#ffffff' fs solid border lc rgb '#000000'
set arrow 3 from 11,3.5 to 12.6,1.2 nohead lw 4 lc rgb '#555555'
set arrow 4 from 11,3.5 to 11,5.5 nohead lw 4 lc rgb '#555555'
set label 4 "joint θ" at 11.6,4.2
set arrow 5 from 12.2,1.6 to 12.2,0.8 nohead lw 1 dt 2
set arrow 6 from 12.2,0.8 to 2,0.8 nohead lw 1 dt 2
set arrow 7 from 2,0.8 to 2,2.5 head filled lw 1 dt 2
set label 5 "stretch reflex feed = ±k_h (θ - θ_0), k_h = {kh} (eq. 4)" at 7,0.4 center
set arrow 8 from 12.2,1.6 to 12.2,0.8 nohead lw 1 dt 2
plot NaN notitle
)gp",
      fmt::arg("diagram", kDiagram), fmt::arg("kp", num(t.kp_h)), fmt::arg("kd", num(t.kd_h)),
      fmt::arg("scale", num(t.output_scale)), fmt::arg("kh", num(p.feedback.k_h)));
  e.render({stem, script, 7.5, 3.4});
}

void drawRobotStructure(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  // the robot as Simbody builds it: links between the skeleton points, joint axes
  const RobotModel model(p);
  SimTK::State s = model.makeInitialState();
  const auto pts = model.calcSkeleton(s);
  const auto& names = model.skeletonNames();
  CsvTable tab({"point", "x", "y", "z"});
  for (size_t i = 0; i < pts.size(); ++i) tab.addRow({double(i), pts[i][0], pts[i][1], pts[i][2]});
  tab.setUnit("point", "-").setUnit("x", "m").setUnit("y", "m").setUnit("z", "m");
  e.writeTable(stem + ".csv", tab);
  auto at = [&](const std::string& n) {
    return pts[std::find(names.begin(), names.end(), n) - names.begin()];
  };
  std::string segs_side, segs_front;
  auto seg = [&](const std::string& a, const std::string& b) {
    const auto pa = at(a), pb = at(b);
    segs_side += fmt::format("{},{}\n{},{}\n\n", pa[0], pa[2], pb[0], pb[2]);
    segs_front += fmt::format("{},{}\n{},{}\n\n", pa[1], pa[2], pb[1], pb[2]);
  };
  seg("trunk_top", "trunk_bottom");
  for (const char* sd : {"l_", "r_"}) {
    const std::string d = sd;
    seg("trunk_bottom", d + "hip");
    seg(d + "hip", d + "knee");
    seg(d + "knee", d + "ankle");
    seg(d + "ankle", d + "heel");
    seg(d + "heel", d + "toe");
    seg(d + "toe", d + "ankle");
  }
  // each joint's axis (at q = 0 every body is aligned with the ground frame): an arrow
  // where the axis lies in the view's plane, a ring where it points out of it
  std::string side_marks, front_marks;
  int id = 1;
  for (int j = 0; j < kNumJoints; ++j) {
    const JointInfo& ji = model.joint(j);
    const std::string sd = j < 5 ? "l_" : "r_";
    const std::string where = ji.name.find("hip") != std::string::npos    ? "hip"
                              : ji.name.find("knee") != std::string::npos ? "knee"
                                                                          : "ankle";
    const auto o = at(sd + where);
    const auto a = 0.03 * ji.axis_in_parent;
    const bool pitch = std::fabs(a[1]) > 0;
    const std::string arrow = "front head filled size 0.008,25";
    std::string& in_plane = pitch ? front_marks : side_marks;
    std::string& out_of_plane = pitch ? side_marks : front_marks;
    const double h0 = pitch ? o[1] : o[0], h1 = pitch ? o[1] + a[1] : o[0] + a[0];
    in_plane += fmt::format("set arrow {} from {},{} to {},{} {} lc rgb '{}' lw 1.8\n", id++, h0,
                            o[2], h1, o[2], arrow, pitch ? "#009E73" : "#D55E00");
    out_of_plane += fmt::format(
        "set object {} circle at {},{} size 0.006 fs empty border lc rgb '{}' lw 1.5 "
        "front\n",
        id++, pitch ? o[0] : o[1], o[2], pitch ? "#009E73" : "#D55E00");
    if (j < 5) {
      const std::string lim =
          std::isfinite(ji.upper)
              ? fmt::format("{:.0f} .. {:.0f} deg", toDeg(ji.lower), toDeg(ji.upper))
              : "no limit";
      const double dz = ji.name.find("roll") != std::string::npos ? -0.012 : 0.006;
      front_marks += fmt::format("set label {} '{} ({})' at {},{} font ',7' noenhanced front\n",
                                 id++, ji.name.substr(2), lim, o[1] + 0.045, o[2] + dz);
    }
  }
  writeTextFile(e.dataPath(stem + "-side.dat"), segs_side);
  writeTextFile(e.dataPath(stem + "-front.dat"), segs_front);
  const std::string script = fmt::format(
      "set multiplot layout 1,2 title 'the seven-link robot as built in Simbody (x "
      "forward, "
      "y left, z up): joint axes as arrows in the plane, rings out of it (pitch green, "
      "roll orange; labels for both legs)'\nunset key\nset size ratio -1\n"
      "set title 'side view (x-z)'\nset xlabel 'x [m]'\nset ylabel 'z [m]'\n"
      "set xrange [-0.1:0.1]\nset yrange [-0.01:0.3]\n{side_marks}"
      "plot {side} using 1:2 with linespoints ls 1 lw 3 pt 7 ps 0.5\n"
      "unset arrow\nunset object\nunset label\n"
      "set title 'front view (y-z)'\nset xlabel 'y [m]'\nset xrange [-0.1:0.22]\n"
      "{front_marks}plot {front} using 1:2 with linespoints ls 1 lw 3 pt 7 ps 0.5\n"
      "unset multiplot\n",
      fmt::arg("side_marks", side_marks), fmt::arg("front_marks", front_marks),
      fmt::arg("side", gpQuote(e.dataPath(stem + "-side.dat"))),
      fmt::arg("front", gpQuote(e.dataPath(stem + "-front.dat"))));
  e.render({stem, script, 10.0, 5.0});
}

void drawCpgNetwork(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  // the network, from the weight matrix the code uses
  const auto w = calcWeightMatrix(p.cpg);
  const double xs[4] = {2, 2, 8, 8}, ys[4] = {4, 1, 4, 1};  // lh lk rh rk
  CsvTable tab({"to", "from", "weight"});
  std::string objects;
  int id = 1;
  for (int i = 0; i < 4; ++i)
    objects += fmt::format(
        "set object {} circle at {},{} size 0.7 fc rgb '{}' fs transparent solid 0.25 "
        "border\nset label {} '{} NO' at {},{} center\n",
        id, xs[i], ys[i], i % 2 ? "#009E73" : "#0072B2", id,
        std::array<const char*, 4>{"left hip", "left knee", "right hip", "right knee"}[i], xs[i],
        ys[i]),
        ++id;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (w(i, j) == 0.0) continue;
      tab.addRow({double(i), double(j), w(i, j)});
      // arrow j -> i, shifted sideways so the two directions do not overlap
      double dx = xs[i] - xs[j], dy = ys[i] - ys[j];
      const double len = std::hypot(dx, dy);
      dx /= len;
      dy /= len;
      const double nx = -dy * 0.2, ny = dx * 0.2;
      const double x0 = xs[j] + 0.75 * dx + nx, y0 = ys[j] + 0.75 * dy + ny;
      const double x1 = xs[i] - 0.75 * dx + nx, y1 = ys[i] - 0.75 * dy + ny;
      objects += fmt::format(
          "set arrow {} from {},{} to {},{} nohead lw 1.5\nset object {} circle at {},{} "
          "size 0.1 fc rgb '#000000' fs solid\nset label {} '{}' at {},{} center font "
          "',8'\n",
          id, x0, y0, x1, y1, id + 100, x1, y1, id + 200, fmt::format("{:.1f}", w(i, j)),
          0.5 * (x0 + x1) + 2.2 * nx, 0.5 * (y0 + y1) + 2.2 * ny);
      ++id;
    }
  e.writeTable(stem + ".csv", tab.setUnits(findColumnUnitOrDimensionless));
  const std::string script =
      std::string(kDiagram) + "set xrange [0:10]\nset yrange [-0.3:5.2]\n" + objects +
      "set label 900 'inhibitory weights W(i, j) of eq. 1 (dot: the inhibited NO); "
      "extensors inhibit extensors, flexors flexors' at 5,-0.1 center font ',8'\n"
      "plot NaN notitle\n";
  e.render({stem, script, 6.5, 4.0});
}

void plotSnapshots(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  // snapshots within the first two steps, evenly spaced in time, each in the world frame on the
  // ground (one panel per snapshot, its view centred on the trunk)
  const auto g = calcLogGait(log, p);
  const double t_end = g.touchdowns.size() >= 2 ? g.touchdowns[1].t : 2.0;
  const int n = 9;
  const auto& t = log.col(walklog::time());
  const auto& x = log.col(walklog::trunk(walklog::kX));
  CsvTable tab({"t", "trunk_x"});
  std::vector<size_t> rows;
  for (int i = 0; i < n; ++i) {
    const double ti = t_end * i / (n - 1);
    rows.push_back(std::min<size_t>(std::lower_bound(t.begin(), t.end(), ti - 1e-9) - t.begin(),
                                    log.rows() - 1));
  }
  // every panel as wide as the robot's extent about its trunk centre over all the snapshots
  // (a margin each side), so that no foot leaves a panel and all share one scale
  std::vector<std::string> points = walklog::kTrunkPoints;
  for (int side : {kLeft, kRight})
    for (const auto& pt : walklog::kLegPoints) points.push_back(walklog::legPoint(side, pt));
  double lo = 0, hi = 0;
  for (size_t k : rows)
    for (const auto& pt : points) {
      const double dx = log.col(walklog::point(pt, 0))[k] - x[k];
      lo = std::min(lo, dx);
      hi = std::max(hi, dx);
    }
  const double margin = 0.02;  // [m]
  lo -= margin;
  hi += margin;
  std::string panels;
  for (int i = 0; i < n; ++i) {
    const size_t k = rows[size_t(i)];
    const std::string dat = fmt::format("{}-{}.dat", stem, i);
    writeTextFile(e.dataPath(dat), calcStickFigure(log, k, true));
    tab.addRow({t[k], x[k]});
    // one box of the screen per panel, all of one size (so of one scale); the first panel has
    // the z axis's label and numbers, the others share them
    const double left = 0.05, width = (0.995 - left) / n;
    panels += fmt::format(
        "set title 't = {:.2f} s' font ',8'\nset xrange [{:.4f}:{:.4f}]\nset lmargin at screen "
        "{:.4f}\nset rmargin at screen {:.4f}\n{}plot {}\n",
        t[k], x[k] + lo, x[k] + hi, left + i * width, left + (i + 0.92) * width,
        i == 0 ? "" : "unset ylabel\nset format y ''\n",
        getStickFigurePlot(gpQuote(e.dataPath(dat)), 0, false));
  }
  e.writeTable(stem + ".csv", tab);
  // the x numbers at the bottom border, below the ground, and the label below them
  const std::string script = fmt::format(
      "set multiplot title 'snapshots within the first two steps (side view, world "
      "frame; left leg blue, right orange, loaded sole points red)'\nset size ratio -1\nunset "
      "key\nset xlabel 'x [m]' font ',8' offset 0,0.3\nset ylabel 'z [m]'\n"
      "set yrange [-0.03:0.31]\nset ytics 0.1\n{}set xtics border 0.1 format '%.1f' font ',7' "
      "offset 0,0.2\nset tmargin at screen 0.80\nset bmargin at screen 0.17\n{}unset "
      "multiplot\n",
      getGroundCommands(), panels);
  e.render({stem, script, 14.0, 3.6});
}

// the package's own: when each foot is loaded, where its heel and toe are while loaded, and the
// normal forces, over the last strides of the main walk (sliding shows as a sloped thick line)
void plotFootfalls(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  const auto& t = log.col(walklog::time());
  const double t1 = t.back(), t0 = std::max(0.0, t1 - 3.0);
  namespace wl = walklog;
  std::vector<std::string> cols = {wl::time(), wl::fn(kLeft), wl::fn(kRight)};
  for (const char* sd : {"l_", "r_"})
    for (const char* pt : {"heel", "toe"})
      for (int a : {0, 2}) cols.push_back(wl::point(std::string(sd) + pt, a));
  CsvTable tab(cols);
  for (size_t k = 0; k < log.rows(); ++k) {
    if (t[k] < t0) continue;
    std::vector<double> row;
    for (const auto& c : cols) row.push_back(log.col(c)[k]);
    tab.addRow(row);
  }
  e.writeTable(stem + ".csv", tab);
  const double thr = p.analysis.contact_force;
  auto loaded = [&](int side, const std::string& pt) {  // x while the point is below the ground
    const std::string n = std::string(side == kLeft ? "l_" : "r_") + pt;
    return fmt::format("(column(\"{}\") < 0 ? column(\"{}\") : 1/0)", wl::point(n, 2),
                       wl::point(n, 0));
  };
  const std::string script = fmt::format(
      "set multiplot layout 3,1 title 'footfalls of the main walk, last 3 s (stance = normal "
      "force above {0} N)'\nset xrange [{1}:{2}]\nset key outside right font ',8'\n"
      "set ylabel 'foot'\nset ytics ('left' 1, 'right' 2)\nset yrange [0.5:2.5]\n"
      "plot {3} using \"t\":(column(\"{4}\") > {0} ? 1 : 1/0) with points pt 5 ps 0.6 lc rgb "
      "'#0072B2' title 'left stance', {3} using \"t\":(column(\"{5}\") > {0} ? 2 : 1/0) with "
      "points pt 5 ps 0.6 lc rgb '#E69F00' title 'right stance'\n"
      "set ytics auto\nset yrange [*:*]\nset ylabel 'x [m]'\n"
      "plot {3} using \"t\":{6} with lines lw 3 lc rgb '#0072B2' title 'left heel (loaded)', "
      "{3} using \"t\":{7} with lines lw 3 lc rgb '#56B4E9' title 'left toe (loaded)', "
      "{3} using \"t\":{8} with lines lw 3 lc rgb '#E69F00' title 'right heel (loaded)', "
      "{3} using \"t\":{9} with lines lw 3 lc rgb '#D55E00' title 'right toe (loaded)'\n"
      "set xlabel 'time t [s]'\nset ylabel 'normal force [N]'\n"
      "plot {3} using \"t\":\"{4}\" with lines lc rgb '#0072B2' title 'left', {3} using "
      "\"t\":\"{5}\" with lines lc rgb '#E69F00' title 'right'\nunset multiplot\n",
      num(thr), num(t0), num(t1), file, wl::fn(kLeft), wl::fn(kRight), loaded(kLeft, "heel"),
      loaded(kLeft, "toe"), loaded(kRight, "heel"), loaded(kRight, "toe"));
  e.render({stem, script, 10.0, 7.0});
}

void plotNeuralActivity(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  std::vector<std::string> cols = {walklog::time()};
  for (int o = 0; o < 4; ++o) cols.push_back(walklog::thetaHat(o));
  e.writeTable(stem + ".csv", extract(log, cols, kShowSeconds));
  std::string script = fmt::format(
      "set multiplot layout 2,1 title 'neural activities of the CPG, θ̂ = y_e - y_f "
      "(reference = {0} rad x θ̂)'\nset xrange [0:{1}]\nset ylabel 'hip NO θ̂ [-]'\n"
      "plot {2} using \"{4}\":\"{5}\" with lines ls 1 title 'left hip', '' using "
      "\"{4}\":\"{6}\" with lines ls 2 title 'right hip'\n"
      "set xlabel 'time t [s]'\nset ylabel 'knee NO θ̂ [-]'\n"
      "plot {3} using \"{4}\":\"{7}\" with lines ls 3 title 'left knee', '' using "
      "\"{4}\":\"{8}\" with lines ls 4 title 'right knee'\nunset multiplot\n",
      num(p.torque.output_scale), kShowSeconds, file, file, walklog::time(),
      walklog::thetaHat(kLeftHip), walklog::thetaHat(kRightHip), walklog::thetaHat(kLeftKnee),
      walklog::thetaHat(kRightKnee));
  e.render({stem, script, 8.0, 5.0});
}

// figures 7-12: one joint of both legs against time; torques (7-9) or angles (10-12)
void plotLeftRight(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  struct Panel {
    int joint;
    bool torque;
    const char* what;
  };
  static const std::map<std::string, Panel> kPanels = {
      {"7", {kHipPitch, true, "hip joint torques (eq. 6)"}},
      {"8", {kKnee, true, "knee joint torques (eq. 7)"}},
      {"9", {kAnklePitch, true, "ankle torques of the posture controller (eq. 10)"}},
      {"10", {kHipPitch, false, "hip joint angles (flexion > 0)"}},
      {"11", {kKnee, false, "knee joint angles (flexion > 0)"}},
      {"12", {kAnklePitch, false, "ankle joint angles (dorsiflexion > 0)"}}};
  const Panel& pn = kPanels.at(figure);
  const auto column = pn.torque ? walklog::tau : walklog::q;
  const std::string l = column(legJoint(kLeft, pn.joint)), r = column(legJoint(kRight, pn.joint));
  e.writeTable(stem + ".csv", extract(log, {walklog::time(), l, r}, kShowSeconds));
  e.render({stem,
            pn.torque ? leftRightScript(file, l, r, "torque [N m]", pn.what, 1.0,
                                        calcStartUp(log, l, r, 1.0))
                      : leftRightScript(file, l, r, "angle [deg]", pn.what, kDegPerRad),
            8.0, 5.0});
}

void plotHipPhasePortraits(const FigureContext& ctx) {
  auto& [e, p, log, stem, file, figure] = ctx;
  // hip phase portraits: the first seconds coloured by time, the last two cycles bold
  const auto& t = log.col(walklog::time());
  const double t_last = t.back();
  const auto g = calcLogGait(log, p);
  const double cycle = g.stride_period_s > 0 ? g.stride_period_s : 1.0;
  e.writeTable(stem + ".csv",
               extract(log,
                       {walklog::time(), walklog::q(kLHipPitch), walklog::qd(kLHipPitch),
                        walklog::q(kRHipPitch), walklog::qd(kRHipPitch)},
                       t_last));
  std::string script = fmt::format(
      "set multiplot layout 1,2 title 'hip phase portraits: the start (coloured by time) "
      "and the limit cycle of the last two strides (black)'\nset xlabel 'hip angle [deg]'\n"
      "set ylabel 'hip angular velocity [deg/s]'\nset cblabel 'time t [s]'\n"
      "set palette defined (0 '#fde725', 0.5 '#21918c', 1 '#440154')\nset cbrange [0:{0}]\n"
      "set key top left\n",
      num(4 * cycle));
  for (int side : {kLeft, kRight}) {
    const int j = legJoint(side, kHipPitch);
    script += fmt::format(
        "set title '{0} hip'\nplot {1} using (column(\"{2}\")*57.29578):"
        "(column(\"{6}\") <= {3} ? column(\"{5}\")*57.29578 : 1/0):\"{6}\" with "
        "lines lc palette lw 1.2 title 'start', {1} using "
        "(column(\"{2}\")*57.29578):(column(\"{6}\") >= {4} ? "
        "column(\"{5}\")*57.29578 : 1/0) with lines ls 7 lw 2.5 title "
        "'last two strides', '+' using ({7}):(0) every ::0::0 with points pt 7 ps 1.2 lc "
        "rgb '#D55E00' title 'standing posture (start)'\n",
        side == kLeft ? "left" : "right", file, walklog::q(j), num(4 * cycle),
        num(t_last - 2 * cycle), walklog::qd(j), walklog::time(), num(p.init.hip_pitch * 57.29578));
  }
  script += "unset multiplot\n";
  e.render({stem, script, 10.0, 4.6});
}

void drawWalkAnimation(const FigureContext& ctx) {
  // side and front view, following the trunk (plot/walk_animation.hpp)
  auto& [e, p, log, stem, file, figure] = ctx;
  AnimationOptions ao;
  ao.t_max = e.quick ? 0.5 : 8.0;
  const auto times = renderWalkAnimation(log, e.fig_dir, e.data_dir, stem, ao);
  CsvTable tab({"frame", "t"});
  for (size_t i = 0; i < times.size(); ++i) tab.addRow({double(i), times[i]});
  e.writeTable(stem + ".csv", tab.setUnits(findColumnUnitOrDimensionless));
  e.say(fmt::format("animation {} ({} frames)", (e.fig_dir / (stem + ".gif")).string(),
                    times.size()));
}

// One entry per figure, in the paper's order, then the package's own: its id (--figure), output
// stem, whether it reads the main walk, and its function. `--list` prints it; the build makes
// the Makefile's rules and the per-figure ctests from that list.
struct PaperFigure {
  std::string id, stem;
  bool needs_walk;
  void (*make)(const FigureContext&);
};

const std::vector<PaperFigure>& paperFigures() {
  static const std::vector<PaperFigure> figures = {
      {"1", "fig01-neural-oscillator", false, drawOscillator},
      {"2", "fig02-single-joint", false, drawSingleJoint},
      {"3", "fig03-robot-structure", false, drawRobotStructure},
      {"4", "fig04-cpg-network", false, drawCpgNetwork},
      {"5", "fig05-snapshots", true, plotSnapshots},
      {"6", "fig06-neural-activity", true, plotNeuralActivity},
      {"7", "fig07-hip-torques", true, plotLeftRight},
      {"8", "fig08-knee-torques", true, plotLeftRight},
      {"9", "fig09-ankle-torques", true, plotLeftRight},
      {"10", "fig10-hip-angles", true, plotLeftRight},
      {"11", "fig11-knee-angles", true, plotLeftRight},
      {"12", "fig12-ankle-angles", true, plotLeftRight},
      {"13", "fig13-hip-phase-portraits", true, plotHipPhasePortraits},
      {"footfalls", "walk-footfalls", true, plotFootfalls},
      {"animation", "walk-animation", true, drawWalkAnimation},
  };
  return figures;
}

const PaperFigure& findFigure(const std::string& id) {
  for (const auto& f : paperFigures())
    if (f.id == id) return f;
  throw ParamError(fmt::format("--figure {}: no such figure", id));
}

// the file a figure ends in: figures/<stem>.png, or .gif for the animation
std::string outputName(const PaperFigure& f) {
  return "figures/" + f.stem + (f.id == "animation" ? ".gif" : ".png");
}

// --list: "<id> <output file>", and " walk" for a figure drawn from the main walk
std::vector<std::string> listFigures() {
  std::vector<std::string> lines;
  for (const auto& f : paperFigures())
    lines.push_back(f.id + " " + outputName(f) + (f.needs_walk ? " walk" : ""));
  return lines;
}

}  // namespace

int main(int argc, char** argv) {
  std::string figure, walk_file = "data/walk.csv";
  return runExperiment(
      argc, argv, "paper_figures", "the figures of the paper, regenerated",
      [&](CLI::App& app) {
        app.add_option("--figure", figure, "1 .. 13, footfalls or animation")
            ->check(CLI::IsMember([] {
              std::vector<std::string> k;
              for (const auto& f : paperFigures()) k.push_back(f.id);
              return k;
            }()));
        app.add_option("--walk", walk_file, "log of the main walk (cpgwalk walk --out)")
            ->capture_default_str();
      },
      [&](Experiment& e) {
        if (figure.empty()) throw ParamError("--figure is required (or --list)");
        const PaperFigure& f = findFigure(figure);
        const fs::path data = e.dataPath(f.stem + ".csv");
        DataTable log;
        if (f.needs_walk) {
          declareRunInput(walk_file, "--walk");
          declareRunInput(sidecarPath(walk_file), "the sidecar of --walk");
          log = DataTable::read(walk_file);
          // a walk's figure is drawn with, and its sidecar records, the parameters of that walk
          // (its own sidecar, when it has one) rather than this program's
          const fs::path side = sidecarPath(walk_file);
          if (fs::exists(side)) e.params = loadParams(side.string());
        }
        f.make({e, e.params, log, f.stem, gpQuote(data), figure});
      },
      {"print every figure: its id, its output file and, when it is drawn from the main walk, "
       "'walk' (one figure per line), then exit",
       listFigures});
}
