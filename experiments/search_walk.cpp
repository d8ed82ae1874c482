// The seeded search that chose the values the paper does not give (with the planted-walk criteria;
// A6, A13).
//
// Searched: the stretch-reflex gains k_h, k_k (eqs. 4-5, from 0), the output scale of eqs. 8-9
// (A7, up to 1 = as printed), a common scale of the printed torque-generator gains (A13, up to
// 1 = as printed), the ankle gains of eq. 10, the lateral PD gains, the trunk-roll feedback
// (A8), the heel length and the standing posture (knee bend and hip flexion, the ankle keeping
// the sole flat), and in phase 3 the knees' output scale ratio (A16). Everything else stays as
// in the parameter file (Tables I-II and Sec. III-IV as printed). Each candidate walks
// `--eval-duration` s from standing and is ranked by calcWalkScore (gait/criteria.hpp).
// Phase 1 (a third of `--evaluations`) draws candidates uniformly in the box below (the gain
// scale log-uniformly); phase 2 perturbs the best so far (Gaussian, 7 % of each range) in
// batches; both walk at the file's friction. Phase 3 (`--robust-evaluations`) starts from the
// 8 best of phases 1-2 and perturbs its own best (4 %), each candidate walking at every friction
// of `--eval-mu` (default: the robustness frictions criteria.robust_mu_*, lowest first),
// judged at the file's friction by the criteria and elsewhere by the robustness criteria
// (criteria.robust_slide); its score is the lowest, and a candidate that falls is not walked
// at the frictions after that fall. The best `--finalists` (phase 3 first) are then walked at
// every friction of the robustness criterion (criteria.robust_duration each) and, if they meet
// the criteria at all of them, for `--verify-duration` s at the file's friction; the first
// that passes both is chosen.
//
// data/search-walk.csv          every candidate: its values, score and gait measures
// data/search-walk-robust.csv   the finalists at every friction of the robustness criterion
// data/search-walk-best.toml    the chosen (or, when none passes, the best) candidate
// figures/search-walk.pdf|png   score against evaluation
// --write-params FILE writes the chosen values into FILE (make search: data/params/paper.toml)
// with the note of the run, which says whether the candidate meets the criteria at every
// friction; without such a candidate it is the one that meets them at the most frictions.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <thread>

#include "files/output.hpp"
#include "gait/criteria.hpp"
#include "gait/measures.hpp"
#include "gait/walk_result.hpp"
#include "harness.hpp"
#include "util/parallel.hpp"
#include "util/random.hpp"

using namespace cpgwalk;

