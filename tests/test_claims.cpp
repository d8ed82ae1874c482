// The claim checks: each verdict branch on a synthetic context, each check shown able to fail,
// and the claims judged (not aborted) on walks that fall or go backwards.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/return_map.hpp"
#include "control/controllers.hpp"
#include "gait/cadence.hpp"
#include "gait/walk_result.hpp"
#include "ladder/population.hpp"
#include "report/claims.hpp"
#include "report/ladder_search_section.hpp"
#include "report/ladder_section.hpp"
#include "report/limit_use.hpp"
#include "report/population.hpp"
#include "report/robustness.hpp"
#include "report/variants.hpp"
#include "sim/fall.hpp"

using namespace cpgwalk;

namespace {

// a synthetic walk log: an oscillation of period T whose first cycles are faster (`jerk`), hips
// and knees following the controller's references (`track`), ankle torques with a first-step
// peak `ankle_rise` times the steady one (left, right)
struct LogShape {
  double T = 0.6, duration = 20.0, jerk = 0.3;
  bool track = true, periodic_knees = true;
  double tau_offset = 0.0;     // added to the logged left hip torque
  double knee_offset = 0.0;    // added to the logged left knee torque
  double knee_hat_mean = 0.0;  // the knee NOs' outputs swing about this
  double smooth_noise = 0.0;   // [rad] rms of white noise added to every hip and knee angle
  std::array<double, 2> ankle_rise{3.0, 3.0};
  double first_touchdown = 0.3;
  // the gait columns (trunk, foot forces, every joint): each foot on the ground for 0.46 T of
  // T from its touchdown, bouncing off for 65 ms late in every stance until `bounce_until`
  bool gait_columns = false;
  double bounce_until = 0.0;
  double knee_bump_at = -1.0;  // [s] a 0.05 rad bump of both knees there (20 ms wide)
};

// normal force under a foot whose stance starts at phase offset `start` of cycle T [N]
double footForce(const LogShape& s, double t, double start) {
  const double u = std::fmod(t - start + 10 * s.T, s.T);
  const bool bounce = t < s.bounce_until && u >= 0.32 && u < 0.38;
  return u < 0.46 * s.T / 0.6 && !bounce ? 10.0 : 0.0;
}

// marks one walking criterion as failed
void failCheck(WalkVerdict& v, const std::string& name) {
  for (auto& c : v.checks)
    if (c.name == name) c.pass = false;
}

DataTable makeLog(const Params& p, const LogShape& s) {
  std::vector<std::string> cols = {"t"};
  const char* osc[] = {"lh", "lk", "rh", "rk"};
  const char* joint[] = {"l_hip_pitch", "l_knee", "r_hip_pitch", "r_knee"};
  for (const char* o : osc) cols.push_back(std::string("theta_hat_") + o);
  for (const char* j : joint)
    for (const char* v : {"q_", "qd_", "tau_"}) cols.push_back(v + std::string(j));
  for (const char* j : {"l_ankle_pitch", "r_ankle_pitch"})
    for (const char* v : {"q_", "qd_", "tau_"}) cols.push_back(v + std::string(j));
  const char* rest[] = {"l_hip_roll", "l_ankle_roll", "r_hip_roll", "r_ankle_roll"};
  if (s.gait_columns) {
    for (const char* j : rest)
      for (const char* v : {"qd_", "tau_"}) cols.push_back(v + std::string(j));
    for (const char* c : {"trunk_x", "trunk_y", "trunk_z", "trunk_pitch", "trunk_roll", "trunk_yaw",
                          "fn_l", "fn_r", "slip_l", "slip_r", "sole_z_l", "sole_z_r", "p_l_ankle_x",
                          "p_r_ankle_x", "p_l_ankle_y", "p_r_ankle_y", "slide_l", "slide_r"})
      cols.push_back(c);
  }
  CsvTable log(cols);
  const double dt = 0.005, w = 2 * M_PI / s.T;
  double phase = 0.0;
  std::array<double, 4> q_prev{};
  unsigned noise = 1;
  auto rnd = [&] { return (noise = noise * 1103515245u + 12345u) / 4294967296.0 - 0.5; };
  for (int k = 0; k * dt <= s.duration + 1e-9; ++k) {
    const double t = k * dt;
    const double ramp = 1 - std::exp(-(t / 0.3) * (t / 0.3));
    const std::array<double, 4> hat = {std::sin(phase), s.knee_hat_mean + 0.5 * std::sin(phase + 1),
                                       -std::sin(phase),
                                       s.knee_hat_mean - 0.5 * std::sin(phase + 1)};
    const auto ref = calcJointReferences(p.torque, p.limits, hat);
    std::array<double, 4> q, qd;
    for (int i = 0; i < 4; ++i) {
      q[i] = s.track ? ramp * ref[i] : 0.1 * ramp * rnd();
      if (i % 2 && !s.periodic_knees) q[i] = 0.2 * ramp * rnd();
      if (s.smooth_noise > 0) q[i] += s.smooth_noise * std::sqrt(12.0) * rnd();
      if (i % 2 && s.knee_bump_at >= 0)
        q[i] += 0.05 * std::exp(-std::pow((t - s.knee_bump_at) / 0.02, 2));
      qd[i] = k ? (q[i] - q_prev[i]) / dt : 0.0;
    }
    q_prev = q;
    auto tau = calcCpgJointTorques(p.torque, ref, q, qd);
    tau[0] += s.tau_offset;
    tau[1] += s.knee_offset;
    std::vector<double> row = {t};
    for (double h : hat) row.push_back(h);
    for (int i = 0; i < 4; ++i)
      for (double v : {q[i], qd[i], tau[i]}) row.push_back(v);
    for (int side = 0; side < 2; ++side) {
      const double a = ramp * 0.1 * std::sin(phase + 2 + side * M_PI);
      const double gain = t <= s.first_touchdown ? s.ankle_rise[side] : 1.0;
      for (double v : {a, 0.0, gain * std::sin(phase + side * M_PI)}) row.push_back(v);
    }
    if (s.gait_columns) {
      for (int j = 0; j < 8; ++j) row.push_back(0.0);
      for (double v : {0.2 * t, 0.0, 0.5, 0.0, 0.0, 0.0, footForce(s, t, 0.0),
                       footForce(s, t, s.T / 2), 0.0, 0.0,
                       // a loaded sole is at the ground, a swinging one 20 mm above it; each foot
                       // moves on by one stride of 0.2 T m per cycle
                       footForce(s, t, 0.0) > 0 ? -1e-4 : 0.02,
                       footForce(s, t, s.T / 2) > 0 ? -1e-4 : 0.02, 0.2 * s.T * std::floor(t / s.T),
                       0.2 * s.T * std::floor(t / s.T + 0.5), 0.03, -0.03, 0.0, 0.0})
        row.push_back(v);
    }
    log.addRow(row);
    phase += w * (1 + s.jerk * std::exp(-t / 0.5)) * dt;
  }
  return DataTable::parse(log.str(), "synthetic log");
}

WalkOutcome outcome(const std::string& name, const std::string& word, double t_end, bool walks,
                    double t_at_limits = 0.0) {
  WalkOutcome w;
  w.name = name;
  w.outcome = word;
  w.reason = word == "completed" ? "" : "trunk tilted";
  w.t_end = t_end;
  w.walks = walks;
  w.walks_as_paper = walks;  // planted walks walk as the paper says too
  w.measures = {{"distance_m", 6.0},
                {"lateral_drift_m", 0.06},
                {"speed_mps", 0.2},
                {"stride_period_s", 0.6},
                {"hip_period_s", 0.6},
                {"max_abs_trunk_roll_deg", 1.0},
                {"max_abs_hip_pitch_deg", 20.0},
                {"max_knee_deg", 30.0},
                {"t_at_paper_limits_s", t_at_limits}};
  return w;
}

// a context in which every claim reproduces; `log` must outlive it
ClaimContext baseContext(const DataTable& log) {
  ClaimContext c{defaultParams(),
                 &log,
                 outcome("main", "completed", 20.0, true),
                 {},
                 {},
                 {},
                 {},
                 {},
                 {},
                 {},
                 {}};
  const double T = 0.6;
  c.gait.distance_m = 4.0;
  c.gait.lateral_drift_m = 0.1;
  c.gait.speed_mps = 0.2;
  c.gait.stride_period_s = T;
  c.gait.entrainment_step = 3;
  c.gait.max_abs_roll_rad = 0.02;
  c.gait.swing_fraction = {0.35, 0.35};
  c.gait.mechanical_work_j = 100;
  c.gait.cost_of_transport = 0.9;
  for (int k = 0; 0.3 + k * T / 2 < 20.0; ++k)
    c.gait.touchdowns.push_back({0.3 + k * T / 2, k % 2, k >= 2 ? T : 0.0});
  c.gait.steps = int(c.gait.touchdowns.size());
  c.gait.half_distance_m = 2.0;  // planted: one contact per stance, no slide, 15 mm clearance
  c.gait.half_drift_m = 0.05;
  c.gait.footfall.stances = 32;
  c.gait.footfall.max_contacts = 1;
  c.gait.footfall.stride_length = 0.12;
  c.gait.footfall.step_length = 0.06;
  c.gait.footfall.slide_p90 = 0.002;
  c.gait.footfall.clearance_p10 = 0.015;
  c.gait.footfall.duty_factor = 0.55;
  c.criteria = calcWalkVerdict(c.gait, true, defaultParams().criteria);
  // every sample: the left hip NO crosses zero upwards every T from 0.15 s, so the left foot
  // touches down a quarter, the right three quarters into each NO cycle from the first on
  c.sample.present = true;
  c.sample.gait = c.gait;
  for (double t = 0.15; t < 20.0; t += T) c.sample.no_up_crossings.push_back(t);
  c.cpg_alone.zero_periods = std::vector<double>(20, 0.878);
  // the CPG alone: one period 0.878 s, the NOs a quarter cycle apart
  for (int o = 0; o < 4; ++o)
    for (int i = 0; i < 20; ++i) c.cpg_alone.up[o].push_back(0.878 * (i + 0.25 * o));
  // the analysis maps: every completing cell periodic; the stride period rising with the slope
  for (const char* name : {"u0-kh", "kh-kk", "tau-beta"})
    c.maps[name] = parseMapTable(
        "cell,a,b,ia,ib,outcome,outcome_code,speed_mps,stride_period_s\n"
        "0,1,1,0,0,walks,2,0.2,0.6\n1,2,1,1,0,falls,0,0.1,nan\n2,1,2,0,1,completes,1,0.1,0.62\n",
        name);
  c.maps["slope"] = parseMapTable(
      "cell,slope_deg,ia,ib,outcome,outcome_code,speed_mps,stride_period_s\n"
      "0,-2,0,0,completes,1,0.2,0.595\n1,0,1,0,walks,2,0.2,0.6\n2,2,2,0,walks,2,0.2,0.604\n"
      "3,4,3,0,falls,0,0.2,nan\n",
      "slope");
  for (const char* fell : {"no-ankle-controller", "no-feedback", "no-lateral-pd", "no-joint-limits",
                           "no-knee-stop", "paper-limits-off"})
    c.variants[fell] = outcome(fell, "fell", 2.0, false);
  c.variants["paper-toml"] = outcome("paper-toml", "completed", 30.0, true);
  for (const char* f : {"friction-0.6", "friction-1.5", "friction-2"})
    c.variants[f] = outcome(f, "completed", 30.0, true);
  // the limits engage and keep the robot up at the literal scale
  c.variants["literal-scale"] = outcome("literal-scale", "completed", 30.0, true, 5.0);
  c.variants["literal-scale-paper-limits-off"] =
      outcome("literal-scale-paper-limits-off", "fell", 1.0, false, 0.5);
  for (const char* n :
       {"scale-0.5", "scale-0.5-paper-limits-off", "u0-12", "u0-12-paper-limits-off"})
    c.variants[n] = outcome(n, "fell", 2.0, false);
  c.cpg_readings = {{{"tau_s", 0.1},
                     {"tau_adapt_s", 0.15},
                     {"condition_w_ef_min", 1.667},
                     {"isolated_inside_region", 1},
                     {"network_oscillates", 1},
                     {"network_period_s", 0.88}},
                    {{"tau_s", 0.15},
                     {"tau_adapt_s", 0.1},
                     {"condition_w_ef_min", 2.5},
                     {"isolated_inside_region", 0},
                     {"network_oscillates", 0},
                     {"network_period_s", 0}}};
  return c;
}

const DataTable& baseLog() {
  static const DataTable log = makeLog(defaultParams(), LogShape{});
  return log;
}

Claim run(const ClaimContext& c, const std::string& id) {
  for (const auto& spec : getClaimTable())
    if (spec.id == id) return spec.check(c);
  throw std::runtime_error("no claim " + id);
}

Verdict verdictOf(const ClaimContext& c, const std::string& id) {
  const Claim cl = run(c, id);
  INFO(id << ": " << cl.measured << " / " << cl.why);
  return cl.verdict;
}

Params printedParams() {
  Params p = defaultParams();
  p.cpg.tau = 0.15;
  p.cpg.tau_adapt = 0.10;
  p.torque.knee_from_hip = true;
  p.cpg.adaptation_input = AdaptationInput::kPotential;
  p.ankle.axis = PostureAxis::kRoll;
  p.torque.output_scale = 1.0;
  p.lateral.kp_trunk_roll = p.lateral.kd_trunk_roll = 0.0;
  p.ground.friction = FrictionModel::kRegularised;  // Sec. IV's spring read as normal only
  p.torque.gain_scale = 1.0;
  p.torque.knee_scale_ratio = 1.0;
  p.init.hip_pitch = p.init.knee = p.init.ankle_pitch = 0.0;
  p.limits.knee_min = -p.limits.knee;       // Sec. III-E's 50 deg both ways, no stop at 0 (A17)
  p.ankle.support = SupportPhase::kSingle;  // Sec. III-C: in single support only (A18)
  return p;
}

}  // namespace

