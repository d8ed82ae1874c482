// The tools for looking at runs: the CPG summary beside Matsuoka, plots, comparison and
// animation of a walk, bad input rejected with exit status 2 and no file.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "cli_runner.hpp"
#include "cpg/summary.hpp"
#include "plot/run_plots.hpp"
#include "tools/compare.hpp"
#include "tools/run_log.hpp"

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
  const RunSidecar side = readRunSidecar(a);
  const std::string same = formatGaitComparison(a, g, side, a, g, side);
  CHECK(same.find("distance_m") != std::string::npos);
  CHECK(same.find("+0.0 %") != std::string::npos);
  // it says what it measures on (the log's 5 ms rows, not the summary's every sample)
  CHECK(same.find("measured on the logs' rows (every 5 ms and 5 ms)") != std::string::npos);
  fs::remove(kTmp / "same.png");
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

TEST_CASE("compare: how each walk ended, and a missing value is a dash, never nan or a percent") {
  const fs::path log = shortWalk();
  const RunLog a = RunLog::read(log);
  const RunSidecar side = readRunSidecar(a);
  // the walk's sidecar records how it ended
  REQUIRE(side.found);
  CHECK(side.outcome.rfind("completed at t = 3.000 s", 0) == 0);
  const auto g = calcGaitFromLog(a, defaultParams());
  GaitSummary none = g;  // a walk with no stride period and no entrainment
  none.stride_period_s = NAN;
  none.entrainment_step = -1;
  const std::string text = formatGaitComparison(a, g, side, a, none, side);
  CHECK(text.find("outcome") != std::string::npos);
  CHECK(text.find("completed") != std::string::npos);
  CHECK(text.find("nan") == std::string::npos);
  // the stride period row: A's value, then "-" for B, the difference and the ratio
  const size_t row = text.find("stride_period_s");
  REQUIRE(row != std::string::npos);
  const std::string line = text.substr(row, text.find('\n', row) - row);
  CHECK(line.find(" - ") != std::string::npos);
  CHECK(line.find('%') == std::string::npos);
  CHECK(formatMissing(NAN, 4) == "-");
  CHECK(formatRelativeChange(2.0, NAN) == "-");
  CHECK(formatRelativeChange(0.0, 1.0) == "-");
  CHECK(formatRelativeChange(2.0, 3.0) == "+50.0 %");
}

TEST_CASE("plot, compare, animate and view never overwrite without --force, and name the file") {
  const fs::path log = shortWalk();
  const fs::path png = kTmp / "kept.png";
  fs::remove(png);
  const std::string plot =
      "plot " + log.string() + " --columns q_l_hip_pitch --out " + png.string();
  REQUIRE(run(plot) == 0);
  const auto before = fs::last_write_time(png);
  const fs::path err = kTmp / "kept.err";
  CHECK(clitest::shellStatus(std::string(CPGWALK_BINARY) + " " + plot + " >/dev/null 2>" +
                             err.string()) == 2);
  const std::string message = clitest::slurp(err);
  CHECK(message.find(png.string()) != std::string::npos);
  CHECK(message.find("--force") != std::string::npos);
  CHECK(std::count(message.begin(), message.end(), '\n') == 1);
  CHECK(fs::last_write_time(png) == before);
  CHECK(run(plot + " --force") == 0);
  CHECK(run("compare " + log.string() + " " + log.string() + " --out " + png.string()) == 2);
  CHECK(run("compare " + log.string() + " " + log.string() + " --out " + png.string() +
            " --force") == 0);
  // the GIF and the page: refused before any work, the existing file kept
  for (const auto& [cmd, out] : {std::pair<std::string, fs::path>{"animate", kTmp / "kept.gif"},
                                 {"view", kTmp / "kept.html"}}) {
    INFO(cmd);
    fs::remove(out);
    const std::string line = cmd + " " + log.string() + " --out " + out.string() +
                             (cmd == "animate" ? " --t-max 0.1" : "");
    REQUIRE(run(line) == 0);
    const auto size = fs::file_size(out);
    CHECK(run(line) == 2);
    CHECK(fs::file_size(out) == size);
    CHECK(run(line + " --force") == 0);
  }
}

TEST_CASE("plot: the axes carry the columns' units and --stats says what amplitude is") {
  const fs::path log = shortWalk();
  const RunLog a = RunLog::read(log);
  const RunSidecar side = readRunSidecar(a);
  // the units come from the sidecar's [units] table
  CHECK(side.units.at("q_l_hip_pitch") == "rad");
  CHECK(side.units.at("fn_l") == "N");
  CHECK(findLogUnit(side, "t") == "s");
  // every column of the walk log has its unit (walklog::unit, the table beside the names)
  const std::string text = clitest::slurp(log);
  std::istringstream header(text.substr(0, text.find('\n')));
  for (std::string c; std::getline(header, c, ',');) {
    INFO(c);
    CHECK(side.units.count(c) == 1);
  }
  // the title names the run's outcome and the parameters it changed (the duration here)
  const auto title = calcRunTitle(a, side);
  REQUIRE(title.size() == 2);
  CHECK(title[0] == "walk.csv: completed at t = 3.000 s");
  CHECK(title[1].find("sim.duration = 3.0") != std::string::npos);
  const fs::path out = kTmp / "stats.txt", png = kTmp / "stats.png";
  fs::remove(png);
  REQUIRE(clitest::shellStatus(std::string(CPGWALK_BINARY) + " plot " + log.string() +
                               " --columns q_l_hip_pitch --stats --out " + png.string() + " >" +
                               out.string()) == 0);
  const std::string stats = clitest::slurp(out);
  CHECK(stats.find("amplitude = half of (max - min)") != std::string::npos);
  CHECK(stats.find("q_l_hip_pitch: oscillating") != std::string::npos);
  CHECK(stats.find(" rad, mean") != std::string::npos);
}

TEST_CASE("plot --from --to: only the window's rows are drawn, a window without rows is refused") {
  const fs::path log = shortWalk();
  const RunLog a = RunLog::read(log);
  const RunSidecar side = readRunSidecar(a);
  const Figure all = makeColumnsFigure(a, side, {"q_l_hip_pitch"}, "t", "all");
  const Figure win = makeColumnsFigure(a, side, {"q_l_hip_pitch"}, "t", "win", {1.0, 2.0});
  CHECK(all.script.find("NaN") == std::string::npos);
  CHECK(win.script.find("set xrange [1:2]") != std::string::npos);
  CHECK(win.script.find("(column('t') >= 1 && column('t') <= 2 ? column('q_l_hip_pitch') : NaN)") !=
        std::string::npos);
  // a phase portrait over the window: both axes filtered, no x range set
  const Figure phase =
      makeColumnsFigure(a, side, {"qd_l_hip_pitch"}, "q_l_hip_pitch", "phase", {2.0, NAN});
  CHECK(phase.script.find("xrange") == std::string::npos);
  CHECK(phase.script.find("(column('t') >= 2 ? column('q_l_hip_pitch') : NaN)") !=
        std::string::npos);
  const std::string plot = "plot " + log.string() + " --columns q_l_hip_pitch --force --out " +
                           (kTmp / "window.png").string();
  CHECK(run(plot + " --from 1 --to 2") == 0);
  CHECK(fs::exists(kTmp / "window.png"));
  fs::remove(kTmp / "window.png");
  CHECK(run(plot + " --from 5 --to 9") == 2);  // the walk ends at 3 s
  CHECK(run(plot + " --from 2 --to 1") == 2);
  CHECK_FALSE(fs::exists(kTmp / "window.png"));
}
