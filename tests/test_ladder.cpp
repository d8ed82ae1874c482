// The faithfulness ladder: its file validated, a rung's parameters built from it, the ladder's
// score ordering the two levels of a walk, the population picked and judged on made-up walks,
// the report's claims x rungs section computed from made-up CSVs.
#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "files/output.hpp"
#include "gait/criteria.hpp"
#include "ladder/ladder.hpp"
#include "ladder/population.hpp"
#include "made_up_gait.hpp"
#include "report/claims.hpp"
#include "report/ladder_search_section.hpp"
#include "report/ladder_section.hpp"
#include "report/population.hpp"
#include "robot/joints.hpp"
#include "sim/fall.hpp"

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

TEST_CASE("the built-in ladder file parses: rung 0 every printed value as printed") {
  const LadderSpec& spec = getLadder();
  REQUIRE(spec.departures.size() == 9);
  CHECK(spec.departures.front().id == "A7");
  // every departure is a departure by the verdict rule, the printed base has none of them
  for (const auto& d : spec.departures) CHECK(getReadingKind(d.id) == ReadingKind::kDeparture);
  const Params printed = calcPrintedParams(defaultParams(), spec);
  CHECK(getDepartures(calcReadings(printed)).empty());
  // ... and they are exactly the departures of the package's walk (the leave-one-out entries)
  std::vector<std::string> ids;
  for (const auto& d : spec.departures) ids.push_back(d.id);
  std::vector<std::string> paper = getDepartures(calcReadings(defaultParams()));
  std::sort(ids.begin(), ids.end());
  std::sort(paper.begin(), paper.end());
  CHECK(ids == paper);
  // Table II's time constants in their printed order, eq. 2 with u, eq. 10 in single support
  CHECK(printed.cpg.tau == 0.15);
  CHECK(printed.cpg.tau_adapt == 0.10);
  CHECK(printed.cpg.adaptation_input == AdaptationInput::kPotential);
  CHECK(printed.ankle.support == SupportPhase::kSingle);
  CHECK(printed.torque.output_scale == 1.0);
  CHECK(printed.torque.gain_scale == 1.0);
  CHECK(printed.init.hip_pitch == 0.0);
  CHECK(printed.limits.knee_min == Approx(-printed.limits.knee));  // 50 deg both ways
  // the paper's printed values stay as printed: Table II and Sec. III-B
  CHECK(printed.cpg.u0 == 5.0);
  CHECK(printed.torque.kp_h == 300.0);
  CHECK(printed.ground.mu == defaultParams().ground.mu);  // one friction on every rung
  // the forced readings are in every rung
  for (const char* r : {"A2", "A4"}) {
    INFO(r);
    const auto readings = calcReadings(printed);
    CHECK(std::find(readings.begin(), readings.end(), r) != readings.end());
  }
}

TEST_CASE(
    "every departure admitted at paper.toml's values gives paper.toml's walk (the fall "
    "rule aside): the leave-one-out searches start from the package's walk") {
  const LadderSpec& spec = getLadder();
  const Params printed = calcPrintedParams(defaultParams(), spec);
  std::vector<std::string> all;
  for (const auto& d : spec.departures) all.push_back(d.id);
  const std::map<std::string, double> paper = getPaperValues(spec);
  std::vector<double> u;
  for (const auto& k : calcRungBox(spec, all)) u.push_back(calcBoxCoordinate(k, paper.at(k.key)));
  Params p = calcRungParams(printed, spec, all, u);
  p.sim = defaultParams().sim;  // the ladder's fall rule
  CHECK(formatParams(p, "") == formatParams(defaultParams(), ""));
  // leaving one out differs from paper.toml in that departure's values only
  const std::vector<std::string> but = getDeparturesBut(spec, "A7");
  std::vector<double> v;
  for (const auto& k : calcRungBox(spec, but)) v.push_back(calcBoxCoordinate(k, paper.at(k.key)));
  const Params q = calcRungParams(printed, spec, but, v);
  CHECK(q.torque.output_scale == 1.0);
  CHECK(q.torque.knee_scale_ratio == defaultParams().torque.knee_scale_ratio);
  CHECK_THROWS_WITH(getDeparturesBut(spec, "A99"), Catch::Contains("no such departure"));
}

