#pragma once
// The faithfulness ladder: which parameters each rung admits, from the paper's printed values
// (rung 0) to the planted walk. Its definition is data/params/ladder.toml (embedded at build
// time, parsed and validated by parseLadderText); experiments/ladder.cpp searches every rung.
//
// A rung's parameters: the parameter file (data/params/paper.toml) with the [printed] overrides
// (every value the package departs from set back to the paper's, and the ladder's fall rule: a
// fall is the trunk's fall), the fixed `sets` of each admitted departure (rung r admits the
// file's first r departures), then a point u in [0, 1]^n of the rung's search box mapped to the
// box's keys (linearly, or in the logarithm for `log` keys). The box is the [[omitted]] keys
// (values the paper does not give), then each admitted departure's keys in the order admitted. A
// searched standing posture keeps the sole flat: init.ankle_pitch_deg = init.knee_deg -
// init.hip_pitch_deg (eq. 11's reading, A4); the printed start has all three at 0.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "params/params.hpp"

namespace cpgwalk {

// one searched key and its box, in the parameter file's units
struct SearchKey {
  std::string key;   // "feedback.k_h"
  double lo = 0.0;   // lower bound (file units)
  double hi = 1.0;   // upper bound (file units), > lo
  bool log = false;  // searched in log(value): lo > 0
};

// a departure from a printed or stated value (paper/ambiguities.md)
struct Departure {
  std::string id;                 // the ambiguity entry: "A7"
  std::string name;               // file-name part: "output-scale"
  std::string about;              // what it changes, one line
  std::vector<SearchKey> keys;    // searched from the rung that admits it on
  std::vector<std::string> sets;  // fixed `section.key=value` overrides
};

// the search of every rung ([search] of the ladder file)
struct LadderSearch {
  uint64_t seed = 1;           // [-] rung r, unit k: seed + 1000 r + k
  int evaluations = 0;         // [-] candidate walks per rung (space-filling sample + CMA-ES)
  int space_filling = 0;       // [-] of them, the Latin hypercube over the box (unit 0)
  int starts = 1;              // [-] CMA-ES starts per rung (units 1..starts; ladder/search.hpp)
  double eval_duration = 0.0;  // [s] each candidate's walk
  double sigma0 = 0.0;         // [-] CMA-ES initial step in box units
  double warm_sigma0 = 0.0;    // [-] ... of the first start, from the warm start (0: sigma0)
  int population = 0;          // [-] walks judged per rung
  double distinct = 0.0;       // [-] min. largest key difference between two of them, box units
  double walk_duration = 0.0;  // [s] a rung's main walk
  double population_duration = 0.0;          // [s] a population member's main walk
  double variant_duration = 0.0;             // [s] every walk variant of a rung
  double population_variant_duration = 0.0;  // [s] every walk variant of a population member
};

// the leave-one-out search ([leave_one_out]): each departure removed in turn, the box searched
// again from paper.toml's values
struct LeaveOneOut {
  uint64_t seed = 1;       // [-] departure k (file order), unit j: seed + 1000 k + j
  int evaluations = 0;     // [-] walks per departure left out
  int space_filling = 0;   // [-] of them, the Latin hypercube
  int starts = 1;          // [-] CMA-ES starts (the first from paper.toml's values)
  double warm_sigma0 = 0;  // [-] the first start's CMA-ES step, box units (0: search.sigma0)
};

struct LadderSpec {
  LadderSearch search;
  LeaveOneOut leave_one_out;
  std::vector<std::string> printed;   // overrides back to the printed values
  std::vector<std::string> fall;      // the ladder's fall rule (sim.fall_* overrides)
  std::vector<SearchKey> omitted;     // searched at every rung
  std::vector<Departure> departures;  // in the file's order (ties go to the earlier)
};

// Parses and validates a ladder file's text: known keys only, every box lo < hi (lo > 0 for log),
// keys and sets that apply to defaultParams(), unique departure ids and names, no key in two
// places, a space-filling sample smaller than the budget and at least one walk per start. Throws
// ParamError, one line naming `source`, the table, key, value and what is allowed.
LadderSpec parseLadderText(const std::string& text, const std::string& source);
// data/params/ladder.toml as embedded, parsed once
std::string_view getLadderToml();
const LadderSpec& getLadder();

// the departure of that id; throws ParamError naming the ids
const Departure& getDeparture(const LadderSpec& spec, const std::string& id);

// the departures rung r admits: the file's first r
std::vector<std::string> getRungDepartures(const LadderSpec& spec, int rung);
// every departure but `id`, in file order (leave-one-out)
std::vector<std::string> getDeparturesBut(const LadderSpec& spec, const std::string& id);

// the rung's search box: the omitted keys, then each admitted departure's (by id, in order)
std::vector<SearchKey> calcRungBox(const LadderSpec& spec,
                                   const std::vector<std::string>& admitted);

// paper.toml's value (file units) of every key of every box of the ladder (the omitted keys and
// every departure's), as embedded
std::map<std::string, double> getPaperValues(const LadderSpec& spec);

// the printed base: `paper` with spec.printed and spec.fall applied
Params calcPrintedParams(const Params& paper, const LadderSpec& spec);

// The overrides of a rung's candidate u (one value in [0, 1] per key of its box): the admitted
// departures' fixed sets, each key's value ("key=%.6g", file units) and, when the posture is
// searched, the standing ankle (knee - hip of the values as written).
std::vector<std::string> calcRungSets(const Params& printed, const LadderSpec& spec,
                                      const std::vector<std::string>& admitted,
                                      const std::vector<double>& u);
// ... applied to the printed base
Params calcRungParams(const Params& printed, const LadderSpec& spec,
                      const std::vector<std::string>& admitted, const std::vector<double>& u);

// a key's value in file units at box coordinate u in [0, 1] (clamped), and back
double calcBoxValue(const SearchKey& k, double u);
double calcBoxCoordinate(const SearchKey& k, double value);

// the largest coordinate difference of two box points (the population's distance)
double calcBoxDistance(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace cpgwalk
