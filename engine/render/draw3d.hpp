#pragma once
// Draws a Scene3D (biped3d/scene3d.hpp) into an OpenCV image (BGR, 8-bit) through a perspective
// orbit camera: the 3D counterpart of draw2d.hpp, with its colours and overlays. The GUI's 3D
// scene view and `walklab record --model 3d` both call this. Flat-shaded polygons, painter's
// algorithm (no depth buffer): the terrain patch far to near, the walker's shadow, then the
// walker's shapes (each convex: its front faces only) sorted far to near by their centres.
#include <opencv2/core.hpp>

#include "biped3d/scene3d.hpp"
#include "render/draw2d.hpp"

namespace walklab::render {

using Vec3 = Eigen::Vector3d;

/// A perspective camera looking at `target` from `distance` away. World frame x forward, y left,
/// z up; the camera never rolls (the horizon stays level).
struct OrbitCamera {
  Vec3 target = Vec3::Zero();  ///< [m] world point at the image centre
  /// [rad] the camera's direction from the target about world z, from +x towards +y: 0 in front
  /// of a walker heading +x, π/2 on its left, π behind it.
  double azimuth = 0.8;
  double elevation = 0.25;  ///< [rad] above the target's horizontal plane, within ±kMaxElevation
  double distance = 3.1;   ///< [m] from the target, within kMinDistance..kMaxDistance
  double fov_y = 0.7;      ///< [rad] vertical field of view (40°)
};

inline constexpr double kMaxElevation = 1.5;  ///< [rad] orbit() stops short of straight down/up
inline constexpr double kMinDistance = 0.2;   ///< [m] zoom() limits
inline constexpr double kMaxDistance = 200.0;

/// [m] the camera's position in the world.
Vec3 camera_position(const OrbitCamera& camera);

/// Pixel (sub-pixel precision) of a world point [m]; `depth`, when given, receives its distance
/// [m] along the view axis. A point at depth <= 0 is behind the camera: its pixel is meaningless.
cv::Point2d world_to_pixel(const OrbitCamera& camera, cv::Size image_size, const Vec3& p,
                           double* depth = nullptr);

/// The inverse of world_to_pixel: the world point [m] seen at `pixel` at `depth` [m] along the
/// view axis (depth > 0). With the camera's position it gives the line of sight through a pixel,
/// which the 3D view's mouse spring picks along and pulls on.
Vec3 pixel_to_world(const OrbitCamera& camera, cv::Size image_size, const cv::Point2d& pixel,
                    double depth);

/// The default view of a walker: a 3/4 view from the front-left, slightly above, the target on
/// the hip, `metres_across` [m] of world across the image width at the target's distance.
OrbitCamera follow_camera(const biped3d::Scene3D& scene, cv::Size image_size,
                          double metres_across = 4.0);
/// Keeps `camera`'s angles, distance and field of view but moves its target onto the hip (a view
/// the user has orbited and zoomed, following the walker).
void follow(OrbitCamera& camera, const biped3d::Scene3D& scene);

/// Turns the camera about its target by [rad]: azimuth wraps to (-π, π], elevation is clamped to
/// ±kMaxElevation.
void orbit(OrbitCamera& camera, double d_azimuth, double d_elevation);
/// factor > 1 moves the camera closer (distance / factor), < 1 away; clamped to
/// kMinDistance..kMaxDistance. Precondition: factor > 0.
void zoom(OrbitCamera& camera, double factor);

/// Colours (BGR) and sizes [m] of the 3D view. The walker's colours are draw2d's (stance blue,
/// swing orange), the torso a lighter grey so its shading reads.
struct Style3D {
  cv::Scalar sky_top{222, 196, 160};
  cv::Scalar sky_horizon{248, 242, 234};
  cv::Scalar ground{118, 158, 184};        ///< terrain, a level face (draw2d's ground)
  cv::Scalar ground_far{170, 192, 206};    ///< the ground beyond the patch, at the horizon
  cv::Scalar grid_line{92, 126, 152};      ///< along the terrain nodes
  cv::Scalar metre_line{45, 70, 95};       ///< across the terrain every metre of x, labelled
  cv::Scalar text{40, 40, 40};
  cv::Scalar fell{30, 30, 200};
  cv::Scalar budget_bar{90, 170, 90};
  cv::Scalar force{40, 150, 40};
  cv::Scalar push{170, 40, 200};  ///< an external push (magenta, as in 2D)
  cv::Scalar spring{200, 40, 160};  ///< the mouse spring (BGR; the 2D view's colour)
  WalkerColours walker{{170, 85, 25}, {30, 135, 235}, {150, 138, 130}, {245, 245, 245}};
  /// A second walker on the same terrain (`record --ghost`): paler, as in 2D, and see-through.
  WalkerColours ghost{{205, 170, 140}, {150, 200, 240}, {215, 210, 205}, {250, 250, 250}};
  double ghost_opacity = 0.55;  ///< of the ghost over what lies behind it (0..1)
  Vec3 light{0.45, 0.75, 1.0};   ///< direction towards the light (any length)
  double ambient = 0.45;         ///< brightness of a face turned away from the light (0..1)
  /// Terrain slopes are multiplied by this for its shading only, so the paper's few-millimetre
  /// roughness reads (1: true shading).
  double terrain_relief = 6.0;
  double shadow_darkening = 0.62;  ///< a shadowed pixel keeps this fraction of its colour
  double head_radius = 0.08;       ///< [m]
  bool head = true;                ///< a head above the torso (not a body of the model)
  int capsule_facets = 12;         ///< sides of the polygonal cylinder of a thigh or shank, 3..64
};

struct DrawOptions3D {
  bool overlays = true;        ///< time, distance, speed, budget left, stance leg, controller
  bool contact_forces = true;  ///< one arrow per foot: the sum of its contacts' forces
  bool pushes = true;          ///< an arrow into the torso where a push acts, with its size, and the mouse spring
  double newtons_per_metre = 400.0;  ///< arrow length scale
  /// [m] the longest contact-force arrow: a strike's spike (ODE's contact joints meet a landing
  /// foot with 1 kN and more) would otherwise reach out of the frame, 2.5 m and more at 400 N/m.
  double longest_force_arrow = 0.8;
  bool walker = true;          ///< false: terrain (and marks) only
  bool terrain_grid = true;    ///< lines along the terrain nodes, so the roughness reads
  bool metre_marks = true;     ///< a line across the terrain every metre of x, labelled
  bool shadow = true;          ///< the walker's shadow on the plane of the ground under the hip
  Style3D style;
};

/// Draws into `image`, which must be allocated (CV_8UC3, any size): it is cleared first.
/// About 4 ms at 1280x720 with 8 m of terrain on one core, target under 10 ms (`walklab bench`:
/// draw_ms_3d_1280x720). Any thread; each call uses only its arguments (and thread-local scratch
/// buffers, reused from frame to frame).
void draw(const biped3d::Scene3D& scene, const OrbitCamera& camera, const DrawOptions3D& options,
          cv::Mat& image);

/// The same with `ghost`, another walker on the same terrain (`walklab record --ghost`: a 3D
/// walker against another), drawn in style.ghost before `scene`'s walker, without a shadow, with
/// its controller name over its head; out of the frame, its name and how far ahead or behind it
/// is, at that edge. Its pushes, forces and overlays are not drawn: the ghost is unpushed.
void draw(const biped3d::Scene3D& scene, const biped3d::Scene3D& ghost, const OrbitCamera& camera,
          const DrawOptions3D& options, cv::Mat& image);

}  // namespace walklab::render
