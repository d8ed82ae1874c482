#pragma once
// The single joint of Fig. 2 under the 0.5 ms sample-and-hold loop of Sec. IV: a link of
// inertia I about its joint, driven by the PD torque generator of eq. 6,
//   tau_k = kp (theta_ref,k - theta_k) - kd omega_k,
// sampled every Ts and held constant until the next sample (gravity and the rest of the robot
// left out). Between samples I theta'' = tau_k exactly, so one sample period maps
// (theta, omega) linearly; the loop is stable while the map's spectral radius is below 1.
// For kp Ts^2 << I the bound is kd Ts / I < 2 (the derivative term overshoots in one step).

namespace cpgwalk {

struct BodyParams;

// the thigh about the hip: Iyy + m (l/2)^2 (Table I) [kg m^2]
double calcThighInertia(const BodyParams& b);

// spectral radius of the sample-and-hold map [-]
double calcSampleHoldRadius(double inertia, double kp, double kd, double ts);

// the largest sample time with a stable loop [s] (bisection)
double calcMaxStableTs(double inertia, double kp, double kd);

// the largest kd with a stable loop at sample time ts [N m s/rad] (bisection)
double calcMaxStableKd(double inertia, double kp, double ts);

// Tracking of theta_ref = sin(2 pi t / period) in the steady state: amplitude ratio [-] and
// lag of the joint behind the reference [s] (zero crossings), simulated over 20 periods.
struct Tracking {
  double amplitude_ratio = 0.0;
  double lag_s = 0.0;
};
Tracking calcSineTracking(double inertia, double kp, double kd, double ts, double period);

}  // namespace cpgwalk
