// The faithfulness ladder: from the paper's printed values to the planted walk, every claim
// judged at every rung and over a population of walks at each (src/ladder/ladder.hpp,
// data/params/ladder.toml).
//
// Search. Rung 0 admits no departure, rung 1 the ladder file's first, every later rung one more:
// each departure not yet admitted is tried with an equal share of the rung's budget, and the one
// whose best walk scores highest is kept. A try is a CMA-ES (src/optim/cmaes.hpp) in the rung's
// box [0, 1]^n, started from the previous rung's best (new keys at their printed values),
// restarted with twice the population (IPOP) from a seeded uniform point while budget remains;
// each candidate walks `eval_duration` s from standing and is scored by calcLadderScore
// (gait/criteria.hpp: fell < 1 < completed < 2 < walks as the paper says < 3 <= planted). The
// ladder stops at the first rung whose best walk is planted, or when no departure is left.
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
#include <random>
#include <regex>
#include <sstream>

#include "app/parallel.hpp"
#include "gait/criteria.hpp"
#include "harness.hpp"
#include "ladder/population.hpp"
#include "optim/cmaes.hpp"
#include "sim/walker.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

struct Eval {
  int rung = 0, trial = 0;  // the rung and the try within it
  std::vector<double> u;    // box coordinates
  double score = 0.0;
  std::vector<double> measures;  // kMeasures
};
const std::vector<std::string> kMeasures = {
    "t_end_s",       "speed_mps",    "flight_percent", "stances", "stride_period_s",
    "slide_percent", "clearance_mm", "hops",           "scuffs",  "drift_percent"};

std::vector<double> calcMeasures(const WalkResult& r) {
  const auto& g = r.gait;
  const auto& f = g.footfall;
  return {r.t_end,
          g.speed_mps,
          100 * g.flight_fraction,
          double(f.stances),
          g.stride_period_s,
          f.stride_length > 0 ? 100 * f.slide_p90 / f.stride_length : NAN,
          1000 * f.clearance_p10,
          double(f.hops),
          double(f.scuffs),
          g.half_distance_m > 0 ? 100 * g.half_drift_m / g.half_distance_m : NAN};
}

const char* levelName(int level) {
  static const char* names[] = {"falls", "completes", "walks as the paper says", "planted"};
  return names[std::clamp(level, 0, 3)];
}

// a try: one departure's CMA-ES (with restarts) on a rung's box
struct Trial {
  std::string departure;  // "" at rung 0
  std::vector<std::string> admitted;
  uint64_t seed = 0;
  int budget = 0;
  int restarts = 0;
  std::vector<size_t> evals;  // indices into the run's evaluations
  size_t best = 0;            // index into the evaluations
};

struct Rung {
  int index = 0;
  std::vector<Trial> trials;
  size_t chosen = 0;  // trial
  std::string file;   // the rung's parameter file (name)
};

