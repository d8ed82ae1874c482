// make bench: how many simulated seconds of the CPG alone run per wall-clock second.
#include <fmt/format.h>

#include <chrono>

#include "cpg/network.hpp"

int main() {
  using clock = std::chrono::steady_clock;
  const cpgwalk::Params p = cpgwalk::defaultParams();
  const double duration = 200.0;  // simulated [s]
  double best = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = clock::now();
    const auto trace = cpgwalk::simulateCpg(p.cpg, duration, p.sim.cpg_dt, 0.01);
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    best = std::max(best, duration / wall);
    if (trace.t.empty()) return 1;
  }
  fmt::print("bench cpg: {:.0f} simulated s per wall s (RK4, dt = {} s, 16 states, best of 3)\n",
             best, p.sim.cpg_dt);
  return 0;
}
