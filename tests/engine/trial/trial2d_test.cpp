// The fitness trial (paper §2.7.2, SPEC §5, §7).
#include "trial/trial2d.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "control/biped2d_inputs.hpp"
#include "control/renormalise.hpp"
#include "core/command_text.hpp"
#include "io/controller_json.hpp"
#include "terrain/terrain2d.hpp"
#include "trial/calibrate.hpp"
#include "trial/evaluate.hpp"
#include "support/biped2d_fixtures.hpp"

namespace walklab::trial {
namespace {

namespace in = control::biped2d_inputs;
using biped2d::State;

using testing::standing_controller;

const biped2d::Params kParams;
const terrain::Terrain2D kFlat = terrain::Terrain2D::flat();

TrialResult run_from(const State& initial, const control::Controller& c, TrialConfig config = {},
                     const terrain::Terrain2D& terrain = kFlat) {
  Trial2D trial(kParams, terrain, c, config, initial);
  trial.run();
  return trial.result();
}

TEST(Trial2D, StandingControllerStandsUntilTheTimeCap) {
  TrialConfig config;
  config.max_time = 2.0;
  Trial2D trial(kParams, kFlat, standing_controller(), config);
  trial.run();
  const TrialResult r = trial.result();
  EXPECT_EQ(r.end, TrialEnd::kTimeLimit);
  EXPECT_FALSE(r.fell());
  EXPECT_NEAR(r.distance, 0.0, 0.02);
  EXPECT_GT(r.torque_cost, 0.0);
  EXPECT_EQ(r.integration_steps, 10000);
}

TEST(Trial2D, TorqueBudgetEndsTheTrialWithoutAFall) {
  TrialConfig config;
  config.torque_budget = 5.0;
  const TrialResult r = run_from(biped2d::standing_state(kParams, kFlat), standing_controller(), config);
  EXPECT_EQ(r.end, TrialEnd::kBudgetSpent);
  EXPECT_GE(r.torque_cost, 5.0);
  EXPECT_LT(r.torque_cost, 5.5);
}

// Where the cost goes: the six motor roles add up to Ct and W+, and a joint held against its
// limit shows the limit's torque there and nowhere else.
TEST(Trial2D, MotorCostsAddUpAndShowWhichLimitCarries) {
  control::Controller c = standing_controller();
  // Both knees driven 0.1 rad into hyperextension, beyond the knee stop at 0 (Table 2).
  for (int n : {in::kStanceKneeNetwork, in::kSwingKneeNetwork}) {
    in::set_pd_weights(c, n, {3000, 150, 0.1}, true);
    in::set_pd_weights(c, n, {3000, 150, 0.1}, false);
  }
  TrialConfig config;
  config.max_time = 1.0;
  const TrialResult r = run_from(biped2d::standing_state(kParams, kFlat), c, config);
  ASSERT_FALSE(r.fell());
  double cost = 0.0, work = 0.0;
  for (int role = 0; role < kMotorRoles; ++role) {
    cost += r.motors.torque_cost[role];
    work += r.motors.positive_work[role];
  }
  EXPECT_NEAR(cost, r.torque_cost, 1e-9 * r.torque_cost);
  EXPECT_NEAR(work, r.positive_work, 1e-9 * r.positive_work + 1e-12);
  // Motor 3000 (0.1 - φ) against the stop's 300 φ: the knee settles at φ = 0.1 · 3000 / 3300, where
  // the stop holds 27.3 N m (the legs' weight shifts it a little), so about 27 N m s in 1 s. The
  // hips' and ankles' limits stay idle.
  EXPECT_NEAR(r.motors.limit_torque_cost[kStanceKnee], 27.3, 4.0);
  EXPECT_NEAR(r.motors.limit_torque_cost[kSwingKnee], 27.3, 4.0);
  for (int role : {kStanceHip, kSwingHip, kStanceAnkle, kSwingAnkle}) EXPECT_EQ(r.motors.limit_torque_cost[role], 0.0);

  // With the limits in Ct (SPEC §1.4's other option) the same trial spends the stops' torque
  // too, and nothing else changes.
  config.limits_in_budget = true;
  const TrialResult with_limits = run_from(biped2d::standing_state(kParams, kFlat), c, config);
  double limits = 0.0;
  for (int role = 0; role < kMotorRoles; ++role) limits += r.motors.limit_torque_cost[role];
  EXPECT_NEAR(with_limits.torque_cost, r.torque_cost + limits, 1e-9 * with_limits.torque_cost);
  EXPECT_EQ(with_limits.positive_work, r.positive_work);
  EXPECT_EQ(with_limits.distance, r.distance);
}

// A trial started from a running trial's state with its contacts as recorded walks on exactly
// as the running one does (the desktop's Branch here); settled afresh, the sticking feet lose
// their anchors' pull and the walk goes another way.
TEST(Trial2D, AStartFromARecordedStateWithItsContactsGoesOnAsTheTrialDid) {
  const control::Controller c = io::load_controller(WALKLAB_ASSET_DIR "/controllers/default.json");
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(2);
  TrialConfig config;
  config.torque_budget = 1e6;
  Trial2D original(kParams, terrain, c, config);
  for (int i = 0; i < 4000; ++i) original.step();  // 0.8 s: a foot on the ground, sticking
  const State moment = original.state();
  ASSERT_TRUE(moment.foot_touching(biped2d::kRight) || moment.foot_touching(biped2d::kLeft));
  Trial2D recorded(kParams, terrain, c, config, moment, StartContacts::kRecorded);
  Trial2D settled(kParams, terrain, c, config, moment, StartContacts::kSettled);
  EXPECT_EQ(recorded.state().contacts[0].normal_force, moment.contacts[0].normal_force);
  for (int i = 0; i < 2500; ++i) {
    original.step();
    recorded.step();
    settled.step();
  }
  ASSERT_FALSE(original.finished());
  EXPECT_EQ(recorded.state().q, original.state().q);
  EXPECT_EQ(recorded.state().qd, original.state().qd);
  EXPECT_NE(settled.state().q, original.state().q);
}

// W⁺ is each motor's τ Δφ over a step, Δφ what the step moved the joint, under either integrator:
// under explicit Euler the joints move at the step's old rates, not its new ones.
TEST(Trial2D, MotorWorkIsTorqueTimesTheStepsJointDisplacement) {
  const control::Controller c = io::load_controller(WALKLAB_ASSET_DIR "/controllers/fil-cmaes.json");
  for (biped2d::Integrator integrator : {biped2d::Integrator::kSemiImplicitEuler, biped2d::Integrator::kExplicitEuler}) {
    biped2d::Params p;
    p.integrator = integrator;
    Trial2D trial(p, kFlat, c, TrialConfig{});
    double positive_work = 0.0;
    for (int i = 0; i < 2500 && !trial.finished(); ++i) {
      const State before = trial.state();
      trial.step();
      for (int leg = 0; leg < 2; ++leg)
        for (int joint = 0; joint < 3; ++joint) {
          const double moved = biped2d::joint_angle(trial.state().q, joint, leg) - biped2d::joint_angle(before.q, joint, leg);
          positive_work += std::max(0.0, trial.last_step().applied.at(joint, leg) * moved);
        }
    }
    ASSERT_FALSE(trial.finished());
    EXPECT_GT(positive_work, 10.0);
    EXPECT_NEAR(trial.result().positive_work, positive_work, 1e-9 * positive_work);
  }
}

// The work budget (paper §4's variant): the budget spends Σ ∫|τ φ̇| dt, which per joint and instant
// is 2 max(0, τ φ̇) - τ φ̇, so it must equal twice the motors' positive work less their net work;
// the walk itself is the torque-budget walk until the budget binds, and a small budget ends it.
TEST(Trial2D, WorkBudgetSpendsTheMotorsAbsoluteWork) {
  const control::Controller c =
      io::load_controller(std::string(WALKLAB_ASSET_DIR) + "/controllers/default.json");
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(2);
  const auto walk = [&](const TrialConfig& rules) {
    Trial2D trial(kParams, terrain, c, rules);
    trial.run();
    return trial.result();
  };
  TrialConfig config;
  config.max_time = 3.0;
  config.torque_budget = 1e6;
  const TrialResult by_torque = walk(config);
  config.budget_counts_work = true;
  const TrialResult by_work = walk(config);
  ASSERT_FALSE(by_work.fell());
  double absolute_work = 0.0;
  for (int role = 0; role < kMotorRoles; ++role)
    absolute_work += 2.0 * by_work.motors.positive_work[role] - by_work.motors.net_work[role];
  EXPECT_NEAR(by_work.torque_cost, absolute_work, 1e-9 * absolute_work);
  EXPECT_GT(by_work.torque_cost, by_work.positive_work);
  EXPECT_EQ(by_work.distance, by_torque.distance);
  EXPECT_EQ(by_work.positive_work, by_torque.positive_work);
  EXPECT_EQ(by_work.motors.torque_cost, by_torque.motors.torque_cost);  // each role's Ct share still in N m s

  config.torque_budget = 0.5 * by_work.torque_cost;
  const TrialResult spent = walk(config);
  EXPECT_EQ(spent.end, TrialEnd::kBudgetSpent);
  EXPECT_GE(spent.torque_cost, config.torque_budget);
  EXPECT_LT(spent.distance, by_work.distance);

  // Only the positive part: the budget is W⁺ itself, the same walk, less than the absolute work.
  config.torque_budget = 1e6;
  config.budget_counts_only_positive_work = true;
  const TrialResult by_positive = walk(config);
  EXPECT_NEAR(by_positive.torque_cost, by_positive.positive_work, 1e-9 * by_positive.positive_work);
  EXPECT_LT(by_positive.torque_cost, 0.9 * by_work.torque_cost);
  EXPECT_EQ(by_positive.distance, by_work.distance);
  EXPECT_NE(describe_rules(config, c.topology).find("positive-work budget"), std::string::npos);
  EXPECT_NE(rules_options(config, c.topology).find("--work-budget --positive-work-only --budget"), std::string::npos);

  // The motors' powers pooled before the positive part: the budget is the pooled W⁺, never more
  // than each joint's own (a braking joint pays for another's drive), the walk the same.
  config.budget_pools_motor_power = true;
  const TrialResult by_pooled = walk(config);
  EXPECT_NEAR(by_pooled.torque_cost, by_pooled.pooled_positive_work, 1e-9 * by_pooled.pooled_positive_work);
  EXPECT_LT(by_pooled.torque_cost, 0.95 * by_positive.torque_cost);
  EXPECT_EQ(by_pooled.positive_work, by_positive.positive_work);  // Cmt's W⁺ stays SPEC §7's
  EXPECT_EQ(by_pooled.distance, by_positive.distance);
  EXPECT_NE(describe_rules(config, c.topology).find("pooled positive-work budget"), std::string::npos);
  {
    TrialConfig unbounded = config;
    unbounded.torque_budget = std::numeric_limits<double>::infinity();
    EXPECT_EQ(describe_rules(unbounded, c.topology).rfind("no pooled positive-work budget", 0), 0u)
        << describe_rules(unbounded, c.topology);
  }
  EXPECT_NE(rules_options(config, c.topology).find("--positive-work-only --pooled-power --budget"), std::string::npos);
  // The limits in it add their positive powers: never a discount for the energy their stops absorb.
  config.limits_in_budget = true;
  const TrialResult by_pooled_with_limits = walk(config);
  EXPECT_GT(by_pooled_with_limits.torque_cost, by_pooled.torque_cost);
  EXPECT_EQ(by_pooled_with_limits.distance, by_pooled.distance);
}

// The rules as command-line options read back as the same numbers, bit for bit: a desktop
// run's recorded command makes the same run again.
TEST(Trial2D, RulesAsOptionsReadBackExactly) {
  EXPECT_EQ(round_trip_text(0.5), "0.5");
  EXPECT_EQ(round_trip_text(1100.0), "1100");
  for (const double v : {0.03, 1e-05, 3 * 0.05 * 0.01, 0.1 + 0.2, 1100.7, 1.0 / 3.0})
    EXPECT_EQ(std::stod(round_trip_text(v)), v) << round_trip_text(v);
  TrialConfig config;
  config.budget_counts_work = true;
  config.torque_budget = 1000.0 / 3.0;
  config.flight_tolerance = 0.1 + 0.2;
  const std::string options = rules_options(config, control::Topology::kFIL);
  const auto value_after = [&](const std::string& flag) {
    return std::stod(options.substr(options.find(flag) + flag.size()));
  };
  EXPECT_EQ(value_after("--budget "), config.torque_budget) << options;
  EXPECT_EQ(value_after("--flight-tolerance "), config.flight_tolerance) << options;
}

// Where the energy goes, for the shipped default walker on rough terrain for 4 s (a dozen
// steps): the motors do net positive work, at most their positive work; the limit stops and
// the ground's spring-dampers only take energy out (their springs hold a few joules at most),
// and the walker's mechanical energy changes by what they all did.
TEST(Trial2D, EnergyLedgerOfAWalkingTrial) {
  const control::Controller c =
      io::load_controller(std::string(WALKLAB_ASSET_DIR) + "/controllers/default.json");
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(2);
  TrialConfig config;
  config.max_time = 4.0;
  config.measure_contact_work = true;
  Trial2D trial(kParams, terrain, c, config);
  const State start = trial.state();
  trial.run();
  const TrialResult r = trial.result();
  ASSERT_FALSE(r.fell()) << to_string(r.fall_reason);
  ASSERT_GT(r.heel_strikes, 5);
  const EnergyLedger e = energy_ledger(kParams, start, trial.state(), r.motors, r.contact_work);
  for (int role = 0; role < kMotorRoles; ++role) {
    EXPECT_LE(r.motors.net_work[role], r.motors.positive_work[role] + 1e-9) << kMotorRoleNames[role];
    EXPECT_LT(r.motors.limit_work[role], 2.0) << kMotorRoleNames[role];
  }
  EXPECT_GT(e.motors, 0.25 * r.positive_work);  // walking on: the motors feed what is lost
  // Pooling the motors' powers before the negative part is dropped lets one joint's braking
  // pay for another's drive, so it lies between the motors' net work and their positive work,
  // strictly below the latter in a gait where some joint brakes while another drives.
  EXPECT_GE(r.pooled_positive_work, e.motors - 1e-9);
  EXPECT_LT(r.pooled_positive_work, 0.99 * r.positive_work);
  EXPECT_NEAR(r.cmt_pooled / r.cmt, r.pooled_positive_work / r.positive_work, 1e-12);
  EXPECT_LT(e.limits, 0.0);
  EXPECT_LT(e.contacts(), 0.0);
  // Over a dozen steps the walker keeps its energy within a fraction of the work done.
  EXPECT_LT(std::abs(e.end - e.start), 0.5 * e.motors);
  // The ground's work measured point by point is what the ledger leaves for it, to within the
  // integrator's energy error, and every point's landings lose energy.
  EXPECT_NEAR(e.ground, e.contacts(), 0.03 * std::abs(e.contacts())) << "ledger " << e.contacts();
  for (int point = 0; point < biped2d::kContactPoints; ++point)
    EXPECT_LT(r.contact_work[point], 0.0) << biped2d::kContactPointNames[point];
  // Both parts of it, along the ground under the point and along its normal, take energy out
  // at every point: the normal spring-damper as a foot lands, the tangential one and friction
  // as its speed along the ground is arrested (a spring still stretched at the end only makes
  // its part more negative).
  for (int point = 0; point < biped2d::kContactPoints; ++point) {
    const double tangential = r.contact_work_tangential[point];
    EXPECT_LT(tangential, 0.0) << biped2d::kContactPointNames[point];
    EXPECT_LT(r.contact_work[point] - tangential, 0.0) << biped2d::kContactPointNames[point];
  }

  // Where W⁺ went: every share takes some, and (a check of where_work_went's signs, since the
  // rest is the ledger's ground measure again) what none took is the walker's energy change.
  const WorkDestination w = where_work_went(r);
  EXPECT_NEAR(w.positive, r.positive_work, 1e-6 * r.positive_work);
  EXPECT_GT(w.ground_heels, 0.0);
  EXPECT_GT(w.ground_toes, 0.0);
  EXPECT_GT(w.motors_braking, 0.0);
  EXPECT_GT(w.limits, 0.0);
  EXPECT_NEAR(w.rest(), e.end - e.start, 0.03 * std::abs(e.contacts()));
}

TEST(Trial2D, FlightIsAFall) {
  State s = biped2d::standing_state(kParams, kFlat);
  s.q[biped2d::kHipY] += 0.3;
  const TrialResult r = run_from(s, standing_controller());
  EXPECT_EQ(r.fall_reason, FallReason::kFlight);
  EXPECT_EQ(r.integration_steps, 1);
}

// The diagnostic flight tolerance: a walker dropped from 0.3 m flies sqrt(2 * 0.3 / g) = 0.247 s.
// Tolerating 0.5 s it lands and stands; tolerating 0.1 s it falls 0.1 s into the flight.
TEST(Trial2D, FlightToleranceLetsAWalkerLandFromAShortDrop) {
  State s = biped2d::standing_state(kParams, kFlat);
  s.q[biped2d::kHipY] += 0.3;
  TrialConfig config;
  config.max_time = 1.0;
  config.flight_tolerance = 0.5;
  const TrialResult landed = run_from(s, standing_controller(), config);
  EXPECT_FALSE(landed.fell()) << to_string(landed.fall_reason);
  EXPECT_NEAR(landed.longest_flight, std::sqrt(2.0 * 0.3 / kParams.gravity), 0.005);

  config.flight_tolerance = 0.1;
  const TrialResult fell = run_from(s, standing_controller(), config);
  EXPECT_EQ(fell.fall_reason, FallReason::kFlight);
  EXPECT_NEAR(fell.time, 0.1, 1.5 * kParams.time_step);
  // 0.1 s is 500 steps of 0.2 ms: they pass, the 501st in flight falls.
  EXPECT_EQ(fell.integration_steps, std::lround(0.1 / kParams.time_step) + 1);
  EXPECT_NEAR(fell.longest_flight, fell.time, 1e-12);
}

// --max-collision-angle judges strikes: a walker dropped 0.3 m (flights tolerated) lands after
// 0.25 s in the air, falling straight down into its legs: a collision angle near 90°, a fall
// under a 60° rule (a trial from a given state has no strike exempt). Dropped 5 mm, it is back
// on the ground within 32 ms: no swing, no strike, no fall.
TEST(Trial2D, ACollisionAngleRuleJudgesStrikesNotBounces) {
  TrialConfig config;
  config.max_time = 0.6;
  config.flight_tolerance = 0.5;
  config.max_collision_angle = 60.0 * 3.14159265358979323846 / 180.0;
  State s = biped2d::standing_state(kParams, kFlat);
  s.q[biped2d::kHipY] += 0.3;
  const TrialResult dropped = run_from(s, standing_controller(), config);
  EXPECT_EQ(dropped.fall_reason, FallReason::kCollisionAngle);
  EXPECT_NEAR(dropped.time, std::sqrt(2.0 * 0.3 / kParams.gravity), 0.01);
  s.q[biped2d::kHipY] += 0.005 - 0.3;
  const TrialResult hopped = run_from(s, standing_controller(), config);
  EXPECT_FALSE(hopped.fell()) << to_string(hopped.fall_reason);
}

TEST(Trial2D, HipTooLowIsAFall) {
  // Deep squat: the feet on the ground, the hip 0.38 m above it (< 0.5 L = 0.464 m).
  State s;
  for (int leg = 0; leg < 2; ++leg) {
    s.q[biped2d::thigh_coordinate(leg)] = 1.2;
    s.q[biped2d::shank_coordinate(leg)] = -1.2;
  }
  s.q[biped2d::kHipY] = 2 * 0.43 * std::cos(1.2) + 0.068 - 0.002;
  const TrialResult r = run_from(s, in::make_controller(control::Topology::kLPD));
  EXPECT_EQ(r.fall_reason, FallReason::kHipTooLow);
}

TEST(Trial2D, KneeBelowTheTerrainIsAFall) {
  // Standing, with a ledge in front whose top is above the knees: the knee is in the ground.
  std::vector<double> heights(60, 0.0);
  for (std::size_t i = 51; i < heights.size(); ++i) heights[i] = 0.6;  // from x = 0.1 m on
  const terrain::Terrain2D ledge(-5.0, 0.1, heights);
  State s = biped2d::standing_state(kParams, kFlat);
  s.q[biped2d::kRightThighAngle] = 0.6;  // right knee forward, into the ledge
  const TrialResult r = run_from(s, standing_controller(), {}, ledge);
  EXPECT_EQ(r.fall_reason, FallReason::kBodyTouchesGround);
}

TEST(Trial2D, UpperBodyBeyondNinetyDegreesIsAFall) {
  State s = biped2d::standing_state(kParams, kFlat);
  s.q[biped2d::kBodyAngle] = -1.6;  // lean 1.6 rad forward
  const TrialResult r = run_from(s, standing_controller());
  EXPECT_EQ(r.fall_reason, FallReason::kBodyLean);
}

TEST(Trial2D, DivergenceIsAFallScoringNoMoreThanZero) {
  control::Controller c = standing_controller();
  c.networks[in::kStanceKneeNetwork].walk[in::kBias] = 1e12;
  c.networks[in::kStanceKneeNetwork].init[in::kBias] = 1e12;
  const TrialResult r = run_from(biped2d::standing_state(kParams, kFlat), c);
  EXPECT_EQ(r.fall_reason, FallReason::kDiverged);
  EXPECT_TRUE(std::isfinite(r.distance));
  EXPECT_LE(r.fitness, 0.0);
}

TEST(Trial2D, MotorWorkOfAKnownPowerTrace) {
  // τ = sin t, φ̇ = cos t over one period: ∫|τ| = 4, W⁺ = ∫ max(0, sin 2t / 2) = 1.
  double cost = 0.0, work = 0.0;
  const int n = 200000;
  const double h = 2 * M_PI / n;
  for (int i = 0; i < n; ++i) add_motor_work(std::sin((i + 0.5) * h), std::cos((i + 0.5) * h), h, cost, work);
  EXPECT_NEAR(cost, 4.0, 1e-6);
  EXPECT_NEAR(work, 1.0, 1e-6);
  EXPECT_NEAR(cost_of_transport(work, 70.0, 10.0, 2.0), 1.0 / 1400.0, 1e-12);
  EXPECT_EQ(cost_of_transport(5.0, 70.0, 10.0, -1.0), 0.0);
}

TEST(Trial2D, CalibrationLeavesTheTrajectoryUnchanged) {
  control::Controller c = standing_controller();
  TrialConfig config;
  config.max_time = 2.0;
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(4);
  const auto ranges = measure_input_ranges(kParams, terrain, c, config);
  ASSERT_TRUE(ranges.has_value());
  const control::Controller calibrated = control::renormalise(c, *ranges);
  EXPECT_NE(calibrated.normalisation.scale, c.normalisation.scale);
  Trial2D a(kParams, terrain, c, config), b(kParams, terrain, calibrated, config);
  a.run();
  b.run();
  EXPECT_LT((a.state().q - b.state().q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(a.result().torque_cost, b.result().torque_cost, 1e-6);
}

TEST(Evaluate, SameResultsOnOneAndTwoThreads) {
  EvaluationSpec spec;
  spec.trials = 6;
  spec.seed = 5;
  spec.config.max_time = 1.0;
  spec.threads = 1;
  const auto one = evaluate(kParams, standing_controller(), spec);
  spec.threads = 2;
  const auto two = evaluate(kParams, standing_controller(), spec);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].distance, two[i].distance);
    EXPECT_EQ(one[i].torque_cost, two[i].torque_cost);
  }
}

TEST(Evaluate, SummaryCountsFallsAndAveragesWalkedTrials) {
  std::vector<TrialResult> results(4);
  results[0].end = TrialEnd::kFell;
  results[0].distance = 1.0;
  results[0].cmt = 9.0;
  for (int i = 1; i < 4; ++i) {
    results[i].end = TrialEnd::kBudgetSpent;
    results[i].distance = 10.0 * i;
    results[i].cmt = 0.1 * i;
  }
  const EvaluationSummary s = summarise(results);
  EXPECT_EQ(s.falls, 1);
  EXPECT_DOUBLE_EQ(s.fall_percent, 25.0);
  EXPECT_DOUBLE_EQ(s.distance_mean, 61.0 / 4);
  EXPECT_NEAR(s.cmt_mean, 0.2, 1e-12);  // the fallen trial's 9.0 is left out
  EXPECT_NEAR(s.cmt_std, 0.1, 1e-12);
  // Table 4's Cmt takes the falls too, but not a fall within the start: the one at 1 m is out...
  EXPECT_EQ(s.cmt_all_trials, 3);
  EXPECT_NEAR(s.cmt_all_mean, 0.2, 1e-12);
  // ...and one that walked 5 m before it fell is in.
  results[0].distance = 5.0;
  const EvaluationSummary with_fall = summarise(results);
  EXPECT_EQ(with_fall.cmt_all_trials, 4);
  EXPECT_NEAR(with_fall.cmt_all_mean, (9.0 + 0.1 + 0.2 + 0.3) / 4, 1e-12);
  EXPECT_NEAR(with_fall.cmt_mean, 0.2, 1e-12);
}

// Where the positive work went, per metre, averaged as cmt_mean is, over the trials that did
// not fall: trial 1 put 30 J into 10 m (20 J lost in a heel, 2 of it tangential, 5 braking),
// trial 2 60 J into 40 m (20 J in a toe); trial 3 ran out of time where it stood and, having no
// cost per distance, is left out as its Cmt is; so is the fall. A mean of the ratios, not a
// ratio of sums.
TEST(Evaluate, SummaryAveragesWhereTheWorkWentPerMetre) {
  std::vector<TrialResult> results(4);
  results[0].end = TrialEnd::kFell;
  results[0].distance = 1.0;
  results[0].motors.positive_work[0] = 500.0;
  results[1].end = results[2].end = TrialEnd::kBudgetSpent;
  results[1].distance = 10.0;
  results[1].motors.positive_work[0] = 30.0;
  results[1].motors.net_work[0] = 25.0;
  results[1].contact_work[biped2d::kRightHeel] = -20.0;
  results[1].contact_work_tangential[biped2d::kRightHeel] = -2.0;
  results[2].distance = 40.0;
  results[2].motors.positive_work[1] = 60.0;
  results[2].motors.net_work[1] = 60.0;
  results[2].contact_work[biped2d::kLeftToe] = -20.0;
  results[3].end = TrialEnd::kTimeLimit;
  results[3].motors.positive_work[0] = 7.0;
  const EvaluationSummary s = summarise(results);
  EXPECT_EQ(s.walked(), 3);
  EXPECT_EQ(s.cmt_trials, 2);
  const WorkDestination& w = s.work_per_metre;
  EXPECT_NEAR(w.positive, (3.0 + 1.5) / 2, 1e-12);
  EXPECT_NEAR(w.ground_heels, 2.0 / 2, 1e-12);
  EXPECT_NEAR(w.ground_toes, 0.5 / 2, 1e-12);
  EXPECT_NEAR(w.ground_tangential, 0.2 / 2, 1e-12);
  EXPECT_NEAR(w.motors_braking, 0.5 / 2, 1e-12);
  EXPECT_NEAR(w.rest(), (0.5 + 1.0) / 2, 1e-12);
}

// Where and why walkers fall: counts by reason, the falls before 2 m (gait initiation), and
// the quartiles of the falls' distances, interpolated between order statistics.
TEST(Evaluate, SummaryTellsWhereAndWhyTrialsFell) {
  std::vector<TrialResult> results(6);
  const double fall_distances[] = {0.5, 1.5, 4.0, 8.0, 10.0};
  for (int i = 0; i < 5; ++i) {
    results[i].end = TrialEnd::kFell;
    results[i].fall_reason = i < 2 ? FallReason::kHipTooLow : FallReason::kBodyTouchesGround;
    results[i].distance = fall_distances[i];
  }
  results[5].end = TrialEnd::kBudgetSpent;
  results[5].distance = 0.1;  // did not fall: counts nowhere below
  const EvaluationSummary s = summarise(results);
  EXPECT_EQ(s.falls_by_reason[static_cast<int>(FallReason::kHipTooLow)], 2);
  EXPECT_EQ(s.falls_by_reason[static_cast<int>(FallReason::kBodyTouchesGround)], 3);
  EXPECT_EQ(s.falls_within_2m, 2);
  EXPECT_DOUBLE_EQ(s.fall_distance_quartiles[0], 1.5);
  EXPECT_DOUBLE_EQ(s.fall_distance_quartiles[1], 4.0);
  EXPECT_DOUBLE_EQ(s.fall_distance_quartiles[2], 8.0);

  results.resize(2);  // two falls: the quartiles interpolate between them
  const EvaluationSummary two = summarise(results);
  EXPECT_DOUBLE_EQ(two.fall_distance_quartiles[0], 0.75);
  EXPECT_DOUBLE_EQ(two.fall_distance_quartiles[1], 1.0);
  EXPECT_DOUBLE_EQ(two.fall_distance_quartiles[2], 1.25);
  EXPECT_EQ(summarise({}).fall_distance_quartiles[1], 0.0);

  results[0].longest_flight = 0.02;  // flights, fatal or not, are counted apart
  results[1].longest_flight = 0.05;
  const EvaluationSummary flights = summarise(results);
  EXPECT_EQ(flights.trials_with_flight, 2);
  EXPECT_DOUBLE_EQ(flights.longest_flight, 0.05);
}

}  // namespace
}  // namespace walklab::trial
