// The exercises as a student does them: for each exercise of paper/exercises.md, the commands
// of its ```sh blocks are run as printed (in a scratch folder with its own run/), every answer is
// read off their output the way the text says (a line of `cpgwalk cpg`, `cpgwalk joint`,
// `cpgwalk walk` or `plot --stats`, a key of a summary JSON), the sweeps the text asks for are
// run the same way, and the answers go to `cpgwalk exercise N --check`, which must call every
// one right. A command of the text that is refused (exit status 2), an answer the output does
// not show, or a key the check asks for and the text does not lead to fails the exercise.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "exercise-commands";

// the commands of the ```sh blocks under "## N." of exercises.md, one per line, comments off
std::vector<std::string> readDocumentedCommands(int n) {
  std::ifstream in(fs::path(CPGWALK_SOURCE_DIR) / "paper" / "exercises.md");
  REQUIRE(in);
  const std::string heading = fmt::format("## {}.", n);
  std::vector<std::string> commands;
  bool in_section = false, in_block = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line.rfind(heading, 0) == 0;
    if (!in_section) continue;
    if (line.rfind("```", 0) == 0) {
      in_block = line == "```sh";
      continue;
    }
    if (!in_block) continue;
    const auto hash = line.find("  #");
    if (hash != std::string::npos) line.erase(hash);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (!line.empty()) commands.push_back(line);
  }
  return commands;
}

// one exercise done in its own folder: the documented commands, their output, the extra runs
// With a student: every `cpgwalk` command gets the student's parameter file (`--params`), as
// paper/exercises.md tells a student whose lecturer handed out sets.
class Session {
 public:
  explicit Session(int n, std::string student = "")
      : n_(n),
        student_(std::move(student)),
        dir_(kTmp / fmt::format("exercise-{}{}", n, student_.empty() ? "" : "-" + student_)) {
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "run");
    if (!student_.empty()) {
      run(fmt::format("cpgwalk exercise {} --student {} --params-out run/{}-params.toml", n,
                      student_, student_));
      params_ = "run/" + student_ + "-params.toml";
    }
    documented_ = readDocumentedCommands(n);
    REQUIRE(!documented_.empty());
    for (const auto& c : documented_) outputs_[c] = run(c);
  }

  // the output (stdout and stderr) of the documented command `cmd`, which the text must print
  const std::string& out(const std::string& cmd) const {
    const auto it = outputs_.find(cmd);
    INFO("exercise " << n_ << " does not document: " << cmd);
    REQUIRE(it != outputs_.end());
    return it->second;
  }

  // a documented command with `from` replaced by `to` (the text's "then try ...")
  std::string variant(const std::string& cmd, const std::string& from,
                      const std::string& to) const {
    std::string c = cmd;
    out(cmd);
    const auto at = c.find(from);
    INFO(cmd << " has no " << from);
    REQUIRE(at != std::string::npos);
    return c.replace(at, from.size(), to);
  }

  // runs `cmd` (with `cpgwalk` the program under test) in the session's folder: its output
  std::string run(const std::string& cmd) {
    const std::string params = params_.empty() ? "" : " --params " + params_;
    const std::string program =
        std::regex_replace(cmd, std::regex("(^|&& |\\| )cpgwalk ([a-z]+)"),
                           std::string("$1") + CPGWALK_BINARY + " $2" + params);
    const fs::path log = dir_ / "output.txt";
    const int status = clitest::shellStatus(
        fmt::format("cd '{}' && ( {} ) >'{}' 2>&1", dir_.string(), program, log.string()));
    const std::string text = clitest::slurp(log);
    INFO("exercise " << n_ << ": " << cmd << "\n" << text);
    REQUIRE(status != 2);  // the text's command line is refused
    REQUIRE(status >= 0);
    return text;
  }

  nlohmann::json json(const std::string& file) const {
    std::ifstream in(dir_ / file);
    INFO("exercise " << n_ << ": no " << file);
    REQUIRE(in);
    return nlohmann::json::parse(in);
  }

  const fs::path& dir() const { return dir_; }

 private:
  int n_;
  std::string student_, params_;  // the student, their parameter file
  fs::path dir_;
  std::vector<std::string> documented_;
  std::map<std::string, std::string> outputs_;
};