namespace {

struct Dim {
  const char* key;
  double lo, hi;
  bool log = false;  // drawn log-uniformly
  const char* unit = "";
  double fixed = NAN;  // if set: held at this value in phases 1-2, searched in phase 3 only
};

// the search box (file units); it holds the paper's literal readings (feedback from 0, output
// and gain scales up to 1)
const std::vector<Dim> kBox = {
    {"feedback.k_h", 0.0, 10.0, false, "1/rad"},
    {"feedback.k_k", 0.0, 10.0, false, "1/rad"},
    {"torque.output_scale", 0.05, 1.0, false, "rad"},
    {"torque.gain_scale", 0.02, 1.0, true, ""},
    {"ankle.kp1", 2.0, 60.0, false, "N m/rad"},
    {"ankle.kd", 0.1, 5.0, false, "N m s/rad"},
    {"ankle.kp2", 0.0, 30.0, false, "N m/rad"},
    {"ankle.kd2", 0.0, 3.0, false, "N m s/rad"},
    {"lateral.kp_hip", 5.0, 60.0, false, "N m/rad"},
    {"lateral.kd_hip", 0.1, 3.0, false, "N m s/rad"},
    {"lateral.kp_ankle", 2.0, 30.0, false, "N m/rad"},
    {"lateral.kd_ankle", 0.05, 2.0, false, "N m s/rad"},
    {"lateral.kp_trunk_roll", 0.0, 20.0, false, "N m/rad"},
    {"lateral.kd_trunk_roll", 0.0, 2.0, false, "N m s/rad"},
    {"body.heel_length", 0.01, 0.04, false, "m"},
    {"init.knee_deg", 0.0, 30.0, false, "deg"},
    {"init.hip_pitch_deg", 0.0, 15.0, false, "deg"},
    // phase 3 only (A16): the knees' output scale over the hips', from 1 = one scale
    {"torque.knee_scale_ratio", 0.5, 3.0, true, "", 1.0},
};
// the standing ankle keeps the sole flat under an upright trunk (eq. 11's reading, A4)
constexpr const char* kAnkleKey = "init.ankle_pitch_deg";

struct Evaluation {
  std::vector<double> x;
  int phase = 0;
  double score = 0.0;
  WalkResult result;
};

// the candidate's values as `key=value` texts (file units), the derived ankle included
std::vector<std::string> candidateSets(const std::vector<double>& x) {
  std::vector<std::string> sets;
  double knee = 0, hip = 0;
  for (size_t i = 0; i < kBox.size(); ++i) {
    sets.push_back(fmt::format("{}={:.6g}", kBox[i].key, x[i]));
    if (std::string(kBox[i].key) == "init.knee_deg") knee = x[i];
    if (std::string(kBox[i].key) == "init.hip_pitch_deg") hip = x[i];
  }
  sets.push_back(fmt::format("{}={:.6g}", kAnkleKey, knee - hip));
  return sets;
}

Params applyCandidate(const Params& base, const std::vector<double>& x, double mu = -1) {
  Params p = base;
  applyOverrides(p, candidateSets(x));
  if (mu > 0) p.ground.mu = mu;
  return p;
}

// each candidate walks at every friction of `mus`; its score is the lowest, its result that
// walk's. Each walk is scored by the criteria that judge it (calcJudgingCriteria: at a
// robustness friction other than the file's the robustness criteria, slide up to
// criteria.robust_slide).
void evaluateAll(const Params& base, std::vector<Evaluation>& batch, double duration, int threads,
                 const std::vector<double>& mus) {
  runParallel(batch.size(), threads, [&](size_t i) {
    Evaluation& e = batch[i];
    e.score = 1e9;
    for (double mu : mus) {
      const Params p = applyCandidate(base, e.x, mu);
      WalkResult r = runGaitWalk(p, duration);
      const double score = calcWalkScore(r.gait, r.outcome == Outcome::kCompleted, r.t_end,
                                         duration, calcJudgingCriteria(p));
      if (score < e.score) {
        e.score = score;
        e.result = std::move(r);
      }
      if (e.score < 1.0) break;  // fell: the other frictions cannot raise the lowest
    }
  });
}

struct RobustRun {
  double mu;
  WalkResult result;
  double score;
  bool walks;
};

}  // namespace