TEST_CASE("the synthetic context reproduces every claim (C12 is reported)") {
  const ClaimContext c = baseContext(baseLog());
  const auto claims = evaluateClaims(c);
  REQUIRE(claims.size() == 17);
  for (const auto& cl : claims) {
    INFO(cl.id << ": " << cl.measured << " / " << cl.why);
    CHECK(cl.verdict == (cl.id == "C12" ? Verdict::kReported : Verdict::kReproduced));
  }
}

TEST_CASE("every check has its text from data/params/claims.toml, every value it names filled in") {
  const auto claims = evaluateClaims(baseContext(baseLog()));
  REQUIRE(claims.size() == getClaimTable().size());
  for (size_t i = 0; i < claims.size(); ++i) {
    INFO(claims[i].id);
    CHECK(claims[i].id == getClaimTable()[i].id);
    CHECK_FALSE(claims[i].section.empty());
    CHECK_FALSE(claims[i].paper.empty());
    CHECK(claims[i].check.find_first_of("{}") == std::string::npos);
  }
  // the criteria's numbers as the parameter file has them
  const std::string c1 = claims[0].check;
  CHECK_THAT(c1, Catch::Contains("speed >= 0.02 m/s") &&
                     Catch::Contains("slides at most 0.5 of a step") &&
                     Catch::Contains("at most 0.1 swing-foot touches per stance"));
  CHECK_THAT(claims[1].check, Catch::Contains("roll < 10 deg"));
}

TEST_CASE("C1: walks as the paper says it - a skate walks, a hop, a shuffle and a stand do not") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C1") == Verdict::kReproduced);
  // a slide: the loaded feet slide a fifth of the stride (42 % of a step), within the paper-level
  // gate; only the planted criteria exclude it
  c.gait.footfall.slide_p90 = 0.025;
  c.criteria = calcWalkVerdict(c.gait, true, defaultParams().criteria);
  CHECK(verdictOf(c, "C1") == Verdict::kReproduced);
  CHECK(verdictOf(c, "C1p") != Verdict::kReproduced);
  c = baseContext(baseLog());  // a hop: both feet off the ground 5 % of the time
  c.gait.flight_fraction = 0.05;
  CHECK(verdictOf(c, "C1") == Verdict::kPartly);
  CHECK_THAT(run(c, "C1").why, Catch::Contains("flight 5.00 %"));
  c = baseContext(baseLog());  // a shuffle: touchdowns that do not alternate, no stride period
  c.gait.stride_period_s = NAN;
  CHECK(verdictOf(c, "C1") == Verdict::kPartly);
  CHECK_THAT(run(c, "C1").why, Catch::Contains("does not step alternately"));
  c = baseContext(baseLog());  // stepping on the spot (or creeping backwards): no walk at all
  c.gait.speed_mps = 0.01;
  CHECK(verdictOf(c, "C1") == Verdict::kNotReproduced);
  CHECK_THAT(run(c, "C1").why, Catch::Contains("it steps in place"));
  CHECK_THAT(run(c, "C1").why, Catch::Contains("speed 0.010 m/s >= 0.02 m/s"));
  c.main = outcome("main", "fell", 3.2, false);
  CHECK(verdictOf(c, "C1") == Verdict::kNotReproduced);
  CHECK_THAT(run(c, "C1").measured, Catch::Contains("fell at 3.20 s"));
}

