// The exercises' self-check: every exercise's reference answers pass its own check, answers
// off by more than the accepted range fail it, every known mistake is refused with its hint,
// boundaries are compared at the answer's printed precision, lags modulo 1, the ranges are
// printed only with --reveal, a missing answer is reported, and a bad answer file stops with
// exit status 2.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_runner.hpp"
#include "cpg/summary.hpp"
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

const ExerciseAnswer& answerOf(const Exercise& e, const std::string& key) {
  for (const auto& a : e.answers)
    if (a.key == key) return a;
  FAIL("exercise " << e.number << " has no answer " << key);
  return e.answers.front();
}

// the check of one answer given as `value`
AnswerCheck checkOne(const Exercise& e, const std::string& key, double value) {
  for (const auto& c : checkAnswers(e, {{key, value}}))
    if (c.answer->key == key) return c;
  FAIL("no check of " << key);
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// `cpgwalk ARGS`: exit status and what it printed
std::pair<int, std::string> runOutput(const std::string& args, const fs::path& out) {
  const int status = clitest::shellStatus(std::string(CPGWALK_BINARY) + " " + args + " >" +
                                          out.string() + " 2>&1");
  return {status, clitest::slurp(out)};
}

}  // namespace

TEST_CASE("every exercise's reference answers are right and answers outside the range wrong",
          "[slow]") {
  const int n = GENERATE(range(1, kNumExercises + 1));
  const Exercise e = calcExercise(n, defaultParams());
  INFO("exercise " << n << ": " << e.title);
  REQUIRE(e.answers.size() >= 2);
  std::vector<std::string> keys;
  for (const auto& a : e.answers) keys.push_back(a.key);
  CHECK(keys == getAnswerKeys(n));  // the keys a file is checked against before computing
  std::map<std::string, double> right, wrong, partial;
  for (const auto& a : e.answers) {
    INFO(a.key << " = " << a.reference << " +- " << a.tolerance);
    CHECK(std::isfinite(a.reference));
    CHECK(a.tolerance > 0);
    right[a.key] = a.reference;
    wrong[a.key] = a.reference + 2 * a.tolerance;  // outside even after rounding
  }
  partial = right;
  partial.erase(e.answers.front().key);
  CHECK(count(checkAnswers(e, right), AnswerStatus::kRight) == int(e.answers.size()));
  const auto bad = checkAnswers(e, wrong);
  CHECK(count(bad, AnswerStatus::kWrong) == int(e.answers.size()));
  // without --reveal a wrong line says neither the range nor how far off
  for (const auto& c : bad) {
    CHECK(contains(c.message, "wrong"));
    CHECK_FALSE(contains(c.message, "accepted"));
    CHECK_FALSE(contains(c.message, "off by"));
  }
  for (const auto& c : checkAnswers(e, wrong, true)) CHECK(contains(c.message, "off by"));
  // every known mistake is wrong and says its hint
  for (const auto& a : e.answers)
    for (const auto& w : a.known_wrong) {
      INFO(a.key << " = " << w.value << ": " << w.hint);
      const AnswerCheck c = checkOne(e, a.key, w.value);
      CHECK(c.status == AnswerStatus::kWrong);
      CHECK(c.hint == w.hint);
      CHECK(contains(c.message, "hint: " + w.hint));
    }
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
  // one NO: Matsuoka's approximation within 2 % (and not exact), period scales with tau,
  // amplitude with u0
  CHECK(std::fabs(ref(one, "period_error_pct")) < 2.0);
  CHECK(std::fabs(ref(one, "period_error_pct")) >= 0.1);
  CHECK(ref(one, "period_half_tau_s") == Approx(0.5 * ref(one, "period_s")).epsilon(0.01));
  CHECK(ref(one, "amplitude_ratio_double_u0") == Approx(2.0).epsilon(0.005));
  // the network: hips in antiphase, slower than one NO
  CHECK(ref(three, "lag_rh") == Approx(0.5).margin(0.01));
  CHECK(ref(three, "period_ratio_network_single") > 1.2);
  // the joint: kd Ts / I < 2 within 1 % for kp Ts^2 << I
  CHECK(ref(four, "ts_max_ms") == Approx(ref(four, "ts_max_estimate_ms")).epsilon(0.01));
  CHECK(ref(four, "ts_max_ms") > 1e3 * p.sim.ts);
}

