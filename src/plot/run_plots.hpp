#pragma once
// Figures of any run's log, for `cpgwalk plot` and `cpgwalk compare`: columns against time
// (or against another column: an x-y plot, a phase portrait), and two runs overlaid.

#include <cmath>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "tools/run_log.hpp"

namespace cpgwalk {

// the rows of a run a plot shows: t in [from, to] (either NaN: that side open) [s]
struct TimeWindow {
  double from = NAN, to = NAN;
  bool open() const { return !(from == from) && !(to == to); }
};
// throws ParamError ("--from" / "--to" named) unless from < to and the window holds some of
// the log's rows
void checkTimeWindow(const TimeWindow& w, const RunLog& log);

// Columns of `log` against x_column ("t": a time series), titled by the run (its outcome and
// the parameters it changed: calcRunTitle), each axis labelled with its columns' units (the
// sidecar's, else the package's units table), the legend below. Throws OutputError naming the
// log and a missing column. With a window only its rows are drawn (a time series' x range is
// the window).
Figure makeColumnsFigure(const RunLog& log, const RunSidecar& side,
                         const std::vector<std::string>& columns, const std::string& x_column,
                         const std::string& stem, const TimeWindow& window = {});

// The same columns of two runs overlaid, one panel per column (a solid, b dashed), with units
// on the axes and the legend right of each panel.
Figure makeOverlayFigure(const RunLog& a, const RunSidecar& sa, const RunLog& b,
                         const RunSidecar& sb, const std::vector<std::string>& columns,
                         const std::string& stem);

// the columns `cpgwalk compare` overlays by default
std::vector<std::string> defaultCompareColumns();

}  // namespace cpgwalk
