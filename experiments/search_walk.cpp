// The seeded search that chose the values the paper does not give (issue 3; ambiguities A6).
//
// Searched: the stretch-reflex gains k_h, k_k (eqs. 4-5), the output scale of eqs. 8-9 (A7),
// the ankle gains of eq. 10, the lateral PD gains, the trunk-roll feedback (A8) and the heel
// length. Everything else stays as in the parameter file (Tables I-II and Sec. III-IV as
// printed). Phase 1 draws candidates uniformly in the box below; phase 2 perturbs the best so
// far (Gaussian, 7 % of each range) in batches. Each candidate walks `--eval-duration` s from
// standing; calcWalkScore (gait/gait.hpp) ranks it: falls score below 1 by how long they
// lasted, completed walks above 1, penalised for hopping (flight), slowness, drift and roll.
// The ten best are then walked for 60 s and the first that meets every walking criterion is
// chosen.
//
// data/search-walk.csv          every candidate: its values, score and gait measures
// data/search-walk-best.toml    the best candidate's resolved parameters
// figures/search-walk.pdf|png   score against evaluation
// The values in data/params/paper.toml came from `make search` (see the note there).

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "gait/criteria.hpp"
#include "harness.hpp"
#include "sim/walker.hpp"

using namespace cpgwalk;

