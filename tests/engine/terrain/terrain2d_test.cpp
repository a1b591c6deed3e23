// The paper's 2D terrain (§2.2, SPEC §2.1).
#include "terrain/terrain2d.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace walklab::terrain {
namespace {

TEST(Terrain2D, InterpolatesLinearlyAndHoldsItsEnds) {
  const Terrain2D t(0.0, 0.1, {0.0, 0.1, -0.1});
  EXPECT_NEAR(t.height(0.05), 0.05, 1e-12);
  EXPECT_NEAR(t.height(0.15), 0.0, 1e-12);
  EXPECT_EQ(t.height(-3.0), 0.0);
  EXPECT_EQ(t.height(7.0), -0.1);
  EXPECT_NEAR(t.slope(0.12), -2.0, 1e-12);
}

TEST(Terrain2D, EverySlopeIsWithinTenDegrees) {
  const double bound = std::tan(10.0 * M_PI / 180.0);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Terrain2D t = make_rough_terrain(seed);
    const auto& h = t.heights();
    double steepest = 0.0;
    for (std::size_t i = 1; i < h.size(); ++i) steepest = std::max(steepest, std::abs(h[i] - h[i - 1]) / t.spacing());
    EXPECT_LE(steepest, bound) << "seed " << seed;
    EXPECT_GT(steepest, 0.5 * bound) << "seed " << seed << " is suspiciously flat";
  }
}

TEST(Terrain2D, FootholdHeightDifferenceIsPaperRoughness) {
  // Paper §2.2: the step-to-step SD is about 5.4 % of leg length (0.928 m), footholds 0.9 to 1 m apart.
  double sum = 0.0, sum_sq = 0.0;
  long n = 0;
  for (std::uint64_t seed = 100; seed < 200; ++seed) {
    const Terrain2D t = make_rough_terrain(seed);
    const auto& h = t.heights();
    for (std::size_t lag : {9u, 10u})
      for (std::size_t i = 60; i + lag < h.size(); i += 5) {
        const double d = h[i + lag] - h[i];
        sum += d;
        sum_sq += d * d;
        ++n;
      }
  }
  const double sd = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd / 0.928, 0.054, 0.005);
}

TEST(Terrain2D, SameSeedSameTerrainAndOtherSeedOther) {
  EXPECT_EQ(make_rough_terrain(7).heights(), make_rough_terrain(7).heights());
  EXPECT_NE(make_rough_terrain(7).heights(), make_rough_terrain(8).heights());
}

TEST(Terrain2D, FlatUpToTheToesAndRoughnessScales) {
  const Terrain2D t = make_rough_terrain(3);
  for (double x = -5.0; x <= 0.2; x += 0.01) EXPECT_EQ(t.height(x), 0.0) << x;
  RoughTerrainSpec flat_spec;
  flat_spec.roughness = 0.0;
  const Terrain2D flat = make_rough_terrain(3, flat_spec);
  for (double h : flat.heights()) EXPECT_EQ(h, 0.0);
  RoughTerrainSpec half;
  half.roughness = 0.5;
  const auto a = make_rough_terrain(3).heights(), b = make_rough_terrain(3, half).heights();
  for (std::size_t i = 0; i < a.size(); i += 97) EXPECT_NEAR(b[i], 0.5 * a[i], 1e-12);
}

}  // namespace
}  // namespace walklab::terrain