TEST_CASE(
    "C1: one foot stepping or stepping in place is not reproduced, an irregular walk partly") {
  ClaimContext c = baseContext(baseLog());
  // the left foot steps every 0.6 s, the right one stays down (its last touchdown at 9 s):
  // the robot creeps on, no clean stride period
  std::vector<Touchdown> left_only;
  for (const Touchdown& d : c.gait.touchdowns)
    if (d.side == kLeft || d.t < 9.0) left_only.push_back(d);
  c.gait.touchdowns = left_only;
  c.gait.stride_period_s = NAN;
  c.gait.speed_mps = 0.002;
  CHECK(verdictOf(c, "C1") == Verdict::kNotReproduced);
  CHECK_THAT(run(c, "C1").why, Catch::Contains("the right foot touches down 0 times in the "
                                               "second half (fewer than 3): it does not step"));
  CHECK_THAT(run(c, "C1").measured, Catch::Contains("left 16, right 0 (>= 3 each)"));
  // three right touchdowns in the second half: both feet step, but it creeps: not reproduced
  for (double t : {12.0, 15.0, 18.0}) c.gait.touchdowns.push_back({t, kRight, 3.0});
  std::sort(c.gait.touchdowns.begin(), c.gait.touchdowns.end(),
            [](const Touchdown& a, const Touchdown& b) { return a.t < b.t; });
  CHECK(verdictOf(c, "C1") == Verdict::kNotReproduced);
  // ... getting forward at the paper-level speed, the walk irregular: partly
  c.gait.speed_mps = 0.1;
  CHECK(verdictOf(c, "C1") == Verdict::kPartly);
}

TEST_CASE("C1p: reproduced, partly (a walk missing a criterion), not (falls or no walk)") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C1p") == Verdict::kReproduced);
  c.gait.speed_mps = -0.01;  // backwards: no walk as the paper says, so not partly planted
  c.criteria = calcWalkVerdict(c.gait, true, defaultParams().criteria);
  CHECK(verdictOf(c, "C1") == Verdict::kNotReproduced);
  CHECK(verdictOf(c, "C1p") == Verdict::kNotReproduced);
  CHECK_THAT(run(c, "C1p").why, Catch::Contains("no walk as the paper says"));
  CHECK_THAT(run(c, "C1p").why, Catch::Contains("speed -0.010 m/s >= 0.1 m/s"));
  c.gait.speed_mps = 0.05;  // forward, too slow for the planted criteria: partly
  c.criteria = calcWalkVerdict(c.gait, true, defaultParams().criteria);
  CHECK(verdictOf(c, "C1p") == Verdict::kPartly);
  CHECK_THAT(run(c, "C1p").why, Catch::Contains("speed 0.050 m/s >= 0.1 m/s"));
  for (const char* f : {"friction-0.6", "friction-1.5", "friction-2"}) {
    c = baseContext(baseLog());  // planted at mu = 1 but not at this friction: partly
    c.variants[f] = outcome(f, "completed", 30.0, false);
    CHECK(verdictOf(c, "C1p") == Verdict::kPartly);
    CHECK_THAT(run(c, "C1p").why, Catch::Contains(f));
    c.variants.erase(f);  // a missing variant is named, not silently skipped
    CHECK_THROWS_WITH(run(c, "C1p"), Catch::Contains(f));
  }
  c = baseContext(baseLog());  // a skate: the loaded feet slide a fifth of the stride
  c.gait.footfall.slide_p90 = 0.025;
  c.criteria = calcWalkVerdict(c.gait, true, defaultParams().criteria);
  CHECK(verdictOf(c, "C1p") == Verdict::kPartly);
  c.main = outcome("main", "fell", 3.2, false);
  c.criteria = calcWalkVerdict(c.gait, false, defaultParams().criteria);
  CHECK(verdictOf(c, "C1p") == Verdict::kNotReproduced);
  CHECK_THAT(run(c, "C1p").measured, Catch::Contains("fell at 3.20 s"));
}

TEST_CASE("C2: the CPG locked by step 4 reproduced, by 8 partly, later, never or unlocked not") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C2") == Verdict::kReproduced);
  CHECK_THAT(run(c, "C2").measured, Catch::Contains("every 0.5 ms sample") &&
                                        Catch::Contains("0.878 s alone") &&
                                        Catch::Contains("locked to the stride period"));
  // the touchdowns late in their NO cycles for the first steps: the phase settles later
  const auto delayed = [&](int steps) {
    ClaimContext d = c;
    for (int k = 0; k < steps; ++k) d.sample.gait.touchdowns[k].t += 0.05;  // 0.083 cycle
    return d;
  };
  CHECK(verdictOf(delayed(3), "C2") == Verdict::kReproduced);  // settled from step 4
  CHECK(verdictOf(delayed(6), "C2") == Verdict::kPartly);      // from step 7
  CHECK(verdictOf(delayed(12), "C2") == Verdict::kNotReproduced);
  // the NO's first cycles 5 % long: its period settles later
  ClaimContext slow = c;
  for (size_t i = 0; i < slow.sample.no_up_crossings.size(); ++i)
    slow.sample.no_up_crossings[i] += 0.03 * std::min<double>(i, 10) - 0.3;
  CHECK(run(slow, "C2").numbers[1].second > 4);  // no_step
  CHECK(verdictOf(slow, "C2") != Verdict::kReproduced);
  // a CPG at its own period (the free 0.878 s) against a 0.6 s stride: not entrained
  ClaimContext free = c;
  free.sample.no_up_crossings.clear();
  for (double t = 0.15; t < 20.0; t += 0.878) free.sample.no_up_crossings.push_back(t);
  CHECK(verdictOf(free, "C2") == Verdict::kNotReproduced);
  CHECK_THAT(run(free, "C2").measured, Catch::Contains("NOT locked"));
  // entrained but not walking as the paper says: partly
  ClaimContext still = c;
  still.gait.speed_mps = 0.0;
  CHECK(verdictOf(still, "C2") == Verdict::kPartly);
  // without the every-sample record the log's NO output and touchdowns are used, and named
  ClaimContext logged = c;
  logged.sample = SampleGait{};
  CHECK_THAT(run(logged, "C2").measured, Catch::Contains("the log"));
}

TEST_CASE("C3: jerky then steady by feedback reproduced - steady only partly - too short not") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C3") == Verdict::kReproduced);
  c.cpg_alone.zero_periods = {0.5, 0.7, 0.9, 0.878, 0.878};  // the CPG alone as irregular
  CHECK(verdictOf(c, "C3") == Verdict::kPartly);
  LogShape smooth;
  smooth.jerk = 0.0;
  const DataTable even = makeLog(defaultParams(), smooth);
  ClaimContext d = baseContext(even);
  CHECK(verdictOf(d, "C3") == Verdict::kPartly);
  LogShape brief;
  brief.duration = 3.0;
  const DataTable short_log = makeLog(defaultParams(), brief);
  CHECK(verdictOf(baseContext(short_log), "C3") == Verdict::kNotReproduced);
}

