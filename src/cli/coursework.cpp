#include "cli/coursework.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "cpgwalk/version.hpp"
#include "io/output.hpp"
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

// renders f as `file` (PNG or PDF) after checking the folder
void renderTo(const fs::path& file, const Figure& f) {
  requireExtension(file, {".png", ".pdf"});
  ensureWritableDir(file.parent_path());
  renderFigureFile(file, f);
  fmt::print("wrote {}\n", file.string());
}

}  // namespace

void CourseworkCommands::add(CLI::App& app, ParamOptions& popts) {
  auto out_option = [&](CLI::App* sub, const std::string& what) {
    sub->add_option("--out", out_, what);
  };
  plot_ = app.add_subcommand("plot", "plot columns of a run's CSV against time or each other");
  addParamOptions(*plot_, popts);
  plot_->add_option("run", runs_, "the run's CSV (cpgwalk walk or cpg --out)")
      ->required()
      ->expected(1)
      ->check(CLI::ExistingFile);
  plot_->add_option("--columns", columns_, "columns to plot, e.g. q_l_hip_pitch,q_r_hip_pitch")
      ->required()
      ->delimiter(',');
  plot_->add_option("--x", x_column_, "the x axis: t (time series) or a column (x-y plot)")
      ->capture_default_str();
  out_option(plot_, "figure file .png or .pdf (default: run/<run>-plot.png)");

  compare_ = app.add_subcommand(
      "compare", "two walks: gait summaries side by side with differences, and an overlay plot");
  addParamOptions(*compare_, popts);
  compare_->add_option("runs", runs_, "A.csv B.csv (cpgwalk walk --out)")
      ->required()
      ->expected(2)
      ->check(CLI::ExistingFile);
  compare_
      ->add_option("--columns", columns_,
                   "columns to overlay (default: trunk_x, left hip "
                   "angle, left hip NO, left normal force)")
      ->delimiter(',');
  out_option(compare_, "overlay figure .png or .pdf (default: run/<A>-vs-<B>.png)");

  animate_ = app.add_subcommand("animate", "the walking animation (GIF) of any walk log");
  addParamOptions(*animate_, popts);
  animate_->add_option("run", runs_, "the walk's CSV (cpgwalk walk --out)")
      ->required()
      ->expected(1)
      ->check(CLI::ExistingFile);
  animate_->add_option("--t-max", t_max_, "last frame time [s]")
      ->check(kFinite & CLI::Range(0.05, 3600.0))
      ->capture_default_str();
  out_option(animate_, "GIF file (default: run/<run>.gif)");

  view_ =
      app.add_subcommand("view", "an interactive 3D view of a walk: one self-contained HTML file");
  addParamOptions(*view_, popts);
  view_->add_option("run", runs_, "the walk's CSV (cpgwalk walk --out)")
      ->required()
      ->expected(1)
      ->check(CLI::ExistingFile);
  out_option(view_, "HTML file (default: run/<run>.html); open it in a browser");
}

bool CourseworkCommands::parsed() const {
  for (const CLI::App* s : {plot_, compare_, animate_, view_, exercise_})
    if (s && s->parsed()) return true;
  return false;
}

int CourseworkCommands::run(const Params& p, const Provenance&) const {
  if (plot_->parsed()) {
    const RunLog log = RunLog::read(runs_[0]);
    const fs::path file = outputPath(out_, runs_[0], "-plot.png");
    renderTo(file, makeColumnsFigure(log, columns_, x_column_, file.stem().string()));
  } else if (compare_->parsed()) {
    const RunLog a = RunLog::read(runs_[0]), b = RunLog::read(runs_[1]);
    const auto cols = columns_.empty() ? defaultCompareColumns() : columns_;
    const fs::path file =
        outputPath(out_, runs_[0], "-vs-" + fs::path(runs_[1]).stem().string() + ".png");
    const Figure f = makeOverlayFigure(a, b, cols, file.stem().string());
    if (a.isWalk() && b.isWalk())
      fmt::print("{}", formatGaitComparison(a, calcGaitFromLog(a, loadRunParams(a, p)), b,
                                            calcGaitFromLog(b, loadRunParams(b, p))));
    else
      fmt::print("compare: not two walk logs: no gait summaries, only the overlay\n");
    renderTo(file, f);
  } else if (animate_->parsed()) {
    const RunLog log = RunLog::read(runs_[0]);
    if (!log.isWalk())
      throw ParamError(fmt::format("{}: not a walk log (cpgwalk walk --out)", runs_[0]));
    const fs::path file = outputPath(out_, runs_[0], ".gif");
    requireExtension(file, {".gif"});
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
    ensureWritableDir(file.parent_path());
    ViewerOptions vo;
    const Params rp = loadRunParams(log, p);
    vo.contact_force = rp.ankle.contact_force;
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
