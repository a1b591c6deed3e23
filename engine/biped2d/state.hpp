#pragma once
// The mutable state of one seven-link walker: generalised coordinates, rates and contact memory.
//
// Coordinates (SPEC §1.2): the hip position and seven absolute segment angles, all measured
// counter-clockwise from the segment's rest direction, x forward, y up:
//   - the upper body's rest direction is straight up, so a positive body angle leans backwards;
//   - a thigh's or shank's rest direction is straight down, so a positive angle swings it forwards;
//   - a foot's rest pose has the sole level, so a positive angle lifts the toes.
// Joint angles derive from these (see joint_angles.hpp).
#include <array>
#include <string_view>

#include <Eigen/Core>

namespace walklab::biped2d {

inline constexpr int kCoordinates = 9;
using Vec9 = Eigen::Matrix<double, kCoordinates, 1>;
using Mat9 = Eigen::Matrix<double, kCoordinates, kCoordinates>;

enum Coordinate : int {
  kHipX = 0,
  kHipY = 1,
  kBodyAngle = 2,
  kRightThighAngle = 3,
  kRightShankAngle = 4,
  kRightFootAngle = 5,
  kLeftThighAngle = 6,
  kLeftShankAngle = 7,
  kLeftFootAngle = 8,
};

/// Names used in files (initial states, trajectories); index = Coordinate.
inline constexpr std::array<std::string_view, kCoordinates> kCoordinateNames = {
    "hip_x",       "hip_y",       "body_angle",  "right_thigh_angle", "right_shank_angle",
    "right_foot_angle", "left_thigh_angle", "left_shank_angle", "left_foot_angle"};

enum Leg : int { kRight = 0, kLeft = 1 };
inline constexpr std::array<std::string_view, 2> kLegNames = {"right", "left"};

/// Index of a leg's thigh angle; its shank and foot follow.
constexpr int thigh_coordinate(int leg) { return kRightThighAngle + 3 * leg; }
constexpr int shank_coordinate(int leg) { return thigh_coordinate(leg) + 1; }
constexpr int foot_coordinate(int leg) { return thigh_coordinate(leg) + 2; }

/// The four contact points, heel and toe of each foot.
enum ContactPointId : int { kRightHeel = 0, kRightToe = 1, kLeftHeel = 2, kLeftToe = 3 };
inline constexpr int kContactPoints = 4;
inline constexpr std::array<std::string_view, kContactPoints> kContactPointNames = {
    "right_heel", "right_toe", "left_heel", "left_toe"};
constexpr int contact_leg(int point) { return point / 2; }

/// Memory of one heel or toe point (SPEC §1.6).
struct ContactMemory {
  bool touching = false;   ///< the point is below the terrain
  bool sliding = false;    ///< the last step's tangential force hit the friction cone
  double anchor_x = 0.0;   ///< [m] where the tangential spring is attached
  double normal_force = 0.0;      ///< [N] last step's vertical force
  double tangential_force = 0.0;  ///< [N] last step's horizontal force
};

struct State {
  Vec9 q = Vec9::Zero();   ///< generalised coordinates [m, rad]
  Vec9 qd = Vec9::Zero();  ///< their rates [m/s, rad/s]
  double time = 0.0;       ///< [s]
  std::array<ContactMemory, kContactPoints> contacts{};

  bool foot_touching(int leg) const {
    return contacts[2 * leg].touching || contacts[2 * leg + 1].touching;
  }
};

}  // namespace walklab::biped2d
