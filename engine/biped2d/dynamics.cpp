#include "biped2d/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace walklab::biped2d {

MassMatrix compute_mass_matrix(const Params& params, const Kinematics& kin) {
  MassMatrix m;
  m.hip_block = Eigen::Matrix2d::Identity() * params.total_mass();
  // The body angle moves only the body's centre of mass.
  const double mb = params.body.mass;
  m.body_coupling = mb * perp(kin.body_com);
  m.body_inertia = mb * kin.body_com.squaredNorm() + params.body.inertia;

  const double mt = params.thigh.mass, ms = params.shank.mass, mf = params.foot.mass;
  for (int leg = 0; leg < 2; ++leg) {
    const LegKinematics& l = kin.legs[leg];
    // Mass-weighted vectors: each angle moves its own centre of mass and everything distal.
    const Vec2 thigh_weighted = mt * l.thigh_com + (ms + mf) * l.thigh;
    const Vec2 shank_weighted = ms * l.shank_com + mf * l.shank;
    const Vec2 foot_weighted = mf * l.foot_com;
    m.leg_coupling[leg].col(0) = perp(thigh_weighted);
    m.leg_coupling[leg].col(1) = perp(shank_weighted);
    m.leg_coupling[leg].col(2) = perp(foot_weighted);

    // Σ_j m_j perp(r_jk)·perp(r_jl) = Σ_j m_j r_jk·r_jl.
    Eigen::Matrix3d& d = m.leg_block[leg];
    d(0, 0) = mt * l.thigh_com.squaredNorm() + (ms + mf) * l.thigh.squaredNorm() + params.thigh.inertia;
    d(1, 1) = ms * l.shank_com.squaredNorm() + mf * l.shank.squaredNorm() + params.shank.inertia;
    d(2, 2) = mf * l.foot_com.squaredNorm() + params.foot.inertia;
    d(0, 1) = d(1, 0) = shank_weighted.dot(l.thigh);
    d(0, 2) = d(2, 0) = foot_weighted.dot(l.thigh);
    d(1, 2) = d(2, 1) = foot_weighted.dot(l.shank);
  }
  return m;
}

Mat9 MassMatrix::dense() const {
  Mat9 m = Mat9::Zero();
  m.block<2, 2>(0, 0) = hip_block;
  m.block<2, 1>(0, kBodyAngle) = body_coupling;
  m.block<1, 2>(kBodyAngle, 0) = body_coupling.transpose();
  m(kBodyAngle, kBodyAngle) = body_inertia;
  for (int leg = 0; leg < 2; ++leg) {
    const int first = thigh_coordinate(leg);
    m.block<2, 3>(0, first) = leg_coupling[leg];
    m.block<3, 2>(first, 0) = leg_coupling[leg].transpose();
    m.block<3, 3>(first, first) = leg_block[leg];
  }
  return m;
}

void MassMatrix::add_point_damping(const Kinematics& kin, int point, const Vec2& direction,
                                   double weight) {
  const int leg = contact_leg(point);
  const LegKinematics& l = kin.legs[leg];
  const Eigen::Vector3d angles(direction.dot(perp(l.thigh)), direction.dot(perp(l.shank)),
                               direction.dot(perp(l.contact_point(point % 2))));
  hip_block.noalias() += weight * direction * direction.transpose();
  leg_coupling[leg].noalias() += weight * direction * angles.transpose();
  leg_block[leg].noalias() += weight * angles * angles.transpose();
}

