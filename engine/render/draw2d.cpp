#include "render/draw2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "render/hershey.hpp"
#include "render/overlay.hpp"
#include "render/subpixel.hpp"

namespace walklab::render {

namespace {

using namespace subpixel;

// A thick segment with round caps, as OpenCV's thick anti-aliased lines are.
void segment(cv::Mat& image, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& colour,
             int thickness) {
  cv::line(image, fixed(a), fixed(b), colour, thickness, cv::LINE_AA, kShift);
}

void disc(cv::Mat& image, const cv::Point2d& centre, double radius, const cv::Scalar& colour) {
  cv::circle(image, fixed(centre), static_cast<int>(std::lround(radius * kOne)), colour, cv::FILLED,
             cv::LINE_AA, kShift);
}

void ring(cv::Mat& image, const cv::Point2d& centre, double radius, const cv::Scalar& colour,
          int thickness) {
  cv::circle(image, fixed(centre), static_cast<int>(std::lround(radius * kOne)), colour, thickness,
             cv::LINE_AA, kShift);
}

// Ground: filled below the profile down to the image bottom, with a darker surface line. Beyond
// the scene's window the profile goes on level (terrain_height_at).
void draw_terrain(const Scene2D& scene, const Camera2D& camera, const Style2D& style,
                  cv::Mat& image, std::vector<cv::Point>& polygon) {
  const cv::Size size = image.size();
  polygon.clear();
  const double left = pixel_to_world(camera, size, {0.0, 0.0}).x() - 0.1;
  const double right =
      pixel_to_world(camera, size, {static_cast<double>(size.width), 0.0}).x() + 0.1;
  // The profile cut at the image edges: interpolated end points, the profile's points between.
  polygon.push_back(fixed(world_to_pixel(camera, size, {left, terrain_height_at(scene, left)})));
  for (const Vec2& p : scene.terrain)
    if (p.x() > left && p.x() < right) polygon.push_back(fixed(world_to_pixel(camera, size, p)));
  polygon.push_back(fixed(world_to_pixel(camera, size, {right, terrain_height_at(scene, right)})));
  const int surface_points = static_cast<int>(polygon.size());
  const int bottom = (size.height + 2) << kShift;
  polygon.emplace_back(polygon.back().x, bottom);
  polygon.emplace_back(polygon.front().x, bottom);
  const cv::Point* points = polygon.data();
  const int count = static_cast<int>(polygon.size());
  cv::fillPoly(image, &points, &count, 1, style.ground, cv::LINE_AA, kShift);
  const int surface_thickness = px(0.012 * camera.pixels_per_metre);
  cv::polylines(image, &points, &surface_points, 1, false, style.ground_line, surface_thickness,
                cv::LINE_AA, kShift);
}

// Marks every metre (or every 2, 5, 10 m when zoomed out) along the ground, labelled with world x,
// so that motion reads even when the camera follows the walker.
void draw_metre_marks(const Scene2D& scene, const Camera2D& camera, const Style2D& style,
                      cv::Mat& image) {
  const cv::Size size = image.size();
  const TextStyle text = text_style(image);
  double step = 1.0;
  for (double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    step = candidate;
    if (candidate * camera.pixels_per_metre >= 90.0 * text.scale / 0.6) break;
  }
  const double left = pixel_to_world(camera, size, {0.0, 0.0}).x();
  const double right = pixel_to_world(camera, size, {static_cast<double>(size.width), 0.0}).x();
  const double depth = 0.06 * camera.pixels_per_metre;
  char label[32];
  for (long long k = static_cast<long long>(std::ceil(left / step)); k * step <= right; ++k) {
    const double x = static_cast<double>(k) * step;
    const cv::Point2d top = world_to_pixel(camera, size, {x, terrain_height_at(scene, x)});
    segment(image, top, top + cv::Point2d(0.0, depth), style.ground_line,
            px(0.008 * camera.pixels_per_metre));
    std::snprintf(label, sizeof label, "%lld m", k * static_cast<long long>(step));
    int baseline = 0;
    const cv::Size extent = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, text.scale * 0.8,
                                            text.thickness, &baseline);
    put_text(image, label,
             {static_cast<int>(top.x) - extent.width / 2,
              static_cast<int>(top.y + depth) + extent.height + 6},
             text, style.ground_line, 0.8);
  }
}

// Arrows at touching heels and toes, scaled by newtons_per_metre; red where the point slides.
void draw_contact_forces(const Scene2D& scene, const Camera2D& camera, const DrawOptions& options,
                         const Style2D& style, cv::Mat& image) {
  const cv::Size size = image.size();
  const int thickness = px(0.01 * camera.pixels_per_metre);
  for (const ContactScene& c : scene.contacts) {
    if (!c.touching || c.force.squaredNorm() < 1e-6) continue;
    const Vec2 tip = c.point + c.force / options.newtons_per_metre;
    const cv::Point2d a = world_to_pixel(camera, size, c.point);
    const cv::Point2d b = world_to_pixel(camera, size, tip);
    const double length = cv::norm(b - a);
    if (length < 1.0) continue;
    const double head = std::min(0.35, 0.04 * camera.pixels_per_metre / length);
    cv::arrowedLine(image, fixed(a), fixed(b), c.sliding ? style.sliding_force : style.force,
                    thickness, cv::LINE_AA, kShift, head);
  }
}

// An arrow into the body at each acting push, its tail a length that grows with the force
// (0.3 m at 100 N, within 0.25 to 1 m: pushes are tens to hundreds of newtons, far below the
// ground's forces), and its size in newtons at the tail.
void draw_pushes(const Scene2D& scene, const Camera2D& camera, const Style2D& style, cv::Mat& image) {
  const cv::Size size = image.size();
  const int thickness = std::max(2, px(0.015 * camera.pixels_per_metre));
  for (const PushScene& p : scene.pushes) {
    const double newtons = p.force.norm();
    if (newtons < 1e-6) continue;
    const double length = std::clamp(0.003 * newtons, 0.25, 1.0);
    const Vec2 tail = p.point - length * p.force / newtons;
    const cv::Point2d a = world_to_pixel(camera, size, tail);
    const cv::Point2d b = world_to_pixel(camera, size, p.point);
    cv::arrowedLine(image, fixed(a), fixed(b), style.push, thickness, cv::LINE_AA, kShift,
                    std::min(0.4, 0.08 * camera.pixels_per_metre / std::max(1.0, cv::norm(b - a))));
    char label[32];
    std::snprintf(label, sizeof label, "%.0f N", newtons);
    const double scale = std::clamp(camera.pixels_per_metre / 600.0, 0.4, 0.9);
    int baseline = 0;
    const cv::Size extent = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    const int x = static_cast<int>(a.x) - (p.force.x() >= 0.0 ? extent.width + 4 : -4);
    cv::putText(image, label, {x, static_cast<int>(a.y) + extent.height / 2}, cv::FONT_HERSHEY_SIMPLEX,
                scale, style.push, 1, cv::LINE_AA);
  }
}

// The mouse spring: a line from the pulled point to where it pulls, in the pushes' colour, as
// the desktop's scene draws it.
void draw_spring(const Scene2D& scene, const Camera2D& camera, const Style2D& style, cv::Mat& image) {
  if (!scene.spring) return;
  const cv::Point2d a = world_to_pixel(camera, image.size(), scene.spring->point);
  const cv::Point2d b = world_to_pixel(camera, image.size(), scene.spring->target);
  const double width = std::max(2.0, 0.008 * camera.pixels_per_metre);
  segment(image, a, b, style.push, px(width));
  disc(image, a, 2.0 * width, style.push);
  disc(image, b, 1.5 * width, style.push);
}

// The shared overlays (overlay.hpp) with the 2D view's current and mean speed.
void draw_overlays(const Scene2D& scene, const Style2D& style, cv::Mat& image) {
  char speed[96];
  std::snprintf(speed, sizeof speed, "speed %.2f m/s (mean %.2f)", printable(scene.speed),
                printable(scene.mean_speed));
  render::draw_overlays({scene.time, scene.distance, speed, scene.torque_cost, scene.torque_budget, scene.stance,
                         scene.controller_name, scene.status, scene.fell, scene.budget_counts_work,
                         scene.budget_counts_only_positive_work, scene.budget_pools_motor_power},
                        {style.text, style.fell, style.budget_bar, style.walker.stance_leg, style.sky}, image);
}

}  // namespace

