#include "exercise/students.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <tuple>
#include <type_traits>

#include "gait/walk_result.hpp"
#include "util/random.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// the CPG's own constants that the text of exercises 1-3 never sets by value: beta and w_ef
// (the commands set tau, tau', u0 and the cross weights by value, so those stay the file's)
const std::vector<StudentVariation> kCpgVariations = {
    {"cpg.beta", 0.15, 2,
     "the adaptation's strength: period and amplitude change, the region's upper bound 1 + beta "
     "stays above every w_ef drawn"},
    {"cpg.w_ef", 0.1, 2,
     "the extensor-flexor inhibition: the period changes, w_ef stays inside Matsuoka's region "
     "(above 1 + tau/tau')"},
};

// the single joint: the thigh's mass and the hip's PD gains (exercise 4's `--set` commands
// change Ts and kd to look, not to answer)
const std::vector<StudentVariation> kJointVariations = {
    {"body.thigh_mass", 0.25, 3, "the thigh's inertia about the hip changes with it"},
    {"body.thigh_length", 0.25, 3,
     "the thigh's length: the m (l/2)^2 part of its inertia about the hip"},
    {"torque.kp_h", 0.15, 0, "the hip's stiffness: the tracking lag changes"},
    {"torque.kd_h", 0.2, 2,
     "the hip's damping: the Ts bound 2 I / kd changes; the loop stays stable at the file's Ts"},
};

// the walker: the CPG's input, the hip's reflex gain and the trunk's mass, a few per cent each
// (the planted walk is an isolated point of the maps: with the package's file, inside these
// ranges the 20 s walk still completes, at speeds of 0.145-0.157 m/s and trunk pitches of
// 13-16 deg, a spread the answers' tolerances resolve; a draw whose walk falls is skipped)
const std::vector<StudentVariation> kWalkVariations = {
    {"cpg.u0", 0.06, 2, "the CPG's tonic input: the amplitude of the joints' references"},
    {"feedback.k_h", 0.06, 2, "the hip's stretch-reflex gain (eq. 4): the entrained rhythm"},
    {"body.trunk_mass", 0.1, 3, "the load the legs carry"},
};

// the number a key holds in p
double getNumber(const Params& p, const std::string& key) {
  double value = std::numeric_limits<double>::quiet_NaN();
  visitParams(p, [&](const std::string& k, const Bounds&, const auto& field) {
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(field)>>)
      if (k == key) value = field;
  });
  if (!std::isfinite(value))
    throw ParamError(fmt::format("student variation: {} is not a number key", key));
  return value;
}

// 64-bit FNV-1a
uint64_t hashText(const std::string& s) {
  uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// the first exercise that varies the same keys as n: exercises that share their variations share
// the student's set (one parameter file for exercises 1-3, one for 5-9)
int groupOf(int n) {
  int first = n;
  while (first > 1 && &getStudentVariations(first - 1) == &getStudentVariations(n)) --first;
  return first;
}

std::vector<std::string> drawSets(int n, const std::string& student, int draw) {
  RandomEngine rng(hashText(fmt::format("{}/{}/{}", student, groupOf(n), draw)));
  std::vector<std::string> sets;
  for (const auto& v : getStudentVariations(n)) {
    const StudentRange r = calcStudentRange(v);
    const double u = drawUniform(rng);  // [0, 1)
    const double k = std::pow(10.0, r.decimals);
    const double value = std::round((r.lo + u * (r.hi - r.lo)) * k) / k;
    sets.push_back(fmt::format("{}={:.{}f}", r.key, value, r.decimals));
  }
  return sets;
}

// whether exercise e, computed with q, still asks what its text asks
bool isMeaningful(const Exercise& e, const Params& q) {
  for (const auto& a : e.answers)
    if (!std::isfinite(a.reference)) return false;
  if (e.number < kFirstWalkingExercise) return true;
  WalkOptions o(q);
  o.duration = kExerciseWalkSeconds;
  return runWalk(q, o).verdict.completed;
}

// a parameter file (a student's --params, a sidecar): a TOML file with tables, not answers
bool isParamFile(const fs::path& file) {
  try {
    const toml::table doc = toml::parse_file(file.string());
    for (auto&& [k, node] : doc)
      if (node.is_table()) return true;
  } catch (const toml::parse_error&) {
  }
  return false;
}

}  // namespace

