#include "report/ladder_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "files/output.hpp"
#include "io/table.hpp"

namespace cpgwalk {

namespace {

// the comma-separated cells of each data line, with the header checked
std::vector<std::vector<std::string>> readCsvCells(const std::string& text,
                                                   const std::string& source,
                                                   const std::string& header) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != header)
    throw OutputError(fmt::format("{}:1: the header must be '{}'", source, header));
  const size_t n = size_t(std::count(header.begin(), header.end(), ',')) + 1;
  std::vector<std::vector<std::string>> rows;
  for (int k = 2; std::getline(in, line); ++k) {
    std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() != n)
      throw OutputError(
          fmt::format("{}:{}: {} cells where the header has {}", source, k, cells.size(), n));
    rows.push_back(std::move(cells));
  }
  return rows;
}

double toNumber(const std::string& s, const std::string& source) {
  if (s.empty()) return NAN;
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw OutputError(fmt::format("{}: '{}' is not a number", source, s));
}

int toInt(const std::string& s, const std::string& source) {
  const double v = toNumber(s, source);
  if (!std::isfinite(v) || v != std::floor(v) || v < 0)
    throw OutputError(fmt::format("{}: '{}' is not a count", source, s));
  return int(v);
}

const char* shortVerdict(const std::string& word) {
  return word == "reproduced"     ? "**yes**"
         : word == "partly"       ? "partly"
         : word == "reported"     ? "reported"
         : word == "inconclusive" ? "inconclusive"
                                  : "no";
}

std::string joinIds(const std::string& departures) {
  std::string out = departures;
  std::replace(out.begin(), out.end(), ' ', ',');
  for (size_t i = out.find(','); i != std::string::npos; i = out.find(',', i + 2))
    out.insert(i + 1, " ");
  return out.empty() ? "none" : out;
}

}  // namespace

std::vector<LadderClaimRow> parseLadderClaims(const std::string& text, const std::string& source) {
  std::vector<LadderClaimRow> out;
  for (const auto& c :
       readCsvCells(text, source, "claim,rung,file,departures,verdict,headline,value,checks"))
    out.push_back(
        {c[0], toInt(c[1], source), c[2], c[3], c[4], c[5], toNumber(c[6], source), c[7]});
  return out;
}

std::vector<PopulationClaimRow> parsePopulationClaims(const std::string& text,
                                                      const std::string& source) {
  std::vector<PopulationClaimRow> out;
  for (const auto& c : readCsvCells(text, source,
                                    "claim,rung,asked,walks,walks_where_it_holds,partly,headline,"
                                    "defined,min,median,max,checks"))
    out.push_back({c[0], toInt(c[1], source), toInt(c[2], source), toInt(c[3], source),
                   toInt(c[4], source), toInt(c[5], source), c[6], toInt(c[7], source),
                   toNumber(c[8], source), toNumber(c[9], source), toNumber(c[10], source), c[11]});
  return out;
}

bool isJudgedWith(const std::vector<LadderClaimRow>& ladder,
                  const std::vector<PopulationClaimRow>& population,
                  const std::string& fingerprint) {
  return std::all_of(ladder.begin(), ladder.end(),
                     [&](const LadderClaimRow& r) { return r.checks == fingerprint; }) &&
         std::all_of(population.begin(), population.end(),
                     [&](const PopulationClaimRow& r) { return r.checks == fingerprint; });
}

