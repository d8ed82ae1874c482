#include "ladder/search.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>

#include "files/output.hpp"
#include "gait/criteria.hpp"
#include "optim/cmaes.hpp"
#include "util/parallel.hpp"
#include "util/random.hpp"

namespace cpgwalk {

namespace {

// a uniform point of [0, 1)^n from rng (the same draws as CMA-ES's uniforms)
Eigen::VectorXd drawUniformPoint(RandomEngine& rng, int n) {
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = drawUniform(rng);
  return x;
}

void say(const LadderSearchOptions& o, const std::string& text) {
  if (o.say) o.say(text);
}

constexpr int kSampleBatch = 64;        // Latin hypercube walks per call of the evaluator
constexpr int kCoverageProbes = 20000;  // probe points of the largest empty ball

std::string unitLabel(int rung, const LadderUnit& t, bool leave_one_out) {
  const std::string what =
      leave_one_out ? fmt::format("without {}", t.departure) : fmt::format("rung {}", rung);
  return t.start == 0 ? what + ", space-filling sample"
                      : fmt::format("{}, start {}", what, t.start);
}

// appends candidates at `points` to run.evals as unit k's, scores them, updates t's best
void evaluatePoints(int rung, int k, LadderUnit& t, const std::vector<Eigen::VectorXd>& points,
                    LadderRun& run, const LadderEvaluate& evaluate) {
  const size_t first = run.evals.size();
  for (const auto& x : points) {
    LadderEval ev;
    ev.rung = rung;
    ev.unit = k;
    ev.u.assign(x.data(), x.data() + x.size());
    run.evals.push_back(std::move(ev));
  }
  evaluate(rung, t, run.evals, first);
  for (size_t i = first; i < run.evals.size(); ++i) {
    if (t.evals.empty() || run.evals[i].score > run.evals[t.best].score) t.best = i;
    t.evals.push_back(i);
  }
}

// unit 0: the Latin hypercube, in batches
void sampleUnit(int rung, int k, LadderUnit& t, int n, LadderRun& run,
                const LadderEvaluate& evaluate, const LadderSearchOptions& o, bool loo) {
  const std::vector<BoxPoint> pts = calcLatinHypercube(t.budget, n, t.seed);
  for (size_t i = 0; i < pts.size(); i += kSampleBatch) {
    std::vector<Eigen::VectorXd> batch;
    for (size_t j = i; j < std::min(pts.size(), i + kSampleBatch); ++j)
      batch.push_back(Eigen::Map<const Eigen::VectorXd>(pts[j].data(), n));
    evaluatePoints(rung, k, t, batch, run, evaluate);
    const double best = run.evals[t.best].score;
    say(o, fmt::format("{}: {}/{} walks, best score {:.4f} ({})", unitLabel(rung, t, loo),
                       t.evals.size(), t.budget, best, getLadderLevelName(getLadderLevel(best))));
  }
}

// a CMA-ES unit with IPOP restarts from x0 (start 1) or a uniform point of its seed
void searchUnit(const LadderSearch& s, int rung, int k, LadderUnit& t, Eigen::VectorXd x0,
                LadderRun& run, const LadderEvaluate& evaluate, const LadderSearchOptions& o,
                bool loo) {
  const int n = int(x0.size());
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Ones(n);
  RandomEngine restart_rng(t.seed);
  if (t.start > 1) x0 = drawUniformPoint(restart_rng, n);
  int used = 0, pop = o.lambda;
  const std::string label = unitLabel(rung, t, loo);
  while (used < t.budget) {
    CmaesOptions c;
    // the first start's first run may search locally around its warm start
    c.sigma0 = t.start == 1 && t.restarts == 0 && s.warm_sigma0 > 0 ? s.warm_sigma0 : s.sigma0;
    c.seed = t.seed + 7919 * uint64_t(t.restarts);
    c.max_evaluations = t.budget - used;
    c.lambda = pop;
    Cmaes cm(x0, lo, hi, c);
    if (cm.isDone()) break;  // the rest of the budget is smaller than a generation
    while (!cm.isDone()) {
      const std::vector<Eigen::VectorXd>& cands = cm.ask();
      const size_t first = run.evals.size();
      evaluatePoints(rung, k, t, cands, run, evaluate);
      std::vector<double> f;
      for (size_t i = first; i < run.evals.size(); ++i) f.push_back(-run.evals[i].score);
      cm.tell(f);
      used += int(cands.size());
      if (cm.getGeneration() % 5 == 0 || cm.isDone()) {
        const double best = run.evals[t.best].score;
        say(o, fmt::format("{}: {}/{} walks, best score {:.4f} ({})", label, used, t.budget, best,
                           getLadderLevelName(getLadderLevel(best))));
      }
    }
    if (used >= t.budget || cm.getStopReason() == "max_evaluations") break;
    // restart: twice the population from a uniform point (IPOP)
    ++t.restarts;
    pop = 2 * cm.getLambda();
    x0 = drawUniformPoint(restart_rng, n);
    say(o, fmt::format("{}: restart {} ({}), population {}", label, t.restarts, cm.getStopReason(),
                       pop));
  }
}

// the units of one search: unit 0 the Latin hypercube (when space_filling > 0), then `starts`
// CMA-ES units sharing the rest of the budget
std::vector<LadderUnit> makeUnits(const LadderSpec& spec, const LadderSearch& s,
                                  const std::string& departure,
                                  const std::vector<std::string>& admitted, uint64_t seed,
                                  const LadderSearchOptions& o) {
  const int n = int(calcRungBox(spec, admitted).size());
  // at least one generation of CMA-ES's default population 4 + 3 ln n
  const int generation = o.lambda > 0 ? o.lambda : 4 + int(std::floor(3 * std::log(n)));
  std::vector<LadderUnit> units;
  const int starts = std::max(1, s.starts);
  for (int st = s.space_filling > 0 ? 0 : 1; st <= starts; ++st) {
    LadderUnit t;
    t.departure = departure;
    t.admitted = admitted;
    t.start = st;
    t.seed = seed + units.size();
    // a CMA-ES unit's share in whole generations, rounded up: the search walks at least its
    // budget (IPOP's larger restarts stop where a generation no longer fits)
    const int share = (s.evaluations - s.space_filling) / starts;
    t.budget =
        st == 0 ? s.space_filling : generation * std::max(1, (share + generation - 1) / generation);
    units.push_back(std::move(t));
  }
  return units;
}

// searches `units` as rung `index` (unit 1 from `warm`, by key in box coordinates) and appends
// the rung to `run`
void searchUnits(const LadderSpec& spec, const LadderSearch& s, int index,
                 std::vector<LadderUnit> units, const std::map<std::string, double>& warm,
                 LadderRun& run, const LadderEvaluate& evaluate, const LadderSearchOptions& o,
                 bool loo) {
  LadderRung rung;
  rung.index = index;
  rung.units = std::move(units);
  // the Latin hypercube first (its batches walk in parallel inside the evaluator), then the
  // CMA-ES units, o.unit_threads at a time, each into its own candidates, appended to run.evals
  // in unit order (the same record whatever the threads)
  std::vector<size_t> cmaes;
  for (size_t k = 0; k < rung.units.size(); ++k) {
    if (k < o.skip.size() && o.skip[k]) continue;
    LadderUnit& t = rung.units[k];
    const std::vector<SearchKey> box = calcRungBox(spec, t.admitted);
    if (t.start == 0) {
      sampleUnit(rung.index, int(k), t, int(box.size()), run, evaluate, o, loo);
    } else {
      cmaes.push_back(k);
    }
  }
  std::vector<LadderRun> parts(cmaes.size());
  runParallel(cmaes.size(), std::max(1, o.unit_threads), [&](size_t j) {
    const size_t k = cmaes[j];
    LadderUnit& t = rung.units[k];
    const std::vector<SearchKey> box = calcRungBox(spec, t.admitted);
    Eigen::VectorXd x0(box.size());
    for (size_t i = 0; i < box.size(); ++i) {
      const auto it = warm.find(box[i].key);
      const double printed_value = getSetValue(spec.printed, box[i].key);
      x0[i] = it != warm.end()               ? it->second
              : std::isfinite(printed_value) ? calcBoxCoordinate(box[i], printed_value)
                                             : 0.5;
    }
    searchUnit(s, rung.index, int(k), t, x0, parts[j], evaluate, o, loo);
  });
  for (size_t j = 0; j < cmaes.size(); ++j) {  // renumber into run.evals
    LadderUnit& t = rung.units[cmaes[j]];
    const size_t offset = run.evals.size();
    for (auto& i : t.evals) i += offset;
    t.best += offset;
    for (auto& ev : parts[j].evals) run.evals.push_back(std::move(ev));
  }
  bool any = false;
  for (size_t k = 0; k < rung.units.size(); ++k) {
    const LadderUnit& t = rung.units[k];
    if (t.evals.empty()) continue;
    // the unit whose best scores highest (ties: the lower unit)
    if (!any || run.evals[t.best].score > run.evals[rung.units[rung.chosen].best].score)
      rung.chosen = k;
    any = true;
  }
  if (!any)
    throw std::invalid_argument(
        fmt::format("the ladder's rung {}: no unit was searched (the shard holds none of its {})",
                    rung.index, rung.units.size()));
  // the box's coverage: by the Latin hypercube, and by every candidate of the rung
  std::vector<BoxPoint> sample, all;
  for (const auto& t : rung.units)
    for (size_t i : t.evals) {
      all.push_back(run.evals[i].u);
      if (t.start == 0) sample.push_back(run.evals[i].u);
    }
  const int n = int(calcRungBox(spec, rung.units[0].admitted).size());
  const uint64_t probe_seed = rung.units[0].seed + 999;
  rung.sample_coverage = calcBoxCoverage(sample, n, kCoverageProbes, probe_seed);
  rung.coverage = calcBoxCoverage(all, n, kCoverageProbes, probe_seed);
  const LadderUnit& t = rung.units[rung.chosen];
  const double best = run.evals[t.best].score;
  int at_best = 0;  // units whose best reaches the level of the rung's best
  for (const auto& u : rung.units)
    at_best += !u.evals.empty() && getLadderLevel(run.evals[u.best].score) == getLadderLevel(best);
  say(o, fmt::format("{}: {} walks from {} units, best score {:.4f} ({}, reached by {} units); "
                     "largest empty ball {:.3f} of the box",
                     loo ? "without " + t.departure : fmt::format("rung {}", rung.index),
                     all.size(), rung.units.size(), best, getLadderLevelName(getLadderLevel(best)),
                     at_best, rung.coverage.empty_radius));
  run.rungs.push_back(std::move(rung));
}

}  // namespace

const char* getLadderLevelName(int level) {
  static const char* names[] = {"falls", "completes", "walks as the paper says", "planted"};
  return names[std::clamp(level, 0, 3)];
}

double getSetValue(const std::vector<std::string>& sets, const std::string& key) {
  for (const auto& s : sets)
    if (s.rfind(key + "=", 0) == 0) {
      const std::string v = s.substr(key.size() + 1);
      double x = NAN;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
      return ec == std::errc() && end == v.data() + v.size() ? x : NAN;
    }
  return NAN;
}

std::vector<LadderUnit> calcNextUnits(const LadderSpec& spec, const LadderSearch& s,
                                      const LadderRun& run, const LadderSearchOptions& o) {
  const int r = int(run.rungs.size());
  if (r > int(spec.departures.size())) return {};
  const std::string departure = r == 0 ? std::string() : spec.departures[size_t(r - 1)].id;
  return makeUnits(spec, s, departure, getRungDepartures(spec, r), s.seed + 1000 * uint64_t(r), o);
}

LadderSearch getLeaveOneOutSearch(const LadderSpec& spec) {
  LadderSearch s = spec.search;
  s.seed = spec.leave_one_out.seed;
  s.evaluations = spec.leave_one_out.evaluations;
  s.space_filling = spec.leave_one_out.space_filling;
  s.starts = spec.leave_one_out.starts;
  s.warm_sigma0 = spec.leave_one_out.warm_sigma0;
  return s;
}

std::vector<LadderUnit> calcLeaveOneOutUnits(const LadderSpec& spec, int k,
                                             const LadderSearchOptions& o) {
  const LadderSearch s = getLeaveOneOutSearch(spec);
  const std::string& id = spec.departures.at(size_t(k)).id;
  return makeUnits(spec, s, id, getDeparturesBut(spec, id), s.seed + 1000 * uint64_t(k), o);
}

void searchNextRung(const LadderSpec& spec, const LadderSearch& s, LadderRun& run,
                    const LadderEvaluate& evaluate, const LadderSearchOptions& o) {
  std::vector<LadderUnit> units = calcNextUnits(spec, s, run, o);
  if (units.empty())
    throw std::logic_error(
        fmt::format("the ladder has no departure left for rung {}", run.rungs.size()));
  // the previous rung's best walk, by key (box coordinates); rung 0: paper.toml's values
  std::map<std::string, double> warm;
  if (run.rungs.empty()) {
    const std::map<std::string, double> paper = getPaperValues(spec);
    for (const auto& key : calcRungBox(spec, {}))
      warm[key.key] = calcBoxCoordinate(key, paper.at(key.key));
  } else {
    const LadderRung& last = run.rungs.back();
    const std::vector<SearchKey> box = calcRungBox(spec, last.units[last.chosen].admitted);
    const LadderEval& best = getRungBest(run, last);
    for (size_t i = 0; i < box.size(); ++i) warm[box[i].key] = best.u[i];
  }
  searchUnits(spec, s, int(run.rungs.size()), std::move(units), warm, run, evaluate, o, false);
}

void searchLeaveOneOut(const LadderSpec& spec, LadderRun& run, int k,
                       const std::map<std::string, double>& warm, const LadderEvaluate& evaluate,
                       const LadderSearchOptions& o) {
  if (k != int(run.rungs.size()))
    throw std::logic_error(
        fmt::format("leave-one-out entry {} after {} entries", k, run.rungs.size()));
  std::map<std::string, double> u;  // box coordinates
  for (const auto& key :
       calcRungBox(spec, getDeparturesBut(spec, spec.departures.at(size_t(k)).id)))
    if (const auto it = warm.find(key.key); it != warm.end())
      u[key.key] = calcBoxCoordinate(key, it->second);
  searchUnits(spec, getLeaveOneOutSearch(spec), k, calcLeaveOneOutUnits(spec, k, o), u, run,
              evaluate, o, true);
}

bool isLadderDone(const LadderSpec& spec, const LadderRun& run) {
  if (run.rungs.empty()) return false;
  if (getLadderLevel(getRungBest(run, run.rungs.back()).score) >= 3) return true;
  return run.rungs.size() > spec.departures.size();
}

const LadderEval& getRungBest(const LadderRun& run, const LadderRung& rung) {
  return run.evals.at(rung.units.at(rung.chosen).best);
}

std::vector<size_t> getChosenCandidates(const LadderRung& rung) {
  std::vector<size_t> out;
  for (const auto& t : rung.units) out.insert(out.end(), t.evals.begin(), t.evals.end());
  return out;
}

CsvTable calcLadderSearchTable(const LadderSpec& spec, const LadderRun& run, int only,
                               const std::vector<std::string>& measures) {
  std::vector<std::string> keys;
  for (const auto& rung : run.rungs)
    for (const auto& t : rung.units)
      for (const auto& k : calcRungBox(spec, t.admitted))
        if (std::find(keys.begin(), keys.end(), k.key) == keys.end()) keys.push_back(k.key);
  std::vector<std::string> cols = {"rung", "try", "evaluation", "score", "level"};
  cols.insert(cols.end(), measures.begin(), measures.end());
  cols.insert(cols.end(), keys.begin(), keys.end());
  CsvTable table(cols);
  for (const auto& rung : run.rungs) {
    if (only >= 0 && rung.index != only) continue;
    for (size_t j = 0; j < rung.units.size(); ++j) {
      const LadderUnit& t = rung.units[j];
      const std::vector<SearchKey> box = calcRungBox(spec, t.admitted);
      for (size_t k = 0; k < t.evals.size(); ++k) {
        const LadderEval& ev = run.evals[t.evals[k]];
        std::vector<double> row = {double(rung.index), double(j), double(k), ev.score,
                                   double(getLadderLevel(ev.score))};
        row.insert(row.end(), ev.measures.begin(), ev.measures.end());
        for (const auto& key : keys) {
          double v = NAN;
          for (size_t i = 0; i < box.size(); ++i)
            if (box[i].key == key) v = calcBoxValue(box[i], ev.u[i]);
          row.push_back(v);
        }
        table.addRow(row);
      }
    }
  }
  return table;
}

LadderRecord::LadderRecord(const DataTable& table, const std::string& name,
                           std::vector<std::string> measures)
    : name_(name), measures_(std::move(measures)) {
  static const std::vector<std::string> fixed = {"rung", "try", "evaluation", "score", "level"};
  std::vector<std::string> keys;
  for (const auto& c : table.columns())
    if (std::find(fixed.begin(), fixed.end(), c) == fixed.end() &&
        std::find(measures_.begin(), measures_.end(), c) == measures_.end())
      keys.push_back(c);
  const auto &rung = table.col("rung"), &unit = table.col("try"),
             &evaluation = table.col("evaluation"), &score = table.col("score");
  for (size_t i = 0; i < table.rows(); ++i) {
    if (!(rung[i] >= 0 && rung[i] < 1000 && unit[i] >= 0 && unit[i] < 1e6 &&
          rung[i] == std::floor(rung[i]) && unit[i] == std::floor(unit[i])))
      throw OutputError(fmt::format("{}: row {}: rung {} try {} is not a rung and unit", name_,
                                    i + 2, rung[i], unit[i]));
    auto& rows = rows_[{int(rung[i]), int(unit[i])}];
    if (evaluation[i] != double(rows.size()))
      throw OutputError(fmt::format("{}: row {}: walk {} of rung {} try {} where {} comes next",
                                    name_, i + 2, evaluation[i], rung[i], unit[i], rows.size()));
    Row row;
    row.score = score[i];
    for (const auto& m : measures_) row.measures.push_back(table.col(m)[i]);
    for (const auto& k : keys)
      if (!std::isnan(table.col(k)[i])) row.values[k] = table.col(k)[i];
    rows.push_back(std::move(row));
  }
}

int LadderRecord::getRungs() const {
  int r = 0;
  while (!getUnits(r).empty()) ++r;
  return r;
}

std::vector<int> LadderRecord::getUnits(int rung) const {
  std::vector<int> out;
  for (const auto& [key, rows] : rows_)
    if (key.first == rung) out.push_back(key.second);
  return out;
}

size_t LadderRecord::countWalks(int rung, int unit) const {
  const auto it = rows_.find({rung, unit});
  return it == rows_.end() ? 0 : it->second.size();
}

void LadderRecord::add(const LadderRecord& other) {
  for (const auto& [key, rows] : other.rows_) {
    if (rows_.count(key))
      throw OutputError(fmt::format("{}: rung {} try {} is also in {}", other.name_, key.first,
                                    key.second, name_));
    rows_[key] = rows;
  }
  name_ += " + " + other.name_;
}

LadderEvaluate LadderRecord::getEvaluator(const LadderSpec& spec) const {
  return [this, &spec](int rung, const LadderUnit& unit, std::vector<LadderEval>& evals,
                       size_t first) {
    const auto it = rows_.find({rung, evals[first].unit});
    const std::vector<SearchKey> box = calcRungBox(spec, unit.admitted);
    for (size_t i = first; i < evals.size(); ++i) {
      LadderEval& ev = evals[i];
      const size_t walk = unit.evals.size() + (i - first);
      if (it == rows_.end() || walk >= it->second.size())
        throw OutputError(fmt::format(
            "{}: rung {} try {} has {} walks, the search asks for walk {}: the record is not "
            "this search's (another ladder file, budget or version?)",
            name_, rung, ev.unit, it == rows_.end() ? 0 : it->second.size(), walk));
      const Row& row = it->second[walk];
      for (size_t j = 0; j < box.size(); ++j) {
        const auto v = row.values.find(box[j].key);
        const double want = calcBoxValue(box[j], ev.u[j]);
        if (v == row.values.end() || v->second != want)
          throw OutputError(fmt::format(
              "{}: rung {} try {} walk {}: {} = {} where the search gives {}: the record is "
              "not this search's (another ladder file, budget or version?)",
              name_, rung, ev.unit, walk, box[j].key,
              v == row.values.end() ? std::string("(none)") : formatNumber(v->second),
              formatNumber(want)));
      }
      ev.score = row.score;
      ev.measures = row.measures;
    }
  };
}

}  // namespace cpgwalk
