// The largest push a 2D walker recovers from (analysis/push_recovery.hpp).
#include "analysis/push_recovery.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "io/controller_json.hpp"
#include "core/random.hpp"
#include "terrain/terrain2d.hpp"

namespace walklab::analysis {
namespace {

// A few terrains: the push after the 3rd touchdown, 3 steps to recover.
PushRecoverySpec quick_spec() {
  PushRecoverySpec spec;
  spec.trials = 3;
  spec.seed = 5;
  spec.threads = 1;
  spec.after_touchdowns = 3;
  spec.recovery_steps = 3;
  spec.force_step = 100.0;
  spec.tolerance = 10.0;
  return spec;
}

const control::Controller& walker() {
  static const control::Controller w = io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json");
  return w;
}

terrain::Terrain2D terrain_of(std::uint64_t seed) { return terrain::make_rough_terrain(seed, {}); }

// The answer holds when pushes are tried alone: recovered at the largest force, and at every
// rise of the scan below it; fallen at the most tried.
TEST(PushRecovery, BelowTheLargestForceEveryScannedPushIsRecoveredFrom) {
  const biped2d::Params model;
  const PushRecoverySpec spec = quick_spec();
  const PushRecoveryResult r = push_recovery(model, walker(), spec);
  ASSERT_EQ(r.trials.size(), 3u);
  EXPECT_EQ(r.reached, 3);
  EXPECT_EQ(r.measured(), 3);
  for (const PushRecoveryTrial& t : r.trials) {
    const terrain::Terrain2D ground = terrain_of(t.terrain_seed);
    ASSERT_FALSE(t.censored);
    EXPECT_GT(t.largest_force, spec.tolerance);
    const PushOutcome at_largest = try_push(model, ground, walker(), spec, t.largest_force);
    EXPECT_TRUE(at_largest.reached && at_largest.recovered) << t.largest_force;
    EXPECT_EQ(at_largest.push_time, t.push_time);
    for (double f = spec.force_step; f < t.largest_force; f += spec.force_step)
      EXPECT_TRUE(try_push(model, ground, walker(), spec, f).recovered) << f << " below " << t.largest_force;
    // The first rise above the answer's step fails: the scan stopped there.
    const double first_failure = std::floor(t.largest_force / spec.force_step + 1.0) * spec.force_step;
    EXPECT_FALSE(try_push(model, ground, walker(), spec, first_failure).recovered) << first_failure;
    EXPECT_FALSE(try_push(model, ground, walker(), spec, spec.max_force).recovered);
  }
  EXPECT_LE(r.force_quartiles[0], r.force_quartiles[1]);
  EXPECT_LE(r.force_quartiles[1], r.force_quartiles[2]);
  EXPECT_DOUBLE_EQ(r.impulse_median, r.force_quartiles[1] * spec.duration);
}

// Momentum: a horizontal push changes the walker's centre-of-mass velocity by about its impulse
// over the walker's mass (the ground's friction takes some), in the push's direction.
TEST(PushRecovery, APushChangesTheWalkersMomentumInItsDirection) {
  const biped2d::Params model;
  const terrain::Terrain2D ground = terrain_of(derive_seed(5, 0));
  PushRecoverySpec spec = quick_spec();
  const double impulse_speed = 200.0 * spec.duration / model.total_mass();  // 0.29 m/s
  const PushOutcome unpushed = try_push(model, ground, walker(), spec, 0.0);
  const PushOutcome forward = try_push(model, ground, walker(), spec, 200.0);
  spec.direction = std::numbers::pi;
  const PushOutcome backward = try_push(model, ground, walker(), spec, 200.0);
  const double dv_forward = forward.com_velocity_change.x() - unpushed.com_velocity_change.x();
  const double dv_backward = backward.com_velocity_change.x() - unpushed.com_velocity_change.x();
  EXPECT_NEAR(dv_forward, impulse_speed, 0.35 * impulse_speed);
  EXPECT_NEAR(dv_backward, -impulse_speed, 0.35 * impulse_speed);
}

// Where it acts: a forward push on the upper body's centre of mass, above the hip the legs hold,
// tips the trunk forward (its angle, counter-clockwise from up, turns down); the same push at
// the hip carries the hip forward from under the trunk, which tips back.
TEST(PushRecovery, APushAtTheUpperBodyTipsItForwardAndAtTheHipBack) {
  const biped2d::Params model;
  const terrain::Terrain2D ground = terrain_of(derive_seed(5, 0));
  PushRecoverySpec spec = quick_spec();
  const double unpushed = try_push(model, ground, walker(), spec, 0.0).body_rate_change;
  const double at_body = try_push(model, ground, walker(), spec, 200.0).body_rate_change - unpushed;
  spec.at_hip = true;
  const double at_hip = try_push(model, ground, walker(), spec, 200.0).body_rate_change - unpushed;
  EXPECT_LT(at_body, -0.05);
  EXPECT_GT(at_hip, 0.05);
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
    EXPECT_EQ(one.trials[i].censored, two.trials[i].censored) << i;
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

// The budget and the time cap end no test: a budget that runs out before the push changes
// nothing (the measure is recovery, not economy).
TEST(PushRecovery, NoBudgetEndsATest) {
  const biped2d::Params model;
  PushRecoverySpec spec = quick_spec();
  const PushRecoveryResult free = push_recovery(model, walker(), spec);
  spec.config.torque_budget = 50.0;
  spec.config.max_time = 1.0;
  const PushRecoveryResult capped = push_recovery(model, walker(), spec);
  for (std::size_t i = 0; i < free.trials.size(); ++i)
    EXPECT_EQ(free.trials[i].largest_force, capped.trials[i].largest_force) << i;
}

// A walker that recovers from every force to the top is censored there; one that cannot take
// the recovery steps even unpushed (here: 50 steps in 2 s) is measured not at all; a walk that
// has not reached the push in time, nor one cancelled, reaches none.
TEST(PushRecovery, CensoredUnpushedFailuresAndWalksThatReachNoPush) {
  const biped2d::Params model;
  PushRecoverySpec spec = quick_spec();
  spec.max_force = 1.0;
  PushRecoveryResult r = push_recovery(model, walker(), spec);
  EXPECT_EQ(r.censored, r.measured());
  EXPECT_GT(r.censored, 0);
  for (const PushRecoveryTrial& t : r.trials) EXPECT_EQ(t.largest_force, 1.0);

  spec = quick_spec();
  spec.recovery_steps = 50;
  spec.recovery_time = 2.0;
  r = push_recovery(model, walker(), spec);
  EXPECT_EQ(r.reached, 3);
  EXPECT_EQ(r.fails_unpushed, 3);
  EXPECT_EQ(r.measured(), 0);
  EXPECT_EQ(r.force_quartiles[1], 0.0);

  spec = quick_spec();
  spec.after_touchdowns = 1000;
  spec.reach_time = 2.0;
  r = push_recovery(model, walker(), spec);
  EXPECT_EQ(r.reached, 0);

  const std::atomic<bool> cancelled{true};
  r = push_recovery(model, walker(), quick_spec(), {}, &cancelled);
  EXPECT_EQ(r.reached, 0);
}

// A cancel stops a terrain between the pushes it tries, not after its whole search (hundreds of
// pushes here), and leaves that terrain unmeasured rather than answered from the pushes so far.
TEST(PushRecovery, CancelStopsATerrainBetweenItsPushes) {
  const biped2d::Params model;
  PushRecoverySpec spec = quick_spec();
  spec.trials = 1;
  // Uncancelled, this terrain is reached and measured: what the cancel below leaves out.
  const PushRecoveryResult whole = push_recovery(model, walker(), spec);
  ASSERT_EQ(whole.measured(), 1);
  spec.force_step = 0.5;  // a rise of half a newton a push: a search far longer than the cancel's wait
  spec.tolerance = 0.01;
  std::atomic<bool> cancel{false};
  int reported = 0;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancel.store(true);
  });
  const PushRecoveryResult r = push_recovery(model, walker(), spec, [&](int, int) { ++reported; }, &cancel);
  canceller.join();
  EXPECT_EQ(reported, 0);
  ASSERT_EQ(r.trials.size(), 1u);
  EXPECT_FALSE(r.trials[0].reached);
  EXPECT_EQ(r.trials[0].largest_force, 0.0);
  EXPECT_EQ(r.trials[0].terrain_seed, derive_seed(spec.seed, 0));
  EXPECT_EQ(r.measured(), 0);
}

}  // namespace
}  // namespace walklab::analysis
