#include "report/limit_use.hpp"

#include <algorithm>
#include <cmath>

#include "params/units.hpp"
#include "report/log_access.hpp"
#include "robot/walk_log.hpp"

namespace cpgwalk {

LimitUse calcLimitUse(const DataTable& log, const LimitParams& paper, double output_scale) {
  LimitUse u;
  const auto& t = getLogColumn(log, walklog::time());
  if (t.size() < 2) return u;
  const double dt = t[1] - t[0], near = toRad(kNearLimitDeg), deg = kDegPerRad;
  std::vector<bool> engaged(t.size(), false), stopped(t.size(), false);
  for (int side : {kLeft, kRight}) {
    const auto& hip = getLogColumn(log, walklog::q(legJoint(side, 0)));
    const auto& knee = getLogColumn(log, walklog::q(legJoint(side, 2)));
    const auto& hat_h = getLogColumn(log, walklog::thetaHat(side == kLeft ? kLeftHip : kRightHip));
    const auto& hat_k =
        getLogColumn(log, walklog::thetaHat(side == kLeft ? kLeftKnee : kRightKnee));
    for (size_t k = 0; k < t.size(); ++k) {
      u.max_abs_hip_deg = std::max(u.max_abs_hip_deg, std::fabs(hip[k]) * deg);
      u.max_knee_deg = std::max(u.max_knee_deg, knee[k] * deg);
      u.min_knee_deg = std::min(u.min_knee_deg, knee[k] * deg);
      const double ref_h = output_scale * hat_h[k], ref_k = output_scale * hat_k[k];
      if (std::fabs(ref_h) > paper.hip || ref_k > paper.knee ||
          std::fabs(hip[k]) >= paper.hip - near || knee[k] >= paper.knee - near)
        engaged[k] = true;
      if (knee[k] < paper.knee_min) stopped[k] = true;
    }
  }
  u.t_at_limit_s = dt * double(std::count(engaged.begin(), engaged.end(), true));
  u.t_knee_stop_s = dt * double(std::count(stopped.begin(), stopped.end(), true));
  return u;
}

}  // namespace cpgwalk
