#pragma once
// The frame every experiment program shares: flags, parameters, output folders, progress.
//
//   <experiment> [--params FILE] [--set k=v ...] [--data-dir DIR] [--fig-dir DIR] [--quick]
//   <experiment> --list      (the programs that have a list: its names, one per line)
//
// --quick runs a shortened version (the ctest of the experiment); the output folders are
// checked before any work starts. The body receives the context and returns normally; errors
// are reported by runGuarded (one line, exit status 2 for bad input).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "files/output.hpp"
#include "params/params.hpp"
#include "plot/figure.hpp"

namespace cpgwalk {

struct Experiment {
  std::string name;
  Params params = defaultParams();
  std::filesystem::path data_dir;
  std::filesystem::path fig_dir;
  bool quick = false;
  Provenance provenance;

  std::filesystem::path dataPath(const std::string& file) const { return data_dir / file; }
  // progress line: "[name] message"
  void say(const std::string& message) const;
  // writes a table as data_dir/file with its sidecar (the run's parameters, its rerun line and
  // the columns' units: those the table does not set from findColumnUnit) and reports it
  void writeTable(const std::string& file, const CsvTable& table) const;
  // ... with other parameters than the run's (e.g. one variant's): the sidecar has no rerun line
  void writeTable(const std::string& file, const CsvTable& table, const Params& p) const;
  // writes text as data_dir/file with its sidecar, the two renamed into place together
  // (a CSV's column units, if given, in the sidecar's [units] table)
  void writeText(const std::string& file, const std::string& text,
                 const ColumnUnits& units = {}) const;
  // renders a figure into fig_dir and reports it
  void render(const Figure& f) const;
};

// What a program prints for --list: one line per name (the build makes its lists from them)
struct ExperimentList {
  std::string help;                                 // the flag's --help text
  std::function<std::vector<std::string>()> lines;  // empty: the program has no --list
};

// Parses the common flags (plus any added by add_options), then runs body. With a list, the
// program also takes --list: it prints the list's lines and exits 0 before the parameters are
// read or a folder is made.
int runExperiment(int argc, char** argv, const std::string& name, const std::string& about,
                  const std::function<void(CLI::App&)>& add_options,
                  const std::function<void(Experiment&)>& body, const ExperimentList& list = {});

}  // namespace cpgwalk
