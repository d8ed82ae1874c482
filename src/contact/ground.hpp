#pragma once
// The ground of Sec. IV: a linear spring-damper under each contact point, with one of two
// friction laws (the paper gives none: chosen, paper/ambiguities.md A6 and A12): the default
// `ground.friction = spring`, a tangential spring to the touchdown point, or a regularised
// Coulomb friction.
//
// For a point at height z with velocity v (ground frame, the ground plane is z = 0):
//   penetration d = -z;  normal force  f_n = max(0, k d - c v_z)  when d > 0, else 0
//   tangential, ground.friction = regularised:
//                f_t = -mu f_n v_t / max(|v_t|, v_slip)
//     so friction grows linearly with slip speed up to v_slip and is mu f_n beyond (a loaded
//     point always creeps);
//   tangential, ground.friction = spring (A12):
//                f_t = -k_t (p - a)_t - c_t v_t,  |f_t| <= mu f_n
//     with a the point's anchor: where it touched down, dragged along while it slides
//     (calcAnchorUpdate), so a loaded point that is not pushed beyond mu f_n stays put.
// Each contact point carries the full k and c (as ground contact points do in Yobotics, the
// paper's simulator); four points per sole share the load.
//
// Slope (ground.slope_deg, an analysis knob; 0 is the paper's level ground): the ground frame
// stays along the ground (z normal to it, x up the slope) and gravity is tilted about the
// lateral axis, g = g (-sin a, 0, -cos a). A rigid inclined plane with the robot started
// standing on it is the same mechanics, so this is a change of frame, not a reading.

#include <SimTKcommon.h>

#include "params/params.hpp"

namespace cpgwalk {

struct PointContact {
  SimTK::Vec3 force{0.0};    // on the point, ground frame [N]
  double penetration = 0.0;  // [m], > 0 when below the ground
};

// the contact force at a point; `anchor` is used by the spring friction only (nullptr: the
// point touches down now, its anchor is where it is)
PointContact calcGroundContact(const GroundParams& g, const SimTK::Vec3& position,
                               const SimTK::Vec3& velocity, const SimTK::Vec3* anchor = nullptr);

// the spring friction's anchor after a sample: unchanged while the spring's pull stays within
// mu f_n (the point sticks), else moved towards the point until it equals mu f_n (it slides).
// Limits: the test is on the spring alone, while the force cap applies to spring plus damper
// (a damper-driven excess is capped without dragging the anchor); anchors are updated once per
// sample, so with substeps or rkmerson a point touching down inside a sample has no spring
// until the next sample.
SimTK::Vec3 calcAnchorUpdate(const GroundParams& g, const SimTK::Vec3& position,
                             const SimTK::Vec3& anchor, double normal_force);

// gravity's acceleration in the ground frame on a slope g.slope (> 0 uphill) [m/s^2]
SimTK::Vec3 calcGravityVector(const GroundParams& g, double gravity);

}  // namespace cpgwalk
