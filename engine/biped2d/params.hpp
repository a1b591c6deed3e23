#pragma once
// Parameters of the seven-link planar walker (paper Table 1 and Table 2, SPEC §1).
// Immutable once built: one Params is shared by every trial that runs the model.
#include <Eigen/Core>

namespace walklab::biped2d {

using Vec2 = Eigen::Vector2d;

/// A leg segment hanging from its proximal joint (thigh from the hip, shank from the knee).
struct LimbSegment {
  double mass;          ///< [kg]
  double length;        ///< [m] proximal joint to distal joint
  double com_distance;  ///< [m] proximal joint to centre of mass, along the segment
  double inertia;       ///< [kg m²] about the centre of mass
};

/// The foot, in a frame at the ankle: x forward, y up, sole level when the foot angle is 0.
struct FootSegment {
  double mass;             ///< [kg]
  double heel_to_toe;      ///< [m] sole length (Table 1: 0.210)
  double heel_to_instep;   ///< [m] heel to the sole point under the ankle (Table 1: 0.052)
  double instep_to_ankle;  ///< [m] ankle height above the sole (Table 1: 0.068)
  double inertia;          ///< [kg m²] about the centre of mass

  Vec2 heel() const { return {-heel_to_instep, -instep_to_ankle}; }
  Vec2 toe() const { return {heel_to_toe - heel_to_instep, -instep_to_ankle}; }
  /// Centre of mass at the centroid of the heel-toe-ankle triangle: 0.0575 m from the ankle,
  /// which is Table 1's 0.057 ("the geometric centre of the foot") [D].
  Vec2 com() const { return (heel() + toe()) / 3.0; }
};

/// Upper body (head, arms and trunk) above the hip.
struct BodySegment {
  double mass;          ///< [kg]
  double com_distance;  ///< [m] hip to centre of mass, along the trunk
  double inertia;       ///< [kg m²] about the centre of mass
};

/// A soft joint limit (paper §2.1, Table 2): while the joint angle is outside [min, max] it feels
/// τ = -stiffness (φ - bound) - damping φ̇; inside, nothing [A].
struct JointLimit {
  double min;        ///< [rad]
  double max;        ///< [rad]
  double stiffness;  ///< [N m/rad]
  double damping;    ///< [N m s/rad]
};

/// Heel and toe contact with the ground (paper §2.3, SPEC §1.6).
struct ContactParams {
  double stiffness = 50000.0;      ///< [N/m] normal and tangential spring
  double damping = 2500.0;         ///< [N s/m] normal and tangential damper
  double static_friction = 1.2;    ///< μs
  double kinetic_friction = 0.6;   ///< μk
};

/// How a step integrates the equations of motion (paper §2.1: "first-order Euler", h = 0.0002 s).
enum class Integrator {
  /// WalkLab's default [A]: velocity first, then position with the new velocity, and the heel,
  /// toe, knee and ankle dampers at the new velocity (implicit), so a standing walker rests.
  kSemiImplicitEuler,
  /// The paper's words read literally: every force at the step's start, position with the old
  /// velocity. The contact dampers (2500 N s/m on a 1 kg foot) then sit at the method's stability
  /// limit and the feet chatter (SPEC §1.5); kept to measure what that reading costs.
  kExplicitEuler,
};

struct Params {
  BodySegment body{47.5, 0.316, 2.966};
  LimbSegment thigh{7.00, 0.430, 0.186, 0.134};
  LimbSegment shank{3.26, 0.430, 0.186, 0.055};
  FootSegment foot{1.02, 0.210, 0.052, 0.068, 0.005};
  JointLimit hip_limit{-1.0471975511965976, 1.0471975511965976, 100.0, 5.0};
  JointLimit knee_limit{-1.5707963267948966, 0.0, 300.0, 15.0};
  JointLimit ankle_limit{-0.7853981633974483, 0.7853981633974483, 5.0, 0.25};
  ContactParams contact;
  double gravity = 9.81;       ///< [m/s²]
  double time_step = 0.0002;   ///< [s] integration step (paper §2.1: 0.0002 s)
  Integrator integrator = Integrator::kSemiImplicitEuler;

  double total_mass() const { return body.mass + 2.0 * (thigh.mass + shank.mass + foot.mass); }
  /// Hip to sole with straight legs [m]: 0.928 for Table 1 (the paper's "leg length").
  double leg_length() const { return thigh.length + shank.length + foot.instep_to_ankle; }

  /// Table 2's knee stop (300 N m/rad) lets the stance knee hyperextend by 0.3 rad under body
  /// weight; this stiff stop (SPEC §1.4) holds it within a few hundredths of a radian.
  static JointLimit stiff_knee_limit() { return {-1.5707963267948966, 0.0, 5000.0, 100.0}; }
};

}  // namespace walklab::biped2d