TEST_CASE("the known mistakes are refused with their hint") {
  const Params p = defaultParams();
  const Exercise one = calcExercise(1, p), three = calcExercise(3, p), five = calcExercise(5, p),
                 eight = calcExercise(8, p);
  auto hintOf = [](const Exercise& e, const std::string& key, double value) {
    const AnswerCheck c = checkOne(e, key, value);
    CHECK(c.status == AnswerStatus::kWrong);
    CHECK(contains(c.message, "wrong"));
    return c.hint;
  };
  // exercise 1: Matsuoka's period for the simulated one, the departure's sign reversed
  const auto& m = calcSingleNo(p.cpg, 20.0, p.sim.cpg_dt).matsuoka;
  CHECK(contains(hintOf(one, "period_s", m.period), "Matsuoka's prediction"));
  CHECK(
      contains(hintOf(one, "period_s", std::round(m.period * 1e3) / 1e3), "Matsuoka's prediction"));
  const double pct = answerOf(one, "period_error_pct").reference;
  CHECK(contains(hintOf(one, "period_error_pct", -pct), "sign is reversed"));
  // exercise 3: the ratio with Matsuoka's period, and inverted
  const double net = answerOf(three, "period_s").reference;
  CHECK(contains(hintOf(three, "period_ratio_network_single", net / m.period),
                 "Matsuoka's prediction"));
  const double ratio = answerOf(three, "period_ratio_network_single").reference;
  CHECK(contains(hintOf(three, "period_ratio_network_single", 1 / ratio), "inverted"));
  // exercise 5: the no-feedback and half-gain speeds swapped, both ways
  const double none = answerOf(five, "speed_no_feedback_mps").reference,
               half = answerOf(five, "speed_half_gain_mps").reference;
  CHECK(contains(hintOf(five, "speed_no_feedback_mps", half), "swapped"));
  CHECK(contains(hintOf(five, "speed_half_gain_mps", none), "swapped"));
  // exercise 8: the bound is the first Ts of the 0.1 ms grid whose walk diverges, below the
  // single joint's; the last stable Ts and the midpoint are refused
  const auto& bound = answerOf(eight, "ts_bound_ms");
  CHECK(bound.reference == Approx(std::round(bound.reference * 10) / 10).margin(1e-9));
  CHECK(bound.reference < answerOf(calcExercise(4, p), "ts_max_ms").reference);
  CHECK(contains(hintOf(eight, "ts_bound_ms", bound.reference - 0.1), "does not diverge"));
  CHECK(contains(hintOf(eight, "ts_bound_ms", bound.reference - 0.05), "first Ts"));
  CHECK(checkOne(eight, "ts_bound_ms", bound.reference).status == AnswerStatus::kRight);
  // only the grid value: 0.04 ms beside it is as wrong as the midpoint, with the same hint
  CHECK(formatAcceptedRange(bound) ==
        fmt::format("{:.1f} .. {:.1f}", bound.reference, bound.reference));
  for (const double off : {-0.04, -0.01})
    CHECK(contains(hintOf(eight, "ts_bound_ms", bound.reference + off), "first Ts"));
}

