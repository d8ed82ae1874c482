#pragma once
// The subcommands for looking at runs and for the exercises:
//   cpgwalk plot RUN.csv --columns a,b [--x col] [--out run/F.png|pdf] [--stats]
//   cpgwalk compare A.csv B.csv [--columns a,b] [--out run/F.png|pdf]
//   cpgwalk animate RUN.csv [--out run/F.gif] [--t-max S]
//   cpgwalk view RUN.csv [--out run/F.html]
//   cpgwalk joint                                  the single joint of Fig. 2 (exercise 4)
//   cpgwalk exercise N [--check answers.toml [--reveal] | --template F | --reference F]
//   cpgwalk exercise N --student ID [--template F | --check F | --reference F | --params-out F]
//   cpgwalk exercise grade DIR [--out grades.csv]
//   cpgwalk exercise all --solutions paper/solutions.md
// Outputs go to the scratch folder run/ unless --out says otherwise.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "plot/run_plots.hpp"

namespace cpgwalk {

class CourseworkCommands {
 public:
  void add(CLI::App& app, ParamOptions& popts);
  // one of these subcommands was given
  bool parsed() const;
  int run(const Params& p, const Provenance& prov) const;

 private:
  CLI::App *plot_ = nullptr, *compare_ = nullptr, *animate_ = nullptr, *view_ = nullptr,
           *exercise_ = nullptr, *joint_ = nullptr;
  std::vector<std::string> runs_;  // the run logs given
  std::vector<std::string> columns_;
  std::string x_column_ = "t", out_, check_file_, summary_;
  TimeWindow window_;  // plot --from, --to [s]
  double t_max_ = 8.0;
  std::string exercise_arg_, template_file_, reference_file_, solutions_file_;
  std::string student_, student_params_, grade_dir_, grades_file_;  // instructor mode
  double joint_period_ = 0.0;
  bool stats_ = false, reveal_ = false, force_ = false;
  const ParamOptions* popts_ = nullptr;
};

}  // namespace cpgwalk