cv::Point2d world_to_pixel(const Camera2D& camera, cv::Size image_size, const Vec2& p) {
  return {0.5 * image_size.width + camera.pixels_per_metre * (p.x() - camera.center.x()),
          0.5 * image_size.height - camera.pixels_per_metre * (p.y() - camera.center.y())};
}

Vec2 pixel_to_world(const Camera2D& camera, cv::Size image_size, const cv::Point2d& p) {
  return {camera.center.x() + (p.x - 0.5 * image_size.width) / camera.pixels_per_metre,
          camera.center.y() - (p.y - 0.5 * image_size.height) / camera.pixels_per_metre};
}

Camera2D follow_camera(const Scene2D& scene, cv::Size image_size, double metres_across) {
  Camera2D camera;
  // The ground under the hip sits at kGroundLine of the image height, and the image shows at least
  // kHeadroom above it: the walker stands 1.7 m with its head. A wide, short view (the desktop's
  // scene under its toolbar is about 2:1) would otherwise cut the head off; in images up to 16:9
  // wide the width alone sets the scale.
  constexpr double kGroundLine = 0.8;
  constexpr double kHeadroom = 1.8;  // [m]
  camera.pixels_per_metre =
      std::min(image_size.width / metres_across, kGroundLine * image_size.height / kHeadroom);
  const double ground = terrain_height_at(scene, scene.hip.x());
  camera.center = {scene.hip.x(),
                   ground + (kGroundLine - 0.5) * image_size.height / camera.pixels_per_metre};
  return camera;
}

