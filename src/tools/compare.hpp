#pragma once
// Two walks side by side: the gait summary of each (src/gait), the difference and the
// relative difference, as a plain-text table for `cpgwalk compare`.

#include <string>

#include "gait/gait.hpp"
#include "params/params.hpp"
#include "tools/run_log.hpp"

namespace cpgwalk {

// The gait summary of a walk log, measured with the parameters p (the run's own, from its
// sidecar, where it has one).
GaitSummary calcGaitFromLog(const RunLog& log, const Params& p);

// The parameters a log was made with: its sidecar "<stem>.params.toml" if it exists and
// loads, else `fallback`.
Params loadRunParams(const RunLog& log, const Params& fallback);

std::string formatGaitComparison(const RunLog& a, const GaitSummary& ga, const RunLog& b,
                                 const GaitSummary& gb);

}  // namespace cpgwalk
