// make bench: the 60 s walk's real-time factor (the whole `cpgwalk walk` process), where the
// time of one sample goes (each Simbody stage, the project's own code), and the floor: one
// Simbody realize from Stage::Position to Stage::Acceleration per sample, with the walk's ratio
// to it.
//
//   bench_walk [LOG]
//
// LOG (make bench: build/bench.csv) gets one row of these numbers with the date, the machine
// and the build (tools/bench-table.sh makes README's speed table from the last row of each).
#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "linalg/small_lapack.hpp"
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "2 cores Intel(R) Xeon(R) ..." (no commas: a CSV field)
std::string describeMachine() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, cpu = "unknown CPU";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  std::string out = fmt::format("{} cores {}", std::thread::hardware_concurrency(), cpu);
  out.erase(std::remove(out.begin(), out.end(), ','), out.end());
  return out;
}

std::string todayUtc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    fmt::print(stderr, "usage: bench_walk [LOG]\n");
    return 2;
  }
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
  std::vector<double> rtfs;
  const int reps = 5;
  for (int rep = 0; rep < reps; ++rep) {
    const double cpu0 = childCpuSeconds();
    const auto t0 = clock_type::now();
    if (std::system(cmd.c_str()) != 0) {
      fmt::print(stderr, "bench walk: `{}` failed\n", cmd);
      return 1;
    }
    const double wall = secondsSince(t0);
    rtfs.push_back(duration / wall);
    process_s = std::min(process_s, wall);
    process_cpu_s = std::min(process_cpu_s, childCpuSeconds() - cpu0);
    realize_us = std::min(realize_us, calcRealizeMicroseconds());
  }
  const double rtf = duration / process_s, rtf_median = median(rtfs);
  fmt::print(
      "  60 s walk, whole process (best of {}): {:.2f} s wall, {:.1f}x real time (median "
      "{:.1f}x; {:.2f} s of CPU: {:.1f}x per CPU second)\n",
      reps, process_s, rtf, rtf_median, process_cpu_s, duration / process_cpu_s);
  if (process_cpu_s < 0.9 * process_s)
    fmt::print("  (the machine is busy: the wall time includes waiting for a core)\n");

  // one sample in the process: untimed for the total, and the split from one run timed stage
  // by stage (its stages and the rest of its own wall time: a split of two runs would take the
  // machine's changes of speed between them for the project's time)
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
  const double project_us = us(timed.wall_s) - simbody_us;
  fmt::print("  one {} ms sample in the walk: {:.2f} us ({:.2f} us timed stage by stage)\n",
             1e3 * ts, sample_us, us(timed.wall_s));
  fmt::print(
      "    Simbody   Position {:.2f}, Velocity {:.2f}, Dynamics {:.2f}, Acceleration {:.2f} us\n",
      us(st.position), us(st.velocity), us(st.dynamics - timed.wall_force_s), us(st.acceleration));
  fmt::print(
      "    project   {:.2f} us: the robot's Force::Custom {:.2f} us (inside Dynamics), the rest "
      "{:.2f} us (sampling, CPG and controllers, log rows, integrator update)\n",
      project_us, us(timed.wall_force_s), us(timed.wall_s - st.total()));

  // the exact small LU and inverse (src/linalg/small_lapack.hpp) against LAPACK's, in this
  // process: 10 s walks with and without it in turn, three pairs, the median of the pairs'
  // gains (it stays where the gain is at least 5 %)
  std::vector<double> lapack_gains;
  WalkOptions ten(p);
  ten.duration = 10.0;
  for (int rep = 0; rep < 3; ++rep) {
    double took[2];
    for (const bool on : {true, false}) {
      setSmallLapackEnabled(on);
      const auto t0 = clock_type::now();
      w.run(ten);
      took[on ? 0 : 1] = secondsSince(t0);
    }
    lapack_gains.push_back(1.0 - took[0] / took[1]);
  }
  setSmallLapackEnabled(true);
  const double lapack_gain = median(lapack_gains);
  fmt::print(
      "  small_lapack: the walk takes {:.1f} % less time with it than with LAPACK's "
      "dgetrf/dgetri (median of 3 pairs of 10 s walks)\n",
      100 * lapack_gain);

  const double bound = ts / (1e-6 * realize_us);
  fmt::print(
      "  the floor: one realize(Position .. Acceleration) {:.2f} us (standing state), {:.1f}x "
      "real time; the walk / the floor = {:.2f}\n",
      realize_us, bound, rtf / bound);
  fmt::print("  build: {}\n", CPGWALK_SIMBODY_SOURCE ? "source-built Simbody" : "Debian's package");

  if (argc == 2) {
    // one row: build,rtf_best,rtf_median,sample_us,position_us,velocity_us,dynamics_us,
    // acceleration_us,project_us,force_us,floor_us,floor_rtf,walk_over_floor,date,machine,flags
    std::string flags = CPGWALK_SIMBODY_BUILD;
    flags.erase(std::remove(flags.begin(), flags.end(), ','), flags.end());
    const bool fresh = !std::filesystem::exists(argv[1]);
    std::ofstream log(argv[1], std::ios::app);
    if (fresh)
      log << "build,rtf_best,rtf_median,sample_us,position_us,velocity_us,dynamics_us,"
             "acceleration_us,project_us,force_us,floor_us,floor_rtf,walk_over_floor,date,"
             "machine,simbody\n";
    log << fmt::format(
        "{},{:.1f},{:.1f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.1f},{:.2f},{},"
        "{},"
        "{}\n",
        CPGWALK_SIMBODY_SOURCE ? "source" : "package", rtf, rtf_median, sample_us, us(st.position),
        us(st.velocity), us(st.dynamics - timed.wall_force_s), us(st.acceleration), project_us,
        us(timed.wall_force_s), realize_us, bound, rtf / bound, todayUtc(), describeMachine(),
        flags);
    if (!log) {
      fmt::print(stderr, "bench walk: {}: cannot write\n", argv[1]);
      return 1;
    }
    fmt::print("  logged in {}\n", argv[1]);
  }
  return 0;
}
