#pragma once
// A 3D terrain: heights on a regular x-y grid (paper Appendix A, SPEC §2.2). World frame x forward,
// y left, z up. The same node heights feed the ODE heightfield the walker stands on, the fall
// checks and the renderer.
#include <cstdint>
#include <vector>

namespace walklab::terrain {

class Terrain3D {
 public:
  /// A grid whose node (ix, iy) sits at (start_x + ix·spacing, start_y + iy·spacing) with height
  /// heights[iy·nx + ix] [m] (x varies fastest). Throws std::invalid_argument on a grid smaller
  /// than 2×2, a non-positive spacing, or a size mismatch.
  Terrain3D(double start_x, double start_y, double spacing, int nx, int ny,
            std::vector<double> heights);

  /// A flat grid at height 0 covering [start_x, end_x] × [-half_width, half_width].
  static Terrain3D flat(double start_x = -2.0, double end_x = 150.0, double half_width = 4.0,
                        double spacing = 0.1);

  /// Height [m] at (x, y): bilinear interpolation of the four surrounding nodes; beyond the grid
  /// the nearest edge value. ODE's heightfield splits each cell into two triangles instead, which
  /// differs from this by at most |h00 + h11 - h01 - h10| / 4 inside a cell (measured: up to
  /// 0.9 mm on the paper's roughest terrain, r = 0.02). Hot path: no allocation.
  double height(double x, double y) const {
    double sx = (x - start_x_) * inverse_spacing_;
    double sy = (y - start_y_) * inverse_spacing_;
    const double max_x = nx_ - 1, max_y = ny_ - 1;
    sx = sx < 0.0 ? 0.0 : (sx > max_x ? max_x : sx);
    sy = sy < 0.0 ? 0.0 : (sy > max_y ? max_y : sy);
    int ix = static_cast<int>(sx), iy = static_cast<int>(sy);
    if (ix > nx_ - 2) ix = nx_ - 2;
    if (iy > ny_ - 2) iy = ny_ - 2;
    const double fx = sx - ix, fy = sy - iy;
    const double* row = heights_.data() + static_cast<std::size_t>(iy) * nx_ + ix;
    const double h00 = row[0], h10 = row[1], h01 = row[nx_], h11 = row[nx_ + 1];
    return (1.0 - fy) * ((1.0 - fx) * h00 + fx * h10) + fy * ((1.0 - fx) * h01 + fx * h11);
  }

  /// Height of node (ix, iy).
  double node(int ix, int iy) const { return heights_[static_cast<std::size_t>(iy) * nx_ + ix]; }
  /// Whether (x, y) lies on the grid (the ODE heightfield has no ground beyond it).
  bool contains(double x, double y) const {
    return x >= start_x_ && x <= end_x() && y >= start_y_ && y <= end_y();
  }

  double start_x() const { return start_x_; }
  double start_y() const { return start_y_; }
  double end_x() const { return start_x_ + spacing_ * (nx_ - 1); }
  double end_y() const { return start_y_ + spacing_ * (ny_ - 1); }
  double spacing() const { return spacing_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double min_height() const { return min_height_; }
  double max_height() const { return max_height_; }
  /// Node heights, x fastest: heights()[iy·nx + ix].
  const std::vector<double>& heights() const { return heights_; }

 private:
  double start_x_, start_y_, spacing_, inverse_spacing_;
  int nx_, ny_;
  double min_height_ = 0.0, max_height_ = 0.0;
  std::vector<double> heights_;
};

/// Parameters of the paper's 3D terrain (Appendix A). Defaults: the paper's method with the
/// "slightly rough" scale.
struct RoughTerrain3DSpec {
  double scale = 0.002;      ///< r [m per unit step]: 0.002 slightly rough, 0.01 tournament,
                             ///< 0.02 roughest (Appendix A); 0 = flat
  double spacing = 0.1;      ///< [m] node spacing (Appendix A: as the 2D terrain)
  int smoothing_window = 5;  ///< f: side of the square moving-average window (Appendix A)
  double flat_until = 2.0;   ///< [m] flat for x up to here (Appendix A: the first 2 m)
  /// [m] past the flat part the rough surface is blended in over this length [A]: the flat
  /// boundary line's own heights are subtracted with a weight falling linearly from 1 to 0, so
  /// the surface is continuous and beyond the blend exactly the generator's.
  double blend_length = 1.0;
  double start_x = -2.0;    ///< [m] first node behind the start [A]
  double end_x = 150.0;     ///< [m] last node; 120 s at 1.25 m/s stays on it [A]
  double half_width = 4.0;  ///< [m] the grid spans y in [-half_width, half_width] [A]
};

/// The paper's generator (Appendix A): an m×n matrix from a constrained 2D random walk with unit
/// steps, rows walked in alternating directions (a node steps ±1 from its row neighbour; when
/// that neighbour equals the node above, the step is random; when they differ by 2 or more the
/// node takes the value towards the node above, so columns cannot diverge), plus a second n×m
/// layer made the same way and transposed, the sum halved, smoothed with an f×f window
/// (edges clamped), multiplied by r. The same seed gives the same terrain.
Terrain3D make_rough_terrain_3d(std::uint64_t seed, const RoughTerrain3DSpec& spec = {});

/// The standard deviation [m] of the height difference between points `distance` apart along x
/// (the paper's "step-to-step" roughness, SPEC §2.1), over the rough part of the grid within
/// |y| <= `half_width`.
double step_to_step_sd(const Terrain3D& terrain, double distance, double from_x,
                       double half_width = 1.0);

}  // namespace walklab::terrain
