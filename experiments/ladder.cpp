// The faithfulness ladder: from the paper's printed values to the planted walk, every claim
// judged at every rung and over a population of walks at each (src/ladder/ladder.hpp,
// data/params/ladder.toml); and the leave-one-out searches from the package's walk.
//
//   ladder [--threads N] [--evaluations N] [--space-filling N] [--starts N] [--max-rungs N]
//          [--rung-dir DIR] [--resume] [--replay]
//          [--rung R [--shard i/n | --merge PART.csv ...] [--record FILE]] [common flags]
//   ladder --leave-one-out [--resume | --replay] [--threads N] [common flags]
//
// Search (src/ladder/search.hpp). Rung r admits the ladder file's first r departures. Each rung
// is a seeded Latin hypercube over its whole box, then CMA-ES with IPOP restarts from
// search.starts independently seeded starting points (the first from the previous rung's best;
// rung 0's from paper.toml's values); each candidate walks `eval_duration` s from standing at
// paper.toml's friction and is scored by calcLadderScore (gait/criteria.hpp: fell < 1 <
// completed < 2 < walks as the paper says < 3 <= planted); a candidate planted at the file's
// friction is walked at every robustness friction of [criteria] too and keeps level 3 only when
// planted at each (calcRobustLadderScore). The ladder stops at the first rung whose best walk is
// planted so, or when no departure is left. Every output is rewritten after each rung, so the
// rungs found so far are there while the next one is searched; `--resume` replays the record's
// rungs (no walk) and searches on from there.
//
// Over machines (experiments/ladder-shards.sh): `--rung R --shard i/n` replays rungs 0..R-1
// from the record (ladder-search.csv: the search is a function of its scores, so no walk is
// rerun) and searches the units of rung R with index % n == i into
// ladder/ladder-search.rung-R.part-i-of-n.csv; `--rung R --merge PARTS` checks every unit of
// rung R is there once, from this version, and that replaying the parts gives the coordinates
// they hold, then writes every output as one run would after rung R, and says whether a rung
// R + 1 follows. The bytes of the data files are those of one run.
//
// Population. The population of a rung is the `population` best distinct candidates of all its
// units that walk as the paper says (ladder level >= 2: neither skating nor hopping, the planted
// ones first by their score; ladder/population.hpp): fewer where the search found fewer; the
// population table names each member's unit (its start). experiments/ladder_claims.cpp judges
// every rung and every population walk on every claim.
//
// Leave-one-out (`--leave-one-out`). For each departure of the ladder file (the departures of
// data/params/paper.toml), every other departure admitted and this one set back to its printed
// value, the box searched by [leave_one_out] (unit 1 from paper.toml's values); the best walk of
// each is walked again for search.walk_duration and judged on C1 (walks as the paper says) and
// C1p (planted, and planted at every robustness friction).
//
// data/params/ladder/<r>-<name>.toml   each rung as a full parameter file (`--rung-dir`); a rung
//                                      file of an earlier run beyond this run's rungs (a file
//                                      with the ladder's marked line) is removed, no other file
// data/ladder/ladder-search.csv        every candidate: rung, unit, score, level, gait, values
// data/ladder/ladder-rungs.csv         each unit of each rung: its start, seed, walks, best
//                                      score and level, the rung's coverage of its box
// data/ladder/ladder-population.csv    each population walk: rung, member, its unit and
//                                      candidate, score, level, and its values over its rung file
// data/ladder/leave-one-out-search.csv every candidate of the leave-one-out searches
// data/ladder/leave-one-out.csv        per departure left out: the search and its best walk
// figures/ladder-search.pdf|png        every candidate's score, one colour per rung

#include "ladder/ladder.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include "analysis/map.hpp"
#include "cpgwalk/version.hpp"
#include "gait/criteria.hpp"
#include "gait/measures.hpp"
#include "gait/walk_result.hpp"
#include "harness.hpp"
#include "io/table.hpp"
#include "ladder/population.hpp"
#include "ladder/search.hpp"
#include "util/parallel.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kMeasures = {
    "t_end_s",         "speed_mps",     "flight_percent",  "stances",
    "stride_period_s", "slide_percent", "clearance_mm",    "hops",
    "scuffs",          "drift_percent", "robust_frictions"};

// the marked line of every rung file: a rung file is a file that holds it
constexpr const char* kRungMark = "# ladder: rung ";

// a record (the search table or a part) as a record; a part's sidecar must name this version,
// this run's parameters and its options (the shard's aside: getShardOptions)
LadderRecord readRecord(const fs::path& path, const Experiment* merging) {
  if (!fs::is_regular_file(path))
    throw ParamError(
        fmt::format("{}: no such file (the search's record: `ladder` writes it)", path.string()));
  if (merging)
    if (const std::string d =
            findSidecarDifference(path, merging->params, merging->provenance, getShardOptions());
        !d.empty())
      throw ParamError("--merge " + d);
  return LadderRecord(DataTable::read(path), path.string(), kMeasures);
}

