#pragma once
// The model's table: a CSV table of numbers built in memory (a walk's log), formatted when
// written; writing it as a file with its sidecar is the programs' part (files/output.hpp).

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace cpgwalk {

// The units of a CSV's columns, listed in its sidecar as a [units] table (kUnitsSection):
// `column = "unit"`, "-" for a ratio, a count or a flag; a column whose unit is "" is left out.
// The column names the tests and scripts read stay as they are.
struct ColumnUnit {
  std::string column, unit;
};
using ColumnUnits = std::vector<ColumnUnit>;
// a units table: a column's unit by its name, "" for a name it does not know
using UnitLookup = std::function<std::string(const std::string&)>;
// Formats a number for data files: shortest text that reads back as the same double.
std::string formatNumber(double x);

// A CSV table built in memory (files/output.hpp's writeTable writes it with its sidecar). The
// rows are kept as numbers and formatted (formatNumber) only when written, so a long log costs
// no text growth.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);
  void addRow(const std::vector<double>& row);  // must match the number of columns
  // room for this many rows (huge pages advised, io/memory.hpp)
  void reserveRows(size_t rows);
  // maps the pages of the reserved rows up to this many now (io/memory.hpp), before they are
  // added
  void prepareRows(size_t rows);
  // rows per block of text when written (about 1 MB), for a table of this many columns
  static size_t getBlockRows(size_t columns);
  size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  // the unit of a column (its sidecar's [units] table): "" unknown; throws std::logic_error for
  // a column the table does not have
  CsvTable& setUnit(const std::string& column, const std::string& unit);
  // the unit of every column that has none yet from `unit_of` (a units table); those it does
  // not know ("") stay without
  CsvTable& setUnits(const UnitLookup& unit_of);
  // every column's unit, those without one from `fallback` (if given)
  ColumnUnits units(const UnitLookup& fallback = {}) const;
  std::string str() const;
  // row-major, rows() x columns().size()
  const std::vector<double>& getValues() const { return values_; }
  // the header row, then every row (as files/output.hpp's writeTable writes it)
  void writeTo(std::ostream& out) const;

 private:
  void appendRows(std::string& text, size_t r0, size_t r1) const;  // rows [r0, r1) as CSV lines

  std::vector<std::string> columns_;
  std::vector<std::string> units_;  // one per column, "" unknown
  std::vector<double> values_;      // row-major
};

}  // namespace cpgwalk
