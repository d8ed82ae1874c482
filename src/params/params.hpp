#pragma once
// Every number the simulation uses, as plain structs in SI units.
//
// The defaults are the paper's values where it gives one (the comment cites the table or
// equation) and a documented choice where it does not (the comment says `chosen`).
// data/params/paper.toml holds the same values with longer notes; a test checks that the two
// agree. Angles are in rad inside the program; a few keys of the parameter file are in degrees
// and say so in their name (`*_deg`).
//
// describeParams() binds every field to its key in the parameter file, its unit, its allowed
// range and its source; loading, `--set` overrides, validation and the resolved-parameter
// sidecar files are all driven by that one table, so a key cannot exist in one and not the
// other.

#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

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

// Matsuoka neuron and network constants, Table II and eqs. 1-3.
struct CpgParams {
  double u0 = 5.0;          // tonic (excitive) input [-], Table II
  double beta = 3.0;        // self-adaptation rate [-], Table II
  double tau = 0.10;        // membrane time constant tau [s], Table II (prime lost; see paper/)
  double tau_adapt = 0.15;  // self-adaptation time constant tau' [s], Table II (ditto)
  double w_ef = 2.0;        // extensor-flexor inhibition within an NO [-], Table II
  double w_hk = 1.0;        // into hip NO from knee NO of the same leg [-], Table II
  double w_kh = 1.0;        // into knee NO from hip NO of the same leg [-], Table II
  double w_lr = 2.0;        // into left hip NO from right hip NO [-], Table II
  double w_rl = 2.0;        // into right hip NO from left hip NO [-], Table II
  AdaptationInput adaptation_input = AdaptationInput::kOutput;  // eq. 2, chosen
  std::array<double, 4> init_ue = {0.1, 0.0, 0.0,
                                   0.0};  // u_e at t=0 [-], order lh lk rh rk, chosen
  std::array<double, 4> init_uf = {0.0, 0.0, 0.0, 0.0};  // u_f at t=0 [-], chosen
};

// Stretch-reflex feedback into the CPG, eqs. 4-5. Values marked `search_walk` come from
// experiments/search_walk (seed 1); data/params/paper.toml says which run.
struct FeedbackParams {
  double k_h = 5.78766;  // hip feedback gain [1/rad], chosen (not in the paper)
  double k_k = 5.36075;  // knee feedback gain [1/rad], chosen (not in the paper)
};

// PD torque generators of the hip and knee pitch joints, eqs. 6-9.
struct TorqueParams {
  double kp_h = 300.0;  // hip proportional gain [N m/rad], Sec. III-B
  double kd_h = 10.0;   // hip derivative gain [N m s/rad], Sec. III-B
  double kp_k = 20.0;   // knee proportional gain [N m/rad], Sec. III-B
  double kd_k = 0.5;    // knee derivative gain [N m s/rad], Sec. III-B
  double output_scale =
      0.120373;  // rad of reference per unit of y_e - y_f [rad], 1 = eqs. 8-9; search_walk
  double knee_scale_ratio = 1.0;  // knee's output scale / the hip's [-], 1 = one scale (A7)
  bool knee_from_hip = false;  // eq. 7 as printed: the hip's terms drive the knee (A2)
  double gain_scale = 1.0;     // all four gains above times this [-], 1 = as printed (A13)
};

// which ankle joint the posture controller of eq. 10 acts on (A4)
enum class PostureAxis {
  kPitch,  // eq. 11 and Sec. III-A: ankle pitch (our reading)
  kRoll,   // Sec. III-C's text: ankle roll (with the trunk roll); pitch gets the lateral PD
};

// Posture-stabilizing controller of the ankle pitch joints, eqs. 10-11.
struct AnkleParams {
  double kp1 = 24.0261;                    // ankle angle gain [N m/rad], chosen
  double kd = 1.50876;                     // ankle rate gain [N m s/rad], chosen
  double kp2 = 14.2001;                    // trunk pitch gain [N m/rad], chosen
  double kd2 = 0.0;                        // trunk pitch-rate gain [N m s/rad], chosen
  double contact_force = 1.0;              // a foot with more normal force supports [N], chosen
  PostureAxis axis = PostureAxis::kPitch;  // A4, chosen
};

// PD control of the four lateral (roll) joints, Sec. III-A.
struct LateralParams {
  double kp_hip = 59.4998;         // hip roll [N m/rad], chosen
  double kd_hip = 1.81895;         // hip roll [N m s/rad], chosen
  double kp_ankle = 5.56034;       // ankle roll [N m/rad], chosen
  double kd_ankle = 0.666133;      // ankle roll [N m s/rad], chosen
  double kp_trunk_roll = 13.2972;  // trunk roll into the stance ankle roll [N m/rad], chosen
  double kd_trunk_roll =
      0.393656;  // trunk roll rate into the stance ankle roll [N m s/rad], chosen
};

// Joint limits, Sec. III-E.
struct LimitParams {
  double hip = 30.0 * 3.14159265358979323846 / 180.0;   // |hip pitch| limit [rad], Sec. III-E
  double knee = 50.0 * 3.14159265358979323846 / 180.0;  // knee flexion limit [rad], Sec. III-E
  LimitMode mode = LimitMode::kBoth;                    // chosen
  double stop_stiffness = 3000.0;  // mechanical stop [N m/rad], chosen: 10 kp_h
  double stop_damping = 2.0;       // mechanical stop [N m s/rad], chosen
};

// One link of Table I: mass, length and principal inertia about its centre of mass.
struct LinkParams {
  double mass;                    // [kg]
  double length;                  // [m]
  std::array<double, 3> inertia;  // Ixx, Iyy, Izz about the centre of mass [kg m^2]
};