TEST_CASE(
    "C4: hip and knee torques from the NO outputs reproduced - one of them partly - none not") {
  CHECK(verdictOf(baseContext(baseLog()), "C4") == Verdict::kReproduced);
  LogShape loose;
  loose.track = false;  // joints that do not follow: reported, not judged
  const DataTable untracked = makeLog(defaultParams(), loose);
  CHECK(verdictOf(baseContext(untracked), "C4") == Verdict::kReproduced);
  LogShape extra;
  extra.tau_offset = 0.5;  // something else adds to the hip torque
  const DataTable offset = makeLog(defaultParams(), extra);
  CHECK(verdictOf(baseContext(offset), "C4") == Verdict::kPartly);
  extra.knee_offset = 0.5;
  const DataTable both = makeLog(defaultParams(), extra);
  CHECK(verdictOf(baseContext(both), "C4") == Verdict::kNotReproduced);
  // the recomputation honours limits.mode: the same log judged under another mode fails
  ClaimContext c = baseContext(baseLog());
  c.params.limits.mode = LimitMode::kOff;
  c.params.torque.output_scale = 1.0;
  CHECK(verdictOf(c, "C4") == Verdict::kNotReproduced);
}

TEST_CASE("C5: a first-step ankle peak in both legs reproduced, one partly, none not") {
  CHECK(verdictOf(baseContext(baseLog()), "C5") == Verdict::kReproduced);
  LogShape one;
  one.ankle_rise = {3.0, 1.0};
  const DataTable one_log = makeLog(defaultParams(), one);
  CHECK(verdictOf(baseContext(one_log), "C5") == Verdict::kPartly);
  LogShape none;
  none.ankle_rise = {1.0, 1.0};
  const DataTable none_log = makeLog(defaultParams(), none);
  CHECK(verdictOf(baseContext(none_log), "C5") == Verdict::kNotReproduced);
  ClaimContext c = baseContext(baseLog());
  c.gait.touchdowns.clear();  // no steps: judged, not an error
  CHECK(verdictOf(c, "C5") == Verdict::kNotReproduced);
}

TEST_CASE("C6, C8: a part is needed when the walk without it fails while the main walk walks") {
  for (const char* id : {"C6", "C8"}) {
    const std::string v = std::string(id) == "C6" ? "no-ankle-controller" : "no-feedback";
    ClaimContext c = baseContext(baseLog());
    CHECK(verdictOf(c, id) == Verdict::kReproduced);
    c.variants[v] = outcome(v, "completed", 30.0, true);
    CHECK(verdictOf(c, id) == Verdict::kNotReproduced);
    c = baseContext(baseLog());
    c.gait.flight_fraction = 0.05;  // the main walk hops: it does not walk as the paper says
    CHECK(verdictOf(c, id) == Verdict::kNotReproduced);
  }
  ClaimContext c = baseContext(baseLog());
  c.variants["no-feedback"].measures["stride_period_s"] = NAN;  // does not step cleanly
  CHECK_THAT(run(c, "C8").measured, Catch::Contains("stride period n/a"));
}

TEST_CASE("C6, C8: the ablations are judged by the paper's gate, the planted reading beside") {
  for (const char* id : {"C6", "C8"}) {
    const std::string v = std::string(id) == "C6" ? "no-ankle-controller" : "no-feedback";
    // without the part the robot completes and walks on at 0.159 m/s but drifts 72 % of its
    // distance sideways: no planted walk, a walk as the paper says it
    ClaimContext c = baseContext(baseLog());
    WalkOutcome drifting = outcome(v, "completed", 30.0, false);
    drifting.walks_as_paper = true;
    drifting.measures["speed_mps"] = 0.159;
    drifting.measures["distance_m"] = 4.77;
    drifting.measures["lateral_drift_m"] = 0.72 * 4.77;
    c.variants[v] = drifting;
    const Claim cl = run(c, id);
    CHECK(cl.verdict == Verdict::kNotReproduced);
    CHECK_THAT(cl.measured, Catch::Contains("completed 30.0 s, walks as the paper says (planted: "
                                            "does not walk) (speed 0.159 m/s, drift 72.0 % of "
                                            "the distance)"));
    CHECK_THAT(cl.why, Catch::Contains("not with planted feet"));
    // it completes but does not walk as the paper says (it stands): the part is needed
    c.variants[v].walks_as_paper = false;
    CHECK(verdictOf(c, id) == Verdict::kReproduced);
    // a main walk that misses a planted criterion still walks as the paper says
    failCheck(c.criteria, "drift");
    CHECK(verdictOf(c, id) == Verdict::kReproduced);
    // one that does not step alternately does not
    c.gait.stride_period_s = NAN;
    CHECK(verdictOf(c, id) == Verdict::kNotReproduced);
  }
}

TEST_CASE("C7: every joint on a cycle reproduced - the hips only partly - a fallen walk not") {
  CHECK(verdictOf(baseContext(baseLog()), "C7") == Verdict::kReproduced);
  LogShape shape;
  shape.periodic_knees = false;
  const DataTable knees = makeLog(defaultParams(), shape);
  CHECK(verdictOf(baseContext(knees), "C7") == Verdict::kPartly);
  ClaimContext c = baseContext(baseLog());
  c.main = outcome("main", "fell", 3.2, false);
  CHECK(verdictOf(c, "C7") == Verdict::kNotReproduced);
}

TEST_CASE("C7: a knee that jumps three cycles before the end has not converged - five before has") {
  // a 0.05 rad bump of both knees (about 10 % of their swing) 2.5 cycles before the log's end:
  // the last cycle repeats the one before, the third-last does not
  LogShape late;
  late.knee_bump_at = 20.0 - 2.5 * 0.6;
  const DataTable late_log = makeLog(defaultParams(), late);
  const Claim cl = run(baseContext(late_log), "C7");
  INFO(cl.measured);
  CHECK(cl.verdict == Verdict::kPartly);  // the hips converge, the knees not yet
  CHECK(cl.numbers[2].second > 0.02);     // other_mismatch
  // 6.5 cycles before the end: outside the last five
  LogShape early;
  early.knee_bump_at = 20.0 - 6.5 * 0.6;
  const DataTable early_log = makeLog(defaultParams(), early);
  CHECK(verdictOf(baseContext(early_log), "C7") == Verdict::kReproduced);
}

TEST_CASE(
    "C10: inside the region and oscillating reproduced - oscillating only partly - else not") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C10") == Verdict::kReproduced);
  CHECK_THAT(run(c, "C10").measured, Catch::Contains("does not oscillate"));
  // it holds by the departure A1: the printed order needs w_ef > 2.5
  CHECK_THAT(run(c, "C10").check, Catch::Contains("w_ef > 2.5 against Table II's w_ef = 2"));
  CHECK_THAT(calcVerdictText(run(c, "C10")), Catch::Contains("departures A1"));
  // the printed form (that order, eq. 2 by u): the network oscillates at 0.625 s, one NO not
  ClaimContext printed = c;
  printed.cpg_readings.push_back({{"tau_s", 0.15},
                                  {"tau_adapt_s", 0.1},
                                  {"condition_w_ef_min", 2.5},
                                  {"isolated_inside_region", 0},
                                  {"network_oscillates", 1},
                                  {"network_period_s", 0.625},
                                  {"isolated_oscillates", 0},
                                  {"adaptation_by_u", 1}});
  CHECK_THAT(run(printed, "C10").measured,
             Catch::Contains("(the printed form): tau = 0.15 s, tau' = 0.1 s: needs w_ef > 2.500, "
                             "w_ef = 2: outside; the network oscillates (period 0.625 s) (one NO "
                             "alone does not oscillate)"));
  c.cpg_readings[1]["network_oscillates"] = 1;  // the text follows the data
  CHECK_THAT(run(c, "C10").measured, !Catch::Contains("does not oscillate"));
  c.cpg_readings[0]["isolated_inside_region"] = 0;
  CHECK(verdictOf(c, "C10") == Verdict::kPartly);
  c.cpg_readings[0]["network_oscillates"] = 0;
  CHECK(verdictOf(c, "C10") == Verdict::kNotReproduced);
}

