#pragma once
// Shared set-ups for 2D walker tests.
#include "biped2d/joints.hpp"
#include "biped2d/walker.hpp"
#include "control/biped2d_inputs.hpp"
#include "core/random.hpp"

namespace walklab::testing {

/// A state with every coordinate and rate drawn at random (angles within ±0.6 rad, rates ±2).
inline biped2d::State random_state(Rng& rng) {
  biped2d::State s;
  for (int i = 0; i < biped2d::kCoordinates; ++i) {
    s.q[i] = rng.uniform(-0.6, 0.6);
    s.qd[i] = rng.uniform(-2.0, 2.0);
  }
  s.q[biped2d::kHipY] = 1.0;
  return s;
}

/// Stiff PD on every joint towards the joint angles of `target`: holds a posture. The damping
/// goes in the command's damping, which the step treats implicitly at knees and ankles.
inline biped2d::MotorCommand hold_posture(const biped2d::State& target, const biped2d::State& now,
                                          double hip_knee_kp = 2000.0, double hip_knee_kd = 40.0,
                                          double ankle_kp = 3000.0, double ankle_kd = 300.0) {
  biped2d::MotorCommand command;
  for (int leg = 0; leg < 2; ++leg)
    for (int joint = 0; joint < 3; ++joint) {
      const double kp = joint == biped2d::kAnkle ? ankle_kp : hip_knee_kp;
      command.torque.at(joint, leg) =
          kp * (biped2d::joint_angle(target.q, joint, leg) - biped2d::joint_angle(now.q, joint, leg));
      command.damping.at(joint, leg) = joint == biped2d::kAnkle ? ankle_kd : hip_knee_kd;
    }
  return command;
}

/// An LPD controller that holds the static stance: stiff PD towards its joint angles.
inline control::Controller standing_controller() {
  control::Controller c = control::biped2d_inputs::make_controller(control::Topology::kLPD);
  const double lean = 0.06;
  // Networks: upper body lean 0, inter-leg 0, knees 0, ankles +lean (SPEC §4's stance).
  const double set[] = {0.0, 0.0, 0.0, 0.0, lean, lean};
  const double kp[] = {2000, 2000, 3000, 3000, 3000, 3000};
  const double kd[] = {150, 150, 150, 150, 300, 300};
  for (int n = 0; n < control::biped2d_inputs::kNetworkCount; ++n) {
    control::biped2d_inputs::set_pd_weights(c, n, {kp[n], kd[n], set[n]}, true);
    control::biped2d_inputs::set_pd_weights(c, n, {kp[n], kd[n], set[n]}, false);
  }
  return c;
}

/// Model parameters with joint limits switched off.
inline biped2d::Params without_limits(biped2d::Params p) {
  for (biped2d::JointLimit* l : {&p.hip_limit, &p.knee_limit, &p.ankle_limit}) *l = {-10.0, 10.0, 0.0, 0.0};
  return p;
}

}  // namespace walklab::testing