// One candidate's walk: `duration` s at the file's friction; a planted one also at every
// robustness friction (criteria.robust_duration each), its level 3 kept only when planted at
// each. The measures of kMeasures (robust_frictions: how many it is planted at, NaN when not
// walked there).
void evaluateCandidate(const Params& rp, double duration, LadderEval& ev) {
  const WalkResult res = runGaitWalk(rp, duration);
  ev.score = calcLadderScore(res.gait, res.outcome == Outcome::kCompleted, res.t_end, duration,
                             calcJudgingCriteria(rp));
  ev.measures = calcWalkMeasures(std::vector<std::string>(kMeasures.begin(), kMeasures.end() - 1),
                                 {res.gait, res.t_end, res.outcome == Outcome::kCompleted});
  double robust = NAN;
  if (getLadderLevel(ev.score) >= 3) {
    int passed = 0, total = 0;
    for (double mu : rp.criteria.robust_mu) {
      if (mu == rp.ground.mu) continue;
      Params q = rp;
      q.ground.mu = mu;
      const WalkResult r = runGaitWalk(q, rp.criteria.robust_duration_s);
      ++total;
      passed +=
          calcWalkVerdict(r.gait, r.outcome == Outcome::kCompleted, calcRobustCriteria(rp.criteria))
              .walks();
    }
    ev.score = calcRobustLadderScore(ev.score, passed, total);
    robust = passed;
  }
  ev.measures.push_back(robust);
}

// The journal of a search: every candidate appended as soon as its batch is scored (a Latin
// hypercube batch, a CMA-ES generation), in the record's columns with every key of the ladder
// file, so that a run stopped at any moment resumes from its last batch (`--resume`); the
// search table (ladder-search.csv) is written whole after each rung. Removed when the search
// is complete.
class Journal {
 public:
  Journal(fs::path path, const LadderSpec& spec) : path_(std::move(path)), spec_(spec) {
    columns_ = {"rung", "try", "evaluation", "score", "level"};
    columns_.insert(columns_.end(), kMeasures.begin(), kMeasures.end());
    std::vector<SearchKey> keys = spec.omitted;
    for (const auto& d : spec.departures) keys.insert(keys.end(), d.keys.begin(), d.keys.end());
    for (const auto& k : keys) keys_.push_back(k.key);
    columns_.insert(columns_.end(), keys_.begin(), keys_.end());
  }
  const fs::path& path() const { return path_; }
  // a new journal (header only)
  void start() { writeText(CsvTable(columns_).str()); }
  // the journal there (a trailing line cut by a stop dropped), else one made from `record`
  // (a search table), else a new one; returns what it holds as a record
  LadderRecord resume(const fs::path& record) {
    if (fs::is_regular_file(path_)) {
      std::string text = readTextFile(path_);
      if (!text.empty() && text.back() != '\n') {
        text.erase(text.rfind('\n') + 1);
        writeText(text);
      }
    } else if (fs::is_regular_file(record)) {
      const DataTable t = DataTable::read(record);
      CsvTable j(columns_);
      for (size_t i = 0; i < t.rows(); ++i) {
        std::vector<double> row;
        for (const auto& c : columns_) row.push_back(t.has(c) ? t.col(c)[i] : NAN);
        j.addRow(row);
      }
      writeText(j.str());
    } else {
      start();
    }
    return LadderRecord(DataTable::read(path_), path_.string(), kMeasures);
  }
  // appends the candidates evals[first..] of unit t (rung `rung`)
  void append(int rung, const LadderUnit& t, const std::vector<LadderEval>& evals, size_t first) {
    const std::vector<SearchKey> box = calcRungBox(spec_, t.admitted);
    CsvTable rows(columns_);
    for (size_t i = first; i < evals.size(); ++i) {
      const LadderEval& ev = evals[i];
      std::vector<double> row = {double(rung), double(ev.unit),
                                 double(t.evals.size() + (i - first)), ev.score,
                                 double(getLadderLevel(ev.score))};
      row.insert(row.end(), ev.measures.begin(), ev.measures.end());
      for (const auto& key : keys_) {
        double v = NAN;
        for (size_t j = 0; j < box.size(); ++j)
          if (box[j].key == key) v = calcBoxValue(box[j], ev.u[j]);
        row.push_back(v);
      }
      rows.addRow(row);
    }
    const std::string text = rows.str();
    const std::lock_guard<std::mutex> lock(mutex_);  // units append from their threads
    std::ofstream out(path_, std::ios::app | std::ios::binary);
    out << text.substr(text.find('\n') + 1);
    out.flush();
    if (!out) throw OutputError(fmt::format("{}: cannot append to the journal", path_.string()));
  }
  void remove() const { fs::remove(path_); }