TEST_CASE("C11: small lateral motion that needs the lateral PD reproduced, not needed partly") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C11") == Verdict::kReproduced);
  c.variants["no-lateral-pd"] = outcome("no-lateral-pd", "completed", 30.0, true);
  CHECK(verdictOf(c, "C11") == Verdict::kPartly);
  failCheck(c.criteria, "roll");
  CHECK(verdictOf(c, "C11") == Verdict::kNotReproduced);
  c = baseContext(baseLog());
  c.variants["no-lateral-pd"] = outcome("no-lateral-pd", "diverged", 1.24, false);
  CHECK(verdictOf(c, "C11") == Verdict::kReproduced);
  CHECK_THAT(run(c, "C11").measured, Catch::Contains("diverged at 1.24 s"));
  // without the lateral PD it completes, rolling as little, but does not walk as the paper says
  // (it shuffles): the PD is needed
  c = baseContext(baseLog());
  c.variants["no-lateral-pd"] = outcome("no-lateral-pd", "completed", 30.0, false);
  CHECK(verdictOf(c, "C11") == Verdict::kReproduced);
  CHECK_THAT(run(c, "C11").measured, Catch::Contains("does not walk as the paper says"));
  // it walks as the paper says, without planted feet, rolling as little: not needed, partly
  c.variants["no-lateral-pd"].walks_as_paper = true;
  CHECK(verdictOf(c, "C11") == Verdict::kPartly);
  CHECK_THAT(run(c, "C11").measured,
             Catch::Contains("walks as the paper says (planted: does not walk)"));
}

TEST_CASE("C12 is reported, with no cost of transport for a walk that does not progress") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C12") == Verdict::kReported);
  c.gait.distance_m = -0.3;
  CHECK_THAT(run(c, "C12").measured, Catch::Contains("undefined"));
}

TEST_CASE("one rule for readings: departures named apart, C4 a consistency check") {
  ClaimContext c = baseContext(baseLog());
  c.params.torque.output_scale = 0.12;  // A7
  const DataTable scaled = makeLog(c.params, LogShape{});
  c.walk = &scaled;
  const Claim c1 = run(c, "C1"), c4 = run(c, "C4");
  CHECK(c1.verdict == Verdict::kReproduced);
  CHECK(c4.verdict == Verdict::kReproduced);
  CHECK_THAT(calcVerdictText(c1), Catch::Contains("A7"));
  // C4 is a consistency check: its own class, its departures named, no reproduction
  CHECK(c4.consistency);
  CHECK_THAT(calcVerdictText(c4), Catch::StartsWith("consistent (a consistency check, no "
                                                    "reproduction; departures A1, A3, A7"));
  CHECK_THAT(c4.measured, Catch::Contains("not directly: departures A7"));
  CHECK(calcReadings(printedParams()).empty());
  Claim as_printed = c1;
  as_printed.readings = calcReadings(printedParams());
  CHECK(calcVerdictText(as_printed) == "reproduced as printed");
  // forced readings and choices are named apart from departures and do not make a departure
  as_printed.readings = {"A2", "A4", "A12"};
  CHECK(calcVerdictText(as_printed) ==
        "reproduced as printed (forced readings A2, A4; chosen A12)");
  as_printed.readings = {"A2", "A7", "A13", "A17"};
  CHECK(calcVerdictText(as_printed) ==
        "reproduced with departures A7, A13, A17 (forced readings A2)");
  as_printed.verdict = Verdict::kNotReproduced;
  CHECK(calcVerdictText(as_printed) ==
        "not reproduced, with departures A7, A13, A17 (forced readings A2)");
  as_printed.verdict = Verdict::kInconclusive;
  CHECK(calcVerdictText(as_printed) ==
        "inconclusive, with departures A7, A13, A17 (forced readings A2)");
  CHECK(std::string(getVerdictWord(Verdict::kInconclusive)) == "inconclusive");
  // forced only where the printed form cannot run or contradicts the paper (A2, A4); A1 and A3
  // (after the cited Matsuoka 1985: the printed forms oscillate too) and A18 (Sec. III-C says
  // single support) are departures
  for (const char* id : {"A2", "A4"}) CHECK(getReadingKind(id) == ReadingKind::kForced);
  for (const char* id : {"A1", "A3", "A18"}) CHECK(getReadingKind(id) == ReadingKind::kDeparture);
  CHECK(getDepartures(calcReadings(defaultParams())) ==
        std::vector<std::string>{"A1", "A3", "A7", "A8", "A13", "A15", "A16", "A17", "A18"});
  Claim main = c1;
  main.readings = calcReadings(defaultParams());
  CHECK(calcVerdictText(main) ==
        "reproduced with departures A1, A3, A7, A8, A13, A15, A16, A17, A18 (forced readings A2, "
        "A4; chosen A12)");
  // each printed form alone is the departure's absence
  Params p = defaultParams();
  p.ankle.support = SupportPhase::kSingle;
  CHECK(getDepartures(calcReadings(p)) ==
        std::vector<std::string>{"A1", "A3", "A7", "A8", "A13", "A15", "A16", "A17"});
}

TEST_CASE("the fall detector sees legs splayed, a knee bent back, the trunk below a hip") {
  const SimParams sim = defaultParams().sim;
  FallPose pose;
  pose.trunk_z = pose.trunk_z0 = 0.5;
  pose.hip_z = {0.4, 0.4};
  pose.knee_z = {0.25, 0.25};
  CHECK(calcFallReason(pose, sim).empty());
  FallPose splayed = pose;
  splayed.q[kRHipRoll] = sim.fall_hip_roll + 0.01;
  CHECK_THAT(calcFallReason(splayed, sim), Catch::Contains("legs splayed"));
  FallPose back = pose;
  back.q[kLKnee] = -sim.fall_knee_back - 0.01;
  CHECK_THAT(calcFallReason(back, sim), Catch::Contains("knee bent backwards"));
  FallPose low = pose;
  low.hip_z[kLeft] = 0.55;
  CHECK_THAT(calcFallReason(low, sim), Catch::Contains("below the left hip"));
}

TEST_CASE("without the lateral PD the robot falls (legs splayed) before its state runs away") {
  Params p = defaultParams();
  p.lateral.kp_hip = p.lateral.kd_hip = p.lateral.kp_ankle = p.lateral.kd_ankle = 0;
  p.lateral.kp_trunk_roll = p.lateral.kd_trunk_roll = 0;
  Walker w(p);
  WalkOptions o(p);
  o.duration = 3.0;
  const WalkRecord r = w.run(o);
  CHECK(r.outcome == Outcome::kFell);
  CHECK_THAT(r.reason, Catch::Contains("legs splayed"));
  CHECK(r.t_end < 1.5);
}

TEST_CASE("claims are judged on a walk that falls and on one that goes backwards") {
  Params fall = defaultParams();
  fall.torque.output_scale = 1.0;  // the literal scale falls within 2 s
  Params back = defaultParams();
  back.init.hip_pitch = -9.5 * M_PI / 180;  // started with the hips extended it walks backwards
  back.init.ankle_pitch = 9.5 * M_PI / 180;
  for (const Params* p : {&fall, &back}) {
    Walker w(*p);
    WalkOptions o(*p);
    o.duration = 12.0;
    const WalkRecord r = w.run(o);
    const DataTable log = DataTable::parse(r.log.str(), "walk");
    WalkOutcome main = outcome("main", outcomeName(r.outcome), r.t_end, false);
    main.reason = r.reason;
    std::vector<WalkOutcome> variants;
    for (const auto& [name, v] : baseContext(baseLog()).variants) variants.push_back(v);
    const ClaimContext c =
        makeClaimContext(*p, log, main, variants, baseContext(baseLog()).cpg_readings);
    std::vector<Claim> claims;
    REQUIRE_NOTHROW(claims = evaluateClaims(c));
    const Claim& c1 = claims.front();
    INFO(c1.measured);
    if (p == &fall) {
      CHECK(r.outcome == Outcome::kFell);
      CHECK(c1.verdict == Verdict::kNotReproduced);
      CHECK_THAT(c1.measured, Catch::Contains("fell at"));
    } else {
      CHECK(r.outcome == Outcome::kCompleted);
      CHECK(c.gait.distance_m < 0);
      // both feet step, but it goes backwards: stepping in place is no walk
      CHECK(c1.verdict == Verdict::kNotReproduced);
      CHECK_THAT(c1.why, Catch::Contains("it steps in place"));
      CHECK(std::isnan(c.gait.stride_period_s));  // it does not step cleanly
    }
    // a fall is no threshold's doing: C1 holds across the analysis range; the backward shuffle
    // (1 mm of swing clearance) is no walk at any threshold, and whether its left foot steps at
    // all rests on analysis.min_swing (its swings last about that long)
    REQUIRE_NOTHROW(calcRobustness(c, claims));
    const std::string& robust = claims.front().robustness;
    if (p == &fall) {
      CHECK_THAT(robust, Catch::StartsWith("holds"));
    } else {
      CHECK_THAT(robust, !Catch::StartsWith("flips: reproduced") &&
                             !Catch::Contains("; reproduced at") && !Catch::Contains("partly at"));
    }
  }
}

