#include "ladder/ladder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "cpgwalk/ladder_toml.hpp"
#include "params/toml_reader.hpp"
#include "params/toml_text.hpp"
#include "params/units.hpp"

namespace cpgwalk {
namespace {

constexpr const char* kAnkleKey = "init.ankle_pitch_deg";
constexpr const char* kHipKey = "init.hip_pitch_deg";
constexpr const char* kKneeKey = "init.knee_deg";

// the sets must apply to the parameter file as --set would
void checkSets(const TableReader& r, const std::string& key, const std::vector<std::string>& sets) {
  Params p = defaultParams();
  try {
    applyOverrides(p, sets);
  } catch (const ParamError& e) {
    r.fail(key, r.textOf(key), fmt::format("must apply to the parameter file: {}", e.what()));
  }
}

SearchKey readKey(const TableReader& r) {
  SearchKey k{r.getString("key"), r.getNumber("lo", -1e9, 1e9), r.getNumber("hi", -1e9, 1e9),
              r.has("log") && r.getBool("log")};
  if (!(k.hi > k.lo)) r.fail("hi", r.textOf("hi"), fmt::format("must be above lo = {}", k.lo));
  if (k.log && !(k.lo > 0))
    r.fail("lo", r.textOf("lo"), "must be above 0 for a key searched in its logarithm");
  if (k.key == kAnkleKey) r.fail("key", r.textOf("key"), "is derived (knee - hip), not searched");
  for (double v : {k.lo, k.hi}) {
    Params p = defaultParams();
    try {
      applyOverrides(p, {fmt::format("{}={}", k.key, v)});
    } catch (const ParamError& e) {
      r.fail("key", r.textOf("key"),
             fmt::format("must be a key of the parameter file whose box "
                         "[lo, hi] it allows: {}",
                         e.what()));
    }
  }
  return k;
}

}  // namespace

LadderSpec parseLadderText(const std::string& text, const std::string& source) {
  const toml::table doc = parseTomlText(text, source);
  for (auto&& [k, v] : doc)
    if (k != "search" && k != "leave_one_out" && k != "printed" && k != "omitted" &&
        k != "departure")
      throw ParamError(fmt::format(
          "{}: {} = {}: unknown key (allowed: [search], [leave_one_out], [printed], [[omitted]], "
          "[[departure]])",
          source, k.str(), calcNodeText(v)));
  auto table = [&](const char* name) -> const toml::table& {
    const toml::table* t = doc.get_as<toml::table>(name);
    if (!t) throw ParamError(fmt::format("{}: [{}]: must be given as a table", source, name));
    return *t;
  };
  LadderSpec spec;
  {
    const TableReader r(source, "search", table("search"), -1,
                        {"seed", "evaluations", "space_filling", "starts", "eval_duration",
                         "sigma0", "population", "distinct", "walk_duration", "population_duration",
                         "variant_duration", "population_variant_duration"});
    LadderSearch& s = spec.search;
    s.seed = uint64_t(r.getInteger("seed", 0, 1LL << 40));
    s.evaluations = int(r.getInteger("evaluations", 2, 1000000));
    s.space_filling = int(r.getInteger("space_filling", 0, s.evaluations - 1));
    if (r.has("starts")) s.starts = int(r.getInteger("starts", 1, s.evaluations - s.space_filling));
    s.eval_duration = r.getNumber("eval_duration", 0.5, 3600.0);
    s.sigma0 = r.getNumber("sigma0", 1e-3, 1.0);
    s.population = int(r.getInteger("population", 1, 10000));
    s.distinct = r.getNumber("distinct", 0.0, 1.0);
    s.walk_duration = r.getNumber("walk_duration", 0.5, 3600.0);
    s.population_duration = r.getNumber("population_duration", 0.5, 3600.0);
    s.variant_duration = r.getNumber("variant_duration", 0.5, 3600.0);
    s.population_variant_duration = r.getNumber("population_variant_duration", 0.5, 3600.0);
  }
  {
    const TableReader r(source, "leave_one_out", table("leave_one_out"), -1,
                        {"seed", "evaluations", "space_filling", "starts"});
    LeaveOneOut& l = spec.leave_one_out;
    l.seed = uint64_t(r.getInteger("seed", 0, 1LL << 40));
    l.evaluations = int(r.getInteger("evaluations", 2, 1000000));
    l.space_filling = int(r.getInteger("space_filling", 0, l.evaluations - 1));
    l.starts = int(r.getInteger("starts", 1, l.evaluations - l.space_filling));
  }
  {
    const TableReader r(source, "printed", table("printed"), -1, {"sets", "fall"});
    spec.printed = r.getStrings("sets");
    checkSets(r, "sets", spec.printed);
    spec.fall = r.getStrings("fall");
    checkSets(r, "fall", spec.fall);
    for (const auto& f : spec.fall)
      if (f.rfind("sim.fall_", 0) != 0)
        r.fail("fall", f, "must set sim.fall_* keys only (the ladder's fall rule)");
  }
  std::set<std::string> keys;
  auto addKey = [&](const TableReader& r, SearchKey k) {
    if (!keys.insert(k.key).second)
      r.fail("key", r.textOf("key"), "must not be searched twice (an earlier table has it)");
    return k;
  };
  const auto omitted = getTablesOf(doc, "omitted", source);
  for (size_t i = 0; i < omitted.size(); ++i) {
    const TableReader r(source, "omitted", *omitted[i], int(i), {"key", "lo", "hi", "log"});
    spec.omitted.push_back(addKey(r, readKey(r)));
  }
  if (spec.omitted.empty())
    throw ParamError(fmt::format("{}: omitted: must have at least one [[omitted]] table", source));
  std::set<std::string> ids, names;
  const auto deps = getTablesOf(doc, "departure", source);
  for (size_t i = 0; i < deps.size(); ++i) {
    const TableReader r(source, "departure", *deps[i], int(i),
                        {"id", "name", "about", "keys", "sets"});
    Departure d;
    d.id = r.getString("id");
    d.name = r.getString("name", checkFileNamePart);
    d.about = r.getString("about");
    if (!ids.insert(d.id).second) r.fail("id", r.textOf("id"), "must be unique");
    if (!names.insert(d.name).second) r.fail("name", r.textOf("name"), "must be unique");
    if (r.has("keys"))
      for (const auto& kr : r.getTables("keys", {"key", "lo", "hi", "log"}))
        d.keys.push_back(addKey(kr, readKey(kr)));
    if (r.has("sets")) {
      d.sets = r.getStrings("sets");
      checkSets(r, "sets", d.sets);
    }
    if (d.keys.empty() && d.sets.empty())
      r.fail("keys", "(missing)", "a departure must search keys or set values (or both)");
    spec.departures.push_back(std::move(d));
  }
  if (spec.departures.empty())
    throw ParamError(fmt::format("{}: departure: must have at least one [[departure]]", source));
  return spec;
}

std::string_view getLadderToml() {
  return kLadderTomlText;
}

const LadderSpec& getLadder() {
  static const LadderSpec spec =
      parseLadderText(std::string(getLadderToml()), "data/params/ladder.toml (built in)");
  return spec;
}

const Departure& getDeparture(const LadderSpec& spec, const std::string& id) {
  for (const auto& d : spec.departures)
    if (d.id == id) return d;
  std::string ids;
  for (const auto& d : spec.departures) ids += (ids.empty() ? "" : ", ") + d.id;
  throw ParamError(fmt::format("departure '{}': no such departure (departures: {})", id, ids));
}

std::vector<std::string> getRungDepartures(const LadderSpec& spec, int rung) {
  std::vector<std::string> out;
  for (int i = 0; i < rung && i < int(spec.departures.size()); ++i)
    out.push_back(spec.departures[i].id);
  return out;
}

std::vector<std::string> getDeparturesBut(const LadderSpec& spec, const std::string& id) {
  getDeparture(spec, id);  // throws for an unknown id
  std::vector<std::string> out;
  for (const auto& d : spec.departures)
    if (d.id != id) out.push_back(d.id);
  return out;
}

std::vector<SearchKey> calcRungBox(const LadderSpec& spec,
                                   const std::vector<std::string>& admitted) {
  std::vector<SearchKey> box = spec.omitted;
  for (const auto& id : admitted) {
    const Departure& d = getDeparture(spec, id);
    box.insert(box.end(), d.keys.begin(), d.keys.end());
  }
  return box;
}

std::map<std::string, double> getPaperValues(const LadderSpec& spec) {
  std::map<std::string, double> values;
  {
    const toml::table doc = parseTomlText(std::string(getPaperToml()), "data/params/paper.toml");
    std::vector<SearchKey> keys = spec.omitted;
    for (const auto& d : spec.departures) keys.insert(keys.end(), d.keys.begin(), d.keys.end());
    for (const auto& k : keys) {
      const std::optional<double> v = doc.at_path(k.key).value<double>();
      if (!v) throw ParamError(fmt::format("data/params/paper.toml: {}: no number", k.key));
      values[k.key] = *v;
    }
  }
  return values;
}

Params calcPrintedParams(const Params& paper, const LadderSpec& spec) {
  Params p = paper;
  applyOverrides(p, spec.printed);
  applyOverrides(p, spec.fall);
  return p;
}

double calcBoxValue(const SearchKey& k, double u) {
  const double c = std::clamp(u, 0.0, 1.0);
  return k.log ? std::exp(std::log(k.lo) + c * (std::log(k.hi) - std::log(k.lo)))
               : k.lo + c * (k.hi - k.lo);
}

double calcBoxCoordinate(const SearchKey& k, double value) {
  const double u =
      k.log ? (std::log(std::max(value, k.lo)) - std::log(k.lo)) / (std::log(k.hi) - std::log(k.lo))
            : (value - k.lo) / (k.hi - k.lo);
  return std::clamp(u, 0.0, 1.0);
}

double calcBoxDistance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}

