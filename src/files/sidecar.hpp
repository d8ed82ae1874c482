#pragma once
// A sidecar read back: the one reader of the files Provenance::header and writeWithSidecar write
// (files/output.hpp).
//
//   # written by cpgwalk VERSION
//   # command: THE COMMAND
//   # output: FILE NAME
//   # rerun: THE RERUN LINE            (absent when the file's parameters are not the run's)
//   # outcome: HOW A WALK ENDED        (a walk's outputs)
//   ...comment lines...
//   [section] key = value ...          the resolved parameters (TOML)
//   [units] "column" = "unit"          a CSV's column units
//
// The header is the comment lines before the first line that is not one; the body is TOML,
// parsed with toml++.
#include <toml++/toml.h>

#include <filesystem>
#include <map>
#include <string>

namespace cpgwalk {

// the comment line before a sidecar's [units] table: the parameters end above it
inline constexpr const char* kUnitsComment = "# the unit of each column of the CSV";

struct Sidecar {
  std::string version;  // "0.1.0+abc"; "" when the first line is not "# written by cpgwalk ..."
  std::string command, output, rerun, outcome;  // the header lines' values; "" when absent
  std::string parameters;  // the body's text before the [units] table: the resolved parameters
  std::map<std::string, std::string> units;  // the [units] table: column -> unit
};

// Parses a sidecar's text; throws InputError naming `name` for TOML that does not parse.
Sidecar parseSidecar(const std::string& text, const std::string& name);

// Reads and parses `path` (a regular file of bounded size: util/input.hpp); throws InputError
// naming it.
Sidecar readSidecar(const std::filesystem::path& path);

}  // namespace cpgwalk
