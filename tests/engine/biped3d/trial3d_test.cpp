// The 3D fitness trial (paper §2.7.2, SPEC §5): determinism, threads, fall rules, the model file.
#include "trial/trial3d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "control/biped3d_inputs.hpp"
#include "core/random.hpp"
#include "io/biped3d_json.hpp"
#include "io/controller_json.hpp"
#include "support/allocation_counter.hpp"
#include "trial/evaluate.hpp"

namespace walklab::trial {
namespace {

namespace in = control::biped3d_inputs;

// PD on every joint towards a rough walking posture, with the adduction network reading the
// torso roll: it takes a few steps from the initial state and then falls, which exercises
// contacts, stance changes and the fall rules within about a second of simulated time.
control::Controller stepping_controller() {
  control::Controller c = in::make_controller(control::Topology::kSIL);
  const double kp[] = {40, 15, 40, 5, 20, 2, 40}, kd[] = {2, 0.5, 1.5, 0.3, 0.5, 0.05, 2};
  const double set[] = {0.1, 0.5, 0.0, -0.5, -0.2, 0.3, 0.0};
  for (int n = 0; n < in::kNetworkCount; ++n) in::set_pd(c, n, kp[n], kd[n], set[n]);
  c.networks[in::kHipAdductionNetwork].walk[in::kBodyRollAngle] = 1.0;
  return c;
}

const biped3d::Params& model() {
  static const biped3d::Params p =
      io::load_biped3d_params(std::filesystem::path(WALKLAB_ASSET_DIR) / "models/biped3d.json");
  return p;
}

bool same(const TrialResult& a, const TrialResult& b) {
  return a.distance == b.distance && a.time == b.time && a.torque_cost == b.torque_cost &&
         a.positive_work == b.positive_work && a.fall_reason == b.fall_reason &&
         a.integration_steps == b.integration_steps && a.heel_strikes == b.heel_strikes;
}

TEST(Trial3D, BundledModelFileIsTheDefaultModel) {
  const biped3d::Params defaults;
  const biped3d::Params& file = model();
  EXPECT_DOUBLE_EQ(file.total_mass(), defaults.total_mass());
  EXPECT_DOUBLE_EQ(file.leg_length(), defaults.leg_length());
  EXPECT_DOUBLE_EQ(file.contact.erp(0.001), defaults.contact.erp(0.001));
  EXPECT_NEAR(file.contact.erp(0.001), 0.0196, 1e-4);  // SPEC §3
  EXPECT_NEAR(file.contact.cfm(0.001), 3.92e-4, 1e-6);
  EXPECT_EQ(file.initial_state.q, defaults.initial_state.q);
  EXPECT_EQ(file.initial_state.qd, defaults.initial_state.qd);
}

// Paper §2.6: the fixed mid-swing start has the swing foot in the air, the stance foot down and the
// inter-leg angle increasing.
TEST(Trial3D, StartsMidSwing) {
  const terrain::Terrain3D terrain = make_trial_terrain_3d(1, 0.002);
  Trial3D trial(model(), terrain, stepping_controller(), default_trial_config_3d());
  const biped3d::Sensors& s = trial.sensors();
  EXPECT_EQ(trial.stance(), biped3d::kRight);
  EXPECT_TRUE(s.foot_touching(biped3d::kRight));
  EXPECT_FALSE(s.foot_touching(biped3d::kLeft));
  const auto x = in::read_inputs(s, trial.stance());
  EXPECT_GT(x[in::kInterLegRate], 0.5);
  EXPECT_GT(x[in::kInterLegAngle], 0.0);
}

TEST(Trial3D, SameSeedSameTrial) {
  const TrialResult a =
      run_trial_3d(model(), stepping_controller(), default_trial_config_3d(), 5, 0.01);
  const TrialResult b =
      run_trial_3d(model(), stepping_controller(), default_trial_config_3d(), 5, 0.01);
  EXPECT_TRUE(same(a, b));
  EXPECT_GT(a.integration_steps, 300);
  EXPECT_GT(a.torque_cost, 0.0);
  EXPECT_TRUE(std::isfinite(a.distance));
}

// DESIGN.md: each World owns its ODE threading object, so trials run in parallel threads; the
// results equal the serial ones whatever the thread count.
TEST(Trial3D, TwoThreadsGiveTheSerialResults) {
  EvaluationSpec spec;
  spec.trials = 6;
  spec.seed = 11;
  spec.roughness = 0.01;
  spec.config = default_trial_config_3d();
  const control::Controller c = stepping_controller();
  Trial3DBatchRunner serial(model(), 1), parallel(model(), 2);
  const auto one = serial.run({}, evaluation_batch(c, spec));
  const auto two = parallel.run({}, evaluation_batch(c, spec));
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_TRUE(same(one[i], two[i])) << i;
    EXPECT_TRUE(same(
        one[i], run_trial_3d(model(), c, spec.config, derive_seed(spec.seed, i), spec.roughness)))
        << i;
  }
}

TEST(Trial3D, DoingNothingFallsWithAReason) {
  const control::Controller idle = in::make_controller(control::Topology::kSIL);
  const TrialResult r = run_trial_3d(model(), idle, default_trial_config_3d(), 2, 0.002);
  EXPECT_TRUE(r.fell());
  EXPECT_NE(r.fall_reason, FallReason::kDiverged);
  EXPECT_LT(r.time, 3.0);
  EXPECT_EQ(r.torque_cost, 0.0);
}

TEST(Trial3D, NegativeDampingDivergesAndScoresNoMoreThanZero) {
  control::Controller c = stepping_controller();
  for (int n = 0; n < in::kNetworkCount; ++n)
    c.networks[n].walk[in::kLocalRate[n]] = 1e5;  // huge negative damping
  const TrialResult r = run_trial_3d(model(), c, default_trial_config_3d(), 2, 0.002);
  EXPECT_TRUE(r.fell());
  EXPECT_LE(r.fitness, 0.0);
}

TEST(Trial3D, TorqueBudgetEndsTheTrialWithoutAFall) {
  TrialConfig config = default_trial_config_3d();
  config.torque_budget = 2.0;
  const TrialResult r = run_trial_3d(model(), stepping_controller(), config, 2, 0.002);
  EXPECT_EQ(r.end, TrialEnd::kBudgetSpent);
  EXPECT_GE(r.torque_cost, 2.0);
}

// The per-motor breakdown (simulate --json's "motors"): seven roles whose torque cost and
// positive work add up to the trial's, both legs seen as stance and as swing.
TEST(Trial3D, MotorRolesAddUpToTheTrialsCost) {
  const TrialResult r = run_trial_3d(model(), stepping_controller(), default_trial_config_3d(), 2, 0.002);
  ASSERT_EQ(r.motors.roles, kMotorRoles);
  ASSERT_GT(r.heel_strikes, 0);
  double torque_cost = 0.0, positive_work = 0.0;
  for (int role = 0; role < r.motors.roles; ++role) {
    torque_cost += r.motors.torque_cost[role];
    positive_work += r.motors.positive_work[role];
    EXPECT_LE(r.motors.net_work[role], r.motors.positive_work[role] + 1e-12) << kMotorRoleNames[role];
    EXPECT_GT(r.motors.torque_cost[role], 0.0) << kMotorRoleNames[role];
  }
  EXPECT_NEAR(torque_cost, r.torque_cost, 1e-9 * r.torque_cost);
  EXPECT_NEAR(positive_work, r.positive_work, 1e-9 * r.positive_work);
  // The motors' powers pooled before the negative part is dropped: between their net and their
  // positive work.
  double net_work = 0.0;
  for (int role = 0; role < r.motors.roles; ++role) net_work += r.motors.net_work[role];
  EXPECT_GE(r.pooled_positive_work, net_work - 1e-9);
  EXPECT_LE(r.pooled_positive_work, r.positive_work + 1e-9);
  EXPECT_GT(r.pooled_positive_work, 0.0);
}

// The 3D energy ledger closes: the walker's energy change less the motors', limits' and passive
// elements' work, with the step's own loss added back, is what the ground did, and it matches
// the ground's work measured sphere by sphere. Without the step's loss (about 2.5 times the
// ground's at 1 ms) the two would not come near each other.
TEST(Trial3D, EnergyLedgerMatchesTheGroundsMeasuredWork) {
  const control::Controller walker =
      io::load_controller(std::filesystem::path(WALKLAB_ASSET_DIR) / "controllers/3d-sil.json");
  TrialConfig config = default_trial_config_3d();
  config.max_time = 4.0;
  config.measure_contact_work = true;
  const terrain::Terrain3D terrain = make_trial_terrain_3d(3, 0.002);
  Trial3D trial(model(), terrain, walker, config);
  trial.run();
  ASSERT_FALSE(trial.result().fell());
  const EnergyLedger e = trial.energy_ledger();
  EXPECT_LT(e.ground, -5.0);  // the ground takes energy out of walking
  EXPECT_GT(e.integrator, 0.0);
  EXPECT_NEAR(e.contacts(), e.ground, 0.06 * std::abs(e.ground))
      << "motors " << e.motors << ", limits " << e.limits << ", passive " << e.passive
      << ", step loss " << e.integrator;
  double by_sphere = 0.0;
  for (double w : trial.contact_work()) by_sphere += w;
  EXPECT_DOUBLE_EQ(by_sphere, e.ground);

  // Measuring only watches: the same walk without it (as in evolution), and no ground numbers.
  config.measure_contact_work = false;
  Trial3D unmeasured(model(), terrain, walker, config);
  unmeasured.run();
  EXPECT_TRUE(same(unmeasured.result(), trial.result()));
  EXPECT_EQ(unmeasured.energy_ledger().ground, 0.0);
}

// DESIGN.md, guard the hot path: WalkLab's side of a 3D step allocates nothing. ODE allocates
// inside dWorldStep and for contact joints on its own (from its arenas; counted here only if
// it uses operator new, which the first steps warm up).
TEST(Trial3D, StepAllocatesNothingOnOurSide) {
  if (!testing::counting_enabled()) GTEST_SKIP() << "allocation counting is off under sanitizers";
  const terrain::Terrain3D terrain = make_trial_terrain_3d(1, 0.002);
  Trial3D trial(model(), terrain, stepping_controller(), default_trial_config_3d());
  for (int i = 0; i < 50; ++i) trial.step();
  testing::reset_allocation_count();
  for (int i = 0; i < 200 && !trial.finished(); ++i) trial.step();
  EXPECT_EQ(testing::allocation_count(), 0u);
}

// The model and controller are mirror-symmetric (state.hpp, biped3d_inputs.hpp): started from the
// mirror image of a state, the walker moves as the mirror image of the first, stance feet swapped.
TEST(Trial3D, MirrorImageStartWalksTheMirrorImage) {
  using namespace biped3d;
  const terrain::Terrain3D flat = terrain::Terrain3D::flat();
  State s = place_on_ground(model(), flat, model().initial_state);
  s.q[kTorsoRoll] = 0.05;
  s.q[kRightAnkleRoll] = -0.05;
  s.qd[kHipY] = 0.1;
  s.qd[kTorsoYaw] = 0.2;
  State m = s;
  for (int k : {kHipY, kTorsoRoll, kTorsoYaw}) {
    m.q[k] = -s.q[k];
    m.qd[k] = -s.qd[k];
  }
  for (int leg = 0; leg < 2; ++leg) {
    for (int k : {hip_coordinate(leg), knee_coordinate(leg), ankle_coordinate(leg)}) {
      m.q[k] = s.q[k + (leg == kRight ? 4 : -4)];
      m.qd[k] = s.qd[k + (leg == kRight ? 4 : -4)];
    }
    m.q[ankle_roll_coordinate(leg)] = -s.q[ankle_roll_coordinate(1 - leg)];
    m.qd[ankle_roll_coordinate(leg)] = -s.qd[ankle_roll_coordinate(1 - leg)];
  }
  Trial3D a(model(), flat, stepping_controller(), default_trial_config_3d(), s);
  Trial3D b(model(), flat, stepping_controller(), default_trial_config_3d(), m);
  for (int i = 0; i < 400 && !a.finished(); ++i) {
    a.step();
    b.step();
  }
  const Sensors &x = a.sensors(), &y = b.sensors();
  EXPECT_GT(x.time, 0.3);
  EXPECT_EQ(a.stance(), 1 - b.stance());
  EXPECT_NEAR(x.q[kHipX], y.q[kHipX], 1e-6);
  EXPECT_NEAR(x.q[kHipY], -y.q[kHipY], 1e-6);
  EXPECT_NEAR(x.q[kTorsoRoll], -y.q[kTorsoRoll], 1e-6);
  EXPECT_NEAR(x.q[kTorsoYaw], -y.q[kTorsoYaw], 1e-6);
  EXPECT_NEAR(x.q[kHipAdduction], y.q[kHipAdduction], 1e-6);
  EXPECT_NEAR(x.q[kRightKnee], y.q[kLeftKnee], 1e-6);
  EXPECT_NEAR(x.q[kRightAnkleRoll], -y.q[kLeftAnkleRoll], 1e-6);
  EXPECT_NEAR(x.q[kLeftHip], y.q[kRightHip], 1e-6);
}

// The scene for a renderer: nine shapes where the walker is, eight contact spheres, the terrain.
TEST(Trial3D, SnapshotDescribesTheWalker) {
  const terrain::Terrain3D terrain = make_trial_terrain_3d(1, 0.002);
  Trial3D trial(model(), terrain, stepping_controller(), default_trial_config_3d());
  for (int i = 0; i < 100; ++i) trial.step();
  const biped3d::Scene3D scene = snapshot(trial);
  const biped3d::Sensors& s = trial.sensors();
  ASSERT_EQ(scene.shapes.size(), 9u);
  EXPECT_EQ(scene.shapes[0].name, "torso");
  EXPECT_EQ(scene.shapes[4].name, "right_foot");
  EXPECT_LT(
      (scene.hip - biped3d::Vec3(s.q[biped3d::kHipX], s.q[biped3d::kHipY], s.q[biped3d::kHipZ]))
          .norm(),
      1e-12);
  // The torso box's bottom face holds the hip axis; the thigh capsule spans hip to knee.
  const biped3d::SceneShape& torso = scene.shapes[0];
  EXPECT_LT((torso.centre - torso.rotation * biped3d::Vec3(0, 0, 0.2) - scene.hip).norm(), 1e-9);
  EXPECT_LT((scene.shapes[2].centre - 0.5 * (s.hip[0] + s.knee[0])).norm(), 1e-9);
  int touching = 0;
  for (const auto& c : scene.contacts) touching += c.touching;
  EXPECT_GT(touching, 0);
  EXPECT_GT(scene.terrain.nx, 10);
  EXPECT_EQ(scene.terrain.heights.size(),
            static_cast<std::size_t>(scene.terrain.nx * scene.terrain.ny));
  EXPECT_EQ(scene.status,
            trial.finished() ? "fell: " + describe(trial.result().fall_reason) : "walking");
}

}  // namespace
}  // namespace walklab::trial