const std::vector<StudentVariation>& getStudentVariations(int n) {
  if (n < 1 || n > kNumExercises)
    throw ParamError(fmt::format("exercise: {} is not an exercise (1 .. {})", n, kNumExercises));
  if (n <= 3) return kCpgVariations;
  if (n == 4) return kJointVariations;
  return kWalkVariations;
}

StudentRange calcStudentRange(const StudentVariation& v) {
  static const Params kPackage = defaultParams();
  const double value = getNumber(kPackage, v.key);
  const double k = std::pow(10.0, v.decimals);
  const double a = std::round(value * (1 - v.spread) * k) / k,
               b = std::round(value * (1 + v.spread) * k) / k;
  return {v.key, std::min(a, b), std::max(a, b), v.decimals};
}

void validateStudentId(const std::string& id) {
  // lower case only: "Alice" and "alice" would draw different sets
  const bool ok = !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
  });
  if (!ok)
    throw ParamError(fmt::format(
        "--student '{}': a student id is 1-64 lower-case ASCII letters, digits, '.', '_' or '-'",
        id));
}

StudentExercise calcStudentExercise(int n, const std::string& student, const Params& p) {
  validateStudentId(student);
  for (int draw = 0; draw < kStudentDraws; ++draw) {
    StudentExercise s{student, draw, drawSets(n, student, draw), p, {}};
    applyOverrides(s.params, s.sets);
    s.exercise = calcExercise(n, s.params);
    if (isMeaningful(s.exercise, s.params)) return s;
  }
  throw ParamError(fmt::format(
      "exercise {}, student {}: none of {} parameter draws keeps the exercise meaningful "
      "(with these parameters, the ranges of getStudentVariations do not fit)",
      n, student, kStudentDraws));
}

std::string formatStudentVariations() {
  std::string out =
      "\n## For the lecturer: the parameters varied per student\n\n"
      "`cpgwalk exercise N --student ID` draws each of these keys uniformly in its range (the "
      "package's parameter file's value ± the spread) from the student's id (the same id, the "
      "same set), on top of the parameters in force; a draw whose exercise loses its meaning (an "
      "answer that is "
      "not a number, or for the walker's exercises a 20 s walk that falls) is replaced by the "
      "next. Exercises that vary the same keys share a student's set. Answers that the physics "
      "makes the same for every set (the hips' antiphase lag of 0.5, the amplitude ratio of "
      "exactly 2 with u0 doubled, a bound of Matsuoka's region that depends only on tau and "
      "tau') are the same for every student. paper/teaching.md says how to hand the sets out "
      "and grade them.\n\n"
      "| exercises | key | range | spread | why |\n| --- | --- | --- | --- | --- |\n";
  int first = 1;
  for (int n = 1; n <= kNumExercises; ++n) {
    // exercises that share their variations share a row group
    if (n < kNumExercises && &getStudentVariations(n + 1) == &getStudentVariations(n)) continue;
    const std::string which = first == n ? fmt::format("{}", n) : fmt::format("{}-{}", first, n);
    for (const auto& v : getStudentVariations(n)) {
      const StudentRange r = calcStudentRange(v);
      out += fmt::format("| {} | `{}` | {:.{}f} .. {:.{}f} | {:g} % | {} |\n", which, r.key, r.lo,
                         r.decimals, r.hi, r.decimals, 100 * v.spread, v.why);
    }
    first = n + 1;
  }
  return out;
}

std::string formatStudentSets(const std::vector<std::string>& sets) {
  std::string out;
  for (const auto& s : sets) out += (out.empty() ? "--set " : " --set ") + s;
  return out;
}

std::vector<fs::path> listAnswerFiles(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw ParamError(fmt::format("exercise grade: {}: not a folder", dir.string()));
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && entry.path().extension() == ".toml" &&
        name.find(".params.toml") == std::string::npos)
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

