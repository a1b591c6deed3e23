// The largest push the 3D walker recovers from (analysis/push_recovery3d.hpp).
#include "analysis/push_recovery3d.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "core/random.hpp"
#include "io/biped3d_json.hpp"
#include "io/controller_json.hpp"

namespace walklab::analysis {
namespace {

biped3d::Params model() { return io::load_biped3d_params(std::string(WALKLAB_ASSET_DIR) + "/models/biped3d.json"); }
control::Controller walker() {
  return io::load_controller(std::string(WALKLAB_ASSET_DIR) + "/controllers/3d-sil-rough.json");
}

PushRecoverySpec3D sideways(int trials) {
  PushRecoverySpec3D spec;
  spec.trials = trials;
  spec.direction = 0.5 * std::numbers::pi;  // to the walker's left
  spec.recovery_steps = 4;                  // short tests
  spec.force_step = 20.0;
  spec.tolerance = 4.0;
  return spec;
}

// The answer is a boundary of the search: the walker recovers from it and from every smaller push
// of the scan, and the largest force fails; the terrain's test is the same when tried again.
TEST(PushRecovery3D, TheLargestForceIsRecoveredFromAndTheTopIsNot) {
  const biped3d::Params params = model();
  const PushRecoverySpec3D spec = sideways(1);
  const PushRecoveryResult r = push_recovery_3d(params, walker(), spec);
  ASSERT_EQ(r.trials.size(), 1u);
  const PushRecoveryTrial& t = r.trials[0];
  ASSERT_TRUE(t.reached);
  ASSERT_FALSE(t.fails_unpushed);
  ASSERT_FALSE(t.censored);
  EXPECT_GT(t.largest_force, spec.force_step);  // it takes some push
  const terrain::Terrain3D terrain = trial::make_trial_terrain_3d(t.terrain_seed, spec.roughness);
  const PushTest3D at_largest = try_push_3d(params, terrain, walker(), spec, t.largest_force);
  EXPECT_TRUE(at_largest.reached);
  EXPECT_NEAR(at_largest.push_time, t.push_time, 1e-12);
  EXPECT_TRUE(at_largest.recovered);
  EXPECT_TRUE(try_push_3d(params, terrain, walker(), spec, 0.5 * t.largest_force).recovered);
  EXPECT_FALSE(try_push_3d(params, terrain, walker(), spec, spec.max_force).recovered);
  EXPECT_DOUBLE_EQ(r.force_quartiles[1], t.largest_force);
  EXPECT_DOUBLE_EQ(r.impulse_median, t.largest_force * spec.duration);
}

// The same answers on one thread and on two.
TEST(PushRecovery3D, SameResultOnOneAndTwoThreads) {
  PushRecoverySpec3D spec = sideways(2);
  spec.threads = 1;
  const PushRecoveryResult one = push_recovery_3d(model(), walker(), spec);
  spec.threads = 2;
  const PushRecoveryResult two = push_recovery_3d(model(), walker(), spec);
  ASSERT_EQ(one.trials.size(), two.trials.size());
  for (std::size_t i = 0; i < one.trials.size(); ++i) {
    EXPECT_EQ(one.trials[i].terrain_seed, derive_seed(spec.seed, i));
    EXPECT_EQ(one.trials[i].largest_force, two.trials[i].largest_force);
    EXPECT_EQ(one.trials[i].push_time, two.trials[i].push_time);
  }
}

}  // namespace
}  // namespace walklab::analysis
