// The exercises' self-check: every exercise's reference answers pass its own check, answers
// off by more than the accepted range fail it (and say by how much), a missing answer is
// reported, and a bad answer file stops with exit status 2.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "cli_runner.hpp"
#include "exercise/exercises.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "exercise";

const auto& run = clitest::runCpgwalk;

int count(const std::vector<AnswerCheck>& checks, AnswerStatus s) {
  return int(std::count_if(checks.begin(), checks.end(),
                           [&](const AnswerCheck& c) { return c.status == s; }));
}

}  // namespace

TEST_CASE("every exercise's reference answers are right and answers outside the range wrong",
          "[slow]") {
  const int n = GENERATE(range(1, kNumExercises + 1));
  const Exercise e = calcExercise(n, defaultParams());
  INFO("exercise " << n << ": " << e.title);
  REQUIRE(e.answers.size() >= 2);
  std::map<std::string, double> right, wrong, partial;
  for (const auto& a : e.answers) {
    INFO(a.key << " = " << a.reference << " +- " << a.tolerance);
    CHECK(std::isfinite(a.reference));
    CHECK(a.tolerance > 0);
    right[a.key] = a.reference;
    wrong[a.key] = a.reference + 1.5 * a.tolerance;
  }
  partial = right;
  partial.erase(e.answers.front().key);
  CHECK(count(checkAnswers(e, right), AnswerStatus::kRight) == int(e.answers.size()));
  const auto bad = checkAnswers(e, wrong);
  CHECK(count(bad, AnswerStatus::kWrong) == int(e.answers.size()));
  for (const auto& c : bad) CHECK(c.message.find("off by") != std::string::npos);
  const auto miss = checkAnswers(e, partial);
  CHECK(count(miss, AnswerStatus::kMissing) == 1);
  CHECK(count(miss, AnswerStatus::kRight) == int(e.answers.size()) - 1);
  // the worked solution carries the computed numbers
  CHECK(e.solution.size() > 200);
}

TEST_CASE("the exercise's physics: Matsuoka, the network and the sample-and-hold bound") {
  const Params p = defaultParams();
  const Exercise one = calcExercise(1, p), three = calcExercise(3, p), four = calcExercise(4, p);
  auto ref = [](const Exercise& e, const std::string& key) {
    for (const auto& a : e.answers)
      if (a.key == key) return a.reference;
    FAIL("no answer " << key);
    return 0.0;
  };
  // one NO: Matsuoka's approximation within 2 %, period scales with tau, amplitude with u0
  CHECK(ref(one, "period_s") == Approx(ref(one, "matsuoka_period_s")).epsilon(0.02));
  CHECK(ref(one, "period_half_tau_s") == Approx(0.5 * ref(one, "period_s")).epsilon(0.01));
  CHECK(ref(one, "amplitude_ratio_double_u0") == Approx(2.0).epsilon(0.005));
  // the network: hips in antiphase, slower than one NO
  CHECK(ref(three, "lag_rh") == Approx(0.5).margin(0.01));
  CHECK(ref(three, "period_ratio_network_single") > 1.2);
  // the joint: kd Ts / I < 2 within 1 % for kp Ts^2 << I
  CHECK(ref(four, "ts_max_ms") == Approx(ref(four, "ts_max_estimate_ms")).epsilon(0.01));
  CHECK(ref(four, "ts_max_ms") > 1e3 * p.sim.ts);
}

TEST_CASE("cpgwalk exercise --check: 0 when right, 1 when wrong, 2 for a bad answer file") {
  fs::create_directories(kTmp);
  const fs::path ref = kTmp / "ref1.toml", wrong = kTmp / "wrong1.toml", bad = kTmp / "bad1.toml";
  REQUIRE(run("exercise 1 --reference " + ref.string()) == 0);
  CHECK(run("exercise 1 --check " + ref.string()) == 0);
  std::ofstream(wrong) << "period_s = 0.878\n";  // the network's period, not one NO's
  CHECK(run("exercise 1 --check " + wrong.string()) == 1);
  std::ofstream(bad) << "no_such_answer = 1\n";
  CHECK(run("exercise 1 --check " + bad.string()) == 2);
  std::ofstream(bad) << "period_s = \"fast\"\n";
  CHECK(run("exercise 1 --check " + bad.string()) == 2);
  CHECK(run("exercise 10") == 2);
}
