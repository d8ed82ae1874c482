// The faithfulness ladder: from the paper's printed values to the planted walk, every claim
// judged at every rung and over a population of walks at each (src/ladder/ladder.hpp,
// data/params/ladder.toml).
//
//   ladder [--threads N] [--evaluations N] [--starts N] [--max-rungs N] [--rung-dir DIR]
//          [--rung R [--shard i/n | --merge PART.csv ...] [--record FILE]
//          [--rung-evaluations N] [--rung-starts N]] [--replay] [common flags]
//
// Search (src/ladder/search.hpp). Rung 0 admits no departure, rung 1 the ladder file's first,
// every later rung one more: each departure not yet admitted is tried with an equal share of the
// rung's budget, and the one whose best walk scores highest is kept. A try is search.starts
// CMA-ES units in the rung's box [0, 1]^n (start 0 from the previous rung's best), each
// restarted with twice the population (IPOP) while its budget lasts; each candidate walks
// `eval_duration` s from standing and is scored by calcLadderScore (gait/criteria.hpp: fell < 1
// < completed < 2 < walks as the paper says < 3 <= planted). The ladder stops at the first rung
// whose best walk is planted, or when no departure is left. Every output is rewritten after each
// rung, so the rungs found so far are there while the next one is searched.
//
// Over machines (experiments/ladder-shards.sh): `--rung R --shard i/n` replays rungs 0..R-1
// from the record (ladder-search.csv: the search is a function of its scores, so no walk is
// rerun) and searches the units of rung R with index % n == i into
// ladder/ladder-search.rung-R.part-i-of-n.csv; `--rung R --merge PARTS` checks every unit of
// rung R is there once, from this version, and that replaying the parts gives the coordinates
// they hold, then writes every output as one run would after rung R, and says whether a rung
// R + 1 follows. The bytes of the data files are those of one run.
//
// Population. The population of a rung is the `population` best distinct candidates of its
// chosen try that walk as the paper says (ladder level >= 2, the planted ones first by their
// score; ladder/population.hpp): fewer where the search found fewer.
// experiments/ladder_claims.cpp judges every rung and every population walk on every claim.
//
// data/params/ladder/<r>-<name>.toml   each rung as a full parameter file (`--rung-dir`); a rung
//                                      file of an earlier run beyond this run's rungs is removed
// data/ladder/ladder-search.csv        every candidate: rung, try, score, level, gait, values
// data/ladder/ladder-rungs.csv         each try of each rung: its departure, seed, walks, best
//                                      score and level, and whether the rung chose it
// data/ladder/ladder-population.csv    each population walk: rung, member, its candidate,
//                                      score, level, and its values (file units) over its rung file
// figures/ladder-search.pdf|png        every candidate's score, one colour per rung

#include "ladder/ladder.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <map>
#include <regex>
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
    "t_end_s",       "speed_mps",    "flight_percent", "stances", "stride_period_s",
    "slide_percent", "clearance_mm", "hops",           "scuffs",  "drift_percent"};

std::vector<double> calcMeasures(const WalkResult& r) {
  return calcWalkMeasures(kMeasures, {r.gait, r.t_end, r.outcome == Outcome::kCompleted});
}

// a search table (the record or a part) as a record; a part's sidecar must name this version,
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