TEST_CASE("C9: the paper's limits judged on pairs of walks where they engage") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C9") == Verdict::kReproduced);
  // with the limits it only lasts longer: partly
  c.variants["literal-scale"] = outcome("literal-scale", "fell", 1.5, false, 0.5);
  CHECK(verdictOf(c, "C9") == Verdict::kPartly);
  // and in another pair it lasts longer without them: help and harm even, not reproduced
  c.variants["u0-12"] = outcome("u0-12", "fell", 2.0, false, 0.4);
  c.variants["u0-12-paper-limits-off"] = outcome("u0-12-paper-limits-off", "fell", 3.0, false);
  CHECK(verdictOf(c, "C9") == Verdict::kNotReproduced);
  CHECK_THAT(run(c, "C9").why, Catch::Contains("hasten it in 1"));
  // limits that never engage bear no evidence, whatever the outcomes: inconclusive
  c = baseContext(baseLog());
  c.variants["literal-scale"] = outcome("literal-scale", "completed", 30.0, true, 0.0);
  CHECK(verdictOf(c, "C9") == Verdict::kInconclusive);
  CHECK_THAT(run(c, "C9").why, Catch::Contains("no pair decides the claim"));
}

TEST_CASE(
    "C9 over the sweep: more walks survive with the limits reproduced - as many or none not") {
  ClaimContext c = baseContext(baseLog());
  const auto cell = [](double engaged, double with, double without) {
    return std::map<std::string, double>{{"engaged", engaged},
                                         {"with_completed", with},
                                         {"without_completed", without},
                                         {"with_t_end_s", with ? 20.0 : 1.0},
                                         {"without_t_end_s", without ? 20.0 : 0.8}};
  };
  c.limit_sweep = {cell(1, 1, 0), cell(1, 1, 1), cell(1, 0, 0), cell(0, 1, 0)};
  CHECK(verdictOf(c, "C9") == Verdict::kReproduced);
  CHECK_THAT(run(c, "C9").measured, Catch::Contains("engage (at a limit for >= 1 % of the walk) "
                                                    "in 3 (0 pushed): of those, 2 complete with "
                                                    "the paper's limits, 1 without"));
  c.limit_sweep = {cell(1, 1, 1), cell(1, 0, 0), cell(0, 1, 0)};  // as many: not shown
  CHECK(verdictOf(c, "C9") == Verdict::kNotReproduced);
  c.limit_sweep = {cell(0, 1, 0), cell(0, 0, 0)};  // never engaged: untested
  CHECK(verdictOf(c, "C9") == Verdict::kInconclusive);
  CHECK_THAT(run(c, "C9").why, Catch::Contains("never engage"));
  // engaged, but both walks of each pair fall within 1.25x of each other's time (the limits
  // add 7.5 % at most) or both complete: no run is decided by the limits
  auto close = cell(1, 0, 0);
  close["with_t_end_s"] = 1.075, close["without_t_end_s"] = 1.0;
  c.limit_sweep = {close, close, cell(1, 1, 1)};
  CHECK(verdictOf(c, "C9") == Verdict::kInconclusive);
  CHECK_THAT(run(c, "C9").measured, Catch::Contains("1.25x as long): 0"));
  CHECK_THAT(run(c, "C9").why, Catch::Contains("does not decide the claim"));
  // one pair where the limits make the robot stand 1.3x as long decides it (not reproduced:
  // no more walks complete with the limits)
  close["with_t_end_s"] = 1.3;
  c.limit_sweep = {close, cell(1, 1, 1)};
  CHECK(verdictOf(c, "C9") == Verdict::kNotReproduced);
}

TEST_CASE("C13: every map cell that keeps its posture periodic reproduced - one that stands not") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C13") == Verdict::kReproduced);
  c.maps["kh-kk"] = parseMapTable(
      "cell,a,b,ia,ib,outcome,outcome_code,speed_mps,stride_period_s\n"
      "0,1,1,0,0,completes,1,0.0,nan\n1,2,1,1,0,walks,2,0.2,0.6\n",
      "kh-kk");
  CHECK(verdictOf(c, "C13") == Verdict::kNotReproduced);
  CHECK_THAT(run(c, "C13").measured, Catch::Contains("a = 1, b = 1 (kh-kk"));
  c.maps.erase("u0-kh");  // without the maps: reported, untested
  CHECK(verdictOf(c, "C13") == Verdict::kReported);
}

TEST_CASE("the return map finds attracting cycles of 1 and 2 strides - a drift or a flip is none") {
  // per-stride states: stride period [s], touchdown lag [s], hip angle at touchdown [rad]
  const std::vector<double> c1 = {0.637, 0.318, 0.30}, c2 = {0.600, 0.290, 0.26};
  const auto sequence = [&](int n, auto state) {
    std::vector<std::vector<double>> x;
    for (int k = 0; k < n; ++k) x.push_back(state(k));
    return x;
  };
  const auto mix = [](const std::vector<double>& a, double f) {
    std::vector<double> out;
    for (double v : a) out.push_back(v * f);
    return out;
  };
  // period 1, approached with multiplier 0.6 from 20 % away
  const ReturnMap one =
      calcReturnMap(sequence(30, [&](int k) { return mix(c1, 1 + 0.2 * std::pow(0.6, k)); }));
  CHECK(one.period == 1);
  CHECK(one.contraction == Approx(0.6).epsilon(0.01));  // |multiplier| per stride
  CHECK(one.settled);  // within 1 % from the window's start (0.2 x 0.6^14 = 0.016 %)
  // period 2: strides alternate between c1 and c2, approached with multiplier -0.7 per stride
  // (0.49 per cycle of two)
  const ReturnMap two = calcReturnMap(
      sequence(30, [&](int k) { return mix(k % 2 ? c2 : c1, 1 + 0.1 * std::pow(-0.7, k)); }));
  INFO(two.why);
  CHECK(two.period == 2);
  CHECK(two.contraction == Approx(0.49).epsilon(0.01));
  CHECK(two.residual < 0.01);
  // approached from 30 % away, the multiplier 0.8 per stride: not on the cycle at the window's
  // start (0.3 x 0.8^14 = 1.3 %), on it at its end, the contraction measured
  const ReturnMap slow =
      calcReturnMap(sequence(30, [&](int k) { return mix(c1, 1 + 0.3 * std::pow(0.8, k)); }));
  CHECK(slow.period == 1);
  CHECK(!slow.settled);
  CHECK(slow.contraction == Approx(0.8).epsilon(0.01));
  // period 3 and exact: found; period 5: longer than the 4 strides looked for
  const std::vector<std::vector<double>> cycle3 = {c1, c2, mix(c1, 1.1)};
  CHECK(calcReturnMap(sequence(30, [&](int k) { return cycle3[k % 3]; })).period == 3);
  const ReturnMap five =
      calcReturnMap(sequence(40, [&](int k) { return mix(c1, 1 + 0.1 * (k % 5)); }));
  CHECK(five.period == 0);
  CHECK_THAT(five.why, Catch::Contains("no cycle of up to 4 strides"));
  // on the cycle with 0.1 % noise throughout: noise is no drift
  unsigned seed = 7;
  const auto noise = [&] { return (seed = seed * 1103515245u + 12345u) / 4294967296.0 - 0.5; };
  CHECK(calcReturnMap(sequence(30, [&](int) { return mix(c1, 1 + 0.002 * noise()); })).period == 1);
  // a drift of 0.5 % of the stride per stride (8 % over the last 16): no cycle at any k
  const ReturnMap drift =
      calcReturnMap(sequence(30, [&](int k) { return mix(c1, 1 + 0.005 * k); }));
  CHECK(drift.period == 0);
  CHECK(drift.residual > 0.01);
  // a flip that grows by 1.15 per stride (a period-doubling instability) from 0.1 %: no cycle
  CHECK(calcReturnMap(sequence(30, [&](int k) {
          return mix(c1, 1 + 1e-3 * std::pow(-1.15, k));
        })).period == 0);
  // too few strides to tell
  CHECK(calcReturnMap(sequence(10, [&](int) { return c1; })).period == 0);
  // an angle near 0 at the touchdown is measured against min_scale, not its own size
  const auto small = sequence(30, [&](int) { return std::vector<double>{0.6, 1e-4 * noise()}; });
  CHECK(calcReturnMap(small).period == 0);
  CHECK(calcReturnMap(small, {}, {0.0, 0.1}).period == 1);
}