// the number of the first match of `pattern`'s group `group` in `text`
double number(const std::string& text, const std::string& pattern, int group = 1) {
  std::smatch m;
  INFO("no match of " << pattern << " in:\n" << text);
  REQUIRE(std::regex_search(text, m, std::regex(pattern)));
  return std::stod(m[group].str());
}

// `cpgwalk cpg --single` and `--summary`: one NO's period and amplitude, the network period
double singlePeriod(const std::string& t) {
  return number(t, R"(oscillating = yes, period = ([0-9.]+) s)");
}
double singleAmplitude(const std::string& t) {
  return number(t, R"(amplitude of theta_hat = ([0-9.]+))");
}
double networkPeriod(const std::string& t) {
  return number(t, R"(network period ([0-9.]+) s)");
}
// the simulated single NO beside the network period
double besidePeriod(const std::string& t) {
  return number(t, R"(one NO alone: simulated ([0-9.]+) s)");
}
// the lag column of one NO's row of `cpgwalk cpg --summary`
double lagOf(const std::string& t, const std::string& no) {
  return number(t, "\n" + no + R"(\s+yes\s+\S+\s+\S+\s+(-?[0-9.]+))");
}
bool hipsOscillate(const std::string& t) {
  return std::regex_search(t, std::regex("\nlh +yes")) &&
         std::regex_search(t, std::regex("\nrh +yes"));
}
// the walk's line: speed and end time
double walkSpeed(const std::string& t) {
  return number(t, R"(walk: \w+ at t = [0-9.]+ s.*speed (-?[0-9.]+) m/s)");
}
double walkEnd(const std::string& t) {
  return number(t, R"(walk: \w+ at t = ([0-9.]+) s)");
}
// `plot --stats`: the period of one column
double statsPeriod(const std::string& t, const std::string& column) {
  return number(t, column + R"(: oscillating = yes, period = ([0-9.]+) s)");
}

using Answers = std::map<std::string, double>;

Answers doExercise1(Session& s) {
  const auto& base = s.out("cpgwalk cpg --single --duration 20");
  const auto& fast =
      s.out("cpgwalk cpg --single --duration 20 --set cpg.tau=0.05 --set cpg.tau_adapt=0.075");
  const auto& loud = s.out("cpgwalk cpg --single --duration 20 --set cpg.u0=10");
  return {{"period_s", singlePeriod(base)},
          {"period_error_pct", number(base, R"(\(([-+0-9.]+) % from Matsuoka)")},
          {"period_half_tau_s", singlePeriod(fast)},
          {"amplitude_ratio_double_u0", singleAmplitude(loud) / singleAmplitude(base)},
          {"w_ef_min", number(base, R"(region: ([0-9.]+) < w_ef)")},
          {"w_ef_max", number(base, R"(< w_ef < ([0-9.]+))")}};
}

Answers doExercise2(Session& s) {
  const std::string cmd =
      "cpgwalk cpg --summary --duration 20 --set cpg.w_hk=0 --set cpg.w_kh=0 --set cpg.w_lr=1 "
      "--set cpg.w_rl=1";
  const auto& pair = s.out(cmd);
  // "then try w_lr = w_rl = 0.5, 1.5, ...": the largest w, to 0.1, at which both hips oscillate
  double w_max = 0;
  for (int tenths = 5; tenths <= 40; ++tenths) {
    const double w = 0.1 * tenths;
    const auto t = s.run(s.variant(cmd, "--set cpg.w_lr=1 --set cpg.w_rl=1",
                                   fmt::format("--set cpg.w_lr={0} --set cpg.w_rl={0}", w)));
    if (!hipsOscillate(t)) break;
    w_max = w;
  }
  return {{"lag_cycles", lagOf(pair, "rh")},
          {"period_pair_s", networkPeriod(pair)},
          {"period_ratio_pair_single", networkPeriod(pair) / besidePeriod(pair)},
          {"w_max", w_max}};
}

Answers doExercise3(Session& s) {
  const auto& net = s.out("cpgwalk cpg --summary --duration 20");
  return {{"period_s", networkPeriod(net)},
          {"lag_lk", lagOf(net, "lk")},
          {"lag_rh", lagOf(net, "rh")},
          {"lag_rk", lagOf(net, "rk")},
          {"period_ratio_network_single", networkPeriod(net) / besidePeriod(net)}};
}

