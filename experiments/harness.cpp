#include "harness.hpp"

#include <fmt/format.h>

#include <chrono>

#include "gait/measures.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

void Experiment::say(const std::string& message) const {
  fmt::print("[{}] {}\n", name, message);
  std::fflush(stdout);
}

void Experiment::writeTable(const std::string& file, const CsvTable& table) const {
  cpgwalk::writeTable(table, dataPath(file), params, provenance, findColumnUnit);
  say(fmt::format("wrote {} ({} rows)", dataPath(file).string(), table.rows()));
}

void Experiment::writeTable(const std::string& file, const CsvTable& table, const Params& p) const {
  // the file's parameters are not the run's: its sidecar names the command, not a rerun
  Provenance own = provenance;
  own.rerun.clear();
  cpgwalk::writeTable(table, dataPath(file), p, own, findColumnUnit);
  say(fmt::format("wrote {} ({} rows)", dataPath(file).string(), table.rows()));
}

void Experiment::writeText(const std::string& file, const std::string& text,
                           const ColumnUnits& units) const {
  writeWithSidecar(dataPath(file), text, params, provenance, units);
}

void Experiment::render(const Figure& f) const {
  renderFigure(fig_dir, f);
  say(fmt::format("figure {}", (fig_dir / (f.stem + ".png")).string()));
}

int runExperiment(int argc, char** argv, const std::string& name, const std::string& about,
                  const std::function<void(CLI::App&)>& add_options,
                  const std::function<void(Experiment&)>& body, const ExperimentList& list) {
  CLI::App app{about, name};
  ParamOptions popts;
  std::string data_dir = "data", fig_dir = "figures";
  bool quick = false, print_list = false;
  addParamOptions(app, popts);
  app.add_option("--data-dir", data_dir, "folder for data files")->capture_default_str();
  app.add_option("--fig-dir", fig_dir, "folder for figures")->capture_default_str();
  app.add_flag("--quick", quick, "a shortened run (for the test suite)");
  if (list.lines) app.add_flag("--list", print_list, list.help);
  if (add_options) add_options(app);
  return parseAndRun(app, argc, argv, [&]() -> int {
    if (print_list) {
      for (const auto& line : list.lines()) fmt::print("{}\n", line);
      return kExitOk;
    }
    Experiment e;
    e.name = name;
    e.params = resolveParams(popts);
    e.data_dir = data_dir;
    e.fig_dir = fig_dir;
    e.quick = quick;
    e.provenance = makeProvenance(app, argc, argv);
    declareRunInput(popts.params_file, "--params");
    ensureWritableDir(e.data_dir);
    ensureWritableDir(e.fig_dir);
    const auto start = std::chrono::steady_clock::now();
    body(e);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    e.say(fmt::format("done in {:.1f} s", wall));
    return 0;
  });
}

}  // namespace cpgwalk
