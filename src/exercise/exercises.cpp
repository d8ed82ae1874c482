#include "exercise/exercises.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cpg/network.hpp"
#include "cpg/summary.hpp"
#include "exercise/single_joint.hpp"
#include "gait/walk_result.hpp"
#include "io/table.hpp"
#include "params/units.hpp"
#include "tools/run_log.hpp"
#include "util/input.hpp"

namespace cpgwalk {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the largest answer file read (a filled-in template is a few hundred bytes)
constexpr std::uintmax_t kMaxAnswerFileBytes = std::uintmax_t(1) << 20;  // [byte] 1 MiB

// every CPG exercise runs 20 s and measures the second half (as `cpgwalk cpg --duration 20`)
constexpr double kCpgSeconds = 20.0;

// how far an answer may be off, at which precision it is compared, and why: the simulation is
// deterministic, so a tolerance is what the documented measurement resolves
struct Tolerance {
  double amount;  // in the answer's unit
  int decimals;   // the answer's printed precision
  const char* reason;
};

// periods: `cpgwalk cpg --single`, `cpgwalk cpg --summary` and `plot --stats` print them to 0.1 ms
constexpr Tolerance kPeriodTol = {0.001, 4, "printed to 0.1 ms: 1 ms admits an answer to 3 digits"};
// a ratio of two such periods, each rounded to 1 ms: at most 0.0023 off near 1.5
constexpr Tolerance kRatioTol = {0.003, 3,
                                 "two periods printed to 0.1 ms: 0.003 admits both "
                                 "rounded to 1 ms"};
// the walk's line prints the speed to 1 mm/s
constexpr Tolerance kSpeedTol = {0.002, 3,
                                 "printed to 1 mm/s on the walk's line: 2 mm/s admits rounding"};
// the walk's line prints the end time to 1 ms
constexpr Tolerance kEndTol = {0.002, 3,
                               "printed to 1 ms on the walk's line: 2 ms admits rounding"};
// `cpgwalk cpg --summary` prints the lags to 0.001 cycle
constexpr Tolerance kLagTol = {0.01, 3,
                               "printed to 0.001 cycle by `cpgwalk cpg --summary`: 0.01 admits 2 "
                               "digits"};
// the summary's max_abs_trunk_pitch_deg
constexpr Tolerance kPitchTol = {0.1, 1,
                                 "the summary's `max_abs_trunk_pitch_deg`: 0.1 deg admits "
                                 "3 digits"};
// the summary's slip_distance_m
constexpr Tolerance kSlipTol = {0.002, 3, "the summary's `slip_distance_m`: 2 mm admits 3 digits"};
// a formula of Table II's values
constexpr Tolerance kFormulaTol = {0.01, 2,
                                   "a formula of Table II's values: 0.01 admits 2 decimals"};
// weights tried in steps of 0.1
constexpr Tolerance kWeightTol = {0.1, 1, "weights tried in steps of 0.1: one step"};
// `cpgwalk joint` prints Ts to 0.0001 ms and kd to 0.001
constexpr Tolerance kJointTsTol = {0.01, 3,
                                   "printed to 0.0001 ms by `cpgwalk joint`: 0.01 ms "
                                   "admits 3 digits"};

bool isNear(const ExerciseAnswer& a, double reference, double given);

ExerciseAnswer answer(std::string key, std::string what, double ref, const Tolerance& tol,
                      std::vector<KnownWrong> wrong = {}, bool cyclic = false) {
  ExerciseAnswer a{std::move(key), std::move(what), ref,    tol.amount,
                   tol.reason,     tol.decimals,    cyclic, {}};
  // a known mistake that the range accepts (another parameter file can make two quantities
  // equal), that is not a number or that an earlier one already explains is not refused
  for (auto& w : wrong) {
    bool explained = !std::isfinite(w.value) || isAccepted(a, w.value);
    for (const auto& k : a.known_wrong) explained = explained || isNear(a, k.value, w.value);
    if (!explained) a.known_wrong.push_back(std::move(w));
  }
  return a;
}

// the same lag in cycles, as the hint for a lag given the other way round
constexpr const char* kReversedLag =
    "the sign is reversed: that is how far the left hip NO lags behind this one";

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
  // a diverged walk's numbers mean nothing: when and why only
  if (r.outcome == Outcome::kDiverged)
    return fmt::format("{} at t = {:.3f} s ({})", outcomeName(r.outcome), r.t_end, r.reason);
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
  // the simulated period and Matsuoka's differ by 0.4 %: the question asks for the period and
  // for that difference, which separates them
  const double error_pct = 100 * (base.stats.period - m.period) / m.period;
  e.answers = {
      answer("period_s", "simulated period of one NO with the parameter file [s]",
             base.stats.period, kPeriodTol,
             {{m.period, "that is Matsuoka's prediction, not the simulated period"},
              {0.5 * base.stats.period, "that is the period with both time constants halved"}}),
      answer("period_error_pct",
             "the simulated period's departure from Matsuoka's prediction, (simulated - "
             "Matsuoka) / Matsuoka [%]",
             error_pct,
             {0.1, 1,
              "printed to 0.1 % by `cpgwalk cpg --single` (and from two periods printed "
              "to 0.1 ms)"},
             {{-error_pct,
               "the sign is reversed: is the simulated period longer or shorter than "
               "Matsuoka's?"},
              {0.0,
               "Matsuoka's formula is an approximation: compare its period with the "
               "simulated one to 0.1 ms"}}),
      answer("period_half_tau_s", "simulated period with tau and tau' both halved [s]",
             f.stats.period, kPeriodTol,
             {{base.stats.period, "that is the period with the parameter file's time constants"},
              {0.5 * m.period, "that is half Matsuoka's prediction, not the simulated period"}}),
      answer("amplitude_ratio_double_u0", "amplitude with 2 u0 over amplitude with u0 [-]", ratio,
             {0.02, 2,
              "the ratio is exact (eqs. 1-3 are homogeneous); 0.02 admits amplitudes read off a "
              "plot to 1 %"},
             {{1.0,
               "u0 does change the amplitude (only the period stays): look at eqs. 1-3 with "
               "u, v and u0 all doubled"},
              {1 / ratio, "the ratio is inverted: the amplitude with 2 u0 over the one with u0"},
              {std::sqrt(ratio),
               "the amplitude scales linearly with u0, not with its square "
               "root"}}),
      answer("w_ef_min", "smallest w_ef that oscillates, 1 + tau/tau' [-]", m.region.w_ef_min,
             kFormulaTol,
             {{1 + p.cpg.tau_adapt / p.cpg.tau,
               "tau and tau' are swapped: 1 + tau/tau', the "
               "membrane's time constant over the adaptation's"},
              {p.cpg.tau / p.cpg.tau_adapt, "the bound is 1 + tau/tau'"}}),
      answer("w_ef_max", "largest w_ef that oscillates, 1 + beta [-]", m.region.w_ef_max,
             kFormulaTol, {{p.cpg.beta, "that is beta: the bound is 1 + beta"}}),
  };
  e.solution = fmt::format(
      "`cpgwalk cpg --single --duration 20` prints Matsuoka's region {:.4f} < w_ef < {:.4f}, so "
      "w_ef = {} oscillates; Matsuoka's frequency {:.4f} rad/s gives a period of {:.4f} s, the "
      "simulation {:.4f} s ({:+.1f} %). Halving both time constants halves the period ({:.4f} s): "
      "the "
      "equations have only tau and tau' as time scales. Doubling u0 multiplies the amplitude "
      "by {:.3f}: eqs. 1-3 are homogeneous of degree one in (u, v, u0), so the whole solution "
      "scales with u0 and the period does not change.",
      m.region.w_ef_min, m.region.w_ef_max, p.cpg.w_ef, m.omega, m.period, base.stats.period,
      error_pct, f.stats.period, ratio);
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
  // the largest equal cross weight, on the question's grid of 0.1 from 0.5, at which both hips
  // still oscillate (the threshold itself, by bisection, for the worked solution)
  auto both = [&](double w) {
    const auto s = calcCpgSummary(hipPair(p.cpg, w), kCpgSeconds, dt);
    return s.osc[kLeftHip].oscillating && s.osc[kRightHip].oscillating;
  };
  int tenths = 5;
  while (tenths < 100 && both(0.1 * (tenths + 1))) ++tenths;
  const double w_max = 0.1 * tenths;
  double lo = w_max, hi = w_max + 0.1;
  for (int i = 0; i < 12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (both(mid) ? lo : hi) = mid;
  }
  const double network = calcCpgSummary(p.cpg, kCpgSeconds, dt).osc[kLeftHip].period;
  const double matsuoka = pair.single.matsuoka.period;
  e.answers = {
      answer("lag_cycles",
             "lag of the right hip NO behind the left, w_lr = w_rl = 1 [cycles, modulo 1]",
             pair.lag[kRightHip], kLagTol, {}, true),
      answer("period_pair_s", "period of the pair with w_lr = w_rl = 1 [s]", period, kPeriodTol,
             {{single, "that is one NO alone: the pair's period is not one NO's"},
              {matsuoka, "that is Matsuoka's prediction for one NO alone"},
              {network, "that is the four-NO network: zero the knee couplings w_hk and w_kh"}}),
      answer("period_ratio_pair_single", "that period over one NO's simulated period [-]",
             period / single, kRatioTol,
             {{single / period, "the ratio is inverted: the pair's period over one NO's"},
              {period / matsuoka,
               "that divides by Matsuoka's prediction: use one NO's simulated "
               "period (like with like)"}}),
      answer("w_max",
             "largest w_lr = w_rl, in steps of 0.1 from 0.5, at which both hip NOs still "
             "oscillate [-]",
             w_max, {0.04, 1, "found on the question's 0.1 grid: the grid value"},
             {{w_max + 0.1,
               "at that weight the hips no longer both oscillate: the answer is the last "
               "weight at which they do"}}),
  };
  e.solution = fmt::format(
      "With the knees uncoupled and w_lr = w_rl = 1 the two hip NOs lock in antiphase (lag "
      "{:.3f} cycles) at a period of {:.4f} s, {:.2f} times one NO alone ({:.4f} s, the same "
      "simulation with all cross weights zero: like with like). The inhibition from the other "
      "NO acts as a slow extra input and lengthens the cycle. On the grid of 0.1 the last weight "
      "at which both oscillate is {:.1f}; beyond w = {:.3f} one hip NO "
      "suppresses the other and both stop: with Table II's w_lr = w_rl = {} the hip pair alone "
      "does not oscillate, the knees' coupling is what keeps the network of Fig. 4 going.",
      pair.lag[kRightHip], period, period / single, single, w_max, lo, p.cpg.w_lr);
  return e;
}

