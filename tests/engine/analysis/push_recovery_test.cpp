// The largest push a 2D walker recovers from (analysis/push_recovery.hpp).
#include "analysis/push_recovery.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "io/controller_json.hpp"
#include "terrain/terrain2d.hpp"

namespace walklab::analysis {
namespace {

// A few terrains and short trials: the push after the 3rd touchdown, 3 steps to recover.
PushRecoverySpec quick_spec() {
  PushRecoverySpec spec;
  spec.trials = 3;
  spec.seed = 5;
  spec.threads = 1;
  spec.config.torque_budget = std::numeric_limits<double>::infinity();
  spec.config.max_time = 30.0;
  spec.after_touchdowns = 3;
  spec.recovery_steps = 3;
  spec.tolerance = 10.0;
  return spec;
}

const control::Controller& walker() {
  static const control::Controller w = io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json");
  return w;
}

terrain::Terrain2D terrain_of(std::uint64_t seed) { return terrain::make_rough_terrain(seed, {}); }

// The bisection's answer holds when the push is tried alone: recovered at the largest force,
// fallen at the most tried; and an unpushed walk recovers trivially, so the largest is above 0.
TEST(PushRecovery, TheLargestForceIsRecoveredFromAndTheMostTriedIsNot) {
  const biped2d::Params model;
  const PushRecoverySpec spec = quick_spec();
  const PushRecoveryResult r = push_recovery(model, walker(), spec);
  ASSERT_EQ(r.trials.size(), 3u);
  EXPECT_EQ(r.reached, 3);
  for (const PushRecoveryTrial& t : r.trials) {
    const terrain::Terrain2D ground = terrain_of(t.terrain_seed);
    ASSERT_FALSE(t.censored);
    EXPECT_GT(t.largest_force, spec.tolerance);
    const PushOutcome at_largest = try_push(model, ground, walker(), spec, t.largest_force);
    EXPECT_TRUE(at_largest.reached && at_largest.recovered) << t.largest_force;
    EXPECT_EQ(at_largest.push_time, t.push_time);
    EXPECT_FALSE(try_push(model, ground, walker(), spec, spec.max_force).recovered);
  }
  EXPECT_LE(r.force_quartiles[0], r.force_quartiles[1]);
  EXPECT_LE(r.force_quartiles[1], r.force_quartiles[2]);
  EXPECT_DOUBLE_EQ(r.impulse_median, r.force_quartiles[1] * spec.duration);
}

TEST(PushRecovery, TheSameForEveryThreadCount) {
  const biped2d::Params model;
  PushRecoverySpec spec = quick_spec();
  spec.trials = 4;
  const PushRecoveryResult one = push_recovery(model, walker(), spec);
  spec.threads = 2;
  const PushRecoveryResult two = push_recovery(model, walker(), spec);
  for (std::size_t i = 0; i < one.trials.size(); ++i) {
    EXPECT_EQ(one.trials[i].largest_force, two.trials[i].largest_force) << i;
    EXPECT_EQ(one.trials[i].push_time, two.trials[i].push_time) << i;
  }
}

// Physics: a push acting four times as long is recovered from only at a smaller force.
TEST(PushRecovery, ALongerPushIsRecoveredFromOnlyWeaker) {
  const biped2d::Params model;
  PushRecoverySpec spec = quick_spec();
  spec.duration = 0.05;
  const PushRecoveryResult short_push = push_recovery(model, walker(), spec);
  spec.duration = 0.2;
  const PushRecoveryResult long_push = push_recovery(model, walker(), spec);
  EXPECT_LT(long_push.force_quartiles[1], short_push.force_quartiles[1]);
}

// A walk that ends before the push (here the time cap, before the 1000th touchdown) has no
// largest force: it is not counted.
TEST(PushRecovery, AWalkThatEndsFirstReachesNoPush) {
  const biped2d::Params model;
  PushRecoverySpec spec = quick_spec();
  spec.after_touchdowns = 1000;
  spec.config.max_time = 2.0;
  const PushRecoveryResult r = push_recovery(model, walker(), spec);
  EXPECT_EQ(r.reached, 0);
  for (const PushRecoveryTrial& t : r.trials) EXPECT_FALSE(t.reached);
  EXPECT_EQ(r.force_quartiles[1], 0.0);
}

}  // namespace
}  // namespace walklab::analysis
