// The 3D walker's strides for Figure 8 (analysis/strides3d): Figure 8's angles from the
// sensors in the stance leg's frame, and a collection that does not depend on the thread count.
#include "analysis/strides3d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "analysis/density_map.hpp"
#include "io/biped3d_json.hpp"
#include "io/controller_json.hpp"

namespace walklab::analysis {
namespace {

const std::filesystem::path kAssets = WALKLAB_ASSET_DIR;

TEST(Strides3D, AnglesFollowTheStanceLeg) {
  biped3d::Sensors s;
  s.q[biped3d::kTorsoPitch] = 0.6;
  s.q[biped3d::kHipAdduction] = 0.05;
  s.q[biped3d::kRightKnee] = -0.3;
  s.q[biped3d::kLeftKnee] = -0.1;
  s.q[biped3d::kRightHip] = 0.9;
  s.q[biped3d::kLeftAnkle] = 0.2;
  const KinematicValues right = kinematics_3d(s, biped3d::kRight), left = kinematics_3d(s, biped3d::kLeft);
  EXPECT_EQ(right[0], 0.6);
  EXPECT_EQ(right[2], 0.05);
  EXPECT_EQ(right[3], 0.9);   // stance hip
  EXPECT_EQ(right[5], -0.3);  // stance knee
  EXPECT_EQ(right[6], -0.1);  // swing knee
  EXPECT_EQ(right[8], 0.2);   // swing ankle
  EXPECT_EQ(left[4], 0.9);    // the right hip is the swing hip now
  EXPECT_EQ(left[5], -0.1);
  EXPECT_EQ(left[6], -0.3);
  EXPECT_EQ(left[7], 0.2);
}

TEST(Strides3D, TheEvolvedWalkerTakesStridesTheSameOnAnyThreadCount) {
  const biped3d::Params params = io::load_biped3d_params(kAssets / "models/biped3d.json");
  const control::Controller walker = io::load_controller(kAssets / "controllers/3d-sil.json");
  trial::TrialConfig config = trial::default_trial_config_3d();
  config.max_time = 4.0;
  StrideCollectionOptions o;
  o.min_strides = 6;
  o.max_trials = 2;
  o.roughness = 0.002;
  o.threads = 1;
  const StrideCollection one = collect_strides_3d(params, walker, config, o);
  o.threads = 2;
  const StrideCollection two = collect_strides_3d(params, walker, config, o);
  ASSERT_GE(one.strides.size(), 6u);
  ASSERT_EQ(one.strides.size(), two.strides.size());
  int following = 0;
  for (std::size_t k = 0; k < one.strides.size(); ++k) {
    EXPECT_EQ(one.strides[k].values, two.strides[k].values);
    // A stride that follows another directly begins with the other foot's heel strike.
    const Stride& s = one.strides[k];
    if (k > 0) {
      const Stride& previous = one.strides[k - 1];
      if (std::abs(s.start_time - (previous.start_time + previous.duration)) < 1e-9) {
        EXPECT_NE(s.stance_leg, previous.stance_leg);
        ++following;
      }
    }
  }
  EXPECT_GT(following, 0);
  // Figure 8's nine maps, named.
  const std::vector<DensityMap> maps = density_maps(one.strides, {}, kKinematicNames3d);
  ASSERT_EQ(maps.size(), 9u);
  EXPECT_EQ(maps[2].name, "hip adduction");
  EXPECT_EQ(maps[2].strides, static_cast<int>(one.strides.size()));
}

}  // namespace
}  // namespace walklab::analysis
