#pragma once
// The search of the faithfulness ladder (experiments/ladder.cpp), rung by rung, in units that
// can run apart and be replayed from a record of their scores; and the leave-one-out searches.
//
// Rung r admits the ladder file's first r departures (getRungDepartures). Its units: unit 0 is
// a seeded Latin hypercube of search.space_filling walks over the whole box (space_filling.hpp);
// units 1..search.starts are CMA-ES starts (src/optim/cmaes.hpp) in the box [0, 1]^n, each with
// an equal share of the rest of the budget (at least one generation) and restarted with twice
// the population (IPOP) from a uniform point while its share lasts. Unit 1 begins at the warm
// start (the previous rung's best walk; keys new to the box at their printed value, else
// mid-box; rung 0 and the leave-one-out searches: paper.toml's values), unit k > 1 at a uniform
// point drawn from its own seed. Unit k of rung r has seed search.seed + 1000 r + k. No unit
// depends on another's scores, so units run apart (shards). The rung's best walk is the best of
// all its units (ties: the lower unit), and the next rung starts from it. The ladder is done
// after the first rung whose best walk is planted (ladder level 3, gait/criteria.hpp, which the
// evaluator gives only to a walk planted at every robustness friction too) or when no departure
// is left.
//
// The search is a deterministic function of the scores its candidates get: replaying a record
// of them (LadderRecord, read from ladder-search.csv) gives every candidate's coordinates bit
// for bit without a walk, and checks them against the values the record holds. So a shard can
// search some units of rung R from the record of rungs 0..R-1, and a merge can check its parts.
//
// Inputs: the ladder file (LadderSpec), an evaluator (walks, or a record). State: LadderRun,
// every candidate and every rung so far. Limits: the units of a rung run one after the other
// in one process (a shard runs a subset): the Latin hypercube first, its walks in batches in
// parallel inside the evaluator, then the CMA-ES units, LadderSearchOptions::unit_threads at a
// time (the evaluator called from that many threads), appended in unit order.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "io/csv_table.hpp"
#include "io/table.hpp"
#include "ladder/ladder.hpp"
#include "ladder/space_filling.hpp"

