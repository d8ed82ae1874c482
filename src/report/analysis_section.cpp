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

std::optional<std::string> calcTextWithBlock(const std::string& text, const char* begin,
                                             const char* end, const std::string& body) {
  const auto a = text.find(begin), b = text.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a) return std::nullopt;
  return text.substr(0, a) + begin + "\n" + body + text.substr(b);
}

std::string calcReportWithAnalysis(const std::string& report, const std::string& body) {
  const auto r = calcTextWithBlock(report, kAnalysisBegin, kAnalysisEnd, kHeading + body);
  return r ? *r : report + "\n" + makeBlock(body);
}

}  // namespace cpgwalk
