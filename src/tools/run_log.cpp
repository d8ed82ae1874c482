#include "tools/run_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/output.hpp"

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

OscillationStats calcColumnOscillation(const DataTable& log, const std::string& column) {
  const auto& t = log.col(logcol::kTime);
  return calcOscillationStats(t, log.col(column), 0.5 * (t.front() + t.back()));
}

}  // namespace cpgwalk
