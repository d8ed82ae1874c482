#include "exercise/exercises.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>

#include "cpg/network.hpp"
#include "cpg/summary.hpp"
#include "exercise/single_joint.hpp"
#include "gait/walk_result.hpp"
#include "io/table.hpp"
#include "params/units.hpp"
#include "tools/run_log.hpp"

namespace cpgwalk {

namespace {

// every CPG exercise runs 20 s and measures the second half (as `cpgwalk cpg --duration 20`)
constexpr double kCpgSeconds = 20.0;
// every walking exercise walks 20 s (as `cpgwalk walk --duration 20`)
constexpr double kWalkSeconds = 20.0;

// how far an answer may be off, and why: a fraction of the reference or an absolute amount
struct Tolerance {
  double amount;  // a fraction of |reference| if relative, else in the answer's unit
  bool relative;
  const char* reason;
};
constexpr Tolerance relative(double fraction, const char* reason) {
  return {fraction, true, reason};
}
constexpr Tolerance absolute(double amount, const char* reason) {
  return {amount, false, reason};
}

constexpr Tolerance kPeriodTol = relative(0.02, "periods from zero crossings over 10 s: 2 %");
constexpr Tolerance kSpeedTol =
    absolute(0.02, "speed read from the walk's line (3 digits) and rounding: 0.02 m/s");
constexpr Tolerance kRatioTol = absolute(0.03, "a ratio of two measured periods: 0.03");
constexpr Tolerance kFormulaTol = absolute(0.01, "a formula: 0.01");
constexpr Tolerance kEndTol = absolute(0.05, "read from the walk's line: 0.05 s");
constexpr Tolerance kSummaryTol = relative(0.05, "read from the summary: 5 %");
constexpr Tolerance kLagTol = absolute(0.02, "lags from zero crossings: 0.02 cycles");
constexpr Tolerance kJointTol = relative(0.03, "read from `cpgwalk joint`: 3 %");
constexpr Tolerance kWeightTol = absolute(0.1, "found by trying weights in steps of 0.1: 0.1");
constexpr Tolerance kLineEndTol = absolute(0.005, "read from the walk's line: 5 ms");

ExerciseAnswer answer(std::string key, std::string what, double ref, const Tolerance& tol) {
  const double range = tol.relative ? std::fabs(ref) * tol.amount : tol.amount;
  return {std::move(key), std::move(what), ref, range, tol.reason};
}

Params with(const Params& p, const std::vector<std::string>& sets) {
  Params q = p;
  applyOverrides(q, sets);
  return q;
}

std::string setsText(const std::vector<std::string>& sets) {
  std::string out;
  for (const auto& s : sets) out += " --set " + s;
  return out;
}

// a walk as `cpgwalk walk --duration D` makes it, with its log read back
struct WalkRun {
  WalkResult result;
  DataTable log;
  double hipPeriod() const { return calcColumnOscillation(log, logcol::q("l_hip_pitch")).period; }
};

WalkRun walk(const Params& p, const std::vector<std::string>& sets, double duration) {
  const Params q = with(p, sets);
  WalkOptions o(q);
  o.duration = duration;
  WalkRun r{runWalk(q, o), {}};
  r.log = DataTable::parse(r.result.log.str(), "walk");
  return r;
}

std::string walkLine(const WalkRun& w) {
  const auto& r = w.result;
  return fmt::format("{} at t = {:.3f} s, {:.3f} m, speed {:.3f} m/s, stride {:.3f} s",
                     outcomeName(r.outcome), r.t_end, r.gait.distance_m, r.gait.speed_mps,
                     r.gait.stride_period_s);
}

double deg(double rad) {
  return toDeg(rad);
}

Exercise oneOscillator(const Params& p) {
  Exercise e{
      1, "One oscillator: period and amplitude against u0, beta, tau; Matsuoka's region", {}, {}};
  const double dt = p.sim.cpg_dt;
  const auto base = calcSingleNo(p.cpg, kCpgSeconds, dt);
  CpgParams fast = p.cpg;
  fast.tau *= 0.5;
  fast.tau_adapt *= 0.5;
  CpgParams loud = p.cpg;
  loud.u0 *= 2;
  const auto f = calcSingleNo(fast, kCpgSeconds, dt), l = calcSingleNo(loud, kCpgSeconds, dt);
  const double ratio = l.stats.amplitude / base.stats.amplitude;
  const auto& m = base.matsuoka;
  e.answers = {
      answer("period_s", "simulated period of one NO with the parameter file [s]",
             base.stats.period, kPeriodTol),
      answer("matsuoka_period_s", "Matsuoka's predicted period 2 pi / omega [s]", m.period,
             relative(0.01, "a formula: 1 %")),
      answer("period_half_tau_s", "simulated period with tau and tau' both halved [s]",
             f.stats.period, kPeriodTol),
      answer("amplitude_ratio_double_u0", "amplitude with 2 u0 over amplitude with u0 [-]", ratio,
             absolute(0.02, "the ratio is exact (eqs. 1-3 are homogeneous); 0.02 for reading")),
      answer("w_ef_min", "smallest w_ef that oscillates, 1 + tau/tau' [-]", m.region.w_ef_min,
             kFormulaTol),
      answer("w_ef_max", "largest w_ef that oscillates, 1 + beta [-]", m.region.w_ef_max,
             kFormulaTol),
  };
  e.solution = fmt::format(
      "`cpgwalk cpg --single --duration 20` prints Matsuoka's region {:.4f} < w_ef < {:.4f}, so "
      "w_ef = {} oscillates; Matsuoka's frequency {:.4f} rad/s gives a period of {:.4f} s, the "
      "simulation {:.4f} s. Halving both time constants halves the period ({:.4f} s): the "
      "equations have only tau and tau' as time scales. Doubling u0 multiplies the amplitude "
      "by {:.3f}: eqs. 1-3 are homogeneous of degree one in (u, v, u0), so the whole solution "
      "scales with u0 and the period does not change.",
      m.region.w_ef_min, m.region.w_ef_max, p.cpg.w_ef, m.omega, m.period, base.stats.period,
      f.stats.period, ratio);
  return e;
}

// the two hip NOs alone (knee couplings zero), with cross weights w
CpgParams hipPair(const CpgParams& p, double w) {
  CpgParams q = p;
  q.w_hk = q.w_kh = 0.0;
  q.w_lr = q.w_rl = w;
  return q;
}

Exercise twoOscillators(const Params& p) {
  Exercise e{2, "Two coupled oscillators: antiphase and the weight that stops them", {}, {}};
  const double dt = p.sim.cpg_dt;
  const auto pair = calcCpgSummary(hipPair(p.cpg, 1.0), kCpgSeconds, dt);
  const double single = pair.single.stats.period;
  const double period = pair.osc[kLeftHip].period;
  // the largest equal cross weight at which both hips still oscillate
  double lo = 1.0, hi = 2.0 * std::max(1.0, p.cpg.w_lr);
  auto both = [&](double w) {
    const auto s = calcCpgSummary(hipPair(p.cpg, w), kCpgSeconds, dt);
    return s.osc[kLeftHip].oscillating && s.osc[kRightHip].oscillating;
  };
  for (int i = 0; i < 12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (both(mid) ? lo : hi) = mid;
  }
  e.answers = {
      answer("lag_cycles", "lag of the right hip NO behind the left, w_lr = w_rl = 1 [cycles]",
             pair.lag[kRightHip], kLagTol),
      answer("period_pair_s", "period of the pair with w_lr = w_rl = 1 [s]", period, kPeriodTol),
      answer("period_ratio_pair_single", "that period over one NO's simulated period [-]",
             period / single, kRatioTol),
      answer("w_max", "largest w_lr = w_rl at which both hip NOs still oscillate [-]", lo,
             kWeightTol),
  };
  e.solution = fmt::format(
      "With the knees uncoupled and w_lr = w_rl = 1 the two hip NOs lock in antiphase (lag "
      "{:.3f} cycles) at a period of {:.4f} s, {:.2f} times one NO alone ({:.4f} s, the same "
      "simulation with all cross weights zero: like with like). The inhibition from the other "
      "NO acts as a slow extra input and lengthens the cycle. Beyond w = {:.3f} one hip NO "
      "suppresses the other and both stop: with Table II's w_lr = w_rl = {} the hip pair alone "
      "does not oscillate, the knees' coupling is what keeps the network of Fig. 4 going.",
      pair.lag[kRightHip], period, period / single, single, lo, p.cpg.w_lr);
  return e;
}

Exercise network(const Params& p) {
  Exercise e{
      3, "The four-NO network: phase lags, and why its period differs from one NO's", {}, {}};
  const auto s = calcCpgSummary(p.cpg, kCpgSeconds, p.sim.cpg_dt);
  const double period = s.osc[kLeftHip].period, single = s.single.stats.period;
  e.answers = {
      answer("period_s", "network period [s]", period, kPeriodTol),
      answer("lag_lk", "lag of the left knee NO behind the left hip NO [cycles]", s.lag[kLeftKnee],
             kLagTol),
      answer("lag_rh", "lag of the right hip NO behind the left hip NO [cycles]", s.lag[kRightHip],
             kLagTol),
      answer("lag_rk", "lag of the right knee NO behind the left hip NO [cycles]",
             s.lag[kRightKnee], kLagTol),
      answer("period_ratio_network_single", "network period over one NO's simulated period [-]",
             period / single, kRatioTol),
  };
  e.solution = fmt::format(
      "`cpgwalk cpg --summary --duration 20`: all four NOs oscillate at {:.4f} s; the right "
      "hip lags the left by {:.3f} cycles (antiphase, the two legs alternate), the knees lag "
      "their hips by {:.3f} (left) and {:.3f} - {:.3f} = {:.3f} (right) cycles. One NO alone "
      "runs at {:.4f} s (Matsuoka: {:.4f} s); the network is {:.2f} times slower because every "
      "NO is inhibited by its neighbours, which delays each half-cycle. Comparing the network "
      "with Matsuoka's formula for one NO compares unlike things.",
      period, s.lag[kRightHip], s.lag[kLeftKnee], s.lag[kRightKnee], s.lag[kRightHip],
      s.lag[kRightKnee] - s.lag[kRightHip], single, s.single.matsuoka.period, period / single);
  return e;
}

Exercise singleJoint(const Params& p) {
  Exercise e{
      4, "The single joint of Fig. 2: PD tracking, kd and the sample-and-hold bound", {}, {}};
  const double inertia = calcThighInertia(p.body), kp = p.torque.kp_h, kd = p.torque.kd_h;
  const double ts = p.sim.ts;
  const double ts_max = calcMaxStableTs(inertia, kp, kd), kd_max = calcMaxStableKd(inertia, kp, ts);
  const double cpg_period = calcCpgSummary(p.cpg, kCpgSeconds, p.sim.cpg_dt).osc[kLeftHip].period;
  const auto tr = calcSineTracking(inertia, kp, kd, ts, cpg_period);
  e.answers = {
      answer("inertia_kg_m2", "the thigh's inertia about the hip, Iyy + m (l/2)^2 [kg m^2]",
             inertia, relative(0.02, "arithmetic: 2 %")),
      answer("ts_max_estimate_ms", "the estimate 2 I / kd of the largest stable Ts [ms]",
             2e3 * inertia / kd, relative(0.03, "arithmetic: 3 %")),
      answer("ts_max_ms", "the largest stable Ts of the sample-and-hold loop [ms]", 1e3 * ts_max,
             kJointTol),
      answer("kd_max", "the largest stable kd at the parameter file's Ts [N m s/rad]", kd_max,
             kJointTol),
      answer("tracking_lag_ms", "lag of the joint behind a sine at the CPG period [ms]",
             1e3 * tr.lag_s,
             absolute(std::max(1.0, std::fabs(1e3 * tr.lag_s) * 0.1),
                      "lag from crossings: 10 % (at least 1 ms)")),
  };
  e.solution = fmt::format(
      "The thigh about the hip: I = {:.3g} + {:.3g} x ({:.3g}/2)^2 = {:.4g} kg m^2. Held "
      "over a sample, the derivative term alone changes the rate by -kd Ts / I times itself, "
      "so it overshoots unstably once kd Ts / I > 2: Ts < 2 I / kd = {:.3f} ms. The exact map "
      "of `cpgwalk joint` (kp = {} included) gives Ts_max = {:.3f} ms; at Ts = {:.2g} ms the "
      "largest stable kd is {:.1f} N m s/rad, {:.1f} times the printed kd_h = {}. The PD "
      "tracks a sine at the CPG period ({:.3f} s) with amplitude ratio {:.3f} and a lag of "
      "{:.1f} ms, close to kd/kp = {:.1f} ms.",
      p.body.thigh.inertia[1], p.body.thigh.mass, p.body.thigh.length, inertia, 2e3 * inertia / kd,
      kp, 1e3 * ts_max, 1e3 * ts, kd_max, kd_max / kd, kd, cpg_period, tr.amplitude_ratio,
      1e3 * tr.lag_s, 1e3 * kd / kp);
  return e;
}

Exercise feedback(const Params& p) {
  Exercise e{5, "The walker: stretch-reflex feedback, entrainment and its gain", {}, {}};
  // without feedback, from straight legs: the parameter file's flexed-hip start falls then
  const std::vector<std::string> off = {"feedback.k_h=0", "feedback.k_k=0", "init.hip_pitch_deg=0",
                                        "init.knee_deg=0", "init.ankle_pitch_deg=0"};
  const std::vector<std::string> half = {fmt::format("feedback.k_h={}", 0.5 * p.feedback.k_h),
                                         fmt::format("feedback.k_k={}", 0.5 * p.feedback.k_k)};
  const auto base = walk(p, {}, kWalkSeconds), none = walk(p, off, kWalkSeconds),
             weak = walk(p, half, kWalkSeconds);
  const double cpg_period = calcCpgSummary(p.cpg, kCpgSeconds, p.sim.cpg_dt).osc[kLeftHip].period;
  const auto& g = base.result.gait;
  e.answers = {
      answer("cpg_period_s", "period of the CPG alone (`cpgwalk cpg --summary`) [s]", cpg_period,
             kPeriodTol),
      answer("hip_period_s", "period of the left hip angle in the walk [s]", base.hipPeriod(),
             kPeriodTol),
      answer("hip_period_no_feedback_s", "period of the left hip angle without feedback [s]",
             none.hipPeriod(), kPeriodTol),
      answer("speed_mps", "speed of the walk [m/s]", g.speed_mps, kSpeedTol),
      answer("speed_no_feedback_mps", "speed without feedback [m/s]", none.result.gait.speed_mps,
             kSpeedTol),
      answer("speed_half_gain_mps", "speed with both gains halved [m/s]",
             weak.result.gait.speed_mps, kSpeedTol),
  };
  e.solution = fmt::format(
      "The CPG alone oscillates at {:.4f} s. In the walk the hips swing at {:.4f} s (stride "
      "{:.4f} s, entrained from step {}): the feedback of the joint angles into the NOs "
      "(eqs. 4-5) pulls the CPG onto the rhythm of the body. Without it the hips follow the CPG "
      "({:.4f} s; from straight legs, since the parameter file's flexed-hip start falls without "
      "feedback) at {:.3f} m/s (walk: {}). Do not read the "
      "rhythm from the summary's stride period without feedback ({:.3f} s): the feet then "
      "scuff and bounce, and every extra touchdown shortens the median stride; the hip angle "
      "is the honest clock. Half the gains: {:.3f} m/s ({}). The sign: eq. 1 subtracts feed_e = +k "
      "(theta - theta0), so a hip flexed "
      "beyond theta0 inhibits its NO's extensor neuron and excites the flexor; the NO is "
      "pushed into the phase that brings the joint back, so the body's motion resets the "
      "CPG's phase: that is the entrainment (the parameter file accepts only k >= 0).",
      cpg_period, base.hipPeriod(), g.stride_period_s, g.entrainment_step, none.hipPeriod(),
      none.result.gait.speed_mps, walkLine(none), none.result.gait.stride_period_s,
      weak.result.gait.speed_mps, walkLine(weak));
  return e;
}

Exercise ankle(const Params& p) {
  Exercise e{6, "The ankle posture controller (eqs. 10-11)", {}, {}};
  const std::vector<std::string> off = {"ankle.kp1=0", "ankle.kd=0", "ankle.kp2=0", "ankle.kd2=0"};
  const auto base = walk(p, {}, kWalkSeconds), none = walk(p, off, kWalkSeconds);
  const auto &g = base.result.gait, &h = none.result.gait;
  e.answers = {
      answer("max_pitch_deg", "largest trunk pitch of the walk [deg]", deg(g.max_abs_pitch_rad),
             kSummaryTol),
      answer("max_pitch_no_ankle_deg", "largest trunk pitch without the ankle controller [deg]",
             deg(h.max_abs_pitch_rad), kSummaryTol),
      answer("t_end_no_ankle_s", "how long the walk without the ankle controller lasts [s]",
             none.result.t_end, kEndTol),
      answer("speed_no_ankle_mps", "speed without the ankle controller [m/s]", h.speed_mps,
             kSpeedTol),
  };
  e.solution = fmt::format(
      "With the controller: {} (max pitch {:.2f} deg). Without it ({}): {} (max pitch "
      "{:.2f} deg). The controller of eq. 10 holds the trunk's pitch through the stance ankle; "
      "compare how much the trunk pitches and whether the walk keeps its speed, then decide "
      "whether the paper's claim (it keeps the posture before the CPG oscillates stably, C6) "
      "is needed for this gait.",
      walkLine(base), deg(g.max_abs_pitch_rad), setsText(off), walkLine(none),
      deg(h.max_abs_pitch_rad));
  return e;
}

Exercise friction(const Params& p) {
  Exercise e{7, "Friction, slip and the gait", {}, {}};
  const auto base = walk(p, {}, kWalkSeconds), mid = walk(p, {"ground.mu=1.5"}, kWalkSeconds),
             high = walk(p, {"ground.mu=3"}, kWalkSeconds);
  e.answers = {
      answer("slip_m", "weight-weighted slip of the feet in the walk [m]",
             base.result.gait.slip_distance_m, kSummaryTol),
      answer("slip_mu_1_5_m", "the same with mu = 1.5 [m]", mid.result.gait.slip_distance_m,
             kSummaryTol),
      answer("speed_mu_1_5_mps", "speed with mu = 1.5 [m/s]", mid.result.gait.speed_mps, kSpeedTol),
      answer("t_end_mu_3_s", "how long the walk lasts with mu = 3 [s]", high.result.t_end, kEndTol),
  };
  e.solution = fmt::format(
      "mu = {}: {}, slip {:.3f} m. mu = 1.5: {}, slip {:.3f} m. mu = 3: {}. The gait was "
      "searched to walk at every mu of criteria.robust_mu_* (make search, spring friction A12; "
      "the file's is mu = {}): compare the walks, their slip and their speed; with the spring "
      "friction a planted foot barely slips once mu exceeds what the gait asks of it, so the "
      "walks above that are alike (A11; `make analysis`'s friction map goes from 0.3 to 3).",
      p.ground.mu, walkLine(base), base.result.gait.slip_distance_m, walkLine(mid),
      mid.result.gait.slip_distance_m, walkLine(high), p.ground.mu);
  return e;
}

Exercise sampleTime(const Params& p) {
  Exercise e{8, "The sample time Ts of the loop", {}, {}};
  const std::vector<double> grid_ms = {0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0};
  constexpr double kSeconds = 5.0;
  double last_ok = 0.0, first_bad = 0.0;
  std::string table = "| Ts [ms] | walk of 5 s |\n| --- | --- |\n";
  double t_end_2ms = 0.0;
  for (double ms : grid_ms) {
    const auto w = walk(
        p,
        {fmt::format("sim.ts={}", ms / 1e3), fmt::format("sim.cpg_dt={}", ms / 1e3),
         fmt::format("sim.log_every={}", 10 * ms / 1e3)},  // the log interval: a multiple of Ts
        kSeconds);
    table += fmt::format("| {} | {} |\n", ms, walkLine(w));
    const bool diverged = w.result.outcome == Outcome::kDiverged;
    if (!diverged && first_bad == 0.0) last_ok = ms;
    if (diverged && first_bad == 0.0) first_bad = ms;
    if (ms == 2.0) t_end_2ms = w.result.t_end;
  }
  if (first_bad == 0.0) first_bad = grid_ms.back();
  const double bound = 0.5 * (last_ok + first_bad);
  const double joint =
      1e3 * calcMaxStableTs(calcThighInertia(p.body), p.torque.kp_h, p.torque.kd_h);
  e.answers = {
      answer("ts_bound_ms", "the sample time at which the walk starts to diverge [ms]", bound,
             absolute(0.5 * (first_bad - last_ok) + 0.05,
                      "between the last Ts that walks and the first that diverges")),
      answer("t_end_ts_2ms_s", "when the walk with Ts = 2 ms diverges [s]", t_end_2ms, kLineEndTol),
  };
  e.solution = fmt::format(
      "Walks of 5 s with `--set sim.ts=T --set sim.cpg_dt=T --set sim.log_every=10T`:\n\n{}\nThe "
      "loop diverges "
      "between {} and {} ms (look at the stride and speed just below it: the gait breaks down "
      "before the loop diverges). The single-joint bound of exercise 4 (the thigh alone) is "
      "{:.3f} ms: the same order, lower in the robot because a joint's inertia is smaller "
      "than the thigh's where a light link (foot, shank) is driven, and the ground springs "
      "and stops add their own stiffness. Ts = 2 ms diverges after {:.3f} s: within a few "
      "samples.",
      table, last_ok, first_bad, joint, t_end_2ms);
  return e;
}

Exercise trunkInertia(const Params& p) {
  Exercise e{9, "Table I's trunk inertia", {}, {}};
  const double iyy = p.body.trunk.inertia[1];
  const auto small = walk(p, {fmt::format("body.trunk_iyy={}", 0.2 * iyy)}, kWalkSeconds),
             large = walk(p, {fmt::format("body.trunk_iyy={}", 5 * iyy)}, kWalkSeconds);
  const auto &gs = small.result.gait, &gl = large.result.gait;
  e.answers = {
      answer("speed_small_iyy_mps", "speed with the trunk's Iyy divided by 5 [m/s]", gs.speed_mps,
             kSpeedTol),
      answer("speed_large_iyy_mps", "speed with the trunk's Iyy multiplied by 5 [m/s]",
             gl.speed_mps, kSpeedTol),
      answer("max_pitch_small_iyy_deg", "largest trunk pitch with Iyy / 5 [deg]",
             deg(gs.max_abs_pitch_rad), kSummaryTol),
      answer("max_pitch_large_iyy_deg", "largest trunk pitch with 5 Iyy [deg]",
             deg(gl.max_abs_pitch_rad), kSummaryTol),
  };
  e.solution = fmt::format(
      "Table I gives the trunk Iyy = {} kg m^2 for a 1 kg, 0.12 m trunk: a uniform rod would "
      "have m l^2 / 12 = {:.5f} kg m^2, about {:.0f} times less, so the printed value is large. "
      "Iyy / 5: {} (max pitch {:.2f} deg). 5 Iyy: {} (max pitch {:.2f} deg). A heavier trunk "
      "inertia resists the reaction of the hip torques; the gait found for Table I depends on "
      "it.",
      iyy, p.body.trunk.mass * p.body.trunk.length * p.body.trunk.length / 12,
      iyy / (p.body.trunk.mass * p.body.trunk.length * p.body.trunk.length / 12), walkLine(small),
      deg(gs.max_abs_pitch_rad), walkLine(large), deg(gl.max_abs_pitch_rad));
  return e;
}

std::string num(double x) {
  return fmt::format("{:.5g}", x);
}

}  // namespace

Exercise calcExercise(int n, const Params& p) {
  using Maker = Exercise (*)(const Params&);
  static const Maker kMakers[kNumExercises] = {oneOscillator, twoOscillators, network,
                                               singleJoint,   feedback,       ankle,
                                               friction,      sampleTime,     trunkInertia};
  if (n < 1 || n > kNumExercises)
    throw ParamError(fmt::format("exercise: {} is not an exercise (1 .. {})", n, kNumExercises));
  return kMakers[n - 1](p);
}

std::map<std::string, double> readAnswerFile(const std::filesystem::path& path, const Exercise& e) {
  const std::string file = path.string();
  toml::table doc;
  try {
    doc = toml::parse_file(file);
  } catch (const toml::parse_error& err) {
    throw ParamError(fmt::format("{}:{}: TOML syntax error: {}", file, err.source().begin.line,
                                 std::string(err.description())));
  }
  std::string keys;
  for (const auto& a : e.answers) keys += (keys.empty() ? "" : ", ") + a.key;
  std::map<std::string, double> out;
  for (auto&& [k, node] : doc) {
    const std::string key(k.str());
    bool known = false;
    for (const auto& a : e.answers) known = known || a.key == key;
    if (!known)
      throw ParamError(fmt::format("{}: '{}' is not an answer of exercise {} (answers: {})", file,
                                   key, e.number, keys));
    const auto v = node.value<double>();
    if (!v || !std::isfinite(*v))
      throw ParamError(fmt::format("{}: {} must be a finite number", file, key));
    out[key] = *v;
  }
  return out;
}

std::vector<AnswerCheck> checkAnswers(const Exercise& e,
                                      const std::map<std::string, double>& given) {
  std::vector<AnswerCheck> out;
  for (const auto& a : e.answers) {
    AnswerCheck c;
    c.answer = &a;
    auto it = given.find(a.key);
    if (it == given.end()) {
      c.message = fmt::format("{}: missing ({})", a.key, a.what);
    } else {
      c.given = it->second;
      const double off = c.given - a.reference;
      c.status = std::fabs(off) <= a.tolerance ? AnswerStatus::kRight : AnswerStatus::kWrong;
      const std::string rel_off =
          std::fabs(a.reference) > 1e-12 ? fmt::format(", {:+.1f} %", 100 * off / a.reference) : "";
      c.message = c.status == AnswerStatus::kRight
                      ? fmt::format("{}: right ({} is within {} of the package's value)", a.key,
                                    num(c.given), num(a.tolerance))
                      : fmt::format("{}: wrong: {} is off by {:+.4g}{} (accepted: {} .. {})", a.key,
                                    num(c.given), off, rel_off, num(a.reference - a.tolerance),
                                    num(a.reference + a.tolerance));
    }
    out.push_back(c);
  }
  return out;
}

std::string formatAnswerFile(const Exercise& e, bool with_reference) {
  std::string out = fmt::format("# exercise {}: {}\n", e.number, e.title);
  for (const auto& a : e.answers)
    out += fmt::format("# {}\n{}{} = {}\n", a.what, with_reference ? "" : "# ", a.key,
                       with_reference ? formatNumber(a.reference) : "0.0");
  return out;
}

std::string formatSolutions(const std::vector<Exercise>& exercises,
                            const std::string& params_name) {
  std::string out = fmt::format(
      "# Worked solutions\n\nGenerated by `cpgwalk exercise all --solutions paper/solutions.md` "
      "from {} (`make solutions`); do not edit. The exercises are in "
      "[exercises.md](exercises.md); `cpgwalk exercise N --check answers.toml` checks an "
      "answer file against the same numbers, computed afresh.\n",
      params_name);
  for (const auto& e : exercises) {
    out += fmt::format(
        "\n## {}. {}\n\n{}\n\n| key | answer | accepted | why that range |\n| --- "
        "| --- | --- | --- |\n",
        e.number, e.title, e.solution);
    for (const auto& a : e.answers)
      out += fmt::format("| `{}` | {} | {} .. {} | {} |\n", a.key, num(a.reference),
                         num(a.reference - a.tolerance), num(a.reference + a.tolerance),
                         a.tolerance_reason);
  }
  return out;
}

}  // namespace cpgwalk
