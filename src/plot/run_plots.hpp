#pragma once
// Figures of any run's log, for `cpgwalk plot` and `cpgwalk compare`: columns against time
// (or against another column: an x-y plot, a phase portrait), and two runs overlaid.

#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "tools/run_log.hpp"

namespace cpgwalk {

// Columns of `log` against x_column ("t": a time series), titled by the run (its outcome and
// the parameters it changed: calcRunTitle), each axis labelled with its columns' units (the
// sidecar's, else the package's units table), the legend below. Throws OutputError naming the
// log and a missing column.
Figure makeColumnsFigure(const RunLog& log, const RunSidecar& side,
                         const std::vector<std::string>& columns, const std::string& x_column,
                         const std::string& stem);

// The same columns of two runs overlaid, one panel per column (a solid, b dashed), with units
// on the axes and the legend right of each panel.
Figure makeOverlayFigure(const RunLog& a, const RunSidecar& sa, const RunLog& b,
                         const RunSidecar& sb, const std::vector<std::string>& columns,
                         const std::string& stem);

// the columns `cpgwalk compare` overlays by default
std::vector<std::string> defaultCompareColumns();

}  // namespace cpgwalk
