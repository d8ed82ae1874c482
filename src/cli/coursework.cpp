#include "cli/coursework.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "cpg/summary.hpp"
#include "cpgwalk/version.hpp"
#include "exercise/exercises.hpp"
#include "exercise/single_joint.hpp"
#include "exercise/students.hpp"
#include "files/output.hpp"
#include "plot/run_plots.hpp"
#include "plot/walk_animation.hpp"
#include "tools/compare.hpp"
#include "view/viewer.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// the scratch folder for outputs made by hand (ignored by git)
const fs::path kScratch = "run";

// --out, or run/<stem of the first log><suffix>
fs::path outputPath(const std::string& out, const std::string& run, const std::string& suffix) {
  return out.empty() ? kScratch / (fs::path(run).stem().string() + suffix) : fs::path(out);
}

void requireExtension(const fs::path& file, const std::vector<std::string>& allowed) {
  for (const auto& e : allowed)
    if (file.extension() == e) return;
  std::string list;
  for (const auto& e : allowed) list += (list.empty() ? "" : ", ") + e;
  throw ParamError(fmt::format("--out: '{}' must end in {}", file.string(), list));
}

// the --force flag's help: what plot, compare, animate and view do with an existing output
const char* const kForceHelp =
    "overwrite the output file if it exists (without --force an existing file is never "
    "replaced: the command stops with an error naming it, before any work)";

// throws unless `file` is new or --force was given
void refuseOverwrite(const fs::path& file, bool force) {
  if (!force && fs::exists(file))
    throw ParamError(fmt::format(
        "--out: '{}' exists; give another --out or --force to overwrite it", file.string()));
}

// renders f as `file` (PNG or PDF) after checking the folder
void renderTo(const fs::path& file, const Figure& f) {
  requireExtension(file, {".png", ".pdf"});
  ensureWritableDir(file.parent_path());
  renderFigureFile(file, f);
  fmt::print("wrote {}\n", file.string());
}

}  // namespace

