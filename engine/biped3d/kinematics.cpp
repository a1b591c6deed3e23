#include "biped3d/kinematics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace walklab::biped3d {
namespace {

// Sagittal joints turn about -y, so that a positive angle swings the child forward (SPEC §1.2).
const Vec3 kSagittalAxis(0.0, -1.0, 0.0);

Mat3 rot_x(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
}
Mat3 rot_sagittal(double a) {
  return Eigen::AngleAxisd(a, kSagittalAxis).toRotationMatrix();
}

}  // namespace

Mat3 rotation_from_euler(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 euler_from_rotation(const Mat3& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Vec3 angular_velocity_from_euler_rates(const Vec3& rpy, const Vec3& rates) {
  // ω = ψ̇ z + θ̇ (Rz y) + φ̇ (Rz Ry x).
  const Mat3 rz = Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Mat3 rzy = rz * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()).toRotationMatrix();
  return rates.z() * Vec3::UnitZ() + rates.y() * (rz * Vec3::UnitY()) +
         rates.x() * (rzy * Vec3::UnitX());
}

Vec3 euler_rates_from_angular_velocity(const Vec3& rpy, const Vec3& omega) {
  const Mat3 rz = Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Mat3 rzy = rz * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()).toRotationMatrix();
  Mat3 basis;
  basis.col(0) = rzy * Vec3::UnitX();
  basis.col(1) = rz * Vec3::UnitY();
  basis.col(2) = Vec3::UnitZ();
  return basis.partialPivLu().solve(omega);
}

Vec3 contact_sphere_offset(const Params& p, int corner) {
  const bool toe = corner == kToeRight || corner == kToeLeft;
  const bool left = corner == kHeelLeft || corner == kToeLeft;
  return {toe ? p.foot.toe_x() : p.foot.heel_x(), (left ? 1.0 : -1.0) * p.foot.contact_y(),
          p.foot.contact_z()};
}

State place_on_ground(const Params& p, const terrain::Terrain3D& terrain, State state,
                      double sink) {
  const Kinematics k = forward_kinematics(p, state);
  double lift = -1e300;
  for (int leg = 0; leg < 2; ++leg)
    for (int corner = 0; corner < kFootCorners; ++corner) {
      const Vec3 centre = k.legs[leg].ankle + k.bodies[leg_body(leg, kFoot)].rotation *
                                                  contact_sphere_offset(p, corner);
      const double bottom = centre.z() - p.foot.contact_radius;
      lift = std::max(lift, terrain.height(centre.x(), centre.y()) - bottom);
    }
  state.q[kHipZ] += lift - sink;
  return state;
}

Vec3 foot_com_offset(const Params& p) {
  return {p.foot.ankle_behind_centre, 0.0, -0.5 * p.foot.size[2]};
}

Kinematics forward_kinematics(const Params& p, const State& s) {
  const auto& q = s.q;
  const auto& qd = s.qd;
  Kinematics k;
  const Vec3 hip(q[kHipX], q[kHipY], q[kHipZ]);
  const Vec3 hip_velocity(qd[kHipX], qd[kHipY], qd[kHipZ]);
  const Vec3 rpy(q[kTorsoRoll], q[kTorsoPitch], q[kTorsoYaw]);
  const Mat3 torso = rotation_from_euler(rpy.x(), rpy.y(), rpy.z());
  const Vec3 torso_omega =
      angular_velocity_from_euler_rates(rpy, Vec3(qd[kTorsoRoll], qd[kTorsoPitch], qd[kTorsoYaw]));
  k.hip_centre = hip;

  // A point rigidly attached to a body moving with (v_ref at ref, ω).
  auto velocity_at = [](const Vec3& v_ref, const Vec3& ref, const Vec3& omega,
                        const Vec3& point) -> Vec3 { return v_ref + omega.cross(point - ref); };

  BodyMotion& t = k.bodies[kTorso];
  t.rotation = torso;
  t.position = hip + torso * Vec3(0.0, 0.0, p.torso.com_above_hip);
  t.angular_velocity = torso_omega;
  t.velocity = velocity_at(hip_velocity, hip, torso_omega, t.position);

  for (int leg = 0; leg < 2; ++leg) {
    LegPoints& pts = k.legs[leg];
    // Hip link: adduction about the torso's x axis, at the pivot, mirror-symmetric.
    const Mat3 hip_link = torso * rot_x(adduction_sign(leg) * q[kHipAdduction]);
    const Vec3 hip_link_omega =
        torso_omega + adduction_sign(leg) * qd[kHipAdduction] * (torso * Vec3::UnitX());
    pts.hip = hip + torso * Vec3(0.0, leg_side(leg) * p.hip_link.lateral_offset, 0.0);
    const Vec3 pivot_velocity = velocity_at(hip_velocity, hip, torso_omega, pts.hip);
    BodyMotion& link = k.bodies[leg_body(leg, kHipLink)];
    link = {pts.hip, hip_link, pivot_velocity, hip_link_omega};

    // Thigh: flexion about the hip link's -y axis.
    const Mat3 thigh = hip_link * rot_sagittal(q[hip_coordinate(leg)]);
    const Vec3 thigh_omega = hip_link_omega + qd[hip_coordinate(leg)] * (hip_link * kSagittalAxis);
    BodyMotion& th = k.bodies[leg_body(leg, kThigh)];
    th.rotation = thigh;
    th.position = pts.hip + thigh * Vec3(0.0, 0.0, -p.thigh.com_from_joint);
    th.angular_velocity = thigh_omega;
    th.velocity = velocity_at(pivot_velocity, pts.hip, thigh_omega, th.position);
    pts.knee = pts.hip + thigh * Vec3(0.0, 0.0, -p.thigh.length);
    const Vec3 knee_velocity = velocity_at(pivot_velocity, pts.hip, thigh_omega, pts.knee);

    // Shank: knee flexion about the thigh's -y axis.
    const Mat3 shank = thigh * rot_sagittal(q[knee_coordinate(leg)]);
    const Vec3 shank_omega = thigh_omega + qd[knee_coordinate(leg)] * (thigh * kSagittalAxis);
    BodyMotion& sh = k.bodies[leg_body(leg, kShank)];
    sh.rotation = shank;
    sh.position = pts.knee + shank * Vec3(0.0, 0.0, -p.shank.com_from_joint);
    sh.angular_velocity = shank_omega;
    sh.velocity = velocity_at(knee_velocity, pts.knee, shank_omega, sh.position);
    pts.ankle = pts.knee + shank * Vec3(0.0, 0.0, -p.shank.length);
    const Vec3 ankle_velocity = velocity_at(knee_velocity, pts.knee, shank_omega, pts.ankle);

    // Foot: ankle pitch about the shank's -y axis, then roll about the foot's own x axis.
    const Mat3 pitched = shank * rot_sagittal(q[ankle_coordinate(leg)]);
    const Mat3 foot = pitched * rot_x(q[ankle_roll_coordinate(leg)]);
    const Vec3 foot_omega = shank_omega + qd[ankle_coordinate(leg)] * (shank * kSagittalAxis) +
                            qd[ankle_roll_coordinate(leg)] * (pitched * Vec3::UnitX());
    BodyMotion& ft = k.bodies[leg_body(leg, kFoot)];
    ft.rotation = foot;
    ft.position = pts.ankle + foot * foot_com_offset(p);
    ft.angular_velocity = foot_omega;
    ft.velocity = velocity_at(ankle_velocity, pts.ankle, foot_omega, ft.position);
  }
  return k;
}

}  // namespace walklab::biped3d
