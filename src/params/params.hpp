#pragma once
// Every number the simulation uses, as plain structs in SI units (the unit in each comment).
//
// The structs hold no numbers: every value, its unit, its source (the table or equation of
// the paper, or `chosen: why`) and its provenance live in data/params/paper.toml, which the
// build embeds and defaultParams() parses. Angles are in rad inside the program; a few keys
// of the parameter file are in degrees and say so in their name (`*_deg`).
//
// visitParams() below is the one table of keys and bounds; loading, `--set` overrides,
// validation and the resolved-parameter sidecar files all walk it.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "params/units.hpp"

namespace cpgwalk {

// index of an oscillator in the four-oscillator network (paper Fig. 4)
enum Osc : int { kLeftHip = 0, kLeftKnee = 1, kRightHip = 2, kRightKnee = 3 };
inline constexpr std::array<const char*, 4> kOscNames = {"lh", "lk", "rh", "rk"};

// what drives the self-adaptation state v in eq. 2
enum class AdaptationInput {
  kOutput,     // tau' dv/dt = -v + y   (Matsuoka 1985; our reading)
  kPotential,  // tau' dv/dt = -v + u   (eq. 2 as printed)
};

// how the joint limits of Sec. III-E act
enum class LimitMode {
  kReference,  // the reference angle theta_hat is clipped to the limit
  kStop,       // a stiff one-sided spring-damper stop acts on the joint
  kBoth,       // both of the above
  kOff,        // neither (ablation)
};
// limits.mode's words, in the order of LimitMode
constexpr std::array<std::string_view, 4> kLimitModeNames = {"reference", "stop", "both", "off"};
inline const char* getLimitModeName(LimitMode m) {
  return kLimitModeNames[int(m)].data();
}

// Matsuoka neuron and network constants, Table II and eqs. 1-3.
struct CpgParams {
  double u0;         // tonic (excitive) input [-], Table II
  double beta;       // self-adaptation rate [-], Table II
  double tau;        // membrane time constant tau [s], Table II (prime lost; see paper/)
  double tau_adapt;  // self-adaptation time constant tau' [s], Table II (ditto)
  double w_ef;       // extensor-flexor inhibition within an NO [-], Table II
  double w_hk;       // into hip NO from knee NO of the same leg [-], Table II
  double w_kh;       // into knee NO from hip NO of the same leg [-], Table II
  double w_lr;       // into left hip NO from right hip NO [-], Table II
  double w_rl;       // into right hip NO from left hip NO [-], Table II
  AdaptationInput adaptation_input;  // eq. 2, chosen
  std::array<double, 4> init_ue;     // u_e at t=0 [-], order lh lk rh rk, chosen
  std::array<double, 4> init_uf;     // u_f at t=0 [-], chosen
};

// Stretch-reflex feedback into the CPG, eqs. 4-5.
struct FeedbackParams {
  double k_h;  // hip feedback gain [1/rad], chosen (not in the paper)
  double k_k;  // knee feedback gain [1/rad], chosen (not in the paper)
};

// PD torque generators of the hip and knee pitch joints, eqs. 6-9.
struct TorqueParams {
  double kp_h;              // hip proportional gain [N m/rad], Sec. III-B
  double kd_h;              // hip derivative gain [N m s/rad], Sec. III-B
  double kp_k;              // knee proportional gain [N m/rad], Sec. III-B
  double kd_k;              // knee derivative gain [N m s/rad], Sec. III-B
  double output_scale;      // reference per unit of y_e - y_f [rad], 1 = eqs. 8-9
  double knee_scale_ratio;  // knees' output scale / the hips' [-], 1 = one scale (A16)
  bool knee_from_hip;       // eq. 7 as printed: the hip's terms drive the knee (A2)
  double gain_scale;        // kp_h, kd_h, kp_k, kd_k times this [-], 1 = as printed (A13)
};

// which ankle joint the posture controller of eq. 10 acts on (A4)
enum class PostureAxis {
  kPitch,  // eq. 11 and Sec. III-A: ankle pitch (our reading)
  kRoll,   // Sec. III-C's text: ankle roll (with the trunk roll); pitch gets the lateral PD
};

// which feet eq. 10's trunk terms act on (A18)
enum class SupportPhase {
  kLoaded,  // every foot that carries more than contact_force, double support too (our reading)
  kSingle,  // the one loaded foot in single support only (Sec. III-C's words, strictly)
};

// Posture-stabilizing controller of the ankle pitch joints, eqs. 10-11.
struct AnkleParams {
  double kp1;            // ankle angle gain [N m/rad], chosen
  double kd;             // ankle rate gain [N m s/rad], chosen
  double kp2;            // trunk pitch gain [N m/rad], chosen
  double kd2;            // trunk pitch-rate gain [N m s/rad], chosen
  double contact_force;  // a foot with more normal force supports [N], chosen
  PostureAxis axis;      // A4, chosen
  SupportPhase support;  // A18, chosen
};

// PD control of the four lateral (roll) joints, Sec. III-A.
struct LateralParams {
  double kp_hip;         // hip roll [N m/rad], chosen
  double kd_hip;         // hip roll [N m s/rad], chosen
  double kp_ankle;       // ankle roll [N m/rad], chosen
  double kd_ankle;       // ankle roll [N m s/rad], chosen
  double kp_trunk_roll;  // trunk roll into the stance ankle roll [N m/rad], chosen
  double kd_trunk_roll;  // trunk roll rate into the stance ankle roll [N m s/rad], chosen
};

// Joint limits, Sec. III-E.
struct LimitParams {
  double hip;             // |hip pitch| limit [rad], Sec. III-E
  double knee;            // knee flexion limit [rad], Sec. III-E
  double knee_min;        // knee hyperextension stop [rad], chosen (not the paper's, A9)
  LimitMode mode;         // chosen
  double stop_stiffness;  // mechanical stop [N m/rad], chosen: 10 kp_h
  double stop_damping;    // mechanical stop [N m s/rad], chosen
};

// One link of Table I: mass, length and principal inertia about its centre of mass.
struct LinkParams {
  double mass;                    // [kg]
  double length;                  // [m]
  std::array<double, 3> inertia;  // Ixx, Iyy, Izz about the centre of mass [kg m^2]
};

// The seven-link body, Table I, and the geometry the paper does not give.
struct BodyParams {
  LinkParams trunk;     // Table I
  LinkParams thigh;     // Table I
  LinkParams shank;     // Table I
  LinkParams foot;      // Table I
  double hip_width;     // lateral distance between the hip joints [m], chosen
  double foot_width;    // sole width [m], chosen (< hip_width: feet do not overlap)
  double heel_length;   // sole length behind the ankle axis [m], chosen
  double ankle_height;  // ankle axis above the sole [m], chosen
};

// total mass of the robot: trunk and two legs [kg] (2.8 with Table I)
inline double calcTotalMass(const BodyParams& b) {
  return b.trunk.mass + 2 * (b.thigh.mass + b.shank.mass + b.foot.mass);
}

// Spring-damper ground of Sec. IV; how it resists the tangential motion of a contact point is
// chosen (A12): a spring to the touchdown point (the parameter file's) or a regularised Coulomb
// friction.
enum class FrictionModel {
  kRegularised,  // f_t = -mu f_n v_t / max(|v_t|, v_slip): every loaded point creeps
  kSpring,       // a tangential spring-damper to the touchdown point, sliding at mu f_n
};

struct GroundParams {
  double stiffness;             // normal spring [N/m], Sec. IV
  double damping;               // normal damper [N s/m], Sec. IV
  double mu;                    // friction coefficient [-], chosen
  double slip_velocity;         // velocity at which regularised friction saturates [m/s], chosen
  FrictionModel friction;       // A12, chosen
  double tangential_stiffness;  // spring to the touchdown point [N/m], A12
  double tangential_damping;    // its damper [N s/m], A12
  double slope;  // inclination about the lateral axis, > 0 uphill [rad], analysis knob (0: level)
};

// how the robot's equations of motion are integrated between samples
enum class Integrator {
  kSymplecticEuler,  // semi-implicit Euler, fixed step ts/substeps (fast default)
  kRk4,              // classical Runge-Kutta, fixed step ts/substeps
  kRkMerson,         // Simbody's error-controlled Runge-Kutta-Merson at `accuracy`
};

// The sample-update-apply loop of Sec. IV.
struct SimParams {
  double ts;              // controller sample time Ts [s], Sec. IV
  double cpg_dt;          // CPG integration step inside a sample [s], chosen (= Ts)
  Integrator integrator;  // chosen
  int substeps;           // fixed integrator steps per sample [-], chosen
  double accuracy;        // accuracy of the rkmerson integrator [-], chosen
  double duration;        // default walk length [s], chosen
  double log_every;       // time between rows of a walk or CPG log [s] (a multiple of ts)
  double gravity;         // [m/s^2], chosen: standard gravity (the paper gives none)
  double fall_height;     // fall: trunk centre below this fraction of its start height [-]
  double fall_tilt;       // fall: |trunk pitch or roll| [rad]
  double max_rate;        // diverged: a generalized speed beyond this [rad/s or m/s], chosen
  // fall: not standing on the feet (sim/fall.hpp) [rad], chosen
  double fall_hip_roll;   // |hip roll|: legs splayed
  double fall_hip_pitch;  // |hip pitch|
  double fall_knee_back;  // knee bent backwards
  double fall_ankle;      // |ankle pitch| or |roll|
};

// Initial standing posture (theta_h0, theta_k0 of eqs. 4-5).
struct InitParams {
  double hip_pitch;    // [rad], chosen: upright (Sec. IV, "upright posture")
  double knee;         // [rad], chosen
  double ankle_pitch;  // [rad], chosen
};

// Gait measures (gait/gait.hpp): what counts as a step, when a gait is entrained.
struct AnalysisParams {
  double contact_force;  // a foot is loaded above this normal force [N], chosen
  double max_gap;    // longer airborne gaps inside a stance are hops [s], the planted-walk criteria
  double min_swing;  // shorter lifts of a foot are bounces, not swings [s], chosen
  double min_stance;                // shorter contacts are scuffs, not steps [s], chosen
  double stride_tolerance;          // entrained: stride periods within this fraction [-]
  double stride_spread;             // steps cleanly: late strides within this fraction [-], chosen
  double entrain_period_tolerance;  // C2: NO cycles within this fraction of the final [-], chosen
  double entrain_phase_tolerance;   // C2: touchdown phases within this of the final [cycle], chosen
};

// What "walks" means: the planted-walk criteria (gait/criteria.hpp judges a walk by these).
struct WalkCriteria {
  double min_speed_mps;             // forward speed over the second half [m/s]
  double max_flight_fraction;       // both feet unloaded, fraction of the samples [-]
  double max_drift_ratio;           // lateral drift / distance over the second half [-]
  double max_roll;                  // |trunk roll| [rad]
  double max_slide_ratio;           // per-stance slide (90th percentile) / stride length [-]
  double min_clearance_m;           // swing clearance, 10th percentile [m]
  int min_stances;                  // stances over the second half [-]
  double paper_min_speed_mps;       // "walks continuously" (C1 as the paper says it) [m/s]
  double paper_min_clearance_m;     // ... its swing feet leave the ground: 10th percentile [m]
  double paper_max_slide_ratio;     // ... a stance slides at most this of a step (p90) [-]
  double paper_max_hops;            // ... in-stance hops per stance, at most [-]
  double paper_max_scuffs;          // ... swing-foot touches (scuffs) per stance, at most [-]
  std::array<double, 4> robust_mu;  // frictions of the robustness criterion [-]
  double robust_duration_s;         // walk at each of them [s]
  double robust_slide_ratio;        // slide limit there (instead of max_slide_ratio) [-]
};

// the sections of the parameter file: what visitParams walks. Params adds the rule that only
// the loader makes one; code without the loader (the browser lab's module) holds the sections.
struct ParamSections {
  CpgParams cpg;
  FeedbackParams feedback;
  TorqueParams torque;
  AnkleParams ankle;
  LateralParams lateral;
  LimitParams limits;
  BodyParams body;
  GroundParams ground;
  SimParams sim;
  InitParams init;
  AnalysisParams analysis;
  WalkCriteria criteria;
};

struct Params : ParamSections {
  // throws ParamError naming the first bad key (its range, then the relations between keys)
  void validate() const;

