#include "io/csv_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <future>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "io/memory.hpp"

namespace cpgwalk {

namespace {

// the shortest text that reads back as x
void appendNumber(std::string& out, double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

}  // namespace

std::string formatNumber(double x) {
  std::string s;
  appendNumber(s, x);
  return s;
}

CsvTable::CsvTable(std::vector<std::string> columns)
    : columns_(std::move(columns)), units_(columns_.size()) {}

CsvTable& CsvTable::setUnit(const std::string& column, const std::string& unit) {
  const auto it = std::find(columns_.begin(), columns_.end(), column);
  if (it == columns_.end()) throw std::logic_error("CsvTable: no column " + column);
  units_[size_t(it - columns_.begin())] = unit;
  return *this;
}

CsvTable& CsvTable::setUnits(const UnitLookup& unit_of) {
  for (size_t i = 0; i < columns_.size(); ++i)
    if (units_[i].empty()) units_[i] = unit_of(columns_[i]);
  return *this;
}

ColumnUnits CsvTable::units(const UnitLookup& fallback) const {
  ColumnUnits out;
  for (size_t i = 0; i < columns_.size(); ++i)
    out.push_back({columns_[i], units_[i].empty() && fallback ? fallback(columns_[i]) : units_[i]});
  return out;
}

void CsvTable::reserveRows(size_t rows) {
  values_.reserve(rows * columns_.size());
  adviseHugePages(values_);
}

void CsvTable::prepareRows(size_t rows) {
  populateElements(values_, values_.size(), rows * columns_.size());
}

void CsvTable::addRow(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error(
        fmt::format("CsvTable: row of {} values for {} columns", row.size(), columns_.size()));
  values_.insert(values_.end(), row.begin(), row.end());
}

size_t CsvTable::getBlockRows(size_t columns) {
  return std::max<size_t>(1, (1 << 20) / (20 * columns + 1));
}

void CsvTable::appendRows(std::string& text, size_t r0, size_t r1) const {
  const size_t n = columns_.size();
  for (size_t k = r0 * n; k < r1 * n; ++k) {
    appendNumber(text, values_[k]);
    text += (k + 1) % n ? ',' : '\n';
  }
}

void CsvTable::writeTo(std::ostream& out) const {
  std::string header;
  for (size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  out << header << '\n';
  // blocks of about 1 MB of text, two at a time: this thread formats one while a second thread
  // formats the next (a long walk's log is formatting-bound); written in order, so the bytes
  // do not depend on the threads. The two buffers (up to 25 characters a number) are reused.
  const size_t n = columns_.size(), n_rows = rows(), block = getBlockRows(n);
  std::string first, second;
  for (std::string* text : {&first, &second}) {
    text->reserve(std::min(n_rows, block) * n * 25 + 64);
    populateElements(*text, 0, text->capacity());
  }
  for (size_t r = 0; r < n_rows && out; r += 2 * block) {
    const size_t mid = std::min(r + block, n_rows), end = std::min(r + 2 * block, n_rows);
    first.clear();
    second.clear();
    auto formatSecond = [&, mid, end] { appendRows(second, mid, end); };
    std::future<void> other;
    if (mid < end) {
      try {
        other = std::async(std::launch::async, formatSecond);
      } catch (const std::system_error&) {  // no thread to be had: this one does both
        other = std::async(std::launch::deferred, formatSecond);
      }
    }
    appendRows(first, r, mid);
    out << first;
    if (other.valid()) {
      other.get();
      out << second;
    }
  }
}

std::string CsvTable::str() const {
  std::ostringstream out;
  writeTo(out);
  return out.str();
}

}  // namespace cpgwalk
