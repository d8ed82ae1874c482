#pragma once
// The faithfulness ladder in the report: the claims x rungs table and, for each claim the
// package's walk does not reproduce, whether any rung or any walk of a population does, and at
// which departures. Read from what `make ladder` writes (experiments/ladder_claims.cpp):
//
//   data/claims-ladder.csv       claim, rung, file, departures, verdict, headline, value, checks
//   data/claims-population.csv   claim, rung, asked, walks, walks_where_it_holds, partly,
//                                headline, defined, min, median, max, checks
// (checks: the checks' fingerprint the judgement was made with, kChecksFingerprint)

#include <string>
#include <vector>

#include "report/claims.hpp"

namespace cpgwalk {

struct LadderClaimRow {
  std::string claim;
  int rung = 0;
  std::string file;        // the rung's parameter file
  std::string departures;  // space-separated ids
  std::string verdict;     // getVerdictWord
  std::string headline;
  double value = 0.0;  // NaN when not defined
  std::string checks;  // the checks' fingerprint that judged it
};

struct PopulationClaimRow {
  std::string claim;
  int rung = 0, asked = 0, walks = 0, holds = 0, partly = 0;
  std::string headline;
  int defined = 0;
  double min = 0.0, median = 0.0, max = 0.0;  // NaN when defined == 0
  std::string checks;                         // the checks' fingerprint that judged it
};

// whether every row was judged with these checks (`fingerprint`, kChecksFingerprint)
bool isJudgedWith(const std::vector<LadderClaimRow>& ladder,
                  const std::vector<PopulationClaimRow>& population,
                  const std::string& fingerprint);

// parse the two CSVs; throw OutputError naming `source`, the line and what is wrong
std::vector<LadderClaimRow> parseLadderClaims(const std::string& text, const std::string& source);
std::vector<PopulationClaimRow> parsePopulationClaims(const std::string& text,
                                                      const std::string& source);

// The markdown: a claims x rungs table (each cell the rung's verdict and, where the rung has a
// population, how many of its walks reproduce the claim), the package's walk (`claims`, judged
// on the parameter file) as the last column, then one line per claim the package's walk does
// not reproduce (or only partly): the rungs and populations that reproduce it and their
// departures, or that none does.
// `judged_by`: what judged the rungs ("cpgwalk 0.1.0+abc", from the ladder CSV's sidecar), named
// with a note that claims changed or added since are judged by their earlier check or absent
std::string calcLadderSection(const std::vector<LadderClaimRow>& ladder,
                              const std::vector<PopulationClaimRow>& population,
                              const std::vector<Claim>& claims, const std::string& judged_by = "");

}  // namespace cpgwalk
