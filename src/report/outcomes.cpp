#include "report/outcomes.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "files/output.hpp"

namespace cpgwalk {

using nlohmann::json;
using nlohmann::ordered_json;

double WalkOutcome::getMeasure(const std::string& key) const {
  const auto it = measures.find(key);
  if (it == measures.end()) throw OutputError(fmt::format("walk {}: no measure {}", name, key));
  return it->second;
}

std::string calcOutcomeText(const WalkOutcome& w) {
  if (w.completed()) return fmt::format("completed {:.1f} s", w.t_end);
  return fmt::format("{} at {:.2f} s{}", w.outcome, w.t_end,
                     w.reason.empty() ? "" : " (" + w.reason + ")");
}

namespace {

WalkOutcome fromJson(const json& j) {
  WalkOutcome w;
  w.name = j.value("name", "main");
  w.label = j.value("label", "");
  w.sets = j.value("sets", std::vector<std::string>{});
  w.about = j.value("about", "");
  w.outcome = j.at("outcome").get<std::string>();
  if (w.outcome != "completed" && w.outcome != "fell" && w.outcome != "diverged")
    throw OutputError("unknown outcome " + w.outcome);
  w.reason = j.value("reason", "");
  w.t_end = j.at("t_end").get<double>();
  w.walks = j.value("walks", false);
  w.walks_as_paper = j.value("walks_as_paper", false);
  if (j.contains("measures"))
    for (const auto& [k, v] : j.at("measures").items())
      w.measures[k] = v.is_null() ? NAN : v.get<double>();
  return w;
}

}  // namespace

namespace {
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

std::string writeOutcomesCsv(const std::vector<WalkOutcome>& walks) {
  std::string out = "variant,outcome,t_end,walks,reason";
  if (!walks.empty())
    for (const auto& [k, v] : walks.front().measures) out += "," + k;
  out += "\n";
  for (const auto& w : walks) {
    out += fmt::format("{},{},{},{},{}", w.name, w.outcome, formatNumber(w.t_end),
                       w.walks ? "yes" : "no", quoted(w.reason));
    for (const auto& [k, v] : walks.front().measures) {
      const auto it = w.measures.find(k);
      out += "," + (it != w.measures.end() && std::isfinite(it->second) ? formatNumber(it->second)
                                                                        : std::string());
    }
    out += "\n";
  }
  return out;
}

std::string writeOutcomesJson(const std::vector<WalkOutcome>& walks) {
  ordered_json out;
  out["variants"] = ordered_json::array();
  for (const auto& w : walks) {
    ordered_json j;
    j["name"] = w.name;
    j["label"] = w.label;
    j["sets"] = w.sets;
    j["about"] = w.about;
    j["outcome"] = w.outcome;
    j["reason"] = w.reason;
    j["t_end"] = w.t_end;
    j["walks"] = w.walks;
    j["walks_as_paper"] = w.walks_as_paper;
    ordered_json m = ordered_json::object();
    for (const auto& [k, v] : w.measures)
      m[k] = std::isfinite(v) ? ordered_json(v) : ordered_json();
    j["measures"] = m;
    out["variants"].push_back(j);
  }
  return out.dump(2) + "\n";
}

std::vector<WalkOutcome> readOutcomesJson(const std::string& text, const std::string& name) {
  try {
    std::vector<WalkOutcome> out;
    const json doc = json::parse(text);
    for (const auto& j : doc.at("variants")) out.push_back(fromJson(j));
    return out;
  } catch (const json::exception& e) {
    throw OutputError(name + ": " + e.what());
  } catch (const OutputError& e) {
    throw OutputError(name + ": " + e.what());
  }
}

WalkOutcome readWalkSummaryJson(const std::string& text, const std::string& name) {
  try {
    return fromJson(json::parse(text));
  } catch (const json::exception& e) {
    throw OutputError(name + ": " + e.what() + " (is it a cpgwalk walk summary?)");
  } catch (const OutputError& e) {
    throw OutputError(name + ": " + e.what());
  }
}

SampleGait readSampleGaitJson(const std::string& text, const std::string& name) {
  SampleGait out;
  try {
    const json j = json::parse(text);
    if (!j.contains("every_sample")) return out;
    const json& es = j.at("every_sample");
    out.present = true;
    out.no_up_crossings = es.at("left_hip_no_up_crossings_s").get<std::vector<double>>();
    const auto t = es.at("touchdown_t_s").get<std::vector<double>>();
    const auto side = es.at("touchdown_side").get<std::vector<int>>();
    const auto period = es.at("touchdown_stride_period_s").get<std::vector<double>>();
    if (side.size() != t.size() || period.size() != t.size())
      throw OutputError("every_sample: the touchdown lists differ in length");
    for (size_t k = 0; k < t.size(); ++k) {
      if (side[k] != 0 && side[k] != 1)
        throw OutputError(
            fmt::format("every_sample: touchdown {} on side {} (0 or 1)", k, side[k]));
      out.gait.touchdowns.push_back({t[k], side[k], period[k]});
    }
    const auto number = [](const json& v) { return v.is_null() ? NAN : v.get<double>(); };
    out.gait.stride_period_s = number(j.at("stride_period_s"));
    out.gait.entrainment_step =
        j.at("entrainment_step").is_null() ? -1 : j.at("entrainment_step").get<int>();
    out.gait.footfall.max_contacts = j.at("footfall").at("max_contacts_per_stance").get<int>();
    out.gait.footfall.stances = j.at("footfall").at("stances").get<int>();
  } catch (const json::exception& e) {
    throw OutputError(name + ": " + e.what() + " (is it a cpgwalk walk summary?)");
  } catch (const OutputError& e) {
    throw OutputError(name + ": " + e.what());
  }
  return out;
}

}  // namespace cpgwalk