// the rung files, the search and rung tables, the populations and the figure, for every rung of
// `run` (rung files of other rungs in `dir` are removed: an earlier run's)
void writeOutputs(const Experiment& e, const LadderSpec& spec, const LadderSearch& s,
                  const Params& printed, const LadderRun& run, const fs::path& dir, bool quick) {
  e.writeTable("ladder/ladder-search.csv", calcLadderSearchTable(spec, run, -1, kMeasures));

  // each rung as a full parameter file: paper.toml with its values and their notes
  CsvTable rung_table({"rung", "departures", "try", "departure", "seed", "walks", "restarts",
                       "best_score", "level", "chosen"});
  std::vector<std::string> files;
  for (const auto& rung : run.rungs) {
    const LadderUnit& t = rung.units[rung.chosen];
    const LadderEval& best = run.evals[t.best];
    const std::vector<std::string> sets = calcRungSets(printed, spec, t.admitted, best.u);
    // the note of each key: printed, chosen (omitted) or the departure that frees it
    std::map<std::string, std::string> note;
    for (const auto& set : spec.printed)
      note[set.substr(0, set.find('='))] =
          "as printed (ladder rung " + std::to_string(rung.index) + ")";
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
    std::vector<ParamUpdate> updates;
    std::vector<std::string> all_sets = spec.printed;
    all_sets.insert(all_sets.end(), sets.begin(), sets.end());
    std::map<std::string, std::string> value;
    std::vector<std::string> order;
    for (const auto& set : all_sets) {
      const std::string key = set.substr(0, set.find('='));
      if (!value.count(key)) order.push_back(key);
      value[key] = set.substr(set.find('=') + 1);
    }
    for (const auto& key : order) updates.push_back({key, value[key], note[key]});
    const std::string name = rung.index == 0 ? "as-printed" : getDeparture(spec, t.departure).name;
    const std::string file = fmt::format("{}-{}.toml", rung.index, name);
    files.push_back(file);
    int starts = 0;  // the units of the rung's first try
    while (starts < int(rung.units.size()) &&
           rung.units[starts].departure == rung.units[0].departure)
      ++starts;
    const std::string tries =
        starts > 1 ? fmt::format("{} units ({} starts per try)", rung.units.size(), starts)
                   : fmt::format("{} tries", rung.units.size());
    const std::string line = fmt::format(
        "rung {} of the faithfulness ladder (experiments/ladder.cpp, data/params/ladder.toml): "
        "departures {}; seed {}, {} walks of {} s in {}, best score {:.4f} ({})",
        rung.index,
        t.admitted.empty() ? std::string("none") : fmt::format("{}", fmt::join(t.admitted, ", ")),
        t.seed, t.evals.size(), s.eval_duration, tries, best.score,
        getLadderLevelName(getLadderLevel(best.score)));
    std::string text = updateParamText(std::string(getPaperToml()), updates);
    text = replaceMarkedLine(text, "# search_walk:", "# ladder: " + line);
    std::string header;  // the provenance as comment lines
    std::istringstream prov(e.provenance.header(dir / file));
    for (std::string l; std::getline(prov, l);) header += "# " + l + "\n";
    writeTextFile(dir / file, header + text);
    e.say("wrote " + (dir / file).string() + ": " + line);
    for (size_t j = 0; j < rung.units.size(); ++j) {
      const LadderUnit& tj = rung.units[j];
      rung_table.addRow({double(rung.index), double(tj.admitted.size()), double(j),
                         tj.departure.empty()
                             ? NAN
                             : double(&getDeparture(spec, tj.departure) - spec.departures.data()),
                         double(tj.seed), double(tj.evals.size()), double(tj.restarts),
                         tj.evals.empty() ? NAN : run.evals[tj.best].score,
                         tj.evals.empty() ? NAN : double(getLadderLevel(run.evals[tj.best].score)),
                         double(j == rung.chosen)});
    }
  }
  e.writeTable("ladder/ladder-rungs.csv", rung_table);
  // rung files of an earlier, longer run are not this ladder's
  const std::regex rung_name(R"(([0-9]+)-[A-Za-z0-9_.-]+\.toml)");
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, rung_name) && std::find(files.begin(), files.end(), f) == files.end()) {
      fs::remove(entry.path());
      e.say("removed " + entry.path().string() + " (a rung of an earlier run)");
    }
  }

  // the populations: the best distinct walks of each rung's chosen departure that walk as the
  // paper says (the planted ones among them first); each member as the overrides of its rung
  // file
  std::vector<std::vector<std::string>> member_sets;
  std::vector<std::vector<double>> member_info;  // rung, member, evaluation, score, level
  for (const auto& rung : run.rungs) {
    const LadderUnit& t = rung.units[rung.chosen];
    const std::vector<size_t> pool = getChosenCandidates(rung);
    std::vector<LadderCandidate> cands;
    for (size_t k : pool) cands.push_back({run.evals[k].score, run.evals[k].u});
    const int level = getLadderLevel(run.evals[t.best].score);
    // (--quick: the best few whatever their level, so that the judgement's path runs)
    const std::vector<size_t> chosen =
        selectPopulation(cands, s.population, s.distinct, quick ? 0 : 2);
    e.say(fmt::format("rung {}: a population of {} distinct walks ({}; {} asked)", rung.index,
                      chosen.size(), getLadderLevelName(level), s.population));
    for (size_t m = 0; m < chosen.size(); ++m) {
      const LadderEval& ev = run.evals[pool[chosen[m]]];
      member_sets.push_back(calcRungSets(printed, spec, t.admitted, ev.u));
      member_info.push_back({double(rung.index), double(m), double(chosen[m]), ev.score,
                             double(getLadderLevel(ev.score))});
    }
  }
  std::vector<std::string> member_keys;
  for (const auto& sets : member_sets)
    for (const auto& set : sets) {
      const std::string key = set.substr(0, set.find('='));
      if (std::find(member_keys.begin(), member_keys.end(), key) == member_keys.end())
        member_keys.push_back(key);
    }
  std::vector<std::string> mcols = {"rung", "member", "evaluation", "score", "level"};
  mcols.insert(mcols.end(), member_keys.begin(), member_keys.end());
  CsvTable members(mcols);
  for (size_t m = 0; m < member_sets.size(); ++m) {
    std::vector<double> row = member_info[m];
    for (const auto& key : member_keys) row.push_back(getSetValue(member_sets[m], key));
    members.addRow(row);
  }
  e.writeTable("ladder/ladder-population.csv", members);

  // every candidate's score against its walk, one colour per rung (its chosen try)
  std::string plots;
  for (size_t r = 0; r < run.rungs.size(); ++r)
    plots += fmt::format(
        "{}{} using \"evaluation\":(column(\"rung\") == {} && "
        "column(\"try\") == {} ? column(\"score\") : 1/0) with points "
        "ls {} pt 7 ps 0.4 title {}",
        r ? ", " : "", gpQuote(e.dataPath("ladder/ladder-search.csv")), r, run.rungs[r].chosen,
        r + 1, gpQuote(files[r]));
  e.render({"ladder-search",
            "set xlabel 'walk of the rung (its chosen try)'\nset ylabel 'ladder score'\n"
            "set label 1 '< 1: fell; 1-2: completes; 2-3: walks as the paper says; >= 3: "
            "planted' at graph 0.02, graph 0.95 font ',9'\nset yrange [0:4.2]\n"
            "set key bottom right\nplot " +
                plots + "\n",
            7.0, 4.0});
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, evaluations = 0, starts = 0, max_rungs = 100, only_rung = -1;
  int rung_evaluations = 0, rung_starts = 0;
  std::string rung_dir, shard_text = "0/1", record_file;
  std::vector<std::string> merge;
  bool replay = false;
  return runExperiment(
      argc, argv, "ladder", "the faithfulness ladder: every claim at every rung and over walks",
      [&](CLI::App& app) {
        addRangeOption(app, "--threads", threads, "parallel walks", 1, 64);
        addRangeOption(app, "--evaluations", evaluations,
                       "walks per rung (0: the ladder file's search.evaluations)", 0, 1000000);
        addRangeOption(app, "--starts", starts,
                       "CMA-ES starts per try (0: the ladder file's search.starts)", 0, 10000);
        addRangeOption(app, "--rung-evaluations", rung_evaluations,
                       "with --rung R: walks of rung R only (0: as every rung's)", 0, 1000000);
        addRangeOption(app, "--rung-starts", rung_starts,
                       "with --rung R: starts per try of rung R only (0: as every rung's)", 0,
                       10000);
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
        app.add_option("--record", record_file,
                       "with --rung: the search of the rungs before it "
                       "(default: <data-dir>/ladder/ladder-search.csv)");
      },
      [&](Experiment& e) {
        const LadderSpec& spec = getLadder();
        // every rung's search: the ladder file's with --evaluations and --starts (and --quick's);
        // with --rung R, rung R's may differ by --rung-evaluations and --rung-starts (a budget
        // check: the rungs before R replayed as every rung's search made them)
        const auto settle = [&](LadderSearch& s, LadderSearchOptions& o) {
          o.starts = s.starts;
          if (e.quick) {
            s.evaluations = 8 * s.starts;
            s.eval_duration = 1.0;
            s.population = 2;
            o.lambda = 4;
          }
        };
        LadderSearch base = spec.search, s = spec.search;
        LadderSearchOptions base_o, o;
        if (evaluations > 0) base.evaluations = s.evaluations = evaluations;
        if (starts > 0) base.starts = s.starts = starts;
        if (rung_evaluations > 0) s.evaluations = rung_evaluations;
        if (rung_starts > 0) s.starts = rung_starts;
        if (only_rung < 0 && (rung_evaluations > 0 || rung_starts > 0))
          throw ParamError("--rung-evaluations and --rung-starts need --rung R");
        settle(base, base_o);
        settle(s, o);
        if (e.quick) max_rungs = std::min(max_rungs, 3);
        const MapShard shard = parseMapShard(shard_text);
        if (only_rung < 0 &&
            (!shard.whole() || !merge.empty() || (!record_file.empty() && !replay)))
          throw ParamError("--shard, --merge and --record need --rung R (or --replay)");
        if (replay && (only_rung >= 0 || !merge.empty() || !shard.whole()))
          throw ParamError("--replay replays every rung: no --rung, --shard or --merge");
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
        ensureWritableDir(dir);
        ensureWritableDir(e.data_dir / "ladder");
        const auto t0 = std::chrono::steady_clock::now();
        const Params printed = calcPrintedParams(e.params, spec);

        const LadderEvaluate walk = [&](int, const LadderUnit& t, std::vector<LadderEval>& evals,
                                        size_t first) {
          runParallel(evals.size() - first, threads, [&](size_t k) {
            LadderEval& ev = evals[first + k];
            const Params rp = calcRungParams(printed, spec, t.admitted, ev.u);
            const WalkResult res = runGaitWalk(rp, s.eval_duration);
            ev.score = calcLadderScore(res.gait, res.outcome == Outcome::kCompleted, res.t_end,
                                       s.eval_duration, calcJudgingCriteria(rp));
            ev.measures = calcMeasures(res);
          });
        };
        o.say = [&](const std::string& text) { e.say(text); };
        LadderRun run;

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
                            run.rungs.size() - 1, record_path.string(), run.evals.size()));
          writeOutputs(e, spec, s, printed, run, dir, e.quick);
          return;
        }
        if (only_rung < 0) {  // every rung, the outputs rewritten after each
          while (int(run.rungs.size()) < max_rungs && !isLadderDone(spec, run) &&
                 !calcNextUnits(spec, s, run, o).empty()) {
            searchNextRung(spec, s, run, walk, o);
            writeOutputs(e, spec, s, printed, run, dir, e.quick);
          }
          const double search_s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          e.say(fmt::format("search: {} rungs, {} walks, {:.0f} s", run.rungs.size(),
                            run.evals.size(), search_s));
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
          LadderSearchOptions quiet = base_o;
          for (int r = 0; r < only_rung; ++r) {
            if (isLadderDone(spec, run))
              throw ParamError(
                  fmt::format("--rung {}: the ladder ends at rung {}", only_rung, r - 1));
            searchNextRung(spec, base, run, record.getEvaluator(spec), quiet);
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
            empty.rungs.push_back({only_rung, units, 0});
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