Exercise network(const Params& p) {
  Exercise e{
      3, "The four-NO network: phase lags, and why its period differs from one NO's", {}, {}};
  const auto s = calcCpgSummary(p.cpg, kCpgSeconds, p.sim.cpg_dt);
  const double period = s.osc[kLeftHip].period, single = s.single.stats.period;
  const double matsuoka = s.single.matsuoka.period;
  e.answers = {
      answer("period_s", "network period [s]", period, kPeriodTol,
             {{single, "that is one NO alone, not the network"},
              {matsuoka, "that is Matsuoka's prediction for one NO alone, not the network"}}),
      answer("lag_lk", "lag of the left knee NO behind the left hip NO [cycles, modulo 1]",
             s.lag[kLeftKnee], kLagTol, {{-s.lag[kLeftKnee], kReversedLag}}, true),
      answer("lag_rh", "lag of the right hip NO behind the left hip NO [cycles, modulo 1]",
             s.lag[kRightHip], kLagTol, {}, true),
      answer("lag_rk", "lag of the right knee NO behind the left hip NO [cycles, modulo 1]",
             s.lag[kRightKnee], kLagTol,
             {{-s.lag[kRightKnee], kReversedLag},
              {s.lag[kRightKnee] - s.lag[kRightHip],
               "that is the right knee behind the right hip: the question asks behind the left "
               "hip"}},
             true),
      answer("period_ratio_network_single", "network period over one NO's simulated period [-]",
             period / single, kRatioTol,
             {{single / period, "the ratio is inverted: the network's period over one NO's"},
              {period / matsuoka,
               "that divides by Matsuoka's prediction: use one NO's simulated period (like "
               "with like)"}}),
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
  const double i_com = p.body.thigh.inertia[1],
               m_l2 = p.body.thigh.mass * p.body.thigh.length * p.body.thigh.length;
  constexpr const char* kInSeconds = "that is in seconds: Ts is in ms in the answer keys";
  e.answers = {
      answer("inertia_kg_m2", "the thigh's inertia about the hip, Iyy + m (l/2)^2 [kg m^2]",
             inertia,
             {0.00005, 5, "arithmetic with Table I's values: 0.00005 admits 3 significant digits"},
             {{i_com, "that is the inertia about the thigh's centre of mass: add m (l/2)^2"},
              {i_com + m_l2, "that adds m l^2: the hip is l/2 from the centre of mass"}}),
      answer("ts_max_estimate_ms", "the estimate 2 I / kd of the largest stable Ts [ms]",
             2e3 * inertia / kd, {0.01, 3, "arithmetic, 2 I / kd: 0.01 ms admits 3 digits"},
             {{2 * inertia / kd, kInSeconds},
              {2e3 * i_com / kd, "that uses the inertia about the centre of mass, not the hip"}}),
      answer("ts_max_ms", "the largest stable Ts of the sample-and-hold loop [ms]", 1e3 * ts_max,
             kJointTsTol, {{ts_max, kInSeconds}}),
      answer("kd_max", "the largest stable kd at the parameter file's Ts [N m s/rad]", kd_max,
             {0.05, 2, "printed to 0.001 by `cpgwalk joint`: 0.05 admits 3 digits"},
             {{kd, "that is the parameter file's kd_h, not the largest stable kd"}}),
      answer("tracking_lag_ms", "lag of the joint behind a sine at the CPG period [ms]",
             1e3 * tr.lag_s,
             {0.1, 1, "printed to 0.01 ms by `cpgwalk joint`: 0.1 ms admits 3 digits"},
             {{1e3 * kd / kp,
               "that is kd/kp, the estimate: the question asks for the lag "
               "`cpgwalk joint` prints"},
              {tr.lag_s, "that is in seconds: the answer is in ms"}}),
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
  const auto base = walk(p, {}, kExerciseWalkSeconds), none = walk(p, off, kExerciseWalkSeconds),
             weak = walk(p, half, kExerciseWalkSeconds);
  const double cpg_period = calcCpgSummary(p.cpg, kCpgSeconds, p.sim.cpg_dt).osc[kLeftHip].period;
  const auto& g = base.result.gait;
  const double single = calcSingleNo(p.cpg, kCpgSeconds, p.sim.cpg_dt).stats.period;
  const double v = g.speed_mps, v_none = none.result.gait.speed_mps,
               v_half = weak.result.gait.speed_mps;
  constexpr const char* kSwapped = "those are the half-gain and no-feedback speeds swapped";
  e.answers = {
      answer(
          "cpg_period_s", "period of the CPG alone (`cpgwalk cpg --summary`) [s]", cpg_period,
          kPeriodTol,
          {{single, "that is one NO alone: the CPG is the four-NO network"},
           {base.hipPeriod(), "that is the hip's period in the walk, with the body's feedback"}}),
      answer("hip_period_s", "period of the left hip angle in the walk [s]", base.hipPeriod(),
             kPeriodTol,
             {{cpg_period, "that is the CPG alone: in the walk the feedback changes the rhythm"}}),
      answer("hip_period_no_feedback_s", "period of the left hip angle without feedback [s]",
             none.hipPeriod(), kPeriodTol,
             {{base.hipPeriod(), "that is the walk with feedback: zero both gains"},
              {none.result.gait.stride_period_s,
               "that is the summary's stride period: measure the hip angle with `plot --stats`"}}),
      answer("speed_mps", "speed of the walk [m/s]", v, kSpeedTol,
             {{v_none, "that is the speed without feedback"},
              {v_half, "that is the speed with half the gains"}}),
      answer("speed_no_feedback_mps", "speed without feedback [m/s]", v_none, kSpeedTol,
             {{v_half, kSwapped}, {v, "that is the walk with feedback"}}),
      answer("speed_half_gain_mps", "speed with both gains halved [m/s]", v_half, kSpeedTol,
             {{v_none, kSwapped}, {v, "that is the walk with the full gains"}}),
  };
  e.solution = fmt::format(
      "The CPG alone oscillates at {:.4f} s. In the walk the hips swing at {:.4f} s (stride "
      "{:.4f} s, entrained from step {}): the feedback of the joint angles into the NOs "
      "(eqs. 4-5) pulls the CPG onto the rhythm of the body. Without it the hips follow the CPG "
      "({:.4f} s; from straight legs, since the parameter file's flexed-hip start falls without "
      "feedback) at {:.3f} m/s (walk: {}). Do not read the "
      "rhythm from the summary's stride period without feedback ({}): the feet then "
      "scuff and bounce, there is no clean stride to time; the hip angle "
      "is the honest clock. Half the gains: {:.3f} m/s ({}). The sign: eq. 1 subtracts feed_e = +k "
      "(theta - theta0), so a hip flexed "
      "beyond theta0 inhibits its NO's extensor neuron and excites the flexor; the NO is "
      "pushed into the phase that brings the joint back, so the body's motion resets the "
      "CPG's phase: that is the entrainment (the parameter file accepts only k >= 0).",
      cpg_period, base.hipPeriod(), g.stride_period_s, g.entrainment_step, none.hipPeriod(),
      none.result.gait.speed_mps, walkLine(none),
      std::isfinite(none.result.gait.stride_period_s)
          ? fmt::format("{:.3f} s", none.result.gait.stride_period_s)
          : std::string("none"),
      weak.result.gait.speed_mps, walkLine(weak));
  return e;
}

Exercise ankle(const Params& p) {
  Exercise e{6, "The ankle posture controller (eqs. 10-11)", {}, {}};
  const std::vector<std::string> off = {"ankle.kp1=0", "ankle.kd=0", "ankle.kp2=0", "ankle.kd2=0"};
  const auto base = walk(p, {}, kExerciseWalkSeconds), none = walk(p, off, kExerciseWalkSeconds);
  const auto &g = base.result.gait, &h = none.result.gait;
  constexpr const char* kRadians = "that is in radians: the answer is in degrees";
  e.answers = {
      answer("max_pitch_deg", "largest trunk pitch of the walk [deg]", deg(g.max_abs_pitch_rad),
             kPitchTol,
             {{g.max_abs_pitch_rad, kRadians},
              {deg(h.max_abs_pitch_rad), "that is the walk without the ankle controller"}}),
      answer("max_pitch_no_ankle_deg", "largest trunk pitch without the ankle controller [deg]",
             deg(h.max_abs_pitch_rad), kPitchTol,
             {{h.max_abs_pitch_rad, kRadians},
              {deg(g.max_abs_pitch_rad), "that is the walk with the ankle controller"}}),
      answer("t_end_no_ankle_s", "how long the walk without the ankle controller lasts [s]",
             none.result.t_end, kEndTol,
             {{kExerciseWalkSeconds,
               "that is the run's duration: the walk's line says when it ended"}}),
      answer("speed_no_ankle_mps", "speed without the ankle controller [m/s]", h.speed_mps,
             kSpeedTol,
             {{-h.speed_mps, "the sign: which way does the trunk move before the walk ends?"},
              {g.speed_mps, "that is the walk with the ankle controller"}}),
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
  const auto base = walk(p, {}, kExerciseWalkSeconds),
             mid = walk(p, {"ground.mu=1.5"}, kExerciseWalkSeconds),
             high = walk(p, {"ground.mu=3"}, kExerciseWalkSeconds);
  const double slip = base.result.gait.slip_distance_m, slip_mid = mid.result.gait.slip_distance_m;
  constexpr const char* kSlipSwapped = "those are the slips at the two frictions swapped";
  e.answers = {
      answer("slip_m", "weight-weighted slip of the feet in the walk [m]", slip, kSlipTol,
             {{slip_mid, kSlipSwapped}}),
      answer("slip_mu_1_5_m", "the same with mu = 1.5 [m]", slip_mid, kSlipTol,
             {{slip, kSlipSwapped}}),
      answer("speed_mu_1_5_mps", "speed with mu = 1.5 [m/s]", mid.result.gait.speed_mps, kSpeedTol),
      answer("speed_mu_3_mps", "speed with mu = 3 [m/s]", high.result.gait.speed_mps, kSpeedTol,
             {{0.0, "the walk with mu = 3 does not stop: read its speed from the walk's line"}}),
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

// the Ts bound of the full robot, one definition for the text, the check and teaching.md: the
// smallest Ts, in steps of 0.1 ms from 0.5 ms, at which the 5 s walk's line says "diverged"
Exercise sampleTime(const Params& p) {
  Exercise e{8, "The sample time Ts of the loop", {}, {}};
  constexpr double kSeconds = 5.0;
  double bound = kNaN, last_stable = kNaN, last_completed = kNaN, t_end_2ms = kNaN;
  std::string table = "| Ts [ms] | walk of 5 s |\n| --- | --- |\n";
  for (int tenths = 5; tenths <= 20; ++tenths) {
    const double ms = 0.1 * tenths;
    const auto w = walk(
        p,
        {fmt::format("sim.ts={}", ms / 1e3), fmt::format("sim.cpg_dt={}", ms / 1e3),
         fmt::format("sim.log_every={}", 10 * ms / 1e3)},  // the log interval: a multiple of Ts
        kSeconds);
    table += fmt::format("| {:.1f} | {} |\n", ms, walkLine(w));
    const bool diverged = w.result.outcome == Outcome::kDiverged;
    if (std::isnan(bound)) {
      if (diverged)
        bound = ms;
      else
        last_stable = ms;
      if (w.result.outcome == Outcome::kCompleted) last_completed = ms;
    }
    if (tenths == 20) t_end_2ms = w.result.t_end;
  }
  const double joint =
      1e3 * calcMaxStableTs(calcThighInertia(p.body), p.torque.kp_h, p.torque.kd_h);
  e.answers = {
      answer("ts_bound_ms",
             "the smallest Ts, in steps of 0.1 ms from 0.5 ms, at which the 5 s walk diverges [ms]",
             bound, {0.04, 1, "found on the question's 0.1 ms grid: the grid value alone"},
             {{last_stable,
               "that is the last Ts that does not diverge: the bound is the first "
               "that does"},
              {last_completed,
               "that is the last Ts whose walk completes: the bound is the first "
               "Ts whose walk diverges (a fall is not a divergence)"},
              {0.5 * (last_stable + bound),
               "the bound is not between two grid values: it is the "
               "first Ts whose walk diverges"},
              {joint, "that is the single joint's bound of exercise 4, not the robot's"},
              {bound / 1e3, "that is in seconds: Ts is in ms in the answer keys"}}),
      answer("t_end_ts_2ms_s", "when the walk with Ts = 2 ms diverges [s]", t_end_2ms, kEndTol,
             {{kSeconds, "that is the run's duration: the walk's line says when it diverged"}}),
  };
  e.solution = fmt::format(
      "Walks of 5 s with `--set sim.ts=T --set sim.cpg_dt=T --set sim.log_every=10T`:\n\n{}\nThe "
      "bound is the first Ts whose walk diverges: {:.1f} ms. Below it the loop is stable but the "
      "gait is not bound to be: the last Ts that does not diverge is {:.1f} ms, the last whose "
      "walk completes {:.1f} ms (look at the walk's line just below the bound). The "
      "single-joint bound of exercise 4 (the thigh alone) is {:.3f} ms: the same order, lower "
      "in the robot because a joint's inertia is smaller than the thigh's where a light link "
      "(foot, shank) is driven, and the ground springs and stops add their own stiffness. "
      "Ts = 2 ms diverges after {:.3f} s: within a few samples.",
      table, bound, last_stable, last_completed, joint, t_end_2ms);
  return e;
}

Exercise trunkInertia(const Params& p) {
  Exercise e{9, "Table I's trunk inertia", {}, {}};
  const double iyy = p.body.trunk.inertia[1];
  const auto small = walk(p, {fmt::format("body.trunk_iyy={}", 0.2 * iyy)}, kExerciseWalkSeconds),
             large = walk(p, {fmt::format("body.trunk_iyy={}", 5 * iyy)}, kExerciseWalkSeconds);
  const auto &gs = small.result.gait, &gl = large.result.gait;
  constexpr const char* kIyySwapped = "those are the values for Iyy / 5 and 5 Iyy swapped";
  constexpr const char* kSign = "the sign: which way does the robot go? (the summary's speed_mps)";
  constexpr const char* kRadians = "that is in radians: the answer is in degrees";
  e.answers = {
      answer("speed_small_iyy_mps", "speed with the trunk's Iyy divided by 5 [m/s]", gs.speed_mps,
             kSpeedTol, {{gl.speed_mps, kIyySwapped}, {-gs.speed_mps, kSign}}),
      answer("speed_large_iyy_mps", "speed with the trunk's Iyy multiplied by 5 [m/s]",
             gl.speed_mps, kSpeedTol, {{gs.speed_mps, kIyySwapped}, {-gl.speed_mps, kSign}}),
      answer("max_pitch_small_iyy_deg", "largest trunk pitch with Iyy / 5 [deg]",
             deg(gs.max_abs_pitch_rad), kPitchTol,
             {{deg(gl.max_abs_pitch_rad), kIyySwapped}, {gs.max_abs_pitch_rad, kRadians}}),
      answer("max_pitch_large_iyy_deg", "largest trunk pitch with 5 Iyy [deg]",
             deg(gl.max_abs_pitch_rad), kPitchTol,
             {{deg(gs.max_abs_pitch_rad), kIyySwapped}, {gl.max_abs_pitch_rad, kRadians}}),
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

namespace {

// an answer file's TOML; ParamError naming the file and line for a syntax error
toml::table parseAnswerToml(const std::string& file) {
  std::string text;
  try {
    // a regular file of bounded size (a FIFO would block, a device or a folder read as empty)
    text = readInputText(file, "answer file", kMaxAnswerFileBytes);
  } catch (const InputError& e) {
    throw ParamError(e.what());
  }
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& err) {
    throw ParamError(fmt::format("{}:{}: TOML syntax error: {}", file, err.source().begin.line,
                                 std::string(err.description())));
  }
}

}  // namespace

const std::vector<std::string>& getAnswerKeys(int n) {
  static const std::vector<std::string> kKeys[kNumExercises] = {
      {"period_s", "period_error_pct", "period_half_tau_s", "amplitude_ratio_double_u0", "w_ef_min",
       "w_ef_max"},
      {"lag_cycles", "period_pair_s", "period_ratio_pair_single", "w_max"},
      {"period_s", "lag_lk", "lag_rh", "lag_rk", "period_ratio_network_single"},
      {"inertia_kg_m2", "ts_max_estimate_ms", "ts_max_ms", "kd_max", "tracking_lag_ms"},
      {"cpg_period_s", "hip_period_s", "hip_period_no_feedback_s", "speed_mps",
       "speed_no_feedback_mps", "speed_half_gain_mps"},
      {"max_pitch_deg", "max_pitch_no_ankle_deg", "t_end_no_ankle_s", "speed_no_ankle_mps"},
      {"slip_m", "slip_mu_1_5_m", "speed_mu_1_5_mps", "speed_mu_3_mps"},
      {"ts_bound_ms", "t_end_ts_2ms_s"},
      {"speed_small_iyy_mps", "speed_large_iyy_mps", "max_pitch_small_iyy_deg",
       "max_pitch_large_iyy_deg"}};
  if (n < 1 || n > kNumExercises)
    throw ParamError(fmt::format("exercise: {} is not an exercise (1 .. {})", n, kNumExercises));
  return kKeys[n - 1];
}

std::map<std::string, double> readAnswerFile(const std::filesystem::path& path, int n) {
  const std::string file = path.string();
  const toml::table doc = parseAnswerToml(file);
  const auto& answer_keys = getAnswerKeys(n);
  std::string keys;
  for (const auto& a : answer_keys) keys += (keys.empty() ? "" : ", ") + a;
  const AnswerIdentity who = readAnswerIdentity(path);
  if (who.exercise != 0 && who.exercise != n)
    throw ParamError(fmt::format("{}: exercise = {}: this is an answer file of exercise {}, not {}",
                                 file, who.exercise, who.exercise, n));
  std::map<std::string, double> out;
  for (auto&& [k, node] : doc) {
    const std::string key(k.str());
    if (key == "student" || key == "exercise" || key == "sets") continue;
    if (std::find(answer_keys.begin(), answer_keys.end(), key) == answer_keys.end())
      throw ParamError(fmt::format("{}: '{}' is not an answer of exercise {} (answers: {})", file,
                                   key, n, keys));
    const auto v = node.value<double>();
    if (!v || !std::isfinite(*v))
      throw ParamError(fmt::format("{}: {} must be a finite number", file, key));
    out[key] = *v;
  }
  return out;
}

AnswerIdentity readAnswerIdentity(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table doc = parseAnswerToml(file);
  AnswerIdentity who;
  if (const auto* node = doc.get("student")) {
    const auto s = node->value<std::string>();
    if (!s || s->empty())
      throw ParamError(fmt::format("{}: student must be a non-empty string", file));
    who.student = *s;
  }
  if (const auto* node = doc.get("exercise")) {
    const auto n = node->value<int64_t>();
    if (!node->is_integer() || !n || *n < 1 || *n > kNumExercises)
      throw ParamError(
          fmt::format("{}: exercise must be a whole number 1 .. {}", file, kNumExercises));
    who.exercise = int(*n);
  }
  if (const auto* node = doc.get("sets")) {
    const auto* arr = node->as_array();
    if (!arr) throw ParamError(fmt::format("{}: sets must be an array of strings", file));
    for (const auto& item : *arr) {
      const auto v = item.value<std::string>();
      if (!v) throw ParamError(fmt::format("{}: sets must be an array of strings", file));
      who.sets.push_back(*v);
    }
  }
  return who;
}

namespace {

double scaleOf(int decimals) {
  return std::pow(10.0, decimals);
}

// the given value as compared: for a phase, the one of given + k (k whole) nearest the reference
double comparedValue(const ExerciseAnswer& a, double reference, double given) {
  return a.cyclic ? given - std::round(given - reference) : given;
}

// whether `given` is inside the range the self-check prints: reference -+ tolerance, each bound
// rounded to a.decimals (formatAcceptedRange), the given value as written (1.659 is below a
// printed 1.66)
bool isNear(const ExerciseAnswer& a, double reference, double given) {
  const double k = scaleOf(a.decimals);
  const double lo = double(std::llround((reference - a.tolerance) * k)) / k,
               hi = double(std::llround((reference + a.tolerance) * k)) / k;
  // a millionth of the printed digit: a number's binary noise (1.8999999999999997 for 1.9)
  // is on the bound, a digit more (1.659 against 1.66) is not
  const double eps = 1e-6 / k, g = comparedValue(a, reference, given);
  return lo - eps <= g && g <= hi + eps;
}

std::string fixed(double x, int decimals) {
  return fmt::format("{:.{}f}", x, decimals);
}

}  // namespace

bool isAccepted(const ExerciseAnswer& a, double given) {
  return isNear(a, a.reference, given);
}

std::string formatAcceptedRange(const ExerciseAnswer& a) {
  const double k = scaleOf(a.decimals);
  return fmt::format("{} .. {}{}",
                     fixed(double(std::llround((a.reference - a.tolerance) * k)) / k, a.decimals),
                     fixed(double(std::llround((a.reference + a.tolerance) * k)) / k, a.decimals),
                     a.cyclic ? " (modulo 1)" : "");
}

std::vector<AnswerCheck> checkAnswers(const Exercise& e, const std::map<std::string, double>& given,
                                      bool reveal) {
  std::vector<AnswerCheck> out;
  for (const auto& a : e.answers) {
    AnswerCheck c;
    c.answer = &a;
    auto it = given.find(a.key);
    if (it == given.end()) {
      c.message = fmt::format("{}: missing ({})", a.key, a.what);
      out.push_back(c);
      continue;
    }
    c.given = it->second;
    if (isAccepted(a, c.given)) {
      c.status = AnswerStatus::kRight;
      c.message = fmt::format("{}: right ({}{})", a.key, num(c.given),
                              reveal ? "; accepted " + formatAcceptedRange(a) : "");
      out.push_back(c);
      continue;
    }
    c.status = AnswerStatus::kWrong;
    // a lag given in degrees or seconds, before it is taken modulo 1; else the known mistake
    // nearest to the answer, if the answer is within tolerance of it
    if (a.cyclic && std::fabs(c.given) > 1.5) {
      c.hint =
          "a lag is in cycles, a fraction of the period (0.25 is a quarter of a cycle), not "
          "degrees or seconds";
    } else {
      // a hint's range is not printed: within the tolerance of the mistake, unrounded (a value
      // in seconds, 0.0008, is below the printed precision of an answer in ms)
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& w : a.known_wrong) {
        const double d = std::fabs(comparedValue(a, w.value, c.given) - w.value);
        if (d <= a.tolerance * (1 + 1e-9) && d < nearest) {
          nearest = d;
          c.hint = w.hint;
        }
      }
    }
    const double off = comparedValue(a, a.reference, c.given) - a.reference;
    std::string verdict =
        fmt::format("{}: wrong: {} is too {}", a.key, num(c.given), off > 0 ? "high" : "low");
    if (a.cyclic) verdict += " (a lag counts modulo 1: -0.1 and 0.9 are the same)";
    if (reveal) {
      const std::string rel_off =
          std::fabs(a.reference) > 1e-12 ? fmt::format(", {:+.1f} %", 100 * off / a.reference) : "";
      verdict += fmt::format(", off by {:+.4g}{} (accepted {}: {})", off, rel_off,
                             formatAcceptedRange(a), a.tolerance_reason);
    }
    c.message = c.hint.empty() ? verdict : verdict + "; hint: " + c.hint;
    out.push_back(c);
  }
  return out;
}

std::string formatAnswerFile(const Exercise& e, bool with_reference, const std::string& student,
                             const std::string& note, const std::vector<std::string>& sets) {
  std::string out = fmt::format("# exercise {}: {}\n", e.number, e.title);
  if (!student.empty()) {
    out += note;
    out += fmt::format("student = \"{}\"\nexercise = {}\n", student, e.number);
    if (!sets.empty()) {
      out += "sets = [";
      for (size_t i = 0; i < sets.size(); ++i)
        out += fmt::format("{}\"{}\"", i ? ", " : "", sets[i]);
      out += "]\n";
    }
  }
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
      out += fmt::format("| `{}` | {} | {} | {} |\n", a.key, fixed(a.reference, a.decimals),
                         formatAcceptedRange(a), a.tolerance_reason);
  }
  return out;
}

}  // namespace cpgwalk
