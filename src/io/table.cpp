#include "io/table.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "io/errors.hpp"
#include "util/input.hpp"

namespace cpgwalk {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  size_t a = 0;
  for (size_t b; (b = line.find(',', a)) != std::string::npos; a = b + 1)
    cells.push_back(line.substr(a, b - a));
  cells.push_back(line.substr(a));
  return cells;
}

DataTable DataTable::read(const std::filesystem::path& path) {
  try {
    return parse(readInputText(path, "data file"), path.string());
  } catch (const InputError& e) {
    throw OutputError(e.what());
  }
}

DataTable DataTable::parse(const std::string& text, const std::string& name) {
  DataTable t;
  t.file_ = name;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw OutputError(fmt::format("{}: empty data file", t.file_));
  for (const std::string& name : splitCsvLine(line)) {
    t.index_[name] = t.names_.size();
    t.names_.push_back(name);
  }
  t.data_.resize(t.names_.size());
  for (size_t lineno = 2; std::getline(in, line); ++lineno) {
    size_t c = 0;
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      const double x = std::strtod(p, &end);
      if (end == p || c >= t.names_.size())
        throw OutputError(fmt::format("{}:{}: malformed row", t.file_, lineno));
      t.data_[c++].push_back(x);
      p = *end == ',' ? end + 1 : end;
    }
    if (c != t.names_.size())
      throw OutputError(
          fmt::format("{}:{}: {} values for {} columns", t.file_, lineno, c, t.names_.size()));
    ++t.rows_;
  }
  return t;
}

const std::vector<double>& DataTable::col(const std::string& column) const {
  auto it = index_.find(column);
  if (it == index_.end()) throw OutputError(fmt::format("{}: no column '{}'", file_, column));
  return data_[it->second];
}

}  // namespace cpgwalk
