// make bench: the real-time factor of the 60 s walk on one core, and where the time goes.
#include <fmt/format.h>

#include <chrono>

#include "sim/walker.hpp"

using namespace cpgwalk;
using clock_type = std::chrono::steady_clock;

int main() {
  const Params p = defaultParams();
  Walker w(p);
  WalkOptions o(p);
  o.duration = 60.0;
  o.log_every = 0.005;
  const WalkResult r = w.run(o);
  const double per_sample_us = 1e6 * r.wall_s / std::max(1L, r.samples_run);
  fmt::print(
      "bench walk: {} after {:.1f} s simulated in {:.2f} s wall: {:.1f}x real time, "
      "{:.1f} us per 0.5 ms sample\n",
      outcomeName(r.outcome), r.t_end, r.wall_s, r.t_end / r.wall_s, per_sample_us);
  fmt::print("  dynamics (Simbody realize + integration): {:.0f} %\n",
             100 * r.wall_dynamics_s / r.wall_s);
  fmt::print("  sampling, CPG update, controllers, logging: {:.0f} %\n",
             100 * r.wall_control_s / r.wall_s);

  // one Simbody evaluation of the equations of motion, realized from Stage::Position up
  const RobotModel& m = w.model();
  SimTK::State s = m.makeInitialState();
  const int n = 20000;
  const auto t0 = clock_type::now();
  for (int k = 0; k < n; ++k) {
    s.updQ()[0] += 0.0;  // invalidates Stage::Position
    m.system().realize(s, SimTK::Stage::Acceleration);
  }
  const double realize_us = 1e6 * std::chrono::duration<double>(clock_type::now() - t0).count() / n;
  fmt::print(
      "  one realize(Position .. Acceleration): {:.1f} us ({} evaluations per sample "
      "with {}); the 100x target needs 5 us per sample in all\n",
      realize_us, p.sim.substeps,
      std::array<const char*, 3>{"symplectic-euler", "rk4", "rkmerson"}[int(p.sim.integrator)]);
  // the same, stage by stage
  const std::array<SimTK::Stage, 4> stages = {SimTK::Stage::Position, SimTK::Stage::Velocity,
                                              SimTK::Stage::Dynamics, SimTK::Stage::Acceleration};
  double previous = 0.0;
  for (const auto stage : stages) {
    const auto t1 = clock_type::now();
    for (int k = 0; k < n; ++k) {
      s.updQ()[0] += 0.0;
      m.system().realize(s, stage);
    }
    const double us = 1e6 * std::chrono::duration<double>(clock_type::now() - t1).count() / n;
    fmt::print("    up to {:<12} {:5.1f} us (this stage {:4.1f} us)\n", stage.getName(), us,
               us - previous);
    previous = us;
  }
  return 0;
}