namespace {

// a graded file: its student's exercise and the numbers it gives
struct GradedFile {
  size_t row;
  StudentExercise s;
  std::map<std::string, double> given;
  std::map<std::string, int> digits;  // significant digits of each number as written
};

// the significant digits of every `key = number` line of a file
std::map<std::string, int> readAnswerDigits(const fs::path& file) {
  std::map<std::string, int> out;
  const std::regex line(
      R"(^\s*([A-Za-z0-9_]+)\s*=\s*([-+]?[0-9.]+)(?:[eE][-+]?[0-9]+)?\s*(#.*)?$)");
  std::ifstream in(file);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (!std::regex_match(l, m, line)) continue;
    std::string d = m[2].str();
    d.erase(std::remove_if(d.begin(), d.end(), [](char c) { return c < '0' || c > '9'; }), d.end());
    d.erase(0, d.find_first_not_of('0'));
    out[m[1].str()] = int(d.size());
  }
  return out;
}

// how many of `f`'s answers are accepted for `other`'s references but not for its own
int countBorrowed(const GradedFile& f, const Exercise& other) {
  int n = 0;
  for (size_t k = 0; k < f.s.exercise.answers.size() && k < other.answers.size(); ++k) {
    const ExerciseAnswer& mine = f.s.exercise.answers[k];
    const auto it = f.given.find(mine.key);
    if (it != f.given.end() && !isAccepted(mine, it->second) &&
        isAccepted(other.answers[k], it->second))
      ++n;
  }
  return n;
}

// the flags of every graded file: copied from solutions.md, from another student, --reference
void flagCopies(std::vector<GradedFile>& files, std::vector<GradeRow>& rows, const Params& p) {
  std::map<int, Exercise> package;  // the package file's references (solutions.md's numbers)
  for (GradedFile& f : files) {
    std::vector<std::string> flags;
    const int n = f.s.exercise.number;
    if (!package.count(n)) package.emplace(n, calcExercise(n, p));
    if (const int k = countBorrowed(f, package.at(n)); k > 0)
      flags.push_back(fmt::format("{} answer{} solutions.md's, not this student's set's", k,
                                  k == 1 ? " is" : "s are"));
    for (const GradedFile& o : files)
      if (&o != &f && o.s.exercise.number == n && o.s.student != f.s.student)
        if (const int k = countBorrowed(f, o.s.exercise); k > 0)
          flags.push_back(
              fmt::format("{} answer{} {}'s set's", k, k == 1 ? " is" : "s are", o.s.student));
    int full = 0;
    for (const auto& [key, d] : f.digits) full += d >= 12 && f.given.count(key);
    if (full > 0)
      flags.push_back(
          fmt::format("{} answer{} written to {} digits or more, as --reference "
                      "writes them",
                      full, full == 1 ? "" : "s", 12));
    std::string text;
    for (const auto& fl : flags) text += (text.empty() ? "" : "; ") + fl;
    rows[f.row].flags = text;
  }
}

}  // namespace