int main(int argc, char** argv) {
  int evaluations = 640, robust_evaluations = 480, seed = 1, threads = 2, n_finalists = 16;
  double eval_duration = 20.0, verify_duration = 60.0;
  std::string write_params;
  // by default the robustness frictions, the hardest (lowest) first
  std::vector<double> eval_mu;
  return runExperiment(
      argc, argv, "search_walk", "seeded search for the values the paper does not give",
      [&](CLI::App& app) {
        addRangeOption(app, "--evaluations", evaluations, "number of candidates", 2, 100000);
        addRangeOption(app, "--robust-evaluations", robust_evaluations,
                       "phase-3 candidates, each walked at every friction of --eval-mu", 0, 100000);
        app.add_option("--seed", seed, "random seed")->capture_default_str();
        addRangeOption(app, "--threads", threads, "parallel walks", 1, 64);
        addRangeOption(app, "--finalists", n_finalists, "best candidates checked for robustness", 1,
                       1000);
        addRangeOption(app, "--eval-duration", eval_duration, "walk per candidate [s]", 0.5, 600.0);
        addRangeOption(app, "--verify-duration", verify_duration, "walk of the best [s]", 0.5,
                       3600.0);
        app.add_option("--eval-mu", eval_mu,
                       "frictions of each candidate's walks (default: criteria.robust_mu_*); its "
                       "score is the lowest")
            ->check(kFinite & CLI::Range(0.01, 10.0))
            ->delimiter(',')
            ->capture_default_str();
        app.add_option("--write-params", write_params,
                       "write the chosen values into this parameter file");
      },
      [&](Experiment& e) {
        WalkCriteria crit = e.params.criteria;
        if (eval_mu.empty()) {
          eval_mu.assign(crit.robust_mu.begin(), crit.robust_mu.end());
          std::sort(eval_mu.begin(), eval_mu.end());
        }
        if (e.quick) {
          evaluations = 4;
          robust_evaluations = 2;
          eval_duration = 1.0;
          verify_duration = 1.0;
          n_finalists = 1;
          crit.robust_duration_s = 1.0;
        }
        const auto t0 = std::chrono::steady_clock::now();
        RandomEngine rng{static_cast<uint64_t>(seed)};
        std::vector<Evaluation> all, batch(1);
        // candidate 0 is the centre of the box (not the file's values, which this search
        // produced: the search must not depend on its own result)
        for (const auto& d : kBox)
          batch[0].x.push_back(!std::isnan(d.fixed) ? d.fixed
                               : d.log              ? std::sqrt(d.lo * d.hi)
                                                    : 0.5 * (d.lo + d.hi));
        const int n1 = std::max(1, evaluations / 3), batch_size = 8;
        const int total = evaluations + robust_evaluations;
        const std::vector<double> file_mu = {e.params.ground.mu};
        while (int(all.size()) < total) {
          const int phase = int(all.size()) < n1 ? 1 : int(all.size()) < evaluations ? 2 : 3;
          if (phase == 3 && all.back().phase != 3) {
            // phase 3 starts from the best of phase 2, walked at every friction of --eval-mu
            std::vector<size_t> top(all.size());
            for (size_t i = 0; i < top.size(); ++i) top[i] = i;
            std::stable_sort(top.begin(), top.end(),
                             [&](size_t a, size_t b) { return all[a].score > all[b].score; });
            const size_t n_seed =
                std::min<size_t>({size_t(batch_size), top.size(), total - all.size()});
            for (size_t k = 0; k < n_seed; ++k) {
              Evaluation c;
              c.phase = 3;
              c.x = all[top[k]].x;
              batch.push_back(std::move(c));
            }
          }
          // the best so far by this phase's objective
          const Evaluation* best = nullptr;
          for (const auto& a : all)
            if ((a.phase == 3) == (phase == 3) && a.score > 0 && (!best || a.score > best->score))
              best = &a;
          while (int(batch.size()) < batch_size && int(all.size() + batch.size()) < total) {
            Evaluation c;
            c.phase = phase == 2 && !best ? 1 : phase;
            const double sigma = c.phase == 3 ? 0.04 : 0.07;  // of each range
            for (size_t i = 0; i < kBox.size(); ++i) {
              const Dim& d = kBox[i];
              if (c.phase < 3 && !std::isnan(d.fixed)) {
                c.x.push_back(d.fixed);
                continue;
              }
              const double lo = d.log ? std::log(d.lo) : d.lo, hi = d.log ? std::log(d.hi) : d.hi;
              const double b = d.log ? std::log(best ? best->x[i] : d.lo) : (best ? best->x[i] : 0);
              const double v = c.phase == 1 ? lo + (hi - lo) * drawUniform(rng)
                                            : b + sigma * (hi - lo) * drawNormalPair(rng).first;
              const double w = std::clamp(v, lo, hi);
              c.x.push_back(d.log ? std::exp(w) : w);
            }
            batch.push_back(std::move(c));
          }
          evaluateAll(e.params, batch, eval_duration, threads, phase == 3 ? eval_mu : file_mu);
          for (auto& c : batch) all.push_back(std::move(c));
          batch.clear();
          double top = 0;
          for (const auto& a : all)
            if (a.phase == all.back().phase) top = std::max(top, a.score);
          e.say(fmt::format("{}/{} candidates (phase {}), best score {:.4f}", all.size(), total,
                            all.back().phase, top));
        }

        std::vector<std::string> cols = {"evaluation", "phase"};
        for (const auto& d : kBox) cols.push_back(d.key);
        // the score, then the walk's measures (gait/measures.hpp)
        const std::vector<std::string> measures = {
            "completed",     "t_end_s",     "speed_mps",      "flight_percent",
            "drift_percent", "hops",        "scuffs",         "slide_percent",
            "clearance_mm",  "duty_factor", "stride_length_m"};
        cols.push_back("score");
        cols.insert(cols.end(), measures.begin(), measures.end());
        auto measureRow = [&](const WalkResult& r, double score) {
          std::vector<double> row = {score};
          for (double v :
               calcWalkMeasures(measures, {r.gait, r.t_end, r.outcome == Outcome::kCompleted}))
            row.push_back(v);
          return row;
        };
        CsvTable table(cols);
        for (size_t i = 0; i < all.size(); ++i) {
          std::vector<double> row = {double(i), double(all[i].phase)};
          row.insert(row.end(), all[i].x.begin(), all[i].x.end());
          for (double v : measureRow(all[i].result, all[i].score)) row.push_back(v);
          table.addRow(row);
        }
        e.writeTable("search-walk.csv", table);

        // the finalists at every friction of the robustness criterion, then the verification
        std::vector<size_t> order(all.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        // phase 3's candidates first (scored at every friction), each group by score
        std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
          const bool ra = all[a].phase == 3, rb = all[b].phase == 3;
          return ra != rb ? ra : all[a].score > all[b].score;
        });
        order.resize(std::min<size_t>(order.size(), n_finalists));
        const size_t n_mu = crit.robust_mu.size();
        std::vector<RobustRun> robust(order.size() * n_mu);
        e.say(fmt::format("robustness: {} finalists at {} frictions", order.size(), n_mu));
        runParallel(robust.size(), threads, [&](size_t k) {
          RobustRun& rr = robust[k];
          rr.mu = crit.robust_mu[k % n_mu];
          const Params p = applyCandidate(e.params, all[order[k / n_mu]].x, rr.mu);
          rr.result = runGaitWalk(p, crit.robust_duration_s);
          const bool done = rr.result.outcome == Outcome::kCompleted;
          rr.score = calcWalkScore(rr.result.gait, done, rr.result.t_end, crit.robust_duration_s,
                                   calcJudgingCriteria(p));
          rr.walks = rr.result.verdict.walks();
        });
        std::vector<std::string> rcols = {"finalist", "evaluation", "mu"};
        rcols.push_back("score");
        rcols.insert(rcols.end(), measures.begin(), measures.end());
        rcols.push_back("walks");
        CsvTable rtable(rcols);
        std::vector<double> worst(order.size(), 1e9);  // the lowest score over the frictions
        std::vector<bool> all_walk(order.size(), true);
        for (size_t k = 0; k < robust.size(); ++k) {
          const size_t f = k / n_mu;
          std::vector<double> row = {double(f), double(order[f]), robust[k].mu};
          for (double v : measureRow(robust[k].result, robust[k].score)) row.push_back(v);
          row.push_back(robust[k].walks);
          rtable.addRow(row);
          worst[f] = std::min(worst[f], robust[k].score);
          all_walk[f] = all_walk[f] && robust[k].walks;
        }
        e.writeTable("search-walk-robust.csv", rtable);

        // the first robust finalist that also walks the verification; else the most robust
        long pick = -1;
        WalkResult verified;
        for (size_t f = 0; f < order.size() && pick < 0; ++f) {
          if (!all_walk[f]) continue;
          verified = runGaitWalk(applyCandidate(e.params, all[order[f]].x), verify_duration);
          const bool ok = verified.verdict.walks();
          e.say(fmt::format("finalist {} (candidate {}): robust; {} s verification: {}", f,
                            order[f], verify_duration, ok ? "walks" : "does not walk"));
          if (ok) pick = long(f);
        }
        const bool found = pick >= 0;
        // without a robust walk: the finalist that walks at the most frictions, then the one
        // whose worst friction scores highest
        std::vector<int> n_walk(order.size(), 0);
        for (size_t k = 0; k < robust.size(); ++k) n_walk[k / n_mu] += robust[k].walks;
        if (!found) {
          pick = 0;
          for (size_t f = 1; f < order.size(); ++f)
            if (n_walk[f] > n_walk[pick] || (n_walk[f] == n_walk[pick] && worst[f] > worst[pick]))
              pick = long(f);
          verified = runGaitWalk(applyCandidate(e.params, all[order[pick]].x), verify_duration);
        }
        const size_t best = order[pick];
        const double search_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const WalkVerdict& v = verified.verdict;
        // the file holds no wall time, so that its rerun line (the search's: that of
        // search-walk.csv) gives its bytes; the terminal says the time too
        const std::string found_at = fmt::format(
            "candidate {} (score {:.4f}, lowest robust score {:.4f}) {}; {} s at the file's "
            "friction: {}",
            best, all[best].score, worst[pick],
            found ? "meets the criteria at every friction"
                  : fmt::format("meets the criteria at {} of {} frictions only (NOT robust)",
                                n_walk[pick], n_mu),
            verify_duration, v.walks() ? "walks" : "fails " + v.failed());
        const std::string searched = fmt::format(
            "seed {}, {} candidates of {} s at mu = {} and {} at mu = {}, {} finalists at mu = {}",
            seed, evaluations, eval_duration, e.params.ground.mu, robust_evaluations,
            fmt::join(eval_mu, "/"), order.size(), fmt::join(crit.robust_mu, "/"));
        const Params best_p = applyCandidate(e.params, all[best].x);
        writeTextFile(e.dataPath("search-walk-best.toml"),
                      formatParams(best_p, e.provenance.header(e.dataPath("search-walk-best.toml"),
                                                               e.dataPath("search-walk.csv")) +
                                               searched + ": " + found_at));
        const std::string run =
            fmt::format("{}, {:.0f} s on {} threads: {}", searched, search_s, threads, found_at);
        e.say(run);
        for (const auto& set : candidateSets(all[best].x)) e.say("  " + set);
        if (!write_params.empty()) {
          {  // written whether or not it is robust: the run line says which
            std::vector<ParamUpdate> updates;
            for (const auto& set : candidateSets(all[best].x)) {
              const auto eq = set.find('=');
              updates.push_back({set.substr(0, eq), set.substr(eq + 1),
                                 fmt::format("chosen: search_walk (seed {})", seed)});
            }
            writeParamFile(write_params,
                           replaceMarkedLine(updateParamText(readTextFile(write_params), updates),
                                             "# search_walk:", "# search_walk: " + run));
            e.say("wrote the chosen values into " + write_params);
          }
        }

        const std::string file = gpQuote(e.dataPath("search-walk.csv"));
        e.render({"search-walk",
                  fmt::format("set xlabel 'candidate'\nset ylabel 'score'\n"
                              "set label 1 '< 1: fell (score x duration); 1-2: completed, misses "
                              "a criterion; >= 2: meets every criterion' at graph 0.02, graph "
                              "0.95 font ',9'\n"
                              "set yrange [0:3.2]\nset key bottom right\n"
                              "plot {0} using \"evaluation\":(column(\"phase\") == 1 ? "
                              "column(\"score\") : 1/0) with points ls 1 pt 7 ps 0.5 title "
                              "'phase 1: uniform', {0} using \"evaluation\":(column(\"phase\") "
                              "== 2 ? column(\"score\") : 1/0) with points ls 2 pt 7 ps 0.5 "
                              "title 'phase 2: around the best', {0} using \"evaluation\":"
                              "(column(\"phase\") == 3 ? column(\"score\") : 1/0) with points "
                              "ls 3 pt 7 ps 0.5 title 'phase 3: lowest over the frictions'\n",
                              file),
                  7.0, 4.0});
      });
}
