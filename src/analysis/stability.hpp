#pragma once
// The walk's limit cycle as a fixed point of a stride map, and its Floquet multipliers
// (beyond the paper, which shows the cycle in Fig. 13 but does not measure it).
//
// Poincare section: the downward zero crossing of the left hip NO output theta_hat_lh
// (eqs. 8-9; the left hip's reference turning from flexion to extension). It comes once per
// stride whatever the robot does and it is a function of the CPG state alone. Of the eight
// zero crossings of the four NO outputs it is the farthest from a change of the contact set
// (a sole corner touching down or lifting off): in the walk of the day it was chosen
// (an earlier parameter file) 20 ms against 3-18 ms for the other seven, by a one-off comparison
// no committed program repeats; getSectionClearance measures the chosen section's clearance for
// every walk analysed (data/analysis/stability.md: 24 ms for the present walk). The
// contact set and the friction anchors, which make the map non-smooth where they change, are
// therefore constant near the section.
//
// Sampling: the loop holds its torques over Ts, so the state exists at samples only. A stride
// starts from a state x at a sample (t = 0), runs the loop (sim/walk_run.hpp) until theta_hat
// changes sign from sample k to k + 1 (after half a stride at least), and returns the reduced
// state linearly interpolated at the crossing, alpha = g_k / (g_k - g_{k+1}). The result is
// continuous in x (when k jumps by one, alpha goes from 1 to 0 at the same point) and smooth
// between such jumps: the stride map P(x).
//
// Reduced state (the map without its symmetries): the trunk's forward and lateral position
// and its heading are removed by expressing everything in the heading frame at the trunk
// (trunk pitch, roll, height; angular and linear velocity in that frame), then the ten joint
// angles and rates, the 16 CPG neuron states (u_e, u_f, v_e, v_f per oscillator) and the
// friction anchors of the corners anchored at the fixed point (relative to the trunk, in the
// heading frame). The held torques are not in it: the sample at the section replaces them
// before they act. The anchored flags are held at the fixed point's (a stride whose section
// has another contact set is reported as a failure, not mapped). A stride always starts at
// x = y = 0 and heading 0: position is an exact symmetry of the numerical walk, heading only
// to the integrator's error (symplectic Euler on the trunk's Euler angles: a state turned by
// 0.6 rad is 3e-4 away 0.3 s later; rk4 with 4 substeps: below 1e-8; tests/test_stability).
//
// Jacobian: central differences, column i = (P(x + h_i e_i) - P(x - h_i e_i)) / (2 h_i), with
// h_i = eps * scale_i (scale_i: component i's range over the limit cycle's stride; 1 mm for
// anchors), computed in scaled coordinates x_i / scale_i so that the eigenvectors' components
// are comparable. Its eigenvalues (Eigen) are the Floquet multipliers; most are near 0 (fast
// contact and CPG modes, and the direction along the cycle, which the section projects out).

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "params/params.hpp"

namespace cpgwalk {

class RobotModel;

// ----- the linear algebra, independent of the walk -----

using VectorMap = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

// central-difference Jacobian of f at x with steps h (one per component); the 2n evaluations
// run on `threads` threads and the result does not depend on their number
Eigen::MatrixXd calcCentralJacobian(const VectorMap& f, const Eigen::VectorXd& x,
                                    const Eigen::VectorXd& h, int threads);

struct Multipliers {
  Eigen::VectorXcd values;   // sorted by |value|, largest first (ties: larger imaginary first)
  Eigen::MatrixXcd vectors;  // column i: the eigenvector of values[i], largest |component| = 1
};

// eigenvalues and eigenvectors of a square real matrix
Multipliers calcMultipliers(const Eigen::MatrixXd& j);

// ----- the walk's stride map -----

struct StrideOptions {
  int section_osc = kLeftHip;    // the section's oscillator (its theta_hat crosses zero)
  bool section_rising = false;   // upward crossing (false: downward, the default above)
  bool feedback = true;          // the stretch reflex of eqs. 4-5
  double max_stride_s = 3.0;     // no crossing within this: the stride failed [s]
  double min_stride_frac = 0.5;  // crossings before this fraction of the period are ignored
};

// one stride's outcome
struct StrideResult {
  bool ok = false;
  std::string reason;   // why not (fell, diverged, no crossing, other contact set)
  Eigen::VectorXd x;    // the reduced state at the next crossing
  double period = 0.0;  // time to it [s], interpolated
};

class StrideMap {
 public:
  StrideMap(const Params& p, const StrideOptions& o);
  ~StrideMap();

  // walks from standing for up to `duration` s and returns the reduced states at every
  // section crossing (the first defines the anchored corners); throws if there are none
  std::vector<Eigen::VectorXd> walkFromStanding(double duration, double* t_fell = nullptr);
  // after walkFromStanding: the shortest time from a section crossing to a change of the contact
  // set (a sole corner touching down or lifting off) over the walk's second half [s]
  double getSectionClearance() const;
  // one stride from reduced state x (placed at sample 0)
  StrideResult calcStride(const Eigen::VectorXd& x) const;

  // the reduced state of a run state (sim/walk_run.hpp's vector), and the run state of a
  // reduced state (trunk at x = y = 0, heading 0; held torques and flags of the fixed point's)
  Eigen::VectorXd calcReduced(const std::vector<double>& full) const;
  std::vector<double> calcRunState(const Eigen::VectorXd& x) const;

  // the reduced state's component names and scales
  const std::vector<std::string>& names() const;
  Eigen::VectorXd calcScales(const std::vector<Eigen::VectorXd>& stride_samples) const;
  // the reduced states of every sample of one stride from x (for the scales)
  std::vector<Eigen::VectorXd> calcStrideSamples(const Eigen::VectorXd& x) const;
  // a copy for another thread (its own model)
  std::unique_ptr<StrideMap> clone() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// the stability analysis of one parameter set
struct StabilityResult {
  bool walks = false;           // a limit cycle was found
  std::string reason;           // why not
  double t_fell = -1.0;         // when the walk from standing fell or diverged (-1: it did not) [s]
  Eigen::VectorXd fixed_point;  // reduced state
  double residual = 0.0;        // |P(x*) - x*| in scaled units (max norm)
  double period = 0.0;          // stride period at the fixed point [s]
  double section_clearance = 0.0;  // StrideMap::getSectionClearance [s]
  std::vector<std::string> names;
  Eigen::VectorXd scales;
  std::vector<double> eps;               // relative perturbation sizes
  std::vector<Multipliers> multipliers;  // per eps
  // decay validation along the dominant eigenvector (the middle eps's Jacobian J): the
  // perturbation's component along it (its left eigenvector's projection) shrinks per stride
  // by `measured_ratio` in the simulation, |multiplier| = `predicted_ratio` in theory; the
  // perturbation's norm shrinks per stride by `norm_simulated`, J^n predicts `norm_linear`
  double predicted_ratio = 0.0, measured_ratio = 0.0;
  double norm_linear = 0.0, norm_simulated = 0.0;
  int decay_strides = 0;
};

struct StabilityOptions {
  std::vector<double> eps = {1e-4, 1e-5, 1e-6};
  double settle_s = 30.0;    // walk from standing this long for the first fixed-point guess
  int iterate = 100;         // then iterate the stride map this often (stops when converged)
  double tol = 1e-10;        // convergence: max scaled change per stride
  int decay_strides = 8;     // strides of the decay validation
  double decay_size = 1e-4;  // its perturbation (scaled units)
  int threads = 2;
};

StabilityResult calcStability(const Params& p, const StabilityOptions& o,
                              const std::function<void(const std::string&)>& say);

}  // namespace cpgwalk
