#pragma once
// A space-filling sample of the unit box [0, 1]^n and how well a set of points covers the box.
//
// calcLatinHypercube(count, n, seed): `count` points, each axis cut into `count` equal strata and
// every stratum of every axis holding exactly one point (McKay, Beckman, Conover 1979): axis j's
// strata are a seeded random permutation, the point placed uniformly inside its stratum. Draws
// come from std::mt19937_64 (a sequence the standard fixes) through this file's own uniform and
// index draws, so the sample is the same on every standard library.
//
// calcBoxCoverage(points, probes, seed): the largest empty ball, in the max-norm (a cube): the
// largest distance from a probe point (`probes` seeded uniform points and the box's centre) to
// its nearest point of the set, a lower bound of the true largest empty cube's half-width (0 for
// a set that holds every probe; 1 for an empty set); and the 2-D cell coverage: over every pair
// of axes, the fraction of the 10 x 10 cells of that face holding a point, the smallest pair's
// and the mean. A 1-D set reports its 10 cells' fraction as both.

#include <cstdint>
#include <vector>

namespace cpgwalk {

using BoxPoint = std::vector<double>;  // coordinates in [0, 1]

std::vector<BoxPoint> calcLatinHypercube(int count, int n, uint64_t seed);

struct BoxCoverage {
  int points = 0;             // in the set
  int probes = 0;             // probe points used for the empty ball
  double empty_radius = 1.0;  // [-] largest empty max-norm ball found, box units
  double cells_min = 0.0;     // [-] smallest 2-D face's fraction of its 10 x 10 cells hit
  double cells_mean = 0.0;    // [-] mean of that fraction over the faces
};

BoxCoverage calcBoxCoverage(const std::vector<BoxPoint>& points, int n, int probes, uint64_t seed);

}  // namespace cpgwalk
