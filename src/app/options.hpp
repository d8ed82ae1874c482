#pragma once
// Command-line pieces shared by `cpgwalk` and the experiment programs (CLI11).
//
// Every command takes --params FILE (default: the built-in paper values, which equal
// data/params/paper.toml) and any number of --set section.key=value overrides, applied in
// order. runGuarded() turns every kind of bad input into one line on stderr and exit status 2,
// and any other failure into exit status 1.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "files/output.hpp"
#include "params/params.hpp"

namespace cpgwalk {

struct ParamOptions {
  std::string params_file;        // empty: built-in defaults
  std::vector<std::string> sets;  // section.key=value
};

void addParamOptions(CLI::App& app, ParamOptions& opts);

// loads the file (if any), applies the overrides and validates; throws ParamError
Params resolveParams(const ParamOptions& opts);

// sets sim.duration and sim.log_every from --duration / --log-every (a value <= 0: not given)
// and validates; throws ParamError naming the option
void setRunLength(Params& p, double duration, double log_every);

// CLI11 validator: a finite number (CLI11's ranges let NaN through)
extern const CLI::Validator kFinite;

// a number flag within [lo, hi] (finite), its default shown in --help
template <class T>
CLI::Option* addRangeOption(CLI::App& app, const std::string& name, T& value,
                            const std::string& help, T lo, T hi) {
  return app.add_option(name, value, help)
      ->check(kFinite & CLI::Range(lo, hi))
      ->capture_default_str();
}

// The provenance of a parsed command: the command line as typed and, for the sidecars' rerun
// line, the program, its subcommand and every option with its value (given or default), without
// --params and --set (the sidecar holds the resolved parameters instead)
Provenance makeProvenance(const CLI::App& app, int argc, char** argv);

// Exit statuses of every program (README "Exit status"):
constexpr int kExitOk = 0;        // done (a walk that falls is a result: 0 too)
constexpr int kExitFailure = 1;   // the run could not be done: resources, a tool, an error
constexpr int kExitBadInput = 2;  // bad input or a refused output: nothing was written
constexpr int kExitDiverged = 3;  // a CPG run left the finite range: written up to then

// Runs fn, printing "<program>: <message>" for errors; returns the exit status.
int runGuarded(const std::string& program, const std::function<int()>& fn);

// for a program with subcommands: "" when `word` is one of them or an option, else
// "unknown subcommand 'wlak'; did you mean 'walk'? (subcommands: ...)"
std::string unknownSubcommandMessage(const CLI::App& app, const std::string& word);

// Parses argv with CLI11 and then runs body() guarded; the usual main() of a program.
int parseAndRun(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace cpgwalk
