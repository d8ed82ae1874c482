#pragma once
// What a walk records at every 0.5 ms sample for its gait measures (gait/gait.hpp): the trunk,
// the feet's loads, slips and heights, the joints' power. The Walker fills one per sample; the
// analysis layer measures the gait on them.

#include <array>

namespace cpgwalk {

struct GaitSample {
  double t = 0.0;                            // [s]
  double x = 0.0, y = 0.0, z = 0.0;          // trunk centre [m]
  double pitch = 0.0, roll = 0.0;            // trunk [rad]
  std::array<double, 2> fn{};                // normal force under left, right foot [N]
  double power = 0.0;                        // sum over joints of |tau * qdot| [W]
  std::array<double, 2> slip{};              // force-weighted slip speed under each foot [m/s]
  std::array<double, 2> sole_z{};            // height of each foot's lowest sole corner [m]
  std::array<double, 2> foot_x{}, foot_y{};  // each ankle's position [m]
  std::array<double, 2> slide{};  // integral of slip since t = 0: the loaded sole's travel [m]
};

}  // namespace cpgwalk
