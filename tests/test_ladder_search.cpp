// The ladder's search on a made-up score: it climbs the rungs to a planted level, replays from
// its own record bit for bit, refuses a record that another search made, and gives the same
// record when split into shards rung by rung; its space-filling sample covers the box.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "gait/criteria.hpp"
#include "io/table.hpp"
#include "ladder/search.hpp"
#include "ladder/space_filling.hpp"

using namespace cpgwalk;

namespace {

// a made-up score: 0.9 (rung's departures + 1) at u = 0.6 everywhere, falling off with the mean
// square distance from it,
// so that rung 0 falls, rung 1 completes, rung 2 walks as the paper says, rung 3 is planted
void evaluateMadeUp(int, const LadderUnit& t, std::vector<LadderEval>& evals, size_t first) {
  for (size_t i = first; i < evals.size(); ++i) {
    double d2 = 0;
    for (double x : evals[i].u) d2 += (x - 0.6) * (x - 0.6);
    evals[i].score = 0.9 * double(t.admitted.size() + 1) * std::exp(-d2 / evals[i].u.size());
    evals[i].measures = {evals[i].u[0]};
  }
}

LadderSearch getSearch() {
  LadderSearch s = getLadder().search;
  s.evaluations = 120;
  s.space_filling = 40;
  s.starts = 2;
  return s;
}

LadderRun runAll(const LadderSearch& s, const LadderEvaluate& f, int unit_threads = 1) {
  LadderSearchOptions o;
  o.unit_threads = unit_threads;
  LadderRun run;
  while (!isLadderDone(getLadder(), run)) searchNextRung(getLadder(), s, run, f, o);
  return run;
}

std::string tableOf(const LadderRun& run, int only = -1) {
  return calcLadderSearchTable(getLadder(), run, only, {"m"}).str();
}

LadderRecord recordOf(const std::string& text) {
  return LadderRecord(DataTable::parse(text, "record.csv"), "record.csv", {"m"});
}

}  // namespace

TEST_CASE("the ladder search climbs a made-up score to a planted rung", "[ladder]") {
  const LadderRun run = runAll(getSearch(), evaluateMadeUp);
  REQUIRE(run.rungs.size() == 4);
  CHECK(getLadderLevel(getRungBest(run, run.rungs[0]).score) == 0);
  CHECK(getLadderLevel(getRungBest(run, run.rungs[1]).score) == 1);
  CHECK(getLadderLevel(getRungBest(run, run.rungs[2]).score) == 2);
  CHECK(getLadderLevel(getRungBest(run, run.rungs[3]).score) == 3);
  // every rung: the Latin hypercube (unit 0) and two CMA-ES starts sharing the rest
  for (const auto& rung : run.rungs) {
    REQUIRE(rung.units.size() == 3);
    CHECK(rung.units[0].start == 0);
    CHECK(rung.units[0].evals.size() == 40);
    // each start's share (40) in whole CMA-ES generations, rounded up
    const int n_box = int(calcRungBox(getLadder(), rung.units[1].admitted).size());
    const int generation = 4 + int(std::floor(3 * std::log(n_box)));
    CHECK(rung.units[1].budget == generation * ((40 + generation - 1) / generation));
    CHECK(rung.units[2].start == 2);
    // the hypercube holds one point in each of its 40 strata of every axis
    const size_t n = rung.units[0].admitted.size() + getLadder().omitted.size();
    for (size_t j = 0; j < n; ++j) {
      std::vector<int> strata(40, 0);
      for (size_t i : rung.units[0].evals) ++strata[size_t(run.evals[i].u[j] * 40)];
      CHECK(std::count(strata.begin(), strata.end(), 1) == 40);
    }
    CHECK(rung.sample_coverage.points == 40);
    // at least the budget: the hypercube and two whole-generation shares
    CHECK(rung.coverage.points >= 120);
    CHECK(rung.coverage.points == 40 + 2 * rung.units[1].budget);
    CHECK(rung.coverage.empty_radius <= rung.sample_coverage.empty_radius);
  }
  // rung r admits the file's first r departures
  CHECK(run.rungs[0].units[0].admitted.empty());
  CHECK(run.rungs[1].units[0].admitted == std::vector<std::string>{"A7"});
  CHECK(run.rungs[2].units[0].admitted == std::vector<std::string>{"A7", "A16"});
  CHECK(run.rungs[3].units[0].admitted == std::vector<std::string>{"A7", "A16", "A8"});
  // the units are independently seeded: the two starts begin apart
  CHECK(run.evals[run.rungs[1].units[1].evals[0]].u != run.evals[run.rungs[1].units[2].evals[0]].u);
}

TEST_CASE("the leave-one-out searches: each departure removed in turn, from paper.toml's values",
          "[ladder]") {
  LadderSearchOptions o;
  LadderRun run;
  const LadderSpec& spec = getLadder();
  const std::map<std::string, double> paper = getPaperValues(spec);
  for (int k = 0; k < 2; ++k) searchLeaveOneOut(spec, run, k, paper, evaluateMadeUp, o);
  REQUIRE(run.rungs.size() == 2);
  const auto& units = run.rungs[1].units;
  CHECK(units[0].departure == spec.departures[1].id);
  CHECK(units[0].admitted.size() == spec.departures.size() - 1);
  CHECK(std::find(units[0].admitted.begin(), units[0].admitted.end(), units[0].departure) ==
        units[0].admitted.end());
  size_t walks = 0;
  for (const auto& t : units) walks += t.evals.size();
  CHECK(walks >= size_t(spec.leave_one_out.evaluations));  // at least the budget
  CHECK(walks < size_t(spec.leave_one_out.evaluations + 20 * spec.leave_one_out.starts));
  // start 1's first mean is paper.toml's point: its first candidates spread around it
  const auto box = calcRungBox(spec, units[1].admitted);
  CHECK(box.size() == run.evals[units[1].evals[0]].u.size());
  CHECK_THROWS(searchLeaveOneOut(spec, run, 5, paper, evaluateMadeUp, o));
}

