#include "report/ladder_search_section.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "gait/criteria.hpp"
#include "ladder/search.hpp"
#include "report/claims.hpp"

namespace cpgwalk {

namespace {

std::string levelText(int level, double score) {
  return fmt::format("{} (score {:.3f})", getLadderLevelName(level), score);
}

}  // namespace

std::vector<RungSearchRow> readRungSearch(const DataTable& t, const LadderSpec& spec) {
  std::map<int, RungSearchRow> by;
  for (size_t i = 0; i < t.rows(); ++i) {
    const int r = int(t.col("rung")[i]);
    RungSearchRow& row = by[r];
    row.rung = r;
    std::string dep;
    for (int k = 0; k < int(t.col("departures")[i]) && k < int(spec.departures.size()); ++k)
      dep += (k ? ", " : "") + spec.departures[size_t(k)].id;
    row.departures = dep.empty() ? "none" : dep;
    row.walks += int(t.col("walks")[i]);
    ++row.units;
    row.starts_at_best = int(t.col("starts_at_best")[i]);
    row.sample_empty_radius = t.col("sample_empty_radius")[i];
    row.empty_radius = t.col("empty_radius")[i];
    row.cells_min = t.col("cells_min")[i];
    if (t.col("chosen")[i] == 1.0) {
      row.best_score = t.col("best_score")[i];
      row.level = int(t.col("level")[i]);
    }
  }
  std::vector<RungSearchRow> out;
  for (auto& [r, row] : by) out.push_back(row);
  return out;
}

std::string calcLadderBudgetText(const std::vector<RungSearchRow>& rows, double eval_duration) {
  int walks = 0, units = 0;
  for (const auto& r : rows) walks += r.walks, units += r.units;
  return fmt::format("{} walks of {:g} s in {} rungs, {} units", walks, eval_duration, rows.size(),
                     units);
}

std::string calcLadderSearchSection(const std::vector<RungSearchRow>& rows, const DataTable* loo,
                                    const LadderSpec& spec) {
  std::string s =
      "The search behind each rung (data/ladder/ladder-rungs.csv): a seeded Latin hypercube over "
      "the whole box, then CMA-ES with IPOP restarts from independently seeded starts (the first "
      "from the previous rung's best walk), every candidate walking " +
      fmt::format("{:g}", spec.search.eval_duration) +
      " s from standing at the parameter file's friction. Coverage: the largest empty ball "
      "(max-norm, in units of the box's side) found by 20000 probes, for the hypercube and for "
      "every candidate, and the smallest fraction of the 10 x 10 cells of any two keys' face "
      "holding a candidate.\n\n"
      "| rung | departures | walks | units | units at the best level | best walk | empty ball "
      "(hypercube / all) | 2-D cells |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& r : rows)
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {:.3f} / {:.3f} | {:.0f} % |\n", r.rung,
                     r.departures, r.walks, r.units, r.starts_at_best,
                     levelText(r.level, r.best_score), r.sample_empty_radius, r.empty_radius,
                     100 * r.cells_min);
  if (rows.empty()) s += "| - | the ladder has not been searched (`make ladder`) | | | | | | |\n";
  s += "\n**Leave-one-out from the package's walk** (data/ladder/leave-one-out.csv): each "
       "departure of data/params/paper.toml removed in turn (its printed value back), every other "
       "departure kept, the box searched again from paper.toml's values (" +
       fmt::format("{} walks: a {}-walk Latin hypercube and {} CMA-ES starts",
                   spec.leave_one_out.evaluations, spec.leave_one_out.space_filling,
                   spec.leave_one_out.starts) +
       "); the best walk found walked again for " + fmt::format("{:g}", spec.search.walk_duration) +
       " s. Needed for C1: without it no walk found walks as the paper says; needed for C1p: "
       "none is planted at the file's friction and at every robustness friction.\n\n"
       "| departure | needed for C1 | needed for C1p | walks | best walk without it |\n"
       "| --- | --- | --- | --- | --- |\n";
  if (!loo || loo->rows() == 0) {
    s += "| - | not searched yet (`make ladder`) | | | |\n";
    return s;
  }
  for (size_t i = 0; i < loo->rows(); ++i) {
    const auto& d = spec.departures.at(size_t(loo->col("departure")[i]));
    const bool c1 = loo->col("c1")[i] == 1.0, c1p = loo->col("c1p")[i] == 1.0;
    const int level = int(loo->col("level")[i]);
    std::string best = levelText(level, loo->col("best_score")[i]);
    if (level == 0)
      best += fmt::format(", fell at {:.2f} s", loo->col("t_end_s")[i]);
    else
      best += fmt::format(", {:.3f} m/s, slide {:.1f} % of the stride, clearance {:.1f} mm",
                          loo->col("speed_mps")[i], loo->col("slide_percent")[i],
                          loo->col("clearance_mm")[i]);
    if (std::isfinite(loo->col("robust_frictions")[i]))
      best += fmt::format(", planted at {:.0f} of the robustness frictions",
                          loo->col("robust_frictions")[i]);
    s += fmt::format("| {} ({}) | {} | {} | {:.0f} in {:.0f} units | {} |\n", d.id, d.name,
                     c1 ? "no" : "**yes**", c1p ? "no" : "**yes**", loo->col("walks")[i],
                     loo->col("starts")[i], best);
  }
  return s;
}

