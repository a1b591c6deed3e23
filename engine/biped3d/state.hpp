#pragma once
// Generalised coordinates, sensors and motor commands of the 3D walker. No ODE here: the
// controller, the trial bookkeeping and the files use these, the World (world.hpp) maps them to
// ODE bodies.
//
// Angle conventions follow the 2D walker (SPEC §1.2) in the sagittal plane:
//   - torso pitch > 0 leans forward (the paper's φb), roll is about the torso's x axis, yaw about
//     world z (ZYX Euler angles: R = Rz(yaw) Ry(pitch) Rx(roll));
//   - hip flexion > 0 swings the thigh forward relative to the torso, knee flexion < 0, ankle > 0
//     lifts the toes;
//   - hip adduction > 0 turns each leg towards the midline (the feet closer together); the two
//     legs always have the same adduction angle relative to the torso, mirror-symmetrically
//     (paper §2.1: Flame's coupled hips; §4.2: hip adduction widens or narrows the step), so the
//     torso stays on the bisector of the legs in the frontal plane;
//   - ankle roll > 0 rotates the foot about its own x axis (its left edge up).
#include <Eigen/Core>
#include <array>
#include <string_view>

namespace walklab::biped3d {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

enum Leg : int { kRight = 0, kLeft = 1 };
inline constexpr std::array<std::string_view, 2> kLegNames = {"right", "left"};
/// The side of a leg's hip pivot: -1 right, +1 left (world y at the reference pose).
constexpr double leg_side(int leg) {
  return leg == kRight ? -1.0 : 1.0;
}
/// A leg's rotation about the torso's x axis per unit of (shared) adduction: +1 right, -1 left.
constexpr double adduction_sign(int leg) {
  return -leg_side(leg);
}

enum Coordinate : int {
  kHipX = 0,  ///< [m] the hip centre (midpoint of the two hip pivots)
  kHipY,
  kHipZ,
  kTorsoRoll,  ///< [rad]
  kTorsoPitch,
  kTorsoYaw,
  kHipAdduction,  ///< [rad] shared by both legs
  kRightHip,      ///< [rad] flexion
  kRightKnee,
  kRightAnkle,      ///< [rad] pitch (actuated)
  kRightAnkleRoll,  ///< [rad] passive
  kLeftHip,
  kLeftKnee,
  kLeftAnkle,
  kLeftAnkleRoll,
  kCoordinates
};

inline constexpr std::array<std::string_view, kCoordinates> kCoordinateNames = {
    "hip_x",         "hip_y",      "hip_z",          "torso_roll",  "torso_pitch",      "torso_yaw",
    "hip_adduction", "right_hip",  "right_knee",     "right_ankle", "right_ankle_roll", "left_hip",
    "left_knee",     "left_ankle", "left_ankle_roll"};

constexpr int hip_coordinate(int leg) {
  return kRightHip + 4 * leg;
}
constexpr int knee_coordinate(int leg) {
  return hip_coordinate(leg) + 1;
}
constexpr int ankle_coordinate(int leg) {
  return hip_coordinate(leg) + 2;
}
constexpr int ankle_roll_coordinate(int leg) {
  return hip_coordinate(leg) + 3;
}

using Coordinates = std::array<double, kCoordinates>;

/// A generalised state: coordinates and their time derivatives (hip velocity [m/s], Euler
/// angle rates and joint rates [rad/s]).
struct State {
  Coordinates q{};
  Coordinates qd{};
};

/// The four contact spheres of a foot.
enum FootCorner : int { kHeelRight = 0, kHeelLeft, kToeRight, kToeLeft, kFootCorners };
inline constexpr int kContactSpheres = 2 * kFootCorners;

/// What the walker's sensors read after a step (paper §2.1: joint encoders, an inertial sensor on
/// the torso, heel and toe contact switches), plus the kinematics the stance tracker and the
/// fall checks need.
struct Sensors {
  double time = 0.0;                   ///< [s]
  Coordinates q{};                     ///< as State::q, measured from the ODE bodies and joints
  Coordinates qd{};                    ///< as State::qd
  std::array<bool, 2> heel_contact{};  ///< either heel sphere of the leg's foot touches
  std::array<bool, 2> toe_contact{};   ///< either toe sphere touches
  std::array<Vec3, 2> ankle{Vec3::Zero(), Vec3::Zero()};  ///< [m] world ankle positions
  std::array<Vec3, 2> knee{Vec3::Zero(), Vec3::Zero()};   ///< [m] world knee positions
  std::array<Vec3, 2> hip{Vec3::Zero(), Vec3::Zero()};    ///< [m] world hip pivots
  Vec3 torso_top = Vec3::Zero();  ///< [m] world position of the top of the torso's axis

  bool foot_touching(int leg) const { return heel_contact[leg] || toe_contact[leg]; }
  double hip_angle(int leg) const { return q[hip_coordinate(leg)]; }
  double knee_angle(int leg) const { return q[knee_coordinate(leg)]; }
  double ankle_angle(int leg) const { return q[ankle_coordinate(leg)]; }
  double ankle_roll(int leg) const { return q[ankle_roll_coordinate(leg)]; }
  double hip_rate(int leg) const { return qd[hip_coordinate(leg)]; }
  double knee_rate(int leg) const { return qd[knee_coordinate(leg)]; }
  double ankle_rate(int leg) const { return qd[ankle_coordinate(leg)]; }
  double ankle_roll_rate(int leg) const { return qd[ankle_roll_coordinate(leg)]; }
};

/// Torques of the seven motors [N m] (paper §2.1): hip flexion, knee and ankle pitch per leg, and
/// the one hip adduction actuator. Each acts +τ on the joint's child and -τ on its parent.
struct MotorCommand {
  std::array<double, 2> hip{};
  std::array<double, 2> knee{};
  std::array<double, 2> ankle{};
  double hip_adduction = 0.0;
};

/// What one step applied, for the trial's bookkeeping (torque cost and positive work count the
/// motors only, SPEC §5, §7).
struct StepInfo {
  MotorCommand motor;   ///< motor torques as applied
  MotorCommand limits;  ///< soft joint-limit torques (not counted in the torque cost)
  std::array<double, 2> ankle_roll_torque{};  ///< passive spring-damper plus roll limit
  /// [N m] the hip coupling's torque on the right leg's adduction (the left leg gets its
  /// negative): internal, but it does work on the legs (World::adduction_difference_rate).
  double adduction_coupling = 0.0;
  /// [J] what the step itself lost, Σ ½ Δvᵀ M Δv over the bodies (world.cpp): with every
  /// force's work counted as f·v' h, the energy ledger closes with it.
  double integrator_loss = 0.0;
  int contacts = 0;                           ///< contact joints made this step
};

enum class StepStatus { kOk, kDiverged };

/// A body speed above this [m/s or rad/s] is divergence (SPEC §5), as in 2D.
inline constexpr double kDivergenceSpeed = 100.0;

}  // namespace walklab::biped3d
