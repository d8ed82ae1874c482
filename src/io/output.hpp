#pragma once
// Output files that are never half-written, each with the parameters that produced it.
//
// AtomicFile writes to "<path>.tmp.<pid>" and renames onto <path> in commit(); if it is
// destroyed uncommitted (an exception, a failed run) the temporary is removed. Every data file
// gets a sidecar "<stem>.params.toml" with the program version, the command and the fully
// resolved parameters.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "params/params.hpp"

namespace cpgwalk {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // flushes, checks the stream and renames the temporary onto the target; throws OutputError
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Makes sure `dir` exists (creating it) and that a file can be created in it; throws
// OutputError naming the folder. Call before a long run so that it fails early.
void ensureWritableDir(const std::filesystem::path& dir);

// "<dir>/<stem>.params.toml" for "<dir>/<stem>.<ext>"
std::filesystem::path sidecarPath(const std::filesystem::path& data_file);

// Provenance of an output: the version and the command that made it.
struct Provenance {
  std::string command;  // e.g. "cpgwalk cpg --duration 10 --out x.csv"
  std::string header(const std::filesystem::path& output) const;
};

// Writes the resolved parameters next to `data_file` (atomically).
void writeSidecar(const std::filesystem::path& data_file, const Params& p, const Provenance& prov);

// writes a whole text file atomically; throws OutputError
void writeTextFile(const std::filesystem::path& path, const std::string& text);
// reads a whole text file; throws OutputError naming it
std::string readTextFile(const std::filesystem::path& path);

// Rejoins argv as a command line for the provenance (arguments with spaces are quoted).
std::string joinCommand(int argc, char** argv);

// Formats a number for data files: shortest text that reads back as the same double.
std::string formatNumber(double x);

// A CSV table built in memory and written atomically with its sidecar. The rows are kept as
// numbers and formatted (formatNumber) only when written, so a long log costs no text growth.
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
  std::string str() const;
  void write(const std::filesystem::path& path, const Params& p, const Provenance& prov) const;

 private:
  void writeTo(std::ostream& out) const;                           // the header row, then every row
  void appendRows(std::string& text, size_t r0, size_t r1) const;  // rows [r0, r1) as CSV lines

  std::vector<std::string> columns_;
  std::vector<double> values_;  // row-major
};

}  // namespace cpgwalk
