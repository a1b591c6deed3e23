// The walker on the ground: static equilibrium, friction, divergence (SPEC §1.4 to §1.6).
#include "biped2d/walker.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/biped2d_fixtures.hpp"

namespace walklab::biped2d {
namespace {

double total_normal_force(const State& s) {
  double sum = 0.0;
  for (const auto& c : s.contacts) sum += c.normal_force;
  return sum;
}

TEST(Walker, StandsOnFlatGroundCarryingItsWeight) {
  const Params p;
  const auto terrain = terrain::Terrain2D::flat();
  const State posture = standing_state(p, terrain);
  State s = posture;
  // The whole walker rocks slowly on its compliant heels and toes (about 0.6 Hz, decaying by half
  // each 1.6 s: the heel and toe dampers are its only damping); 10 s lets it settle.
  for (int i = 0; i < static_cast<int>(10.0 / p.time_step); ++i)
    ASSERT_EQ(step(p, terrain, testing::hold_posture(posture, s), s), StepStatus::kOk);
  const double weight = p.total_mass() * p.gravity;
  EXPECT_NEAR(total_normal_force(s), weight, 0.005 * weight);
  EXPECT_LT(s.qd.cwiseAbs().maxCoeff(), 1e-3) << "the walker should come to rest";
  for (const auto& c : s.contacts) EXPECT_TRUE(c.touching);
  EXPECT_NEAR(s.q[kHipX], posture.q[kHipX], 0.01);
}

// A uniform uphill slope of `degrees`, and the posture with both soles flat on it.
struct OnSlope {
  terrain::Terrain2D terrain;
  State posture;
};
OnSlope on_slope(const Params& p, double degrees) {
  const double grade = std::tan(degrees * M_PI / 180.0);
  std::vector<double> heights;
  for (int i = 0; i <= 200; ++i) heights.push_back(grade * (-10.0 + 0.1 * i));
  terrain::Terrain2D terrain(-10.0, 0.1, heights);
  State s = standing_state(p, terrain::Terrain2D::flat());
  const double angle = degrees * M_PI / 180.0;
  // Gravity stays vertical: keep the body over the feet, turn the soles onto the slope.
  for (int leg = 0; leg < 2; ++leg) s.q[foot_coordinate(leg)] = angle;
  const Kinematics kin = compute_kinematics(p, s.q);
  double lift = -1e9;
  for (int point = 0; point < kContactPoints; ++point) {
    const Vec2 c = kin.contact_point(point);
    lift = std::max(lift, terrain.height(c.x()) - c.y());
  }
  s.q[kHipY] += lift - 0.0034;
  return {terrain, s};
}

double slide_after(const Params& p, double degrees, double seconds) {
  const OnSlope slope = on_slope(p, degrees);
  State s = slope.posture;
  for (int i = 0; i < static_cast<int>(seconds / p.time_step); ++i)
    EXPECT_EQ(step(p, slope.terrain, testing::hold_posture(slope.posture, s), s), StepStatus::kOk);
  return s.q[kHipX] - slope.posture.q[kHipX];
}

TEST(Walker, HeldPostureSticksOnTenDegreeSlope) {
  const Params p;  // μs = 1.2 > tan 10°
  EXPECT_LT(std::abs(slide_after(p, 10.0, 1.0)), 0.005);
}

TEST(Walker, HeldPostureSlidesDownTenDegreeSlopeWithLowFriction) {
  Params p;
  p.contact.static_friction = 0.12;  // below tan 10° = 0.176
  p.contact.kinetic_friction = 0.10;
  EXPECT_LT(slide_after(p, 10.0, 1.0), -0.05);
}

// In the air, with no torques, every segment falls alike in uniform gravity and the angles stay:
// the hip's height after n steps is each integrator's sum of g h² k, k = 1..n (semi-implicit
// Euler moves with the new velocity) or k = 0..n-1 (explicit Euler with the old).
TEST(Walker, FreeFallFollowsEachIntegratorsDiscreteParabola) {
  const auto terrain = terrain::Terrain2D::flat();
  for (Integrator integrator : {Integrator::kSemiImplicitEuler, Integrator::kExplicitEuler}) {
    Params p;
    p.integrator = integrator;
    State s = standing_state(p, terrain);
    s.q[kHipY] += 1.0;
    settle_contacts(p, terrain, s);
    const State start = s;
    const int n = 1000;
    for (int i = 0; i < n; ++i) ASSERT_EQ(step(p, terrain, MotorCommand{}, s), StepStatus::kOk);
    const double h = p.time_step;
    const double steps_of_velocity = integrator == Integrator::kSemiImplicitEuler ? n * (n + 1) / 2.0 : n * (n - 1) / 2.0;
    EXPECT_NEAR(start.q[kHipY] - s.q[kHipY], p.gravity * h * h * steps_of_velocity, 1e-9);
    EXPECT_NEAR(s.qd[kHipY], -p.gravity * h * n, 1e-9);
    for (int i = kBodyAngle; i < kCoordinates; ++i) EXPECT_NEAR(s.q[i], start.q[i], 1e-9) << i;
  }
}

// SPEC §1.5: the heel and toe dampers sit at explicit Euler's stability limit. Held in its
// posture on flat ground, the walker rests under WalkLab's semi-implicit step and its feet
// chatter, leaving the ground again and again, under the paper's words read literally. The
// ankles are held softly (300 N m/rad, 10 N m s/rad): an explicit ankle damper of the usual
// 300 N m s/rad would make the foot diverge instead (MotorCommand).
TEST(Walker, ExplicitEulerMakesAStandingWalkersFeetChatter) {
  const auto terrain = terrain::Terrain2D::flat();
  auto touchdowns_after_settling = [&](Integrator integrator) {
    Params p;
    p.integrator = integrator;
    const State posture = standing_state(p, terrain);
    State s = posture;
    int touchdowns = 0;
    for (int i = 0; i < static_cast<int>(2.0 / p.time_step); ++i) {
      const State before = s;
      if (step(p, terrain, testing::hold_posture(posture, s, 2000.0, 40.0, 300.0, 10.0), s) != StepStatus::kOk) {
        ADD_FAILURE() << "diverged at " << s.time << " s";
        return -1;
      }
      if (s.time < 0.5) continue;
      for (int point = 0; point < kContactPoints; ++point)
        touchdowns += !before.contacts[point].touching && s.contacts[point].touching;
    }
    return touchdowns;
  };
  EXPECT_EQ(touchdowns_after_settling(Integrator::kSemiImplicitEuler), 0);
  EXPECT_GT(touchdowns_after_settling(Integrator::kExplicitEuler), 100);
}

// A step reports the rates that moved the coordinates, the ones a trial counts work at: the
// new under semi-implicit Euler, the old under explicit (so W⁺ is τ Δφ under either).
TEST(Walker, DisplacementRatesAreTheCoordinatesChangeOverTheStep) {
  Rng rng(27);
  const auto terrain = terrain::Terrain2D::flat();
  for (Integrator integrator : {Integrator::kSemiImplicitEuler, Integrator::kExplicitEuler}) {
    Params p;
    p.integrator = integrator;
    State s = testing::random_state(rng);
    s.q[kHipY] = 0.93;  // a foot or two on the ground
    settle_contacts(p, terrain, s);
    MotorCommand command;
    command.torque.knee = {20.0, -15.0};
    command.damping.ankle = {5.0, 5.0};
    StepInfo info;
    const State before = s;
    ASSERT_EQ(step(p, terrain, command, s, nullptr, &info), StepStatus::kOk);
    const Vec9 moved = (s.q - before.q) / p.time_step;
    EXPECT_LT((info.displacement_rates - moved).cwiseAbs().maxCoeff(), 1e-9);
    const Vec9& expected = integrator == Integrator::kSemiImplicitEuler ? s.qd : before.qd;
    EXPECT_EQ(info.displacement_rates, expected);
  }
}

TEST(Walker, DivergenceIsReportedAndLeavesTheStateFinite) {
  const Params p;
  const auto terrain = terrain::Terrain2D::flat();
  State s = standing_state(p, terrain);
  MotorCommand huge;
  huge.torque.knee[kRight] = 1e9;
  const State before = s;
  EXPECT_EQ(step(p, terrain, huge, s), StepStatus::kDiverged);
  EXPECT_TRUE(s.q.allFinite());
  EXPECT_EQ(s.q, before.q);
}

TEST(Walker, JointLimitPushesBackOnlyWhenViolated) {
  const Params p;
  State s;
  s.q[kRightShankAngle] = 0.1;  // knee hyperextended by 0.1 rad
  const JointValues limits = limit_torques(p, s);
  EXPECT_NEAR(limits.knee[kRight], -p.knee_limit.stiffness * 0.1, 1e-12);
  EXPECT_EQ(limits.knee[kLeft], 0.0);
  EXPECT_EQ(limits.hip[kRight], 0.0);
}

TEST(Walker, PointForceDoesTheVirtualWorkOfItsPoint) {
  const Params p;
  Rng rng(21);
  const State s = testing::random_state(rng);
  for (int segment : {int{kBodyAngle}, int{kRightThighAngle}, int{kLeftShankAngle}, int{kRightFootAngle}}) {
    // A point fixed to the segment: its velocity by finite differences of its position.
    auto attached = [&](const Vec9& q) {
      const Kinematics k = compute_kinematics(p, q);
      const double a = q[segment];
      const Vec2 local(0.03, -0.05);
      const Vec2 turned(local.x() * std::cos(a) - local.y() * std::sin(a), local.x() * std::sin(a) + local.y() * std::cos(a));
      const int leg = segment >= kLeftThighAngle ? kLeft : kRight;
      const Vec2 base = segment == kBodyAngle ? k.hip
                        : segment == thigh_coordinate(leg) ? k.hip
                        : segment == shank_coordinate(leg) ? k.knee(leg) : k.ankle(leg);
      return Vec2(base + turned);
    };
    const double eps = 1e-7;
    const Vec2 velocity = (attached(s.q + eps * s.qd) - attached(s.q - eps * s.qd)) / (2 * eps);
    const Vec2 force(40.0, -25.0);
    const Vec9 generalised = point_force_generalised(p, s.q, segment, attached(s.q), force);
    EXPECT_NEAR(generalised.dot(s.qd), force.dot(velocity), 1e-5) << "segment " << segment;
  }
}

}  // namespace
}  // namespace walklab::biped2d