TEST_CASE(
    "the ladder's fall rule is the trunk's fall: no posture the paper's limits allow ends a "
    "walk") {
  const Params printed = calcPrintedParams(defaultParams(), getLadder());
  FallPose pose;
  pose.trunk_z = pose.trunk_z0 = 0.3;
  pose.hip_z = {0.2, 0.2};
  pose.knee_z = {0.1, 0.1};
  // a knee bent backwards 45 deg (inside the knee's 50 deg), a hip rolled 45 deg, an ankle at
  // 70 deg: falls by paper.toml's rule, not by the ladder's
  pose.q[legJoint(kLeft, 2)] = -45.0 * M_PI / 180;
  pose.q[legJoint(kRight, 1)] = 45.0 * M_PI / 180;
  pose.q[legJoint(kRight, 3)] = 70.0 * M_PI / 180;
  CHECK(calcFallReason(pose, printed.sim).empty());
  CHECK_FALSE(calcFallReason(pose, defaultParams().sim).empty());
  // the trunk's fall still ends it
  FallPose low = pose;
  low.trunk_z = 0.1;
  CHECK_THAT(calcFallReason(low, printed.sim), Catch::Contains("below 60 %"));
  FallPose tilted = pose;
  tilted.pitch = 1.2;
  CHECK_THAT(calcFallReason(tilted, printed.sim), Catch::Contains("trunk tilted"));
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
             Catch::Contains("departure[7].keys[1]: lo = 0.0") &&
                 Catch::Contains("above 0 for a key searched in its logarithm"));
  CHECK_THAT(errorOf(withLine("id = \"A13\"", "id = \"A7\"")),
             Catch::Contains("departure[7]: id = 'A7': must be unique"));
  CHECK_THAT(
      errorOf(withLine("sets = [\"limits.knee_min_deg=0\"]", "sets = [\"limits.knee_min_deg=9\"]")),
      Catch::Contains("departure[9]: sets =") && Catch::Contains("must apply"));
  CHECK_THAT(errorOf(withLine("\n[printed]\n", "\n[printd]\n")), Catch::Contains("unknown key"));
  CHECK_THAT(errorOf(withLine("key = \"lateral.kp_ankle\"", "key = \"lateral.kp_hip\"")),
             Catch::Contains("must not be searched twice"));
  CHECK_THAT(errorOf(withLine("space_filling = 1000", "space_filling = 3000")),
             Catch::Contains("[search]: space_filling = 3000") &&
                 Catch::Contains("must be an integer in [0, 2999]"));
  CHECK_THAT(errorOf(withLine("starts = 10 ", "starts = 2001 ")),
             Catch::Contains("[search]: starts = 2001"));
  CHECK_THAT(errorOf(withLine("\"sim.fall_ankle_deg=180\"", "\"ground.mu=0.5\"")),
             Catch::Contains("[printed]: fall") && Catch::Contains("sim.fall_* keys only"));
  CHECK_THAT(errorOf("[search"), Catch::Contains("bad.toml:1:") && Catch::Contains("syntax"));
}

