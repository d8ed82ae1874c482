// Instructor mode: a student's parameter set is a pure function of the id and the exercise,
// inside the stated ranges at their precision; it changes the answers (one student's answers
// are wrong for another); the parameter file written for the student gives the numbers the
// check expects; a folder of answer files is graded one row per file; bad ids, files and
// folders stop with a one-line error.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "cli_runner.hpp"
#include "exercise/students.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "students";

double referenceOf(const Exercise& e, const std::string& key) {
  for (const auto& a : e.answers)
    if (a.key == key) return a.reference;
  FAIL("no answer " << key);
  return 0;
}

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

}  // namespace

TEST_CASE("a student's set is drawn from the id, inside the stated ranges") {
  const Params p = defaultParams();
  for (int n : {1, 4}) {
    const auto a = calcStudentExercise(n, "alice", p), again = calcStudentExercise(n, "alice", p);
    CHECK(a.sets == again.sets);
    const auto& vars = getStudentVariations(n);
    REQUIRE(a.sets.size() == vars.size());
    for (size_t i = 0; i < vars.size(); ++i) {
      const std::string prefix = std::string(vars[i].key) + "=";
      REQUIRE(a.sets[i].rfind(prefix, 0) == 0);
      const double v = std::stod(a.sets[i].substr(prefix.size()));
      const StudentRange r = calcStudentRange(vars[i]);
      CHECK(r.lo < r.hi);
      CHECK(v >= r.lo);
      CHECK(v <= r.hi);
      const double k = std::pow(10.0, vars[i].decimals);
      CHECK(std::abs(v * k - std::round(v * k)) < 1e-6);
    }
    // the ranges are around the package file's values, whatever the parameters in force: a
    // set applied on top of the student's own parameter file is the same set
    Params q = p;
    applyOverrides(q, a.sets);
    CHECK(calcStudentExercise(n, "alice", q).sets == a.sets);
    // the template records the set
    CHECK(formatAnswerFile(a.exercise, false, "alice", "", a.sets)
              .find("sets = [\"" + a.sets[0] + "\"") != std::string::npos);
    // five students, five different sets
    std::set<std::vector<std::string>> sets;
    for (const char* id : {"s1", "s2", "s3", "s4", "s5"})
      sets.insert(calcStudentExercise(n, id, p).sets);
    CHECK(sets.size() == 5);
  }
}

TEST_CASE("exercises that vary the same keys give a student one set") {
  const Params p = defaultParams();
  CHECK(calcStudentExercise(1, "alice", p).sets == calcStudentExercise(3, "alice", p).sets);
  CHECK(calcStudentExercise(1, "alice", p).sets != calcStudentExercise(4, "alice", p).sets);
}

TEST_CASE("a student's answers are right for them and wrong for another student") {
  const Params p = defaultParams();
  for (int n : {1, 3, 4}) {
    const auto alice = calcStudentExercise(n, "alice", p), bob = calcStudentExercise(n, "bob", p);
    std::map<std::string, double> answers;
    for (const auto& a : alice.exercise.answers) answers[a.key] = a.reference;
    int right_for_alice = 0, right_for_bob = 0;
    for (const auto& c : checkAnswers(alice.exercise, answers))
      right_for_alice += c.status == AnswerStatus::kRight;
    for (const auto& c : checkAnswers(bob.exercise, answers))
      right_for_bob += c.status == AnswerStatus::kRight;
    INFO("exercise " << n);
    CHECK(right_for_alice == int(alice.exercise.answers.size()));
    CHECK(right_for_bob < right_for_alice);
  }
  // the periods themselves move by more than the tolerance: exercise 1's period with beta and
  // w_ef of each
  const double pa = referenceOf(calcStudentExercise(1, "alice", p).exercise, "period_s");
  const double pb = referenceOf(calcStudentExercise(1, "bob", p).exercise, "period_s");
  CHECK(std::abs(pa - pb) > 0.002);
}