void CourseworkCommands::add(CLI::App& app, ParamOptions& popts) {
  popts_ = &popts;
  auto out_option = [&](CLI::App* sub, const std::string& what) {
    sub->add_option("--out", out_, what);
  };
  // the run log(s) a subcommand reads, as positional arguments
  auto run_option = [&](CLI::App* sub, const std::string& name, const std::string& what,
                        int count) {
    sub->add_option(name, runs_, what)->required()->expected(count)->check(CLI::ExistingFile);
  };
  plot_ = app.add_subcommand("plot", "plot columns of a run's CSV against time or each other");
  addParamOptions(*plot_, popts);
  run_option(plot_, "run", "the run's CSV (cpgwalk walk or cpg --out)", 1);
  plot_->add_option("--columns", columns_, "columns to plot, e.g. q_l_hip_pitch,q_r_hip_pitch")
      ->required()
      ->delimiter(',');
  plot_->add_option("--x", x_column_, "the x axis: t (time series) or a column (x-y plot)")
      ->capture_default_str();
  plot_->add_option("--from", window_.from, "draw the rows from this time on [s] (--stats: all)");
  plot_->add_option("--to", window_.to, "draw the rows up to this time [s]");
  out_option(plot_, "figure file .png or .pdf (default: run/<run>-plot.png)");
  plot_->add_flag("--force", force_, kForceHelp);
  plot_->add_flag("--stats", stats_,
                  "print each column's period and amplitude over the second half of the run "
                  "(amplitude: half of max - min there)");

  compare_ = app.add_subcommand(
      "compare", "two walks: gait summaries side by side with differences, and an overlay plot");
  addParamOptions(*compare_, popts);
  run_option(compare_, "runs", "A.csv B.csv (cpgwalk walk --out)", 2);
  compare_
      ->add_option("--columns", columns_,
                   "columns to overlay (default: trunk_x, left hip "
                   "angle, left hip NO, left normal force)")
      ->delimiter(',');
  out_option(compare_, "overlay figure .png or .pdf (default: run/<A>-vs-<B>.png)");
  compare_->add_flag("--force", force_, kForceHelp);

  animate_ = app.add_subcommand("animate", "the walking animation (GIF) of any walk log");
  addParamOptions(*animate_, popts);
  run_option(animate_, "run", "the walk's CSV (cpgwalk walk --out)", 1);
  animate_->add_option("--t-max", t_max_, "last frame time [s]")
      ->check(kFinite & CLI::Range(0.05, 3600.0))
      ->capture_default_str();
  out_option(animate_, "GIF file (default: run/<run>.gif)");
  animate_->add_flag("--force", force_, kForceHelp);

  view_ = app.add_subcommand("view",
                             "an interactive view of a walk (3D, or 2D without WebGL) with its "
                             "outcome: one self-contained HTML file");
  addParamOptions(*view_, popts);
  run_option(view_, "run", "the walk's CSV (cpgwalk walk --out)", 1);
  out_option(view_, "HTML file (default: run/<run>.html); open it in a browser");
  view_->add_flag("--force", force_, kForceHelp);
  view_->add_option("--summary", summary_,
                    "the run's summary JSON (cpgwalk walk --summary) for the outcome banner "
                    "(default: <run>.json beside the log, if it is the same run's)");

  joint_ = app.add_subcommand(
      "joint", "the single joint of Fig. 2: the thigh under the hip's PD, sampled every Ts");
  addParamOptions(*joint_, popts);
  joint_
      ->add_option("--period", joint_period_,
                   "period of the sine reference to track [s] (default: the CPG's period)")
      ->check(kFinite & CLI::Range(0.01, 100.0));

  exercise_ = app.add_subcommand("exercise", "the exercises of paper/exercises.md: check answers");
  addParamOptions(*exercise_, popts);
  exercise_
      ->add_option("number", exercise_arg_,
                   "1 .. 9, all (with --solutions) or grade (with a folder of answer files)")
      ->required();
  exercise_->add_option("folder", grade_dir_,
                        "with grade: the folder of answer files, each naming its student and "
                        "exercise");
  exercise_->add_option("--student", student_,
                        "instructor mode: the student's own parameter set (drawn from the id; "
                        "with --template, --check, --reference and --params-out)");
  exercise_->add_option("--params-out", student_params_,
                        "with --student: write the student's parameter file (their --params)");
  exercise_->add_option("--out", grades_file_,
                        "with grade: the grades CSV to write (default: standard output)");
  exercise_->add_option("--check", check_file_, "a TOML file of `key = number` answers");
  exercise_->add_flag("--reveal", reveal_,
                      "with --check: print each answer's accepted range and how far off a wrong "
                      "one is (for the lecturer; without it a wrong answer says only too high or "
                      "too low, and a hint)");
  exercise_->add_option("--template", template_file_,
                        "write an answer file with every key of the exercise, to fill in");
  exercise_->add_option("--reference", reference_file_,
                        "write the package's own answers as an answer file");
  exercise_->add_option("--solutions", solutions_file_,
                        "write the worked solutions (markdown) of the exercise(s)");
}

bool CourseworkCommands::parsed() const {
  for (const CLI::App* s : {plot_, compare_, animate_, view_, exercise_, joint_})
    if (s && s->parsed()) return true;
  return false;
}

namespace {

// instructor mode's options of `cpgwalk exercise`
struct StudentOptions {
  std::string student, params_out;    // --student, --params-out
  std::string grade_dir, grades_out;  // grade's folder, --out
  bool student_given = false;         // --student was on the command line (even as "")
};

// whether a file holds answers: a `key = number` line (an answer file's form) before any
// [table] (a parameter file's keys are in tables)
bool hasAnswers(const fs::path& file) {
  std::ifstream in(file);
  static const std::regex kAnswer(
      R"(^\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*[-+]?(\d[\d_]*\.?\d*([eE][-+]?\d+)?|inf|nan)\s*(#.*)?$)");
  static const std::regex kTable(R"(^\s*\[)");
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, kTable)) return false;
    if (std::regex_search(line, m, kAnswer) && m[1] != "student" && m[1] != "exercise" &&
        m[1] != "sets")
      return true;
  }
  return false;
}

