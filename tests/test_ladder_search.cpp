// The ladder's search on a made-up score: it climbs the rungs to a planted level, replays from
// its own record bit for bit, refuses a record that another search made, and gives the same
// record when split into shards rung by rung.
#include <catch2/catch.hpp>
#include <cmath>

#include "gait/criteria.hpp"
#include "io/table.hpp"
#include "ladder/search.hpp"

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
  s.starts = 2;
  return s;
}

LadderRun runAll(const LadderSearch& s, const LadderEvaluate& f) {
  LadderSearchOptions o;
  o.starts = s.starts;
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
  // two starts per try: rung 0 and 1 have 2 units, rung 2 two per departure not yet admitted
  CHECK(run.rungs[0].units.size() == 2);
  CHECK(run.rungs[1].units.size() == 2);
  CHECK(run.rungs[2].units.size() == 2 * (getLadder().departures.size() - 1));
  CHECK(run.rungs[1].units[0].admitted == std::vector<std::string>{"A7"});
  // rung 2 tried every departure but the first, and kept one; rung 3 starts from its best
  CHECK(run.rungs[3].units[0].admitted.size() == 3);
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
  o.starts = s.starts;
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
