#pragma once
// Unit conversions, each spelled once. The code works in SI units and radians; degrees appear
// only in files (paper.toml's *_deg keys), messages and figures.

namespace cpgwalk {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;  // [deg/rad]: angle_deg = angle_rad * kDegPerRad
constexpr double kRadPerDeg = kPi / 180.0;  // [rad/deg]: angle_rad = angle_deg * kRadPerDeg

}  // namespace cpgwalk