std::string calcLastRungNote(const std::vector<RungSearchRow>& rows, const DataTable& record,
                             const LadderSpec& spec) {
  if (rows.empty() || rows.back().level >= 3) return "";
  const int rung = rows.back().rung;
  const std::vector<std::string> admitted = getRungDepartures(spec, rung);
  if (admitted.size() < spec.departures.size()) return "";
  const std::vector<SearchKey> box = calcRungBox(spec, admitted);
  const std::map<std::string, double> paper = getPaperValues(spec);
  std::vector<double> at;  // paper.toml's point in the box
  int at_face = 0;         // of its keys within 0.1 of a face of the box
  for (const SearchKey& k : box) {
    at.push_back(calcBoxCoordinate(k, paper.at(k.key)));
    at_face += at.back() <= 0.1 || at.back() >= 0.9;
  }
  double nearest = INFINITY, nearest_score = NAN;
  int walks = 0, within_quarter = 0, within_half = 0;
  for (size_t i = 0; i < record.rows(); ++i) {
    if (int(record.col("rung")[i]) != rung) continue;
    std::vector<double> u;
    for (const SearchKey& k : box) u.push_back(calcBoxCoordinate(k, record.col(k.key)[i]));
    const double d = calcBoxDistance(u, at);
    ++walks;
    within_quarter += d <= 0.25;
    within_half += d <= 0.5;
    if (d < nearest) nearest = d, nearest_score = record.col("score")[i];
  }
  if (walks == 0) return "";
  return fmt::format(
      "\n**Why the last rung is not planted.** Rung {} admits every departure of "
      "data/params/paper.toml, whose own values lie in its box of {} keys and whose walk is "
      "planted (C1p above). Of the rung's {} walks the nearest to those values is {:.3f} of the "
      "box's side away in its farthest key (score {:.3f}); {} came within 0.25 and {} within 0.5. "
      "{} of the package's {} values lie within 0.1 of a face of the box, where a Latin "
      "hypercube and CMA-ES started inside the box rarely go: the search did not reach that "
      "region, which is not a finding that the departures cannot give a "
      "planted walk (the leave-one-out searches above start from paper.toml's values).\n",
      rung, box.size(), walks, nearest, nearest_score, within_quarter, within_half, at_face,
      box.size());
}

