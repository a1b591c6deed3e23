// The 3D terrain generator (paper Appendix A, SPEC §2.2).
#include "terrain/terrain3d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace walklab::terrain {
namespace {

RoughTerrain3DSpec short_spec(double scale) {
  RoughTerrain3DSpec spec;
  spec.scale = scale;
  spec.end_x = 40.0;
  spec.half_width = 2.0;
  return spec;
}

TEST(Terrain3D, SameSeedSameTerrainOtherSeedOther) {
  const Terrain3D a = make_rough_terrain_3d(7, short_spec(0.01));
  const Terrain3D b = make_rough_terrain_3d(7, short_spec(0.01));
  const Terrain3D c = make_rough_terrain_3d(8, short_spec(0.01));
  EXPECT_EQ(a.heights(), b.heights());
  EXPECT_NE(a.heights(), c.heights());
}

TEST(Terrain3D, FirstTwoMetresAreFlatAndTheRestIsContinuous) {
  const Terrain3D t = make_rough_terrain_3d(3, short_spec(0.02));
  for (double x = t.start_x(); x <= 2.0; x += 0.05)
    for (double y = -2.0; y <= 2.0; y += 0.13) ASSERT_EQ(t.height(x, y), 0.0) << x << ", " << y;
  // Past the flat part the surface starts from 0 with slopes of the same order as elsewhere.
  double max_step = 0.0;
  for (double y = -2.0; y <= 2.0; y += 0.1)
    for (double x = 2.0; x < 4.0; x += 0.01)
      max_step = std::max(max_step, std::abs(t.height(x + 0.01, y) - t.height(x, y)));
  EXPECT_LT(max_step / 0.01, 0.6);                   // well under a 30° slope
  EXPECT_GT(t.max_height() - t.min_height(), 0.05);  // and it is rough beyond
}

TEST(Terrain3D, HeightsScaleLinearlyWithRoughness) {
  const Terrain3D a = make_rough_terrain_3d(5, short_spec(0.002));
  const Terrain3D b = make_rough_terrain_3d(5, short_spec(0.02));
  const Terrain3D flat = make_rough_terrain_3d(5, short_spec(0.0));
  for (std::size_t i = 0; i < a.heights().size(); i += 97) {
    ASSERT_NEAR(b.heights()[i], 10.0 * a.heights()[i], 1e-12);
    ASSERT_EQ(flat.heights()[i], 0.0);
  }
}

TEST(Terrain3D, BilinearBetweenNodes) {
  const Terrain3D t = make_rough_terrain_3d(11, short_spec(0.02));
  const int ix = 100, iy = 17;
  const double x = t.start_x() + ix * t.spacing(), y = t.start_y() + iy * t.spacing();
  EXPECT_DOUBLE_EQ(t.height(x, y), t.node(ix, iy));
  EXPECT_NEAR(
      t.height(x + 0.05, y + 0.05),
      0.25 * (t.node(ix, iy) + t.node(ix + 1, iy) + t.node(ix, iy + 1) + t.node(ix + 1, iy + 1)),
      1e-15);
  // Beyond the grid the edge value holds.
  EXPECT_DOUBLE_EQ(t.height(t.end_x() + 5.0, y), t.node(t.nx() - 1, iy));
}

// The constrained walk keeps neighbouring raw nodes within one unit in both directions, and the
// mean of two layers and the moving average keep it: adjacent nodes differ by at most r.
TEST(Terrain3D, AdjacentNodesDifferByAtMostOneUnitStep) {
  const double r = 0.01;
  const Terrain3D t = make_rough_terrain_3d(2, short_spec(r));
  const int first =
      static_cast<int>((2.0 + 1.0 - t.start_x()) / t.spacing()) + 1;  // past the blend
  double max_dx = 0.0, max_dy = 0.0;
  for (int iy = 0; iy + 1 < t.ny(); ++iy)
    for (int ix = first; ix + 1 < t.nx(); ++ix) {
      max_dx = std::max(max_dx, std::abs(t.node(ix + 1, iy) - t.node(ix, iy)));
      max_dy = std::max(max_dy, std::abs(t.node(ix, iy + 1) - t.node(ix, iy)));
    }
  EXPECT_LE(max_dx, r + 1e-12);
  EXPECT_LE(max_dy, r + 1e-12);
  EXPECT_GT(max_dx, 0.3 * r);
}

// Appendix A: r = 0.002 gives a step-to-step height SD of about 0.36 % of leg length, r = 0.01
// about 2.0 %. Measured here between points 0.4 m apart along x (about one step of the
// Flame-like walker), leg length 0.64 m, over 10 terrains; printed for the README.
TEST(Terrain3D, StepToStepRoughnessIsOfThePapersOrder) {
  const double leg = 0.64, foothold = 0.4;
  for (const auto& [r, paper_percent] : {std::pair{0.002, 0.36}, std::pair{0.01, 2.0}}) {
    double sd = 0.0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed)
      sd += step_to_step_sd(make_rough_terrain_3d(seed, short_spec(r)), foothold, 4.0) / 10.0;
    const double percent = 100.0 * sd / leg;
    std::printf("r = %.3f: step-to-step SD %.4f m = %.2f %% of leg length (paper %.2f %%)\n", r, sd,
                percent, paper_percent);
    EXPECT_GT(percent, 0.5 * paper_percent);
    EXPECT_LT(percent, 1.5 * paper_percent);
  }
}

}  // namespace
}  // namespace walklab::terrain
