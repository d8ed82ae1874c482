// Every claim judged at every rung of the faithfulness ladder and over each rung's population
// of walks (the second half of `make ladder`; experiments/ladder.cpp is the search).
//
//   ladder_claims [--rung-dir data/params/ladder] [--population data/ladder/ladder-population.csv]
//                 [--jobs N] [--shard i/n | --merge A.csv B.csv ...] [common flags]
//
// The units: each rung file (<r>-<name>.toml, in rung order), judged on its own walks
// (report/judge.hpp: a walk of the ladder file's walk_duration, every variant); then each
// population walk (its rung file with its values), judged with the variants the claims read and
// a main walk of population_duration. Units run in parallel (one walk at a time each); a shard
// i/n judges the units with index % n == i and writes claims-ladder.part-i-of-n.csv, --merge
// joins the parts (every unit once, the same inputs: each row carries a hash of the rung files,
// the population file and the program version) into the same bytes as one run.
//
// data/claims-ladder.csv       claim, rung, file, departures, verdict, headline, value, checks
// data/claims-population.csv   claim, rung, asked, walks, walks_where_it_holds, partly, headline,
//                              defined, min, median, max (the headline number's spread over the
//                              walks where it is defined), checks; a rung without walks has
//                              walks = 0. checks: the fingerprint of the checks that judged it
//                              (kChecksFingerprint); the report shows no judgement older than a
//                              check.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "analysis/map.hpp"
#include "cpgwalk/checks_fingerprint.hpp"
#include "cpgwalk/version.hpp"
#include "harness.hpp"
#include "io/table.hpp"
#include "ladder/ladder.hpp"
#include "ladder/population.hpp"
#include "report/judge.hpp"
#include "report/population.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

struct Unit {
  int rung = 0;
  int member = -1;  // -1: the rung itself
  Params params;
};