// An output of `cpgwalk exercise` never replaces a file of answers (a filled-in template) that
// this program did not write (a --reference of its own has its sidecar)
void refuseAnswerFile(const std::string& file, const std::string& option) {
  if (file.empty() || !fs::is_regular_file(file) || !hasAnswers(file) || isOwnOutput(file)) return;
  throw ParamError(fmt::format(
      "{} {}: the file exists and holds answers: give another name (or remove it)", option, file));
}

// "data/params/paper.toml --set a=1" or "the built-in parameters"
std::string describeParamSource(const ParamOptions& o) {
  std::string out = o.params_file.empty() ? "the built-in parameters (= data/params/paper.toml)"
                                          : "`" + o.params_file + "`";
  for (const auto& s : o.sets) out += " --set " + s;
  return out;
}

int runJoint(const Params& p, double period) {
  const double inertia = calcThighInertia(p.body), kp = p.torque.kp_h, kd = p.torque.kd_h;
  const double ts = p.sim.ts;
  if (period <= 0) period = calcCpgSummary(p.cpg, 20.0, p.sim.cpg_dt).osc[kLeftHip].period;
  const double radius = calcSampleHoldRadius(inertia, kp, kd, ts);
  fmt::print(
      "single joint (Fig. 2): thigh about the hip I = Iyy + m (l/2)^2 = {:.5g} kg m^2, kp = {} "
      "N m/rad, kd = {} N m s/rad, Ts = {} ms\n"
      "sample-and-hold map: spectral radius {:.4f}: {}\n"
      "largest stable Ts: {:.4f} ms (estimate 2 I / kd = {:.4f} ms)\n"
      "largest stable kd at Ts = {} ms: {:.3f} N m s/rad\n",
      inertia, kp, kd, 1e3 * ts, radius, radius < 1 ? "stable" : "UNSTABLE",
      1e3 * calcMaxStableTs(inertia, kp, kd), 2e3 * inertia / kd, 1e3 * ts,
      calcMaxStableKd(inertia, kp, ts));
  if (radius < 1) {
    const auto tr = calcSineTracking(inertia, kp, kd, ts, period);
    fmt::print("tracking a sine of period {:.4f} s: amplitude ratio {:.4f}, lag {:.2f} ms\n",
               period, tr.amplitude_ratio, 1e3 * tr.lag_s);
  }
  return 0;
}

// `cpgwalk exercise grade DIR [--out FILE]`
int runGrades(const Params& p, const Provenance& prov, const std::string& dir,
              const std::string& out) {
  // the answer files read are never the grades written
  RunFiles files;
  for (const auto& f : listAnswerFiles(dir)) files.addInput(f, "the answer file");
  files.addOutput(out, "--out");
  files.check();
  if (!out.empty()) ensureWritableDir(fs::path(out).parent_path());
  const auto grades = calcGrades(dir, p, [](int i, int n) {
    fmt::print(stderr, "exercise grade: file {} of {}\n", i + 1, n);
  });
  for (const auto& f : grades.skipped)
    fmt::print(stderr, "exercise grade: {}: a parameter file, not graded\n", f);
  int errors = 0;
  for (const auto& r : grades.rows)
    if (!r.error.empty()) {
      ++errors;
      fmt::print(stderr, "exercise grade: {}: not graded: {}\n", r.file, r.error);
    }
  const auto& rows = grades.rows;
  const std::string text = formatGradesCsv(rows);
  if (out.empty()) {
    fmt::print("{}", text);
  } else {
    writeWithSidecar(out, text, p, prov);
    fmt::print("wrote {}: {} answer files graded, {} not (their rows say why)\n", out,
               rows.size() - errors, errors);
  }
  return 0;
}

