#pragma once
// How far the claims' verdicts hold when the analysis's thresholds move.

#include <string>
#include <vector>

#include "report/claims.hpp"

namespace cpgwalk {

// every verdict recomputed with each analysis threshold (analysis.contact_force, max_gap,
// min_swing, min_stance, stride_tolerance) at -25, -12.5, +12.5, +25 % (the main walk re-analysed;
// the variant walks as run); fills Claim::robustness: "holds" or where it flips
void calcRobustness(const ClaimContext& ctx, std::vector<Claim>& claims);
// what calcRobustness moves: these analysis thresholds, by these fractions (outward on each side)
inline const std::vector<std::string> kRobustKeys = {"analysis.contact_force",
                                                     "analysis.max_gap",
                                                     "analysis.min_swing",
                                                     "analysis.min_stance",
                                                     "analysis.stride_tolerance",
                                                     "analysis.entrain_period_tolerance",
                                                     "analysis.entrain_phase_tolerance"};
inline constexpr double kRobustSteps[] = {-0.125, -0.25, 0.125, 0.25};

}  // namespace cpgwalk