namespace cpgwalk {

// one candidate walk of the search
struct LadderEval {
  int rung = 0, unit = 0;        // its rung, and its unit within the rung
  std::vector<double> u;         // [-] box coordinates in [0, 1]
  double score = 0.0;            // [-] calcLadderScore
  std::vector<double> measures;  // what the evaluator measured (the experiment's columns)
};

// a unit: the Latin hypercube (start 0) or one CMA-ES start (with restarts)
struct LadderUnit {
  std::string departure;              // the rung's newest departure ("" at rung 0; leave-one-out:
                                      // the departure left out)
  std::vector<std::string> admitted;  // every departure of the rung
  int start = 0;                      // 0: the Latin hypercube; 1: from the warm start; > 1 uniform
  uint64_t seed = 0;                  // [-] CMA-ES seed of its first run
  int budget = 0;                     // [-] walks
  int restarts = 0;                   // [-] IPOP restarts made
  std::vector<size_t> evals;          // its candidates, indices into LadderRun::evals
  size_t best = 0;                    // the best of them (index into LadderRun::evals)
};

struct LadderRung {
  int index = 0;
  std::vector<LadderUnit> units;
  size_t chosen = 0;  // the unit whose best walk scores highest
  // the rung's candidates on their box, over the Latin hypercube and over every candidate
  BoxCoverage sample_coverage, coverage;
};

struct LadderRun {
  std::vector<LadderEval> evals;
  std::vector<LadderRung> rungs;
};

// scores the candidates evals[first..] of `unit` (rung `rung`): sets score and measures
using LadderEvaluate = std::function<void(int rung, const LadderUnit& unit,
                                          std::vector<LadderEval>& evals, size_t first)>;

struct LadderSearchOptions {
  int lambda = 0;          // CMA-ES population (0: its default 4 + 3 ln n)
  int unit_threads = 1;    // CMA-ES units searched at once (the evaluator must be thread-safe)
  std::vector<bool> skip;  // units of the next rung not to search (a shard's others)
  std::function<void(const std::string&)> say;  // progress lines (may be empty)
};

// "falls", "completes", "walks as the paper says", "planted" (getLadderLevel's 0..3)
const char* getLadderLevelName(int level);
// the number a key has in `sets` ("key=value"), NaN when absent or a word (a departure's
// choice: cpg.adaptation_input=y)
double getSetValue(const std::vector<std::string>& sets, const std::string& key);

// the units of the rung after `run`'s last (not searched yet); empty when none is left
std::vector<LadderUnit> calcNextUnits(const LadderSpec& spec, const LadderSearch& s,
                                      const LadderRun& run, const LadderSearchOptions& o);
// the units of the search of leave-one-out entry k (spec.departures[k] left out)
std::vector<LadderUnit> calcLeaveOneOutUnits(const LadderSpec& spec, int k,
                                             const LadderSearchOptions& o);
// the search as LadderSearch (seed, budget, space-filling sample, starts) of leave-one-out
LadderSearch getLeaveOneOutSearch(const LadderSpec& spec);

// Searches the rung after `run`'s last and appends it: every unit, except those o.skip marks
// (they stay without candidates). The chosen unit is among the searched ones.
void searchNextRung(const LadderSpec& spec, const LadderSearch& s, LadderRun& run,
                    const LadderEvaluate& evaluate, const LadderSearchOptions& o);

// Searches leave-one-out entry k (`run`'s rungs are the entries 0..k-1; entry k is appended):
// every unit but those o.skip marks, unit 1 from `warm` (paper.toml's values, by key, file units)
void searchLeaveOneOut(const LadderSpec& spec, LadderRun& run, int k,
                       const std::map<std::string, double>& warm, const LadderEvaluate& evaluate,
                       const LadderSearchOptions& o);

// whether the ladder ends with `run`'s last rung (planted, or no departure left)
bool isLadderDone(const LadderSpec& spec, const LadderRun& run);

// the best walk of a rung (its chosen unit's best)
const LadderEval& getRungBest(const LadderRun& run, const LadderRung& rung);

// every candidate of the rung (all its units), in unit order
std::vector<size_t> getChosenCandidates(const LadderRung& rung);

// The candidates of `run` as a search table (ladder-search.csv): columns rung, try (the unit),
// evaluation (within the unit), score, level, the measures named (LadderEval::measures in that
// order), then every key of every unit's box (file units, NaN where a unit's box lacks it);
// rows of every rung, or of rung `only` when >= 0, unit by unit.
CsvTable calcLadderSearchTable(const LadderSpec& spec, const LadderRun& run, int only,
                               const std::vector<std::string>& measures);

// A record of a search: the rows of ladder-search.csv (or a shard's part), one per candidate,
// with columns rung, try (the unit), evaluation (within the unit), score, the measures named
// and each searched key's value in file units (NaN where the unit's box lacks it).
class LadderRecord {
 public:
  LadderRecord() = default;
  // `name` is used in messages
  LadderRecord(const DataTable& table, const std::string& name, std::vector<std::string> measures);
  // the rungs present (0..getRungs()-1 each with some row)
  int getRungs() const;
  // the units of rung r that have rows
  std::vector<int> getUnits(int rung) const;
  // how many walks of unit `unit` of rung r the record holds
  size_t countWalks(int rung, int unit) const;
  // adds another record's rows (a part); throws OutputError when a unit is in both
  void add(const LadderRecord& other);
  // An evaluator that gives each candidate the score and measures the record holds for it and
  // checks that the record's key values are those of the candidate's coordinates. Throws
  // OutputError (naming the record, rung, unit and walk) when the record has no such row or its
  // values differ: the record was not made by this search.
  LadderEvaluate getEvaluator(const LadderSpec& spec) const;

 private:
  struct Row {
    double score = 0.0;
    std::vector<double> measures;
    std::map<std::string, double> values;  // key -> file value
  };
  std::string name_;
  std::vector<std::string> measures_;
  std::map<std::pair<int, int>, std::vector<Row>> rows_;  // (rung, unit) -> rows in order
};

}  // namespace cpgwalk
