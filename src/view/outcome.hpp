#pragma once
// What the view of a walk says of its outcome (`cpgwalk view`'s banner and page title).
//
// The outcome of a walk (completed, fell or diverged, when, whether it walks by the criteria)
// is recorded in its summary JSON only (`cpgwalk walk --out X.csv --summary X.json`,
// WalkResult::summaryJson): the CSV log and its sidecar X.csv.params.toml hold the motion and
// the parameters, not the outcome. readViewOutcome reads the summary given, or else X.json
// beside X.csv, and takes it only if it is the summary of the same run: the two sidecars hold
// the same version and parameters (the simulation is deterministic) and the summary's t_end is
// the log's last time. Without such a summary the outcome is "unknown", and the speed and
// distance are measured on the log (as `cpgwalk compare` does).

#include <filesystem>
#include <string>

#include "params/params.hpp"
#include "tools/run_log.hpp"

namespace cpgwalk {

struct ViewOutcome {
  std::string kind;      // "walks", "completed" (but does not walk), "fell", "diverged", "unknown"
  std::string headline;  // "walks (20.0 s)", "fell at t = 2.310 s", ..., "outcome unknown"
  std::string detail;    // speed, distance, the reason, the file read or how to get one
};

// `summary` empty: the summary beside the log (X.json for X.csv) if it is the same run's. A
// summary given that cannot be read or is another run's throws InputError naming it.
ViewOutcome readViewOutcome(const RunLog& log, const Params& run_params,
                            const std::filesystem::path& summary);

}  // namespace cpgwalk
