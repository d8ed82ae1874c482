#pragma once
// Unit conversions, each spelled once. The code works in SI units and radians; degrees appear
// only in files (paper.toml's *_deg keys), messages and figures.

namespace cpgwalk {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;  // [deg/rad]: angle_deg = angle_rad * kDegPerRad
constexpr double kRadPerDeg = kPi / 180.0;  // [rad/deg]: angle_rad = angle_deg * kRadPerDeg
// the same conversions of one angle, rounded as rad * 180 / pi and deg * pi / 180 are (the
// outputs' digits were written so)
constexpr double toDeg(double rad) {
  return rad * 180.0 / kPi;
}  // [rad] -> [deg]
constexpr double toRad(double deg) {
  return deg * kPi / 180.0;
}  // [deg] -> [rad]

}  // namespace cpgwalk
