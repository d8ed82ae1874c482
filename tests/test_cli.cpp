// The command line: outputs with their parameters, identical bytes twice, bad input rejected
// with exit status 2 and nothing written.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "cli_runner.hpp"
#include "params/params.hpp"

using namespace std::string_literals;
namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "cli";

using clitest::slurp;
const auto& run = clitest::runCpgwalk;

}  // namespace

TEST_CASE("cpgwalk cpg writes the CSV, its parameters, and the same bytes twice") {
  fs::create_directories(kTmp);
  const fs::path csv = kTmp / "cpg.csv", side = kTmp / "cpg.csv.params.toml";
  REQUIRE(run("cpg --duration 2 --out " + csv.string()) == 0);
  const std::string first = slurp(csv), first_side = slurp(side);
  REQUIRE(run("cpg --duration 2 --out " + csv.string()) == 0);
  CHECK(slurp(csv) == first);
  CHECK(slurp(side) == first_side);
  const std::string header = first.substr(0, first.find('\n'));
  for (const char* col : {"t,", "theta_hat_lh", "theta_hat_lk", "theta_hat_rh", "theta_hat_rk",
                          "u_e_lh", "v_f_rk", "y_e_rh"})
    CHECK(header.find(col) != std::string::npos);
  CHECK(first_side.find("written by cpgwalk ") != std::string::npos);
  CHECK(first_side.find("tau_adapt = 0.15") != std::string::npos);
  // 2 s at 5 ms: 401 rows and the header
  CHECK(std::count(first.begin(), first.end(), '\n') == 402);
}

TEST_CASE("bad input exits with status 2 and writes nothing") {
  fs::create_directories(kTmp);
  const fs::path out = kTmp / "bad.csv";
  fs::remove(out);
  const std::string o = " --out " + out.string();
  CHECK(run("cpg --params /nonexistent.toml" + o) == 2);
  CHECK(run("cpg --set cpg.u0=nan" + o) == 2);
  CHECK(run("cpg --set body.foot_mass=-1" + o) == 2);
  CHECK(run("cpg --set cpg.bogus=1" + o) == 2);
  CHECK(run("cpg --duration -1" + o) == 2);
  CHECK(run("cpg --duration inf" + o) == 2);
  CHECK(run("cpg --out /proc/cpgwalk/x.csv") == 2);
  CHECK(run("nosuchcommand") == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a walk's sidecar reproduces the walk byte for byte, --duration and --log-every in it") {
  fs::create_directories(kTmp);
  const fs::path a = kTmp / "walk-a.csv", b = kTmp / "walk-b.csv";
  REQUIRE(run("walk --quiet --duration 0.3 --log-every 0.002 --set cpg.u0=4.5 --out " +
              a.string()) == 0);
  const std::string side = slurp(kTmp / "walk-a.csv.params.toml");
  CHECK(side.find("duration = 0.3") != std::string::npos);
  CHECK(side.find("log_every = 0.002") != std::string::npos);
  CHECK(side.find(fmt::format("k_h = {}  # [1/rad] chosen: search_walk (seed 1)",
                              cpgwalk::defaultParams().feedback.k_h)) != std::string::npos);
  REQUIRE(run("walk --quiet --params " + (kTmp / "walk-a.csv.params.toml").string() + " --out " +
              b.string()) == 0);
  const std::string first = slurp(a);
  CHECK(std::count(first.begin(), first.end(), '\n') == 152);  // 0.3 s at 2 ms and the header
  CHECK(slurp(b) == first);
}

TEST_CASE("a log interval that is no multiple of the step is rejected, not rounded") {
  fs::create_directories(kTmp);
  const fs::path out = kTmp / "bad-interval.csv";
  fs::remove(out);
  CHECK(run("cpg --duration 1 --log-every 0.0012 --out " + out.string()) == 2);
  CHECK(run("walk --quiet --duration 0.1 --log-every 0.0012 --out " + out.string()) == 2);
  CHECK(run("cpg --duration 1 --log-every 0.0015 --out " + out.string()) == 0);
  fs::remove(out);
  CHECK(run("walk --quiet --duration 0.1 --set body.foot_iyy=0.01 --out " + out.string()) == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a mistyped subcommand names the closest one") {
  const std::string cmd = std::string(CPGWALK_BINARY) + " wlak 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe);
  char buf[512] = {};
  const std::string text(buf, fread(buf, 1, sizeof buf - 1, pipe));
  const int status = pclose(pipe);
  CHECK(WEXITSTATUS(status) == 2);
  CHECK_THAT(text, Catch::StartsWith("cpgwalk: unknown subcommand 'wlak'; did you mean 'walk'? "
                                     "(subcommands: cpg, params, walk, info"));
  CHECK(run("walk --help") == 0);
  CHECK(run("--version") == 0);
}

TEST_CASE("cpgwalk params prints the resolved set with an override applied") {
  fs::create_directories(kTmp);
  const fs::path out = kTmp / "resolved.toml";
  REQUIRE(run("params --set cpg.u0=4 --out " + out.string()) == 0);
  const std::string text = slurp(out);
  CHECK(text.find("u0 = 4.0") != std::string::npos);
  CHECK(text.find("command: cpgwalk params --set cpg.u0=4") != std::string::npos);
}

TEST_CASE("a diverged walk prints when and why, no gait measures") {
  const fs::path dir = fs::path(CPGWALK_TEST_TMP) / "cli-diverged";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Ts = 2 ms: the explicit loop diverges within a few samples (exercise 8)
  const std::string out = (dir / "out.txt").string();
  const int rc = clitest::shellStatus(std::string(CPGWALK_BINARY) +
                                      " walk --duration 1 --quiet --set sim.ts=0.002 --set "
                                      "sim.cpg_dt=0.002 --set sim.log_every=0.01 >" +
                                      out + " 2>&1");
  CHECK(rc == 0);  // a divergence is a result
  const std::string text = clitest::slurp(out);
  CHECK_THAT(text, Catch::Contains("walk: diverged at t = "));
  CHECK_THAT(text, Catch::Contains("no gait measures"));
  CHECK_THAT(text, !Catch::Contains("speed"));
}