Answers doExercise4(Session& s) {
  const auto& joint = s.out("cpgwalk joint");
  return {{"inertia_kg_m2", number(joint, R"(= ([0-9.]+) kg m\^2)")},
          {"ts_max_estimate_ms", number(joint, R"(estimate 2 I / kd = ([0-9.]+) ms)")},
          {"ts_max_ms", number(joint, R"(largest stable Ts: ([0-9.]+) ms)")},
          {"kd_max", number(joint, R"(largest stable kd at Ts = [0-9.]+ ms: ([0-9.]+))")},
          {"tracking_lag_ms", number(joint, R"(lag ([0-9.]+) ms)")}};
}

Answers doExercise5(Session& s) {
  const auto& walk = s.out("cpgwalk walk --duration 20 --out run/walk.csv --summary run/walk.json");
  const auto& none = s.out(
      "cpgwalk walk --duration 20 --set feedback.k_h=0 --set feedback.k_k=0 --set "
      "init.hip_pitch_deg=0 --set init.knee_deg=0 --set init.ankle_pitch_deg=0 --out run/nofb.csv "
      "--summary run/nofb.json");
  // "halve both gains ... `cpgwalk params` prints them"
  const auto params = toml::parse(s.run("cpgwalk params"));
  const double k_h = params["feedback"]["k_h"].value_or(-1.0);
  const double k_k = params["feedback"]["k_k"].value_or(-1.0);
  REQUIRE(k_h > 0);
  REQUIRE(k_k > 0);
  const auto half = s.run(fmt::format(
      "cpgwalk walk --duration 20 --set feedback.k_h={} --set feedback.k_k={}", k_h / 2, k_k / 2));
  return {
      {"cpg_period_s", networkPeriod(s.out("cpgwalk cpg --summary --duration 20"))},
      {"hip_period_s",
       statsPeriod(s.out("cpgwalk plot run/walk.csv --columns q_l_hip_pitch,theta_hat_lh --stats"),
                   "q_l_hip_pitch")},
      {"hip_period_no_feedback_s",
       statsPeriod(s.out("cpgwalk plot run/nofb.csv --columns q_l_hip_pitch,theta_hat_lh --stats"),
                   "q_l_hip_pitch")},
      {"speed_mps", walkSpeed(walk)},
      {"speed_no_feedback_mps", walkSpeed(none)},
      {"speed_half_gain_mps", walkSpeed(half)}};
}

Answers doExercise6(Session& s) {
  s.out("cpgwalk walk --duration 20 --out run/walk.csv --summary run/walk.json");
  const auto& none = s.out(
      "cpgwalk walk --duration 20 --set ankle.kp1=0 --set ankle.kd=0 --set ankle.kp2=0 --set "
      "ankle.kd2=0 --out run/noankle.csv --summary run/noankle.json");
  return {{"max_pitch_deg", s.json("run/walk.json")["max_abs_trunk_pitch_deg"].get<double>()},
          {"max_pitch_no_ankle_deg",
           s.json("run/noankle.json")["max_abs_trunk_pitch_deg"].get<double>()},
          {"t_end_no_ankle_s", walkEnd(none)},
          {"speed_no_ankle_mps", walkSpeed(none)}};
}

Answers doExercise7(Session& s) {
  const auto& mid = s.out(
      "cpgwalk walk --duration 20 --set ground.mu=1.5 --summary run/mu15.json --out run/mu15.csv");
  const auto& high = s.out(
      "cpgwalk walk --duration 20 --set ground.mu=3 --summary run/mu3.json --out run/mu3.csv");
  s.out("cpgwalk walk --duration 20 --summary run/mu10.json --out run/mu10.csv");
  return {{"slip_m", s.json("run/mu10.json")["slip_distance_m"].get<double>()},
          {"slip_mu_1_5_m", s.json("run/mu15.json")["slip_distance_m"].get<double>()},
          {"speed_mu_1_5_mps", walkSpeed(mid)},
          {"speed_mu_3_mps", walkSpeed(high)}};
}