std::string calcLadderSection(const std::vector<LadderClaimRow>& ladder,
                              const std::vector<PopulationClaimRow>& population,
                              const std::vector<Claim>& claims, const std::string& judged_by) {
  std::map<int, std::pair<std::string, std::string>> rungs;  // file, departures
  for (const auto& r : ladder) rungs[r.rung] = {r.file, r.departures};
  if (rungs.empty()) return "The ladder has not been run (`make ladder`).\n";
  auto find = [&](const std::string& claim, int rung) -> const LadderClaimRow* {
    for (const auto& r : ladder)
      if (r.claim == claim && r.rung == rung) return &r;
    return nullptr;
  };
  auto findPop = [&](const std::string& claim, int rung) -> const PopulationClaimRow* {
    for (const auto& r : population)
      if (r.claim == claim && r.rung == rung) return &r;
    return nullptr;
  };
  std::string out = "| claim |";
  std::string rule = "| --- |";
  std::string prev;
  for (const auto& [r, fd] : rungs) {
    // the departure this rung adds to the one before
    std::set<std::string> before;
    std::istringstream ps(prev), cs(fd.second);
    for (std::string id; ps >> id;) before.insert(id);
    std::string added;
    for (std::string id; cs >> id;)
      if (!before.count(id)) added += (added.empty() ? "" : ", ") + id;
    out += r == 0 ? fmt::format(" rung 0: as printed |")
                  : fmt::format(" rung {}: + {} |", r, added.empty() ? "-" : added);
    rule += " --- |";
    prev = fd.second;
  }
  out += " paper.toml |\n" + rule + " --- |\n";
  for (const auto& c : claims) {
    out += "| " + c.id + " |";
    for (const auto& [r, fd] : rungs) {
      const LadderClaimRow* row = find(c.id, r);
      const PopulationClaimRow* pop = findPop(c.id, r);
      std::string cell = row ? shortVerdict(row->verdict) : "-";
      if (pop && pop->walks > 0 && row && row->verdict != "reported")
        cell += fmt::format(" ({}/{})", pop->holds, pop->walks);
      out += " " + cell + " |";
    }
    out += std::string(" ") + shortVerdict(getVerdictWord(c.verdict)) + " |\n";
  }
  out +=
      "\nEach rung's verdict is judged on its own walks: the rung's parameter file (named "
      "below) walked from standing with every variant on it. In brackets: in how many walks "
      "of the rung's population the claim is reproduced (the best distinct walks of the "
      "rung's search that walk as the paper says; no bracket where its search found none).";
  if (!judged_by.empty())
    out += fmt::format(
        " The rungs and populations were judged by {} with the checks of this version (each "
        "row carries their fingerprint); a judgement made with other checks is not shown "
        "(`make ladder` judges every rung again).",
        judged_by);
  out += "\n\n";
  for (const auto& [r, fd] : rungs) {
    const PopulationClaimRow* pop = findPop("C1", r);
    out += fmt::format("- rung {}: `data/params/ladder/{}`, departures {}; population: {}\n", r,
                       fd.first, joinIds(fd.second),
                       pop && pop->walks > 0
                           ? fmt::format("{} walks of {} asked", pop->walks, pop->asked)
                           : std::string("none"));
  }
  out +=
      "\nWhat the package's walk does not reproduce or leaves inconclusive, and whether any "
      "rung or population walk reproduces it:\n\n";
  int listed = 0;
  for (const auto& c : claims) {
    if (c.verdict != Verdict::kNotReproduced && c.verdict != Verdict::kPartly &&
        c.verdict != Verdict::kInconclusive)
      continue;
    ++listed;
    std::vector<std::string> where;
    for (const auto& [r, fd] : rungs) {
      const LadderClaimRow* row = find(c.id, r);
      const PopulationClaimRow* pop = findPop(c.id, r);
      std::string w;
      if (row && row->verdict == "reproduced") w = fmt::format("at rung {}", r);
      if (pop && pop->holds > 0)
        w += fmt::format("{}in {} of {} walks of rung {}", w.empty() ? "" : " and ", pop->holds,
                         pop->walks, r);
      if (!w.empty()) where.push_back(w + " (departures " + joinIds(fd.second) + ")");
    }
    std::string list;
    for (const auto& w : where) list += (list.empty() ? "" : "; ") + w;
    const bool judged = std::any_of(ladder.begin(), ladder.end(),
                                    [&](const LadderClaimRow& r) { return r.claim == c.id; });
    out += fmt::format("- **{}** ({}): {}\n", c.id, calcVerdictText(c),
                       !judged         ? "not judged at the rungs (the ladder's judgement has no "
                                         "row for it)."
                       : where.empty() ? "no rung and no walk of a population reproduces it."
                                       : "reproduced " + list + ".");
  }
  if (listed == 0) out += "- every claim is reproduced on the package's walk.\n";
  return out;
}

}  // namespace cpgwalk
