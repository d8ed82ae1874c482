// The report's analysis section: written by make analysis, kept by make figures.
#include <catch2/catch.hpp>

#include "report/analysis_section.hpp"

using namespace cpgwalk;

TEST_CASE("the analysis section survives a rewrite of the report and is replaced by the next") {
  const std::string none = getAnalysisSection("# Reproduction report\n");
  CHECK_THAT(none, Catch::Contains("run `make analysis`"));
  // make analysis writes it into a report that has only the note ...
  const std::string report = "# Reproduction report\n\n" + none + "\nprovenance\n";
  const std::string with = calcReportWithAnalysis(report, "### Push recovery\n\n12 phases.\n\n");
  CHECK_THAT(with, Catch::Contains("12 phases.") && Catch::EndsWith("\nprovenance\n"));
  CHECK_THAT(with, !Catch::Contains("run `make analysis`"));
  // ... the claims program's next report keeps it as it is ...
  const std::string section = getAnalysisSection(with);
  CHECK(with.find(section) != std::string::npos);
  CHECK_THAT(section, Catch::StartsWith(kAnalysisBegin) && Catch::Contains("12 phases."));
  // ... and the next make analysis replaces it
  const std::string next = calcReportWithAnalysis(with, "### Slopes\n\n21 cells.\n\n");
  CHECK_THAT(next, Catch::Contains("21 cells.") && !Catch::Contains("12 phases."));
  CHECK(next.size() == with.size() - std::string("### Push recovery\n\n12 phases.\n\n").size() +
                           std::string("### Slopes\n\n21 cells.\n\n").size());
}