Grades calcGrades(const fs::path& dir, const Params& p,
                  const std::function<void(int, int)>& progress) {
  const std::vector<fs::path> files = listAnswerFiles(dir);
  if (files.empty())
    throw ParamError(
        fmt::format("exercise grade: {}: no answer files (*.toml) in the folder", dir.string()));
  Grades g;
  // the students and exercises the files name: a student with two files for one exercise gets
  // neither graded (which one counts is the lecturer's call), a parameter set drawn for another
  // student of the folder is named
  std::map<std::pair<std::string, int>, int> count;
  std::vector<std::string> ids;
  for (const fs::path& f : files) try {
      const AnswerIdentity who = readAnswerIdentity(f);
      ++count[{who.student, who.exercise}];
      if (!who.student.empty()) ids.push_back(who.student);
    } catch (const ParamError&) {
    }
  std::vector<GradedFile> graded;
  for (size_t i = 0; i < files.size(); ++i) {
    if (progress) progress(int(i), int(files.size()));
    GradeRow row;
    row.file = files[i].filename().string();
    try {
      const AnswerIdentity who = readAnswerIdentity(files[i]);
      row.student = who.student;
      row.exercise = who.exercise;
      if (who.student.empty() && who.exercise == 0 && isParamFile(files[i])) {
        g.skipped.push_back(row.file);
        continue;
      }
      if (who.student.empty() || who.exercise == 0)
        throw ParamError(
            "names no student and exercise (`student = \"id\"`, `exercise = N`: `cpgwalk "
            "exercise N --student ID --template FILE` writes them)");
      validateStudentId(who.student);
      if (const int n = count[{who.student, who.exercise}]; n > 1)
        throw ParamError(
            fmt::format("one of {} answer files of student {} for exercise {}: "
                        "none is graded, keep one",
                        n, who.student, who.exercise));
      const auto s = calcStudentExercise(who.exercise, who.student, p);
      if (!who.sets.empty() && who.sets != s.sets)
        for (const std::string& other : ids)
          if (other != who.student && calcStudentExercise(who.exercise, other, p).sets == who.sets)
            throw ParamError(fmt::format(
                "{}: its parameter set is the one drawn for student {}, not for {}: a copy of "
                "{}'s file?",
                files[i].string(), other, who.student, other));
      checkStudentSets(files[i], who, s);
      const auto given = readAnswerFile(files[i], who.exercise);
      for (const auto& c : checkAnswers(s.exercise, given)) {
        row.right += c.status == AnswerStatus::kRight;
        row.wrong += c.status == AnswerStatus::kWrong;
        row.missing += c.status == AnswerStatus::kMissing;
        row.questions.push_back({c.answer->key, c.status == AnswerStatus::kRight   ? "right"
                                                : c.status == AnswerStatus::kWrong ? "wrong"
                                                                                   : "missing"});
      }
      graded.push_back({g.rows.size(), s, given, readAnswerDigits(files[i])});
    } catch (const ParamError& e) {
      // one file's error is that file's row: the rest of the class is graded
      row.error = e.what();
      row.right = row.wrong = row.missing = 0;
      row.questions.clear();
    }
    g.rows.push_back(row);
  }
  flagCopies(graded, g.rows, p);
  std::sort(g.rows.begin(), g.rows.end(), [](const GradeRow& a, const GradeRow& b) {
    return std::tie(a.student, a.exercise, a.file) < std::tie(b.student, b.exercise, b.file);
  });
  return g;
}

void checkStudentSets(const fs::path& file, const AnswerIdentity& who, const StudentExercise& s) {
  if (!who.sets.empty() && who.sets != s.sets)
    throw ParamError(fmt::format(
        "{}: its parameter set ({}) is not the one this package draws for student {} ({}): was "
        "the parameter file changed since the sets were handed out?",
        file.string(), formatStudentSets(who.sets), s.student, formatStudentSets(s.sets)));
}

// a CSV field: quoted when it holds a comma, a quote or a line break
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string formatGradesCsv(const std::vector<GradeRow>& rows) {
  // one column per question of the exercises graded, in exercise and question order
  std::vector<std::pair<int, std::string>> columns;
  for (const auto& r : rows)
    for (const auto& q : r.questions)
      if (std::find(columns.begin(), columns.end(), std::pair{r.exercise, q.first}) ==
          columns.end())
        columns.push_back({r.exercise, q.first});
  std::stable_sort(columns.begin(), columns.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out = "student,exercise,right,wrong,missing,answers,score_pct,file,error,flags";
  for (const auto& [n, key] : columns) out += fmt::format(",{}:{}", n, key);
  out += "\n";
  for (const auto& r : rows) {
    const int answers = r.right + r.wrong + r.missing;
    const bool graded = r.error.empty();
    const auto count = [&](int x) { return graded ? std::to_string(x) : std::string(); };
    out += fmt::format(
        "{},{},{},{},{},{},{},{},{},{}", csvField(r.student),
        r.exercise == 0 ? std::string() : std::to_string(r.exercise), count(r.right),
        count(r.wrong), count(r.missing), count(answers),
        graded && answers > 0 ? fmt::format("{:.1f}", 100.0 * r.right / answers) : std::string(),
        csvField(r.file), csvField(r.error), csvField(r.flags));
    for (const auto& [n, key] : columns) {
      std::string v;
      if (n == r.exercise)
        for (const auto& q : r.questions)
          if (q.first == key) v = q.second;
      out += "," + v;
    }
    out += "\n";
  }
  return out;
}

}  // namespace cpgwalk
