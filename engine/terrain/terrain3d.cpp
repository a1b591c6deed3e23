#include "terrain/terrain3d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/random.hpp"

namespace walklab::terrain {

Terrain3D::Terrain3D(double start_x, double start_y, double spacing, int nx, int ny,
                     std::vector<double> heights)
    : start_x_(start_x),
      start_y_(start_y),
      spacing_(spacing),
      inverse_spacing_(1.0 / spacing),
      nx_(nx),
      ny_(ny),
      heights_(std::move(heights)) {
  if (!(spacing > 0.0)) throw std::invalid_argument("terrain spacing must be positive");
  if (nx < 2 || ny < 2) throw std::invalid_argument("a 3D terrain needs at least 2×2 nodes");
  if (heights_.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny))
    throw std::invalid_argument("3D terrain heights do not match the grid size");
  const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
  min_height_ = *lo;
  max_height_ = *hi;
}

namespace {

int node_count(double from, double to, double spacing) {
  return static_cast<int>(std::ceil((to - from) / spacing - 1e-9)) + 1;
}

/// One layer of Appendix A's constrained random walk: `rows` × `cols` integer heights, row r
/// walked left to right when r is even and right to left when odd.
std::vector<int> constrained_walk(int rows, int cols, Rng& rng) {
  std::vector<int> h(static_cast<std::size_t>(rows) * cols);
  auto at = [&](int r, int c) -> int& { return h[static_cast<std::size_t>(r) * cols + c]; };
  auto random_step = [&rng] { return (rng.next_u64() >> 63) ? 1 : -1; };
  at(0, 0) = 0;
  for (int c = 1; c < cols; ++c) at(0, c) = at(0, c - 1) + random_step();
  for (int r = 1; r < rows; ++r) {
    const bool backwards = r % 2 == 1;
    const int first = backwards ? cols - 1 : 0;
    const int dir = backwards ? -1 : 1;
    at(r, first) = at(r - 1, first) + random_step();
    for (int c = first + dir; c >= 0 && c < cols; c += dir) {
      const int previous = at(r, c - dir);
      const int above = at(r - 1, c);
      const int gap = above - previous;
      // Differing by 2 (or more): step towards the node above, its midpoint with the neighbour.
      // Equal (or, never by parity, differing by 1): a free random step.
      at(r, c) = std::abs(gap) >= 2 ? previous + (gap > 0 ? 1 : -1) : previous + random_step();
    }
  }
  return h;
}

/// Square moving average of side `window` (odd), edges clamped, as two separable box passes.
std::vector<double> smooth(const std::vector<double>& in, int nx, int ny, int window) {
  const int half = window / 2;
  std::vector<double> pass(in.size()), out(in.size());
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      double sum = 0.0;
      for (int k = -half; k <= half; ++k)
        sum += in[static_cast<std::size_t>(iy) * nx + std::clamp(ix + k, 0, nx - 1)];
      pass[static_cast<std::size_t>(iy) * nx + ix] = sum;
    }
  const double norm = 1.0 / (static_cast<double>(2 * half + 1) * (2 * half + 1));
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      double sum = 0.0;
      for (int k = -half; k <= half; ++k)
        sum += pass[static_cast<std::size_t>(std::clamp(iy + k, 0, ny - 1)) * nx + ix];
      out[static_cast<std::size_t>(iy) * nx + ix] = sum * norm;
    }
  return out;
}

}  // namespace

Terrain3D Terrain3D::flat(double start_x, double end_x, double half_width, double spacing) {
  const int nx = node_count(start_x, end_x, spacing),
            ny = node_count(-half_width, half_width, spacing);
  return Terrain3D(start_x, -half_width, spacing, nx, ny,
                   std::vector<double>(static_cast<std::size_t>(nx) * ny, 0.0));
}

Terrain3D make_rough_terrain_3d(std::uint64_t seed, const RoughTerrain3DSpec& spec) {
  if (!(spec.spacing > 0.0) || spec.end_x <= spec.start_x || !(spec.half_width > 0.0) ||
      spec.smoothing_window < 1 || spec.blend_length < 0.0)
    throw std::invalid_argument("invalid 3D rough terrain specification");
  const int nx = node_count(spec.start_x, spec.end_x, spec.spacing);
  const int ny = node_count(-spec.half_width, spec.half_width, spec.spacing);
  const std::size_t n = static_cast<std::size_t>(nx) * ny;

  // Two layers: ny rows along x, and nx rows along y (transposed); their mean (Appendix A).
  Rng rng(seed);
  const std::vector<int> along_x = constrained_walk(ny, nx, rng);
  const std::vector<int> along_y = constrained_walk(nx, ny, rng);
  std::vector<double> surface(n);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      surface[static_cast<std::size_t>(iy) * nx + ix] =
          0.5 * (along_x[static_cast<std::size_t>(iy) * nx + ix] +
                 along_y[static_cast<std::size_t>(ix) * ny + iy]);
  surface = smooth(surface, nx, ny, spec.smoothing_window);

  // Flat up to flat_until; the boundary line's heights fade out over blend_length beyond it.
  const int last_flat = std::clamp(
      static_cast<int>(std::floor((spec.flat_until - spec.start_x) / spec.spacing + 1e-9)), -1,
      nx - 1);
  std::vector<double> heights(n, 0.0);
  for (int iy = 0; iy < ny; ++iy) {
    const double boundary =
        last_flat >= 0 ? surface[static_cast<std::size_t>(iy) * nx + last_flat] : 0.0;
    for (int ix = last_flat + 1; ix < nx; ++ix) {
      const double past = (ix - last_flat) * spec.spacing;
      const double fade =
          spec.blend_length > 0.0 ? std::max(0.0, 1.0 - past / spec.blend_length) : 0.0;
      heights[static_cast<std::size_t>(iy) * nx + ix] =
          spec.scale * (surface[static_cast<std::size_t>(iy) * nx + ix] -
                        (last_flat >= 0 ? fade * boundary : 0.0));
    }
  }
  return Terrain3D(spec.start_x, -spec.half_width, spec.spacing, nx, ny, std::move(heights));
}

double step_to_step_sd(const Terrain3D& terrain, double distance, double from_x,
                       double half_width) {
  double sum = 0.0, sum_sq = 0.0;
  long long count = 0;
  const double h = terrain.spacing();
  for (double y = -half_width; y <= half_width + 1e-9; y += h)
    for (double x = from_x; x + distance <= terrain.end_x(); x += h) {
      const double d = terrain.height(x + distance, y) - terrain.height(x, y);
      sum += d;
      sum_sq += d * d;
      ++count;
    }
  if (count < 2) return 0.0;
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, (sum_sq - count * mean * mean) / (count - 1)));
}

}  // namespace walklab::terrain