void draw_walker(const Scene2D& scene, const Camera2D& camera, const Style2D& style, cv::Mat& image,
                 const WalkerColours* colours) {
  const cv::Size size = image.size();
  const double s = camera.pixels_per_metre;
  const int leg_thickness = px(style.leg_width * s);
  const int body_thickness = px(style.body_width * s);
  const WalkerColours& c = colours ? *colours : style.walker;
  auto pixel = [&](const Vec2& p) { return world_to_pixel(camera, size, p); };

  auto draw_leg = [&](const LegScene& leg) {
    const cv::Scalar& colour = leg.stance ? c.stance_leg : c.swing_leg;
    const cv::Point2d hip = pixel(leg.hip), knee = pixel(leg.knee), ankle = pixel(leg.ankle);
    // Foot: the heel-toe-ankle triangle, filled.
    const cv::Point foot[3] = {fixed(pixel(leg.heel)), fixed(pixel(leg.toe)), fixed(ankle)};
    cv::fillConvexPoly(image, foot, 3, colour, cv::LINE_AA, kShift);
    segment(image, hip, knee, colour, leg_thickness);
    segment(image, knee, ankle, colour, leg_thickness);
    if (style.joints) {
      disc(image, knee, 0.3 * leg_thickness, c.joint);
      disc(image, ankle, 0.3 * leg_thickness, c.joint);
    }
  };
  // The swing leg behind the body, the stance leg in front.
  const int stance = scene.legs[1].stance ? 1 : 0;
  draw_leg(scene.legs[1 - stance]);
  // Upper body: the trunk line and a head beyond its end.
  const cv::Point2d hip = pixel(scene.hip), top = pixel(scene.body_top);
  segment(image, hip, top, c.body, body_thickness);
  if (style.head) {
    const Vec2 trunk = scene.body_top - scene.hip;
    const double length = trunk.norm();
    if (length > 0.0) {
      const Vec2 head =
          scene.body_top + (style.head_radius + 0.5 * style.body_width) * trunk / length;
      disc(image, pixel(head), style.head_radius * s, c.body);
    }
  }
  draw_leg(scene.legs[stance]);
  if (style.joints) {
    disc(image, hip, 0.32 * body_thickness, c.joint);
    ring(image, pixel(scene.body_com), 0.25 * body_thickness, c.joint, px(0.004 * s));
  }
}

