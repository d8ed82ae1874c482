#include "gait/criteria.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "params/units.hpp"

namespace cpgwalk {

namespace {

constexpr double kDeg = kDegPerRad;  // [deg/rad]

// NaN-safe: a measure that could not be taken fails its check
CriterionCheck atLeast(std::string name, double x, double lo, const std::string& fmt_text) {
  return {name, x, lo, std::isfinite(x) && x >= lo, fmt::format(fmt_text, x, lo)};
}
CriterionCheck below(std::string name, double x, double hi, const std::string& fmt_text) {
  return {name, x, hi, std::isfinite(x) && x < hi, fmt::format(fmt_text, x, hi)};
}

}  // namespace

WalkCriteria calcRobustCriteria(const WalkCriteria& c) {
  WalkCriteria r = c;
  r.max_slide_ratio = c.robust_slide_ratio;
  return r;
}

bool isRobustnessFriction(const Params& p) {
  static const double file_mu = defaultParams().ground.mu;
  const auto& mus = p.criteria.robust_mu;
  return p.ground.mu != file_mu && std::find(mus.begin(), mus.end(), p.ground.mu) != mus.end();
}

WalkCriteria calcJudgingCriteria(const Params& p) {
  return isRobustnessFriction(p) ? calcRobustCriteria(p.criteria) : p.criteria;
}

bool WalkVerdict::walks() const {
  return completed &&
         std::all_of(checks.begin(), checks.end(), [](const CriterionCheck& c) { return c.pass; });
}

bool WalkVerdict::passes(const std::string& name) const {
  for (const auto& c : checks)
    if (c.name == name) return c.pass;
  return false;
}

std::string WalkVerdict::failed() const {
  std::string out = completed ? "" : "completed";
  for (const auto& c : checks)
    if (!c.pass) out += (out.empty() ? "" : ", ") + c.name;
  return out;
}

WalkVerdict calcWalkVerdict(const GaitSummary& g, bool completed, const WalkCriteria& c) {
  WalkVerdict v;
  v.completed = completed;
  const FootfallSummary& f = g.footfall;
  const double drift = g.half_distance_m > 0 ? g.half_drift_m / g.half_distance_m : std::nan("");
  const double slide = f.stride_length > 0 ? f.slide_p90 / f.stride_length : std::nan("");
  v.checks = {
      atLeast("speed", g.speed_mps, c.min_speed_mps, "speed {:.3f} m/s >= {} m/s"),
      below("flight", 100 * g.flight_fraction, 100 * c.max_flight_fraction,
            "flight {:.2f} % < {} %"),
      below("drift", 100 * drift, 100 * c.max_drift_ratio, "drift {:.1f} % of the distance < {} %"),
      below("roll", g.max_abs_roll_rad * kDeg, c.max_roll * kDeg,
            "max roll {:.1f} deg < {:.3g} deg"),
      atLeast("stances", f.stances, c.min_stances, "{:.0f} stances >= {}"),
      {"planted", double(f.hops + f.scuffs), 0.0, f.stances > 0 && f.hops == 0 && f.scuffs == 0,
       fmt::format(
           "{} in-stance hops (gaps > analysis.max_gap, longest {:.0f} ms), {} scuffs: none "
           "allowed",
           f.hops, 1000 * f.longest_gap, f.scuffs)},
      // at most the limit: below() is strict, so the limit is widened by round-off only
      below("slide", 100 * slide, 100 * c.max_slide_ratio * (1 + 1e-12),
            "slide {:.1f} % of the stride (90th percentile) <= {:.3g} %"),
      atLeast("clearance", 1000 * f.clearance_p10, 1000 * c.min_clearance_m,
              "swing clearance {:.1f} mm (10th percentile) >= {} mm"),
  };
  return v;
}

WalkVerdict calcPaperWalkVerdict(const GaitSummary& g, bool completed, const WalkCriteria& c) {
  WalkVerdict v;
  v.completed = completed;
  const bool alternates = std::isfinite(g.stride_period_s) && g.stride_period_s > 0;
  const FootfallSummary& f = g.footfall;
  const double slide = f.step_length > 0 ? f.slide_p90 / f.step_length : std::nan("");
  const double hops = f.stances > 0 ? double(f.hops) / f.stances : std::nan("");
  const double scuffs = f.stances > 0 ? double(f.scuffs) / f.stances : std::nan("");
  v.checks = {
      atLeast("speed", g.speed_mps, c.paper_min_speed_mps, "speed {:.3f} m/s >= {} m/s"),
      below("flight", 100 * g.flight_fraction, 100 * c.max_flight_fraction,
            "flight {:.2f} % < {} %"),
      atLeast("stances", g.footfall.stances, c.min_stances, "{:.0f} stances >= {}"),
      {"alternates", double(alternates), 1.0, alternates,
       alternates ? std::string("steps alternately")
                  : std::string("does not step alternately (no clean stride period)")},
      atLeast("lifts", 1000 * g.footfall.clearance_p10, 1000 * c.paper_min_clearance_m,
              "swing clearance {:.1f} mm (10th percentile) >= {} mm"),
      // at most the limits: below() is strict, so each limit is widened by round-off only
      below("no skate", 100 * slide, 100 * c.paper_max_slide_ratio * (1 + 1e-12),
            "slide {:.1f} % of a step per stance (90th percentile) <= {:.3g} %"),
      below("no hops", hops, c.paper_max_hops * (1 + 1e-12),
            "{:.2f} in-stance hops per stance <= {:.3g}"),
      below("no drag", scuffs, c.paper_max_scuffs * (1 + 1e-12),
            "{:.2f} swing-foot touches (scuffs) per stance <= {:.3g}"),
  };
  return v;
}

namespace {

// the shortfall of each failed check relative to its threshold (checks against 0 count 1 per
// unit, a measure that could not be taken 1), each at most 5
double calcShortfall(const WalkVerdict& v) {
  double pen = 0.0;
  for (const auto& k : v.checks) {
    if (k.pass) continue;
    if (!std::isfinite(k.measured)) {
      pen += 1.0;
      continue;
    }
    const double scale = k.threshold != 0 ? std::fabs(k.threshold) : 1.0;
    pen += std::min(5.0, std::fabs(k.measured - k.threshold) / scale);
  }
  return pen;
}

// in [0, 1]: speed, slide and clearance margins of a walk that meets the criteria
double calcMargins(const GaitSummary& g, const WalkCriteria& c) {
  const FootfallSummary& f = g.footfall;
  const double speed_margin = std::clamp(g.speed_mps / c.min_speed_mps - 1.0, 0.0, 1.0);
  const double slide_margin =
      std::clamp(1.0 - f.slide_p90 / f.stride_length / c.max_slide_ratio, 0.0, 1.0);
  const double clear_margin = std::clamp(f.clearance_p10 / c.min_clearance_m - 1.0, 0.0, 1.0);
  return 0.5 * speed_margin + 0.25 * slide_margin + 0.25 * clear_margin;
}

}  // namespace

double calcLadderScore(const GaitSummary& g, bool completed, double t_end, double duration,
                       const WalkCriteria& c) {
  if (!completed) return std::min(t_end / duration, 0.999);
  const WalkVerdict paper = calcPaperWalkVerdict(g, completed, c);
  if (!paper.walks()) return 1.0 + 1.0 / (1.0 + std::max(calcShortfall(paper), 1e-9));
  const WalkVerdict planted = calcWalkVerdict(g, completed, c);
  if (!planted.walks()) return 2.0 + 1.0 / (1.0 + std::max(calcShortfall(planted), 1e-9));
  return 3.0 + calcMargins(g, c);
}

double calcRobustLadderScore(double score, int passed, int total) {
  if (score < 3.0 || passed >= total) return score;
  return 2.95 + 0.04 * double(passed) / double(std::max(total, 1));
}

int getLadderLevel(double score) {
  return score < 1.0 ? 0 : score < 2.0 ? 1 : score < 3.0 ? 2 : 3;
}

double calcWalkScore(const GaitSummary& g, bool completed, double t_end, double duration,
                     const WalkCriteria& c) {
  if (!completed) return std::min(t_end / duration, 0.999);
  const WalkVerdict v = calcWalkVerdict(g, completed, c);
  const double pen = calcShortfall(v);
  if (pen > 0) return 1.0 + 1.0 / (1.0 + pen);
  const FootfallSummary& f = g.footfall;
  const double speed_margin = std::clamp(g.speed_mps / c.min_speed_mps - 1.0, 0.0, 1.0);
  const double slide_margin =
      std::clamp(1.0 - f.slide_p90 / f.stride_length / c.max_slide_ratio, 0.0, 1.0);
  const double clear_margin = std::clamp(f.clearance_p10 / c.min_clearance_m - 1.0, 0.0, 1.0);
  return 2.0 + 0.5 * speed_margin + 0.25 * slide_margin + 0.25 * clear_margin;
}

}  // namespace cpgwalk
