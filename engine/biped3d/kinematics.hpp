#pragma once
// Forward kinematics of the 3D walker from generalised coordinates (state.hpp): where each of the
// nine bodies is and how it moves. Used to put the ODE bodies into a state, and by tests to
// check the World's sensors against. No ODE here.
#include <array>

#include "biped3d/params.hpp"
#include "biped3d/state.hpp"
#include "terrain/terrain3d.hpp"

namespace walklab::biped3d {

enum Body : int {
  kTorso = 0,
  kRightHipLink,
  kRightThigh,
  kRightShank,
  kRightFoot,
  kLeftHipLink,
  kLeftThigh,
  kLeftShank,
  kLeftFoot,
  kBodies
};
enum LegPart : int { kHipLink = 0, kThigh, kShank, kFoot };
constexpr int leg_body(int leg, int part) {
  return 1 + 4 * leg + part;
}

/// Pose and velocity of a body's centre of mass, world frame.
struct BodyMotion {
  Vec3 position = Vec3::Zero();          ///< [m] centre of mass
  Mat3 rotation = Mat3::Identity();      ///< body to world
  Vec3 velocity = Vec3::Zero();          ///< [m/s] of the centre of mass
  Vec3 angular_velocity = Vec3::Zero();  ///< [rad/s] world frame
};

/// Joint points of one leg, world frame [m].
struct LegPoints {
  Vec3 hip = Vec3::Zero(), knee = Vec3::Zero(), ankle = Vec3::Zero();
};

struct Kinematics {
  std::array<BodyMotion, kBodies> bodies;
  std::array<LegPoints, 2> legs;
  Vec3 hip_centre = Vec3::Zero();
};

/// Rotation of ZYX Euler angles: Rz(yaw) Ry(pitch) Rx(roll).
Mat3 rotation_from_euler(double roll, double pitch, double yaw);
/// The inverse: {roll, pitch, yaw}, pitch within [-π/2, π/2].
Vec3 euler_from_rotation(const Mat3& r);
/// World angular velocity of a ZYX Euler-angle motion.
Vec3 angular_velocity_from_euler_rates(const Vec3& rpy, const Vec3& rpy_rates);
/// Euler-angle rates of a world angular velocity (singular at pitch ±π/2).
Vec3 euler_rates_from_angular_velocity(const Vec3& rpy, const Vec3& omega);

/// Every body's pose and velocity in `state`.
Kinematics forward_kinematics(const Params& params, const State& state);

/// `state` moved vertically so that its lowest contact sphere rests on `terrain`, sunk by
/// `sink` [m] (about the static compression of a foot's four contacts, 0.7 mm).
State place_on_ground(const Params& params, const terrain::Terrain3D& terrain, State state,
                      double sink = 0.0007);

/// Offset of a foot's contact sphere centre from the ankle, foot frame [m].
Vec3 contact_sphere_offset(const Params& params, int corner);
/// Offset of the foot's centre of mass from the ankle, foot frame [m].
Vec3 foot_com_offset(const Params& params);

}  // namespace walklab::biped3d
