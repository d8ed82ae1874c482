// The closed loop: the robot walks with the parameter file, deterministically, and its gait
// does not depend on the sample time or the integrator's step.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "files/output.hpp"
#include "gait/criteria.hpp"
#include "gait/gait.hpp"
#include "gait/walk_result.hpp"
#include "io/table.hpp"

using namespace cpgwalk;

namespace {

WalkResult walk(const Params& p, double duration, double log_every = 0.005, bool timing = false) {
  Walker w(p);
  WalkOptions o(p);
  o.duration = duration;
  o.log_every = log_every;
  o.timing = timing;
  return judgeWalk(w.run(o), p);
}

}  // namespace

TEST_CASE("with the parameter file the robot walks for 60 s", "[slow]") {
  const WalkResult r = walk(defaultParams(), 60.0, 1.0);
  const auto& g = r.gait;
  INFO(r.summaryJson());
  const WalkVerdict v =
      calcWalkVerdict(g, r.outcome == Outcome::kCompleted, defaultParams().criteria);
  CHECK(v.completed);
  for (const auto& c : v.checks) {  // every criterion of gait/criteria.hpp
    INFO(c.text);
    CHECK(c.pass);
  }
  CHECK(g.steps > 20);  // a walk, not a lean: the CPG's rhythm gives about 3 steps per second
}

TEST_CASE("two walks give identical bytes") {
  const Params p = defaultParams();
  CHECK(walk(p, 2.0).log.str() == walk(p, 2.0).log.str());
}

TEST_CASE("a 2 s walk reproduces the committed reference log byte for byte") {
  // tests/data/README.md says how the reference was made and when to regenerate it
  const std::string ref = readTextFile(CPGWALK_SOURCE_DIR "/tests/data/walk-2s.csv");
  // with and without make bench's stage timing (which realizes stage by stage)
  for (bool timing : {false, true}) {
    const std::string log = walk(defaultParams(), 2.0, 0.02, timing).log.str();
    size_t line = 1, at = 0;
    while (at < std::min(ref.size(), log.size()) && ref[at] == log[at])
      if (ref[at++] == '\n') ++line;
    INFO("timing " << timing << ": first difference in line " << line << " of "
                   << std::count(ref.begin(), ref.end(), '\n'));
    CHECK(log == ref);
  }
}

TEST_CASE("1 s walks with the other integrators and friction law reproduce their references") {
  // tests/data/README.md: the commands that made them; the paths the default walk does not take
  // (rk4 with two substeps, Simbody's rkmerson and its run-state copy, regularised friction)
  const std::pair<const char*, std::vector<std::string>> cases[] = {
      {"rk4-substeps-2", {"sim.integrator=rk4", "sim.substeps=2", "ground.mu=0.6"}},
      {"rkmerson", {"sim.integrator=rkmerson"}},
      {"regularised", {"ground.friction=regularised"}}};
  for (const auto& [name, sets] : cases) {
    INFO(name);
    Params p = defaultParams();
    applyOverrides(p, sets);
    const std::string ref =
        readTextFile(std::string(CPGWALK_SOURCE_DIR "/tests/data/walk-1s-") + name + ".csv");
    CHECK(walk(p, 1.0, 0.05).log.str() == ref);
  }
}

TEST_CASE("halving Ts or a 10x finer integrator step changes speed and stride by < 1 %", "[slow]") {
  const double duration = 24.0;
  const WalkResult base = walk(defaultParams(), duration, 1.0);
  REQUIRE(base.outcome == Outcome::kCompleted);
  Params half = defaultParams();
  half.sim.ts = half.sim.cpg_dt = 0.00025;
  Params fine = defaultParams();
  fine.sim.substeps = 10;
  for (const Params* p : {&half, &fine}) {
    const WalkResult r = walk(*p, duration, 1.0);
    INFO("ts " << p->sim.ts << " s, substeps " << p->sim.substeps << ": speed " << r.gait.speed_mps
               << " vs " << base.gait.speed_mps << " m/s, stride " << r.gait.stride_period_s
               << " vs " << base.gait.stride_period_s << " s");
    REQUIRE(r.outcome == Outcome::kCompleted);
    CHECK(r.gait.speed_mps == Approx(base.gait.speed_mps).epsilon(0.01));
    CHECK(r.gait.stride_period_s == Approx(base.gait.stride_period_s).epsilon(0.01));
  }
}

TEST_CASE("the literal output scale falls, and the fall is a result with a complete log") {
  Params p = defaultParams();
  p.torque.output_scale = 1.0;  // eqs. 8-9 as printed
  const WalkResult r = walk(p, 10.0, p.sim.ts);
  CHECK(r.outcome == Outcome::kFell);
  CHECK(r.t_end < 10.0);
  CHECK_FALSE(r.reason.empty());
  // the log runs up to the fall, one row per sample
  CHECK(r.log.rows() == size_t(std::lround(r.t_end / p.sim.ts)) + 1);
}

