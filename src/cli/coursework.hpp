#pragma once
// The subcommands for looking at runs and for the exercises (issue 13):
//   cpgwalk plot RUN.csv --columns a,b [--x col] [--out run/F.png|pdf]
//   cpgwalk compare A.csv B.csv [--columns a,b] [--out run/F.png|pdf]
//   cpgwalk animate RUN.csv [--out run/F.gif] [--t-max S]
//   cpgwalk view RUN.csv [--out run/F.html]
//   cpgwalk exercise N [--check answers.toml] [--solution]
// Outputs go to the scratch folder run/ unless --out says otherwise.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/options.hpp"

namespace cpgwalk {

class CourseworkCommands {
 public:
  void add(CLI::App& app, ParamOptions& popts);
  // one of these subcommands was given
  bool parsed() const;
  int run(const Params& p, const Provenance& prov) const;

 private:
  CLI::App *plot_ = nullptr, *compare_ = nullptr, *animate_ = nullptr, *view_ = nullptr,
           *exercise_ = nullptr;
  std::vector<std::string> runs_;  // the run logs given
  std::vector<std::string> columns_;
  std::string x_column_ = "t", out_, check_file_;
  double t_max_ = 8.0;
  int exercise_number_ = 0;
  bool solution_ = false;
};

}  // namespace cpgwalk
