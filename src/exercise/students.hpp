#pragma once
// Instructor mode for the exercises of paper/exercises.md: every student gets, per exercise, a
// parameter set of their own, drawn from the student's name, and is checked against the
// package's answers for that set; a folder of answer files is graded in one CSV.
//
// A student's set varies the keys getStudentVariations(n) lists, each uniformly within a range
// around the package's parameter file's value (data/params/paper.toml, the built-in
// defaults), chosen so that the exercise keeps its meaning (stated beside each range), and is
// applied on top of the parameters in force. The values are absolute, so a set applied twice
// (the check run with the student's own parameter file as --params) is the same set. The draw is a
// pure function of (student, exercise, draw number): a 64-bit FNV-1a hash of
// "student/exercise/draw" seeds std::mt19937_64 (whose sequence the C++ standard fixes), each value
// lo + u (hi - lo) with u from the top 53 bits, rounded to the range's decimals. A draw whose
// exercise has lost its meaning (a reference answer that is not a number; for the walker's
// exercises, a 20 s walk that falls or diverges) is skipped for the next draw, up to kStudentDraws
// draws.
//
//   getStudentVariations   the keys varied in exercise n and their ranges
//   calcStudentExercise    a student's set and the exercise computed with it
//   calcGrades             every answer file of a folder checked: one row per file

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "exercise/exercises.hpp"

namespace cpgwalk {

inline constexpr int kStudentDraws = 8;

// a key varied per student: with the package file's value v of it, drawn in v (1 -+ spread)
struct StudentVariation {
  const char* key;  // section.key of the parameter file
  double spread;    // the relative half-width of the range [-]
  int decimals;     // the value's precision
  const char* why;  // what it changes, and why the exercise keeps its meaning
};

// the keys exercise n (1..kNumExercises) varies per student
const std::vector<StudentVariation>& getStudentVariations(int n);

// a variation's range, around the package file's value
struct StudentRange {
  std::string key;
  double lo = 0, hi = 0;  // in the key's unit
  int decimals = 0;
};
StudentRange calcStudentRange(const StudentVariation& v);

// throws ParamError unless `id` is 1-64 characters of letters, digits, '.', '_' and '-'
void validateStudentId(const std::string& id);

struct StudentExercise {
  std::string student;
  int draw = 0;                   // the first meaningful draw (0-based)
  std::vector<std::string> sets;  // "section.key=value", applied on top of the parameters
  Params params;                  // the parameters with the sets applied
  Exercise exercise;              // computed with `params`
};

// the student's set for exercise n and the exercise's references with it; throws ParamError
// for a bad id or n, and when none of kStudentDraws draws keeps the exercise meaningful
StudentExercise calcStudentExercise(int n, const std::string& student, const Params& p);

// the markdown section of paper/solutions.md that lists, per exercise, the keys varied per
// student, their ranges and why
std::string formatStudentVariations();

// "--set a=1 --set b=2"
std::string formatStudentSets(const std::vector<std::string>& sets);

// throws ParamError naming the file when the answer file records a parameter set (the template
// writes it) other than the one drawn for its student: the package's parameter file changed
// since the sets were handed out
void checkStudentSets(const std::filesystem::path& file, const AnswerIdentity& who,
                      const StudentExercise& s);

// one answer file graded
struct GradeRow {
  std::string student;  // as the file names it ("" if it does not)
  int exercise = 0;
  int right = 0, wrong = 0, missing = 0;
  std::string file;   // its name within the folder
  std::string error;  // why it could not be graded ("" when graded)
  // each answer of the exercise: "right", "wrong" or "missing" (empty when not graded)
  std::vector<std::pair<std::string, std::string>> questions;
  // what looks copied, "; "-separated ("" none): answers that are solutions.md's (the package
  // file's) or another student's of the folder where this student's set differs, answers
  // written at --reference's full precision
  std::string flags;
};

struct Grades {
  std::vector<GradeRow> rows;        // by student, exercise and file
  std::vector<std::string> skipped;  // parameter files in the folder (tables, no answers)
};

// every *.toml of `dir` (not its subfolders, nor *.params.toml), each checked against its own
// student's set; a file that cannot be graded (no student or exercise, a second file of the same
// student and exercise, a key that is not an answer, another parameter set) is a row with its
// error, the rest are graded. Throws ParamError for a folder without answer files. `progress`
// is called before each file with its index and the count.
// the files of a folder that calcGrades reads: its *.toml but the sidecars (*.params.toml),
// sorted; throws ParamError when `dir` is not a folder
std::vector<std::filesystem::path> listAnswerFiles(const std::filesystem::path& dir);

Grades calcGrades(const std::filesystem::path& dir, const Params& p,
                  const std::function<void(int, int)>& progress = {});

// the grades as CSV: student,exercise,right,wrong,missing,answers,score_pct,file,error,flags,
// then one column per question of the rows' exercises ("3:period_s": right, wrong, missing;
// blank for another exercise's row or a row that could not be graded, as are its counts)
std::string formatGradesCsv(const std::vector<GradeRow>& rows);

}  // namespace cpgwalk
