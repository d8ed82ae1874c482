#pragma once
// The package's random draws: a std::mt19937_64 per search, start or student set (the C++
// standard fixes its sequence, so every platform draws the same numbers) and these transforms
// of it, written out because the standard leaves its distributions' algorithms to the library.

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

namespace cpgwalk {

using RandomEngine = std::mt19937_64;

// uniform in [0, 1), from the top 53 bits of one draw
inline double drawUniform(RandomEngine& g) {
  return double(g() >> 11) * 0x1.0p-53;
}

// uniform in [0, n) without modulo bias (rejection)
inline uint64_t drawIndex(RandomEngine& g, uint64_t n) {
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do x = g();
  while (x >= limit);
  return x % n;
}

// two independent standard normals (Box-Muller: r cos a, r sin a) from two uniforms
inline std::pair<double, double> drawNormalPair(RandomEngine& g) {
  const double u1 = 1.0 - drawUniform(g);  // in (0, 1]: log finite
  const double u2 = drawUniform(g);
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 6.283185307179586 * u2;  // 2 pi
  return {r * std::cos(a), r * std::sin(a)};
}

}  // namespace cpgwalk
