#include "sim/walker.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "io/memory.hpp"
#include "robot/walk_log.hpp"
#include "util/crossing.hpp"

namespace cpgwalk {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds(clock_type::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kFell:
      return "fell";
    case Outcome::kDiverged:
      return "diverged";
  }
  return "?";
}

namespace {

// what one row of the log is made from
struct LogInputs {
  double t;
  const TrunkPose& pose;
  const RobotSample& smp;
  const Controller::Output& out;
  const std::vector<SimTK::Vec3>& skeleton;
  const std::array<double, 2>& sole_z;
  const std::array<double, 2>& slide;
};

// one column: its name and how its value is read from the inputs (index: joint, side, ...)
struct LogColumn {
  std::string name;
  double (*get)(const LogInputs&, int index);
  int index;
};

// the walk log's columns in order: the header and every row come from this one list
std::vector<LogColumn> walkLogSchema(const RobotModel& m) {
  namespace wl = walklog;
  std::vector<LogColumn> c;
  c.push_back({wl::time(), [](const LogInputs& in, int) { return in.t; }, 0});
  for (int a = 0; a < wl::kNumTrunkCoords; ++a)
    c.push_back({wl::trunk(wl::TrunkCoord(a)),
                 [](const LogInputs& in, int i) { return in.pose.coord(i); }, a});
  for (int j = 0; j < kNumJoints; ++j) {
    c.push_back({wl::q(j), [](const LogInputs& in, int i) { return in.smp.q[i]; }, j});
    c.push_back({wl::qd(j), [](const LogInputs& in, int i) { return in.smp.qd[i]; }, j});
    c.push_back({wl::tau(j), [](const LogInputs& in, int i) { return in.out.tau[i]; }, j});
  }
  for (int o = 0; o < 4; ++o)
    c.push_back(
        {wl::thetaHat(o), [](const LogInputs& in, int i) { return in.out.theta_hat[i]; }, o});
  for (int o = 0; o < 4; ++o)
    c.push_back(
        {wl::thetaRef(o), [](const LogInputs& in, int i) { return in.out.theta_ref[i]; }, o});
  for (int sd : {kLeft, kRight})
    c.push_back(
        {wl::ankleRef(sd), [](const LogInputs& in, int i) { return in.out.ankle_ref[i]; }, sd});
  for (int sd : {kLeft, kRight})
    c.push_back({wl::fn(sd), [](const LogInputs& in, int i) { return in.smp.fn[i]; }, sd});
  for (int sd : {kLeft, kRight})
    c.push_back({wl::slip(sd), [](const LogInputs& in, int i) { return in.smp.slip[i]; }, sd});
  for (int sd : {kLeft, kRight})
    c.push_back({wl::support(sd),
                 [](const LogInputs& in, int i) { return double(in.out.support[i]); }, sd});
  for (int sd : {kLeft, kRight})
    c.push_back({wl::soleHeight(sd), [](const LogInputs& in, int i) { return in.sole_z[i]; }, sd});
  for (int sd : {kLeft, kRight})
    c.push_back({wl::slide(sd), [](const LogInputs& in, int i) { return in.slide[i]; }, sd});
  const auto& names = m.skeletonNames();
  for (size_t n = 0; n < names.size(); ++n)
    for (int a = 0; a < 3; ++a)
      c.push_back({wl::point(names[n], a),
                   [](const LogInputs& in, int i) { return in.skeleton[i / 3][i % 3]; },
                   int(3 * n + a)});
  return c;
}

}  // namespace

std::vector<std::string> walkLogColumns(const RobotModel& m) {
  std::vector<std::string> names;
  for (const auto& c : walkLogSchema(m)) names.push_back(c.name);
  return names;
}

namespace {

// what every sample adds to the record: its GaitSample (with the running slide integral) and
// the left hip NO's upward zero crossings (gait/entrainment.hpp)
class SampleRecorder {
 public:
  SampleRecorder(WalkRecord& rec, double ts, bool actuation)
      : rec_(rec), ts_(ts), actuation_(actuation) {}

  void record(long k, const WalkSample& ws) {
    const RobotSample& smp = ws.robot;
    const Controller::Output& out = ws.out;
    const double t = ws.t, theta = out.theta_hat[kLeftHip];
    if (k > 0 && isUpCrossing(prev_theta_, theta))
      rec_.no_up_crossings.push_back(calcCrossingTime(prev_t_, prev_theta_, t, theta));
    prev_theta_ = theta;
    prev_t_ = t;
    // the running slide integral (rectangle rule at the loop's sample time)
    if (k > 0)
      for (int side : {kLeft, kRight}) slide_[side] += smp.slip[side] * ts_;
    double power = 0.0;
    for (int j = 0; j < kNumJoints; ++j) power += std::fabs(out.tau[j] * smp.qd[j]);
    const SimTK::Vec3 &al = ws.foot_p[kLeft], &ar = ws.foot_p[kRight];
    GaitSample& gs = rec_.samples.emplace_back();
    gs.t = t;
    gs.x = ws.pose.p[0];
    gs.y = ws.pose.p[1];
    gs.z = ws.pose.p[2];
    gs.pitch = ws.pose.pitch;
    gs.roll = ws.pose.roll;
    gs.fn = smp.fn;
    gs.power = actuation_ ? power : 0.0;
    gs.slip = smp.slip;
    gs.sole_z = ws.sole_z;
    gs.foot_x = {al[0], ar[0]};
    gs.foot_y = {al[1], ar[1]};
    gs.slide = slide_;
  }
  const std::array<double, 2>& getSlide() const { return slide_; }