namespace {
// The ghost walker and its name, centred over its head; out of the frame, its name and how far
// ahead or behind it is, at that edge of the frame ("fil-cmaes 3.9 m ahead").
void draw_ghost(const Scene2D& ghost, const Scene2D& scene, const Camera2D& camera, const Style2D& style,
                bool overlays, cv::Mat& image) {
  draw_walker(ghost, camera, style, image, &style.ghost);
  const double scale = std::clamp(camera.pixels_per_metre / 500.0, 0.35, 0.9);
  const cv::Point2d hip = world_to_pixel(camera, image.size(), ghost.hip);
  const bool ahead = hip.x >= image.cols, behind = hip.x < 0.0;
  std::string label = ghost.controller_name;
  if (ahead || behind) {
    char gap[48];
    std::snprintf(gap, sizeof gap, " %.1f m %s", std::abs(ghost.hip.x() - scene.hip.x()), ahead ? "ahead >" : "behind");
    label = (behind ? "< " : "") + label + gap;
  }
  label = hershey_text(label);  // a name may hold any character
  if (label.empty()) return;
  int baseline = 0;
  const cv::Size extent = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  const Vec2 above = ghost.body_top + Vec2(0.0, 2.5 * style.head_radius + 0.05);
  const cv::Point2d at = world_to_pixel(camera, image.size(), above);
  const int margin = 8;
  const int x = ahead    ? image.cols - extent.width - margin
                : behind ? margin
                         : static_cast<int>(at.x) - extent.width / 2;
  const int y = ahead || behind ? static_cast<int>(world_to_pixel(camera, image.size(), scene.body_top).y)
                                : static_cast<int>(at.y);
  // Kept inside the frame (over a head near the top edge, the name sits at the edge) and, where
  // it would meet the overlays' text, under it.
  const int text_top = overlays ? overlays_bottom_over(image, x, x + extent.width, scene.controller_name, scene.status) : 0;
  const cv::Scalar ink = 0.6 * style.ghost.body;  // the ghost's grey, dark enough to read on the sky
  cv::putText(image, label, {x, std::max({y, extent.height + margin, text_top + extent.height})},
              cv::FONT_HERSHEY_SIMPLEX, scale, ink, 1, cv::LINE_AA);
}

void draw_scene(const Scene2D& scene, const Scene2D* ghost, const Camera2D& camera, const DrawOptions& options,
                cv::Mat& image) {
  const Style2D& style = options.style;
  image.setTo(style.sky);
  thread_local std::vector<cv::Point> polygon;  // reused: no allocation per frame once warm
  draw_terrain(scene, camera, style, image, polygon);
  if (options.metre_marks) draw_metre_marks(scene, camera, style, image);
  if (ghost && options.walker) draw_ghost(*ghost, scene, camera, style, options.overlays, image);
  if (options.walker) draw_walker(scene, camera, style, image);
  if (options.contact_forces) draw_contact_forces(scene, camera, options, style, image);
  if (options.pushes) {
    draw_pushes(scene, camera, style, image);
    draw_spring(scene, camera, style, image);
  }
  if (options.overlays) draw_overlays(scene, style, image);
}
}  // namespace

void draw(const Scene2D& scene, const Camera2D& camera, const DrawOptions& options, cv::Mat& image) {
  draw_scene(scene, nullptr, camera, options, image);
}

void draw(const Scene2D& scene, const Scene2D& ghost, const Camera2D& camera, const DrawOptions& options,
          cv::Mat& image) {
  draw_scene(scene, &ghost, camera, options, image);
}

}  // namespace walklab::render
