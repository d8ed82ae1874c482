// Parameter sets drawn at random around the defaults: every one ends in a one-line ParamError
// or in an outcome of the walk (completed, fell, diverged), never in another exception.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>
#include <type_traits>

#include "params/params.hpp"
#include "sim/walker.hpp"
#include "util/parallel.hpp"

using namespace cpgwalk;

namespace {

// `--set` overrides that change each key with probability 0.04 (about four keys a set): reals
// scaled by a log-normal factor (sigma 0.7, so bounds and relations are crossed now and then) or
// set to 0 or its sign flipped; choices and flags drawn uniformly
std::vector<std::string> drawOverrides(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 0.7);
  std::vector<std::string> sets;
  const Params defaults = defaultParams();
  visitParams(defaults, [&](const std::string& key, const Bounds& b, const auto& field) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(field)>>;
    if (u(rng) > 0.04) return;
    if constexpr (std::is_same_v<T, double>) {
      const double x = field / b.scale, r = u(rng);
      const double v = r < 0.05 ? 0.0 : r < 0.1 ? -x : x * std::exp(n(rng));
      sets.push_back(fmt::format("{}={}", key, v));
    } else if constexpr (std::is_same_v<T, int>) {
      sets.push_back(fmt::format("{}={}", key, 1 + int(u(rng) * 3)));
    } else if constexpr (std::is_same_v<T, bool>) {
      sets.push_back(fmt::format("{}={}", key, u(rng) < 0.5 ? "true" : "false"));
    } else {
      size_t count = 0;
      while (count < b.choices.size() && !b.choices[count].empty()) ++count;
      sets.push_back(fmt::format("{}={}", key, b.choices[size_t(u(rng) * count)]));
    }
  });
  return sets;
}

}  // namespace

TEST_CASE("random parameter sets end in a clean rejection or an outcome, never an exception") {
  std::mt19937_64 rng(20260613);
  int rejected = 0, completed = 0, ended = 0;
  for (int i = 0; i < 300; ++i) {
    const auto sets = drawOverrides(rng);
    std::string shown;
    for (const auto& s : sets) shown += " --set " + s;
    INFO("set " << i << ":" << shown);
    Params p = defaultParams();
    try {
      applyOverrides(p, sets);
    } catch (const ParamError& e) {
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
      ++rejected;
      continue;
    } catch (const std::exception& e) {
      FAIL("validation threw " << e.what());
    }
    try {
      p.sim.duration = 0.2;
      WalkOptions o(p);
      const WalkRecord r = Walker(p).run(o);
      ++(r.outcome == Outcome::kCompleted ? completed : ended);
    } catch (const std::exception& e) {
      FAIL("the walk threw " << e.what());
    }
  }
  // the draw reaches both sides: some sets are rejected, some walk
  CHECK(rejected > 20);
  CHECK(completed > 20);
  WARN(fmt::format("{} rejected, {} completed, {} fell or diverged", rejected, completed, ended));
}

TEST_CASE("an exception in a worker thread reaches the caller, after every thread joined") {
  std::atomic<int> done{0};
  // each job takes 2 ms: the other thread cannot run hundreds of them in the moment the failing
  // one takes to stop the others, however the two are scheduled
  auto job = [&](size_t i) {
    if (i == 3) throw ParamError("job 3 failed");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ++done;
  };
  CHECK_THROWS_WITH(runParallel(1000, 2, job), "job 3 failed");
  // the workers stop starting jobs after the failure: of 999 that could run, only those begun
  // before it (0-2) or beside it on the other thread; without the stop all 999 would run
  CHECK(done >= 3);
  CHECK(done < 100);
  std::vector<int> out(50);
  runParallel(out.size(), 3, [&](size_t i) { out[i] = int(i) * 2; });
  for (size_t i = 0; i < out.size(); ++i) CHECK(out[i] == int(i) * 2);
}
