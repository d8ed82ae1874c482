#include "sim/walker.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cpgwalk/version.hpp"
#include "gait/cadence.hpp"
#include "gait/criteria.hpp"
#include "io/memory.hpp"
#include "io/walk_log.hpp"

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

Walker::Walker(const Params& p) : p_(p), model_(std::make_unique<RobotModel>(p)) {}
Walker::~Walker() = default;

WalkResult Walker::run(const WalkOptions& opts) {
  const auto t_start = clock_type::now();
  WalkRun run(*model_, {opts.switches, opts.feedback, opts.timing});

  WalkResult res;
  const std::vector<LogColumn> schema = walkLogSchema(*model_);
  std::array<double, 2> slide{};  // running integral of each foot's slip speed [m]
  res.log = CsvTable(walkLogColumns(*model_));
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
  std::vector<double> row(res.log.columns().size());
  double prev_theta = 0.0, prev_t = 0.0;  // the left hip NO's output at the previous sample

  for (long k = 0;; ++k) {
    const SimTK::State& s = run.state();
    // (1) sample, (2) update the CPG and the controllers, hold the torques
    if (k % progress_stride == 0) {
      // the pages of the next simulated second of samples and log rows, mapped in one call
      // each (io/memory.hpp): a walk that falls early maps no more than it fills
      populateElements(res.samples, k, k + progress_stride);
      res.log.prepareRows((k + progress_stride) / log_stride + 1);
    }
    const WalkSample& ws = run.sample();
    const double t = ws.t;
    if (ws.diverged) {
      res.outcome = Outcome::kDiverged;
      res.reason = fmt::format("non-finite or runaway state at t = {:.4f} s", t);
      res.t_end = t;
      break;
    }
    const TrunkPose& pose = ws.pose;
    const RobotSample& smp = ws.robot;
    const Controller::Output& out = ws.out;
    // the left hip NO's upward zero crossings, from every sample (gait/entrainment.hpp)
    const double theta = out.theta_hat[kLeftHip];
    if (k > 0 && prev_theta < 0 && theta >= 0)
      res.no_up_crossings.push_back(prev_t + (t - prev_t) * -prev_theta / (theta - prev_theta));
    prev_theta = theta;
    prev_t = t;
    if (push_to > push_from && (k == push_from || k == push_to))  // the push starts or ends
      run.setTrunkForce(k == push_from ? opts.push.force : SimTK::Vec3(0.0));

    double power = 0.0;
    for (int j = 0; j < kNumJoints; ++j) power += std::fabs(out.tau[j] * smp.qd[j]);
    const std::array<double, 2>& sole_z = ws.sole_z;
    const SimTK::Vec3 &al = ws.foot_p[kLeft], &ar = ws.foot_p[kRight];
    // the running slide integral (rectangle rule at the loop's sample time)
    if (k > 0)
      for (int side : {kLeft, kRight}) slide[side] += smp.slip[side] * ts;
    res.samples.push_back({t,
                           pose.p[0],
                           pose.p[1],
                           pose.p[2],
                           pose.pitch,
                           pose.roll,
                           smp.fn,
                           opts.switches.actuation ? power : 0.0,
                           smp.slip,
                           sole_z,
                           {al[0], ar[0]},
                           {al[1], ar[1]},
                           slide});
    if (k % log_stride == 0) {
      const std::vector<SimTK::Vec3> skeleton = model_->calcSkeleton(s);
      const LogInputs in{t, pose, smp, out, skeleton, sole_z, slide};
      for (size_t c = 0; c < schema.size(); ++c) row[c] = schema[c].get(in, schema[c].index);
      res.log.addRow(row);
    }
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
  // no stride period for a gait that does not step cleanly (gait/cadence.hpp)
  res.gait = calcSteppingGait(calcGaitSummary(res.samples, calcGaitOptions(p_)),
                              p_.analysis.stride_spread);
  res.verdict = calcWalkVerdict(res.gait, res.outcome == Outcome::kCompleted, p_.criteria);
  res.wall_stages = run.integrator().getStageSeconds();
  res.wall_force_s = model_->forces().getForceSeconds();
  res.wall_s = seconds(clock_type::now() - t_start);
  return res;
}

std::string WalkResult::summaryJson() const {
  // non-finite numbers are null
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  const double rtf = wall_s > 0 ? t_end / wall_s : 0.0;
  nlohmann::ordered_json j;
  j["version"] = std::string("cpgwalk ") + kVersion;
  j["outcome"] = outcomeName(outcome);
  j["reason"] = reason;
  j["t_end"] = num(t_end);
  j["distance_m"] = num(gait.distance_m);
  j["lateral_drift_m"] = num(gait.lateral_drift_m);
  j["steps"] = gait.steps;
  j["stride_period_s"] = num(gait.stride_period_s);
  j["speed_mps"] = num(gait.speed_mps);
  j["flight_fraction"] = num(gait.flight_fraction);
  j["double_support_fraction"] = num(gait.double_support_fraction);
  j["entrainment_step"] =
      gait.entrainment_step >= 0 ? nlohmann::json(gait.entrainment_step) : nlohmann::json();
  j["max_abs_trunk_roll_deg"] = num(gait.max_abs_roll_rad * 180 / M_PI);
  j["max_abs_trunk_pitch_deg"] = num(gait.max_abs_pitch_rad * 180 / M_PI);
  j["swing_fraction_l"] = num(gait.swing_fraction[0]);
  j["swing_fraction_r"] = num(gait.swing_fraction[1]);
  j["slip_distance_m"] = num(gait.slip_distance_m);
  j["mechanical_work_j"] = num(gait.mechanical_work_j);
  j["cost_of_transport"] = num(gait.cost_of_transport);
  // the footfalls of the second half (gait/footfall.hpp) and the walking criteria
  const FootfallSummary& f = gait.footfall;
  nlohmann::ordered_json ff;
  for (const auto& [name, n] : {std::pair<const char*, int>{"stances", f.stances},
                                {"scuffs", f.scuffs},
                                {"max_contacts_per_stance", f.max_contacts},
                                {"in_stance_hops", f.hops}})
    ff[name] = n;
  // clang-format off
  const std::pair<const char*, double> measures[] = {
      {"mean_contacts_per_stance", f.mean_contacts}, {"longest_in_stance_gap_s", f.longest_gap},
      {"stance_time_s", f.stance_time},              {"swing_time_s", f.swing_time},
      {"duty_factor", f.duty_factor},                {"stride_length_m", f.stride_length},
      {"step_length_m", f.step_length},              {"slide_median_m", f.slide_median},
      {"slide_p90_m", f.slide_p90},                  {"slide_max_m", f.slide_max},
      {"peak_slip_speed_mps", f.peak_slip_speed},    {"clearance_min_m", f.clearance_min},
      {"clearance_p10_m", f.clearance_p10},          {"clearance_median_m", f.clearance_median}};
  // clang-format on
  for (const auto& [name, x] : measures) ff[name] = num(x);
  j["footfall"] = ff;
  j["walks"] = verdict.walks();
  // what the claims measure on every sample rather than on the log (report/outcomes.hpp)
  nlohmann::ordered_json es;
  es["left_hip_no_up_crossings_s"] = no_up_crossings;
  std::vector<double> td_t, td_period;
  std::vector<int> td_side;
  for (const Touchdown& d : gait.touchdowns) {
    td_t.push_back(d.t);
    td_side.push_back(d.side);
    td_period.push_back(d.stride_period);
  }
  es["touchdown_t_s"] = td_t;
  es["touchdown_side"] = td_side;
  es["touchdown_stride_period_s"] = td_period;
  j["every_sample"] = es;
  nlohmann::ordered_json checks = nlohmann::ordered_json::array();
  for (const auto& c : verdict.checks)
    checks.push_back({{"name", c.name}, {"pass", c.pass}, {"text", c.text}});
  j["criteria"] = checks;
  j["wall_s"] = num(wall_s);
  j["realtime_factor"] = num(rtf);
  return j.dump(2) + "\n";
}

WalkResult runGaitWalk(const Params& p, double duration) {
  Walker w(p);
  WalkOptions o(p);
  o.duration = duration;
  o.log_every = duration;  // the log is not needed
  WalkResult r = w.run(o);
  r.log = CsvTable({});
  r.samples.clear();
  for (auto& f : r.gait.feet) f = {};
  return r;
}

}  // namespace cpgwalk
