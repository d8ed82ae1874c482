#include "ladder/space_filling.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "util/random.hpp"

namespace cpgwalk {

namespace {

constexpr int kCells = 10;  // per axis, for the 2-D cell coverage

}  // namespace

std::vector<BoxPoint> calcLatinHypercube(int count, int n, uint64_t seed) {
  if (count < 0 || n < 1) throw std::invalid_argument("calcLatinHypercube: count >= 0, n >= 1");
  RandomEngine rng(seed);
  std::vector<BoxPoint> pts(static_cast<size_t>(count), BoxPoint(static_cast<size_t>(n)));
  std::vector<int> perm(static_cast<size_t>(count));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < count; ++i) perm[size_t(i)] = i;
    for (int i = count - 1; i > 0; --i)  // Fisher-Yates
      std::swap(perm[size_t(i)], perm[drawIndex(rng, uint64_t(i) + 1)]);
    for (int i = 0; i < count; ++i)
      pts[size_t(i)][size_t(j)] = (perm[size_t(i)] + drawUniform(rng)) / count;
  }
  return pts;
}

BoxCoverage calcBoxCoverage(const std::vector<BoxPoint>& points, int n, int probes, uint64_t seed) {
  BoxCoverage c;
  c.points = int(points.size());
  c.probes = probes + 1;
  if (points.empty()) return c;
  RandomEngine rng(seed);
  BoxPoint probe(size_t(n), 0.5);  // the centre first
  double radius = 0.0;
  for (int k = 0; k <= probes; ++k) {
    if (k > 0)
      for (auto& x : probe) x = drawUniform(rng);
    double nearest = INFINITY;
    for (const auto& p : points) {
      double d = 0.0;
      for (int j = 0; j < n && d < nearest; ++j)
        d = std::max(d, std::fabs(p[size_t(j)] - probe[size_t(j)]));
      nearest = std::min(nearest, d);
    }
    radius = std::max(radius, nearest);
  }
  c.empty_radius = radius;
  const auto cell = [](double x) { return std::clamp(int(x * kCells), 0, kCells - 1); };
  std::vector<double> fractions;
  const auto face = [&](int a, int b) {
    std::vector<char> hit(kCells * kCells, 0);
    for (const auto& p : points)
      hit[size_t(cell(p[size_t(a)]) * kCells + (b < 0 ? 0 : cell(p[size_t(b)])))] = 1;
    const int cells = b < 0 ? kCells : kCells * kCells;
    fractions.push_back(double(std::count(hit.begin(), hit.end(), 1)) / cells);
  };
  if (n == 1) face(0, -1);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) face(a, b);
  c.cells_min = *std::min_element(fractions.begin(), fractions.end());
  double sum = 0.0;
  for (double f : fractions) sum += f;
  c.cells_mean = sum / double(fractions.size());
  return c;
}

}  // namespace cpgwalk