TEST_CASE("the student's parameter file gives the period the check expects") {
  fs::create_directories(kTmp);
  const fs::path params = kTmp / "alice-1.toml", templ = kTmp / "alice-1-answers.toml",
                 out = kTmp / "single.txt";
  fs::remove(params);
  fs::remove(templ);
  REQUIRE(
      clitest::runCpgwalk(fmt::format("exercise 1 --student alice --params-out {} --template {}",
                                      params.string(), templ.string())) == 0);
  REQUIRE(clitest::shellStatus(fmt::format("{} cpg --single --duration 20 --params {} >{}",
                                           CPGWALK_BINARY, params.string(), out.string())) == 0);
  std::smatch m;
  const std::string text = clitest::slurp(out);
  REQUIRE(std::regex_search(text, m, std::regex(R"(period = ([0-9.]+) s)")));
  const double printed = std::stod(m[1].str());
  const auto alice = calcStudentExercise(1, "alice", defaultParams());
  CHECK(std::abs(printed - referenceOf(alice.exercise, "period_s")) < 1e-4);
  // the template names the student and the exercise, and lists the student's sets
  const std::string t = clitest::slurp(templ);
  CHECK(t.find("student = \"alice\"") != std::string::npos);
  CHECK(t.find("exercise = 1") != std::string::npos);
  CHECK(t.find(formatStudentSets(alice.sets)) != std::string::npos);
  // checked without --student, the file's student is used: the reference answers are right
  const fs::path ref = kTmp / "alice-1-reference.toml";
  fs::remove(ref);
  fs::remove(fs::path(ref.string() + ".params.toml"));
  REQUIRE(clitest::runCpgwalk(
              fmt::format("exercise 1 --student alice --reference {}", ref.string())) == 0);
  CHECK(clitest::runCpgwalk(fmt::format("exercise 1 --check {}", ref.string())) == 0);
  // and wrong for bob, whose set is another
  CHECK(clitest::runCpgwalk(fmt::format("exercise 1 --student bob --check {}", ref.string())) ==
        2);  // the file names alice: refused
}

TEST_CASE("a folder of answer files is graded, one row per file") {
  const fs::path dir = kTmp / "grade";
  fs::remove_all(dir);
  const Params p = defaultParams();
  const auto alice = calcStudentExercise(4, "alice", p);
  std::string full = formatAnswerFile(alice.exercise, true, "alice");
  writeFile(dir / "alice-4.toml", full);
  // bob hands in alice's numbers under his own name
  writeFile(dir / "bob-4.toml", std::regex_replace(full, std::regex("alice"), "bob"));
  // carol answers one question, right for her set
  const auto carol = calcStudentExercise(1, "carol", p);
  writeFile(dir / "carol-1.toml", fmt::format("student = \"carol\"\nexercise = 1\nperiod_s = {}\n",
                                              referenceOf(carol.exercise, "period_s")));
  // a student's parameter file in the folder is not an answer file
  writeFile(dir / "carol-1-params.toml", "[cpg]\nbeta = 3.1\n");
  const auto grades = calcGrades(dir, p);
  const auto& rows = grades.rows;
  REQUIRE(grades.skipped == std::vector<std::string>{"carol-1-params.toml"});
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].student == "alice");
  CHECK(rows[0].right == 5);
  CHECK(rows[0].wrong == 0);
  CHECK(rows[1].student == "bob");
  CHECK(rows[1].wrong > 0);
  CHECK(rows[2].student == "carol");
  CHECK(rows[2].exercise == 1);
  CHECK(rows[2].right == 1);
  CHECK(rows[2].missing == 5);
  // bob's numbers are alice's set's; both are written at --reference's full precision
  CHECK_THAT(rows[1].flags, Catch::Contains("answers are alice's set's"));
  CHECK_THAT(rows[0].flags, Catch::Contains("as --reference writes them"));
  const std::string csv = formatGradesCsv(rows);
  CHECK(csv.rfind(
            "student,exercise,right,wrong,missing,answers,score_pct,file,error,flags,1:period_s,",
            0) == 0);
  CHECK(csv.find("\nalice,4,5,0,0,5,100.0,alice-4.toml,,") != std::string::npos);
  CHECK(csv.find("\ncarol,1,1,0,5,6,16.7,carol-1.toml,,") != std::string::npos);
  // per question: carol's period is right, her other questions missing, exercise 4's blank
  CHECK(csv.find(",right,missing,missing,missing,missing,missing,,,,,\n") != std::string::npos);

  // the command writes the same CSV
  const fs::path out = kTmp / "grades.csv";
  fs::remove(out);
  fs::remove(fs::path(out.string() + ".params.toml"));
  REQUIRE(clitest::runCpgwalk(
              fmt::format("exercise grade {} --out {}", dir.string(), out.string())) == 0);
  CHECK(clitest::slurp(out) == csv);
}

