#pragma once
// Figures of any run's log, for `cpgwalk plot` and `cpgwalk compare`: columns against time
// (or against another column: an x-y plot, a phase portrait), and two runs overlaid.

#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "tools/run_log.hpp"

namespace cpgwalk {

// Columns of `log` against x_column ("t": a time series). Throws OutputError naming the log
// and a missing column.
Figure makeColumnsFigure(const RunLog& log, const std::vector<std::string>& columns,
                         const std::string& x_column, const std::string& stem);

// The same columns of two runs overlaid, one panel per column (a solid, b dashed).
Figure makeOverlayFigure(const RunLog& a, const RunLog& b, const std::vector<std::string>& columns,
                         const std::string& stem);

// the columns `cpgwalk compare` overlays by default
std::vector<std::string> defaultCompareColumns();

}  // namespace cpgwalk
