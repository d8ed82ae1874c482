#pragma once
// The period of a gait: from its steps when it steps cleanly, and from the rhythm of its CPG.
//
// A gait steps cleanly when, over the later half of its touchdowns, the feet alternate (left,
// right, left, ...) and every stride period is within analysis.stride_spread of their median.
// A gait that does not (a foot that touches down twice per CPG cycle, a shuffle) has no stride
// period: calcSteppingGait clears its stride_period_s (NaN) and entrainment_step (-1) rather than
// report a median of unrelated contacts. The rhythm period is measured on a signal instead (the
// hip NO output): the median time between its upward zero crossings over the second half.

#include <vector>

#include "gait/gait.hpp"

namespace cpgwalk {

// the summary's stride period if the gait steps cleanly, else NaN [s]
double calcCleanStridePeriod(const GaitSummary& g, double spread);

// the summary with stride_period_s = NaN and entrainment_step = -1 unless it steps cleanly
GaitSummary calcSteppingGait(GaitSummary g, double spread);

// the gait summary of a walk log with parameters p, stepping checked as above: the one way
// readers of a log (claims, figures, compare, exercises) measure its gait
GaitSummary calcLogGait(const DataTable& log, const Params& p);

// median period of the upward zero crossings of x(t) over the second half; NaN if fewer than
// three crossings there [s]
double calcRhythmPeriod(const std::vector<double>& t, const std::vector<double>& x);

}  // namespace cpgwalk
