#include "plot/run_plots.hpp"

#include <fmt/format.h>

namespace cpgwalk {

namespace {

// gnuplot's reference to a column by name
std::string colRef(const std::string& c) {
  return fmt::format("column('{}')", c);
}

std::string label(const std::string& c) {
  return gpQuote(c);
}

}  // namespace

Figure makeColumnsFigure(const RunLog& log, const std::vector<std::string>& columns,
                         const std::string& x_column, const std::string& stem) {
  std::vector<std::string> all = columns;
  all.push_back(x_column);
  log.require(all);
  const bool time_series = x_column == logcol::kTime;
  std::string script = fmt::format(
      "set title {} noenhanced\nset xlabel {} noenhanced\nset key top right noenhanced\n",
      gpQuote(log.path().filename().string()),
      time_series ? std::string("'time t [s]'") : label(x_column));
  if (columns.size() == 1) script += fmt::format("set ylabel {} noenhanced\n", label(columns[0]));
  script += "plot ";
  for (size_t i = 0; i < columns.size(); ++i)
    script += fmt::format("{}{} using ({}):({}) with lines ls {} title {}", i ? ", " : "",
                          gpQuote(log.path()), colRef(x_column), colRef(columns[i]), i % 6 + 1,
                          label(columns[i]));
  script += "\n";
  return {stem, script, 8.0, 4.5};
}

Figure makeOverlayFigure(const RunLog& a, const RunLog& b, const std::vector<std::string>& columns,
                         const std::string& stem) {
  a.require(columns);
  b.require(columns);
  std::string script =
      fmt::format("set multiplot layout {},1 title {} noenhanced\nset key top right noenhanced\n",
                  columns.size(),
                  gpQuote(fmt::format("{} (solid) and {} (dashed)", a.path().filename().string(),
                                      b.path().filename().string())));
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i + 1 == columns.size()) script += "set xlabel 'time t [s]'\n";
    script += fmt::format(
        "set ylabel {0} noenhanced\nplot {1} using 't':({3}) with lines ls 1 title 'A', {2} "
        "using 't':({3}) with lines ls 2 dt 2 title 'B'\n",
        label(columns[i]), gpQuote(a.path()), gpQuote(b.path()), colRef(columns[i]));
  }
  script += "unset multiplot\n";
  return {stem, script, 8.0, 1.6 + 1.7 * columns.size()};
}

std::vector<std::string> defaultCompareColumns() {
  return {logcol::kTrunkX, logcol::q("l_hip_pitch"), logcol::thetaHat("lh"),
          logcol::normalForce("l")};
}

}  // namespace cpgwalk