namespace {

struct Dim {
  const char* key;
  double lo, hi;
};

// the search box (file units)
const std::vector<Dim> kBox = {
    {"feedback.k_h", 0.0, 6.0},
    {"feedback.k_k", 0.0, 6.0},
    {"torque.output_scale", 0.1, 0.5},
    {"ankle.kp1", 2.0, 30.0},
    {"ankle.kd", 0.2, 3.0},
    {"ankle.kp2", 0.0, 20.0},
    {"ankle.kd2", 0.0, 3.0},
    {"lateral.kp_hip", 5.0, 60.0},
    {"lateral.kd_hip", 0.1, 2.0},
    {"lateral.kp_ankle", 2.0, 30.0},
    {"lateral.kd_ankle", 0.05, 1.5},
    {"lateral.kp_trunk_roll", 0.0, 20.0},
    {"lateral.kd_trunk_roll", 0.0, 1.5},
    {"body.heel_length", 0.01, 0.035},
};

// platform-independent uniform and normal draws from a 64-bit Mersenne twister
struct Rng {
  std::mt19937_64 gen;
  explicit Rng(uint64_t seed) : gen(seed) {}
  double uniform() { return double(gen() >> 11) * 0x1.0p-53; }
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
};

struct Evaluation {
  std::vector<double> x;
  int phase = 0;
  double score = 0.0;
  WalkResult result;
};

Params applyCandidate(const Params& base, const std::vector<double>& x) {
  Params p = base;
  std::vector<std::string> sets;
  for (size_t i = 0; i < kBox.size(); ++i)
    sets.push_back(fmt::format("{}={:.6g}", kBox[i].key, x[i]));
  applyOverrides(p, sets);
  return p;
}

void evaluateAll(const Params& base, std::vector<Evaluation>& batch, double duration, int threads) {
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next++) < batch.size();) {
      Evaluation& e = batch[i];
      Walker w(applyCandidate(base, e.x));
      WalkOptions o;
      o.duration = duration;
      o.log_every = duration;  // the log is not needed
      e.result = w.run(o);
      e.result.log = CsvTable({});
      e.result.samples.clear();
      e.score = calcWalkScore(e.result.gait, e.result.outcome == Outcome::kCompleted,
                              e.result.t_end, duration);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace

int main(int argc, char** argv) {
  int evaluations = 480, seed = 1, threads = 2;
  double eval_duration = 30.0, verify_duration = 60.0;
  return runExperiment(
      argc, argv, "search_walk", "seeded search for the values the paper does not give",
      [&](CLI::App& app) {
        app.add_option("--evaluations", evaluations, "number of candidates")
            ->check(CLI::Range(2, 100000))
            ->capture_default_str();
        app.add_option("--seed", seed, "random seed")->capture_default_str();
        app.add_option("--threads", threads, "parallel walks")
            ->check(CLI::Range(1, 64))
            ->capture_default_str();
        app.add_option("--eval-duration", eval_duration, "walk per candidate [s]")
            ->check(kFinite & CLI::Range(0.5, 600.0))
            ->capture_default_str();
        app.add_option("--verify-duration", verify_duration, "walk of the best [s]")
            ->check(kFinite & CLI::Range(0.5, 3600.0))
            ->capture_default_str();
      },
      [&](Experiment& e) {
        if (e.quick) {
          evaluations = 4;
          eval_duration = 1.0;
          verify_duration = 1.0;
        }
        const auto t0 = std::chrono::steady_clock::now();
        Rng rng{static_cast<uint64_t>(seed)};
        std::vector<Evaluation> all, batch(1);
        // candidate 0 is the centre of the box (not the file's values, which this search
        // produced: the search must not depend on its own result)
        for (const auto& d : kBox) batch[0].x.push_back(0.5 * (d.lo + d.hi));
        const int n1 = std::max(1, evaluations / 3), batch_size = 8;
        while (int(all.size()) < evaluations) {
          const bool explore = int(all.size()) < n1;
          const Evaluation* best = nullptr;
          for (const auto& a : all)
            if (a.score > 0 && (!best || a.score > best->score)) best = &a;
          while (int(batch.size()) < batch_size && int(all.size() + batch.size()) < evaluations) {
            Evaluation c;
            c.phase = explore || !best ? 1 : 2;
            for (size_t i = 0; i < kBox.size(); ++i) {
              const double lo = kBox[i].lo, hi = kBox[i].hi;
              const double v = c.phase == 1 ? lo + (hi - lo) * rng.uniform()
                                            : best->x[i] + 0.07 * (hi - lo) * rng.normal();
              c.x.push_back(std::clamp(v, lo, hi));
            }
            batch.push_back(std::move(c));
          }
          evaluateAll(e.params, batch, eval_duration, threads);
          for (auto& c : batch) all.push_back(std::move(c));
          batch.clear();
          double top = 0;
          for (const auto& a : all) top = std::max(top, a.score);
          e.say(fmt::format("{}/{} candidates, best score {:.4f}", all.size(), evaluations, top));
        }
        const double search_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        std::vector<std::string> cols = {"evaluation", "phase"};
        for (const auto& d : kBox) cols.push_back(d.key);
        for (const char* c :
             {"score", "completed", "t_end", "speed_mps", "flight_fraction", "lateral_drift_m",
              "distance_m", "max_abs_trunk_roll_deg", "stride_period_s"})
          cols.push_back(c);
        CsvTable table(cols);
        for (size_t i = 0; i < all.size(); ++i) {
          const auto& a = all[i];
          std::vector<double> row = {double(i), double(a.phase)};
          row.insert(row.end(), a.x.begin(), a.x.end());
          const auto& g = a.result.gait;
          for (double v : {a.score, double(a.result.outcome == Outcome::kCompleted), a.result.t_end,
                           g.speed_mps, g.flight_fraction, g.lateral_drift_m, g.distance_m,
                           g.max_abs_roll_rad * 180 / M_PI, g.stride_period_s})
            row.push_back(v);
          table.addRow(row);
        }
        e.writeTable("search-walk.csv", table);

        // the ten best, walked for the verification duration; the first that walks is chosen
        std::vector<size_t> order(all.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(),
                         [&](size_t a, size_t b) { return all[a].score > all[b].score; });
        std::vector<Evaluation> finalists;
        for (size_t i = 0; i < std::min<size_t>(10, order.size()); ++i)
          finalists.push_back(all[order[i]]);
        evaluateAll(e.params, finalists, verify_duration, threads);
        size_t pick = 0;
        for (size_t i = 0; i < finalists.size(); ++i) {
          const auto& r = finalists[i].result;
          const bool ok = calcWalkVerdict(r.gait, r.outcome == Outcome::kCompleted).walks();
          e.say(fmt::format(
              "finalist {} (candidate {}, search score {:.4f}): {} s: {}, score "
              "{:.4f} ({} at {:.1f} s)",
              i, order[i], all[order[i]].score, verify_duration, ok ? "walks" : "does not walk",
              finalists[i].score, outcomeName(r.outcome), r.t_end));
          if (ok) {
            pick = i;
            break;
          }
        }
        const size_t best = order[pick];
        const Params best_p = applyCandidate(e.params, all[best].x);
        const WalkResult& r = finalists[pick].result;
        const bool completed = r.outcome == Outcome::kCompleted;
        const WalkVerdict v = calcWalkVerdict(r.gait, completed);
        const std::string note = fmt::format(
            "search_walk: seed {}, {} candidates of {} s, {:.0f} s on {} threads; chosen: "
            "candidate {} (search score {:.4f}, {} s score {:.4f})\n{} s verification: {} at "
            "{:.2f} s, speed "
            "{:.3f} m/s, flight {:.2f} %, drift {:.1f} % of {:.2f} m, max roll {:.1f} deg: {}",
            seed, all.size(), eval_duration, search_s, threads, best, all[best].score,
            verify_duration, finalists[pick].score, verify_duration, outcomeName(r.outcome),
            r.t_end, r.gait.speed_mps, 100 * r.gait.flight_fraction,
            r.gait.distance_m > 0 ? 100 * r.gait.lateral_drift_m / r.gait.distance_m : 0.0,
            r.gait.distance_m, r.gait.max_abs_roll_rad * 180 / M_PI,
            v.walks() ? "walks" : "does not meet the walking criteria");
        writeTextFile(e.dataPath("search-walk-best.toml"),
                      formatParams(best_p, e.provenance.header("search-walk-best.toml") + note));
        e.say(note);
        for (size_t i = 0; i < kBox.size(); ++i)
          e.say(fmt::format("  {} = {:.6g}", kBox[i].key, all[best].x[i]));

        const std::string file = gpQuote(e.dataPath("search-walk.csv"));
        e.render({"search-walk",
                  fmt::format("set xlabel 'candidate'\nset ylabel 'score (< 1: fell at "
                              "score x duration; > 1: completed; >= 2: meets every criterion)'\n"
                              "set yrange [0:3.05]\nset key bottom right\n"
                              "plot {0} using \"evaluation\":(column(\"phase\") == 1 ? "
                              "column(\"score\") : 1/0) with points ls 1 pt 7 ps 0.5 title "
                              "'phase 1: uniform', {0} using \"evaluation\":(column(\"phase\") "
                              "== 2 ? column(\"score\") : 1/0) with points ls 2 pt 7 ps 0.5 "
                              "title 'phase 2: around the best'\n",
                              file),
                  7.0, 4.0});
      });
}
