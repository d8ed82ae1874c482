#include "tools/run_log.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "files/output.hpp"
#include "files/sidecar.hpp"
#include "gait/measures.hpp"

namespace cpgwalk {

RunLog RunLog::read(const std::filesystem::path& path) {
  RunLog r;
  r.path_ = path;
  r.table_ = DataTable::read(path);
  if (!r.table_.has(logcol::kTime))
    throw OutputError(fmt::format("{}: not a cpgwalk log (no column 't')", path.string()));
  if (r.table_.rows() == 0) throw OutputError(fmt::format("{}: no rows", path.string()));
  // every measure (periods, rows at a time) needs a time that is finite and increases
  const auto& t = r.table_.col(logcol::kTime);
  for (size_t k = 0; k < t.size(); ++k)
    if (!std::isfinite(t[k]) || (k > 0 && !(t[k] > t[k - 1])))
      throw OutputError(fmt::format(
          "{}: line {}: t = {} {}; a log's time must increase from row to row", path.string(),
          k + 2, t[k],
          std::isfinite(t[k]) ? fmt::format("is not after {}", t[k - 1]) : "is not finite"));
  return r;
}

bool RunLog::isWalk() const {
  return has(logcol::point("trunk_top", 'x')) && has(logcol::kTrunkX);
}

size_t RunLog::rowAt(double t) const {
  const auto& ts = time();
  const size_t k = std::lower_bound(ts.begin(), ts.end(), t - 1e-9) - ts.begin();
  return std::min(k, rows() - 1);
}

void RunLog::require(const std::vector<std::string>& columns) const {
  for (const auto& c : columns)
    if (!has(c))
      throw OutputError(fmt::format("{}: no column '{}' (see the header row for the columns)",
                                    path_.string(), c));
}

namespace {

// "section.key" -> "value" of every parameter line of formatParams' text
std::map<std::string, std::string> readParamLines(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string section;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const size_t eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    std::string value = line.substr(eq + 3);
    value = value.substr(0, value.find("  #"));
    out[section + "." + line.substr(0, eq)] = value;
  }
  return out;
}

}  // namespace

RunSidecar readRunSidecar(const RunLog& log) {
  RunSidecar s;
  const std::filesystem::path side = sidecarPath(log.path());
  if (!std::filesystem::is_regular_file(side)) return s;
  s.found = true;
  const Sidecar sc = readSidecar(side);
  s.outcome = sc.outcome;
  s.units = sc.units;
  const Params p = loadParams(side.string());
  const auto mine = readParamLines(formatParams(p, "")),
             built_in = readParamLines(formatParams(defaultParams(), ""));
  for (const auto& [key, value] : mine)
    if (const auto it = built_in.find(key); it == built_in.end() || it->second != value)
      s.changed.push_back(key + " = " + value);
  if (s.outcome.empty()) {  // an older sidecar: the log's end against the run's duration
    const auto& t = log.time();
    const double row = t.size() > 1 ? t[1] - t[0] : 0.0;
    s.outcome = t.back() + 1.5 * row + 1e-9 >= p.sim.duration
                    ? fmt::format("completed (the log reaches the run's {:g} s)", p.sim.duration)
                    : fmt::format("ended at t = {:.3f} s of {:g} s (a fall or divergence)",
                                  t.back(), p.sim.duration);
  }
  return s;
}

std::string findLogUnit(const RunSidecar& s, const std::string& column) {
  if (const auto it = s.units.find(column); it != s.units.end()) return it->second;
  return findColumnUnit(column);
}

std::vector<std::string> calcRunTitle(const RunLog& log, const RunSidecar& s) {
  const std::string name = log.path().filename().string();
  if (!s.found) return {name + " (no sidecar: outcome and parameters not recorded)"};
  if (s.changed.empty())
    return {name + ": " + s.outcome, "parameters: the parameter file's values"};
  const size_t shown = std::min<size_t>(4, s.changed.size());
  std::string params = fmt::format(
      "parameters: {}", fmt::join(s.changed.begin(), s.changed.begin() + long(shown), ", "));
  if (s.changed.size() > shown) params += fmt::format(" and {} more", s.changed.size() - shown);
  return {name + ": " + s.outcome, params};
}

OscillationStats calcColumnOscillation(const DataTable& log, const std::string& column) {
  const auto& t = log.col(logcol::kTime);
  return calcOscillationStats(t, log.col(column), 0.5 * (t.front() + t.back()));
}

}  // namespace cpgwalk
