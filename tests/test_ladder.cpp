// The faithfulness ladder: its file validated, a rung's parameters built from it, the ladder's
// score ordering the two levels of a walk, the population picked and judged on made-up walks,
// the report's claims x rungs section computed from made-up CSVs.
#include <catch2/catch.hpp>
#include <cmath>

#include "gait/criteria.hpp"
#include "io/output.hpp"
#include "ladder/ladder.hpp"
#include "ladder/population.hpp"
#include "made_up_gait.hpp"
#include "report/claims.hpp"
#include "report/ladder_section.hpp"

using namespace cpgwalk;

namespace {

// the built-in ladder file with one line replaced (the line must be there)
std::string withLine(const std::string& from, const std::string& to) {
  std::string t(getLadderToml());
  const size_t i = t.find(from);
  REQUIRE(i != std::string::npos);
  return t.replace(i, from.size(), to);
}

std::string errorOf(const std::string& text) {
  try {
    parseLadderText(text, "bad.toml");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

Claim claimOf(const std::string& id, Verdict v, double value) {
  Claim c;
  c.id = id;
  c.verdict = v;
  for (const auto& spec : getClaimTable())
    if (spec.id == id) c.numbers.push_back({spec.headline, value});
  return c;
}

}  // namespace

TEST_CASE("the built-in ladder file parses: rung 0 as printed, rung 1 adds the output scale") {
  const LadderSpec& spec = getLadder();
  CHECK(spec.departures.size() == 6);
  REQUIRE(std::count_if(spec.departures.begin(), spec.departures.end(),
                        [](const Departure& d) { return d.first; }) == 1);
  CHECK(spec.departures.front().id == "A7");
  CHECK(spec.departures.front().first);
  // every departure is a departure by the verdict rule, and the printed base has none of them
  for (const auto& d : spec.departures) CHECK(getReadingKind(d.id) == ReadingKind::kDeparture);
  const Params printed = calcPrintedParams(defaultParams(), spec);
  CHECK(getDepartures(calcReadings(printed)).empty());
  CHECK(printed.torque.output_scale == 1.0);
  CHECK(printed.torque.gain_scale == 1.0);
  CHECK(printed.init.hip_pitch == 0.0);
  CHECK(printed.limits.knee_min == Approx(-printed.limits.knee));  // 50 deg both ways
  // the paper's printed values stay as printed: Table II and Sec. III-B
  CHECK(printed.cpg.u0 == 5.0);
  CHECK(printed.torque.kp_h == 300.0);
  // the forced readings are in every rung
  for (const char* r : {"A1", "A2", "A3", "A4"}) {
    INFO(r);
    const auto readings = calcReadings(printed);
    CHECK(std::find(readings.begin(), readings.end(), r) != readings.end());
  }
}

TEST_CASE("a rung's parameters: the box's values, the departures' sets, the ankle kept flat") {
  const LadderSpec& spec = getLadder();
  const Params printed = calcPrintedParams(defaultParams(), spec);
  const std::vector<std::string> adm = {"A7", "A15", "A17"};
  const auto box = calcRungBox(spec, adm);
  REQUIRE(box.size() == spec.omitted.size() + 1 + 2);
  std::vector<double> u(box.size(), 0.0);
  u.back() = 1.0;  // the knee at the top of its box (30 deg), the hip at 0
  const Params p = calcRungParams(printed, spec, adm, u);
  CHECK(p.torque.output_scale == Approx(0.05));  // A7's lower bound
  CHECK(p.init.knee * 180 / M_PI == Approx(30.0));
  CHECK(p.init.ankle_pitch * 180 / M_PI == Approx(30.0));  // knee - hip
  CHECK(p.limits.knee_min == 0.0);                         // A17's set
  CHECK(getDepartures(calcReadings(p)) == std::vector<std::string>{"A7", "A15", "A17"});
  // log keys map log-uniformly; coordinates round-trip
  const SearchKey g{"torque.gain_scale", 0.02, 1.0, true};
  CHECK(calcBoxValue(g, 0.5) == Approx(std::sqrt(0.02)));
  CHECK(calcBoxCoordinate(g, calcBoxValue(g, 0.3)) == Approx(0.3));
  CHECK_THROWS_WITH(calcRungSets(printed, spec, adm, {0.5}),
                    Catch::Contains("a candidate of 1 values for a box of"));
}

TEST_CASE("bad ladder files: one line naming the file, table, key and what is allowed") {
  CHECK_THAT(errorOf(withLine("seed = 1 ", "seed = -1 ")),
             Catch::Contains("bad.toml:") && Catch::Contains("[search]: seed = -1") &&
                 Catch::Contains("must be an integer in [0,"));
  CHECK_THAT(errorOf(withLine("key = \"feedback.k_h\"", "key = \"feedback.k_x\"")),
             Catch::Contains("omitted[1]: key = 'feedback.k_x'") &&
                 Catch::Contains("must be a key of the parameter file"));
  CHECK_THAT(errorOf(withLine("lo = 0.0\nhi = 10.0", "lo = 10.0\nhi = 0.0")),
             Catch::Contains("omitted[1]: hi = 0.0: must be above lo = 10"));
  CHECK_THAT(errorOf(withLine("lo = 0.02, hi = 1.0, log = true", "lo = 0.0, hi = 1.0, log = true")),
             Catch::Contains("departure[2].keys[1]: lo = 0.0") &&
                 Catch::Contains("above 0 for a key searched in its logarithm"));
  CHECK_THAT(errorOf(withLine("id = \"A13\"", "id = \"A7\"")),
             Catch::Contains("departure[2]: id = 'A7': must be unique"));
  CHECK_THAT(errorOf(withLine("first = true\n", "")),
             Catch::Contains("first = true: must be given to exactly one departure (given to 0)"));
  CHECK_THAT(
      errorOf(withLine("sets = [\"limits.knee_min_deg=0\"]", "sets = [\"limits.knee_min_deg=9\"]")),
      Catch::Contains("departure[6]: sets =") && Catch::Contains("must apply"));
  CHECK_THAT(errorOf(withLine("\n[printed]\n", "\n[printd]\n")), Catch::Contains("unknown key"));
  CHECK_THAT(errorOf(withLine("key = \"ground.mu\"", "key = \"torque.output_scale\"")),
             Catch::Contains("must not be searched twice"));
  CHECK_THAT(errorOf("[search"), Catch::Contains("bad.toml:1:") && Catch::Contains("syntax"));
}

TEST_CASE("the ladder score orders fell < completes < walks as the paper says < planted") {
  const WalkCriteria c = defaultParams().criteria;
  const GaitSummary planted = makePlantedGait();
  GaitSummary skate = planted;  // the loaded feet slide a fifth of the stride
  skate.footfall.slide_p90 = 0.025;
  GaitSummary hop = planted;  // both feet off the ground 5 % of the time
  hop.flight_fraction = 0.05;
  GaitSummary shuffle = planted;  // no clean stride period
  shuffle.stride_period_s = NAN;
  GaitSummary stand = planted;
  stand.speed_mps = 0.0;
  GaitSummary drag = skate;  // feet dragged along the ground: 1 mm of swing clearance
  drag.footfall.clearance_p10 = 0.001;
  const double d = 20.0;
  CHECK(getLadderLevel(calcLadderScore(planted, false, 7.0, d, c)) == 0);
  CHECK(calcLadderScore(planted, false, 7.0, d, c) == Approx(0.35));
  for (const GaitSummary* g : {&hop, &shuffle, &stand, &drag}) {
    CHECK(getLadderLevel(calcLadderScore(*g, true, d, d, c)) == 1);
    CHECK_FALSE(calcPaperWalkVerdict(*g, true, c).walks());
  }
  CHECK(calcPaperWalkVerdict(skate, true, c).walks());
  CHECK_FALSE(calcWalkVerdict(skate, true, c).walks());
  CHECK(getLadderLevel(calcLadderScore(skate, true, d, d, c)) == 2);
  CHECK(getLadderLevel(calcLadderScore(planted, true, d, d, c)) == 3);
  // a smaller shortfall scores higher within a level
  GaitSummary worse = skate;
  worse.footfall.slide_p90 = 0.06;
  CHECK(calcLadderScore(worse, true, d, d, c) < calcLadderScore(skate, true, d, d, c));
}

TEST_CASE("a population: the best distinct admissible walks, fewer when there are fewer") {
  std::vector<LadderCandidate> all = {
      {3.5, {0.50, 0.50}},                       // best
      {3.4, {0.52, 0.49}},                       // too close to the best
      {2.5, {0.90, 0.10}},                       // walks as the paper says, not planted
      {3.2, {0.10, 0.80}}, {1.5, {0.30, 0.30}},  // only completes
      {NAN, {0.70, 0.70}},                       // broken: never taken
  };
  CHECK(selectPopulation(all, 10, 0.1, 3) == std::vector<size_t>{0, 3});
  CHECK(selectPopulation(all, 10, 0.1, 2) == std::vector<size_t>{0, 3, 2});
  CHECK(selectPopulation(all, 10, 0.0, 2) == std::vector<size_t>{0, 1, 3, 2});
  CHECK(selectPopulation(all, 1, 0.1, 2) == std::vector<size_t>{0});
  CHECK(selectPopulation(all, 10, 0.1, 4).empty());
}

TEST_CASE("claims over a population: counts and the headline's spread, made-up walks") {
  std::vector<std::vector<Claim>> walks;
  for (int k = 0; k < 4; ++k) {
    std::vector<Claim> claims;
    for (const auto& spec : getClaimTable()) {
      const std::string id = spec.id;
      const Verdict v = id == "C12"  ? Verdict::kReported
                        : id == "C2" ? (k < 3 ? Verdict::kReproduced : Verdict::kPartly)
                        : id == "C5" ? (k == 0 ? Verdict::kReproduced : Verdict::kNotReproduced)
                                     : Verdict::kReproduced;
      claims.push_back(claimOf(id, v, id == "C5" && k == 2 ? NAN : double(k + 1)));
    }
    walks.push_back(claims);
  }
  const auto rows = calcPopulationRows(walks);
  REQUIRE(rows.size() == getClaimTable().size());
  auto row = [&](const std::string& id) {
    for (const auto& r : rows)
      if (r.claim == id) return r;
    FAIL("no row " << id);
    return PopulationRow{};
  };
  CHECK(row("C2").holds == 3);
  CHECK(row("C2").partly == 1);
  CHECK(calcPopulationText(row("C2")) == "holds in 3 of 4 walks, partly in 1");
  CHECK(row("C5").holds == 1);
  CHECK(row("C5").defined == 3);  // one walk's number is not defined
  CHECK(row("C5").min == 1.0);
  CHECK(row("C5").max == 4.0);
  CHECK(row("C5").median == 2.0);
  CHECK(calcPopulationText(row("C12")) == "reported in 4 walks");
  CHECK(calcPopulationText(calcPopulationRows({}).front()) == "no walk");
  walks[1].pop_back();  // a walk judged on fewer claims is a broken pipeline
  CHECK_THROWS_AS(calcPopulationRows(walks), ClaimError);
}

TEST_CASE("the claims x rungs section: each rung's verdict, population counts, what reproduces") {
  const std::string ladder =
      "claim,rung,file,departures,verdict,headline,value\n"
      "C1,0,0-as-printed.toml,,reproduced,speed_mps,0.05\n"
      "C1,1,1-output-scale.toml,A7,reproduced,speed_mps,0.1\n"
      "C5,0,0-as-printed.toml,,reproduced,ratio_l,2.6\n"
      "C5,1,1-output-scale.toml,A7,not-reproduced,ratio_l,0.5\n"
      "C7,0,0-as-printed.toml,,not-reproduced,start,0.1\n"
      "C7,1,1-output-scale.toml,A7,not-reproduced,start,0.1\n";
  const std::string population =
      "claim,rung,asked,walks,walks_where_it_holds,partly,headline,defined,min,median,max\n"
      "C1,0,20,0,0,0,speed_mps,0,,,\n"
      "C1,1,20,12,12,0,speed_mps,12,0.05,0.1,0.2\n"
      "C5,1,20,12,0,0,ratio_l,12,0.1,0.2,0.3\n"
      "C7,1,20,12,3,0,start,12,0,0.1,0.2\n";
  std::vector<Claim> pkg = {claimOf("C1", Verdict::kReproduced, 0.15),
                            claimOf("C5", Verdict::kNotReproduced, 0.3),
                            claimOf("C7", Verdict::kNotReproduced, 0.2)};
  for (auto& c : pkg) c.readings = {"A2", "A7", "A13"};
  const std::string s = calcLadderSection(parseLadderClaims(ladder, "l.csv"),
                                          parsePopulationClaims(population, "p.csv"), pkg);
  CHECK_THAT(s, Catch::Contains("| claim | rung 0: as printed | rung 1: + A7 | paper.toml |"));
  CHECK_THAT(s, Catch::Contains("| C1 | **yes** | **yes** (12/12) | **yes** |"));
  CHECK_THAT(s, Catch::Contains("| C5 | **yes** | no (0/12) | no |"));
  CHECK_THAT(s, Catch::Contains("**C5** (not reproduced, with departures A7, A13 (forced "
                                "readings A2)): reproduced at rung 0 (departures none)."));
  CHECK_THAT(s, Catch::Contains("**C7**") &&
                    Catch::Contains("reproduced in 3 of 12 walks of rung 1 (departures A7)."));
  CHECK_THAT(s, Catch::Contains("rung 1: `data/params/ladder/1-output-scale.toml`, departures "
                                "A7; population: 12 walks of 20 asked"));
  CHECK(calcLadderSection({}, {}, pkg) == "The ladder has not been run (`make ladder`).\n");
  CHECK_THROWS_WITH(parseLadderClaims("claim,rung\nC1,0\n", "l.csv"),
                    Catch::Contains("l.csv:1: the header must be"));
  CHECK_THROWS_WITH(
      parsePopulationClaims(
          "claim,rung,asked,walks,walks_where_it_holds,partly,headline,defined,min,median,max\n"
          "C1,0,20,x,0,0,speed_mps,0,,,\n",
          "p.csv"),
      Catch::Contains("p.csv: 'x' is not a number"));
}