 private:
  WalkRecord& rec_;
  double ts_;
  bool actuation_;
  std::array<double, 2> slide_{};           // running integral of each foot's slip speed [m]
  double prev_theta_ = 0.0, prev_t_ = 0.0;  // the left hip NO's output at the previous sample
};

// one log row every `stride` samples, its columns from walkLogSchema
class LogRecorder {
 public:
  LogRecorder(const RobotModel& m, CsvTable& log, long stride)
      : m_(m), log_(log), schema_(walkLogSchema(m)), stride_(stride), row_(schema_.size()) {}

  void record(long k, const WalkSample& ws, const SimTK::State& s,
              const std::array<double, 2>& slide) {
    if (k % stride_ != 0) return;
    m_.calcSkeleton(s, skeleton_);
    const LogInputs in{ws.t, ws.pose, ws.robot, ws.out, skeleton_, ws.sole_z, slide};
    for (size_t c = 0; c < schema_.size(); ++c) row_[c] = schema_[c].get(in, schema_[c].index);
    log_.addRow(row_);
  }

 private:
  const RobotModel& m_;
  CsvTable& log_;
  std::vector<LogColumn> schema_;
  long stride_;
  std::vector<double> row_;
  std::vector<SimTK::Vec3> skeleton_;  // reused from row to row
};

}  // namespace

Walker::Walker(const Params& p) : p_(p), model_(std::make_unique<RobotModel>(p)) {}
Walker::~Walker() = default;

WalkRecord Walker::run(const WalkOptions& opts) {
  const auto t_start = clock_type::now();
  WalkRun run(*model_, {opts.switches, opts.feedback, opts.timing, opts.cpg_step});

  WalkRecord res;
  res.log = CsvTable(walkLogColumns(*model_));
  res.log.setUnits(walklog::unit);
  const double ts = p_.sim.ts;
  const long n_samples = std::lround(opts.duration / ts);
  const long log_stride = std::max(1L, std::lround(opts.log_every / ts));
  const long progress_stride = std::lround(1.0 / ts);
  // the push's samples [push_from, push_to)
  const long push_from = std::lround(opts.push.t_start / ts),
             push_to = push_from + std::lround(opts.push.duration / ts);
  res.samples.reserve(n_samples + 1);
  adviseHugePages(res.samples);
  res.log.reserveRows(n_samples / log_stride + 1);
  SampleRecorder samples(res, ts, opts.switches.actuation);
  LogRecorder log(*model_, res.log, log_stride);

  for (long k = 0;; ++k) {
    if (k % progress_stride == 0) {
      // the pages of the next simulated second of samples and log rows, mapped in one call
      // each (io/memory.hpp): a walk that falls early maps no more than it fills
      populateElements(res.samples, k, k + progress_stride);
      res.log.prepareRows((k + progress_stride) / log_stride + 1);
    }
    // (1) sample, (2) update the CPG and the controllers, hold the torques; another CPG's step
    // that fails ends the walk as a divergence, at the sample it failed
    const WalkSample* sampled = nullptr;
    try {
      sampled = &run.sample();
    } catch (const CpgStepError& e) {
      res.outcome = Outcome::kDiverged;
      res.t_end = run.getTime();
      res.reason = fmt::format("the CPG's step failed at sample {} (t = {:.4f} s): {}", k,
                               res.t_end, e.what());
      break;
    }
    const WalkSample& ws = *sampled;
    const double t = ws.t;
    if (ws.diverged) {
      res.outcome = Outcome::kDiverged;
      res.reason = fmt::format("non-finite or runaway state at t = {:.4f} s", t);
      res.t_end = t;
      break;
    }
    if (push_to > push_from && (k == push_from || k == push_to))  // the push starts or ends
      run.setTrunkForce(k == push_from ? opts.push.force : SimTK::Vec3(0.0));
    samples.record(k, ws);
    log.record(k, ws, run.state(), samples.getSlide());
    // falls end the walk after their sample is logged (sim/fall.hpp)
    const std::string fall = run.calcFallReason();
    if (!fall.empty()) {
      res.outcome = Outcome::kFell;
      res.reason = fall;
      res.t_end = t;
      break;
    }
    if (k == n_samples) {
      res.t_end = t;
      break;
    }
    if (opts.progress && k > 0 && k % progress_stride == 0) opts.progress(t);
    // (3) integrate to the next sample under the held torques
    run.advance();
    ++res.samples_run;
  }
  res.wall_stages = run.integrator().getStageSeconds();
  res.wall_force_s = run.getForceSeconds();
  res.wall_s = seconds(clock_type::now() - t_start);
  return res;
}

}  // namespace cpgwalk
