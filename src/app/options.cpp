#include "app/options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <sstream>
#include <vector>

#include "plot/figure.hpp"
#include "util/input.hpp"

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

namespace {

// the words of one (sub)command's options: given values, else captured defaults
void appendOptionWords(const CLI::App& app, std::vector<std::string>& words) {
  std::vector<std::string> positionals;
  for (const CLI::Option* o : app.get_options()) {
    const std::string name = o->get_name();
    if (name == "--help" || name == "--version" || name == "--params" || name == "--set") continue;
    const bool flag = o->get_items_expected_max() == 0;  // a flag: given or not
    if (o->get_positional() && !o->nonpositional()) {
      for (const auto& r : o->results()) positionals.push_back(r);
    } else if (flag) {
      if (o->count() > 0) words.push_back(name);
    } else if (o->count() > 0) {
      for (const auto& r : o->results()) words.insert(words.end(), {name, r});
    } else if (const std::string def = o->get_default_str(); def.empty()) {
    } else if (o->get_items_expected_max() > 1 && def.front() == '[' && def.back() == ']') {
      // a list's default ("[0.0001,1e-05]", "[]") as the list is given: once per value
      std::istringstream items(def.substr(1, def.size() - 2));
      for (std::string v; std::getline(items, v, ',');) words.insert(words.end(), {name, v});
    } else {
      words.insert(words.end(), {name, def});
    }
  }
  words.insert(words.end(), positionals.begin(), positionals.end());
}

}  // namespace

Provenance makeProvenance(const CLI::App& app, int argc, char** argv) {
  Provenance prov;
  prov.command = joinCommand(argc, argv);
  prov.rerun = {argc > 0 ? std::filesystem::path(argv[0]).filename().string() : app.get_name()};
  std::vector<std::string> options;
  appendOptionWords(app, options);
  const CLI::App* level = &app;
  for (;;) {
    const auto subs = level->get_subcommands();
    if (subs.empty()) break;
    level = subs.front();
    prov.rerun.push_back(level->get_name());
    appendOptionWords(*level, options);
  }
  prov.rerun_command_words = prov.rerun.size();
  prov.rerun.insert(prov.rerun.end(), options.begin(), options.end());
  return prov;
}

int runGuarded(const std::string& program, const std::function<int()>& fn) {
  try {
    const int status = fn();
    checkStandardOutput();  // what was printed reached its file, or the run failed
    return status;
  } catch (const ParamError& e) {
    fmt::print(stderr, "{}: {}\n", program, formatOneLine(e.what()));
    return kExitBadInput;
  } catch (const WriteError& e) {
    fmt::print(stderr, "{}: {}\n", program, formatOneLine(e.what()));
    return kExitFailure;
  } catch (const OutputError& e) {
    fmt::print(stderr, "{}: {}\n", program, formatOneLine(e.what()));
    return kExitBadInput;
  } catch (const InputError& e) {
    fmt::print(stderr, "{}: {}\n", program, formatOneLine(e.what()));
    return kExitBadInput;
  } catch (const PlotError& e) {
    fmt::print(stderr, "{}: {}\n", program, formatOneLine(e.what()));
    return kExitFailure;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr,
               "{}: out of memory (the run needs more memory than the machine gives; try a "
               "shorter --duration, a larger --log-every or fewer --jobs)\n",
               program);
    return kExitFailure;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: error: {}\n", program, formatOneLine(e.what()));
    return kExitFailure;
  } catch (...) {
    fmt::print(stderr, "{}: error: an unknown exception\n", program);
    return kExitFailure;
  }
}

namespace {

// edit distance between two words (insertions, deletions, substitutions, transpositions)
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

std::string unknownSubcommandMessage(const CLI::App& app, const std::string& word) {
  const auto subs = app.get_subcommands([](const CLI::App*) { return true; });
  if (subs.empty() || word.empty() || word[0] == '-') return "";
  std::string names, best;
  size_t best_d = word.size();
  for (const CLI::App* s : subs) {
    if (s->get_name() == word) return "";
    names += (names.empty() ? "" : ", ") + s->get_name();
    const size_t d = editDistance(word, s->get_name());
    if (d < best_d) best_d = d, best = s->get_name();
  }
  const std::string hint = best.empty() || best_d > 2 ? "" : "; did you mean '" + best + "'?";
  return fmt::format("unknown subcommand '{}'{} (subcommands: {})", word, hint, names);
}

namespace {

// throws ParamError for the first option given an empty value (`--out ""` would write nothing)
void refuseEmptyValues(const CLI::App& app) {
  for (const CLI::App* level = &app; level;) {
    for (const CLI::Option* o : level->get_options())
      if (o->get_items_expected_max() > 0)
        for (const auto& r : o->results())
          if (r.empty())
            throw ParamError(fmt::format("{}: an empty value; give one", o->get_name()));
    const auto subs = level->get_subcommands();
    level = subs.empty() ? nullptr : subs.front();
  }
}

}  // namespace

int parseAndRun(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  // a file-size limit fails the write (EFBIG: its message names it) instead of killing the
  // program with its temporaries left behind
  std::signal(SIGXFSZ, SIG_IGN);
  startRunOutputs();  // no output of the run replaces another's
  if (argc > 1)
    if (const std::string m = unknownSubcommandMessage(app, argv[1]); !m.empty()) {
      fmt::print(stderr, "{}: {}\n", app.get_name(), m);
      return kExitBadInput;
    }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the one-line error
    return code == 0 ? kExitOk : kExitBadInput;
  }
  return runGuarded(app.get_name(), [&] {
    refuseEmptyValues(app);
    return body();
  });
}

}  // namespace cpgwalk
