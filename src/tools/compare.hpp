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

// The table: how each walk ended (its sidecar's outcome), then the measures of
// gait/measures.hpp with their units; a value that cannot be taken (NaN: no stride period, no
// entrainment) is "-", as is any difference or ratio with it.
std::string formatGaitComparison(const RunLog& a, const GaitSummary& ga, const RunSidecar& sa,
                                 const RunLog& b, const GaitSummary& gb, const RunSidecar& sb);

// a number with `decimals` decimals, "-" when it is not finite
std::string formatMissing(double v, int decimals);
// "+12.3 %" for b / a - 1; "-" when either is missing or a is 0
std::string formatRelativeChange(double a, double b);

}  // namespace cpgwalk
