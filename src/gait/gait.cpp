#include "gait/gait.hpp"

#include <algorithm>
#include <cmath>

#include "gait/stats.hpp"
#include "io/table.hpp"
#include "params/params.hpp"
#include "robot/walk_log.hpp"

namespace cpgwalk {

std::vector<GaitSample> calcGaitSamplesFromLog(const DataTable& log) {
  namespace wl = walklog;
  const auto& t = log.col(wl::time());
  std::array<const std::vector<double>*, wl::kNumTrunkCoords> trunk{};
  for (int c = 0; c < wl::kNumTrunkCoords; ++c) trunk[c] = &log.col(wl::trunk(wl::TrunkCoord(c)));
  std::array<const std::vector<double>*, 2> ankle_x{}, ankle_y{};  // the feet's positions
  for (int side : {kLeft, kRight}) {
    const std::string ankle = std::string(side == kLeft ? "l_" : "r_") + "ankle";
    ankle_x[side] = &log.col(wl::point(ankle, 0));
    ankle_y[side] = &log.col(wl::point(ankle, 1));
  }
  std::vector<GaitSample> out;
  out.reserve(log.rows());
  for (size_t k = 0; k < log.rows(); ++k) {
    double power = 0.0;
    for (int j = 0; j < kNumJoints; ++j)
      power += std::fabs(log.col(wl::tau(j))[k] * log.col(wl::qd(j))[k]);
    out.push_back({t[k],
                   (*trunk[wl::kX])[k],
                   (*trunk[wl::kY])[k],
                   (*trunk[wl::kZ])[k],
                   (*trunk[wl::kPitch])[k],
                   (*trunk[wl::kRoll])[k],
                   {log.col(wl::fn(kLeft))[k], log.col(wl::fn(kRight))[k]},
                   power,
                   {log.col(wl::slip(kLeft))[k], log.col(wl::slip(kRight))[k]},
                   {log.col(wl::soleHeight(kLeft))[k], log.col(wl::soleHeight(kRight))[k]},
                   {(*ankle_x[kLeft])[k], (*ankle_x[kRight])[k]},
                   {(*ankle_y[kLeft])[k], (*ankle_y[kRight])[k]},
                   {log.col(wl::slide(kLeft))[k], log.col(wl::slide(kRight))[k]}});
  }
  return out;
}

const std::vector<std::string>& getGaitSampleColumns() {
  namespace wl = walklog;
  static const std::vector<std::string> cols = {wl::time(),
                                                wl::trunk(wl::kX),
                                                wl::trunk(wl::kY),
                                                wl::trunk(wl::kZ),
                                                wl::trunk(wl::kPitch),
                                                wl::trunk(wl::kRoll),
                                                wl::fn(kLeft),
                                                wl::fn(kRight),
                                                "power_w",
                                                wl::slip(kLeft),
                                                wl::slip(kRight),
                                                wl::soleHeight(kLeft),
                                                wl::soleHeight(kRight),
                                                wl::point("l_ankle", 0),
                                                wl::point("r_ankle", 0),
                                                wl::point("l_ankle", 1),
                                                wl::point("r_ankle", 1),
                                                wl::slide(kLeft),
                                                wl::slide(kRight)};
  return cols;
}

CsvTable calcGaitSampleTable(const std::vector<GaitSample>& samples) {
  CsvTable t(getGaitSampleColumns());
  t.setUnits(walklog::unit).setUnit("power_w", "W");
  t.reserveRows(samples.size());
  for (const GaitSample& s : samples)
    t.addRow({s.t, s.x, s.y, s.z, s.pitch, s.roll, s.fn[0], s.fn[1], s.power, s.slip[0], s.slip[1],
              s.sole_z[0], s.sole_z[1], s.foot_x[0], s.foot_x[1], s.foot_y[0], s.foot_y[1],
              s.slide[0], s.slide[1]});
  return t;
}

std::vector<GaitSample> readGaitSampleTable(const DataTable& table) {
  std::vector<const std::vector<double>*> c;
  for (const auto& name : getGaitSampleColumns()) c.push_back(&table.col(name));
  std::vector<GaitSample> out(table.rows());
  for (size_t k = 0; k < out.size(); ++k) {
    auto v = [&](size_t i) { return (*c[i])[k]; };
    out[k] = {v(0),           v(1),           v(2),          v(3),          v(4),
              v(5),           {v(6), v(7)},   v(8),          {v(9), v(10)}, {v(11), v(12)},
              {v(13), v(14)}, {v(15), v(16)}, {v(17), v(18)}};
  }
  return out;
}

GaitOptions calcGaitOptions(const Params& p) {
  GaitOptions o;
  o.footfall = {p.analysis.contact_force, p.analysis.min_swing, p.analysis.min_stance,
                p.analysis.max_gap};
  o.total_mass = calcTotalMass(p.body);
  o.gravity = p.sim.gravity;
  o.stride_tolerance = p.analysis.stride_tolerance;
  return o;
}

GaitSummary calcGaitSummary(const std::vector<GaitSample>& samples, const GaitOptions& o) {
  const double total_mass = o.total_mass, gravity = o.gravity;
  GaitSummary g;
  if (samples.size() < 2) return g;
  const GaitSample &first = samples.front(), &last = samples.back();
  g.distance_m = last.x - first.x;
  g.lateral_drift_m = std::fabs(last.y - first.y);

  // second half
  const double t_mid = first.t + 0.5 * (last.t - first.t);
  const auto mid = std::lower_bound(samples.begin(), samples.end(), t_mid,
                                    [](const GaitSample& s, double t) { return s.t < t; });
  if (mid != samples.end() && last.t > mid->t) {
    g.speed_mps = (last.x - mid->x) / (last.t - mid->t);
    g.half_distance_m = last.x - mid->x;
    g.half_drift_m = std::fabs(last.y - mid->y);
  }

  // stances and swings per foot (footfall.hpp); a touchdown is the start of a stance that is
  // not a scuff and not the stance the feet start in
  size_t flight = 0, dbl = 0;
  for (int side = 0; side < 2; ++side) {
    g.feet[side] = calcFootGait(samples, side, o.footfall);
    double last_touch = -1.0;
    for (const Stance& st : g.feet[side].stances) {
      if (st.scuff) continue;
      if (st.t_on <= first.t) continue;
      g.touchdowns.push_back({st.t_on, side, last_touch >= 0 ? st.t_on - last_touch : 0.0});
      last_touch = st.t_on;
    }
  }
  g.footfall = calcFootfallSummary(g.feet, t_mid);
  const double contact_force = o.footfall.contact_force;
  std::sort(g.touchdowns.begin(), g.touchdowns.end(),
            [](const Touchdown& a, const Touchdown& b) { return a.t < b.t; });
  for (size_t k = 0; k < samples.size(); ++k) {
    const GaitSample& s = samples[k];
    const bool l = s.fn[0] > contact_force, r = s.fn[1] > contact_force;
    flight += !l && !r;
    dbl += l && r;
    g.swing_fraction[0] += !l;
    g.swing_fraction[1] += !r;
    if (k > 0) {  // sliding weighted by the share of the body weight each foot carries
      const double dt = s.t - samples[k - 1].t, weight = total_mass * gravity;
      g.slip_distance_m += dt * (s.fn[0] * s.slip[0] + s.fn[1] * s.slip[1]) / weight;
    }
    g.max_abs_roll_rad = std::max(g.max_abs_roll_rad, std::fabs(s.roll));
    g.max_abs_pitch_rad = std::max(g.max_abs_pitch_rad, std::fabs(s.pitch));
    if (k > 0)
      g.mechanical_work_j += 0.5 * (s.power + samples[k - 1].power) * (s.t - samples[k - 1].t);
  }
  g.flight_fraction = double(flight) / samples.size();
  for (double& f : g.swing_fraction) f /= samples.size();
  g.double_support_fraction = double(dbl) / samples.size();
  g.steps = int(g.touchdowns.size());
  if (g.distance_m > 0)
    g.cost_of_transport = g.mechanical_work_j / (total_mass * gravity * g.distance_m);

  std::vector<double> late;
  for (const auto& td : g.touchdowns)
    if (td.t >= t_mid && td.stride_period > 0) late.push_back(td.stride_period);
  g.stride_period_s = late.empty() ? 0.0 : calcMedian(late);
  if (g.stride_period_s > 0) {
    // the first step from which on every stride period is within 2 % of the final value
    int k_ok = -1;
    for (int k = int(g.touchdowns.size()) - 1; k >= 0; --k) {
      const double p = g.touchdowns[k].stride_period;
      if (p <= 0) break;  // the first touchdown of a foot has no period
      if (std::fabs(p / g.stride_period_s - 1) > o.stride_tolerance) break;
      k_ok = k;
    }
    // steps are numbered from 1
    g.entrainment_step = k_ok >= 0 ? k_ok + 1 : -1;
  }
  return g;
}

}  // namespace cpgwalk