int runExercise(const Params& p_in, const Provenance& prov, const std::string& params_name,
                const std::string& which, const std::string& check, const std::string& templ,
                const std::string& reference, const std::string& solutions, bool reveal,
                const StudentOptions& so) {
  if (which == "grade") {
    if (so.grade_dir.empty())
      throw ParamError("exercise grade: the folder is missing (cpgwalk exercise grade DIR)");
    if (!check.empty() || !templ.empty() || !reference.empty() || !solutions.empty() ||
        !so.student.empty() || !so.params_out.empty() || reveal)
      throw ParamError(
          "exercise grade: only a folder and --out FILE (each file names its student)");
    return runGrades(p_in, prov, so.grade_dir, so.grades_out);
  }
  if (!so.grade_dir.empty())
    throw ParamError(fmt::format("exercise {}: a folder only with grade", which));
  if (!so.grades_out.empty()) throw ParamError("exercise: --out only with grade");
  if (so.student_given) validateStudentId(so.student);  // "" too
  // the answers read are never one of the files written (a --reference over them would grade
  // the package's answers as the student's), nor is a file of answers: checked before any is
  // read
  RunFiles files;
  files.addInput(check, "--check")
      .addOutput(templ, "--template", false)
      .addOutput(reference, "--reference")
      .addOutput(solutions, "--solutions")
      .addOutput(so.params_out, "--params-out", false);
  files.check();
  refuseAnswerFile(templ, "--template");
  refuseAnswerFile(reference, "--reference");
  refuseAnswerFile(solutions, "--solutions");
  refuseAnswerFile(so.params_out, "--params-out");
  // the student: --student, else the one the answer file names
  std::string student = so.student;
  AnswerIdentity checked;
  if (!check.empty() && fs::exists(check)) {
    checked = readAnswerIdentity(check);
    const std::string named = checked.student;
    if (!student.empty() && !named.empty() && named != student)
      throw ParamError(fmt::format("--check {}: the answers of student {}, not of --student {}",
                                   check, named, student));
    if (student.empty()) student = named;
  }
  if (!so.params_out.empty() && student.empty())
    throw ParamError("exercise: --params-out only with --student ID");
  if (!student.empty()) validateStudentId(student);
  std::vector<int> numbers;
  if (which == "all") {
    if (!student.empty()) throw ParamError("exercise all: --student only with one exercise");
    if (solutions.empty())
      throw ParamError("exercise all: only with --solutions FILE (check one exercise at a time)");
    for (int n = 1; n <= kNumExercises; ++n) numbers.push_back(n);
  } else {
    char* end = nullptr;
    const long n = std::strtol(which.c_str(), &end, 10);
    if (*end != '\0' || n < 1 || n > kNumExercises)
      throw ParamError(
          fmt::format("exercise: '{}' is not an exercise (1 .. {} or all)", which, kNumExercises));
    numbers.push_back(int(n));
    if (checked.exercise != 0 && checked.exercise != n)
      throw ParamError(
          fmt::format("--check {}: exercise = {}: an answer file of exercise {}, not {}", check,
                      checked.exercise, checked.exercise, n));
  }
  for (const auto& f : {templ, reference, solutions, so.params_out})
    if (!f.empty()) ensureWritableDir(fs::path(f).parent_path());
  if (reveal && check.empty())
    throw ParamError("exercise: --reveal only with --check ANSWERS (it shows the accepted ranges)");
  if (!check.empty() && !fs::exists(check))
    throw ParamError(fmt::format("--check: {}: no such answer file", check));
  std::vector<Exercise> done;
  int status = 0;
  // the answers' keys and numbers are checked before anything is computed
  const std::map<std::string, double> given =
      check.empty() ? std::map<std::string, double>{} : readAnswerFile(check, numbers.front());
  for (int n : numbers) {
    fmt::print(stderr, "exercise {}: computing the package's answers{}\n", n,
               student.empty() ? "" : " for student " + student);
    Params p = p_in;
    std::string note;
    std::vector<std::string> sets_drawn;
    if (student.empty()) {
      done.push_back(calcExercise(n, p));
    } else {
      auto s = calcStudentExercise(n, student, p_in);
      p = s.params;
      done.push_back(std::move(s.exercise));
      const std::string sets = formatStudentSets(s.sets);
      fmt::print(stderr, "exercise {}: student {}'s parameters: {}\n", n, student, sets);
      note = fmt::format(
          "# student {}'s parameters: {}\n"
          "# run every command of the exercise with --params FILE, the file that\n"
          "# `cpgwalk exercise {} --student {} --params-out FILE` writes\n",
          student, sets, n, student);
      if (!check.empty()) checkStudentSets(check, checked, s);
      sets_drawn = s.sets;
      if (!so.params_out.empty()) {
        Provenance file_prov = prov;  // the file is the parameters themselves: no sidecar
        file_prov.rerun.clear();
        writeTextFile(so.params_out, formatParams(p, file_prov.header(so.params_out)));
        fmt::print("wrote {}: student {}'s parameters for exercise {} (use it as --params)\n",
                   so.params_out, student, n);
      }
    }
    const Exercise& e = done.back();
    if (!templ.empty()) {
      writeTextFile(templ, formatAnswerFile(e, false, student, note, sets_drawn));
      fmt::print("wrote {}: fill in the answers and run cpgwalk exercise {} --check {}\n", templ, n,
                 templ);
    }
    if (!reference.empty())
      writeWithSidecar(reference, formatAnswerFile(e, true, student, note, sets_drawn), p, prov);
    if (!check.empty()) {
      int right = 0, wrong = 0, missing = 0;
      for (const auto& c : checkAnswers(e, given, reveal)) {
        fmt::print("{}\n", c.message);
        right += c.status == AnswerStatus::kRight;
        wrong += c.status == AnswerStatus::kWrong;
        missing += c.status == AnswerStatus::kMissing;
      }
      fmt::print("exercise {}: {} right, {} wrong, {} missing{}\n", n, right, wrong, missing,
                 student.empty() ? " (the parameter file's answers: the file names no student)"
                                 : " (student " + student + "'s set)");
      status = right == int(e.answers.size()) ? 0 : 1;
    }
    if (check.empty() && templ.empty() && reference.empty() && solutions.empty() &&
        so.params_out.empty())
      fmt::print("{}", formatAnswerFile(e, false, student, note, sets_drawn));
  }
  if (!solutions.empty()) {
    writeWithSidecar(solutions, formatSolutions(done, params_name) + formatStudentVariations(),
                     p_in, prov);
    fmt::print("wrote {}\n", solutions);
  }
  return status;
}

}  // namespace