TEST_CASE(
    "the stride states count the other foot's steps: a double step and a one-foot walk show") {
  // left touchdowns every 0.6 s, the right one 0.3 s after each, twice (0.25 s and 0.45 s) in
  // every third stride
  std::vector<Touchdown> d;
  for (int k = 0; k < 12; ++k) {
    d.push_back({0.6 * k, kLeft, 0.0});
    if (k % 3 == 2) {
      d.push_back({0.6 * k + 0.25, kRight, 0.0});
      d.push_back({0.6 * k + 0.45, kRight, 0.0});
    } else {
      d.push_back({0.6 * k + 0.3, kRight, 0.0});
    }
  }
  const auto x = calcStrideStates(d);
  REQUIRE(x.size() == 11);  // from the second left touchdown on
  CHECK(x[0][0] == Approx(0.6));
  CHECK(x[0][1] == Approx(0.3));
  CHECK(x[0][2] == 1.0);
  CHECK(x[2][1] == Approx(0.25));  // the stride from k = 2 to k = 3
  CHECK(x[2][2] == 2.0);
  // a periodic gait with a double step every third stride: a cycle of 3 strides
  std::vector<Touchdown> longer = d;
  for (int k = 12; k < 40; ++k) {
    longer.push_back({0.6 * k, kLeft, 0.0});
    if (k % 3 == 2) {
      longer.push_back({0.6 * k + 0.25, kRight, 0.0});
      longer.push_back({0.6 * k + 0.45, kRight, 0.0});
    } else {
      longer.push_back({0.6 * k + 0.3, kRight, 0.0});
    }
  }
  CHECK(calcReturnMap(calcStrideStates(longer)).period == 3);
  // a foot that never steps: its count is 0 and its lag the stride period
  std::vector<Touchdown> left;
  for (int k = 0; k < 5; ++k) left.push_back({0.6 * k, kLeft, 0.0});
  const auto one = calcStrideStates(left);
  CHECK(one[1][1] == Approx(0.6));
  CHECK(one[1][2] == 0.0);
}

TEST_CASE(
    "C13: the main walk's strides on an attracting cycle of 2 strides reproduced - a drift not") {
  ClaimContext c = baseContext(baseLog());
  CHECK_THAT(run(c, "C13").measured, Catch::Contains("an attracting cycle of 1 stride "));
  // left strides alternate 0.55 s and 0.65 s (a period-2 gait): no clean stride period, a limit
  // cycle of two strides
  c.gait.touchdowns.clear();
  double t = 0.3;
  for (int k = 0; t < 19.5; ++k) {
    c.gait.touchdowns.push_back({t, kLeft, 0.0});
    c.gait.touchdowns.push_back({t + 0.27, kRight, 0.0});
    t += k % 2 ? 0.55 : 0.65;
  }
  const Claim two = run(c, "C13");
  INFO(two.measured);
  CHECK(two.verdict == Verdict::kReproduced);
  CHECK_THAT(two.measured, Catch::Contains("an attracting cycle of 2 strides"));
  // the right touchdown drifting later by 1 ms a stride: no cycle
  for (size_t i = 1; i < c.gait.touchdowns.size(); i += 2) c.gait.touchdowns[i].t += 0.001 * i;
  const Claim drift = run(c, "C13");
  CHECK(drift.verdict == Verdict::kNotReproduced);
  CHECK_THAT(drift.why, Catch::Contains("settle onto no attracting cycle"));
  // a main walk that falls bears no evidence: the maps decide
  c.main = outcome("main", "fell", 3.2, false);
  CHECK(verdictOf(c, "C13") == Verdict::kReproduced);
}

TEST_CASE("C13: a map cell with a return-map period of 2 has a limit cycle - of 0 has none") {
  ClaimContext c = baseContext(baseLog());
  const std::string head =
      "cell,a,b,ia,ib,outcome,outcome_code,speed_mps,stride_period_s,limit_cycle_strides\n";
  for (const char* name : {"u0-kh", "kh-kk", "tau-beta"})
    c.maps[name] = parseMapTable(
        head + "0,1,1,0,0,walks,2,0.2,0.6,1\n1,2,1,1,0,completes,1,0.12,nan,2\n", name);
  const Claim cl = run(c, "C13");
  CHECK(cl.verdict == Verdict::kReproduced);
  CHECK_THAT(cl.measured,
             Catch::Contains("6 of the 6 map cells") &&
                 Catch::Contains("by its return map's period: 3 of 1 stride, 3 of 2 strides"));
  c.maps["kh-kk"] = parseMapTable(
      head + "0,1,1,0,0,walks,2,0.2,0.6,1\n1,2,1,1,0,completes,1,0.12,nan,0\n", "kh-kk");
  CHECK(verdictOf(c, "C13") == Verdict::kNotReproduced);
}

TEST_CASE("an inconclusive verdict is its own word in the claims x rungs section, and listed") {
  const std::string ladder =
      "claim,rung,file,departures,verdict,headline,value,checks\n"
      "C9,0,0-as-printed.toml,,inconclusive,helped_pairs,0,f1\n"
      "C9,1,1-output-scale.toml,A7,reproduced,helped_pairs,1,f1\n";
  Claim c9;
  c9.id = "C9";
  c9.verdict = Verdict::kInconclusive;
  c9.readings = {"A2", "A7"};
  const std::string s = calcLadderSection(parseLadderClaims(ladder, "l.csv"), {}, {c9});
  CHECK_THAT(s, Catch::Contains("| C9 | inconclusive | **yes** | inconclusive |"));
  CHECK_THAT(s, Catch::Contains("**C9** (inconclusive, with departures A7 (forced readings A2)): "
                                "reproduced at rung 1 (departures A7)."));
  // where each claim is settled: a claim inconclusive at every rung is said to be so
  const std::string never =
      "claim,rung,file,departures,verdict,headline,value,checks\n"
      "C9,0,0-as-printed.toml,,inconclusive,helped_pairs,0,f1\n"
      "C9,1,1-output-scale.toml,A7,inconclusive,helped_pairs,0,f1\n";
  RungSearchRow r0{0, "none", 3000, 11, 4, 1.5, 1, 0.4, 0.35, 0.97};
  RungSearchRow r1{1, "A7", 3000, 11, 2, 2.6, 2, 0.4, 0.35, 0.97};
  CHECK_THAT(calcSettledLines(parseLadderClaims(never, "l.csv"), {}, {r0, r1}, 20.0),
             Catch::Contains("- **C9**: inconclusive at every rung (0..1): no run of its check "
                             "decides it; reproduced in none of 0 admissible population walks "
                             "(budget: 6000 walks of 20 s in 2 rungs, 22 units)."));
  // inconclusive at one rung, not reproduced at the other: both said
  const std::string once =
      "claim,rung,file,departures,verdict,headline,value,checks\n"
      "C9,0,0-as-printed.toml,,inconclusive,helped_pairs,0,f1\n"
      "C9,1,1-output-scale.toml,A7,not-reproduced,helped_pairs,0,f1\n";
  CHECK_THAT(calcSettledLines(parseLadderClaims(once, "l.csv"), {}, {r0, r1}, 20.0),
             Catch::Contains("- **C9**: not reproduced at any rung (0..1) nor in any of 0 "
                             "admissible population walks (budget: 6000 walks of 20 s in 2 rungs, "
                             "22 units); inconclusive at rung 0 (no run of its check decides "
                             "it)."));
}