 private:
  // only defaultParams() and the loader make a Params from nothing (the structs hold no numbers)
  Params();
  friend Params parseParamText(const std::string& text, const std::string& source,
                               const Params* base);
};

// One-line description of bad input; what() is ready to print.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The allowed values of one key, in file units. The kind (real, integer, boolean, choice)
// comes from the field's type; choices lists an enum's names in the order of its values.
struct Bounds {
  double lo = 0.0, hi = 0.0;
  bool lo_open = false;  // the range excludes lo
  double scale = 1.0;    // file value * scale = field value (deg -> rad)
  std::array<std::string_view, 4> choices{};
};

constexpr Bounds range(double lo, double hi) {
  return {lo, hi};
}
constexpr Bounds positive(double hi) {
  return {0.0, hi, true};
}
constexpr Bounds degrees(double lo, double hi, bool lo_open) {
  return {lo, hi, lo_open, kRadPerDeg};
}
constexpr Bounds anyBool() {
  return {};
}
constexpr Bounds oneOf(std::string_view a, std::string_view b, std::string_view c = {},
                       std::string_view d = {}) {
  return {0.0, 0.0, false, 1.0, {a, b, c, d}};
}

namespace detail {
template <class P, class F>
void visitLink(F& f, const std::string& name, P& l) {
  const std::string k = "body." + name;
  f(k + "_mass", positive(100.0), l.mass);
  f(k + "_length", positive(10.0), l.length);
  f(k + "_ixx", positive(100.0), l.inertia[0]);
  f(k + "_iyy", positive(100.0), l.inertia[1]);
  f(k + "_izz", positive(100.0), l.inertia[2]);
}
// a PD gain pair: P in [0, 1e4] N m/rad, D in [0, 1e3] N m s/rad
template <class F, class T>
void visitPd(F& f, const char* kp_key, T& kp, const char* kd_key, T& kd) {
  f(kp_key, range(0.0, 1e4), kp);
  f(kd_key, range(0.0, 1e3), kd);
}
}  // namespace detail

// Calls f(key, bounds, field) for every key of the parameter file, in the file's order; P is
// Params or const Params (the field is then const). This is the one table of keys and
// bounds: loading, --set, validation and the sidecar files all walk it. Values, units and
// notes live in data/params/paper.toml; adding a key is one entry there and one line here.
template <class P, class F>
void visitParams(P& p, F&& f) {
  auto& c = p.cpg;
  f("cpg.u0", positive(100.0), c.u0);
  f("cpg.beta", range(0.0, 100.0), c.beta);
  f("cpg.tau", positive(10.0), c.tau);
  f("cpg.tau_adapt", positive(10.0), c.tau_adapt);
  f("cpg.w_ef", range(0.0, 20.0), c.w_ef);
  f("cpg.w_hk", range(0.0, 20.0), c.w_hk);
  f("cpg.w_kh", range(0.0, 20.0), c.w_kh);
  f("cpg.w_lr", range(0.0, 20.0), c.w_lr);
  f("cpg.w_rl", range(0.0, 20.0), c.w_rl);
  f("cpg.adaptation_input", oneOf("y", "u"), c.adaptation_input);
  for (int i = 0; i < 4; ++i) {
    const std::string n = kOscNames[i];
    f("cpg.init_ue_" + n, range(-100.0, 100.0), c.init_ue[i]);
    f("cpg.init_uf_" + n, range(-100.0, 100.0), c.init_uf[i]);
  }
  f("feedback.k_h", range(0.0, 100.0), p.feedback.k_h);
  f("feedback.k_k", range(0.0, 100.0), p.feedback.k_k);
  auto& t = p.torque;
  detail::visitPd(f, "torque.kp_h", t.kp_h, "torque.kd_h", t.kd_h);
  detail::visitPd(f, "torque.kp_k", t.kp_k, "torque.kd_k", t.kd_k);
  f("torque.output_scale", positive(10.0), t.output_scale);
  f("torque.knee_scale_ratio", positive(10.0), t.knee_scale_ratio);
  f("torque.knee_from_hip", anyBool(), t.knee_from_hip);
  f("torque.gain_scale", positive(10.0), t.gain_scale);
  auto& a = p.ankle;
  detail::visitPd(f, "ankle.kp1", a.kp1, "ankle.kd", a.kd);
  detail::visitPd(f, "ankle.kp2", a.kp2, "ankle.kd2", a.kd2);
  f("ankle.contact_force", range(0.0, 1e3), a.contact_force);
  f("ankle.posture_axis", oneOf("pitch", "roll"), a.axis);
  f("ankle.support", oneOf("loaded", "single"), a.support);
  auto& la = p.lateral;
  detail::visitPd(f, "lateral.kp_hip", la.kp_hip, "lateral.kd_hip", la.kd_hip);
  detail::visitPd(f, "lateral.kp_ankle", la.kp_ankle, "lateral.kd_ankle", la.kd_ankle);
  detail::visitPd(f, "lateral.kp_trunk_roll", la.kp_trunk_roll, "lateral.kd_trunk_roll",
                  la.kd_trunk_roll);
  auto& lim = p.limits;
  f("limits.hip_deg", degrees(0.0, 180.0, true), lim.hip);
  f("limits.knee_deg", degrees(0.0, 180.0, true), lim.knee);
  f("limits.knee_min_deg", degrees(-180.0, 0.0, false), lim.knee_min);
  f("limits.mode",
    oneOf(kLimitModeNames[0], kLimitModeNames[1], kLimitModeNames[2], kLimitModeNames[3]),
    lim.mode);
  f("limits.stop_stiffness", range(0.0, 1e5), lim.stop_stiffness);
  f("limits.stop_damping", range(0.0, 1e3), lim.stop_damping);
  auto& b = p.body;
  detail::visitLink(f, "trunk", b.trunk);
  detail::visitLink(f, "thigh", b.thigh);
  detail::visitLink(f, "shank", b.shank);
  detail::visitLink(f, "foot", b.foot);
  f("body.hip_width", positive(1.0), b.hip_width);
  f("body.foot_width", positive(1.0), b.foot_width);
  f("body.heel_length", range(0.0, 1.0), b.heel_length);
  f("body.ankle_height", range(0.0, 1.0), b.ankle_height);
  auto& g = p.ground;
  f("ground.stiffness", positive(1e8), g.stiffness);
  f("ground.damping", range(0.0, 1e6), g.damping);
  f("ground.mu", range(0.0, 10.0), g.mu);
  f("ground.slip_velocity", positive(1.0), g.slip_velocity);
  f("ground.friction", oneOf("regularised", "spring"), g.friction);
  f("ground.tangential_stiffness", range(0.0, 1e8), g.tangential_stiffness);
  f("ground.tangential_damping", range(0.0, 1e6), g.tangential_damping);
  f("ground.slope_deg", degrees(-30.0, 30.0, false), g.slope);
  auto& s = p.sim;
  f("sim.ts", positive(0.1), s.ts);
  f("sim.cpg_dt", positive(0.1), s.cpg_dt);
  f("sim.integrator", oneOf("symplectic-euler", "rk4", "rkmerson"), s.integrator);
  f("sim.substeps", range(1, 1000), s.substeps);
  f("sim.accuracy", range(1e-12, 0.1), s.accuracy);  // below 1e-12: round-off, no progress
  f("sim.duration", positive(3600.0), s.duration);
  f("sim.log_every", positive(10.0), s.log_every);
  f("sim.gravity", positive(100.0), s.gravity);
  f("sim.fall_height", range(0.0, 1.0), s.fall_height);
  f("sim.fall_tilt_deg", degrees(0.0, 180.0, true), s.fall_tilt);
  f("sim.fall_hip_roll_deg", degrees(0.0, 180.0, true), s.fall_hip_roll);
  f("sim.fall_hip_pitch_deg", degrees(0.0, 180.0, true), s.fall_hip_pitch);
  f("sim.fall_knee_back_deg", degrees(0.0, 180.0, true), s.fall_knee_back);
  f("sim.fall_ankle_deg", degrees(0.0, 180.0, true), s.fall_ankle);
  f("sim.max_rate", positive(1e6), s.max_rate);
  auto& in = p.init;
  f("init.hip_pitch_deg", degrees(-90.0, 90.0, false), in.hip_pitch);
  f("init.knee_deg", degrees(-90.0, 90.0, false), in.knee);
  f("init.ankle_pitch_deg", degrees(-90.0, 90.0, false), in.ankle_pitch);
  f("analysis.contact_force", positive(1e3), p.analysis.contact_force);
  f("analysis.max_gap", positive(10.0), p.analysis.max_gap);
  f("analysis.min_swing", positive(10.0), p.analysis.min_swing);
  f("analysis.min_stance", positive(10.0), p.analysis.min_stance);
  f("analysis.stride_tolerance", positive(1.0), p.analysis.stride_tolerance);
  f("analysis.stride_spread", positive(1.0), p.analysis.stride_spread);
  f("analysis.entrain_period_tolerance", positive(1.0), p.analysis.entrain_period_tolerance);
  f("analysis.entrain_phase_tolerance", positive(0.5), p.analysis.entrain_phase_tolerance);
  auto& w = p.criteria;
  const auto crit = [&f](const std::string& key, Bounds b, auto& field) {
    f("criteria." + key, b, field);
  };
  crit("min_speed", range(0.0, 10.0), w.min_speed_mps);
  crit("max_flight", positive(1.0), w.max_flight_fraction);
  crit("max_drift", positive(10.0), w.max_drift_ratio);
  crit("max_roll_deg", degrees(0.0, 90.0, true), w.max_roll);
  crit("max_slide", positive(10.0), w.max_slide_ratio);
  crit("min_clearance", range(0.0, 1.0), w.min_clearance_m);
  crit("min_stances", range(0, 10000), w.min_stances);
  crit("paper_min_speed", range(0.0, 10.0), w.paper_min_speed_mps);
  crit("paper_min_clearance", range(0.0, 1.0), w.paper_min_clearance_m);
  crit("paper_max_slide", range(0.0, 100.0), w.paper_max_slide_ratio);
  crit("paper_max_hops", range(0.0, 100.0), w.paper_max_hops);
  crit("paper_max_scuffs", range(0.0, 100.0), w.paper_max_scuffs);
  for (size_t i = 0; i < w.robust_mu.size(); ++i)
    crit("robust_mu_" + std::to_string(i + 1), positive(10.0), w.robust_mu[i]);
  crit("robust_duration", positive(3600.0), w.robust_duration_s);
  crit("robust_slide", positive(10.0), w.robust_slide_ratio);
}

// the unit and note of a key, from the trailing comment of its line in
// data/params/paper.toml ("[unit] note"); empty for an unknown key
struct KeyDoc {
  std::string unit;  // in file units; "" for a dimensionless key ("[-]" in the file)
  std::string note;  // source: "Table II", "eq. 6", "chosen: search_walk (seed 1)"
};
const KeyDoc& getKeyDoc(const std::string& key);

// the text of data/params/paper.toml, embedded at build time
std::string_view getPaperToml();

// the paper's values: data/params/paper.toml as embedded at build time
Params defaultParams();

// the table of a data file's sidecar that lists the units of its CSV's columns (files/output.hpp):
// not parameters, skipped when a sidecar is read as a parameter file
inline constexpr const char* kUnitsSection = "units";

// parses a parameter file's text on top of *base (nullptr: every key must be given);
// errors name `source`; throws ParamError
Params parseParamText(const std::string& text, const std::string& source, const Params* base);

// load a parameter file on top of the defaults; throws ParamError
// the largest parameter file read (paper.toml is about 20 kB)
constexpr std::uintmax_t kMaxParamFileBytes = std::uintmax_t(16) << 20;  // [byte] 16 MiB
Params loadParams(const std::string& path);

// apply `section.key=value` overrides in order, each value parsed as the TOML value it would
// be in the file (a bare word is taken as a string for a choice key); throws ParamError
// naming the override
void applyOverrides(Params& p, const std::vector<std::string>& overrides);

// the resolved parameters as a TOML document with units and sources as comments
std::string formatParams(const Params& p, const std::string& header);

// the value of `key` as its TOML text in file units ("4.5", "true", "\"output\""); throws
// ParamError for a key that is not a parameter
std::string getParamText(const Params& p, const std::string& key);
// every parameter key ("cpg.tau", ...) in the file's order
std::vector<std::string> getParamKeys();

// A parameter file's text with new values: each `key = value  # [unit] note` line of `text`
// named in `values` gets the value (TOML text) and the note (keeping the unit); throws
// ParamError for a key the text does not have. For a search writing its result into
// data/params/paper.toml with its provenance.
struct ParamUpdate {
  std::string key, value, note;
};
std::string updateParamText(const std::string& text, const std::vector<ParamUpdate>& updates);

// `text` with every line that starts with `marker` replaced by `line` (a search's run line,
// "# search_walk: ..."); throws ParamError when no line starts with it
std::string replaceMarkedLine(const std::string& text, const std::string& marker,
                              const std::string& line);

}  // namespace cpgwalk