// the value of a key in `sets` ("key=value"), NaN when absent
double getSetValue(const std::vector<std::string>& sets, const std::string& key) {
  for (const auto& s : sets)
    if (s.rfind(key + "=", 0) == 0) return std::stod(s.substr(key.size() + 1));
  return NAN;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, evaluations = 0, max_rungs = 100;
  std::string rung_dir;
  return runExperiment(
      argc, argv, "ladder", "the faithfulness ladder: every claim at every rung and over walks",
      [&](CLI::App& app) {
        addRangeOption(app, "--threads", threads, "parallel walks", 1, 64);
        addRangeOption(app, "--evaluations", evaluations,
                       "walks per rung (0: the ladder file's search.evaluations)", 0, 1000000);
        addRangeOption(app, "--max-rungs", max_rungs, "stop after this many rungs", 1, 100);
        app.add_option("--rung-dir", rung_dir,
                       "where the rungs' parameter files go (default: <data-dir>/params/ladder)");
      },
      [&](Experiment& e) {
        const LadderSpec& spec = getLadder();
        LadderSearch s = spec.search;
        if (evaluations > 0) s.evaluations = evaluations;
        int lambda = 0;
        if (e.quick) {
          s.evaluations = 8;
          s.eval_duration = 1.0;
          s.population = 2;
          lambda = 4;
          max_rungs = std::min(max_rungs, 3);
        }
        if (formatParams(e.params, "") != formatParams(defaultParams(), ""))
          throw ParamError(
              "ladder: the rungs are written from data/params/paper.toml as built in; "
              "--params and --set must leave it unchanged");
        const fs::path dir =
            rung_dir.empty() ? e.data_dir / "params" / "ladder" : fs::path(rung_dir);
        ensureWritableDir(dir);
        ensureWritableDir(e.data_dir / "ladder");
        const auto t0 = std::chrono::steady_clock::now();
        const Params printed = calcPrintedParams(e.params, spec);

        std::vector<Eval> evals;
        std::vector<Rung> rungs;
        std::vector<std::string> admitted;
        std::map<std::string, double> start;  // the previous rung's best, by key (box units)
        for (int r = 0; r < max_rungs; ++r) {
          std::vector<std::string> tries;
          if (r == 1) {
            for (const auto& d : spec.departures)
              if (d.first) tries.push_back(d.id);
          } else if (r > 1) {
            for (const auto& d : spec.departures)
              if (!d.first && std::find(admitted.begin(), admitted.end(), d.id) == admitted.end())
                tries.push_back(d.id);
          } else {
            tries.push_back("");
          }
          if (tries.empty()) break;
          Rung rung;
          rung.index = r;
          for (size_t j = 0; j < tries.size(); ++j) {
            Trial t;
            t.departure = tries[j];
            t.admitted = admitted;
            if (!t.departure.empty()) t.admitted.push_back(t.departure);
            t.seed = s.seed + 1000 * uint64_t(r) + j;
            const std::vector<SearchKey> box = calcRungBox(spec, t.admitted);
            const int n = int(box.size());
            // at least one generation of CMA-ES's default population 4 + 3 ln n
            const int generation = lambda > 0 ? lambda : 4 + int(std::floor(3 * std::log(n)));
            t.budget = std::max(generation, s.evaluations / int(tries.size()));
            Eigen::VectorXd x0(n), lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Ones(n);
            for (int i = 0; i < n; ++i) {
              const auto it = start.find(box[i].key);
              const double printed_value = getSetValue(spec.printed, box[i].key);
              x0[i] = it != start.end()              ? it->second
                      : std::isfinite(printed_value) ? calcBoxCoordinate(box[i], printed_value)
                                                     : 0.5;
            }
            std::mt19937_64 restart_rng(t.seed);
            int used = 0, pop = lambda;
            double best_score = -1;
            while (used < t.budget) {
              CmaesOptions o;
              o.sigma0 = s.sigma0;
              o.seed = t.seed + 7919 * uint64_t(t.restarts);
              o.max_evaluations = t.budget - used;
              o.lambda = pop;
              Cmaes cm(x0, lo, hi, o);
              if (cm.isDone()) break;  // the rest of the budget is smaller than a generation
              while (!cm.isDone()) {
                const std::vector<Eigen::VectorXd>& cands = cm.ask();
                const size_t first = evals.size();
                for (const auto& c : cands) {
                  Eval ev;
                  ev.rung = r;
                  ev.trial = int(j);
                  ev.u.assign(c.data(), c.data() + c.size());
                  evals.push_back(std::move(ev));
                }
                runParallel(cands.size(), threads, [&](size_t k) {
                  Eval& ev = evals[first + k];
                  const WalkResult res =
                      runGaitWalk(calcRungParams(printed, spec, t.admitted, ev.u), s.eval_duration);
                  ev.score = calcLadderScore(res.gait, res.outcome == Outcome::kCompleted,
                                             res.t_end, s.eval_duration, printed.criteria);
                  ev.measures = calcMeasures(res);
                });
                std::vector<double> f;
                for (size_t k = first; k < evals.size(); ++k) {
                  f.push_back(-evals[k].score);
                  t.evals.push_back(k);
                  if (evals[k].score > best_score) best_score = evals[k].score, t.best = k;
                }
                cm.tell(f);
                used += int(cands.size());
                if (cm.getGeneration() % 5 == 0 || cm.isDone())
                  e.say(fmt::format("rung {}{}: {}/{} walks, best score {:.4f} ({})", r,
                                    t.departure.empty() ? "" : ", try " + t.departure, used,
                                    t.budget, best_score, levelName(getLadderLevel(best_score))));
              }
              if (used >= t.budget || cm.getStopReason() == "max_evaluations") break;
              // restart: twice the population from a seeded uniform point (IPOP)
              ++t.restarts;
              pop = 2 * cm.getLambda();
              for (int i = 0; i < n; ++i) x0[i] = double(restart_rng() >> 11) * 0x1.0p-53;
              e.say(fmt::format("rung {}: restart {} ({}), population {}", r, t.restarts,
                                cm.getStopReason(), pop));
            }
            rung.trials.push_back(std::move(t));
          }
          // the try whose best scores highest (ties: the ladder file's order)
          for (size_t j = 1; j < rung.trials.size(); ++j)
            if (evals[rung.trials[j].best].score > evals[rung.trials[rung.chosen].best].score)
              rung.chosen = j;
          const Trial& t = rung.trials[rung.chosen];
          admitted = t.admitted;
          const std::vector<SearchKey> box = calcRungBox(spec, admitted);
          start.clear();
          for (size_t i = 0; i < box.size(); ++i) start[box[i].key] = evals[t.best].u[i];
          const double best = evals[t.best].score;
          e.say(fmt::format("rung {}: {} (score {:.4f}, {})", r,
                            admitted.empty()
                                ? std::string("no departure")
                                : "departures " + fmt::format("{}", fmt::join(admitted, ", ")),
                            best, levelName(getLadderLevel(best))));
          rungs.push_back(std::move(rung));
          if (getLadderLevel(best) >= 3) break;
        }
        const double search_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        // every candidate: the union of the rungs' keys as columns (empty where not searched)
        std::vector<std::string> keys;
        for (const auto& rung : rungs)
          for (const auto& t : rung.trials)
            for (const auto& k : calcRungBox(spec, t.admitted))
              if (std::find(keys.begin(), keys.end(), k.key) == keys.end()) keys.push_back(k.key);
        std::vector<std::string> cols = {"rung", "try", "evaluation", "score", "level"};
        cols.insert(cols.end(), kMeasures.begin(), kMeasures.end());
        cols.insert(cols.end(), keys.begin(), keys.end());
        CsvTable search(cols);
        for (const auto& rung : rungs)
          for (size_t j = 0; j < rung.trials.size(); ++j) {
            const Trial& t = rung.trials[j];
            const std::vector<SearchKey> box = calcRungBox(spec, t.admitted);
            for (size_t k = 0; k < t.evals.size(); ++k) {
              const Eval& ev = evals[t.evals[k]];
              std::vector<double> row = {double(rung.index), double(j), double(k), ev.score,
                                         double(getLadderLevel(ev.score))};
              row.insert(row.end(), ev.measures.begin(), ev.measures.end());
              for (const auto& key : keys) {
                double v = NAN;
                for (size_t i = 0; i < box.size(); ++i)
                  if (box[i].key == key) v = calcBoxValue(box[i], ev.u[i]);
                row.push_back(v);
              }
              search.addRow(row);
            }
          }
        e.writeTable("ladder/ladder-search.csv", search);

        // each rung as a full parameter file: paper.toml with its values and their notes
        CsvTable rung_table({"rung", "departures", "try", "departure", "seed", "walks", "restarts",
                             "best_score", "level", "chosen"});
        for (auto& rung : rungs) {
          const Trial& t = rung.trials[rung.chosen];
          const Eval& best = evals[t.best];
          const std::vector<std::string> sets = calcRungSets(printed, spec, t.admitted, best.u);
          const std::vector<SearchKey> box = calcRungBox(spec, t.admitted);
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
              note[k.key] =
                  fmt::format("departure {}: ladder rung {} (seed {})", id, rung.index, t.seed);
            for (const auto& set : d.sets) note[set.substr(0, set.find('='))] = "departure " + id;
          }
          if (note.count("init.hip_pitch_deg") &&
              note["init.hip_pitch_deg"].rfind("departure", 0) == 0)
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
          const std::string name =
              rung.index == 0 ? "as-printed" : getDeparture(spec, t.departure).name;
          rung.file = fmt::format("{}-{}.toml", rung.index, name);
          const std::string run = fmt::format(
              "rung {} of the faithfulness ladder (experiments/ladder.cpp, "
              "data/params/ladder.toml): "
              "departures {}; seed {}, {} walks of {} s in {} tries, best score {:.4f} ({})",
              rung.index,
              t.admitted.empty() ? std::string("none")
                                 : fmt::format("{}", fmt::join(t.admitted, ", ")),
              t.seed, t.evals.size(), s.eval_duration, rung.trials.size(), best.score,
              levelName(getLadderLevel(best.score)));
          std::string text = updateParamText(std::string(getPaperToml()), updates);
          text = replaceMarkedLine(text, "# search_walk:", "# ladder: " + run);
          std::string header;  // the provenance as comment lines
          std::istringstream prov(e.provenance.header(dir / rung.file));
          for (std::string line; std::getline(prov, line);) header += "# " + line + "\n";
          writeTextFile(dir / rung.file, header + text);
          e.say("wrote " + (dir / rung.file).string() + ": " + run);
          for (size_t j = 0; j < rung.trials.size(); ++j) {
            const Trial& tj = rung.trials[j];
            rung_table.addRow({double(rung.index), double(tj.admitted.size()), double(j),
                               tj.departure.empty() ? NAN
                                                    : double(&getDeparture(spec, tj.departure) -
                                                             spec.departures.data()),
                               double(tj.seed), double(tj.evals.size()), double(tj.restarts),
                               evals[tj.best].score, double(getLadderLevel(evals[tj.best].score)),
                               double(j == rung.chosen)});
          }
        }
        e.writeTable("ladder/ladder-rungs.csv", rung_table);
        // rung files of an earlier, longer run are not this ladder's
        const std::regex rung_name(R"(([0-9]+)-[A-Za-z0-9_.-]+\.toml)");
        for (const auto& entry : fs::directory_iterator(dir)) {
          const std::string f = entry.path().filename().string();
          const bool ours =
              std::any_of(rungs.begin(), rungs.end(), [&](const Rung& r) { return r.file == f; });
          if (std::regex_match(f, rung_name) && !ours) {
            fs::remove(entry.path());
            e.say("removed " + entry.path().string() + " (a rung of an earlier run)");
          }
        }
        e.say(fmt::format("search: {} rungs, {} walks, {:.0f} s", rungs.size(), evals.size(),
                          search_s));

        // the populations: the best distinct walks of each rung's chosen try that walk as the
        // paper says (the planted ones among them first); each member as the overrides of its
        // rung file
        std::vector<std::vector<std::string>> member_sets;
        std::vector<std::vector<double>> member_info;  // rung, member, evaluation, score, level
        for (size_t r = 0; r < rungs.size(); ++r) {
          const Trial& t = rungs[r].trials[rungs[r].chosen];
          std::vector<LadderCandidate> cands;
          for (size_t k : t.evals) cands.push_back({evals[k].score, evals[k].u});
          const int level = getLadderLevel(evals[t.best].score);
          // (--quick: the best few whatever their level, so that the judgement's path runs)
          const std::vector<size_t> chosen =
              selectPopulation(cands, s.population, s.distinct, e.quick ? 0 : 2);
          e.say(fmt::format("rung {}: a population of {} distinct walks ({}; {} asked)", r,
                            chosen.size(), levelName(level), s.population));
          for (size_t m = 0; m < chosen.size(); ++m) {
            const Eval& ev = evals[t.evals[chosen[m]]];
            member_sets.push_back(calcRungSets(printed, spec, t.admitted, ev.u));
            member_info.push_back({double(r), double(m), double(chosen[m]), ev.score,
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

        // best score so far against walks, one line per rung (its chosen try)
        std::string plots;
        for (size_t r = 0; r < rungs.size(); ++r)
          plots += fmt::format(
              "{}{} using \"evaluation\":(column(\"rung\") == {} && "
              "column(\"try\") == {} ? column(\"score\") : 1/0) with points "
              "ls {} pt 7 ps 0.4 title {}",
              r ? ", " : "", gpQuote(e.dataPath("ladder/ladder-search.csv")), r, rungs[r].chosen,
              r + 1, gpQuote(rungs[r].file));
        e.render({"ladder-search",
                  "set xlabel 'walk of the rung (its chosen try)'\nset ylabel 'ladder score'\n"
                  "set label 1 '< 1: fell; 1-2: completes; 2-3: walks as the paper says; >= 3: "
                  "planted' at graph 0.02, graph 0.95 font ',9'\nset yrange [0:4.2]\n"
                  "set key bottom right\nplot " +
                      plots + "\n",
                  7.0, 4.0});
      });
}