TEST_CASE("grading flags solutions.md's numbers, a renamed file and two files of one student") {
  const fs::path dir = kTmp / "grade-copies";
  fs::remove_all(dir);
  const Params p = defaultParams();
  // dave hands in solutions.md's numbers (the package file's, at their printed precision)
  const Exercise package = calcExercise(1, p);
  std::string dave = "student = \"dave\"\nexercise = 1\n";
  for (const auto& a : package.answers)
    dave += fmt::format("{} = {:.{}f}\n", a.key, a.reference, a.decimals);
  writeFile(dir / "dave-1.toml", dave);
  // erin's file is alice's template with the name changed: alice's parameter set in it
  const auto alice = calcStudentExercise(1, "alice", p);
  const std::string alice_template =
      formatAnswerFile(alice.exercise, false, "alice", "", alice.sets);
  writeFile(dir / "alice-1.toml", alice_template);
  writeFile(
      dir / "erin-1.toml",
      std::regex_replace(alice_template, std::regex("student = \"alice\""), "student = \"erin\""));
  // two files of frank for exercise 1: neither is graded
  writeFile(dir / "frank-1.toml", "student = \"frank\"\nexercise = 1\n");
  writeFile(dir / "frank-1-again.toml", "student = \"frank\"\nexercise = 1\n");
  const auto rows = calcGrades(dir, p).rows;
  REQUIRE(rows.size() == 5);
  CHECK(rows[1].student == "dave");
  CHECK_THAT(rows[1].flags, Catch::Contains("solutions.md's, not this student's set's"));
  CHECK_THAT(rows[1].flags, !Catch::Contains("--reference"));  // 4-decimal numbers
  CHECK(rows[2].student == "erin");
  CHECK_THAT(rows[2].error, Catch::Contains("the one drawn for student alice"));
  CHECK_THAT(rows[3].error, Catch::Contains("one of 2 answer files of student frank"));
  CHECK_THAT(rows[4].error, Catch::Contains("one of 2 answer files of student frank"));
  // a row that could not be graded has blank counts, not zeros
  CHECK(formatGradesCsv(rows).find("\nerin,1,,,,,,erin-1.toml,") != std::string::npos);
}

TEST_CASE("bad students, answer files and folders stop with a one-line error") {
  const Params p = defaultParams();
  CHECK_THROWS_WITH(calcStudentExercise(1, "a b", p), Catch::Contains("a student id is"));
  CHECK_THROWS_WITH(calcStudentExercise(1, "", p), Catch::Contains("a student id is"));
  CHECK_THROWS_WITH(calcStudentExercise(10, "alice", p), Catch::Contains("not an exercise"));
  const fs::path dir = kTmp / "bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  CHECK_THROWS_WITH(calcGrades(dir, p), Catch::Contains("no answer files"));
  CHECK_THROWS_WITH(calcGrades(dir / "none", p), Catch::Contains("not a folder"));
  CHECK_THROWS_WITH(calcStudentExercise(1, "Alice", p), Catch::Contains("lower-case ASCII"));
  // each bad file is its own row with its error; the others are graded
  writeFile(dir / "a-anon.toml", "period_s = 0.5\n");
  writeFile(dir / "b-dan.toml", "student = \"dan\"\nexercise = 1\nperiod_s = 0.5\n");
  writeFile(dir / "c-dan-again.toml", "student = \"dan\"\nexercise = 1\n");
  writeFile(dir / "d-dan-typo.toml", "student = \"dan\"\nexercise = 3\nperod_s = 0.8\n");
  writeFile(dir / "e-dan-12.toml", "student = \"dan\"\nexercise = 12\n");
  writeFile(dir / "f-dan-set.toml",
            "student = \"dan\"\nexercise = 4\nsets = [\"torque.kp_h=1\"]\n");
  std::map<std::string, std::string> error;
  for (const auto& r : calcGrades(dir, p).rows) error[r.file] = r.error;
  REQUIRE(error.size() == 6);
  CHECK_THAT(error["a-anon.toml"], Catch::Contains("names no student and exercise"));
  // two files of dan for exercise 1: neither is graded
  CHECK_THAT(error["b-dan.toml"], Catch::Contains("one of 2 answer files of student dan"));
  CHECK_THAT(error["c-dan-again.toml"], Catch::Contains("one of 2 answer files of student dan"));
  CHECK_THAT(error["d-dan-typo.toml"], Catch::Contains("'perod_s' is not an answer"));
  CHECK_THAT(error["e-dan-12.toml"], Catch::Contains("exercise must be a whole number 1 .. 9"));
  CHECK_THAT(error["f-dan-set.toml"], Catch::Contains("is not the one this package draws"));
  // the command line
  CHECK(clitest::runCpgwalk("exercise 1 --student 'x y'") == 2);
  CHECK(clitest::runCpgwalk("exercise 1 --student ''") == 2);
  // a template never replaces a file that holds answers
  writeFile(dir / "filled.toml", "student = \"dan\"\nexercise = 1\nperiod_s = 0.5\n");
  CHECK(clitest::runCpgwalk("exercise 1 --student dan --template " +
                            (dir / "filled.toml").string()) == 2);
  CHECK(clitest::slurp(dir / "filled.toml").find("period_s = 0.5") != std::string::npos);
  CHECK(clitest::runCpgwalk("exercise 1 --params-out " + (dir / "p.toml").string()) == 2);
  CHECK(clitest::runCpgwalk("exercise grade") == 2);
  // the command grades what it can and writes every row
  const fs::path csv = kTmp / "bad-grades.csv";
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".params.toml"));
  CHECK(clitest::runCpgwalk("exercise grade " + dir.string() + " --out " + csv.string()) == 0);
  const std::string text = clitest::slurp(csv);
  CHECK(std::count(text.begin(), text.end(), '\n') == 1 + 7);  // six bad files and filled.toml
  CHECK(text.find("answer files of student dan for exercise 1: none is graded") !=
        std::string::npos);
  CHECK(clitest::runCpgwalk("exercise all --student alice --solutions " +
                            (dir / "s.md").string()) == 2);
  CHECK(!fs::exists(dir / "p.toml"));
  CHECK(!fs::exists(dir / "s.md"));
}

