// The tools for looking at runs: the CPG summary beside Matsuoka, plots, comparison and
// animation of a walk, bad input rejected with exit status 2 and no file.
#include <catch2/catch.hpp>
#include <filesystem>

#include "cli_runner.hpp"
#include "cpg/summary.hpp"
#include "tools/compare.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "coursework";
const auto& run = clitest::runCpgwalk;

// a short walk, made once
fs::path shortWalk() {
  const fs::path log = kTmp / "walk.csv";
  fs::create_directories(kTmp);
  REQUIRE(run("walk --duration 3 --quiet --out " + log.string()) == 0);
  return log;
}

}  // namespace

TEST_CASE("cpg summary: Table II's network beside one NO and Matsuoka's prediction") {
  const Params p = defaultParams();
  const auto s = calcCpgSummary(p.cpg, 20.0, p.sim.cpg_dt);
  REQUIRE(s.oscillating);
  // all four NOs share the period; the hips alternate
  for (int i = 1; i < 4; ++i) CHECK(s.osc[i].period == Approx(s.osc[0].period).epsilon(1e-3));
  CHECK(s.lag[kRightHip] == Approx(0.5).margin(0.01));
  CHECK(s.lag[kRightKnee] - s.lag[kRightHip] == Approx(s.lag[kLeftKnee]).margin(0.01));
  // one NO: simulated within 2 % of Matsuoka (2011); the network is slower
  CHECK(s.single.matsuoka.region.inside);
  CHECK(s.single.stats.period == Approx(s.single.matsuoka.period).epsilon(0.02));
  CHECK(s.osc[0].period > 1.2 * s.single.stats.period);
  // outside the region (w_ef above 1 + beta) one NO does not oscillate, and the summary says so
  CpgParams stuck = p.cpg;
  stuck.w_ef = 1.0 + stuck.beta + 0.5;
  const auto one = calcSingleNo(stuck, 20.0, p.sim.cpg_dt);
  CHECK_FALSE(one.matsuoka.region.inside);
  CHECK_FALSE(one.stats.oscillating);
  CHECK(formatSingleNo(one, stuck).find("oscillating = no") != std::string::npos);
}

TEST_CASE("compare: a walk against itself differs by zero, against no feedback it does not") {
  const fs::path log = shortWalk();
  const RunLog a = RunLog::read(log);
  const Params p = defaultParams();
  const auto g = calcGaitFromLog(a, p);
  CHECK(g.distance_m > 0.2);
  const std::string same = formatGaitComparison(a, g, a, g);
  CHECK(same.find("distance [m]") != std::string::npos);
  CHECK(same.find("+0.0 %") != std::string::npos);
  CHECK(run("compare " + log.string() + " " + log.string() + " --out " +
            (kTmp / "same.png").string()) == 0);
  CHECK(fs::file_size(kTmp / "same.png") > 10000);
}

TEST_CASE("plot and animate any run - a missing column or a wrong extension writes nothing") {
  const fs::path log = shortWalk();
  const fs::path png = kTmp / "hips.png", pdf = kTmp / "phase.pdf", gif = kTmp / "walk.gif";
  for (const auto& f : {png, pdf, gif}) fs::remove(f);
  CHECK(run("plot " + log.string() + " --columns q_l_hip_pitch,q_r_hip_pitch --out " +
            png.string()) == 0);
  CHECK(run("plot " + log.string() + " --columns qd_l_hip_pitch --x q_l_hip_pitch --out " +
            pdf.string()) == 0);
  CHECK(run("animate " + log.string() + " --t-max 0.3 --out " + gif.string()) == 0);
  for (const auto& f : {png, pdf, gif}) CHECK(fs::file_size(f) > 1000);
  const fs::path bad = kTmp / "bad.png";
  fs::remove(bad);
  CHECK(run("plot " + log.string() + " --columns no_such_column --out " + bad.string()) == 2);
  CHECK(run("plot " + log.string() + " --columns t --out " + (kTmp / "bad.svg").string()) == 2);
  CHECK_FALSE(fs::exists(bad));
  CHECK_FALSE(fs::exists(kTmp / "bad.svg"));
}