 private:
  void writeText(const std::string& text) const {
    std::ofstream out(path_, std::ios::trunc | std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw OutputError(fmt::format("{}: cannot write the journal", path_.string()));
  }
  fs::path path_;
  const LadderSpec& spec_;
  std::vector<std::string> columns_, keys_;
  std::mutex mutex_;
};

// An evaluator that takes a candidate's score from `journal` when it holds that walk (a resumed
// run) and else walks it and appends it
LadderEvaluate makeJournalEvaluator(const LadderSpec& spec, const LadderRecord& held,
                                    Journal& journal, const LadderEvaluate& walk) {
  const LadderEvaluate recorded = held.getEvaluator(spec);
  return [&spec, &held, &journal, walk, recorded](int rung, const LadderUnit& t,
                                                  std::vector<LadderEval>& evals, size_t first) {
    (void)spec;
    const size_t have = held.countWalks(rung, evals[first].unit);
    const size_t from = t.evals.size(), n = evals.size() - first;
    if (from + n <= have) return recorded(rung, t, evals, first);
    if (from < have)
      throw ParamError(fmt::format(
          "{}: rung {} unit {} holds {} walks, which ends inside a batch of walks {}..{}: the "
          "journal is not this search's",
          journal.path().string(), rung, evals[first].unit, have, from, from + n - 1));
    walk(rung, t, evals, first);
    journal.append(rung, t, evals, first);
  };
}

std::string joinedOr(const std::vector<std::string>& v, const char* none) {
  return v.empty() ? std::string(none) : fmt::format("{}", fmt::join(v, ", "));
}

// "1000-walk Latin hypercube + 10 CMA-ES starts"
std::string describeUnits(const std::vector<LadderUnit>& units) {
  int starts = 0, sample = 0;
  for (const auto& t : units) (t.start == 0 ? sample : starts) += t.start == 0 ? t.budget : 1;
  return sample > 0 ? fmt::format("a {}-walk Latin hypercube and {} CMA-ES starts", sample, starts)
                    : fmt::format("{} CMA-ES starts", starts);
}

// how many units of the rung reach the level of its best walk
int countStartsAtBest(const LadderRun& run, const LadderRung& rung) {
  const int level = getLadderLevel(getRungBest(run, rung).score);
  int n = 0;
  for (const auto& t : rung.units)
    n += !t.evals.empty() && getLadderLevel(run.evals[t.best].score) == level;
  return n;
}

// the units table of `run` (ladder-rungs.csv or leave-one-out's): one row per unit
CsvTable calcUnitTable(const LadderSpec& spec, const LadderRun& run, const char* first_column) {
  CsvTable table({first_column, "departures", "unit", "start", "seed", "walks", "restarts",
                  "best_score", "level", "chosen", "rung_walks", "starts_at_best",
                  "sample_empty_radius", "empty_radius", "cells_min"});
  for (const auto& rung : run.rungs) {
    size_t walks = 0;
    for (const auto& t : rung.units) walks += t.evals.size();
    for (size_t j = 0; j < rung.units.size(); ++j) {
      const LadderUnit& tj = rung.units[j];
      table.addRow({double(rung.index), double(tj.admitted.size()), double(j), double(tj.start),
                    double(tj.seed), double(tj.evals.size()), double(tj.restarts),
                    tj.evals.empty() ? NAN : run.evals[tj.best].score,
                    tj.evals.empty() ? NAN : double(getLadderLevel(run.evals[tj.best].score)),
                    double(j == rung.chosen), double(walks), double(countStartsAtBest(run, rung)),
                    rung.sample_coverage.empty_radius, rung.coverage.empty_radius,
                    rung.coverage.cells_min});
    }
  }
  (void)spec;
  return table;
}

// a rung file's text: paper.toml with the rung's values and their notes, the provenance and the
// ladder's marked line
std::string calcRungFileText(const Experiment& e, const LadderSpec& spec, const LadderRun& run,
                             const LadderRung& rung, const fs::path& path, const Params& printed) {
  const LadderUnit& t = rung.units[rung.chosen];
  const LadderEval& best = run.evals[t.best];
  const std::vector<std::string> sets = calcRungSets(printed, spec, t.admitted, best.u);
  // the note of each key: printed, the fall rule, chosen (omitted) or the departure
  std::map<std::string, std::string> note;
  for (const auto& set : spec.printed)
    note[set.substr(0, set.find('='))] =
        "as printed (ladder rung " + std::to_string(rung.index) + ")";
  for (const auto& set : spec.fall)
    note[set.substr(0, set.find('='))] = "the ladder's fall rule: a fall is the trunk's fall";
  for (const auto& k : spec.omitted)
    note[k.key] = fmt::format("chosen: ladder rung {} (seed {})", rung.index, t.seed);
  for (const auto& id : t.admitted) {
    const Departure& d = getDeparture(spec, id);
    for (const auto& k : d.keys)
      note[k.key] = fmt::format("departure {}: ladder rung {} (seed {})", id, rung.index, t.seed);
    for (const auto& set : d.sets) note[set.substr(0, set.find('='))] = "departure " + id;
  }
  if (note.count("init.hip_pitch_deg") && note["init.hip_pitch_deg"].rfind("departure", 0) == 0)
    note["init.ankle_pitch_deg"] = "departure A15: the sole flat (knee - hip)";
  std::vector<std::string> all_sets = spec.printed;
  all_sets.insert(all_sets.end(), spec.fall.begin(), spec.fall.end());
  all_sets.insert(all_sets.end(), sets.begin(), sets.end());
  std::map<std::string, std::string> value;
  std::vector<std::string> order;
  for (const auto& set : all_sets) {
    const std::string key = set.substr(0, set.find('='));
    if (!value.count(key)) order.push_back(key);
    value[key] = set.substr(set.find('=') + 1);
  }
  // each value as TOML: a number or a boolean as written, a choice's word quoted
  const auto toml = [](const std::string& v) {
    if (v == "true" || v == "false" || (!v.empty() && v.front() == '"')) return v;
    size_t used = 0;
    try {
      (void)std::stod(v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    return used == v.size() && !v.empty() ? v : "\"" + v + "\"";
  };
  std::vector<ParamUpdate> updates;
  for (const auto& key : order) updates.push_back({key, toml(value[key]), note[key]});
  size_t walks = 0;
  for (const auto& u : rung.units) walks += u.evals.size();
  const std::string line = fmt::format(
      "rung {} of the faithfulness ladder (experiments/ladder.cpp, data/params/ladder.toml): "
      "departures {}; seed {}, {} walks of {} s ({}), best score {:.4f} ({}, reached by {} of "
      "{} units); largest empty ball {:.3f} of the box",
      rung.index, joinedOr(t.admitted, "none"), rung.units.front().seed, walks,
      spec.search.eval_duration, describeUnits(rung.units), best.score,
      getLadderLevelName(getLadderLevel(best.score)), countStartsAtBest(run, rung),
      rung.units.size(), rung.coverage.empty_radius);
  std::string text = updateParamText(std::string(getPaperToml()), updates);
  text = replaceMarkedLine(text, "# search_walk:", kRungMark + line.substr(5));
  // the provenance as comment lines; the rerun line rewrites the rung files from the search's
  // record without a walk (`--replay`, with the record's sidecar as its parameters)
  Provenance prov = e.provenance;
  prov.rerun.erase(std::remove(prov.rerun.begin(), prov.rerun.end(), "--resume"), prov.rerun.end());
  if (std::find(prov.rerun.begin(), prov.rerun.end(), "--replay") == prov.rerun.end())
    prov.rerun.push_back("--replay");
  std::string header;
  std::istringstream lines(prov.header(path, e.dataPath("ladder/ladder-search.csv")));
  for (std::string l; std::getline(lines, l);) header += "# " + l + "\n";
  return header + text;
}

// whether `path` is a rung file (it holds the ladder's marked line)
bool isRungFile(const fs::path& path) {
  if (!fs::is_regular_file(path)) return false;
  std::ifstream in(path);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(kRungMark, 0) == 0) return true;
  return false;
}

// the rung files, the search and rung tables, the populations and the figure, for every rung of
// `run` (rung files of other rungs in `dir` are removed: an earlier run's)
void writeOutputs(const Experiment& e, const LadderSpec& spec, const LadderSearch& s,
                  const Params& printed, const LadderRun& run, const fs::path& dir, bool quick) {
  e.writeTable("ladder/ladder-search.csv", calcLadderSearchTable(spec, run, -1, kMeasures));
  std::vector<std::string> files;
  for (const auto& rung : run.rungs) {
    const LadderUnit& t = rung.units[rung.chosen];
    const std::string name = rung.index == 0 ? "as-printed" : getDeparture(spec, t.departure).name;
    const std::string file = fmt::format("{}-{}.toml", rung.index, name);
    files.push_back(file);
    writeTextFile(dir / file, calcRungFileText(e, spec, run, rung, dir / file, printed));
    e.say(fmt::format("wrote {}: rung {}, departures {}, best score {:.4f} ({})",
                      (dir / file).string(), rung.index, joinedOr(t.admitted, "none"),
                      getRungBest(run, rung).score,
                      getLadderLevelName(getLadderLevel(getRungBest(run, rung).score))));
  }
  e.writeTable("ladder/ladder-rungs.csv", calcUnitTable(spec, run, "rung"));
  // rung files of an earlier, longer run are not this ladder's; no other file is touched
  const std::regex rung_name(R"(([0-9]+)-[A-Za-z0-9_.-]+\.toml)");
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, rung_name) && std::find(files.begin(), files.end(), f) == files.end() &&
        isRungFile(entry.path())) {
      fs::remove(entry.path());
      e.say("removed " + entry.path().string() + " (a rung of an earlier run)");
    }
  }

  // the populations: the best distinct walks of each rung (every unit) that walk as the paper
  // says (the planted ones among them first); each member as the overrides of its rung file
  std::vector<std::vector<std::string>> member_sets;
  std::vector<std::vector<double>> member_info;  // rung, member, unit, evaluation, score, level
  for (const auto& rung : run.rungs) {
    const LadderUnit& t = rung.units[rung.chosen];
    const std::vector<size_t> pool = getChosenCandidates(rung);
    std::vector<LadderCandidate> cands;
    for (size_t k : pool) cands.push_back({run.evals[k].score, run.evals[k].u});
    const int level = getLadderLevel(run.evals[t.best].score);
    // (--quick: the best few whatever their level, so that the judgement's path runs)
    const std::vector<size_t> chosen =
        selectPopulation(cands, s.population, s.distinct, quick ? 0 : 2);
    std::set<int> from;
    for (size_t m = 0; m < chosen.size(); ++m) from.insert(run.evals[pool[chosen[m]]].unit);
    e.say(fmt::format("rung {}: a population of {} distinct walks from {} units ({}; {} asked)",
                      rung.index, chosen.size(), from.size(), getLadderLevelName(level),
                      s.population));
    for (size_t m = 0; m < chosen.size(); ++m) {
      const LadderEval& ev = run.evals[pool[chosen[m]]];
      member_sets.push_back(calcRungSets(printed, spec, t.admitted, ev.u));
      // the candidate's index within its unit
      const auto& unit_evals = rung.units[size_t(ev.unit)].evals;
      const size_t within = size_t(
          std::find(unit_evals.begin(), unit_evals.end(), pool[chosen[m]]) - unit_evals.begin());
      member_info.push_back({double(rung.index), double(m), double(ev.unit), double(within),
                             ev.score, double(getLadderLevel(ev.score))});
    }
  }
  // the members' number keys (a departure's choice, a word, is the rung's and not a column)
  std::vector<std::string> member_keys;
  for (const auto& sets : member_sets)
    for (const auto& set : sets) {
      const std::string key = set.substr(0, set.find('='));
      if (std::isfinite(getSetValue(sets, key)) &&
          std::find(member_keys.begin(), member_keys.end(), key) == member_keys.end())
        member_keys.push_back(key);
    }
  std::vector<std::string> mcols = {"rung", "member", "unit", "evaluation", "score", "level"};
  mcols.insert(mcols.end(), member_keys.begin(), member_keys.end());
  CsvTable members(mcols);
  for (size_t m = 0; m < member_sets.size(); ++m) {
    std::vector<double> row = member_info[m];
    for (const auto& key : member_keys) row.push_back(getSetValue(member_sets[m], key));
    members.addRow(row);
  }
  e.writeTable("ladder/ladder-population.csv", members);

  // every candidate's score against its walk, one colour per rung
  std::string plots;
  for (size_t r = 0; r < run.rungs.size(); ++r)
    plots += fmt::format(
        "{}{} using ($0):(column(\"rung\") == {} ? column(\"score\") : 1/0) with points "
        "ls {} pt 7 ps 0.3 title {}",
        r ? ", " : "", gpQuote(e.dataPath("ladder/ladder-search.csv")), r, r + 1,
        gpQuote(files[r]));
  e.render({"ladder-search",
            "set xlabel 'walk of the ladder (rung by rung: Latin hypercube, then the CMA-ES "
            "starts)'\nset ylabel 'ladder score'\n"
            "set label 1 '< 1: fell; 1-2: completes; 2-3: walks as the paper says; >= 3: "
            "planted' at graph 0.02, graph 0.95 font ',9'\nset yrange [0:4.2]\n"
            "set key bottom right\nplot " +
                plots + "\n",
            7.0, 4.0});
}

