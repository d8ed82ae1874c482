#include "sim/integrator.hpp"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

#include "robot/forces.hpp"

namespace cpgwalk {

using SimTK::Stage;

RobotIntegrator::RobotIntegrator(const RobotModel& model, const SimParams& sim)
    : model_(model), sim_(sim) {}

RobotIntegrator::~RobotIntegrator() = default;

void RobotIntegrator::initialize(const SimTK::State& s) {
  // symplectic Euler's qdot (RobotModel::calcQDot) is for the trunk's Euler angles
  if (!model_.matter().getUseEulerAngles(s))
    throw std::logic_error("RobotIntegrator: the State must use Euler angles (makeInitialState)");
  if (sim_.integrator != Integrator::kRkMerson) return;
  merson_ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(model_.system());
  merson_->setAccuracy(sim_.accuracy);
  merson_->setAllowInterpolation(false);
  merson_->setInternalStepLimit(kMaxInternalSteps);
  merson_->initialize(s);
}

void RobotIntegrator::advance(SimTK::State& s, double t_next) {
  const auto& sys = model_.system();
  if (sim_.integrator == Integrator::kRkMerson) {
    // the held torques and anchors set in s: into the integrator's own State
    model_.forces().copyRunState(s, merson_->updAdvancedState());
    merson_->reinitialize(Stage::Dynamics, false);
    while (merson_->getTime() < t_next - 1e-12)
      if (merson_->stepTo(t_next, t_next) == SimTK::Integrator::ReachedStepLimit)
        throw std::runtime_error(fmt::format(
            "rkmerson took {} steps within one sample at t = {:.4f} s without reaching its end: "
            "sim.accuracy = {} cannot be met (raise it)",
            kMaxInternalSteps, merson_->getTime(), sim_.accuracy));
    s = merson_->getState();
    sys.realize(s, Stage::Velocity);
    return;
  }
  // setting the held torques (a discrete variable) has invalidated Stage::Dynamics already
  const int n = sim_.substeps, nq = s.getNQ(), nu = s.getNU();
  const double t0 = s.getTime(), h = (t_next - t0) / n;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k * h;
    if (sim_.integrator == Integrator::kSymplecticEuler) {
      realize(s, Stage::Acceleration);
      // u_new = u + h udot, and qdot = N(q) u_new while the cache still holds q
      const double *u = getData(s.getU()), *udot = getData(s.getUDot());
      u_new_.resize(nu);
      double* u_new = u_new_.updContiguousScalarData();
      for (int i = 0; i < nu; ++i) u_new[i] = u[i] + h * udot[i];
      qdot_.resize(nq);
      model_.calcQDot(s, u_new, qdot_.updContiguousScalarData());
      // the step's end time, then one in-place update of y = (q, u); in this order the second
      // invalidation finds the stages below Stage::Time gone already and has nothing to undo
      s.updTime() = k + 1 < n ? t + h : t_next;
      double* y = s.updY().updContiguousScalarData();
      const double* qdot = getData(qdot_);
      for (int i = 0; i < nq; ++i) y[i] += h * qdot[i];
      for (int i = 0; i < nu; ++i) y[nq + i] = u_new[i];
    } else {  // rk4
      q0_ = s.getQ();
      u0_ = s.getU();
      dq_.resize(nq);
      du_.resize(nu);
      dq_ = 0;
      du_ = 0;
      static constexpr double kA[4] = {0.0, 0.5, 0.5, 1.0}, kB[4] = {1, 2, 2, 1};
      for (int stage = 0; stage < 4; ++stage) {
        if (stage > 0) {
          s.updTime() = t + kA[stage] * h;
          setY(s, kA[stage] * h, kq_, ku_);
        }
        realize(s, Stage::Acceleration);
        kq_ = s.getQDot();
        ku_ = s.getUDot();
        for (int i = 0; i < nq; ++i) dq_[i] += kB[stage] * kq_[i];
        for (int i = 0; i < nu; ++i) du_[i] += kB[stage] * ku_[i];
      }
      s.updTime() = k + 1 < n ? t + h : t_next;  // the last step ends exactly at t_next
      setY(s, h / 6, dq_, du_);
    }
  }
  realize(s, Stage::Velocity);
}

void RobotIntegrator::realize(SimTK::State& s, Stage stage) {
  const auto& sys = model_.system();
  if (!timing_) {
    sys.realize(s, stage);
    return;
  }
  using clock = std::chrono::steady_clock;
  for (auto [st, sum] : {std::pair{Stage::Position, &stage_s_.position},
                         std::pair{Stage::Velocity, &stage_s_.velocity},
                         std::pair{Stage::Dynamics, &stage_s_.dynamics},
                         std::pair{Stage::Acceleration, &stage_s_.acceleration}}) {
    if (st > stage) break;
    if (s.getSystemStage() >= st) continue;
    const auto t0 = clock::now();
    sys.realize(s, st);
    *sum += std::chrono::duration<double>(clock::now() - t0).count();
  }
}

void RobotIntegrator::setY(SimTK::State& s, double c, const SimTK::Vector& dq,
                           const SimTK::Vector& du) const {
  SimTK::Vector& y = s.updY();
  const int nq = q0_.size(), nu = u0_.size();
  for (int i = 0; i < nq; ++i) y[i] = q0_[i] + c * dq[i];
  for (int i = 0; i < nu; ++i) y[nq + i] = u0_[i] + c * du[i];
}

}  // namespace cpgwalk
