#include "render/strip2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace walklab::render {

namespace {

// The lowest and highest points of a figure, and its left and right ends [m].
struct Extent {
  double left = 1e300, right = -1e300, bottom = 1e300, top = -1e300;
  void add(const Vec2& p) {
    left = std::min(left, p.x());
    right = std::max(right, p.x());
    bottom = std::min(bottom, p.y());
    top = std::max(top, p.y());
  }
};

Extent figures_extent(const std::vector<Scene2D>& frames) {
  Extent e;
  for (const Scene2D& s : frames) {
    e.add(s.body_top + 0.25 * (s.body_top - s.hip).normalized());  // room for the head
    for (const LegScene& leg : s.legs)
      for (const Vec2& p : {leg.hip, leg.knee, leg.ankle, leg.heel, leg.toe}) e.add(p);
  }
  return e;
}

// One profile from the frames' windows: all points in x order, duplicates dropped.
std::vector<Vec2> merged_terrain(const std::vector<Scene2D>& frames) {
  std::vector<Vec2> points;
  for (const Scene2D& s : frames) points.insert(points.end(), s.terrain.begin(), s.terrain.end());
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  points.erase(
      std::unique(points.begin(), points.end(),
                  [](const Vec2& a, const Vec2& b) { return std::abs(a.x() - b.x()) < 1e-9; }),
      points.end());
  return points;
}

}  // namespace

Camera2D strip_camera(const std::vector<Scene2D>& frames, const StripOptions& options,
                      cv::Size& size) {
  Extent e = figures_extent(frames);
  for (const Scene2D& s : frames) {
    e.bottom = std::min(e.bottom, terrain_height_at(s, s.hip.x()) - 0.25);  // a band of ground
  }
  e.left -= options.margin;
  e.right += options.margin;
  e.top += 0.15;  // time labels
  Camera2D camera;
  camera.pixels_per_metre =
      std::min(options.pixels_per_metre, options.max_width / (e.right - e.left));
  size = cv::Size(static_cast<int>(std::ceil((e.right - e.left) * camera.pixels_per_metre)),
                  static_cast<int>(std::ceil((e.top - e.bottom) * camera.pixels_per_metre)));
  camera.center = {0.5 * (e.left + e.right), 0.5 * (e.bottom + e.top)};
  return camera;
}

cv::Mat draw_strip(const std::vector<Scene2D>& frames, const StripOptions& options) {
  if (frames.empty()) return {};
  cv::Size size;
  const Camera2D camera = strip_camera(frames, options, size);
  cv::Mat image(size, CV_8UC3);

  // The terrain under all figures, drawn as the scene renderer draws it.
  Scene2D ground;
  ground.terrain = merged_terrain(frames);
  DrawOptions background;
  background.walker = false;
  background.overlays = false;
  background.contact_forces = false;
  draw(ground, camera, background, image);

  // Thin stick figures in Figure 5's manner; stance and swing legs in their colours.
  Style2D stick = background.style;
  stick.leg_width = 0.022;
  stick.body_width = 0.03;
  stick.head_radius = 0.07;
  stick.joints = false;
  const double k = std::max(0.5, camera.pixels_per_metre / 180.0);
  double last_label_right = -1e300;
  char label[32];
  for (const Scene2D& s : frames) {
    draw_walker(s, camera, stick, image);
    if (!options.time_labels) continue;
    std::snprintf(label, sizeof label, "%.1f s", s.time);
    int baseline = 0;
    const double scale = 0.45 * k;
    const cv::Size extent = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    const cv::Point2d top =
        world_to_pixel(camera, size, s.body_top + 0.2 * (s.body_top - s.hip).normalized());
    const int x = static_cast<int>(top.x) - extent.width / 2;
    if (x < last_label_right + 6) continue;
    cv::putText(image, label, {x, std::max(extent.height + 2, static_cast<int>(top.y) - 4)},
                cv::FONT_HERSHEY_SIMPLEX, scale, stick.text, 1, cv::LINE_AA);
    last_label_right = x + extent.width;
  }
  return image;
}

}  // namespace walklab::render
