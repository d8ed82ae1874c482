#include "gait/gait.hpp"

#include <algorithm>
#include <cmath>

#include "io/table.hpp"
#include "io/walk_log.hpp"

namespace cpgwalk {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::vector<GaitSample> calcGaitSamplesFromLog(const DataTable& log) {
  namespace wl = walklog;
  const auto& t = log.col(wl::time());
  std::array<const std::vector<double>*, wl::kNumTrunkCoords> trunk{};
  for (int c = 0; c < wl::kNumTrunkCoords; ++c) trunk[c] = &log.col(wl::trunk(wl::TrunkCoord(c)));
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
                   {log.col(wl::slip(kLeft))[k], log.col(wl::slip(kRight))[k]}});
  }
  return out;
}

GaitOptions calcGaitOptions(const Params& p) {
  return {p.ankle.contact_force, calcTotalMass(p.body), p.sim.gravity,
          p.analysis.min_swing,  p.analysis.min_stance, p.analysis.stride_tolerance};
}

GaitSummary calcGaitSummary(const std::vector<GaitSample>& samples, const GaitOptions& o) {
  const double contact_force = o.contact_force, total_mass = o.total_mass, gravity = o.gravity;
  const double min_swing = o.min_swing, min_stance = o.min_stance;
  const double stride_tolerance = o.stride_tolerance;
  GaitSummary g;
  if (samples.size() < 2) return g;
  const GaitSample &first = samples.front(), &last = samples.back();
  g.distance_m = last.x - first.x;
  g.lateral_drift_m = std::fabs(last.y - first.y);

  // second half
  const double t_mid = first.t + 0.5 * (last.t - first.t);
  const auto mid = std::lower_bound(samples.begin(), samples.end(), t_mid,
                                    [](const GaitSample& s, double t) { return s.t < t; });
  if (mid != samples.end() && last.t > mid->t) g.speed_mps = (last.x - mid->x) / (last.t - mid->t);

  // contact intervals per foot: contacts shorter than min_stance are dropped (a scuff of the
  // swing foot is no step), then gaps shorter than min_swing are closed (a bounce is no swing)
  size_t flight = 0, dbl = 0;
  for (int side = 0; side < 2; ++side) {
    std::vector<std::pair<double, double>> spans;
    bool was_on = false;
    for (const GaitSample& s : samples) {
      const bool on = s.fn[side] > contact_force;
      if (on && !was_on) spans.push_back({s.t, s.t});
      if (on) spans.back().second = s.t;
      was_on = on;
    }
    // scuffs first: contacts shorter than min_stance (but the stance at t = 0 is kept)
    std::vector<std::pair<double, double>> kept, merged;
    for (const auto& sp : spans)
      if (sp.second - sp.first >= min_stance || sp.first <= first.t) kept.push_back(sp);
    // then bounces: gaps shorter than min_swing are closed
    for (const auto& sp : kept) {
      if (!merged.empty() && sp.first - merged.back().second < min_swing)
        merged.back().second = sp.second;
      else
        merged.push_back(sp);
    }
    double last_touch = -1.0;
    for (const auto& sp : merged) {
      if (sp.first <= first.t) {  // standing at the start: not a step
        last_touch = -1.0;
        continue;
      }
      g.touchdowns.push_back({sp.first, side, last_touch >= 0 ? sp.first - last_touch : 0.0});
      last_touch = sp.first;
    }
  }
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
  g.stride_period_s = median(late);
  if (g.stride_period_s > 0) {
    // the first step from which on every stride period is within 2 % of the final value
    int k_ok = -1;
    for (int k = int(g.touchdowns.size()) - 1; k >= 0; --k) {
      const double p = g.touchdowns[k].stride_period;
      if (p <= 0) break;  // the first touchdown of a foot has no period
      if (std::fabs(p / g.stride_period_s - 1) > stride_tolerance) break;
      k_ok = k;
    }
    // steps are numbered from 1
    g.entrainment_step = k_ok >= 0 ? k_ok + 1 : -1;
  }
  return g;
}

}  // namespace cpgwalk

namespace cpgwalk {

WalkVerdict calcWalkVerdict(const GaitSummary& g, bool completed, const WalkCriteria& c) {
  WalkVerdict v;
  v.completed = completed;
  v.fast_enough = g.speed_mps >= c.min_speed_mps;
  v.no_flight = g.flight_fraction < c.max_flight_fraction;
  v.straight = g.distance_m > 0 && g.lateral_drift_m < c.max_drift_ratio * g.distance_m;
  v.upright = g.max_abs_roll_rad * 180 / M_PI < c.max_roll_deg;
  v.steps = std::min(g.swing_fraction[0], g.swing_fraction[1]) >= c.min_swing_fraction;
  return v;
}

double calcWalkScore(const GaitSummary& g, bool completed, double t_end, double duration,
                     const WalkCriteria& c) {
  if (!completed) return std::min(t_end / duration, 0.999);
  double pen = 0.0;
  pen += std::max(0.0, c.min_speed_mps - g.speed_mps) / c.min_speed_mps;
  pen += g.flight_fraction / c.max_flight_fraction;
  pen += g.distance_m > 0 ? std::max(0.0, g.lateral_drift_m / g.distance_m - c.max_drift_ratio) /
                                c.max_drift_ratio
                          : 1.0;
  pen += std::max(0.0, g.max_abs_roll_rad * 180 / M_PI - c.max_roll_deg) / c.max_roll_deg;
  pen += 0.2 * std::max(0.0, g.max_abs_pitch_rad * 180 / M_PI - 15.0) / 15.0;
  pen += std::max(0.0, c.min_swing_fraction - std::min(g.swing_fraction[0], g.swing_fraction[1])) /
         c.min_swing_fraction;
  if (pen > 0) return 1.0 + 1.0 / (1.0 + pen);
  // a clean walk: prefer margin over the speed threshold (up to twice it), an upright trunk and
  // less sliding (not a criterion, see WalkCriteria)
  const double speed_margin = std::clamp(g.speed_mps / c.min_speed_mps - 1.0, 0.0, 1.0);
  const double pitch_margin = std::clamp(1.0 - g.max_abs_pitch_rad * 180 / M_PI / 30.0, 0.0, 1.0);
  const double slip_margin = std::clamp(1.0 - g.slip_distance_m / g.distance_m, 0.0, 1.0);
  return 2.0 + 0.5 * speed_margin + 0.25 * pitch_margin + 0.25 * slip_margin;
}

}  // namespace cpgwalk
