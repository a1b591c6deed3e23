#pragma once
// Draws a Scene2D into an OpenCV image (BGR, 8-bit). The GUI's scene view and `walklab record`
// both call this, so a frame looks the same in both. The only place OpenCV drawing lives.
#include <opencv2/core.hpp>

#include "render/scene2d.hpp"

namespace walklab::render {

/// Side view: world point (x, y) maps to pixel (cx + s (x - center.x), cy - s (y - center.y)).
struct Camera2D {
  Vec2 center = Vec2::Zero();      ///< world point at the image centre [m]
  double pixels_per_metre = 300.0;
};

/// Pixel (sub-pixel precision) of a world point [m], and back. For picking in the GUI and for tests.
cv::Point2d world_to_pixel(const Camera2D& camera, cv::Size image_size, const Vec2& p);
Vec2 pixel_to_world(const Camera2D& camera, cv::Size image_size, const cv::Point2d& p);

/// A camera that follows the walker: centred on the hip horizontally, the terrain in the lower
/// fifth, `metres_across` of world across the image width, or fewer pixels per metre where the
/// image is too short for the walker's height under that scale (wider than about 16:9).
Camera2D follow_camera(const Scene2D& scene, cv::Size image_size, double metres_across = 4.0);

/// The walker's colours (BGR): stance and swing legs differ so the gait reads at a glance.
struct WalkerColours {
  cv::Scalar stance_leg{170, 85, 25};   ///< blue
  cv::Scalar swing_leg{30, 135, 235};   ///< orange
  cv::Scalar body{70, 60, 55};          ///< dark grey
  cv::Scalar joint{245, 245, 245};      ///< joint dots
};

/// Colours (BGR) and widths [m] of the side view.
struct Style2D {
  cv::Scalar sky{246, 238, 228};
  cv::Scalar ground{118, 158, 184};
  cv::Scalar ground_line{45, 70, 95};
  cv::Scalar text{40, 40, 40};
  cv::Scalar fell{30, 30, 200};
  cv::Scalar budget_bar{90, 170, 90};
  cv::Scalar force{40, 150, 40};        ///< sticking contact
  cv::Scalar sliding_force{40, 40, 220};
  cv::Scalar push{170, 40, 200};        ///< an external push (magenta)
  WalkerColours walker;
  /// A second walker drawn behind the first (`record --ghost`): the same legs, paler.
  WalkerColours ghost{{205, 170, 140}, {150, 200, 240}, {165, 160, 155}, {250, 250, 250}};
  double leg_width = 0.04;     ///< [m]
  double body_width = 0.06;    ///< [m]
  double head_radius = 0.09;   ///< [m]
  bool head = true;
  bool joints = true;          ///< dots at hips, knees, ankles, a ring at the body's centre of mass
};

struct DrawOptions {
  bool overlays = true;        ///< time, distance, speed, budget left, stance leg, controller
  bool contact_forces = true;  ///< arrows at touching heels and toes
  bool pushes = true;          ///< an arrow into the body where a push acts, with its size
  double newtons_per_metre = 2000.0;  ///< arrow length scale
  bool walker = true;          ///< false: terrain (and marks) only
  bool metre_marks = true;     ///< ticks and labels along the ground every metre
  Style2D style;
};

/// Draws into `image`, which must be allocated (CV_8UC3, any size): it is cleared first.
/// Under 4 ms at 1280x720 on one core (`walklab bench`: draw_ms_2d_1280x720). Any thread; each
/// call uses only its arguments (and a thread-local scratch buffer).
void draw(const Scene2D& scene, const Camera2D& camera, const DrawOptions& options, cv::Mat& image);
/// The same with `ghost`, another walker on the same terrain (`walklab record --ghost`: a SIL
/// against the FIL it was pruned from), drawn in style.ghost behind `scene`'s walker with its
/// name over its head; the terrain, forces and overlays are `scene`'s.
void draw(const Scene2D& scene, const Scene2D& ghost, const Camera2D& camera, const DrawOptions& options,
          cv::Mat& image);

/// Draws only the walker (legs, feet, upper body) over what `image` holds, in `colours` when
/// given (stick-figure strips, ghosts), else in style.walker.
void draw_walker(const Scene2D& scene, const Camera2D& camera, const Style2D& style, cv::Mat& image,
                 const WalkerColours* colours = nullptr);

}  // namespace walklab::render
