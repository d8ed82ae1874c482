#include "report/analysis_section.hpp"

#include <cstring>

namespace cpgwalk {

namespace {

constexpr const char* kHeading = "## Beyond the paper: stability and robustness\n\n";

std::string makeBlock(const std::string& body) {
  return std::string(kAnalysisBegin) + "\n" + kHeading + body + kAnalysisEnd + "\n";
}

}  // namespace

std::string getAnalysisSection(const std::string& report) {
  const auto a = report.find(kAnalysisBegin), b = report.find(kAnalysisEnd);
  if (a == std::string::npos || b == std::string::npos || b < a)
    return makeBlock("Not generated yet: run `make analysis`.\n\n");
  return report.substr(a, b + std::strlen(kAnalysisEnd) - a) + "\n";
}

std::string calcReportWithAnalysis(const std::string& report, const std::string& body) {
  const auto a = report.find(kAnalysisBegin), b = report.find(kAnalysisEnd);
  if (a == std::string::npos || b == std::string::npos || b < a)
    return report + "\n" + makeBlock(body);
  std::string tail = report.substr(b + std::strlen(kAnalysisEnd));
  if (!tail.empty() && tail[0] == '\n') tail.erase(0, 1);
  return report.substr(0, a) + makeBlock(body) + tail;
}

}  // namespace cpgwalk
