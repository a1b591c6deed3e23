#include "terrain/terrain2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/random.hpp"

namespace walklab::terrain {

Terrain2D::Terrain2D(double start_x, double spacing, std::vector<double> heights)
    : start_x_(start_x), spacing_(spacing), inverse_spacing_(1.0 / spacing), heights_(std::move(heights)) {
  if (!(spacing > 0.0)) throw std::invalid_argument("terrain spacing must be positive");
  if (heights_.size() < 2) throw std::invalid_argument("terrain needs at least two points");
}

Terrain2D Terrain2D::flat(double start_x, double end_x, double spacing) {
  const auto n = static_cast<std::size_t>(std::ceil((end_x - start_x) / spacing)) + 1;
  return Terrain2D(start_x, spacing, std::vector<double>(n, 0.0));
}

double Terrain2D::slope(double x) const {
  const double s = (x - start_x_) * inverse_spacing_;
  if (s <= 0.0) return 0.0;
  const auto i = static_cast<std::size_t>(s);
  if (i + 1 >= heights_.size()) return 0.0;
  return (heights_[i + 1] - heights_[i]) * inverse_spacing_;
}

Terrain2D make_rough_terrain(std::uint64_t seed, const RoughTerrainSpec& spec) {
  if (!(spec.spacing > 0.0) || spec.end_x <= spec.start_x || spec.smoothing_window < 1)
    throw std::invalid_argument("invalid rough terrain specification");
  const auto n = static_cast<std::size_t>(std::ceil((spec.end_x - spec.start_x) / spec.spacing)) + 1;
  const int half = spec.smoothing_window / 2;

  // The raw walk stays at 0 until `half` points past the flat part, so that the smoothed
  // profile is exactly flat up to `flat_until`.
  const double step = spec.step_height * spec.roughness;
  const auto flat_points = static_cast<std::size_t>(
      std::max(0.0, std::floor((spec.flat_until - spec.start_x) / spec.spacing)) + 1 + half);
  Rng rng(seed);
  std::vector<double> raw(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const double delta = rng.next_u64() >> 63 ? step : -step;
    raw[i] = i < flat_points ? 0.0 : raw[i - 1] + delta;
  }

  // Moving average over the window; past the ends the end points repeat, which keeps every
  // smoothed slope within one raw step per spacing.
  std::vector<double> heights(n, 0.0);
  const auto last = static_cast<std::ptrdiff_t>(n) - 1;
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int k = -half; k <= half; ++k) {
      const auto j = std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(i) + k, 0, last);
      sum += raw[static_cast<std::size_t>(j)];
    }
    heights[i] = sum / (2 * half + 1);
  }
  return Terrain2D(spec.start_x, spec.spacing, std::move(heights));
}

}  // namespace walklab::terrain