TEST_CASE("a Latin hypercube covers the box and a clump does not", "[ladder]") {
  const std::vector<BoxPoint> lhs = calcLatinHypercube(200, 4, 7);
  CHECK(lhs == calcLatinHypercube(200, 4, 7));  // seeded
  CHECK(lhs != calcLatinHypercube(200, 4, 8));
  for (int j = 0; j < 4; ++j) {
    std::vector<int> strata(200, 0);
    for (const auto& p : lhs) {
      REQUIRE(p[size_t(j)] >= 0.0);
      REQUIRE(p[size_t(j)] < 1.0);
      ++strata[size_t(p[size_t(j)] * 200)];
    }
    CHECK(std::count(strata.begin(), strata.end(), 1) == 200);
  }
  std::vector<BoxPoint> clump;  // the same count in the corner [0, 0.2]^4
  for (const auto& p : lhs) {
    BoxPoint q = p;
    for (auto& x : q) x *= 0.2;
    clump.push_back(q);
  }
  const BoxCoverage a = calcBoxCoverage(lhs, 4, 5000, 1), b = calcBoxCoverage(clump, 4, 5000, 1);
  CHECK(a.empty_radius < 0.35);
  CHECK(b.empty_radius > 0.75);        // the far corner is 0.8 from the clump
  CHECK(a.cells_min > 0.8);            // every face's 10 x 10 cells nearly all hit
  CHECK(b.cells_min == Approx(0.04));  // 2 x 2 of them
  CHECK(calcBoxCoverage({}, 4, 10, 1).empty_radius == 1.0);
}

TEST_CASE("the ladder search's CMA-ES units on several threads give the one-thread record",
          "[ladder]") {
  const LadderSearch s = getSearch();
  CHECK(tableOf(runAll(s, evaluateMadeUp, 3)) == tableOf(runAll(s, evaluateMadeUp, 1)));
}

TEST_CASE("the ladder search replays its record without a walk, bit for bit", "[ladder]") {
  const LadderSearch s = getSearch();
  const LadderRun run = runAll(s, evaluateMadeUp);
  const std::string text = tableOf(run);
  const LadderRecord record = recordOf(text);
  CHECK(record.getRungs() == 4);
  const LadderRun again = runAll(s, record.getEvaluator(getLadder()));
  REQUIRE(again.evals.size() == run.evals.size());
  for (size_t i = 0; i < run.evals.size(); ++i) {
    CHECK(again.evals[i].u == run.evals[i].u);
    CHECK(again.evals[i].score == run.evals[i].score);
  }
  CHECK(tableOf(again) == text);

  SECTION("a record of another search is refused") {
    LadderRun other = run;
    other.evals[run.rungs[1].units[0].evals[5]].u[0] += 1e-12;  // one key value off
    const LadderRecord bad = recordOf(tableOf(other));
    CHECK_THROWS_WITH(runAll(s, bad.getEvaluator(getLadder())),
                      Catch::Contains("rung 1 try 0 walk 5") &&
                          Catch::Contains("the record is not this search's"));
    LadderSearch more = s;
    more.evaluations = 240;  // a larger budget asks for walks the record does not have
    CHECK_THROWS_WITH(runAll(more, record.getEvaluator(getLadder())),
                      Catch::Contains("the search asks for walk"));
  }
}

TEST_CASE("the ladder search split into shards gives the one run's record", "[ladder]") {
  const LadderSearch s = getSearch();
  const LadderRun whole = runAll(s, evaluateMadeUp);
  LadderRun merged;
  LadderSearchOptions o;
  const int shards = 3;
  while (!isLadderDone(getLadder(), merged)) {
    const int r = int(merged.rungs.size());
    const size_t units = calcNextUnits(getLadder(), s, merged, o).size();
    LadderRecord parts;
    for (int i = 0; i < shards; ++i) {
      LadderRun shard = merged;  // the rungs before, as a replay gives them
      LadderSearchOptions so = o;
      so.skip.assign(units, true);
      bool any = false;
      for (size_t k = 0; k < units; ++k)
        if (int(k % shards) == i) so.skip[k] = false, any = true;
      if (!any) continue;
      searchNextRung(getLadder(), s, shard, evaluateMadeUp, so);
      const LadderRecord part = recordOf(tableOf(shard, r));
      if (i == 0)
        parts = part;
      else
        parts.add(part);
    }
    CHECK(parts.getUnits(r).size() == units);
    searchNextRung(getLadder(), s, merged, parts.getEvaluator(getLadder()), o);
  }
  CHECK(tableOf(merged) == tableOf(whole));
  // a unit in two parts is refused
  const LadderRecord a = recordOf(tableOf(whole, 0));
  LadderRecord b = recordOf(tableOf(whole, 0));
  CHECK_THROWS_WITH(b.add(a), Catch::Contains("rung 0 try 0 is also in"));
}

TEST_CASE("a set's number is read, a departure's choice word is no number") {
  const std::vector<std::string> sets = {"feedback.k_h=7.4", "cpg.adaptation_input=y",
                                         "torque.output_scale=1e-05"};
  CHECK(getSetValue(sets, "feedback.k_h") == 7.4);
  CHECK(getSetValue(sets, "torque.output_scale") == 1e-05);
  CHECK(std::isnan(getSetValue(sets, "cpg.adaptation_input")));
  CHECK(std::isnan(getSetValue(sets, "ankle.kp1")));
}
