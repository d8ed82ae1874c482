#include "ladder/search.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gait/criteria.hpp"
#include "io/output.hpp"
#include "optim/cmaes.hpp"

namespace cpgwalk {

namespace {

// a uniform point of [0, 1]^n from rng (the same draws as CMA-ES's uniforms)
Eigen::VectorXd drawUniform(std::mt19937_64& rng, int n) {
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = double(rng() >> 11) * 0x1.0p-53;
  return x;
}

void say(const LadderSearchOptions& o, const std::string& text) {
  if (o.say) o.say(text);
}

// one unit's CMA-ES with IPOP restarts from x0; appends its candidates to run.evals
void searchUnit(const LadderSearch& s, int rung, int k, LadderUnit& t, Eigen::VectorXd x0,
                LadderRun& run, const LadderEvaluate& evaluate, const LadderSearchOptions& o) {
  const int n = int(x0.size());
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Ones(n);
  std::mt19937_64 restart_rng(t.seed);
  if (t.start > 0) x0 = drawUniform(restart_rng, n);
  int used = 0, pop = o.lambda;
  double best_score = -1;
  const std::string label =
      fmt::format("rung {}{}{}", rung, t.departure.empty() ? "" : ", try " + t.departure,
                  o.starts > 1 ? fmt::format(" start {}", t.start) : std::string());
  while (used < t.budget) {
    CmaesOptions c;
    c.sigma0 = s.sigma0;
    c.seed = t.seed + 7919 * uint64_t(t.restarts);
    c.max_evaluations = t.budget - used;
    c.lambda = pop;
    Cmaes cm(x0, lo, hi, c);
    if (cm.isDone()) break;  // the rest of the budget is smaller than a generation
    while (!cm.isDone()) {
      const std::vector<Eigen::VectorXd>& cands = cm.ask();
      const size_t first = run.evals.size();
      for (const auto& x : cands) {
        LadderEval ev;
        ev.rung = rung;
        ev.unit = k;
        ev.u.assign(x.data(), x.data() + x.size());
        run.evals.push_back(std::move(ev));
      }
      evaluate(rung, t, run.evals, first);
      std::vector<double> f;
      for (size_t i = first; i < run.evals.size(); ++i) {
        f.push_back(-run.evals[i].score);
        t.evals.push_back(i);
        if (run.evals[i].score > best_score) best_score = run.evals[i].score, t.best = i;
      }
      cm.tell(f);
      used += int(cands.size());
      if (cm.getGeneration() % 5 == 0 || cm.isDone())
        say(o, fmt::format("{}: {}/{} walks, best score {:.4f} ({})", label, used, t.budget,
                           best_score, getLadderLevelName(getLadderLevel(best_score))));
    }
    if (used >= t.budget || cm.getStopReason() == "max_evaluations") break;
    // restart: twice the population from a uniform point (IPOP)
    ++t.restarts;
    pop = 2 * cm.getLambda();
    x0 = drawUniform(restart_rng, n);
    say(o, fmt::format("{}: restart {} ({}), population {}", label, t.restarts, cm.getStopReason(),
                       pop));
  }
}

}  // namespace

const char* getLadderLevelName(int level) {
  static const char* names[] = {"falls", "completes", "walks as the paper says", "planted"};
  return names[std::clamp(level, 0, 3)];
}

double getSetValue(const std::vector<std::string>& sets, const std::string& key) {
  for (const auto& s : sets)
    if (s.rfind(key + "=", 0) == 0) return std::stod(s.substr(key.size() + 1));
  return NAN;
}

std::vector<LadderUnit> calcNextUnits(const LadderSpec& spec, const LadderSearch& s,
                                      const LadderRun& run, const LadderSearchOptions& o) {
  const int r = int(run.rungs.size());
  std::vector<std::string> admitted;
  if (r > 0) {
    const LadderRung& last = run.rungs.back();
    admitted = last.units[last.chosen].admitted;
  }
  std::vector<std::string> tries;
  if (r == 0) {
    tries.push_back("");
  } else if (r == 1) {
    for (const auto& d : spec.departures)
      if (d.first) tries.push_back(d.id);
  } else {
    for (const auto& d : spec.departures)
      if (!d.first && std::find(admitted.begin(), admitted.end(), d.id) == admitted.end())
        tries.push_back(d.id);
  }
  std::vector<LadderUnit> units;
  const int count = int(tries.size()) * o.starts;
  for (size_t j = 0; j < tries.size(); ++j)
    for (int st = 0; st < o.starts; ++st) {
      LadderUnit t;
      t.departure = tries[j];
      t.admitted = admitted;
      if (!t.departure.empty()) t.admitted.push_back(t.departure);
      t.start = st;
      t.seed = s.seed + 1000 * uint64_t(r) + units.size();
      const int n = int(calcRungBox(spec, t.admitted).size());
      // at least one generation of CMA-ES's default population 4 + 3 ln n
      const int generation = o.lambda > 0 ? o.lambda : 4 + int(std::floor(3 * std::log(n)));
      t.budget = std::max(generation, s.evaluations / count);
      units.push_back(std::move(t));
    }
  return units;
}

void searchNextRung(const LadderSpec& spec, const LadderSearch& s, LadderRun& run,
                    const LadderEvaluate& evaluate, const LadderSearchOptions& o) {
  LadderRung rung;
  rung.index = int(run.rungs.size());
  rung.units = calcNextUnits(spec, s, run, o);
  if (rung.units.empty())
    throw std::logic_error(fmt::format("the ladder has no departure left for rung {}", rung.index));
  // the previous rung's best walk, by key (box coordinates)
  std::map<std::string, double> warm;
  if (!run.rungs.empty()) {
    const LadderRung& last = run.rungs.back();
    const std::vector<SearchKey> box = calcRungBox(spec, last.units[last.chosen].admitted);
    const LadderEval& best = getRungBest(run, last);
    for (size_t i = 0; i < box.size(); ++i) warm[box[i].key] = best.u[i];
  }
  bool any = false;
  for (size_t k = 0; k < rung.units.size(); ++k) {
    if (k < o.skip.size() && o.skip[k]) continue;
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
    searchUnit(s, rung.index, int(k), t, x0, run, evaluate, o);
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
  const LadderUnit& t = rung.units[rung.chosen];
  const double best = run.evals[t.best].score;
  say(o, fmt::format("rung {}: {} (score {:.4f}, {})", rung.index,
                     t.admitted.empty()
                         ? std::string("no departure")
                         : "departures " + fmt::format("{}", fmt::join(t.admitted, ", ")),
                     best, getLadderLevelName(getLadderLevel(best))));
  run.rungs.push_back(std::move(rung));
}

bool isLadderDone(const LadderSpec& spec, const LadderRun& run) {
  if (run.rungs.empty()) return false;
  if (getLadderLevel(getRungBest(run, run.rungs.back()).score) >= 3) return true;
  return calcNextUnits(spec, LadderSearch{}, run, LadderSearchOptions{}).empty();
}

const LadderEval& getRungBest(const LadderRun& run, const LadderRung& rung) {
  return run.evals.at(rung.units.at(rung.chosen).best);
}

std::vector<size_t> getChosenCandidates(const LadderRung& rung) {
  std::vector<size_t> out;
  const std::string& d = rung.units[rung.chosen].departure;
  for (const auto& t : rung.units)
    if (t.departure == d) out.insert(out.end(), t.evals.begin(), t.evals.end());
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
