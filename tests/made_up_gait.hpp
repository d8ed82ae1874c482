#pragma once
// A made-up gait summary that walks with planted feet by the default criteria (and as the paper
// says it); tests break one thing at a time.
#include "gait/gait.hpp"

namespace cpgwalk {

inline GaitSummary makePlantedGait() {
  GaitSummary g;
  g.speed_mps = 0.2;
  g.half_distance_m = 2.0;
  g.half_drift_m = 0.05;
  g.flight_fraction = 0.0;
  g.max_abs_roll_rad = 0.02;
  g.stride_period_s = 0.6;  // alternating touchdowns
  g.footfall.stances = 30;
  g.footfall.stride_length = 0.12;
  g.footfall.step_length = 0.06;  // half the stride: the feet alternate evenly
  g.footfall.slide_p90 = 0.002;
  g.footfall.clearance_p10 = 0.015;
  return g;
}

}  // namespace cpgwalk
