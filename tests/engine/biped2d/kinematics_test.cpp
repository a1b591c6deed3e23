// The TMT building blocks against finite differences of x(q) (SPEC §1.3).
#include "biped2d/kinematics.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "biped2d/dynamics.hpp"
#include "biped2d/walker.hpp"
#include "terrain/terrain2d.hpp"
#include "support/biped2d_fixtures.hpp"

namespace walklab::biped2d {
namespace {

using Mat21x9 = Eigen::Matrix<double, 21, 9>;

// T = ∂x/∂q by central differences.
Mat21x9 numeric_t(const Params& p, const Vec9& q, double eps = 1e-6) {
  Mat21x9 t;
  for (int i = 0; i < kCoordinates; ++i) {
    Vec9 plus = q, minus = q;
    plus[i] += eps;
    minus[i] -= eps;
    t.col(i) = (segment_com_coordinates(p, plus) - segment_com_coordinates(p, minus)) / (2 * eps);
  }
  return t;
}

Eigen::Matrix<double, 21, 21> segment_masses(const Params& p) {
  Eigen::Matrix<double, 21, 1> d;
  d.segment<3>(0) << p.body.mass, p.body.mass, p.body.inertia;
  for (int leg = 0; leg < 2; ++leg) {
    d.segment<3>(3 + 9 * leg) << p.thigh.mass, p.thigh.mass, p.thigh.inertia;
    d.segment<3>(6 + 9 * leg) << p.shank.mass, p.shank.mass, p.shank.inertia;
    d.segment<3>(9 + 9 * leg) << p.foot.mass, p.foot.mass, p.foot.inertia;
  }
  return d.asDiagonal();
}

double relative_error(const auto& a, const auto& b) { return (a - b).norm() / b.norm(); }

TEST(Kinematics, MassMatrixIsTtransposeMTFromFiniteDifferences) {
  const Params p;
  Rng rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = testing::random_state(rng);
    const Mat21x9 t = numeric_t(p, s.q);
    const Mat9 expected = t.transpose() * segment_masses(p) * t;
    const Mat9 analytic = compute_mass_matrix(p, compute_kinematics(p, s.q)).dense();
    EXPECT_LT(relative_error(analytic, expected), 1e-6) << "state " << trial;
  }
}

TEST(Kinematics, ConvectiveTermMatchesFiniteDifferences) {
  Params p;
  p.gravity = 0.0;
  Rng rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = testing::random_state(rng);
    // g = (∂(T q̇)/∂q) q̇ is the second derivative of x(q + ε q̇) in ε at ε = 0.
    const double eps = 1e-4;
    const Eigen::Matrix<double, 21, 1> g = (segment_com_coordinates(p, s.q + eps * s.qd) -
                                            2.0 * segment_com_coordinates(p, s.q) +
                                            segment_com_coordinates(p, s.q - eps * s.qd)) / (eps * eps);
    const Vec9 expected = -numeric_t(p, s.q).transpose() * segment_masses(p) * g;
    const Vec9 analytic = gravity_and_convective_forces(p, compute_kinematics(p, s.q), s.qd);
    EXPECT_LT(relative_error(analytic, expected), 1e-6) << "state " << trial;
  }
}

TEST(Kinematics, GravityForceIsMinusGradientOfPotentialEnergy) {
  const Params p;
  Rng rng(3);
  const State s = testing::random_state(rng);
  Vec9 gradient;
  for (int i = 0; i < kCoordinates; ++i) {
    Vec9 plus = s.q, minus = s.q;
    plus[i] += 1e-6;
    minus[i] -= 1e-6;
    gradient[i] = (potential_energy(p, plus) - potential_energy(p, minus)) / 2e-6;
  }
  const Vec9 analytic = gravity_and_convective_forces(p, compute_kinematics(p, s.q), Vec9::Zero());
  EXPECT_LT(relative_error(analytic, -gradient), 1e-6);
}

TEST(Kinematics, ContactPointVelocityAndJacobianMatchFiniteDifferences) {
  const Params p;
  Rng rng(4);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = testing::random_state(rng);
    const Kinematics kin = compute_kinematics(p, s.q);
    for (int point = 0; point < kContactPoints; ++point) {
      const double eps = 1e-6;
      const Vec2 expected = (compute_kinematics(p, s.q + eps * s.qd).contact_point(point) -
                             compute_kinematics(p, s.q - eps * s.qd).contact_point(point)) / (2 * eps);
      EXPECT_LT(relative_error(kin.contact_point_velocity(point, s.qd), expected), 1e-6);
      // Virtual work: J_cᵀ F · q̇ = F · v.
      const Vec2 force(rng.uniform(-100, 100), rng.uniform(0, 500));
      Vec9 generalised = Vec9::Zero();
      kin.add_contact_point_force(point, force, generalised);
      EXPECT_NEAR(generalised.dot(s.qd), force.dot(expected), 1e-5 * force.norm());
    }
  }
}

TEST(Kinematics, StraightStandingLegReachesLegLength) {
  const Params p;
  const Vec9 q = Vec9::Zero();
  const Kinematics kin = compute_kinematics(p, q);
  EXPECT_NEAR(-kin.contact_point(kRightHeel).y(), p.leg_length(), 1e-12);
  EXPECT_NEAR(p.leg_length(), 0.928, 1e-12);
  EXPECT_NEAR(kin.contact_point(kLeftToe).x() - kin.contact_point(kLeftHeel).x(), 0.21, 1e-12);
  EXPECT_NEAR(p.foot.com().norm(), 0.057, 0.001);  // Table 1
  EXPECT_NEAR(p.total_mass(), 70.06, 1e-9);
}

