#pragma once
// A scene description of the 3D walker (DESIGN.md: the engine emits a scene, the renderer draws
// it), the 3D counterpart of render/scene2d.hpp. World coordinates [m], x forward, y left, z up;
// shapes with poses, the contact spheres with their forces, and a terrain patch. Nothing here knows
// ODE or OpenCV. Built at display or video rate, never in the simulation step, so it may allocate.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "biped3d/state.hpp"

namespace walklab::biped3d {

class World;

enum class ShapeKind { kBox, kCapsule };

/// One rigid shape. A box spans ±size/2 along its own axes; a capsule is a cylinder of radius
/// size.x() along its own z axis, size.z() long between its end-cap centres.
struct SceneShape {
  std::string name;  ///< e.g. "torso", "right_thigh"
  ShapeKind kind = ShapeKind::kBox;
  Vec3 size = Vec3::Zero();
  Vec3 centre = Vec3::Zero();        ///< [m] world
  Mat3 rotation = Mat3::Identity();  ///< shape axes in world
  int leg = -1;                      ///< 0 right, 1 left, -1 the torso
};

struct SceneContact {
  Vec3 sphere_centre = Vec3::Zero();  ///< [m] a sole-corner sphere
  double radius = 0.0;                ///< [m]
  Vec3 point = Vec3::Zero();          ///< [m] on the terrain when touching
  Vec3 force = Vec3::Zero();          ///< [N] on the foot in the last step
  bool touching = false;
  int leg = 0;
};

/// An external push acting on the walker (the desktop's Perturb panel): where and how hard.
struct ScenePush {
  Vec3 point = Vec3::Zero();  ///< [m] where it acts (the torso's centre of mass)
  Vec3 force = Vec3::Zero();  ///< [N] world force on the walker
};

/// Terrain nodes around the walker: heights[iy · nx + ix] at (start_x + ix·spacing,
/// start_y + iy·spacing), the same nodes the heightfield and the fall checks use.
struct SceneTerrain {
  double start_x = 0.0, start_y = 0.0, spacing = 0.1;
  int nx = 0, ny = 0;
  std::vector<double> heights;
};

struct Scene3D {
  /// torso, then per leg hip link, thigh, shank, foot: shapes[i] is the body biped3d::Body i.
  std::vector<SceneShape> shapes;
  std::array<SceneContact, kContactSpheres> contacts;
  SceneTerrain terrain;
  Vec3 hip = Vec3::Zero();        ///< [m] hip centre
  Vec3 torso_rpy = Vec3::Zero();  ///< [rad] roll, pitch, yaw
  double time = 0.0;              ///< [s]
  int stance = 0;                 ///< stance leg, as the controller sees it
  std::vector<ScenePush> pushes;  ///< pushes acting now (none in a world's own snapshot)
  /// The mouse spring while it pulls: from the grabbed point to where it pulls it [m, world].
  struct Spring {
    Vec3 from = Vec3::Zero(), to = Vec3::Zero();
  };
  std::optional<Spring> spring;
  // Overlays, filled by whoever knows them (trial3d.hpp's snapshot).
  double distance = 0.0;       ///< [m] hip x travelled
  double torque_cost = 0.0;    ///< [N m s] spent
  double torque_budget = 0.0;  ///< [N m s]
  bool fell = false;
  std::string status;  ///< e.g. "walking", "fell: body_tilt"
  std::string controller_name;
};

/// Where a ray first meets one of the walker's shapes.
struct SceneHit {
  int shape = -1;              ///< index into Scene3D::shapes (= biped3d::Body)
  Vec3 point = Vec3::Zero();   ///< [m] world, on the shape's surface (grown by the margin)
  double distance = 0.0;       ///< [m] from the ray's origin
};

/// The walker shape a ray from `origin` along `direction` (any length > 0) enters first, each
/// shape grown by `margin` [m] so that thin limbs are easy to pick with a mouse; none when it
/// misses them all. The 3D view's mouse spring picks with it (what is under the cursor).
std::optional<SceneHit> first_hit(const Scene3D& scene, const Vec3& origin, const Vec3& direction,
                                  double margin = 0.0);

/// The walker of `world` as shapes, its contacts, and the terrain within `terrain_half_width` [m]
/// of the hip in x and y.
Scene3D snapshot(const World& world, int stance = 0, double terrain_half_width = 3.0);

}  // namespace walklab::biped3d