Answers doExercise8(Session& s) {
  const std::string at_1ms =
      "cpgwalk walk --duration 5 --set sim.ts=0.001 --set sim.cpg_dt=0.001 --set "
      "sim.log_every=0.01";
  // "try Ts between 0.5 and 2 ms in steps of 0.1 ms": the first whose line says diverged
  double bound = 0;
  for (int tenths = 5; tenths <= 20 && bound == 0; ++tenths) {
    const double ts = 1e-4 * tenths;
    const auto t = s.run(s.variant(
        at_1ms, "--set sim.ts=0.001 --set sim.cpg_dt=0.001 --set sim.log_every=0.01",
        fmt::format("--set sim.ts={0} --set sim.cpg_dt={0} --set sim.log_every={1}", ts, 10 * ts)));
    if (t.find("walk: diverged") != std::string::npos) bound = 0.1 * tenths;
  }
  const auto& at_2ms = s.out(
      "cpgwalk walk --duration 5 --set sim.ts=0.002 --set sim.cpg_dt=0.002 --set "
      "sim.log_every=0.02");
  return {{"ts_bound_ms", bound}, {"t_end_ts_2ms_s", walkEnd(at_2ms)}};
}

Answers doExercise9(Session& s) {
  const auto& small = s.out(
      "cpgwalk walk --duration 20 --set body.trunk_iyy=0.01 --summary run/iyy-small.json --out "
      "run/iyy-small.csv");
  const auto& large = s.out(
      "cpgwalk walk --duration 20 --set body.trunk_iyy=0.25 --summary run/iyy-large.json --out "
      "run/iyy-large.csv");
  return {{"speed_small_iyy_mps", walkSpeed(small)},
          {"speed_large_iyy_mps", walkSpeed(large)},
          {"max_pitch_small_iyy_deg",
           s.json("run/iyy-small.json")["max_abs_trunk_pitch_deg"].get<double>()},
          {"max_pitch_large_iyy_deg",
           s.json("run/iyy-large.json")["max_abs_trunk_pitch_deg"].get<double>()}};
}

// the answers read off the documented commands go to the self-check: all right
void checkExercise(int n, Answers (*answers)(Session&), const std::string& student = "") {
  Session s(n, student);
  const Answers given = answers(s);
  const fs::path file = s.dir() / fmt::format("exercise-{}.toml", n);
  {
    std::ofstream out(file);
    for (const auto& [key, value] : given) out << fmt::format("{} = {}\n", key, value);
  }
  const std::string verdict =
      s.run(fmt::format("cpgwalk exercise {} --check {}{}", n, file.string(),
                        student.empty() ? "" : " --student " + student));
  INFO(verdict);
  CHECK(verdict.find(fmt::format("exercise {}: {} right, 0 wrong, 0 missing", n, given.size())) !=
        std::string::npos);
}

}  // namespace

TEST_CASE("exercise 1's documented commands answer its questions", "[slow]") {
  checkExercise(1, doExercise1);
}
TEST_CASE("exercise 2's documented commands answer its questions", "[slow]") {
  checkExercise(2, doExercise2);
}
TEST_CASE("exercise 3's documented commands answer its questions", "[slow]") {
  checkExercise(3, doExercise3);
}
TEST_CASE("exercise 4's documented commands answer its questions", "[slow]") {
  checkExercise(4, doExercise4);
}
TEST_CASE("exercise 5's documented commands answer its questions", "[slow]") {
  checkExercise(5, doExercise5);
}
TEST_CASE("exercise 6's documented commands answer its questions", "[slow]") {
  checkExercise(6, doExercise6);
}
TEST_CASE("exercise 7's documented commands answer its questions", "[slow]") {
  checkExercise(7, doExercise7);
}
TEST_CASE("exercise 8's documented commands answer its questions", "[slow]") {
  checkExercise(8, doExercise8);
}
TEST_CASE("exercise 9's documented commands answer its questions", "[slow]") {
  checkExercise(9, doExercise9);
}

// a student's own set (instructor mode): the same commands with their parameter file
TEST_CASE("exercises 1-4 with a student's set, from the documented commands", "[slow]") {
  checkExercise(1, doExercise1, "student-a");
  checkExercise(2, doExercise2, "student-a");
  checkExercise(3, doExercise3, "student-a");
  checkExercise(4, doExercise4, "student-a");
}
TEST_CASE("exercises 5-6 with a student's set, from the documented commands", "[slow]") {
  checkExercise(5, doExercise5, "student-b");
  checkExercise(6, doExercise6, "student-b");
}
TEST_CASE("exercises 7-9 with a student's set, from the documented commands", "[slow]") {
  checkExercise(7, doExercise7, "student-c");
  checkExercise(8, doExercise8, "student-c");
  checkExercise(9, doExercise9, "student-c");
}
