#pragma once
// A 2D terrain profile: heights on a regular grid, linearly interpolated (paper §2.2, §2.3).
#include <cstdint>
#include <vector>

namespace walklab::terrain {

class Terrain2D {
 public:
  /// A profile whose first point is at x = `start_x` [m], then one point every `spacing` [m].
  /// Beyond either end the height stays at the end point's height.
  Terrain2D(double start_x, double spacing, std::vector<double> heights);

  /// A flat profile at height 0 from `start_x` to `end_x`.
  static Terrain2D flat(double start_x = -5.0, double end_x = 300.0, double spacing = 0.1);

  /// Height [m] at x, linear interpolation between grid points. Hot path: no allocation.
  double height(double x) const {
    const double s = (x - start_x_) * inverse_spacing_;
    if (s <= 0.0) return heights_.front();
    const auto i = static_cast<std::size_t>(s);
    if (i + 1 >= heights_.size()) return heights_.back();
    const double fraction = s - static_cast<double>(i);
    return heights_[i] + fraction * (heights_[i + 1] - heights_[i]);
  }

  /// Slope dy/dx of the segment under x.
  double slope(double x) const;

  double start_x() const { return start_x_; }
  double end_x() const { return start_x_ + spacing_ * static_cast<double>(heights_.size() - 1); }
  double spacing() const { return spacing_; }
  const std::vector<double>& heights() const { return heights_; }

 private:
  double start_x_;
  double spacing_;
  double inverse_spacing_;
  std::vector<double> heights_;
};

/// Parameters of the paper's 2D rough terrain (§2.2). Defaults are the paper's.
struct RoughTerrainSpec {
  double spacing = 0.1;        ///< [m] between profile points (paper §2.2).
  double step_height = 0.0176; ///< [m] of one random-walk step; bounds slopes to ±10° (paper §2.2).
  int smoothing_window = 5;    ///< points in the moving average (paper §2.2).
  double roughness = 1.0;      ///< scales the step: 1 = the paper's terrain, 0 = flat [A].
  double flat_until = 0.2;     ///< [m] flat up to here: the toes of the starting stance [A].
  double start_x = -5.0;       ///< [m] first point, behind the walker [A].
  double end_x = 300.0;        ///< [m] last point; 120 s at 2 m/s stays on it [A].
};

/// The paper's generator (§2.2): a random walk of equiprobable ±step_height steps, smoothed by a
/// moving average, scaled by the roughness. The same seed gives the same terrain.
Terrain2D make_rough_terrain(std::uint64_t seed, const RoughTerrainSpec& spec = {});

}  // namespace walklab::terrain
