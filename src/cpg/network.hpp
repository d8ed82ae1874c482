#pragma once
// The four-compartment CPG: left/right hip and knee oscillators (paper Fig. 4, Table II).
//
// Each oscillator is the Matsuoka pair of oscillator.hpp. Eq. 1's sum  sum_j w_ij y_{e,f}j
// couples neurons of the same kind: the extensor of oscillator i is inhibited by the extensors
// of the oscillators j it is connected to, the flexor by their flexors. Weights (W(i, j): into
// i from j):
//   W(lh, lk) = W(rh, rk) = w_hk,  W(lk, lh) = W(rk, rh) = w_kh   (hip <-> knee, same leg)
//   W(lh, rh) = w_lr,              W(rh, lh) = w_rl               (left hip <-> right hip)
// and zero elsewhere (knees are coupled only to their own hip).
// The stretch-reflex feedback of eqs. 4-5 is an input (Feed), held constant over a step.
//
// Model (CpgNetwork: constants) and data (CpgNetwork::State: 16 numbers, oscillator i's
// variables at 4*i + NeuronVar) are kept apart. Integration uses Boost.Odeint; the loop of the
// robot (Controller::update) calls step() sim.ts / sim.cpg_dt times per sample (once with the
// parameter file's equal steps), with the feedback of that sample held.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "cpg/analysis.hpp"
#include "cpg/oscillator.hpp"
#include "params/params.hpp"

namespace cpgwalk {

// sensory feedback into each neuron (eq. 1's feed), per oscillator lh lk rh rk [-]
struct Feed {
  std::array<double, 4> e{};
  std::array<double, 4> f{};
};

// Eqs. 4-5: feed_e = +k (theta - theta0), feed_f = -k (theta - theta0), with k = k_h for the
// hips and k_k for the knees. theta, theta0: joint pitch angles lh lk rh rk [rad].
Feed calcStretchReflex(const FeedbackParams& p, const std::array<double, 4>& theta,
                       const std::array<double, 4>& theta0);

enum class Stepper { kRk4, kDopri5 };

class CpgNetwork {
 public:
  using State = std::array<double, 4 * kVarsPerOsc>;

  explicit CpgNetwork(const CpgParams& p);

  const CpgParams& params() const { return p_; }
  // W(i, j): inhibition weight into oscillator i from oscillator j [-]
  const Eigen::Matrix4d& weights() const { return w_; }

  // the initial state of the parameters (init_ue, init_uf; v = 0)
  State initialState() const;

  // eqs. 1-3 for all four oscillators
  void calcDerivative(const State& x, const Feed& feed, State& dxdt) const;

  // advance x by dt with one classical Runge-Kutta step, feed held constant
  void step(State& x, const Feed& feed, double dt) const;

  // eqs. 8-9: theta_hat_i = y_e,i - y_f,i, per oscillator [-]
  static std::array<double, 4> calcThetaHat(const State& x);
  // the name of state variable i ("cpg_lh_ue": oscillator, then u_e, u_f, v_e or v_f)
  static std::string getStateName(int i);

 private:
  CpgParams p_;
  Eigen::Matrix4d w_;
};

// A CPG's step in place of CpgNetwork::step: advances the network's state x (CpgNetwork::State's
// layout) by dt with the feed held. The walk calls it sim.ts / sim.cpg_dt times per sample; the
// Python layer's CPG written by a student is one. Throws CpgStepError when it cannot step: the
// walk then ends as a result (Outcome::kDiverged, the reason its message).
using CpgStep = std::function<void(CpgNetwork::State& x, const Feed& feed, double dt)>;
class CpgStepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Weight matrix of Table II as described above.
Eigen::Matrix4d calcWeightMatrix(const CpgParams& p);

// A run of the network alone (zero feedback): samples every `sample_every` seconds.
struct CpgTrace {
  std::vector<double> t;                        // [s]
  std::vector<CpgNetwork::State> x;             // state at t (every value finite)
  std::vector<double> thetaHat(int osc) const;  // y_e - y_f of one oscillator over time
  // the first sample time at which the state was no longer finite (the trace ends before it);
  // NaN when the run stayed finite to its end
  double diverged_at = std::numeric_limits<double>::quiet_NaN();
  bool diverged() const { return diverged_at == diverged_at; }
};

// Integrates the network with zero feedback from its initial state for `duration` s.
// kRk4: fixed step dt. kDopri5: Dormand-Prince 5(4) with dense output, abs/rel tolerance
// `tol`, first step dt. Samples are taken every `sample_every` s (a multiple of dt for kRk4).
// A state that leaves the finite range (e.g. an RK4 step dt far above the time constants)
// ends the trace there: diverged_at says when.
CpgTrace simulateCpg(const CpgParams& p, double duration, double dt, double sample_every,
                     Stepper stepper = Stepper::kRk4, double tol = 1e-10);

// The parameters with every cross-oscillator weight set to zero: four isolated oscillators.
CpgParams isolateOscillators(const CpgParams& p);

// Simulates the network (zero feedback) with RK4 step dt for `duration` s and measures the
// theta_hat of oscillator `osc` over t >= t_from (samples every dt).
OscillationStats measureOscillation(const CpgParams& p, int osc, double duration, double t_from,
                                    double dt);

}  // namespace cpgwalk
