#include "analysis/map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "io/table.hpp"
#include "params/params.hpp"
#include "util/parallel.hpp"

namespace cpgwalk {

MapShard parseMapShard(const std::string& text) {
  MapShard s;
  char slash = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || (in >> extra) || s.count < 1 ||
      s.index < 0 || s.index >= s.count)
    throw ParamError(fmt::format("--shard: '{}' is not i/n with 0 <= i < n (e.g. 0/4)", text));
  return s;
}

std::string MapTable::str() const {
  std::string out = "cell";
  for (const auto& c : columns) out += "," + c;
  out += "\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    out += std::to_string(cells[r]);
    for (const auto& v : rows[r]) out += "," + v;
    out += "\n";
  }
  return out;
}

const std::string& MapTable::get(size_t cell, const std::string& column) const {
  const auto c = std::find(columns.begin(), columns.end(), column);
  const auto r = std::lower_bound(cells.begin(), cells.end(), cell);
  if (c == columns.end() || r == cells.end() || *r != cell)
    throw std::out_of_range(fmt::format("map table: no cell {} column {}", cell, column));
  return rows[size_t(r - cells.begin())][size_t(c - columns.begin())];
}

double MapTable::getNumber(size_t cell, const std::string& column) const {
  const std::string& v = get(cell, column);
  return v == "nan" || v.empty() ? NAN : std::stod(v);
}

int calcMapJobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, int(std::thread::hardware_concurrency()));
}

namespace {

// "1 min 05 s", "42 s"
std::string formatDuration(double s) {
  if (!std::isfinite(s)) return "?";
  const long n = std::lround(s);
  return n >= 60 ? fmt::format("{} min {:02} s", n / 60, n % 60) : fmt::format("{} s", n);
}

}  // namespace

MapTable runMap(const std::vector<std::string>& columns, size_t n_cells,
                const MapCellFunction& cell, const MapRunOptions& o) {
  MapTable t;
  t.columns = columns;
  for (size_t i = 0; i < n_cells; ++i)
    if (o.shard.holds(i)) t.cells.push_back(i);
  t.rows.resize(t.cells.size());
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last = start;
  std::mutex m;
  size_t done = 0;
  auto report = [&](bool final) {  // under m
    const auto now = clock::now();
    if (o.label.empty() ||
        (!final && std::chrono::duration<double>(now - last).count() < o.progress_every))
      return;
    last = now;
    const double wall = std::chrono::duration<double>(now - start).count();
    const double rate = wall > 0 ? done / wall : 0.0;
    const size_t left = t.cells.size() - done;
    std::fprintf(stderr, "[%s] %zu/%zu cells, %.2f cells/s, %s %s\n", o.label.c_str(), done,
                 t.cells.size(), rate, final ? "took" : "ETA",
                 formatDuration(final      ? wall
                                : rate > 0 ? left / rate
                                           : NAN)
                     .c_str());
    std::fflush(stderr);
  };
  runParallel(t.cells.size(), calcMapJobs(o.jobs), [&](size_t r) {
    std::vector<std::string> row = cell(t.cells[r]);
    if (row.size() != columns.size())
      throw std::logic_error(fmt::format("map cell {}: {} values for {} columns", t.cells[r],
                                         row.size(), columns.size()));
    const std::lock_guard<std::mutex> lock(m);
    t.rows[r] = std::move(row);
    ++done;
    report(false);
  });
  const std::lock_guard<std::mutex> lock(m);
  report(true);
  return t;
}