std::string calcSettledLines(const std::vector<LadderClaimRow>& ladder,
                             const std::vector<PopulationClaimRow>& population,
                             const std::vector<RungSearchRow>& rungs, double eval_duration) {
  std::map<int, std::string> deps;
  int last = -1;
  for (const auto& r : ladder) {
    deps[r.rung] = r.departures.empty() ? "none" : r.departures;
    last = std::max(last, r.rung);
  }
  for (auto& [r, d] : deps)
    for (auto& c : d)
      if (c == ' ') c = ',';
  const auto depText = [&](int r) {
    std::string d = deps.count(r) ? deps[r] : "none";
    std::string out;
    for (char c : d) out += c == ',' ? std::string(", ") : std::string(1, c);
    return out;
  };
  // the search behind the judged rungs only (a rung searched but not yet judged is not counted)
  std::vector<RungSearchRow> judged_rungs;
  for (const auto& r : rungs)
    if (r.rung <= last) judged_rungs.push_back(r);
  const std::string budget = calcLadderBudgetText(judged_rungs, eval_duration);
  std::string s;
  for (const auto& spec : getClaimTable()) {
    const std::string id = spec.id;
    int at = -1, partly = -1;
    std::vector<std::string> undecided;  // the rungs where it is inconclusive
    size_t judged = 0, reported = 0;     // the rungs that judged it, without a verdict
    for (const auto& r : ladder) {
      if (r.claim != id) continue;
      ++judged;
      reported += r.verdict == "reported";
      if (r.verdict == "reproduced" && (at < 0 || r.rung < at)) at = r.rung;
      if (r.verdict == "partly" && (partly < 0 || r.rung < partly)) partly = r.rung;
      if (r.verdict == "inconclusive") undecided.push_back(std::to_string(r.rung));
    }
    std::string undecided_text;
    for (const auto& r : undecided) undecided_text += (undecided_text.empty() ? "" : ", ") + r;
    int walks = 0, holds_rung = -1, holds = 0, holds_of = 0;
    std::map<int, std::pair<int, int>> by;  // rung -> (holds, walks)
    for (const auto& p : population)
      if (p.claim == id) {
        walks += p.walks;
        by[p.rung] = {p.holds, p.walks};
        if (p.holds > 0 && holds_rung < 0) holds_rung = p.rung, holds = p.holds, holds_of = p.walks;
      }
    std::string line;
    if (ladder.empty()) {
      line = "not judged (the ladder has not been run: `make ladder`)";
    } else if (at >= 0) {
      line = fmt::format("reproduced at rung {} (departures {})", at, depText(at));
      if (by.count(at) && by[at].second > 0)
        line += fmt::format(", in {} of {} population walks", by[at].first, by[at].second);
      else
        line += ", no population walk at that rung";
    } else if (holds_rung >= 0) {
      line = fmt::format(
          "reproduced in {} of {} population walks of rung {} (departures {}), at no rung's own "
          "walk",
          holds, holds_of, holds_rung, depText(holds_rung));
    } else if (partly >= 0) {
      line = fmt::format(
          "partly reproduced at rung {} (departures {}), reproduced at no rung (0..{}) nor in "
          "any of {} admissible population walks (budget: {})",
          partly, depText(partly), last, walks, budget);
    } else if (judged > 0 && reported == judged) {
      line = fmt::format(
          "reported without a verdict at every rung (0..{}): the claim has no check there (its "
          "check needs what a rung does not run, e.g. the maps of `make analysis`, or it has "
          "none)",
          last);
    } else if (!undecided.empty() && undecided.size() == judged) {
      line = fmt::format(
          "inconclusive at every rung (0..{}): no run of its check decides it; reproduced in "
          "none of {} admissible population walks (budget: {})",
          last, walks, budget);
    } else {
      line = fmt::format(
          "not reproduced at any rung (0..{}) nor in any of {} admissible population walks "
          "(budget: {})",
          last, walks, budget);
    }
    if (at < 0 && !undecided.empty() && undecided.size() < judged)
      line += fmt::format("; inconclusive at rung{} {} (no run of its check decides it)",
                          undecided.size() > 1 ? "s" : "", undecided_text);
    s += fmt::format("- **{}**: {}.\n", id, line);
  }
  return s;
}

}  // namespace cpgwalk