TEST_CASE("the ladder score orders fell < completes < walks as the paper says < planted") {
  const WalkCriteria c = defaultParams().criteria;
  const GaitSummary planted = makePlantedGait();
  GaitSummary skate = planted;  // the loaded feet slide a fifth of the stride (40 % of a step)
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
  // the paper-level gate excludes skating, hopping and dragging: a foot that slides more than
  // half a step per stance, in-stance hops or swing-foot touches in more than one stance of ten
  GaitSummary skater = planted;  // the stance foot slides 80 % of a step: a skate
  skater.footfall.slide_p90 = 0.8 * planted.footfall.step_length;
  GaitSummary hopper = planted;
  hopper.footfall.hops = planted.footfall.stances / 2;
  GaitSummary dragger = planted;  // the swing foot touches the ground in half the swings
  dragger.footfall.scuffs = planted.footfall.stances / 2;
  for (const GaitSummary* g : {&skater, &hopper, &dragger}) {
    const WalkVerdict v = calcPaperWalkVerdict(*g, true, c);
    CHECK_FALSE(v.walks());
    CHECK(getLadderLevel(calcLadderScore(*g, true, d, d, c)) == 1);
  }
  CHECK_FALSE(calcPaperWalkVerdict(skater, true, c).passes("no skate"));
  CHECK(calcPaperWalkVerdict(skater, true, c).passes("no hops"));
  CHECK(calcPaperWalkVerdict(skater, true, c).passes("no drag"));
  CHECK_FALSE(calcPaperWalkVerdict(hopper, true, c).passes("no hops"));
  CHECK_FALSE(calcPaperWalkVerdict(dragger, true, c).passes("no drag"));
  CHECK(calcPaperWalkVerdict(dragger, true, c).passes("no skate"));
  // exactly half a step, one hop and one scuff in ten stances still walk
  GaitSummary edge = planted;
  edge.footfall.slide_p90 = 0.5 * planted.footfall.step_length;
  edge.footfall.hops = planted.footfall.stances / 10;
  edge.footfall.scuffs = planted.footfall.stances / 10;
  CHECK(calcPaperWalkVerdict(edge, true, c).walks());
  // planted at the file's friction but not at every robustness friction: level 2
  const double p3 = calcLadderScore(planted, true, d, d, c);
  CHECK(calcRobustLadderScore(p3, 3, 3) == p3);
  CHECK(getLadderLevel(calcRobustLadderScore(p3, 2, 3)) == 2);
  CHECK(calcRobustLadderScore(p3, 2, 3) > calcRobustLadderScore(p3, 0, 3));
  CHECK(calcRobustLadderScore(2.5, 0, 3) == 2.5);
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
      "claim,rung,file,departures,verdict,headline,value,checks\n"
      "C1,0,0-as-printed.toml,,reproduced,speed_mps,0.05,f1\n"
      "C1,1,1-output-scale.toml,A7,reproduced,speed_mps,0.1,f1\n"
      "C5,0,0-as-printed.toml,,reproduced,ratio_l,2.6,f1\n"
      "C5,1,1-output-scale.toml,A7,not-reproduced,ratio_l,0.5,f1\n"
      "C7,0,0-as-printed.toml,,not-reproduced,start,0.1,f1\n"
      "C7,1,1-output-scale.toml,A7,not-reproduced,start,0.1,f1\n";
  const std::string population =
      "claim,rung,asked,walks,walks_where_it_holds,partly,headline,defined,min,median,max,"
      "checks\n"
      "C1,0,20,0,0,0,speed_mps,0,,,,f1\n"
      "C1,1,20,12,12,0,speed_mps,12,0.05,0.1,0.2,f1\n"
      "C5,1,20,12,0,0,ratio_l,12,0.1,0.2,0.3,f1\n"
      "C7,1,20,12,3,0,start,12,0,0.1,0.2,f1\n";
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
  // a judgement older than a check is told apart (and never shown: experiments/claims.cpp)
  const auto lrows = parseLadderClaims(ladder, "l.csv");
  const auto prows = parsePopulationClaims(population, "p.csv");
  CHECK(isJudgedWith(lrows, prows, "f1"));
  CHECK_FALSE(isJudgedWith(lrows, prows, "f2"));
  auto stale = lrows;
  stale[3].checks = "f0";
  CHECK_FALSE(isJudgedWith(stale, prows, "f1"));
  // one line per claim: where it is settled, or the budget of the search that did not find it
  RungSearchRow r0{0, "none", 3000, 11, 4, 1.5, 1, 0.4, 0.35, 0.97};
  RungSearchRow r1{1, "A7", 3000, 11, 2, 2.6, 2, 0.4, 0.35, 0.97};
  const std::string settled = calcSettledLines(lrows, prows, {r0, r1}, 20.0);
  CHECK_THAT(settled, Catch::Contains("- **C1**: reproduced at rung 0 (departures none), in 0 "
                                      "of 0 population walks") ||
                          Catch::Contains("- **C1**: reproduced at rung 0 (departures none), no "
                                          "population walk at that rung"));
  CHECK_THAT(settled, Catch::Contains("- **C7**: reproduced in 3 of 12 population walks of rung "
                                      "1 (departures A7), at no rung's own walk."));
  CHECK_THAT(settled, Catch::Contains("- **C2**: not reproduced at any rung (0..1) nor in any of 0 "
                                      "admissible population walks (budget: 6000 walks of 20 s "
                                      "in 2 rungs, 22 units)."));
  CHECK_THROWS_WITH(parseLadderClaims("claim,rung\nC1,0\n", "l.csv"),
                    Catch::Contains("l.csv:1: the header must be"));
  CHECK_THROWS_WITH(
      parsePopulationClaims(
          "claim,rung,asked,walks,walks_where_it_holds,partly,headline,defined,min,median,max,"
          "checks\n"
          "C1,0,20,x,0,0,speed_mps,0,,,,f1\n",
          "p.csv"),
      Catch::Contains("p.csv: 'x' is not a number"));
}

TEST_CASE("the last rung's note: how near its walks came to paper.toml's values") {
  const LadderSpec& spec = getLadder();
  const int last = int(spec.departures.size());
  const std::vector<SearchKey> box = calcRungBox(spec, getRungDepartures(spec, last));
  const std::map<std::string, double> paper = getPaperValues(spec);
  // two walks of the last rung: paper.toml's values with the first key moved by 0.3 and 0.6 of
  // its side, and one of another rung at paper.toml's values (not counted)
  std::string csv = "rung,score";
  for (const SearchKey& k : box) csv += "," + k.key;
  const auto row = [&](int rung, double shift) {
    std::string r = "\n" + std::to_string(rung) + ",2.5";
    for (size_t i = 0; i < box.size(); ++i) {
      const double u = calcBoxCoordinate(box[i], paper.at(box[i].key));
      const double v =
          i == 0 ? calcBoxValue(box[i], u >= 0.5 ? u - shift : u + shift) : paper.at(box[i].key);
      r += fmt::format(",{:.17g}", v);
    }
    return r;
  };
  csv += row(last, 0.3) + row(last, 0.6) + row(last - 1, 0.0);
  const DataTable record = DataTable::parse(csv, "record.csv");
  RungSearchRow r;
  r.rung = last;
  r.level = 2;
  const std::string note = calcLastRungNote({r}, record, spec);
  CHECK_THAT(note, Catch::Contains("Rung " + std::to_string(last) + " admits every departure"));
  CHECK_THAT(note, Catch::Contains("Of the rung's 2 walks the nearest to those values is 0.300"));
  CHECK_THAT(note, Catch::Contains("0 came within 0.25 and 1 within 0.5"));
  r.level = 3;  // planted: nothing to explain
  CHECK(calcLastRungNote({r}, record, spec).empty());
  r.level = 2;
  r.rung = last - 1;  // a rung without every departure
  CHECK(calcLastRungNote({r}, record, spec).empty());
}
