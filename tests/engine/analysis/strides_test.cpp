// Strides and kinematic density maps (paper Figures 6 and 8).
#include "analysis/strides.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/density_map.hpp"
#include "io/controller_json.hpp"

namespace walklab::analysis {
namespace {

// An LPD walker evolved by `walklab evolve` (generation 495 of a 500-generation run): walks
// 25 m on terrain seed 4 until its torque budget is spent.
control::Controller walker() {
  return io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json");
}

const biped2d::Params kParams;

TEST(StrideRecorder, CutsATrialIntoAlternatingStridesBetweenHeelStrikes) {
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(4);
  trial::Trial2D trial(kParams, terrain, walker(), trial::TrialConfig{});
  StrideRecorder recorder(0.01);
  recorder.observe(trial);
  while (!trial.finished()) {
    trial.step();
    recorder.observe(trial);
  }
  ASSERT_FALSE(trial.result().fell());
  const std::vector<Stride>& strides = recorder.strides();
  // Every touchdown but the first closes a stride (a same-foot bounce would not).
  EXPECT_GE(static_cast<int>(strides.size()), trial.result().heel_strikes - 3);
  EXPECT_LE(static_cast<int>(strides.size()), trial.result().heel_strikes - 1);
  ASSERT_GE(strides.size(), 20u);
  for (std::size_t i = 0; i < strides.size(); ++i) {
    const Stride& s = strides[i];
    EXPECT_GT(s.duration, 0.2);
    EXPECT_LT(s.duration, 1.5);
    ASSERT_EQ(s.phase.size(), s.values.size());
    EXPECT_EQ(s.phase.front(), 0.0);
    EXPECT_EQ(s.phase.back(), 1.0);
    for (std::size_t k = 1; k < s.phase.size(); ++k) EXPECT_GT(s.phase[k], s.phase[k - 1]);
    // About one sample per 10 ms.
    EXPECT_NEAR(static_cast<double>(s.phase.size()), s.duration / 0.01 + 2.0, 2.0);
    if (i > 0) {
      EXPECT_NE(s.stance_leg, strides[i - 1].stance_leg);  // legs alternate
      EXPECT_NEAR(s.start_time, strides[i - 1].start_time + strides[i - 1].duration,
                  1e-9);  // back to back
    }
    // A stride starts with the legs spread (the new stance foot ahead): inter-leg angle < 0,
    // the swing leg behind, and ends the same way with the roles about to swap.
    EXPECT_LT(s.values.front()[2], 0.0);
    EXPECT_GT(s.values.back()[2], 0.0);
  }
  // Interpolation between samples.
  const Stride& s = strides[5];
  const double mid = 0.5 * (s.phase[3] + s.phase[4]);
  EXPECT_NEAR(s.at(0, mid), 0.5 * (s.values[3][0] + s.values[4][0]), 1e-12);
  EXPECT_EQ(s.at(1, -1.0), s.values.front()[1]);
  EXPECT_EQ(s.at(1, 2.0), s.values.back()[1]);
}

TEST(CollectStrides, SameStridesOnAnyNumberOfThreadsAndNoFallsByDefault) {
  StrideCollectionOptions o;
  o.min_strides = 40;
  o.max_trials = 64;
  o.first_seed = 1;
  o.threads = 1;
  const StrideCollection one = collect_strides(kParams, walker(), trial::TrialConfig{}, o);
  o.threads = 2;
  const StrideCollection two = collect_strides(kParams, walker(), trial::TrialConfig{}, o);
  ASSERT_GE(one.strides.size(), 40u);
  EXPECT_EQ(one.trials % 16, 0);                          // whole batches
  EXPECT_GT(one.fell, 0);                                 // this walker falls on some terrains...
  EXPECT_LT(one.used_trials, one.trials - one.fell + 1);  // ...whose strides are left out
  ASSERT_EQ(one.strides.size(), two.strides.size());
  for (std::size_t i = 0; i < one.strides.size(); ++i) {
    EXPECT_EQ(one.strides[i].start_time, two.strides[i].start_time);
    EXPECT_EQ(one.strides[i].values.back(), two.strides[i].values.back());
  }
  // With falls included, more trials contribute.
  o.include_falls = true;
  const StrideCollection all = collect_strides(kParams, walker(), trial::TrialConfig{}, o);
  EXPECT_GT(all.used_trials, one.used_trials);
}

// Strides whose variable 0 follows a sine, shifted per stride: a band of known shape.
std::vector<Stride> sine_strides(int count) {
  std::vector<Stride> strides(count);
  for (int i = 0; i < count; ++i) {
    Stride& s = strides[i];
    s.duration = 0.6;
    const double offset = 0.02 * ((i % 5) - 2);
    for (int k = 0; k <= 60; ++k) {
      const double p = k / 60.0;
      s.phase.push_back(p);
      KinematicValues v{};
      v[0] = 0.5 * std::sin(2.0 * M_PI * p) + offset;
      v[1] = i % 2 ? 0.3 : -0.3;  // two equally frequent states at every phase
      s.values.push_back(v);
    }
  }
  return strides;
}

TEST(DensityMap, HasTheRightShapeAndEveryTimeSlicePeaksAtOne) {
  const std::vector<Stride> strides = sine_strides(200);
  DensityOptions o;
  o.phase_bins = 50;
  o.value_bins = 40;
  const DensityMap map = density_map(strides, 0, o);
  EXPECT_EQ(map.name, "upper-body angle");
  EXPECT_EQ(map.phase_bins, 50);
  EXPECT_EQ(map.value_bins, 40);
  EXPECT_EQ(map.cells.size(), 2000u);
  EXPECT_EQ(map.strides, 200);
  // The data range, padded.
  EXPECT_LT(map.value_min, -0.54);
  EXPECT_GT(map.value_min, -0.6);
  EXPECT_GT(map.value_max, 0.54);
  for (int j = 0; j < map.phase_bins; ++j) {
    double peak = 0.0;
    int peak_bin = -1;
    for (int b = 0; b < map.value_bins; ++b) {
      EXPECT_GE(map.at(b, j), 0.0);
      if (map.at(b, j) > peak) peak = map.at(b, j), peak_bin = b;
    }
    EXPECT_DOUBLE_EQ(peak, 1.0) << "slice " << j;
    // The brightest cell lies on the curve (within the band's spread and one bin).
    const double phase = (j + 0.5) / map.phase_bins;
    const double bin_width = (map.value_max - map.value_min) / map.value_bins;
    EXPECT_NEAR(map.value_of_bin(peak_bin), 0.5 * std::sin(2.0 * M_PI * phase),
                0.04 + 2.0 * bin_width)
        << j;
  }
  // Two states visited equally often are both at 1; values in between are 0.
  o.range = std::make_pair(-0.5, 0.5);
  const DensityMap two = density_map(strides, 1, o);
  EXPECT_EQ(two.value_min, -0.5);
  for (int j = 0; j < two.phase_bins; ++j) {
    EXPECT_DOUBLE_EQ(two.at(8, j), 1.0);   // -0.3 in bin 8 of 40 over [-0.5, 0.5]
    EXPECT_DOUBLE_EQ(two.at(32, j), 1.0);  // +0.3
    EXPECT_EQ(two.at(20, j), 0.0);
  }
  EXPECT_EQ(density_maps(strides).size(), static_cast<std::size_t>(kKinematicVariables));
}

TEST(DensityMap, NoStridesGiveAnEmptyMap) {
  const DensityMap map = density_map({}, 3);
  EXPECT_EQ(map.strides, 0);
  for (double c : map.cells) EXPECT_EQ(c, 0.0);
}

}  // namespace
}  // namespace walklab::analysis