// The seven-link body, Table I, and the geometry the paper does not give.
struct BodyParams {
  LinkParams trunk{1.000, 0.120, {0.500, 0.050, 0.500}};    // Table I
  LinkParams thigh{0.400, 0.080, {0.005, 0.005, 0.0001}};   // Table I
  LinkParams shank{0.400, 0.080, {0.005, 0.005, 0.0001}};   // Table I
  LinkParams foot{0.100, 0.075, {0.001, 0.001, 0.000075}};  // Table I
  double hip_width = 0.06;     // lateral distance between the hip joints [m], chosen
  double foot_width = 0.04;    // sole width [m], chosen (< hip_width: feet do not overlap)
  double heel_length = 0.035;  // sole length behind the ankle axis [m], chosen
  double ankle_height = 0.01;  // ankle axis above the sole [m], chosen
};

// total mass of the robot: trunk and two legs [kg] (2.8 with Table I)
inline double calcTotalMass(const BodyParams& b) {
  return b.trunk.mass + 2 * (b.thigh.mass + b.shank.mass + b.foot.mass);
}

// how the ground resists tangential motion of a contact point (A12)
enum class FrictionModel {
  kRegularised,  // f_t = -mu f_n v_t / max(|v_t|, v_slip): every loaded point creeps
  kSpring,       // a tangential spring-damper to the touchdown point, sliding at mu f_n
};

// Spring-damper ground of Sec. IV and its friction (chosen: the paper gives none).
struct GroundParams {
  double stiffness = 40000.0;   // normal spring [N/m], Sec. IV
  double damping = 100.0;       // normal damper [N s/m], Sec. IV
  double mu = 1.0;              // friction coefficient [-], chosen
  double slip_velocity = 0.01;  // velocity at which friction saturates [m/s], chosen
  FrictionModel friction = FrictionModel::kSpring;  // A12, chosen
  double tangential_stiffness = 40000.0;  // spring to the touchdown point [N/m], A12
  double tangential_damping = 100.0;      // its damper [N s/m], A12
};

// how the robot's equations of motion are integrated between samples
enum class Integrator {
  kSymplecticEuler,  // semi-implicit Euler, fixed step ts/substeps (fast default)
  kRk4,              // classical Runge-Kutta, fixed step ts/substeps
  kRkMerson,         // Simbody's error-controlled Runge-Kutta-Merson at `accuracy`
};

// The sample-update-apply loop of Sec. IV.
struct SimParams {
  double ts = 0.0005;      // controller sample time Ts [s], Sec. IV
  double cpg_dt = 0.0005;  // CPG integration step inside a sample [s], chosen (= Ts)
  Integrator integrator = Integrator::kSymplecticEuler;  // chosen
  int substeps = 1;          // fixed integrator steps per sample [-], chosen
  double accuracy = 1e-4;    // accuracy of the rkmerson integrator [-], chosen
  double duration = 60.0;    // default walk length [s], chosen
  double gravity = 9.81;     // [m/s^2], chosen: standard gravity (the paper gives none)
  double fall_height = 0.6;  // fall: trunk centre below this fraction of its start height [-]
  double fall_tilt = 60.0 * 3.14159265358979323846 / 180.0;  // fall: |trunk pitch or roll| [rad]
  double max_rate = 1000.0;  // diverged: a generalized speed beyond this [rad/s or m/s], chosen
};

// Initial standing posture (theta_h0, theta_k0 of eqs. 4-5).
struct InitParams {
  double hip_pitch = 0.0;    // [rad], chosen: upright (Sec. IV, "upright posture")
  double knee = 0.0;         // [rad], chosen
  double ankle_pitch = 0.0;  // [rad], chosen
};

// Gait measures (gait/gait.hpp): what counts as a step, when a gait is entrained.
struct AnalysisParams {
  double contact_force = 1.0;      // a foot is loaded above this normal force [N], chosen
  double max_gap = 0.010;          // longer airborne gaps inside a stance are hops [s], issue 8
  double min_swing = 0.08;         // shorter lifts of a foot are bounces, not swings [s], chosen
  double min_stance = 0.05;        // shorter contacts are scuffs, not steps [s], chosen
  double stride_tolerance = 0.02;  // entrained: stride periods within this fraction [-]
};

struct Params {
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

  // throws ParamError naming the first bad field, its value and what is allowed
  void validate() const;
};

// One-line description of bad input; what() is ready to print.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One key of the parameter file, bound to one field of a Params.
struct ParamSpec {
  enum class Kind { kReal, kInteger, kBoolean, kChoice };
  std::string key;  // "section.name"
  Kind kind = Kind::kReal;
  double* real = nullptr;               // kReal: the field (in SI units)
  double scale = 1.0;                   // file value * scale = field value (e.g. deg -> rad)
  int* integer = nullptr;               // kInteger
  bool* boolean = nullptr;              // kBoolean
  std::function<int()> get_choice;      // kChoice: index into choices
  std::function<void(int)> set_choice;  // kChoice
  std::vector<std::string> choices;
  double lo = 0.0, hi = 0.0;  // allowed range in file units
  bool lo_open = false;       // range excludes lo
  std::string unit;           // in file units
  std::string note;           // source: "Table II", "eq. 6", "chosen: ..."
};

// the table of every key, bound to the fields of p (p must outlive the result)
std::vector<ParamSpec> describeParams(Params& p);

// load a parameter file on top of the defaults; throws ParamError
Params loadParams(const std::string& path);

// apply `section.key=value` overrides in order; throws ParamError naming the override
void applyOverrides(Params& p, const std::vector<std::string>& overrides);

// the resolved parameters as a TOML document with units and sources as comments
std::string formatParams(const Params& p, const std::string& header);

}  // namespace cpgwalk