Vec9 gravity_and_convective_forces(const Params& params, const Kinematics& kin, const Vec9& qd) {
  Vec9 f = Vec9::Zero();
  const double g = params.gravity;
  // A centre of mass j with mass m_j, segment vectors r_jk along its chain and centripetal
  // acceleration a_j = Σ_k r_jk θ̇_k² contributes T_jᵀ m_j (gravity + a_j): to the hip rows its
  // force, to each angle k of its chain cross(r_jk, force).
  auto add = [&f](double mass, const Vec2& centripetal, int chain_length, const int* angles,
                  const Vec2* const* vectors, double gravity) {
    const Vec2 force = mass * (centripetal + Vec2(0.0, -gravity));
    f[kHipX] += force.x();
    f[kHipY] += force.y();
    for (int i = 0; i < chain_length; ++i) f[angles[i]] += cross(*vectors[i], force);
  };

  const double wb = qd[kBodyAngle];
  {
    const int angles[] = {kBodyAngle};
    const Vec2* vectors[] = {&kin.body_com};
    add(params.body.mass, kin.body_com * (wb * wb), 1, angles, vectors, g);
  }
  for (int leg = 0; leg < 2; ++leg) {
    const LegKinematics& l = kin.legs[leg];
    const int t = thigh_coordinate(leg), s = shank_coordinate(leg), ft = foot_coordinate(leg);
    const double wt2 = qd[t] * qd[t], ws2 = qd[s] * qd[s], wf2 = qd[ft] * qd[ft];
    const int angles[] = {t, s, ft};
    const Vec2* thigh_chain[] = {&l.thigh_com};
    add(params.thigh.mass, l.thigh_com * wt2, 1, angles, thigh_chain, g);
    const Vec2* shank_chain[] = {&l.thigh, &l.shank_com};
    add(params.shank.mass, l.thigh * wt2 + l.shank_com * ws2, 2, angles, shank_chain, g);
    const Vec2* foot_chain[] = {&l.thigh, &l.shank, &l.foot_com};
    add(params.foot.mass, l.thigh * wt2 + l.shank * ws2 + l.foot_com * wf2, 3, angles, foot_chain, g);
  }
  return f;
}

Vec9 solve_accelerations(const MassMatrix& mass, const Vec9& rhs) {
  // Eliminate the angles block by block: θ̈_k = D_k⁻¹ (f_k - B_kᵀ a), then the hip
  // acceleration a solves the 2×2 Schur complement (A - Σ B_k D_k⁻¹ B_kᵀ) a = f_a - Σ B_k D_k⁻¹ f_k.
  Eigen::Matrix2d schur = mass.hip_block;
  Vec2 reduced_rhs = rhs.head<2>();

  const Vec2 body_y = mass.body_coupling / mass.body_inertia;
  const double body_z = rhs[kBodyAngle] / mass.body_inertia;
  schur.noalias() -= mass.body_coupling * body_y.transpose();
  reduced_rhs.noalias() -= mass.body_coupling * body_z;

  std::array<Eigen::Matrix<double, 3, 2>, 2> leg_y;
  std::array<Eigen::Vector3d, 2> leg_z;
  for (int leg = 0; leg < 2; ++leg) {
    const Eigen::LLT<Eigen::Matrix3d> block(mass.leg_block[leg]);
    leg_y[leg] = block.solve(mass.leg_coupling[leg].transpose());
    leg_z[leg] = block.solve(rhs.segment<3>(thigh_coordinate(leg)));
    schur.noalias() -= mass.leg_coupling[leg] * leg_y[leg];
    reduced_rhs.noalias() -= mass.leg_coupling[leg] * leg_z[leg];
  }

  Vec9 qdd;
  const Vec2 hip_acceleration = schur.inverse() * reduced_rhs;
  qdd.head<2>() = hip_acceleration;
  qdd[kBodyAngle] = body_z - body_y.dot(hip_acceleration);
  for (int leg = 0; leg < 2; ++leg)
    qdd.segment<3>(thigh_coordinate(leg)) = leg_z[leg] - leg_y[leg] * hip_acceleration;
  return qdd;
}

double kinetic_energy(const Params& params, const Vec9& q, const Vec9& qd) {
  const Mat9 m = compute_mass_matrix(params, compute_kinematics(params, q)).dense();
  return 0.5 * qd.dot(m * qd);
}

double potential_energy(const Params& params, const Vec9& q) {
  const Vec21 x = segment_com_coordinates(params, q);
  const double masses[] = {params.body.mass,  params.thigh.mass, params.shank.mass, params.foot.mass,
                           params.thigh.mass, params.shank.mass, params.foot.mass};
  double energy = 0.0;
  for (int j = 0; j < 7; ++j) energy += masses[j] * params.gravity * x[3 * j + 1];
  return energy;
}

}  // namespace walklab::biped2d