// The leave-one-out outputs: the record, the units, and one row per departure left out with
// its best walk walked again for `duration` s and judged (C1: walks as the paper says, C1p:
// planted at the file's friction and at every robustness friction).
void writeLeaveOneOut(const Experiment& e, const LadderSpec& spec, const Params& printed,
                      const LadderRun& run, double duration, int threads,
                      std::vector<LadderEval>& again) {
  e.writeTable("ladder/leave-one-out-search.csv", calcLadderSearchTable(spec, run, -1, kMeasures));
  e.writeTable("ladder/leave-one-out-units.csv", calcUnitTable(spec, run, "entry"));
  // every key each entry's best walk sets, as it was walked (the box's values at 6 significant
  // digits, the derived standing ankle): a row reruns with `--set key=value` of its columns
  std::vector<std::vector<std::string>> sets;
  std::vector<std::string> keys;
  for (const auto& rung : run.rungs) {
    sets.push_back(calcRungSets(printed, spec, rung.units[0].admitted, getRungBest(run, rung).u));
    for (const auto& set : sets.back()) {
      const std::string key = set.substr(0, set.find('='));
      if (key.find('.') != std::string::npos && std::isfinite(getSetValue(sets.back(), key)) &&
          std::find(keys.begin(), keys.end(), key) == keys.end())
        keys.push_back(key);
    }
  }
  std::vector<std::string> cols = {"entry",
                                   "departure",
                                   "walks",
                                   "starts",
                                   "starts_at_best",
                                   "empty_radius",
                                   "best_score",
                                   "level",
                                   "c1",
                                   "c1p",
                                   "robust_frictions",
                                   "t_end_s",
                                   "speed_mps",
                                   "flight_percent",
                                   "slide_percent",
                                   "clearance_mm",
                                   "hops"};
  cols.insert(cols.end(), keys.begin(), keys.end());
  CsvTable table(cols);
  // the best walk of each entry walked again (once: `again` keeps the entries walked before)
  const size_t walked = again.size();
  again.resize(run.rungs.size());
  runParallel(run.rungs.size() - walked, threads, [&](size_t j) {
    const size_t k = walked + j;
    const LadderRung& rung = run.rungs[k];
    const LadderEval& best = getRungBest(run, rung);
    again[k].u = best.u;
    evaluateCandidate(calcRungParams(printed, spec, rung.units[0].admitted, best.u), duration,
                      again[k]);
  });
  for (size_t k = 0; k < run.rungs.size(); ++k) {
    const LadderRung& rung = run.rungs[k];
    size_t walks = 0;
    for (const auto& t : rung.units) walks += t.evals.size();
    const int level = getLadderLevel(again[k].score);
    const auto m = [&](const char* name) {
      const auto it = std::find(kMeasures.begin(), kMeasures.end(), name);
      return again[k].measures[size_t(it - kMeasures.begin())];
    };
    std::vector<double> row = {
        double(k),
        double(&getDeparture(spec, rung.units[0].departure) - spec.departures.data()),
        double(walks),
        double(rung.units.size()),
        double(countStartsAtBest(run, rung)),
        rung.coverage.empty_radius,
        again[k].score,
        double(level),
        double(level >= 2),
        double(level >= 3),
        m("robust_frictions"),
        m("t_end_s"),
        m("speed_mps"),
        m("flight_percent"),
        m("slide_percent"),
        m("clearance_mm"),
        m("hops")};
    for (const auto& key : keys) row.push_back(getSetValue(sets[k], key));
    table.addRow(row);
    e.say(fmt::format(
        "without {}: best of {} walks scores {:.4f} in its search; {} s again: {} (C1 {}, C1p "
        "{})",
        rung.units[0].departure, walks, getRungBest(run, rung).score, duration,
        getLadderLevelName(level), level >= 2 ? "holds" : "fails", level >= 3 ? "holds" : "fails"));
  }
  e.writeTable("ladder/leave-one-out.csv", table);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, evaluations = 0, starts = 0, space_filling = -1, max_rungs = 100, only_rung = -1;
  std::string rung_dir, shard_text = "0/1", record_file;
  std::vector<std::string> merge;
  bool replay = false, resume = false, leave_one_out = false;
  return runExperiment(
      argc, argv, "ladder", "the faithfulness ladder: every claim at every rung and over walks",
      [&](CLI::App& app) {
        addRangeOption(app, "--threads", threads, "parallel walks", 1, 64);
        addRangeOption(app, "--evaluations", evaluations,
                       "walks per rung (0: the ladder file's search.evaluations)", 0, 1000000);
        addRangeOption(app, "--space-filling", space_filling,
                       "of them, the Latin hypercube's (-1: the ladder file's)", -1, 1000000);
        addRangeOption(app, "--starts", starts,
                       "CMA-ES starts per rung (0: the ladder file's search.starts)", 0, 10000);
        addRangeOption(app, "--max-rungs", max_rungs, "stop after this many rungs", 1, 100);
        app.add_option("--rung-dir", rung_dir,
                       "where the rungs' parameter files go (default: <data-dir>/params/ladder)");
        addRangeOption(app, "--rung", only_rung,
                       "search only this rung (with --shard or --merge; -1: every rung)", -1, 99);
        app.add_option("--shard", shard_text, "with --rung: search the units with index % n == i")
            ->capture_default_str();
        app.add_option("--merge", merge, "with --rung: join these parts of the rung's search")
            ->check(CLI::ExistingFile);
        app.add_flag("--replay", replay,
                     "rewrite every output from the record alone (no walk): checks that the "
                     "record is this search's");
        app.add_flag("--resume", resume,
                     "replay the record's rungs (or leave-one-out entries) and search on");
        app.add_flag("--leave-one-out", leave_one_out,
                     "the leave-one-out searches instead of the ladder ([leave_one_out])");
        app.add_option("--record", record_file,
                       "with --rung: the search of the rungs before it "
                       "(default: <data-dir>/ladder/ladder-search.csv)");
      },
      [&](Experiment& e) {
        const LadderSpec& base_spec = getLadder();
        LadderSpec spec = base_spec;
        LadderSearch& s = spec.search;
        LadderSearchOptions o;
        if (evaluations > 0) s.evaluations = evaluations;
        if (space_filling >= 0) s.space_filling = space_filling;
        if (starts > 0) s.starts = starts;
        if (e.quick) {
          s.space_filling = 8;
          s.starts = 2;
          s.evaluations = 16;
          s.eval_duration = 1.0;
          s.population = 2;
          o.lambda = 4;
          spec.leave_one_out.evaluations = 12;
          spec.leave_one_out.space_filling = 4;
          spec.leave_one_out.starts = 2;
          max_rungs = std::min(max_rungs, 3);
        }
        if (s.space_filling >= s.evaluations || s.starts > s.evaluations - s.space_filling)
          throw ParamError(fmt::format(
              "--evaluations {}, --space-filling {}, --starts {}: the Latin hypercube must "
              "leave at least one walk per CMA-ES start",
              s.evaluations, s.space_filling, s.starts));
        const MapShard shard = parseMapShard(shard_text);
        if (only_rung < 0 &&
            (!shard.whole() || !merge.empty() || (!record_file.empty() && !replay && !resume)))
          throw ParamError("--shard, --merge and --record need --rung R (or --replay, --resume)");
        if ((replay || resume) && (only_rung >= 0 || !merge.empty() || !shard.whole()))
          throw ParamError("--replay and --resume take every rung: no --rung, --shard or --merge");
        if (replay && resume) throw ParamError("--replay and --resume: give one of them");
        if (leave_one_out && (only_rung >= 0 || !merge.empty() || !shard.whole()))
          throw ParamError("--leave-one-out: no --rung, --shard or --merge");
        if (!merge.empty() && !shard.whole())
          throw ParamError("--merge and --shard: give one of them");
        if (only_rung >= max_rungs)
          throw ParamError(fmt::format("--rung {} is beyond --max-rungs {}", only_rung, max_rungs));
        if (formatParams(e.params, "") != formatParams(defaultParams(), ""))
          throw ParamError(
              "the rungs are written from data/params/paper.toml as built in; "
              "--params and --set must leave it unchanged");
        const fs::path dir =
            rung_dir.empty() ? e.data_dir / "params" / "ladder" : fs::path(rung_dir);
        // what the run reads is no output of it: a record and the parts it joins
        if (!record_file.empty()) declareRunInput(record_file, "--record");
        for (const auto& part : merge) declareRunInput(part, "--merge");
        if (!leave_one_out) ensureWritableDir(dir);
        ensureWritableDir(e.data_dir / "ladder");
        const auto t0 = std::chrono::steady_clock::now();
        const Params printed = calcPrintedParams(e.params, spec);
        const double eval_duration = s.eval_duration;
        // walks this run made (not taken from a journal or record)
        std::atomic<size_t> walked{0};
        // the Latin hypercube's batches walk on every thread; the CMA-ES units run `threads` at
        // a time, each walking its generation on one
        o.unit_threads = threads;
        const LadderEvaluate walk = [&](int, const LadderUnit& t, std::vector<LadderEval>& evals,
                                        size_t first) {
          walked += evals.size() - first;
          runParallel(evals.size() - first, t.start == 0 ? threads : 1, [&](size_t k) {
            LadderEval& ev = evals[first + k];
            evaluateCandidate(calcRungParams(printed, spec, t.admitted, ev.u), eval_duration, ev);
          });
        };
        o.say = [&](const std::string& text) { e.say(text); };
        const auto elapsed = [&] {
          return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        };
        LadderRun run;

        if (leave_one_out) {
          const fs::path record_path = record_file.empty()
                                           ? e.dataPath("ladder/leave-one-out-search.csv")
                                           : fs::path(record_file);
          const std::map<std::string, double> paper = getPaperValues(spec);
          const int entries = e.quick ? 2 : int(spec.departures.size());
          std::vector<LadderEval> again;  // each entry's best walk walked again
          if (replay) {                   // the record's entries, no walk
            const LadderRecord record = readRecord(record_path, nullptr);
            LadderSearchOptions quiet = o;
            quiet.say = nullptr;
            for (int k = 0; k < std::min(entries, record.getRungs()); ++k)
              searchLeaveOneOut(spec, run, k, paper, record.getEvaluator(spec), quiet);
          } else {
            Journal journal(e.dataPath("ladder/leave-one-out-search.journal.csv"), spec);
            LadderRecord held;
            if (resume)
              held = journal.resume(record_path);
            else
              journal.start();
            const LadderEvaluate evaluate = makeJournalEvaluator(spec, held, journal, walk);
            for (int k = 0; k < entries; ++k) {
              searchLeaveOneOut(spec, run, k, paper, evaluate, o);
              // every output after each entry: a run stopped later leaves the entries done
              writeLeaveOneOut(e, spec, printed, run, e.quick ? 1.0 : s.walk_duration, threads,
                               again);
              e.say(fmt::format(
                  "leave-one-out: {} of {} entries, {} walks ({} walked by this run), {:.0f} s "
                  "({:.0f} walks per hour)",
                  k + 1, entries, run.evals.size(), walked.load(), elapsed(),
                  3600.0 * double(walked.load()) / std::max(elapsed(), 1.0)));
            }
            journal.remove();
          }
          if (int(run.rungs.size()) < entries)
            e.say(
                fmt::format("--replay: {} holds {} of {} entries; `ladder --leave-one-out "
                            "--resume` searches the rest",
                            record_path.string(), run.rungs.size(), entries));
          if (replay)
            writeLeaveOneOut(e, spec, printed, run, e.quick ? 1.0 : s.walk_duration, threads,
                             again);
          return;
        }

        const fs::path record_path =
            record_file.empty() ? e.dataPath("ladder/ladder-search.csv") : fs::path(record_file);
        if (replay) {  // every rung of the record, no walk
          const LadderRecord record = readRecord(record_path, nullptr);
          LadderSearchOptions quiet = o;
          quiet.say = nullptr;
          while (int(run.rungs.size()) < record.getRungs() && !isLadderDone(spec, run))
            searchNextRung(spec, s, run, record.getEvaluator(spec), quiet);
          if (int(run.rungs.size()) != record.getRungs())
            throw ParamError(
                fmt::format("--replay: {} holds rungs 0..{}, the ladder ends "
                            "at rung {}",
                            record_path.string(), record.getRungs() - 1, run.rungs.size() - 1));
          e.say(fmt::format("replayed rungs 0..{} from {} ({} walks, none rerun)",
                            int(run.rungs.size()) - 1, record_path.string(), run.evals.size()));
          writeOutputs(e, spec, s, printed, run, dir, e.quick);
          return;
        }
        if (only_rung < 0) {  // every rung, the outputs rewritten after each
          // every walk goes to the journal as it is scored; --resume takes the walks it holds
          Journal journal(e.dataPath("ladder/ladder-search.journal.csv"), spec);
          LadderRecord held;
          if (resume) {
            held = journal.resume(record_path);
            e.say(
                fmt::format("resuming from {} (its walks are not rerun)", journal.path().string()));
          } else {
            journal.start();
          }
          const LadderEvaluate evaluate = makeJournalEvaluator(spec, held, journal, walk);
          while (int(run.rungs.size()) < max_rungs && !isLadderDone(spec, run) &&
                 !calcNextUnits(spec, s, run, o).empty()) {
            searchNextRung(spec, s, run, evaluate, o);
            writeOutputs(e, spec, s, printed, run, dir, e.quick);
            e.say(fmt::format(
                "ladder: {} rungs, {} walks ({} walked by this run), {:.0f} s ({:.0f} walks per "
                "hour)",
                run.rungs.size(), run.evals.size(), walked.load(), elapsed(),
                3600.0 * double(walked.load()) / std::max(elapsed(), 1.0)));
          }
          journal.remove();
          e.say(fmt::format("search: {} rungs, {} walks, {:.0f} s", run.rungs.size(),
                            run.evals.size(), elapsed()));
          return;
        }

        // one rung: replay the ones before it from the record
        if (only_rung > 0) {
          const fs::path& path = record_path;
          const LadderRecord record = readRecord(path, nullptr);
          if (record.getRungs() < only_rung)
            throw ParamError(
                fmt::format("--rung {}: {} holds rungs 0..{} only; rung {} comes first", only_rung,
                            path.string(), record.getRungs() - 1, record.getRungs()));
          LadderSearchOptions quiet = o;
          quiet.say = nullptr;
          for (int r = 0; r < only_rung; ++r) {
            if (isLadderDone(spec, run))
              throw ParamError(
                  fmt::format("--rung {}: the ladder ends at rung {}", only_rung, r - 1));
            searchNextRung(spec, s, run, record.getEvaluator(spec), quiet);
          }
          e.say(fmt::format("replayed rungs 0..{} from {} ({} walks, none rerun)", only_rung - 1,
                            path.string(), run.evals.size()));
        }
        if (isLadderDone(spec, run))
          throw ParamError(
              fmt::format("--rung {}: the ladder ends at rung {}", only_rung, only_rung - 1));
        const std::vector<LadderUnit> units = calcNextUnits(spec, s, run, o);
        if (merge.empty()) {  // a shard of the rung
          o.skip.assign(units.size(), true);
          size_t held = 0;
          for (size_t k = 0; k < units.size(); ++k)
            if (shard.holds(k)) o.skip[k] = false, ++held;
          const std::string part = fmt::format("ladder/ladder-search.rung-{}.part-{}-of-{}.csv",
                                               only_rung, shard.index, shard.count);
          if (held == 0) {
            e.say(fmt::format("rung {}: shard {}/{} holds none of its {} units", only_rung,
                              shard.index, shard.count, units.size()));
            LadderRun empty = run;
            empty.rungs.push_back({only_rung, units, 0, {}, {}});
            e.writeTable(part, calcLadderSearchTable(spec, empty, only_rung, kMeasures));
            return;
          }
          searchNextRung(spec, s, run, walk, o);
          e.writeTable(part, calcLadderSearchTable(spec, run, only_rung, kMeasures));
          e.say(
              fmt::format("rung {}: {} of {} units searched; merge the parts with `ladder "
                          "--rung {} --merge ...`",
                          only_rung, held, units.size(), only_rung));
          return;
        }
        // a merge: every unit once, replayed from the parts
        LadderRecord parts;
        bool first = true;
        for (const auto& f : merge) {
          const LadderRecord part = readRecord(f, &e);
          for (int r = 0; r < 100; ++r)
            if (r != only_rung && !part.getUnits(r).empty())
              throw ParamError(
                  fmt::format("--merge {}: it holds rung {}, not only rung {}", f, r, only_rung));
          if (first)
            parts = part, first = false;
          else
            parts.add(part);
        }
        const std::vector<int> have = parts.getUnits(only_rung);
        for (size_t k = 0; k < units.size(); ++k)
          if (std::find(have.begin(), have.end(), int(k)) == have.end())
            throw ParamError(fmt::format(
                "--merge: unit {} of rung {}'s {} is in no part (every shard i/n must be merged)",
                k, only_rung, units.size()));
        if (!have.empty() && have.back() >= int(units.size()))
          throw ParamError(fmt::format("--merge: the parts hold unit {} of rung {}, which has {}",
                                       have.back(), only_rung, units.size()));
        searchNextRung(spec, s, run, parts.getEvaluator(spec), o);
        e.say(fmt::format("merged {} parts of rung {}: {} units, {} walks", merge.size(), only_rung,
                          units.size(), run.evals.size()));
        writeOutputs(e, spec, s, printed, run, dir, e.quick);
        if (isLadderDone(spec, run) || int(run.rungs.size()) >= max_rungs)
          e.say("the ladder is complete");
        else
          e.say(fmt::format("next: `ladder --rung {} --shard i/n` for each i, then --merge",
                            only_rung + 1));
      });
}