TEST_CASE("a boundary is compared at the answer's printed precision") {
  // the range 1.98 .. 2.02 as printed accepts 1.98 and 2.02 although 2.00001 - 0.02 > 1.98
  ExerciseAnswer a{"ratio", "a ratio", 2.00001, 0.02, "reading", 2, false, {}};
  CHECK(formatAcceptedRange(a) == "1.98 .. 2.02");
  CHECK(isAccepted(a, 1.98));
  CHECK(isAccepted(a, 2.02));
  CHECK_FALSE(isAccepted(a, 1.97));
  CHECK_FALSE(isAccepted(a, 2.03));
  // the range is exactly the printed one: a number just outside it is wrong, though it would
  // round into it
  CHECK_FALSE(isAccepted(a, 1.979));
  CHECK_FALSE(isAccepted(a, 2.0249));
  CHECK(isAccepted(a, 1.9801));
  ExerciseAnswer b{"period", "a period", 0.565, 0.00005, "reading", 5, false, {}};
  CHECK(formatAcceptedRange(b) == "0.56495 .. 0.56505");
  CHECK(isAccepted(b, 0.56495));  // the printed bound itself, as the student reads it
  CHECK(isAccepted(b, 0.564951));
  CHECK_FALSE(isAccepted(b, 0.564949));
  // the same for exercise 1's amplitude ratio: the lower end of its printed range is right
  const Exercise one = calcExercise(1, defaultParams());
  const auto& r = answerOf(one, "amplitude_ratio_double_u0");
  const double lo = std::stod(formatAcceptedRange(r));
  CHECK(checkOne(one, r.key, lo).status == AnswerStatus::kRight);
  CHECK(checkOne(one, r.key, lo - 0.01).status == AnswerStatus::kWrong);
}

TEST_CASE("a lag counts modulo 1: x - 1 and x + 1 are x") {
  const Exercise three = calcExercise(3, defaultParams());
  for (const std::string key : {"lag_lk", "lag_rh", "lag_rk"}) {
    const auto& a = answerOf(three, key);
    INFO(key << " = " << a.reference);
    CHECK(a.cyclic);
    CHECK(checkOne(three, key, a.reference - 1).status == AnswerStatus::kRight);
    CHECK(checkOne(three, key, a.reference + 1).status == AnswerStatus::kRight);
    CHECK(isAccepted(a, a.reference - 1) == isAccepted(a, a.reference));
    CHECK(isAccepted(a, a.reference + 0.5 - 1) == isAccepted(a, a.reference + 0.5));
  }
  // a known mistake: -0.112 is the right knee's 0.888
  const auto& rk = answerOf(three, "lag_rk");
  CHECK(rk.reference == Approx(0.888).margin(0.005));
  CHECK(checkOne(three, "lag_rk", -0.112).status == AnswerStatus::kRight);
  // a wrong lag says that it counts modulo 1; one in degrees says so
  CHECK(contains(checkOne(three, "lag_rh", 0.25).message, "modulo 1"));
  CHECK(contains(checkOne(three, "lag_rh", 180).hint, "cycles"));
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

TEST_CASE("an answer file of another exercise is refused before any answer is computed") {
  fs::create_directories(kTmp);
  const fs::path one = kTmp / "keys-of-1.toml", out = kTmp / "keys-of-1.txt";
  std::ofstream(one) << "period_s = 0.56\nw_ef_min = 1.0\n";
  // exercise 5 walks for its answers: the file's first key is refused before any walk
  const auto [status, text] = runOutput("exercise 5 --check " + one.string(), out);
  CHECK(status == 2);
  CHECK(contains(text, "'period_s' is not an answer of exercise 5"));
  CHECK_FALSE(contains(text, "computing the package's answers"));
}

TEST_CASE("cpgwalk exercise --check prints the accepted ranges only with --reveal") {
  fs::create_directories(kTmp);
  const fs::path zeros = kTmp / "zeros1.toml", out = kTmp / "reveal1.txt";
  const Exercise one = calcExercise(1, defaultParams());
  {
    std::ofstream f(zeros);
    for (const auto& a : one.answers) f << a.key << " = 0.0\n";
  }
  const auto [hidden_status, hidden] = runOutput("exercise 1 --check " + zeros.string(), out);
  CHECK(hidden_status == 1);
  CHECK(contains(hidden, "0 right, 6 wrong, 0 missing"));
  CHECK_FALSE(contains(hidden, "accepted"));
  CHECK_FALSE(contains(hidden, " .. "));
  for (const auto& a : one.answers) CHECK_FALSE(contains(hidden, formatAcceptedRange(a)));
  const auto [shown_status, shown] =
      runOutput("exercise 1 --check " + zeros.string() + " --reveal", out);
  CHECK(shown_status == 1);
  for (const auto& a : one.answers) CHECK(contains(shown, "accepted " + formatAcceptedRange(a)));
  CHECK(run("exercise 1 --reveal") == 2);
}