TEST_CASE("the walk log reads back as the samples it was written from (one schema)") {
  const Params p = defaultParams();
  const WalkResult r = walk(p, 1.0, p.sim.ts);
  const DataTable log = DataTable::parse(r.log.str(), "1 s walk");
  REQUIRE(log.columns() == walkLogColumns(Walker(p).model()));
  const auto back = calcGaitSamplesFromLog(log);
  REQUIRE(back.size() == r.samples.size());
  for (size_t k = 0; k < back.size(); k += 97) {
    INFO("sample " << k);
    CHECK(back[k].t == r.samples[k].t);
    CHECK(back[k].x == r.samples[k].x);
    CHECK(back[k].z == r.samples[k].z);
    CHECK(back[k].roll == r.samples[k].roll);
    CHECK(back[k].fn == r.samples[k].fn);
    CHECK(back[k].slip == r.samples[k].slip);
    CHECK(back[k].sole_z == r.samples[k].sole_z);
    CHECK(back[k].foot_x == r.samples[k].foot_x);
    CHECK(back[k].slide == r.samples[k].slide);
    CHECK(back[k].power == Approx(r.samples[k].power).margin(1e-12));
  }
  // the summary from the log equals the summary from the samples
  const GaitSummary g = calcGaitSummary(back, calcGaitOptions(p));
  CHECK(g.steps == r.gait.steps);
  CHECK(g.distance_m == r.gait.distance_m);
}

TEST_CASE("the gait record reads back as every sample, and gives the summary's gait exactly") {
  const Params p = defaultParams();
  const WalkResult r = walk(p, 6.0);
  const std::vector<GaitSample> back = readGaitSampleTable(
      DataTable::parse(calcGaitSampleTable(r.samples).str(), "the gait record"));
  REQUIRE(back.size() == r.samples.size());
  for (size_t k = 0; k < back.size(); ++k) {
    const GaitSample &a = back[k], &b = r.samples[k];
    REQUIRE((a.t == b.t && a.x == b.x && a.y == b.y && a.z == b.z && a.pitch == b.pitch &&
             a.roll == b.roll && a.fn == b.fn && a.power == b.power && a.slip == b.slip &&
             a.sole_z == b.sole_z && a.foot_x == b.foot_x && a.foot_y == b.foot_y &&
             a.slide == b.slide));
  }
  // the gait from it is the walk's own (the summary's), to the bit; the log's 5 ms rows are not
  const GaitSummary g = calcGaitSummary(back, calcGaitOptions(p));
  const GaitSummary from_log = calcGaitSummary(
      calcGaitSamplesFromLog(DataTable::parse(r.log.str(), "log")), calcGaitOptions(p));
  CHECK(g.speed_mps == r.gait.speed_mps);
  CHECK(g.footfall.slide_p90 == r.gait.footfall.slide_p90);
  CHECK(g.footfall.max_contacts == r.gait.footfall.max_contacts);
  CHECK(g.slip_distance_m == r.gait.slip_distance_m);
  CHECK(from_log.footfall.slide_p90 != r.gait.footfall.slide_p90);
}

TEST_CASE("the footfall measures from a log with 1 row in 10 equal those from every sample") {
  Params p = defaultParams();
  const WalkResult r = walk(p, 12.0, 10 * p.sim.ts);
  const GaitSummary g = calcGaitSummary(
      calcGaitSamplesFromLog(DataTable::parse(r.log.str(), "12 s walk")), calcGaitOptions(p));
  const FootfallSummary &a = r.gait.footfall, &b = g.footfall;
  CHECK(b.stances == a.stances);
  CHECK(b.hops == a.hops);
  // the slide is a difference of the running integral: exact at the stance ends; the stance
  // ends move by up to one row (5 ms) at a slip speed of up to ~0.5 m/s
  CHECK(b.slide_p90 == Approx(a.slide_p90).margin(0.001));
  CHECK(b.clearance_p10 == Approx(a.clearance_p10).margin(0.001));  // 5 ms of a 0.3 s swing
  CHECK(b.stride_length == Approx(a.stride_length).margin(0.002));
}

// The planted-walk criteria's robustness: the same parameters meet the criteria over
// criteria.robust_duration at every friction of criteria.robust_mu_* (slide up to
// criteria.robust_slide of the stride).
TEST_CASE("the parameter file's walk meets the criteria at every robustness friction", "[slow]") {
  const Params file = defaultParams();
  const WalkCriteria& c = file.criteria;
  for (double mu : c.robust_mu) {
    Params p = file;
    p.ground.mu = mu;
    const WalkResult r = walk(p, c.robust_duration_s, 1.0);
    // the file's own friction by the criteria, the others by the robustness criteria (judgeWalk)
    const WalkVerdict& v = r.verdict;
    INFO("mu = " << mu << ": " << outcomeName(r.outcome) << " at " << r.t_end << " s");
    CHECK(v.completed);
    for (const auto& k : v.checks) {
      INFO(k.text);
      CHECK(k.pass);
    }
  }
}
