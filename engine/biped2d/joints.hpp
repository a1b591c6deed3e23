#pragma once
// Joint angles derived from the absolute segment angles (SPEC §1.2), and the soft joint limits
// of paper Table 2.
#include "biped2d/params.hpp"
#include "biped2d/state.hpp"

namespace walklab::biped2d {

enum Joint : int { kHip = 0, kKnee = 1, kAnkle = 2 };

/// Parent and child segment coordinate of a joint of a leg.
constexpr int joint_parent(int joint, int leg) {
  return joint == kHip ? kBodyAngle : thigh_coordinate(leg) + joint - 1;
}
constexpr int joint_child(int joint, int leg) { return thigh_coordinate(leg) + joint; }

/// Hip = thigh - body (flexion positive), knee = shank - thigh (flexion negative, range
/// [-π/2, 0]), ankle = foot - shank (toes up positive).
inline double joint_angle(const Vec9& q, int joint, int leg) {
  return q[joint_child(joint, leg)] - q[joint_parent(joint, leg)];
}
inline double joint_rate(const Vec9& qd, int joint, int leg) {
  return qd[joint_child(joint, leg)] - qd[joint_parent(joint, leg)];
}

/// Upper-body lean, forward positive (the paper's φb): the negated body angle.
inline double body_lean(const Vec9& q) { return -q[kBodyAngle]; }
inline double body_lean_rate(const Vec9& qd) { return -qd[kBodyAngle]; }

/// A thigh's angle to the vertical, forward positive (the paper's φt, eq. 1: φh - φb).
inline double thigh_angle(const Vec9& q, int leg) { return q[thigh_coordinate(leg)]; }

/// Torque of a soft limit (Table 2): zero inside [min, max], a spring-damper outside [A].
inline double limit_torque(const JointLimit& limit, double angle, double rate) {
  if (angle > limit.max) return -limit.stiffness * (angle - limit.max) - limit.damping * rate;
  if (angle < limit.min) return -limit.stiffness * (angle - limit.min) - limit.damping * rate;
  return 0.0;
}

inline const JointLimit& joint_limit(const Params& params, int joint) {
  return joint == kHip ? params.hip_limit : joint == kKnee ? params.knee_limit : params.ankle_limit;
}

}  // namespace walklab::biped2d
