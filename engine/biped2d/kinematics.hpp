#pragma once
// Positions of the walker's segments as vectors along the kinematic tree (SPEC §1.3).
//
// Every point P of a segment is hip + Σ r_k over the segments k between the hip and P, where r_k
// is the rotated vector of segment k. Because every angle is absolute, ∂P/∂θ_k = perp(r_k) and
// the convective acceleration is -Σ r_k θ̇_k²: the Jacobians T and contact Jacobians J_c of the
// TMT method are these perpendiculars, and most of their entries are zero.
#include <array>

#include "biped2d/params.hpp"
#include "biped2d/state.hpp"

namespace walklab::biped2d {

/// perp(v): v turned by +90°, the derivative of a rotated vector with respect to its angle.
inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }
/// z component of the 2D cross product a × b, equal to perp(a) · b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// One leg's segment vectors, each from its proximal joint.
struct LegKinematics {
  Vec2 thigh;       ///< hip to knee
  Vec2 thigh_com;   ///< hip to thigh centre of mass
  Vec2 shank;       ///< knee to ankle
  Vec2 shank_com;   ///< knee to shank centre of mass
  Vec2 foot_com;    ///< ankle to foot centre of mass
  Vec2 heel;        ///< ankle to heel
  Vec2 toe;         ///< ankle to toe

  const Vec2& contact_point(int heel_or_toe) const { return heel_or_toe == 0 ? heel : toe; }
};

struct Kinematics {
  Vec2 hip;
  Vec2 body_com;  ///< hip to the upper body's centre of mass
  std::array<LegKinematics, 2> legs;

  Vec2 knee(int leg) const { return hip + legs[leg].thigh; }
  Vec2 ankle(int leg) const { return knee(leg) + legs[leg].shank; }
  /// World position of a heel or toe point (ContactPointId).
  Vec2 contact_point(int point) const {
    return ankle(contact_leg(point)) + legs[contact_leg(point)].contact_point(point % 2);
  }
  /// World velocity of a heel or toe point.
  Vec2 contact_point_velocity(int point, const Vec9& qd) const;
  /// Adds the generalised force of a world force applied at a heel or toe point (J_cᵀ F).
  void add_contact_point_force(int point, const Vec2& force, Vec9& generalised) const;
};

/// Evaluates the segment vectors at q (seven sin/cos pairs).
Kinematics compute_kinematics(const Params& params, const Vec9& q);

/// The seven segment centres of mass and angles, x(q) of the TMT method, as a 21-vector of
/// (x, y, θ): body, right thigh, shank, foot, left thigh, shank, foot.
using Vec21 = Eigen::Matrix<double, 21, 1>;
Vec21 segment_com_coordinates(const Params& params, const Vec9& q);

/// The whole walker's centre of mass [m] and its velocity [m/s] (Σ m_i ẋ_i / M, each segment's
/// from the same perpendiculars as T): the point whose path the step-to-step transitions
/// redirect (analysis/transitions.hpp).
Vec2 centre_of_mass(const Params& params, const Kinematics& kin);
Vec2 centre_of_mass_velocity(const Params& params, const Kinematics& kin, const Vec9& qd);

/// How the centre of mass meets a leg whose foot has just touched down: the collisional view of
/// a step (Ruina, Bertram & Srinivasan 2005). A point mass on a rigid leg loses, in a plastic
/// collision, its velocity along the leg: sin² of the collision angle of its kinetic energy.
struct StrikeGeometry {
  Vec2 com_velocity{0.0, 0.0};  ///< [m/s]
  /// [m/s] the velocity along the line from the foot's touching point (its heel, unless only the
  /// toe touches) to the centre of mass; negative: into the leg.
  double approach = 0.0;
  /// [rad] between the velocity and the perpendicular to that line, positive into the leg: 0 for
  /// a lossless strike, α for the simplest walker's ideal push-off, 2α for a strike first.
  double collision_angle = 0.0;
};
StrikeGeometry strike_geometry(const Params& params, const Kinematics& kin, const State& state, int leg);

}  // namespace walklab::biped2d
