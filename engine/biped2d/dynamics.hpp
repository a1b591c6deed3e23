#pragma once
// Equations of motion of the seven-link walker by the TMT method (SPEC §1.3; Wisse & Schwab 2005):
//
//     (Tᵀ M T) q̈ = Tᵀ (f_gravity - M g) + Σ J_cᵀ F_c + Q_τ
//
// T = ∂x/∂q is never formed: its columns are the perpendiculars of the segment vectors
// (kinematics.hpp), so Tᵀ M T is assembled in closed form. The reduced mass matrix has a fixed
// sparsity: the hip (x, y) rows couple with everything, while the upper body and each leg's
// three angles couple only with themselves and the hip. The solve uses that: a 3×3 Cholesky per
// leg and a 2×2 Schur complement for the hip, instead of a dense 9×9 factorisation.
#include <Eigen/Core>

#include "biped2d/kinematics.hpp"

namespace walklab::biped2d {

/// Tᵀ M T in blocks: [A B; Bᵀ D], A (2×2, the hip), D = blockdiag(body, right leg, left leg).
struct MassMatrix {
  Eigen::Matrix2d hip_block;  ///< A: the total mass on the diagonal
  Vec2 body_coupling;       ///< B column of the body angle
  double body_inertia;      ///< D entry of the body angle
  std::array<Eigen::Matrix<double, 2, 3>, 2> leg_coupling;  ///< B columns of each leg's angles
  std::array<Eigen::Matrix3d, 2> leg_block;                  ///< D block of each leg

  /// The full symmetric 9×9 matrix (tests, energy).
  Mat9 dense() const;

  /// Adds `weight` · jᵀ j, where j = ∂(u · v_P)/∂q̇ is the Jacobian row of a heel or toe point's
  /// velocity along the unit direction u. With weight = h · c this makes a point damper c
  /// implicit in the Euler step (see walker.cpp). A point couples only the hip and its own leg,
  /// so the block structure stays.
  void add_point_damping(const Kinematics& kin, int point, const Vec2& direction, double weight);
};

MassMatrix compute_mass_matrix(const Params& params, const Kinematics& kin);

/// Tᵀ (f_gravity - M g): gravity and convective (centripetal) generalised forces.
Vec9 gravity_and_convective_forces(const Params& params, const Kinematics& kin, const Vec9& qd);

/// Solves (Tᵀ M T) q̈ = rhs using the block structure. No heap allocation.
Vec9 solve_accelerations(const MassMatrix& mass, const Vec9& rhs);

/// Adds a joint torque: +τ on the child segment's angle, -τ on the parent's.
inline void add_joint_torque(int parent, int child, double torque, Vec9& generalised) {
  generalised[child] += torque;
  generalised[parent] -= torque;
}

/// ½ q̇ᵀ (Tᵀ M T) q̇ [J]
double kinetic_energy(const Params& params, const Vec9& q, const Vec9& qd);
/// Σ m g y of the segment centres of mass [J]
double potential_energy(const Params& params, const Vec9& q);

}  // namespace walklab::biped2d
