// make bench: the 60 s walk's real-time factor (the whole `cpgwalk walk` process), where the
// time of one sample goes (each Simbody stage, the project's own code), and the floor: one
// Simbody realize from Stage::Position to Stage::Acceleration per sample. The targets are
// the speed targets: >= 32x with Debian's Simbody; >= 80x and within 15 % of the floor with the
// source build of `make simbody-release`.
#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "sim/walker.hpp"

using namespace cpgwalk;
using clock_type = std::chrono::steady_clock;

namespace {

double secondsSince(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

// user + system time of the finished child processes [s]
double childCpuSeconds() {
  rusage r{};
  getrusage(RUSAGE_CHILDREN, &r);
  return r.ru_utime.tv_sec + r.ru_stime.tv_sec + 1e-6 * (r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

const char* metText(bool met) {
  return met ? "met" : "NOT met";
}

}  // namespace

int main() {
  const Params p = defaultParams();
  const double duration = 60.0, ts = p.sim.ts;
#ifdef NDEBUG
  const char* client = "-DNDEBUG";
#else
  const char* client = "without NDEBUG";
#endif
  fmt::print("bench walk: Simbody {} ({}); the project {} {}\n", CPGWALK_SIMBODY_VERSION,
             CPGWALK_SIMBODY_BUILD, CPGWALK_PROJECT_FLAGS, client);

  // the floor: one realize per sample and nothing else, in blocks of 20000
  Walker w(p);
  const RobotModel& m = w.model();
  SimTK::State s = m.makeInitialState();
  auto calcRealizeMicroseconds = [&] {
    const int reps = 20000;
    const auto t0 = clock_type::now();
    for (int k = 0; k < reps; ++k) {
      s.updQ()[0] += 0.0;  // invalidates Stage::Position
      m.system().realize(s, SimTK::Stage::Acceleration);
    }
    return 1e6 * secondsSince(t0) / reps;
  };

  // the whole process, log and summary written, each run followed by a block of the floor; the
  // best of five of each, so that both come from the machine's fast moments (on this virtual
  // machine the same walk takes 0.84 s or 1.2 s, as the host lets it)
  const std::filesystem::path dir = CPGWALK_BENCH_TMP;
  std::filesystem::create_directories(dir);
  const std::string cmd = fmt::format(
      "{} walk --duration {} --out {}/walk.csv --summary {}/walk-summary.json --quiet >/dev/null",
      CPGWALK_BINARY, duration, dir.string(), dir.string());
  double process_s = 1e30, process_cpu_s = 1e30, realize_us = 1e30;
  const int reps = 5;
  for (int rep = 0; rep < reps; ++rep) {
    const double cpu0 = childCpuSeconds();
    const auto t0 = clock_type::now();
    if (std::system(cmd.c_str()) != 0) {
      fmt::print(stderr, "bench walk: `{}` failed\n", cmd);
      return 1;
    }
    process_s = std::min(process_s, secondsSince(t0));
    process_cpu_s = std::min(process_cpu_s, childCpuSeconds() - cpu0);
    realize_us = std::min(realize_us, calcRealizeMicroseconds());
  }
  const double rtf = duration / process_s;
  fmt::print(
      "  60 s walk, whole process (best of {}): {:.2f} s wall, {:.1f}x real time ({:.2f} s of "
      "CPU: {:.1f}x per CPU second)\n",
      reps, process_s, rtf, process_cpu_s, duration / process_cpu_s);
  if (process_cpu_s < 0.9 * process_s)
    fmt::print("  (the machine is busy: the wall time includes waiting for a core)\n");

  // one sample in the process: untimed for the total, timed stage by stage for the split
  WalkOptions o(p);
  o.duration = duration;
  const WalkRecord plain = w.run(o);
  o.timing = true;
  const WalkRecord timed = w.run(o);
  const double n = double(std::max(1L, plain.samples_run));
  const double sample_us = 1e6 * plain.wall_s / n;
  const StageSeconds& st = timed.wall_stages;
  auto us = [&](double x) { return 1e6 * x / n; };
  const double simbody_us = us(st.total() - timed.wall_force_s);
  fmt::print("  one {} ms sample in the walk: {:.2f} us\n", 1e3 * ts, sample_us);
  fmt::print(
      "    Simbody   Position {:.2f}, Velocity {:.2f}, Dynamics {:.2f}, Acceleration {:.2f} us\n",
      us(st.position), us(st.velocity), us(st.dynamics - timed.wall_force_s), us(st.acceleration));
  fmt::print(
      "    project   {:.2f} us: the robot's Force::Custom {:.2f} us (inside Dynamics), the rest "
      "{:.2f} us (sampling, CPG and controllers, log rows, integrator update)\n",
      sample_us - simbody_us, us(timed.wall_force_s), sample_us - us(st.total()));

  const double bound = ts / (1e-6 * realize_us);
  fmt::print(
      "  realize-only bound: one realize(Position .. Acceleration) {:.2f} us (standing state), "
      "{:.1f}x real time; the walk reaches {:.0f} % of it\n",
      realize_us, bound, 100 * rtf / bound);
  if (CPGWALK_SIMBODY_SOURCE)
    fmt::print("  targets (source build): >= 80x {}; within 15 % of the bound {}\n",
               metText(rtf >= 80), metText(rtf >= 0.85 * bound));
  else
    fmt::print("  target (Debian's package): >= 32x {}\n", metText(rtf >= 32));
  return 0;
}