std::vector<std::string> calcRungSets(const Params& printed, const LadderSpec& spec,
                                      const std::vector<std::string>& admitted,
                                      const std::vector<double>& u) {
  const std::vector<SearchKey> box = calcRungBox(spec, admitted);
  if (u.size() != box.size())
    throw ParamError(
        fmt::format("ladder: a candidate of {} values for a box of {} keys", u.size(), box.size()));
  std::vector<std::string> sets;
  for (const auto& id : admitted) {
    const Departure& d = getDeparture(spec, id);
    sets.insert(sets.end(), d.sets.begin(), d.sets.end());
  }
  // the standing posture in degrees, as written: the printed one unless searched
  double hip = toDeg(printed.init.hip_pitch), knee = toDeg(printed.init.knee);
  bool posture = false;
  for (size_t i = 0; i < box.size(); ++i) {
    const double v = std::stod(fmt::format("{:.6g}", calcBoxValue(box[i], u[i])));
    sets.push_back(fmt::format("{}={:.6g}", box[i].key, v));
    if (box[i].key == kHipKey) hip = v, posture = true;
    if (box[i].key == kKneeKey) knee = v, posture = true;
  }
  // the standing ankle keeps the sole flat (A4, A15)
  if (posture) sets.push_back(fmt::format("{}={:.6g}", kAnkleKey, knee - hip));
  return sets;
}

Params calcRungParams(const Params& printed, const LadderSpec& spec,
                      const std::vector<std::string>& admitted, const std::vector<double>& u) {
  Params p = printed;
  applyOverrides(p, calcRungSets(printed, spec, admitted, u));
  return p;
}

}  // namespace cpgwalk
