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

// Time labels: Hershey simplex at a size that follows the scale, `kLabelGap` px apart.
constexpr int kLabelGap = 6;
constexpr int kLabelRows = 2;

double label_scale(const Camera2D& camera) {
  return 0.45 * std::max(0.5, camera.pixels_per_metre / 180.0);
}

cv::Size label_size(const std::string& text, const Camera2D& camera) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, label_scale(camera), 1, &baseline);
}

// The point a figure's label sits on: a little above the head, along the trunk.
Vec2 label_anchor(const Scene2D& s) {
  return s.body_top + 0.2 * (s.body_top - s.hip).normalized();
}

std::string time_text(const Scene2D& s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s.time);
  return text;
}

// A label row's height [px]: the text and the gap under it.
int row_height(const Camera2D& camera) { return label_size("0.0 s", camera).height + 4; }

// The labels' boxes and rows, each tried in row 0 then row 1 against those already placed.
// Moving the camera vertically moves every box alike, so which row each label takes depends
// only on the scale and the horizontal centre.
std::vector<StripLabel> place_labels(const std::vector<Scene2D>& frames, const Camera2D& camera,
                                     cv::Size size) {
  std::vector<StripLabel> labels;
  labels.reserve(frames.size());
  for (const Scene2D& s : frames) {
    StripLabel label;
    label.text = time_text(s);
    const cv::Size text = label_size(label.text, camera);
    const cv::Point2d anchor = world_to_pixel(camera, size, label_anchor(s));
    label.row = -1;
    for (int row = 0; row < kLabelRows && label.row < 0; ++row) {
      // floor, not a cast: the provisional camera's coordinates may be negative.
      const cv::Rect box(static_cast<int>(std::floor(anchor.x)) - text.width / 2,
                         static_cast<int>(std::floor(anchor.y)) - 4 - row * row_height(camera) - text.height,
                         text.width, text.height);
      const cv::Rect padded(box.x - kLabelGap, box.y - 2, box.width + 2 * kLabelGap,
                            box.height + 4);
      const bool clear = std::none_of(labels.begin(), labels.end(), [&](const StripLabel& l) {
        return l.row >= 0 && (l.box & padded).area() > 0;
      });
      if (clear) {
        label.box = box;
        label.row = row;
      }
    }
    labels.push_back(std::move(label));
  }
  return labels;
}

bool uses_second_row(const std::vector<StripLabel>& labels) {
  return std::any_of(labels.begin(), labels.end(), [](const StripLabel& l) { return l.row > 0; });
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
  camera.center = {0.5 * (e.left + e.right), 0.0};
  size.width = static_cast<int>(std::ceil((e.right - e.left) * camera.pixels_per_metre));
  size.height = 1;
  // Room for a second row of labels where figures crowd.
  if (options.time_labels && uses_second_row(place_labels(frames, camera, size)))
    e.top += row_height(camera) / camera.pixels_per_metre;
  size.height = static_cast<int>(std::ceil((e.top - e.bottom) * camera.pixels_per_metre));
  camera.center.y() = 0.5 * (e.bottom + e.top);
  return camera;
}

std::vector<StripLabel> strip_labels(const std::vector<Scene2D>& frames,
                                     const StripOptions& options) {
  if (frames.empty()) return {};
  cv::Size size;
  const Camera2D camera = strip_camera(frames, options, size);
  return place_labels(frames, camera, size);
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
  for (const Scene2D& s : frames) draw_walker(s, camera, stick, image);
  if (!options.time_labels) return image;

  for (const StripLabel& label : place_labels(frames, camera, size)) {
    if (label.row < 0) continue;
    cv::putText(image, label.text, {label.box.x, std::max(label.box.height + 2, label.box.br().y)},
                cv::FONT_HERSHEY_SIMPLEX, label_scale(camera), stick.text, 1, cv::LINE_AA);
  }
  return image;
}

}  // namespace walklab::render
