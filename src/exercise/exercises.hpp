#pragma once
// The graded ladder of paper/exercises.md: for each exercise the answers a student gives
// (keys of an answer file), their reference values and the ranges accepted, computed by the
// package itself from the parameters in force (the walker's exercises walk the robot at check
// time, so a change of the parameter file changes the references with it).
//
//   calcExercise       the reference answers and the worked solution of exercise n (1..9)
//   readAnswerFile     a student's answers: a TOML file of `key = number`
//   readAnswerIdentity the file's `student` and `exercise`, if it names them
//   checkAnswers       right (inside the range), wrong (with a hint when it is a known
//                      mistake), missing, per key; the ranges only when revealed
//   formatSolutions    paper/solutions.md, from the same computations

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "params/params.hpp"

namespace cpgwalk {

inline constexpr int kNumExercises = 9;
// exercises 5 .. 9 walk the robot, each walk kExerciseWalkSeconds long (as the text's
// `cpgwalk walk --duration 20`)
inline constexpr int kFirstWalkingExercise = 5;
inline constexpr double kExerciseWalkSeconds = 20.0;  // [s]

// a plausible wrong answer and what it tells the student
struct KnownWrong {
  double value = 0;
  std::string hint;  // one line, e.g. "that is Matsuoka's prediction, not the simulated period"
};

struct ExerciseAnswer {
  std::string key;               // in the answer file, e.g. "period_s"
  std::string what;              // what is asked, one line
  double reference = 0;          // the package's value
  double tolerance = 0;          // accepted: |given - reference| <= tolerance, both rounded
  std::string tolerance_reason;  // why that much: what the documented measurement resolves
  int decimals = 3;              // the answer's printed precision; given, reference - tolerance
                                 // and reference + tolerance are compared rounded to it
  bool cyclic = false;           // a phase in cycles: compared modulo 1 (-0.1 is 0.9)
  std::vector<KnownWrong> known_wrong;  // refused with their hint (none is within the range)
};

struct Exercise {
  int number = 0;
  std::string title;
  std::vector<ExerciseAnswer> answers;
  std::string solution;  // worked solution (markdown), with the computed numbers
};

// Computes exercise n's references (simulations included); throws ParamError for n outside
// 1..kNumExercises.
Exercise calcExercise(int n, const Params& p);

// the answer keys of exercise n (1..kNumExercises), in the order of calcExercise(n).answers (a
// test holds the two equal): read without computing anything, so that a file is checked first
const std::vector<std::string>& getAnswerKeys(int n);

// `key = number` pairs of a TOML file for exercise n; throws ParamError naming the file, key and
// value for anything that is not a finite number or a key the exercise does not ask for. The
// identity keys `student` and `exercise` (readAnswerIdentity) are not answers; an `exercise`
// other than n is an error. Cheap: call it before calcExercise.
std::map<std::string, double> readAnswerFile(const std::filesystem::path& path, int n);

// what an answer file says of itself: `student = "id"` and `exercise = N`, written by
// `cpgwalk exercise N --student ID --template FILE`; empty and 0 when absent. Throws ParamError
// naming the file for a TOML error or a value of the wrong kind.
struct AnswerIdentity {
  std::string student;
  int exercise = 0;
  std::vector<std::string> sets;  // the student's parameter set, "section.key=value" (if written)
};
AnswerIdentity readAnswerIdentity(const std::filesystem::path& path);

enum class AnswerStatus { kRight, kWrong, kMissing };

struct AnswerCheck {
  const ExerciseAnswer* answer = nullptr;
  AnswerStatus status = AnswerStatus::kMissing;
  double given = 0;
  std::string hint;     // the known mistake's hint, if the wrong answer is one
  std::string message;  // one line: the verdict, too high or too low, the hint; with `reveal`
                        // also how far off and the accepted range
};

// whether `given` is accepted for `a`: rounded to a.decimals (and, if cyclic, taken modulo 1
// to the value nearest the reference) it lies in the rounded [reference -+ tolerance]
bool isAccepted(const ExerciseAnswer& a, double given);

// "lo .. hi", the accepted range at the answer's precision
std::string formatAcceptedRange(const ExerciseAnswer& a);

// `reveal`: print the accepted ranges and how far off (for the lecturer; without it a wrong
// line says only too high or too low, and the hint)
std::vector<AnswerCheck> checkAnswers(const Exercise& e, const std::map<std::string, double>& given,
                                      bool reveal = false);

// an answer file with every key, commented, and the reference values if `with_reference`;
// with a `student`, the identity keys (their parameter set `sets` too) and the comment lines
// of `note` on top
std::string formatAnswerFile(const Exercise& e, bool with_reference,
                             const std::string& student = "", const std::string& note = "",
                             const std::vector<std::string>& sets = {});

// paper/solutions.md: every exercise's references, ranges and worked solution
std::string formatSolutions(const std::vector<Exercise>& exercises, const std::string& params_name);

}  // namespace cpgwalk
