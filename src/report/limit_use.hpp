#pragma once
// How much a walk used the paper's joint limits (Sec. III-E: hip +-30 deg, knee 50 deg), from
// its log: the largest angles reached, and how long the limits were engaged, i.e. the CPG asked
// for a reference beyond them (output_scale x theta_hat outside the range) or a joint was within
// kNearLimitDeg of a limit or past it. The knee's hyperextension stop (limits.knee_min, cpgwalk's,
// not the paper's) is counted apart.

#include "io/table.hpp"
#include "params/params.hpp"

namespace cpgwalk {

inline constexpr double kNearLimitDeg = 0.5;  // [deg] chosen: "at the limit"

struct LimitUse {
  double max_abs_hip_deg = 0.0;  // largest |hip pitch| [deg]
  double max_knee_deg = 0.0;     // largest knee flexion [deg]
  double min_knee_deg = 0.0;     // smallest knee angle (< 0: hyperextended) [deg]
  double t_at_limit_s = 0.0;     // time the paper's limits were engaged [s]
  double t_knee_stop_s = 0.0;    // time a knee was past the hyperextension stop [s]
};

// `paper` gives the limits measured against (the parameter file's, as printed), `output_scale`
// the scale of the walk's references
LimitUse calcLimitUse(const DataTable& log, const LimitParams& paper, double output_scale);

}  // namespace cpgwalk
