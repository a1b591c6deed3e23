// Step-to-step transitions and the simplest walking model's cost (analysis/transitions.hpp).
#include "analysis/transitions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io/controller_json.hpp"

namespace walklab::analysis {
namespace {

const biped2d::Params kModel;

TEST(SimplestWalkerCost, KnownAnswersAtThePapersFilGait) {
  // The paper's FIL walkers: 1.44 m/s, 0.966 m steps (Table 5); here on 0.928 m legs (hip to
  // sole), sin α = s / 2L. Kuo's pre-emptive push-off costs v² tan²α / (2 g s), the strike first
  // v² sin²2α / (2 g s).
  const double alpha = std::asin(0.966 / (2.0 * 0.928));
  const SimplestWalkerCost c = simplest_walker_cost(1.44, 0.966, alpha, 9.81);
  EXPECT_NEAR(c.pre_emptive_push_off, 0.0406, 0.0005);
  EXPECT_NEAR(c.heel_strike_first, 0.0864, 0.0005);
  // The two differ by sin²2α / tan²α = 4 cos⁴α: four times for short steps.
  for (const double a : {0.01, 0.2, 0.5, 0.7}) {
    const SimplestWalkerCost k = simplest_walker_cost(1.3, 0.8, a, 9.81);
    EXPECT_NEAR(k.heel_strike_first / k.pre_emptive_push_off, 4.0 * std::pow(std::cos(a), 4), 1e-9);
  }
  // Quadratic in speed, and nothing for no step.
  EXPECT_NEAR(simplest_walker_cost(2.0, 0.8, 0.4, 9.81).pre_emptive_push_off,
              4.0 * simplest_walker_cost(1.0, 0.8, 0.4, 9.81).pre_emptive_push_off, 1e-12);
  EXPECT_EQ(simplest_walker_cost(1.0, 0.0, 0.4, 9.81).pre_emptive_push_off, 0.0);
}


// A step of 0.8 m in 0.5 s (1.6 m/s) at α = 0.45.
Transition step_at_1_6_metres_a_second() {
  Transition step;
  step.start_time = 2.0;
  step.toe_off_time = 2.5;
  step.com_advance = 0.8;
  step.half_inter_leg_angle = 0.45;
  return step;
}

TEST(SimplestWalkerWork, IsTheCostInJoulesForTheStepsOwnSpeed) {
  // ½ m v² sin²2α is lost in the strike.
  Transition step = step_at_1_6_metres_a_second();
  const SimplestWalkerWork w = simplest_walker_work(step, kModel);
  const double m = kModel.total_mass(), v2 = 1.6 * 1.6;
  EXPECT_NEAR(w.heel_strike_first, 0.5 * m * v2 * std::pow(std::sin(0.9), 2), 1e-9);
  EXPECT_NEAR(w.pre_emptive_push_off, 0.5 * m * v2 * std::pow(std::tan(0.45), 2), 1e-9);
  // Summarised alone, it is the summary's reference cost.
  const TransitionSummary one = summarise({step}, kModel);
  EXPECT_NEAR(one.simplest.heel_strike_first, w.heel_strike_first / (m * kModel.gravity * 0.8), 1e-12);
  // A step of no duration has no speed and costs nothing.
  step.toe_off_time = step.start_time;
  EXPECT_EQ(simplest_walker_work(step, kModel).heel_strike_first, 0.0);
}

TEST(SimplestWalkerWork, AtTheStrikeSpeedGoesWithItsSquare) {
  // The centre of mass meets the ground at 2.0 m/s on a step of 1.6 m/s: the model's work at the
  // strike speed is (2.0 / 1.6)² times the one at the mean speed, whatever the direction.
  Transition step = step_at_1_6_metres_a_second();
  step.com_velocity_at_strike = biped2d::Vec2(1.6, -1.2);  // |v| = 2.0
  const double ratio = (2.0 / 1.6) * (2.0 / 1.6);
  const SimplestWalkerWork mean = simplest_walker_work(step, kModel), strike = simplest_walker_work_at_strike(step, kModel);
  EXPECT_NEAR(strike.heel_strike_first, ratio * mean.heel_strike_first, 1e-9);
  EXPECT_NEAR(strike.pre_emptive_push_off, ratio * mean.pre_emptive_push_off, 1e-9);
  // Summarised with a slower step, the summary's strike speed is the two speeds' mean and its
  // costs sum each step's own.
  Transition slow = step;
  slow.com_velocity_at_strike = biped2d::Vec2(1.0, 0.0);
  const TransitionSummary two = summarise({step, slow}, kModel);
  EXPECT_NEAR(two.com_speed_at_strike, 1.5, 1e-12);
  const double weight_distance = kModel.total_mass() * kModel.gravity * 1.6;
  EXPECT_NEAR(two.simplest_at_strike.heel_strike_first,
              (strike.heel_strike_first + simplest_walker_work_at_strike(slow, kModel).heel_strike_first) / weight_distance,
              1e-12);
  EXPECT_NEAR(two.simplest.heel_strike_first, 2.0 * mean.heel_strike_first / weight_distance, 1e-12);
}
// The evolved LPD walker of strides_test.cpp: walks 25 m on terrain seed 4 until its budget is spent.
RecordedSteps record(std::uint64_t terrain_seed, double roughness, double max_time = 120.0) {
  terrain::RoughTerrainSpec spec;
  spec.roughness = roughness;
  trial::TrialConfig config;
  config.max_time = max_time;
  return record_transitions(kModel, terrain::make_rough_terrain(terrain_seed, spec),
                            io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json"), config);
}

TEST(TransitionRecorder, CutsAWalkIntoStepsBetweenToeOffs) {
  const RecordedSteps t = record(4, 1.0);
  ASSERT_FALSE(t.result.fell());
  const std::vector<Transition>& steps = t.steps;
  ASSERT_GE(steps.size(), 20u);
  // Every strike but the first one or two (gait initiation) closes a step; bounces do not.
  EXPECT_LE(static_cast<int>(steps.size()), t.result.heel_strikes);
  EXPECT_GE(static_cast<int>(steps.size()), t.result.heel_strikes - 3);
  double positive_work = 0.0, advance = 0.0;
  int turned_up = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Transition& s = steps[i];
    EXPECT_LT(s.start_time, s.strike_time);
    EXPECT_LE(s.strike_time, s.toe_off_time);
    EXPECT_LT(s.toe_off_time - s.strike_time, 0.3 * s.duration());  // double support is short
    if (i > 0) {
      EXPECT_NE(s.leading_leg, steps[i - 1].leading_leg);     // legs alternate
      EXPECT_DOUBLE_EQ(s.start_time, steps[i - 1].toe_off_time);  // back to back
    }
    EXPECT_GT(s.step_length, 0.3);
    EXPECT_LT(s.step_length, 1.3);
    EXPECT_GT(s.half_inter_leg_angle, 0.1);
    EXPECT_LT(s.half_inter_leg_angle, 0.8);
    EXPECT_GT(s.com_advance, 0.3);
    EXPECT_GE(s.stance_ankle_work_before_strike, 0.0);
    EXPECT_GE(s.stance_ankle_work_after_strike, 0.0);
    EXPECT_LT(s.ground_work_double_support, 0.0);  // the collision takes energy out
    EXPECT_GT(s.com_velocity_at_strike.x(), 0.0);
    // The strike turns the centre of mass's velocity upwards, onto the new arc (nearly always;
    // on rough ground a step down can leave it falling a little faster).
    turned_up += s.com_velocity_at_toe_off.y() > s.com_velocity_at_strike.y();
    positive_work += s.positive_work;
    advance += s.com_advance;
  }
  EXPECT_GE(turned_up, 0.9 * steps.size());
  // The steps are the trial minus its start and its last, unfinished step.
  EXPECT_LT(positive_work, t.result.positive_work);
  EXPECT_GT(positive_work, 0.8 * t.result.positive_work);
  // (The centre of mass, not the hip: they differ by the trunk's lean.)
  EXPECT_NEAR(advance, t.result.distance, 3.0);

  const TransitionSummary m = summarise(steps, kModel);
  EXPECT_EQ(m.steps, static_cast<int>(steps.size()));
  EXPECT_NEAR(m.cmt, t.result.cmt, 0.15 * t.result.cmt);
  EXPECT_NEAR(m.speed, t.result.speed, 0.15 * t.result.speed);
  // The bounds are below the walker's cost and ordered; the angle is the measured one's mean.
  EXPECT_GT(m.simplest.pre_emptive_push_off, 0.0);
  EXPECT_LT(m.simplest.pre_emptive_push_off, m.simplest.heel_strike_first);
  EXPECT_LT(m.simplest.heel_strike_first, m.cmt);
  double angle = 0.0;
  for (const Transition& s : steps) angle += s.half_inter_leg_angle;
  EXPECT_NEAR(m.half_inter_leg_angle, angle / steps.size(), 1e-12);
}

TEST(TransitionRecorder, TheStrikeLosesWhatThePlasticCollisionOfTheSimplestWalkerLoses) {
  // On flat ground a heel strike that meets the ground plastically redirects the centre of mass
  // by the angle between the legs and loses ½ M v² sin²(2α) (Kuo 2002). The soft ground is near
  // plastic (restitution about 0.06 for a 70 kg walker on 50 kN/m and 2.5 kN s/m), so the
  // double-support loss per step should be of that size. Not equal: this walker's legs are no
  // rigid struts (its stance knee rides the 300 N m/rad hyperextension stop, which takes part of
  // the strike: measured 0.41 of the prediction; `fil-cmaes.json` 0.94 on terrain seed 4).
  const RecordedSteps t = record(4, 0.0);
  ASSERT_GE(t.steps.size(), 10u);
  double measured = 0.0, predicted = 0.0;
  for (const Transition& s : t.steps) {
    const double v = s.com_velocity_at_strike.norm(), sin_2a = std::sin(2.0 * s.half_inter_leg_angle);
    measured += -s.ground_work_double_support;
    predicted += 0.5 * kModel.total_mass() * v * v * sin_2a * sin_2a;
  }
  EXPECT_GT(measured, 0.25 * predicted);
  EXPECT_LT(measured, 1.5 * predicted);
}

TEST(Transition, PointMassStrikeLossIsTheApproachTowardsTheLeadingFoot) {
  Transition t;
  t.com_velocity_at_strike = {1.2, -0.5};
  EXPECT_NEAR(t.strike_velocity_pitch(), std::atan2(-0.5, 1.2), 1e-12);
  t.strike_approach_along_leading_leg = -0.6;  // towards the foot: lost
  EXPECT_NEAR(t.point_mass_strike_loss(70.0), 0.5 * 70.0 * 0.36, 1e-12);
  t.strike_approach_along_leading_leg = 0.3;  // away from it: the leg is not loaded, nothing lost
  EXPECT_EQ(t.point_mass_strike_loss(70.0), 0.0);
}

TEST(TransitionRecorder, MostOfTheStrikesLossIsTheCentreOfMassMeetingTheLeadingLeg) {
  // The ground's loss in double support against a point mass arriving with the measured centre
  // of mass velocity on a rigid leading leg: the approach along that leg is what a plastic
  // collision takes. The walker's legs and feet are no rigid point-mass leg, so not equal; but
  // the strike is no foot slap either: the approach accounts for most of the loss.
  const RecordedSteps t = record(4, 1.0);
  ASSERT_GE(t.steps.size(), 10u);
  double measured = 0.0, point_mass = 0.0;
  for (const Transition& s : t.steps) {
    measured += -s.ground_work_double_support;
    point_mass += s.point_mass_strike_loss(kModel.total_mass());
    EXPECT_LT(s.strike_approach_along_leading_leg, 0.0);  // every strike loads the leading leg
    EXPECT_LT(s.strike_velocity_pitch(), 0.0);            // and meets a falling centre of mass
  }
  // Measured: 1411 J of 1673 J over 27 steps.
  EXPECT_GT(point_mass, 0.5 * measured);
  EXPECT_LT(point_mass, 1.2 * measured);
}

// --max-collision-angle (not the paper's rule): a walker whose touchdowns all load the leg falls
// at its second touchdown (the first, gait initiation, is exempt) with a rule of 0 rad; a rule it
// never breaks changes nothing.
TEST(CollisionAngleRule, ASteepCollisionIsAFallWhenAsked) {
  const control::Controller walker = io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json");
  terrain::RoughTerrainSpec spec;
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(4, spec);
  trial::TrialConfig config;
  config.max_time = 8.0;
  auto walk = [&](const trial::TrialConfig& c) {
    trial::Trial2D trial(kModel, terrain, walker, c);
    trial.run();
    return trial.result();
  };
  const trial::TrialResult free = walk(config);
  ASSERT_FALSE(free.fell());
  ASSERT_GE(free.heel_strikes, 5);
  // Its strikes, as the recorder measures them, all load the leading leg.
  for (const Transition& step : record(4, 1.0, 8.0).steps) EXPECT_GT(step.collision_angle, 0.0);
  config.max_collision_angle = 0.0;
  const trial::TrialResult strict = walk(config);
  EXPECT_EQ(strict.fall_reason, trial::FallReason::kCollisionAngle);
  EXPECT_EQ(strict.heel_strikes, 2);
  config.max_collision_angle = 1.5;  // 86°: never broken
  const trial::TrialResult lenient = walk(config);
  EXPECT_FALSE(lenient.fell());
  EXPECT_EQ(lenient.distance, free.distance);
  EXPECT_EQ(lenient.positive_work, free.positive_work);
}

TEST(TransitionRecorder, LeavesOutAStepWithAFlight) {
  // Lifted by a push at the hip (flights tolerated), the walker leaves the ground with both feet
  // and lands: that landing is no step-to-step transition. The recorder counts the flight and
  // records no step across it; the steps before it stay recorded.
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(4);
  trial::TrialConfig config;
  config.flight_tolerance = 1.0;
  trial::Trial2D trial(kModel, terrain, io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json"), config);
  TransitionRecorder recorder;
  recorder.observe(trial);
  constexpr double kPushStart = 3.0, kPushEnd = 3.08;
  biped2d::Vec9 lift = biped2d::Vec9::Zero();
  lift[biped2d::kHipY] = 2500.0;  // [N] upwards at the hip
  bool flew = false;
  while (!trial.finished() && trial.state().time < 8.0) {
    const double t = trial.state().time;
    trial.step(t >= kPushStart && t < kPushEnd ? &lift : nullptr);
    flew = flew || (!trial.state().foot_touching(biped2d::kRight) && !trial.state().foot_touching(biped2d::kLeft));
    recorder.observe(trial);
  }
  ASSERT_TRUE(flew);
  EXPECT_GE(recorder.flights(), 1);
  int before = 0, after = 0;
  for (const Transition& s : recorder.transitions()) {
    EXPECT_TRUE(s.toe_off_time <= kPushStart + 0.05 || s.start_time >= kPushEnd) << s.start_time << " to " << s.toe_off_time;
    (s.toe_off_time <= kPushStart + 0.05 ? before : after) += 1;
  }
  EXPECT_GE(before, 3);
  EXPECT_EQ(summarise(recorder.transitions(), kModel, recorder.flights()).flights, recorder.flights());
}

TEST(TransitionRecorder, RecordsNothingWithoutAWholeStep) {
  // A trial that ends before its first stance switch after a strike has no transitions.
  const RecordedSteps t = record(4, 1.0, 0.3);
  EXPECT_TRUE(t.steps.empty());
  EXPECT_EQ(summarise(t.steps, kModel).steps, 0);
  EXPECT_EQ(summarise(t.steps, kModel).cmt, 0.0);
}

}  // namespace
}  // namespace walklab::analysis