int CourseworkCommands::run(const Params& p, const Provenance& prov) const {
  if (joint_->parsed()) return runJoint(p, joint_period_);
  if (exercise_->parsed())
    return runExercise(
        p, prov, describeParamSource(*popts_), exercise_arg_, check_file_, template_file_,
        reference_file_, solutions_file_, reveal_,
        {student_, student_params_, grade_dir_, grades_file_, exercise_->count("--student") > 0});
  // the logs read and the figure, GIF or page written are different files
  const std::string out_suffix = plot_->parsed()      ? "-plot.png"
                                 : animate_->parsed() ? ".gif"
                                 : view_->parsed()    ? ".html"
                                 : runs_.size() > 1
                                     ? "-vs-" + fs::path(runs_[1]).stem().string() + ".png"
                                     : "";
  if (!runs_.empty()) {
    RunFiles files;
    for (size_t i = 0; i < runs_.size(); ++i)
      files.addInput(runs_[i], runs_.size() > 1 ? fmt::format("run {}", i + 1) : "run");
    if (view_->parsed()) files.addInput(summary_, "--summary");
    files.addOutput(outputPath(out_, runs_[0], out_suffix), "--out", false);
    files.check();
  }
  if (plot_->parsed()) {
    const fs::path file = outputPath(out_, runs_[0], "-plot.png");
    refuseOverwrite(file, force_);
    const RunLog log = RunLog::read(runs_[0]);
    const RunSidecar side = readRunSidecar(log);
    checkTimeWindow(window_, log);
    const Figure f =
        makeColumnsFigure(log, side, columns_, x_column_, file.stem().string(), window_);
    if (stats_) {
      const double t_from = 0.5 * (log.time().front() + log.time().back());
      fmt::print(
          "over the second half of the run (t >= {:.3g} s): period = mean time between upward "
          "crossings of the mid-range, amplitude = half of (max - min), mean = the mean\n",
          t_from);
      for (const auto& c : columns_) {
        const auto st = calcColumnOscillation(log.table(), c);
        const std::string unit = findLogUnit(side, c), u = unit.empty() ? "" : " " + unit;
        fmt::print("{}: oscillating = {}, period = {}, amplitude = {:.5g}{}, mean = {:.5g}{}\n", c,
                   st.oscillating ? "yes" : "no",
                   st.oscillating ? fmt::format("{:.4f} s", st.period) : std::string("none"),
                   st.amplitude, u, st.mean, u);
      }
    }
    renderTo(file, f);
  } else if (compare_->parsed()) {
    const auto cols = columns_.empty() ? defaultCompareColumns() : columns_;
    const fs::path file =
        outputPath(out_, runs_[0], "-vs-" + fs::path(runs_[1]).stem().string() + ".png");
    refuseOverwrite(file, force_);
    const RunLog a = RunLog::read(runs_[0]), b = RunLog::read(runs_[1]);
    const RunSidecar sa = readRunSidecar(a), sb = readRunSidecar(b);
    const Figure f = makeOverlayFigure(a, sa, b, sb, cols, file.stem().string());
    if (a.isWalk() && b.isWalk())
      fmt::print("{}", formatGaitComparison(a, calcGaitFromLog(a, loadRunParams(a, p)), sa, b,
                                            calcGaitFromLog(b, loadRunParams(b, p)), sb));
    else
      fmt::print("compare: not two walk logs: no gait summaries, only the overlay\n");
    renderTo(file, f);
  } else if (animate_->parsed()) {
    const RunLog log = RunLog::read(runs_[0]);
    if (!log.isWalk())
      throw ParamError(fmt::format("{}: not a walk log (cpgwalk walk --out)", runs_[0]));
    const fs::path file = outputPath(out_, runs_[0], ".gif");
    requireExtension(file, {".gif"});
    refuseOverwrite(file, force_);
    const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    ensureWritableDir(dir);
    AnimationOptions ao;
    ao.t_max = t_max_;
    const auto times = renderWalkAnimation(log.table(), dir, dir, file.stem().string(), ao);
    fmt::print("wrote {} ({} frames, t = 0 .. {:.2f} s)\n", file.string(), times.size(),
               times.back());
  } else if (view_->parsed()) {
    const RunLog log = RunLog::read(runs_[0]);
    const fs::path file = outputPath(out_, runs_[0], ".html");
    requireExtension(file, {".html"});
    refuseOverwrite(file, force_);
    ensureWritableDir(file.parent_path());
    ViewerOptions vo;
    const Params rp = loadRunParams(log, p);
    vo.contact_force = rp.ankle.contact_force;
    vo.run_name = runs_[0];
    vo.outcome = readViewOutcome(log, rp, summary_);
    vo.title = fmt::format("{} ({} s), viewed with cpgwalk {}; parameters: {}", runs_[0],
                           log.time().back(), kVersion,
                           fs::exists(sidecarPath(runs_[0])) ? sidecarPath(runs_[0]).string()
                                                             : std::string("as given"));
    writeTextFile(file, makeViewerHtml(log, vo));
    fmt::print("wrote {}: open it in a browser (file://{})\n", file.string(),
               fs::absolute(file).string());
  }
  return 0;
}

}  // namespace cpgwalk
