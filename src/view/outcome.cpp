#include "view/outcome.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "files/output.hpp"
#include "gait/measures.hpp"
#include "params/params.hpp"
#include "sim/walker.hpp"
#include "tools/compare.hpp"
#include "util/input.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// What a deterministic run depends on, from its sidecar: the version line and the parameters
// (as loaded: the lines naming the command, the output and the outcome, and the CSV's units
// table, differ between a log's sidecar and its summary's)
std::string readRunKey(const fs::path& side) {
  std::istringstream in(readInputText(side, "sidecar"));
  std::string version;
  std::getline(in, version);
  return version + "\n" + formatParams(loadParams(side.string()), "");
}

// why the summary is not the log's run, or "" when it is; "no sidecar" if the sidecars cannot
// be compared
std::string checkSameRun(const RunLog& log, const fs::path& summary, double t_end,
                         double log_every) {
  if (!(std::abs(t_end - log.time().back()) <= log_every + 1e-9))
    return fmt::format("its t_end = {:.3f} s, the log ends at {:.3f} s", t_end, log.time().back());
  const fs::path a = sidecarPath(log.path()), b = sidecarPath(summary);
  if (!fs::exists(a) || !fs::exists(b))
    return fmt::format("no sidecar: {} is missing", fs::exists(a) ? b.string() : a.string());
  if (readRunKey(a) != readRunKey(b))
    return fmt::format("{} and {} differ in version or parameters", a.string(), b.string());
  return "";
}

double readNumber(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

std::string formatValue(double x, const char* unit) {
  return std::isfinite(x) ? fmt::format("{:.3f} {}", x, unit) : std::string("none");
}

// "speed 0.154 m/s, distance 4.549 m": the two measures named by gait/measures.hpp
std::string formatTravel(double speed, double distance) {
  const WalkMeasure &s = getWalkMeasure("speed_mps"), &d = getWalkMeasure("distance_m");
  return fmt::format("speed {} ({}), distance {} ({})", formatValue(speed, s.unit), s.description,
                     formatValue(distance, d.unit), d.description);
}

struct Summary {
  nlohmann::json j;
  std::string outcome;
  double t_end = NAN;
};

Summary readSummary(const fs::path& path) {
  Summary s;
  try {
    s.j = nlohmann::json::parse(readInputText(path, "summary JSON"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a summary JSON ({})", path.string(), e.what()));
  }
  const auto it = s.j.is_object() ? s.j.find("outcome") : s.j.end();
  if (it == s.j.end() || !it->is_string())
    throw InputError(fmt::format("{}: not a walk summary (cpgwalk walk --summary): no \"outcome\"",
                                 path.string()));
  s.outcome = it->get<std::string>();
  const std::vector<std::string> known = {outcomeName(Outcome::kCompleted),
                                          outcomeName(Outcome::kFell),
                                          outcomeName(Outcome::kDiverged)};
  if (std::find(known.begin(), known.end(), s.outcome) == known.end())
    throw InputError(fmt::format("{}: outcome \"{}\" is not one of {}, {}, {}", path.string(),
                                 s.outcome, known[0], known[1], known[2]));
  s.t_end = readNumber(s.j, "t_end");
  return s;
}

ViewOutcome describeSummary(const Summary& s, const fs::path& path) {
  const nlohmann::json& j = s.j;
  ViewOutcome o;
  const std::string travel = formatTravel(readNumber(j, getWalkMeasure("speed_mps").name),
                                          readNumber(j, getWalkMeasure("distance_m").name));
  const auto reason = j.value("reason", std::string());
  if (s.outcome == outcomeName(Outcome::kCompleted)) {
    const bool walks = j.value("walks", false);
    std::string failed;
    if (!walks && j.contains("criteria") && j["criteria"].is_array())
      for (const auto& c : j["criteria"])
        if (c.is_object() && !c.value("pass", true))
          failed += (failed.empty() ? "" : ", ") + c.value("name", std::string("?"));
    o.kind = walks ? "walks" : "completed";
    o.headline =
        walks ? fmt::format("walks ({:.1f} s)", s.t_end)
              : fmt::format("completed {:.1f} s, but does not walk by the criteria", s.t_end);
    o.detail = travel + (failed.empty() ? "" : "; criteria failed: " + failed);
  } else {
    o.kind = s.outcome;
    o.headline = fmt::format("{} at t = {:.3f} s", s.outcome, s.t_end);
    o.detail = (reason.empty() ? "" : reason + "; ") + travel;
  }
  o.detail += "; from " + path.string();
  return o;
}

}  // namespace

ViewOutcome readViewOutcome(const RunLog& log, const Params& run_params, const fs::path& given) {
  const double log_every = run_params.sim.log_every;
  std::string missing;
  if (!given.empty()) {
    const Summary s = readSummary(given);
    const std::string other = checkSameRun(log, given, s.t_end, log_every);
    if (!other.empty() && other.rfind("no sidecar", 0) != 0)
      throw InputError(fmt::format("--summary {}: not the summary of {} ({})", given.string(),
                                   log.path().string(), other));
    ViewOutcome o = describeSummary(s, given);
    if (!other.empty()) o.detail += " (not checked against the log: " + other + ")";
    return o;
  }
  fs::path beside = log.path();
  beside.replace_extension(".json");
  if (!fs::exists(beside)) {
    missing = beside.string() + " does not exist";
  } else {
    try {  // a file of that name that is no summary leaves the outcome unknown
      const Summary s = readSummary(beside);
      missing = checkSameRun(log, beside, s.t_end, log_every);
      if (missing.empty()) return describeSummary(s, beside);
      missing = beside.string() + " is not this run's summary: " + missing;
    } catch (const InputError& e) {
      missing = e.what();
    }
  }
  // no summary: what the log shows, and how to get the outcome
  const GaitSummary g = calcGaitFromLog(log, run_params);
  ViewOutcome o;
  o.kind = "unknown";
  o.headline = "outcome unknown";
  const fs::path csv = log.path();
  fs::path json = csv;
  json.replace_extension(".json");
  o.detail = fmt::format(
      "the log does not record it and {}; write the summary with: cpgwalk walk --out {} --summary "
      "{} (or name it: cpgwalk view {} --summary FILE). Measured on the log, which ends at "
      "t = {:.3f} s: {}",
      missing, csv.string(), json.string(), csv.string(), log.time().back(),
      formatTravel(g.speed_mps, g.distance_m));
  return o;
}

}  // namespace cpgwalk