namespace {

// a decimal number as the maps write them: [-]digits[.digits][e[+-]digits], nan, inf
bool isNumberText(const std::string& v) {
  if (v == "nan" || v == "-nan" || v == "inf" || v == "-inf") return true;
  static const std::regex kDecimal(R"(-?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  return std::regex_match(v, kDecimal);
}

bool isLabelText(const std::string& v) {
  if (v.empty()) return false;
  for (char c : v)
    if (!(std::islower(static_cast<unsigned char>(c)) ||
          std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      return false;
  return true;
}

}  // namespace

void validateMapValues(const MapTable& t, const std::string& source, const MapLabels& labels) {
  std::vector<bool> label(t.columns.size(), false);
  std::vector<size_t> code_of(t.columns.size(), 0);
  for (size_t c = 0; c < t.columns.size(); ++c) {
    const auto it = std::find(t.columns.begin(), t.columns.end(), t.columns[c] + "_code");
    if (it != t.columns.end()) label[c] = true, code_of[c] = size_t(it - t.columns.begin());
  }
  std::map<std::string, std::string> seen;  // column + code -> label
  for (size_t r = 0; r < t.rows.size(); ++r)
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const std::string& v = t.rows[r][c];
      if (label[c]) {
        if (!isLabelText(v))
          throw ParamError(fmt::format("{}: cell {}: {} = '{}' is not a label", source, t.cells[r],
                                       t.columns[c], v.substr(0, 40)));
        if (const auto known = labels.find(t.columns[c]); known != labels.end()) {
          const std::string& code = t.rows[r][code_of[c]];
          const auto& words = known->second;
          size_t k = 0;
          while (k < words.size() && std::to_string(k) != code) ++k;
          if (k == words.size())
            throw ParamError(fmt::format("{}: cell {}: {}_code = '{}' is not a code (0 .. {})",
                                         source, t.cells[r], t.columns[c], code.substr(0, 40),
                                         words.size() - 1));
          if (v != words[k])
            throw ParamError(fmt::format("{}: cell {}: {} = '{}' where {}_code {} is '{}'", source,
                                         t.cells[r], t.columns[c], v.substr(0, 40), t.columns[c],
                                         code, words[k]));
        }
        const std::string key = t.columns[c] + "=" + t.rows[r][code_of[c]];
        const auto [it, fresh] = seen.emplace(key, v);
        if (!fresh && it->second != v)
          throw ParamError(fmt::format("{}: cell {}: {} = '{}' where {}_code {} is '{}' elsewhere",
                                       source, t.cells[r], t.columns[c], v, t.columns[c],
                                       t.rows[r][code_of[c]], it->second));
      } else if (!isNumberText(v)) {
        throw ParamError(fmt::format("{}: cell {}: {} = '{}' is not a number", source, t.cells[r],
                                     t.columns[c], v.substr(0, 40)));
      }
    }
}

MapTable parseMapTable(const std::string& text, const std::string& source) {
  MapTable t;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("cell,", 0) != 0)
    throw ParamError(source + ": not a map table (its header must start with 'cell,')");
  t.columns = splitCsvLine(line);
  t.columns.erase(t.columns.begin());
  for (int n = 2; std::getline(in, line); ++n) {
    std::vector<std::string> f = splitCsvLine(line);
    size_t cell = 0, used = 0;
    try {
      cell = std::stoul(f[0], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (f.size() != t.columns.size() + 1 || used != f[0].size() ||
        (!t.cells.empty() && cell <= t.cells.back()))
      throw ParamError(
          fmt::format("{}: line {}: '{}' is not a row of {} values after an increasing cell index",
                      source, n, line.substr(0, 40), t.columns.size()));
    t.cells.push_back(cell);
    t.rows.emplace_back(f.begin() + 1, f.end());
  }
  return t;
}

const std::vector<std::string>& getShardOptions() {
  static const std::vector<std::string> o = {"--shard",   "--merge",    "--jobs",
                                             "--threads", "--data-dir", "--fig-dir"};
  return o;
}

std::vector<MapTable> readMapParts(const std::vector<std::string>& files, const Params& p,
                                   const Provenance& prov) {
  std::vector<MapTable> parts;
  for (const auto& f : files) {
    if (const std::string d = findSidecarDifference(f, p, prov, getShardOptions()); !d.empty())
      throw ParamError("--merge " + d);
    parts.push_back(parseMapTable(readTextFile(f), f));
  }
  return parts;
}

MapTable mergeMapParts(const std::vector<MapTable>& parts, size_t n_cells) {
  MapTable t;
  if (parts.empty()) throw ParamError("--merge: no partial tables given");
  t.columns = parts.front().columns;
  std::vector<const std::vector<std::string>*> by_cell(n_cells, nullptr);
  for (size_t p = 0; p < parts.size(); ++p) {
    if (parts[p].columns != t.columns)
      throw ParamError(fmt::format("--merge: part {} has other columns than part 1", p + 1));
    for (size_t r = 0; r < parts[p].cells.size(); ++r) {
      const size_t c = parts[p].cells[r];
      if (c >= n_cells)
        throw ParamError(
            fmt::format("--merge: part {}: cell {} is not in a map of {} cells (0..{})", p + 1, c,
                        n_cells, n_cells - 1));
      if (by_cell[c]) throw ParamError(fmt::format("--merge: cell {} is in more than one part", c));
      by_cell[c] = &parts[p].rows[r];
    }
  }
  for (size_t c = 0; c < n_cells; ++c) {
    if (!by_cell[c])
      throw ParamError(fmt::format("--merge: cell {} of the {} cells is in no part", c, n_cells));
    t.cells.push_back(c);
    t.rows.push_back(*by_cell[c]);
  }
  return t;
}

}  // namespace cpgwalk