TEST_CASE("every exercise gives a student a meaningful set", "[slow]") {
  const Params p = defaultParams();
  for (int n = 1; n <= kNumExercises; ++n) {
    INFO("exercise " << n);
    const auto s = calcStudentExercise(n, "student-7", p);
    for (const auto& a : s.exercise.answers) CHECK(std::isfinite(a.reference));
  }
}

namespace {

// how many of `ids` students' references of each answer of exercise n differ from the package
// file's by more than the answer's tolerance (solutions.md's numbers then fail for them)
std::map<std::string, int> countMovedAnswers(int n, int ids) {
  const Params p = defaultParams();
  const Exercise ref = calcExercise(n, p);
  std::map<std::string, int> moved;
  for (const auto& a : ref.answers) moved[a.key] = 0;
  for (int i = 0; i < ids; ++i) {
    const auto s = calcStudentExercise(n, fmt::format("id-{}", i), p);
    for (size_t k = 0; k < ref.answers.size(); ++k) {
      const ExerciseAnswer &mine = s.exercise.answers[k], &theirs = ref.answers[k];
      if (std::fabs(mine.reference - theirs.reference) > theirs.tolerance) ++moved[mine.key];
    }
  }
  return moved;
}

// the answers a student's set does not move, as paper/teaching.md names them ("Answers that do
// not move"): fixed by the question itself (an exact ratio, a bound of keys not varied, a lag
// the symmetry or the hip-knee coupling sets, a period or a bound of what no set changes); each
// moves for at most 5 % of the students checked, every other answer for at least `min_moved`
const std::map<int, std::set<std::string>> kFixedAnswers = {
    {1, {"amplitude_ratio_double_u0", "w_ef_min"}},
    {2, {"lag_cycles"}},
    {3, {"lag_rh", "lag_lk", "lag_rk"}},
    {5, {"cpg_period_s", "hip_period_no_feedback_s"}},
    {8, {"t_end_ts_2ms_s", "ts_bound_ms"}},
};

void checkMovedAnswers(int n, int ids, int min_moved) {
  INFO("exercise " << n);
  const auto fixed = kFixedAnswers.count(n) ? kFixedAnswers.at(n) : std::set<std::string>{};
  for (const auto& [key, count] : countMovedAnswers(n, ids)) {
    INFO(key << " moved beyond its tolerance for " << count << " of " << ids << " students");
    if (fixed.count(key))
      CHECK(count * 20 <= ids);
    else
      CHECK(count >= min_moved);
  }
}

}  // namespace

TEST_CASE("a student's set moves every CPG and joint answer beyond its tolerance, but the named",
          "[slow]") {
  for (int n = 1; n <= 4; ++n) checkMovedAnswers(n, 100, 70);
}

TEST_CASE("a student's set moves every walker answer beyond its tolerance, but the named",
          "[slow]") {
  // the walks are costly: 3 students, each answer moved for one of them at least
  for (int n = 5; n <= kNumExercises; ++n) checkMovedAnswers(n, 3, 1);
}