TEST(Kinematics, CentreOfMassAndItsVelocityAreTheMassWeightedSegments) {
  const Params p;
  const double masses[] = {p.body.mass, p.thigh.mass, p.shank.mass, p.foot.mass, p.thigh.mass, p.shank.mass, p.foot.mass};
  Rng rng(21);
  for (int trial = 0; trial < 5; ++trial) {
    const State s = testing::random_state(rng);
    auto weighted = [&](const Vec9& q) {
      const Vec21 x = segment_com_coordinates(p, q);
      Vec2 sum = Vec2::Zero();
      for (int j = 0; j < 7; ++j) sum += masses[j] * x.segment<2>(3 * j);
      return Vec2(sum / p.total_mass());
    };
    const Kinematics kin = compute_kinematics(p, s.q);
    EXPECT_LT((centre_of_mass(p, kin) - weighted(s.q)).norm(), 1e-12);
    const double eps = 1e-7;
    const Vec2 numeric = (weighted(s.q + eps * s.qd) - weighted(s.q - eps * s.qd)) / (2 * eps);
    EXPECT_LT(relative_error(centre_of_mass_velocity(p, kin, s.qd), numeric), 1e-6);
  }
}

TEST(Kinematics, CentreOfMassFallsFreelyInFlight) {
  // In the air only gravity acts on the whole walker, whatever its joints do: the centre of mass
  // keeps its horizontal velocity and gains g t downwards.
  const Params p = testing::without_limits(Params{});
  const terrain::Terrain2D far_below(-100.0, 1.0, {-1000.0, -1000.0});
  Rng rng(22);
  State s = testing::random_state(rng);
  const Vec2 start = centre_of_mass_velocity(p, compute_kinematics(p, s.q), s.qd);
  MotorCommand torques;
  torques.torque.at(0, kRight) = 30.0;
  torques.torque.at(1, kLeft) = -20.0;
  const int steps = 2500;  // 0.5 s
  for (int i = 0; i < steps; ++i) ASSERT_EQ(step(p, far_below, torques, s), StepStatus::kOk);
  const Vec2 end = centre_of_mass_velocity(p, compute_kinematics(p, s.q), s.qd);
  // Within the first-order integrator's drift (2e-3 m/s here; gravity adds 4.9 m/s).
  EXPECT_NEAR(end.x(), start.x(), 5e-3);
  EXPECT_NEAR(end.y(), start.y() - p.gravity * steps * p.time_step, 5e-3);
}

// The collision angle of a touchdown: the centre of mass's velocity against the perpendicular to
// the line from the touching point (the heel, unless only the toe touches) to the centre of mass.
TEST(Kinematics, StrikeGeometryMeasuresTheApproachIntoTheLeg) {
  const Params p;
  State s = standing_state(p, terrain::Terrain2D(-5.0, 0.1, std::vector<double>(100, 0.0)));
  s.q[kRightThighAngle] = 0.4;  // the right foot ahead, its heel down
  s.q[kRightShankAngle] = 0.4;
  for (ContactMemory& c : s.contacts) c.touching = false;
  s.contacts[kRightHeel].touching = true;
  const Kinematics kin = compute_kinematics(p, s.q);
  const Vec2 leg = (centre_of_mass(p, kin) - kin.contact_point(kRightHeel)).normalized();
  ASSERT_LT(leg.x(), -0.2);  // the leg leans back from the heel to the centre of mass
  auto moving = [&](const Vec2& v) {
    State m = s;
    m.qd.setZero();
    m.qd[kHipX] = v.x();  // the whole walker translating: its centre of mass moves so
    m.qd[kHipY] = v.y();
    return strike_geometry(p, kin, m, kRight);
  };
  // Along the perpendicular: no approach, no loss. Straight into the leg: π/2. Away: -π/2.
  const StrikeGeometry tangent = moving(1.3 * perp(leg) * (perp(leg).x() > 0.0 ? 1.0 : -1.0));
  EXPECT_NEAR(tangent.approach, 0.0, 1e-12);
  EXPECT_NEAR(tangent.collision_angle, 0.0, 1e-9);
  EXPECT_NEAR(moving(-1.0 * leg).collision_angle, std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(moving(0.5 * leg).collision_angle, -std::numbers::pi / 2, 1e-6);
  // Level at 1.2 m/s onto a leg leaning back by β from the vertical: the angle is β.
  const double beta = std::atan2(-leg.x(), leg.y());
  const StrikeGeometry level = moving({1.2, 0.0});
  EXPECT_NEAR(level.collision_angle, beta, 1e-9);
  EXPECT_NEAR(level.approach, -1.2 * std::sin(beta), 1e-9);
  // Only the toe touching: the line starts at the toe, and the angle is another.
  s.contacts[kRightHeel].touching = false;
  s.contacts[kRightToe].touching = true;
  EXPECT_GT(std::abs(moving({1.2, 0.0}).collision_angle - beta), 0.01);
}

}  // namespace
}  // namespace walklab::biped2d
