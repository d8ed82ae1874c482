#pragma once
// Reading back the CSV files the package writes (a header row, then numbers).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cpgwalk {

// One line of the package's CSV files (no quoting): the cells between its commas; a trailing
// comma gives an empty last cell. The one splitter of every CSV reader of the package.
std::vector<std::string> splitCsvLine(const std::string& line);

class DataTable {
 public:
  // reads `path`; throws OutputError naming the file and line on a malformed row
  static DataTable read(const std::filesystem::path& path);
  // parses CSV text already in memory (e.g. CsvTable::str()); `name` is used in messages
  static DataTable parse(const std::string& text, const std::string& name);

  size_t rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return names_; }
  // a column by name; throws OutputError naming the file and the column
  const std::vector<double>& col(const std::string& column) const;
  // whether the table has that column
  bool has(const std::string& column) const { return index_.count(column) > 0; }

 private:
  std::string file_;
  std::vector<std::string> names_;
  std::map<std::string, size_t> index_;
  std::vector<std::vector<double>> data_;
  size_t rows_ = 0;
};

}  // namespace cpgwalk