// 64-bit FNV-1a in hex
std::string calcHash(const std::string& text) {
  unsigned long long h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

bool isVerdictWord(const std::string& w) {
  for (Verdict v : kAllVerdicts)
    if (w == getVerdictWord(v)) return true;
  return false;
}

std::string getVerdictWords() {
  std::string out;
  for (Verdict v : kAllVerdicts) out += (out.empty() ? "" : ", ") + std::string(getVerdictWord(v));
  return out;
}

// a number as formatNumber writes it: decimal digits, a sign, a point, an exponent, inf, nan
bool isDecimalNumber(const std::string& s) {
  if (s == "inf" || s == "-inf" || s == "nan") return true;
  size_t used = 0;
  try {
    (void)std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size() && s.find_first_of("xXpP") == std::string::npos;
}

// a value cut for a message
std::string cut(const std::string& s) {
  return s.size() <= 40 ? s : s.substr(0, 40) + fmt::format("... ({} characters)", s.size());
}

std::string cellNumber(double x) {
  return std::isfinite(x) ? formatNumber(x) : std::string();
}

}  // namespace

int main(int argc, char** argv) {
  std::string rung_dir, population_file, shard_text = "0/1";
  std::vector<std::string> merge;
  int jobs = 2;
  return runExperiment(
      argc, argv, "ladder_claims", "every claim at every rung of the ladder and over walks",
      [&](CLI::App& app) {
        app.add_option("--rung-dir", rung_dir,
                       "the rungs' parameter files (default: <data-dir>/params/ladder)");
        app.add_option("--population", population_file,
                       "the population walks (default: <data-dir>/ladder/ladder-population.csv)");
        addRangeOption(app, "--jobs", jobs, "units judged in parallel", 1, 256);
        app.add_option("--shard", shard_text, "judge the units with index % n == i only: i/n")
            ->capture_default_str();
        app.add_option("--merge", merge, "join these partial CSVs instead of judging")
            ->check(CLI::ExistingFile);
      },
      [&](Experiment& e) {
        const LadderSpec& spec = getLadder();
        LadderSearch s = spec.search;
        if (e.quick)
          s.walk_duration = s.population_duration = s.variant_duration =
              s.population_variant_duration = 1.0;
        const fs::path dir =
            rung_dir.empty() ? e.data_dir / "params" / "ladder" : fs::path(rung_dir);
        const fs::path pop_path = population_file.empty()
                                      ? e.dataPath("ladder/ladder-population.csv")
                                      : fs::path(population_file);
        // the rerun line names both, defaults resolved: what the run reads
        e.provenance.setRerunOption("--rung-dir", dir.string(), "--jobs");
        e.provenance.setRerunOption("--population", pop_path.string(), "--jobs");
        const MapShard shard = parseMapShard(shard_text);
        if (!merge.empty() && !shard.whole())
          throw ParamError("--merge and --shard: give one of them");

        // the rung files, in rung order, and the inputs' hash
        std::vector<std::pair<int, fs::path>> files;
        const std::regex name(R"(([0-9]+)-[A-Za-z0-9_.-]+\.toml)");
        if (!fs::is_directory(dir))
          throw ParamError(
              fmt::format("--rung-dir {}: no such folder (make ladder writes it)", dir.string()));
        for (const auto& entry : fs::directory_iterator(dir)) {
          std::smatch m;
          const std::string f = entry.path().filename().string();
          if (std::regex_match(f, m, name)) files.push_back({std::stoi(m[1]), entry.path()});
        }
        std::sort(files.begin(), files.end());
        for (size_t r = 0; r < files.size(); ++r)
          if (files[r].first != int(r))
            throw ParamError(fmt::format("--rung-dir {}: rung {} is missing (found {})",
                                         dir.string(), r, files[r].second.filename().string()));
        // what the run reads is no output of it (the rung files, the population, the parts)
        for (const auto& [r, path] : files) declareRunInput(path, "--rung-dir");
        declareRunInput(pop_path, "--population");
        for (const auto& part : merge) declareRunInput(part, "--merge");
        if (files.empty())
          throw ParamError(
              fmt::format("--rung-dir {}: no rung file <r>-<name>.toml (make ladder "
                          "writes them)",
                          dir.string()));
        std::string inputs = kVersion;
        std::vector<Unit> units;
        for (const auto& [r, path] : files) {
          inputs += readTextFile(path);
          units.push_back({r, -1, loadParams(path.string())});
        }
        const std::string pop_text = readTextFile(pop_path);
        inputs += pop_text;
        const DataTable pop = DataTable::parse(pop_text, pop_path.string());
        for (size_t k = 0; k < pop.rows(); ++k) {
          const int r = int(pop.col("rung")[k]);
          if (r < 0 || r >= int(files.size()))
            throw ParamError(fmt::format("{}: row {}: rung {} has no rung file in {}",
                                         pop_path.string(), k + 2, r, dir.string()));
          Unit u{r, int(pop.col("member")[k]), units[size_t(r)].params};
          std::vector<std::string> sets;
          for (const auto& c : pop.columns())
            if (c.find('.') != std::string::npos && std::isfinite(pop.col(c)[k]))
              sets.push_back(c + "=" + formatNumber(pop.col(c)[k]));
          applyOverrides(u.params, sets);
          units.push_back(std::move(u));
        }
        const std::string hash = calcHash(inputs);
        const auto& claims = getClaimTable();
        std::vector<std::string> columns = {"rung", "member", "inputs", "departures"};
        for (const auto& c : claims) {
          columns.push_back(std::string("verdict_") + c.id);
          columns.push_back(std::string("value_") + c.id);
        }

        MapTable table;
        if (!merge.empty()) {
          const std::vector<MapTable> parts = readMapParts(merge, e.params, e.provenance);
          table = mergeMapParts(parts, units.size());
          if (table.columns != columns)
            throw ParamError("--merge: the parts' columns are not those of the claim table");
          for (size_t k = 0; k < table.cells.size(); ++k)
            if (table.get(table.cells[k], "inputs") != hash)
              throw ParamError(fmt::format(
                  "--merge: unit {} was judged on other inputs (hash {}, these rung files and "
                  "population give {})",
                  table.cells[k], table.get(table.cells[k], "inputs"), hash));
          // every value as this program writes it: a verdict word, a number or empty
          for (size_t k = 0; k < table.cells.size(); ++k)
            for (const auto& c : claims) {
              const std::string& w = table.get(table.cells[k], std::string("verdict_") + c.id);
              if (!isVerdictWord(w))
                throw ParamError(
                    fmt::format("--merge: unit {}: verdict_{} = '{}': not a verdict ({})",
                                table.cells[k], c.id, cut(w), getVerdictWords()));
              const std::string& v = table.get(table.cells[k], std::string("value_") + c.id);
              if (!v.empty() && !isDecimalNumber(v))
                throw ParamError(fmt::format("--merge: unit {}: value_{} = '{}': not a number",
                                             table.cells[k], c.id, cut(v)));
            }
          e.say(fmt::format("merged {} parts: {} units", parts.size(), units.size()));
        } else {
          MapRunOptions ro;
          ro.jobs = jobs;
          ro.shard = shard;
          ro.label = "ladder_claims";
          e.say(fmt::format("{} rungs and {} population walks on {} jobs", files.size(), pop.rows(),
                            jobs));
          table = runMap(
              columns, units.size(),
              [&](size_t k) {
                const Unit& u = units[k];
                const bool rung = u.member < 0;
                const JudgeOptions o{rung ? s.walk_duration : s.population_duration,
                                     rung ? s.variant_duration : s.population_variant_duration, 1,
                                     rung};
                const Judgement j = judgeClaims(u.params, o);
                std::vector<std::string> row = {
                    std::to_string(u.rung), std::to_string(u.member), hash,
                    fmt::format("{}", fmt::join(getDepartures(calcReadings(u.params)), " "))};
                for (size_t c = 0; c < claims.size(); ++c) {
                  double v = NAN;
                  for (const auto& [n, x] : j.claims[c].numbers)
                    if (n == claims[c].headline) v = x;
                  row.push_back(getVerdictWord(j.claims[c].verdict));
                  row.push_back(cellNumber(v));
                }
                return row;
              },
              ro);
        }
        if (!shard.whole()) {
          const fs::path part =
              e.dataPath(fmt::format("claims-ladder.part-{}-of-{}.csv", shard.index, shard.count));
          writeWithSidecar(part, table.str(), e.params, e.provenance);
          e.say(fmt::format("wrote {} ({} units)", part.string(), table.cells.size()));
          return;
        }

        // claim x rung, each rung judged on its own walks
        std::string ladder_csv = "claim,rung,file,departures,verdict,headline,value,checks\n";
        for (const auto& c : claims)
          for (size_t r = 0; r < files.size(); ++r)
            ladder_csv += fmt::format(
                "{},{},{},{},{},{},{},{}\n", c.id, r, files[r].second.filename().string(),
                table.get(r, "departures"), table.get(r, std::string("verdict_") + c.id),
                c.headline, table.get(r, std::string("value_") + c.id), kChecksFingerprint);
        e.writeText("claims-ladder.csv", ladder_csv);

        // claim x rung over the population walks
        std::string pop_csv =
            "claim,rung,asked,walks,walks_where_it_holds,partly,headline,defined,min,median,"
            "max,checks\n";
        std::vector<std::vector<PopulationRow>> by_rung;
        for (size_t r = 0; r < files.size(); ++r) {
          std::vector<std::vector<Claim>> walks;
          for (size_t k = files.size(); k < units.size(); ++k) {
            if (units[k].rung != int(r)) continue;
            std::vector<Claim> judged;
            for (const auto& c : claims) {
              Claim cl;
              cl.id = c.id;
              const std::string w = table.get(k, std::string("verdict_") + c.id);
              for (Verdict v : kAllVerdicts)
                if (w == getVerdictWord(v)) cl.verdict = v;
              const std::string value = table.get(k, std::string("value_") + c.id);
              if (!value.empty()) {
                if (!isDecimalNumber(value))
                  throw ParamError(
                      fmt::format("unit {}: value_{} = '{}': not a number", k, c.id, cut(value)));
                cl.numbers.push_back({c.headline, std::stod(value)});
              }
              judged.push_back(std::move(cl));
            }
            walks.push_back(std::move(judged));
          }
          for (const PopulationRow& row : calcPopulationRows(walks))
            pop_csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", row.claim, r,
                                   s.population, row.walks, row.holds, row.partly, row.headline,
                                   row.defined, cellNumber(row.min), cellNumber(row.median),
                                   cellNumber(row.max), kChecksFingerprint);
        }
        e.writeText("claims-population.csv", pop_csv);
        e.say(fmt::format("wrote {} and {}", e.dataPath("claims-ladder.csv").string(),
                          e.dataPath("claims-population.csv").string()));
      });
}