TEST_CASE("a population counts its inconclusive walks apart from those where a claim holds") {
  std::vector<std::vector<Claim>> walks;
  for (Verdict v : {Verdict::kReproduced, Verdict::kInconclusive, Verdict::kInconclusive,
                    Verdict::kNotReproduced}) {
    std::vector<Claim> claims;
    for (const auto& spec : getClaimTable()) {
      Claim c;
      c.id = spec.id;
      c.verdict = v;
      claims.push_back(c);
    }
    walks.push_back(claims);
  }
  const PopulationRow c9 = calcPopulationRows(walks)[9];
  REQUIRE(c9.claim == "C9");
  CHECK(c9.holds == 1);
  CHECK(c9.inconclusive == 2);
  CHECK(calcPopulationText(c9) == "holds in 1 of 4 walks, inconclusive in 2");
}

TEST_CASE("C14: smooth repeating joint angles reproduced - noisy ones not") {
  {
    const Claim cl = run(baseContext(baseLog()), "C14");
    INFO(cl.measured);
    CHECK(cl.verdict == Verdict::kReproduced);
  }
  LogShape rough;
  rough.smooth_noise = 0.02;  // 20 mrad of noise on every hip and knee angle
  const DataTable noisy = makeLog(defaultParams(), rough);
  CHECK(verdictOf(baseContext(noisy), "C14") != Verdict::kReproduced);
}

TEST_CASE("C15: a stride period that follows the slope reproduced - a flat or erratic one not") {
  ClaimContext c = baseContext(baseLog());
  CHECK(verdictOf(c, "C15") == Verdict::kReproduced);
  const std::string head = "cell,slope_deg,ia,ib,outcome,outcome_code,speed_mps,stride_period_s\n";
  c.maps["slope"] = parseMapTable(
      head + "0,-2,0,0,walks,2,0.2,0.6\n1,0,1,0,walks,2,0.2,0.6005\n2,2,2,0,walks,2,0.2,0.6\n",
      "slope");  // within a sample: does not follow
  CHECK(verdictOf(c, "C15") == Verdict::kNotReproduced);
  c.maps["slope"] = parseMapTable(
      head + "0,-2,0,0,walks,2,0.2,0.59\n1,0,1,0,walks,2,0.2,0.61\n2,2,2,0,walks,2,0.2,0.6\n",
      "slope");  // back and forth
  CHECK(verdictOf(c, "C15") == Verdict::kNotReproduced);
  c.maps.erase("slope");
  CHECK(verdictOf(c, "C15") == Verdict::kReported);
}

TEST_CASE("C16: NOs of fixed period and phase reproduced - a drifting phase or no crossing not") {
  CHECK(verdictOf(baseContext(baseLog()), "C16") == Verdict::kReproduced);
  LogShape above;
  above.knee_hat_mean = 0.6;  // the knee NOs never cross zero: no phase to fix
  const DataTable no_cross = makeLog(defaultParams(), above);
  CHECK(verdictOf(baseContext(no_cross), "C16") == Verdict::kNotReproduced);
  // the CPG alone with a drifting knee is reported beside, the verdict is the walk's
  ClaimContext c = baseContext(baseLog());
  for (size_t i = 0; i < c.cpg_alone.up[1].size(); ++i) c.cpg_alone.up[1][i] += 0.01 * i;
  CHECK(verdictOf(c, "C16") == Verdict::kReproduced);
  CHECK(run(c, "C16").numbers[1].second > 0.01);  // alone_phase_spread
}

TEST_CASE("robustness: a verdict that rests on a threshold says where it flips") {
  LogShape shape;
  shape.gait_columns = true;
  const DataTable log = makeLog(defaultParams(), shape);
  ClaimContext base = baseContext(log);
  // the first five touchdowns 0.016 cycle late: within the 0.02 cycle phase tolerance, not
  // within 0.015 (-25 %)
  for (int k = 0; k < 5; ++k) base.sample.gait.touchdowns[k].t += 0.016 * 0.6;
  const ClaimContext c = calcReanalysedContext(base, base.params);
  std::vector<Claim> claims = evaluateClaims(c);
  auto byId = [&](const std::string& id) -> Claim& {
    for (auto& cl : claims)
      if (cl.id == id) return cl;
    throw std::runtime_error("no claim " + id);
  };
  INFO(byId("C2").measured);
  REQUIRE(byId("C2").verdict == Verdict::kReproduced);
  calcRobustness(c, claims);
  CHECK_THAT(byId("C2").robustness, Catch::Contains("analysis.entrain_phase_tolerance = 0.015"));
  CHECK_THAT(byId("C10").robustness, Catch::StartsWith("holds"));  // C10: the CPG alone
}

TEST_CASE("a gait that does not alternate its feet has no stride period - the rhythm is measured") {
  GaitSummary g;
  g.stride_period_s = 0.6;
  for (int k = 0; k < 20; ++k) g.touchdowns.push_back({0.3 * k, k % 2, k >= 2 ? 0.6 : 0.0});
  CHECK(calcCleanStridePeriod(g, 0.1) == Approx(0.6));
  g.touchdowns[15].side = g.touchdowns[14].side;  // a foot touches down twice in a row
  CHECK(std::isnan(calcCleanStridePeriod(g, 0.1)));
  std::vector<double> t, x;
  for (int k = 0; k < 2000; ++k)
    t.push_back(0.01 * k), x.push_back(std::sin(2 * M_PI * t.back() / 0.878));
  CHECK(calcRhythmPeriod(t, x) == Approx(0.878).epsilon(0.01));
}

TEST_CASE("a check that cannot be computed is an error, not a verdict") {
  ClaimContext c = baseContext(baseLog());
  c.variants.erase("no-feedback");
  CHECK_THROWS_AS(evaluateClaims(c), ClaimError);
  c = baseContext(baseLog());
  c.cpg_readings.clear();
  CHECK_THROWS_AS(evaluateClaims(c), ClaimError);
  c = baseContext(baseLog());
  c.walk = nullptr;
  CHECK_THROWS_AS(evaluateClaims(c), ClaimError);
}

TEST_CASE("every robustness friction other than the file's has its walk variant") {
  const auto names = getFrictionVariants();
  CHECK(names.size() == 3);  // mu = 0.6, 1.5, 2 of criteria.robust_mu_* (1 is the file's)
  for (const std::string& name : names) {
    const Variant* v = nullptr;
    REQUIRE_NOTHROW(v = &getVariant(name));
    Params p = defaultParams();
    applyOverrides(p, v->sets);
    CHECK(fmt::format("friction-{:g}", p.ground.mu) == name);  // it sets that friction only
    CHECK(v->sets.size() == 1);
  }
}

TEST_CASE("with the gait record the claims' gait is the walk summary's, and names its measure") {
  const Params p = defaultParams();
  Walker w(p);
  WalkOptions o(p);
  o.duration = 6.0;
  WalkResult r = judgeWalk(w.run(o), p);
  const DataTable log = DataTable::parse(r.log.str(), "walk");
  const WalkOutcome main = outcome("main", outcomeName(r.outcome), r.t_end, true);
  std::vector<WalkOutcome> variants;
  for (const auto& [name, v] : baseContext(baseLog()).variants) variants.push_back(v);
  SampleGait sample;
  sample.present = true;
  sample.no_up_crossings = r.no_up_crossings;
  sample.samples = r.samples;
  const ClaimContext every =
      makeClaimContext(p, log, main, variants, baseContext(baseLog()).cpg_readings, sample);
  const ClaimContext rows =
      makeClaimContext(p, log, main, variants, baseContext(baseLog()).cpg_readings);
  CHECK(every.gait.speed_mps == r.gait.speed_mps);
  CHECK(every.gait.footfall.slide_p90 == r.gait.footfall.slide_p90);
  CHECK(every.sample.gait.footfall.max_contacts == r.gait.footfall.max_contacts);
  CHECK(rows.gait.footfall.slide_p90 != r.gait.footfall.slide_p90);  // the log's rows differ
  const auto c1 = [](const ClaimContext& c) { return evaluateClaims(c).front().measured; };
  CHECK_THAT(c1(every), Catch::Contains("gait measured on every 0.5 ms sample"));
  CHECK_THAT(c1(rows), Catch::Contains("gait measured on the log's rows"));
  // the robustness re-analysis measures the samples again with its thresholds
  Params other = p;
  other.analysis.contact_force = 60.0;  // a foot counts as loaded only above 60 N
  const ClaimContext again = calcReanalysedContext(every, other);
  CHECK(again.gait.swing_fraction[0] != every.gait.swing_fraction[0]);
  CHECK(again.sample.gait.swing_fraction[0] == again.gait.swing_fraction[0]);
}
