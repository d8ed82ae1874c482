#include "plot/run_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "params/params.hpp"

namespace cpgwalk {

namespace {

// gnuplot's reference to a column by name
std::string colRef(const std::string& c) {
  return fmt::format("column('{}')", c);
}

// "q_l_hip_pitch [rad]"; "t" is "time t [s]"; a column of no known unit says so
std::string axisText(const std::string& c, const std::string& unit) {
  if (c == logcol::kTime) return "time t [s]";
  return unit.empty() ? c + " [unit not recorded]" : fmt::format("{} [{}]", c, unit);
}

// the y axis of several columns: grouped by unit, "q_l_hip_pitch, q_r_hip_pitch [rad]"
std::string yAxisText(const std::vector<std::string>& columns, const RunSidecar& s) {
  std::vector<std::string> units;
  std::map<std::string, std::vector<std::string>> by_unit;
  for (const auto& c : columns) {
    const std::string u = findLogUnit(s, c);
    if (!by_unit.count(u)) units.push_back(u);
    by_unit[u].push_back(c);
  }
  std::string out;
  for (const auto& u : units) {
    std::string names;
    for (const auto& c : by_unit[u]) names += (names.empty() ? "" : ", ") + c;
    out += (out.empty() ? "" : "; ") + axisText(names, u);
  }
  return out;
}

// a gnuplot double-quoted string of lines (its backslashes and quotes escaped), one per line
std::string gpLines(const std::vector<std::string>& lines) {
  std::string out = "\"";
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i) out += "\\n";
    for (char c : lines[i]) {
      if (c == '\\' || c == '"') out += '\\';
      out += c;
    }
  }
  return out + "\"";
}

// "A (solid) = a.csv: completed ...", its parameters, then B's
std::vector<std::string> overlayTitle(std::vector<std::string> a, std::vector<std::string> b) {
  a[0] = "A (solid) = " + a[0];
  b[0] = "B (dashed) = " + b[0];
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

void checkTimeWindow(const TimeWindow& w, const RunLog& log) {
  for (const auto& [name, v] : {std::pair{"--from", w.from}, std::pair{"--to", w.to}})
    if (v == v && !std::isfinite(v)) throw ParamError(fmt::format("{} = {}: a time in s", name, v));
  if (w.from == w.from && w.to == w.to && !(w.from < w.to))
    throw ParamError(fmt::format("--from {} --to {}: --from must be before --to", w.from, w.to));
  const auto& t = log.time();
  const double lo = w.from == w.from ? w.from : -INFINITY, hi = w.to == w.to ? w.to : INFINITY;
  if (t.empty() || !std::any_of(t.begin(), t.end(), [&](double x) { return x >= lo && x <= hi; }))
    throw ParamError(fmt::format(
        "--from {} --to {}: no row of {} in the window (its t spans {} .. {} s)", w.from, w.to,
        log.path().string(), t.empty() ? NAN : t.front(), t.empty() ? NAN : t.back()));
}

Figure makeColumnsFigure(const RunLog& log, const RunSidecar& side,
                         const std::vector<std::string>& columns, const std::string& x_column,
                         const std::string& stem, const TimeWindow& window) {
  std::vector<std::string> all = columns;
  all.push_back(x_column);
  all.push_back(logcol::kTime);
  log.require(all);
  // the legend right of the plot, never over the data
  std::string script = fmt::format(
      "set title {} noenhanced\nset xlabel {} noenhanced\nset ylabel {} noenhanced\n"
      "set key outside right top noenhanced\n",
      gpLines(calcRunTitle(log, side)), gpQuote(axisText(x_column, findLogUnit(side, x_column))),
      gpQuote(yAxisText(columns, side)));
  // a window: the rows outside it are NaN, which gnuplot leaves out; a time series' x range is
  // the window (an open side: the run's end)
  const auto ref = [&](const std::string& c) {
    if (window.open()) return colRef(c);
    const std::string t = colRef(logcol::kTime);
    std::string in;
    if (window.from == window.from) in += fmt::format("{} >= {:.17g}", t, window.from);
    if (window.to == window.to)
      in += fmt::format("{}{} <= {:.17g}", in.empty() ? "" : " && ", t, window.to);
    return fmt::format("({} ? {} : NaN)", in, colRef(c));
  };
  if (!window.open() && x_column == logcol::kTime)
    script += fmt::format("set xrange [{}:{}]\n",
                          window.from == window.from ? fmt::format("{:.17g}", window.from) : "*",
                          window.to == window.to ? fmt::format("{:.17g}", window.to) : "*");
  script += "plot ";
  for (size_t i = 0; i < columns.size(); ++i)
    script += fmt::format("{}{} using ({}):({}) with lines ls {} title {}", i ? ", " : "",
                          gpQuote(log.path()), ref(x_column), ref(columns[i]), i % 6 + 1,
                          gpQuote(columns[i]));
  script += "\n";
  return {stem, script, 9.0, 4.8};
}

Figure makeOverlayFigure(const RunLog& a, const RunSidecar& sa, const RunLog& b,
                         const RunSidecar& sb, const std::vector<std::string>& columns,
                         const std::string& stem) {
  a.require(columns);
  b.require(columns);
  std::string script = fmt::format(
      "set multiplot layout {},1 title {} noenhanced\nset key outside right top noenhanced\n",
      columns.size(), gpLines(overlayTitle(calcRunTitle(a, sa), calcRunTitle(b, sb))));
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i + 1 == columns.size()) script += "set xlabel 'time t [s]'\n";
    // A's unit, else B's
    const std::string unit = findLogUnit(sa, columns[i]).empty() ? findLogUnit(sb, columns[i])
                                                                 : findLogUnit(sa, columns[i]);
    script += fmt::format(
        "set ylabel {0} noenhanced\nplot {1} using 't':({3}) with lines ls 1 title 'A', {2} "
        "using 't':({3}) with lines ls 2 dt 2 title 'B'\n",
        gpQuote(axisText(columns[i], unit)), gpQuote(a.path()), gpQuote(b.path()),
        colRef(columns[i]));
  }
  script += "unset multiplot\n";
  return {stem, script, 9.0, 2.2 + 1.7 * double(columns.size())};
}

std::vector<std::string> defaultCompareColumns() {
  return {logcol::kTrunkX, logcol::q("l_hip_pitch"), logcol::thetaHat("lh"),
          logcol::normalForce("l")};
}

}  // namespace cpgwalk
