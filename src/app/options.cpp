#include "app/options.hpp"

#include <fmt/format.h>

#include <cmath>

#include "plot/figure.hpp"

namespace cpgwalk {

void addParamOptions(CLI::App& app, ParamOptions& opts) {
  app.add_option("--params", opts.params_file,
                 "parameter file (TOML); default: the built-in values of data/params/paper.toml");
  app.add_option("--set", opts.sets, "override one parameter, e.g. --set cpg.u0=4 (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

Params resolveParams(const ParamOptions& opts) {
  Params p = opts.params_file.empty() ? defaultParams() : loadParams(opts.params_file);
  applyOverrides(p, opts.sets);
  return p;
}

void setRunLength(Params& p, double duration, double log_every) {
  if (duration > 0) p.sim.duration = duration;
  if (log_every > 0) p.sim.log_every = log_every;
  try {
    p.validate();
  } catch (const ParamError& e) {
    throw ParamError(fmt::format("--duration/--log-every: {}", e.what()));
  }
}

const CLI::Validator kFinite(
    [](std::string& s) -> std::string {
      char* end = nullptr;
      const double x = std::strtod(s.c_str(), &end);
      if (end == s.c_str() || *end != '\0') return "'" + s + "' is not a number";
      if (!std::isfinite(x)) return "'" + s + "' is not a finite number";
      return "";
    },
    "FINITE");

int runGuarded(const std::string& program, const std::function<int()>& fn) {
  try {
    return fn();
  } catch (const ParamError& e) {
    fmt::print(stderr, "{}: {}\n", program, e.what());
    return 2;
  } catch (const OutputError& e) {
    fmt::print(stderr, "{}: {}\n", program, e.what());
    return 2;
  } catch (const PlotError& e) {
    fmt::print(stderr, "{}: {}\n", program, e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: error: {}\n", program, e.what());
    return 1;
  }
}

int parseAndRun(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the one-line error
    return code == 0 ? 0 : 2;
  }
  return runGuarded(app.get_name(), body);
}

}  // namespace cpgwalk
