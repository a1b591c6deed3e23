// Conservation laws of the free walker and the structured solve (SPEC §1.3, §1.5).
#include "biped2d/dynamics.hpp"

#include "biped2d/joints.hpp"
#include "biped2d/walker.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "support/biped2d_fixtures.hpp"

namespace walklab::biped2d {
namespace {

TEST(Dynamics, StructuredSolveEqualsDenseCholesky) {
  const Params p;
  Rng rng(10);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = testing::random_state(rng);
    const MassMatrix m = compute_mass_matrix(p, compute_kinematics(p, s.q));
    Vec9 rhs;
    for (int i = 0; i < kCoordinates; ++i) rhs[i] = rng.uniform(-500, 500);
    const Vec9 dense = m.dense().llt().solve(rhs);
    EXPECT_LT((solve_accelerations(m, rhs) - dense).norm(), 1e-10 * dense.norm());
  }
}

// A walker far above the ground, no torques, no limits.
terrain::Terrain2D far_below() { return terrain::Terrain2D(-100.0, 1.0, {-1000.0, -1000.0}); }

TEST(Dynamics, EnergyIsConservedWithoutContactTorquesOrLimits) {
  const Params p = testing::without_limits(Params{});
  const auto terrain = far_below();
  Rng rng(11);
  State s = testing::random_state(rng);
  const double e0 = kinetic_energy(p, s.q, s.qd) + potential_energy(p, s.q);
  double max_kinetic = 0.0, max_drift = 0.0;
  const int steps = static_cast<int>(2.0 / p.time_step);
  for (int i = 0; i < steps; ++i) {
    ASSERT_EQ(step(p, terrain, MotorCommand{}, s), StepStatus::kOk);
    const double kinetic = kinetic_energy(p, s.q, s.qd);
    max_kinetic = std::max(max_kinetic, kinetic);
    max_drift = std::max(max_drift, std::abs(kinetic + potential_energy(p, s.q) - e0));
  }
  // Free fall for 2 s: the energy moves between kinetic and potential; the total stays.
  EXPECT_LT(max_drift, 1e-3 * max_kinetic) << "kinetic " << max_kinetic;
}

// The work the motors do, as Ct and Cmt count it (torque times joint rate, trial2d.cpp), is the
// energy the walker gains: with motor torques and damping in free flight, no limits, the energy
// change minus the sum over joints of ∫ τ φ̇ dt is semi-implicit Euler's first-order error, and
// goes to zero with the time step.
struct WorkBalance {
  double gained_minus_work = 0.0;
  double unsigned_work = 0.0;
};
WorkBalance work_balance(double time_step) {
  Params p = testing::without_limits(Params{});
  p.time_step = time_step;
  const auto terrain = far_below();
  Rng rng(12);
  State s = testing::random_state(rng);
  s.qd *= 0.3;
  MotorCommand motor;
  for (int leg = 0; leg < 2; ++leg)
    for (int joint = 0; joint < 3; ++joint) {
      motor.torque.at(joint, leg) = rng.uniform(-20.0, 20.0);
      motor.damping.at(joint, leg) = joint == kHip ? 0.0 : 0.5;
    }
  const double e0 = kinetic_energy(p, s.q, s.qd) + potential_energy(p, s.q);
  double work = 0.0;
  WorkBalance balance;
  StepInfo info;
  const int steps = static_cast<int>(std::lround(0.5 / p.time_step));
  for (int i = 0; i < steps; ++i) {
    if (step(p, terrain, motor, s, nullptr, &info) != StepStatus::kOk) return {1e9, 0.0};
    for (int leg = 0; leg < 2; ++leg)
      for (int joint = 0; joint < 3; ++joint) {
        const double power = info.applied.at(joint, leg) * joint_rate(s.qd, joint, leg);
        work += power * p.time_step;
        balance.unsigned_work += std::abs(power) * p.time_step;
      }
  }
  balance.gained_minus_work = kinetic_energy(p, s.q, s.qd) + potential_energy(p, s.q) - e0 - work;
  return balance;
}

TEST(Dynamics, MotorWorkCountedAtTheJointsIsTheEnergyGained) {
  const WorkBalance paper_step = work_balance(0.0002), quarter_step = work_balance(0.00005);
  ASSERT_GT(paper_step.unsigned_work, 10.0);
  // Measured: 0.44 J of 43 J at 0.2 ms, 0.11 J at 0.05 ms.
  EXPECT_LT(std::abs(paper_step.gained_minus_work), 0.02 * paper_step.unsigned_work);
  EXPECT_LT(std::abs(quarter_step.gained_minus_work), 0.35 * std::abs(paper_step.gained_minus_work));
}

// Linear momentum and angular momentum about the centre of mass, from segment velocities.
struct Momenta {
  Vec2 linear;
  double angular;
};
Momenta momenta(const Params& p, const State& s) {
  const double eps = 1e-7;
  const Vec21 x = segment_com_coordinates(p, s.q);
  const Vec21 v = (segment_com_coordinates(p, s.q + eps * s.qd) - segment_com_coordinates(p, s.q - eps * s.qd)) / (2 * eps);
  const double mass[] = {p.body.mass, p.thigh.mass, p.shank.mass, p.foot.mass, p.thigh.mass, p.shank.mass, p.foot.mass};
  const double inertia[] = {p.body.inertia, p.thigh.inertia, p.shank.inertia, p.foot.inertia,
                            p.thigh.inertia, p.shank.inertia, p.foot.inertia};
  Vec2 com = Vec2::Zero();
  for (int j = 0; j < 7; ++j) com += mass[j] * x.segment<2>(3 * j);
  com /= p.total_mass();
  Momenta m{Vec2::Zero(), 0.0};
  for (int j = 0; j < 7; ++j) {
    m.linear += mass[j] * v.segment<2>(3 * j);
    m.angular += mass[j] * cross(x.segment<2>(3 * j) - com, v.segment<2>(3 * j)) + inertia[j] * v[3 * j + 2];
  }
  return m;
}

TEST(Dynamics, MomentumIsConservedWithoutGravity) {
  Params p = testing::without_limits(Params{});
  p.gravity = 0.0;
  const auto terrain = far_below();
  Rng rng(12);
  State s = testing::random_state(rng);
  const Momenta start = momenta(p, s);
  for (int i = 0; i < 5000; ++i) ASSERT_EQ(step(p, terrain, MotorCommand{}, s), StepStatus::kOk);
  const Momenta end = momenta(p, s);
  // First-order Euler: the drift is O(h), about 7e-6 of the momentum per second at h = 0.2 ms.
  EXPECT_LT((end.linear - start.linear).norm(), 2e-5 * start.linear.norm() + 1e-9);
  EXPECT_NEAR(end.angular, start.angular, 1e-4 * std::abs(start.angular) + 1e-9);
  // Internal joint torques change neither.
  Rng torque_rng(13);
  MotorCommand torques;
  for (int leg = 0; leg < 2; ++leg)
    for (int joint = 0; joint < 3; ++joint) {
      torques.torque.at(joint, leg) = torque_rng.uniform(-1, 1);
      torques.damping.at(joint, leg) = torque_rng.uniform(0, 2);
    }
  const Momenta before = momenta(p, s);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(step(p, terrain, torques, s), StepStatus::kOk);
  const Momenta after = momenta(p, s);
  EXPECT_LT((after.linear - before.linear).norm(), 2e-5 * before.linear.norm() + 1e-9);
  EXPECT_NEAR(after.angular, before.angular, 1e-3 * std::abs(before.angular) + 1e-6);
}

TEST(Dynamics, MomentumDriftHalvesWithTheTimeStep) {
  // The drift that remains is the integrator's (first order), not a wrong force.
  auto drift = [](double h) {
    Params p = testing::without_limits(Params{});
    p.gravity = 0.0;
    p.time_step = h;
    Rng rng(14);
    State s = testing::random_state(rng);
    const Vec2 start = momenta(p, s).linear;
    for (int i = 0; i < static_cast<int>(0.5 / h); ++i) step(p, far_below(), MotorCommand{}, s);
    return (momenta(p, s).linear - start).norm();
  };
  EXPECT_NEAR(drift(0.0002) / drift(0.0001), 2.0, 0.1);
}

}  // namespace
}  // namespace walklab::biped2d
