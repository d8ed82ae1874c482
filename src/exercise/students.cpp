#include "exercise/students.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <type_traits>

#include "gait/walk_result.hpp"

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

std::vector<std::string> drawSets(int n, const std::string& student, int draw) {
  std::mt19937_64 rng(hashText(fmt::format("{}/{}/{}", student, n, draw)));
  std::vector<std::string> sets;
  for (const auto& v : getStudentVariations(n)) {
    const StudentRange r = calcStudentRange(v);
    const double u = double(rng() >> 11) * 0x1.0p-53;  // [0, 1)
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
  const bool ok = !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  });
  if (!ok)
    throw ParamError(
        fmt::format("--student '{}': a student id is 1-64 letters, digits, '.', '_' or '-'", id));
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
      "package's parameter file's value -+ the spread) from the student's id (the same id, the "
      "same set), on top of the parameters in force; a draw whose exercise loses its meaning (an "
      "answer that is "
      "not a number, or for the walker's exercises a 20 s walk that falls) is replaced by the "
      "next. paper/teaching.md says how to hand the sets out and grade them.\n\n"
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

std::vector<GradeRow> calcGrades(const fs::path& dir, const Params& p,
                                 const std::function<void(int, int)>& progress) {
  if (!fs::is_directory(dir))
    throw ParamError(fmt::format("exercise grade: {}: not a folder", dir.string()));
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".toml" &&
        entry.path().string().find(".params.toml") == std::string::npos)
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw ParamError(
        fmt::format("exercise grade: {}: no answer files (*.toml) in the folder", dir.string()));
  // every file's identity first: a bad file stops the grading before anything is computed
  std::vector<AnswerIdentity> who;
  std::set<std::pair<std::string, int>> seen;
  for (const auto& f : files) {
    who.push_back(readAnswerIdentity(f));
    const auto& w = who.back();
    if (w.student.empty() || w.exercise == 0)
      throw ParamError(fmt::format(
          "{}: an answer file to grade names its student and exercise (`student = \"id\"`, "
          "`exercise = N`: `cpgwalk exercise N --student ID --template FILE` writes them)",
          f.string()));
    validateStudentId(w.student);
    if (!seen.insert({w.student, w.exercise}).second)
      throw ParamError(fmt::format("{}: a second answer file of student {} for exercise {}",
                                   f.string(), w.student, w.exercise));
  }
  std::vector<GradeRow> rows;
  for (size_t i = 0; i < files.size(); ++i) {
    if (progress) progress(int(i), int(files.size()));
    const auto s = calcStudentExercise(who[i].exercise, who[i].student, p);
    GradeRow row{who[i].student, who[i].exercise, 0, 0, 0, files[i].filename().string()};
    for (const auto& c : checkAnswers(s.exercise, readAnswerFile(files[i], s.exercise))) {
      row.right += c.status == AnswerStatus::kRight;
      row.wrong += c.status == AnswerStatus::kWrong;
      row.missing += c.status == AnswerStatus::kMissing;
    }
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end(), [](const GradeRow& a, const GradeRow& b) {
    return std::tie(a.student, a.exercise) < std::tie(b.student, b.exercise);
  });
  return rows;
}

// a CSV field: quoted when it holds a comma, a quote or a line break
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string formatGradesCsv(const std::vector<GradeRow>& rows) {
  std::string out = "student,exercise,right,wrong,missing,answers,score_pct,file\n";
  for (const auto& r : rows) {
    const int answers = r.right + r.wrong + r.missing;
    out += fmt::format("{},{},{},{},{},{},{:.1f},{}\n", r.student, r.exercise, r.right, r.wrong,
                       r.missing, answers, answers > 0 ? 100.0 * r.right / answers : 0.0,
                       csvField(r.file));
  }
  return out;
}

}  // namespace cpgwalk
