#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "render/hershey.hpp"
#include "trial/trial2d.hpp"

namespace walklab::render {

TextStyle text_style(const cv::Mat& image) {
  // It grows with the image (a 1080p video's text as a 720p one's, larger), and shrinks with it
  // only to 20-pixel lines (scale 0.45): smaller, in a short desktop scene under a tall bottom
  // dock, it could not be read.
  const double k = std::max(0.75, image.rows / 720.0);
  return {0.6 * k, std::max(1, static_cast<int>(std::lround(1.4 * k))),
          static_cast<int>(std::lround(26 * k))};
}

void put_text(cv::Mat& image, const std::string& text, cv::Point origin, const TextStyle& style,
              const cv::Scalar& colour, double scale_factor) {
  cv::putText(image, hershey_text(text), origin, cv::FONT_HERSHEY_SIMPLEX, style.scale * scale_factor, colour,
              style.thickness, cv::LINE_AA);
}

double printable(double value, int decimals) {
  return std::abs(value) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : value;
}

namespace {
int text_width(const std::string& s, const TextStyle& style) {
  int baseline = 0;
  return cv::getTextSize(hershey_text(s), cv::FONT_HERSHEY_SIMPLEX, style.scale, style.thickness, &baseline).width;
}

// The text over a wider stroke of the halo's colour.
void put_haloed_text(cv::Mat& image, const std::string& s, cv::Point origin, const TextStyle& style,
                     const cv::Scalar& colour, const cv::Scalar& halo) {
  TextStyle wide = style;
  wide.thickness = 3 * style.thickness + 1;
  put_text(image, s, origin, wide, halo);
  put_text(image, s, origin, style, colour);
}
}  // namespace

bool compact_overlays(const cv::Mat& image) { return image.rows < 540 || image.cols < 720; }

std::string elided(const std::string& s, int width, const TextStyle& style) {
  auto fits = [&](const std::string& t) { return text_width(t, style) <= width; };
  if (fits(s)) return s;
  // Whole UTF-8 characters off the end (a name may hold any), then the dots.
  std::string kept = s;
  while (!kept.empty()) {
    unsigned char removed = 0;
    do {
      removed = static_cast<unsigned char>(kept.back());
      kept.pop_back();
    } while (!kept.empty() && (removed & 0xC0) == 0x80);  // continuation bytes, then the lead
    if (fits(kept + "...")) return kept + "...";
  }
  return fits("...") ? "..." : "";
}

namespace {
// The budget's words in a small frame: the torque budget is the paper's and plain "budget";
// the others keep what they count.
const char* short_budget_kind(const OverlayText& o) {
  return !o.work_budget          ? "budget"
         : !o.positive_work_only ? "work budget"
         : o.pooled_power        ? "pooled W+ budget"
                                 : "W+ budget";
}
}  // namespace

namespace {
// Where draw_overlays puts its lines, for an image's size.
struct OverlayLayout {
  TextStyle text;
  bool compact;
  int margin, first_baseline;
  int left_lines;  ///< lines above the budget's bar
  int bar_width, bar_height;
  /// The bar's top under the left column's last line (clear of its descenders), and the
  /// stance line's baseline under the bar (the full layout's).
  int bar_top() const { return first_baseline + left_lines * text.line_height - text.line_height * 3 / 5; }
  int stance_baseline() const { return first_baseline + left_lines * text.line_height + bar_height + text.line_height / 8; }
};
OverlayLayout overlay_layout(const cv::Mat& image) {
  OverlayLayout l;
  l.text = text_style(image);
  l.compact = compact_overlays(image);
  l.margin = l.text.line_height / 2;
  l.first_baseline = l.margin + l.text.line_height * 3 / 4;
  l.left_lines = l.compact ? 3 : 4;
  l.bar_width = l.text.line_height * (l.compact ? 6 : 9);
  l.bar_height = std::max(4, l.text.line_height / 3);
  return l;
}
}  // namespace

int overlays_bottom(const cv::Mat& image) {
  const OverlayLayout l = overlay_layout(image);
  const int descent = l.text.line_height / 4;
  // The left column's bar (compact) or stance line; the right column's three lines at most.
  const int left = l.compact ? l.bar_top() + l.bar_height : l.stance_baseline() + descent;
  const int right = l.first_baseline + 2 * l.text.line_height + descent;
  return std::max(left, right) + 2;  // the halo
}

int overlays_bottom_over(const cv::Mat& image, int left, int right, const std::string& controller_name,
                         const std::string& status) {
  const OverlayLayout l = overlay_layout(image);
  // The left column's extent, measured on lines of its widest usual kind; the right column's,
  // on its own lines as draw_overlays cuts them where they would meet the left one.
  int left_end = l.margin + l.bar_width;
  for (const char* line : {"t = 00.00 s, 00.00 m", "speed 0.00 m/s (mean 0.00)", "budget left 0000/0000 N m s",
                           "stance leg: right"})
    left_end = std::max(left_end, l.margin + text_width(line, l.text));
  const int right_room = image.cols - 2 * l.margin - left_end;
  int right_width = text_width("stance: right", l.text);
  for (const std::string& line : {controller_name.empty() ? std::string("(unnamed controller)") : controller_name, status})
    right_width = std::max(right_width, text_width(elided(line, right_room, l.text), l.text));
  const int right_begin = image.cols - l.margin - right_width;
  return left <= left_end || right >= right_begin ? overlays_bottom(image) : 0;
}

void draw_overlays(const OverlayText& o, const OverlayColours& colours, cv::Mat& image) {
  const OverlayLayout layout = overlay_layout(image);
  const TextStyle text = layout.text;
  const bool compact = layout.compact;
  const int margin = layout.margin;
  const int first_baseline = layout.first_baseline;
  const char* unit = o.work_budget ? "J" : "N m s";
  const double left = std::max(0.0, o.torque_budget - o.torque_cost);
  char line[160];

  // The left column's lines, measured first so that the right column can stay clear of them.
  std::vector<std::string> lines;
  if (compact) {
    std::snprintf(line, sizeof line, "t = %.2f s, %.2f m", o.time, printable(o.distance));
    lines.emplace_back(line);
    lines.push_back(o.speed);
    std::snprintf(line, sizeof line, "%s left %.0f/%.0f %s", short_budget_kind(o), left, o.torque_budget, unit);
    lines.emplace_back(line);
  } else {
    std::snprintf(line, sizeof line, "t = %.2f s", o.time);
    lines.emplace_back(line);
    std::snprintf(line, sizeof line, "distance %.2f m", printable(o.distance));
    lines.emplace_back(line);
    lines.push_back(o.speed);
    std::snprintf(line, sizeof line, "%s left %.0f of %.0f %s",
                  trial::budget_kind(o.work_budget, o.positive_work_only, o.pooled_power), left, o.torque_budget, unit);
    lines.emplace_back(line);
  }
  std::snprintf(line, sizeof line, compact ? "stance: %s" : "stance leg: %s", o.stance == 0 ? "right" : "left");
  const std::string stance = line;
  int left_width = 0;
  for (const std::string& s : lines) left_width = std::max(left_width, text_width(s, text));
  if (!compact) left_width = std::max(left_width, text_width(stance, text));

  int y = first_baseline;
  for (const std::string& s : lines) {
    put_haloed_text(image, s, {margin, y}, text, colours.text, colours.halo);
    y += text.line_height;
  }
  // The budget as a bar under its line, clear of the line's descenders (the g of "budget").
  const cv::Rect bar(margin, layout.bar_top(), layout.bar_width, layout.bar_height);
  const double fraction = o.torque_budget > 0.0 ? left / o.torque_budget : 0.0;
  cv::rectangle(image, bar, colours.halo, 3);  // the ring, as the letters'
  cv::rectangle(image, cv::Rect(bar.x, bar.y, static_cast<int>(bar.width * fraction), bar.height),
                colours.budget_bar, cv::FILLED);
  cv::rectangle(image, bar, colours.text, 1);
  if (!compact) put_haloed_text(image, stance, {margin, layout.stance_baseline()}, text, colours.stance_leg, colours.halo);

  // Right column, right-aligned, cut short with dots where it would run into the left one.
  const int right_width = image.cols - 3 * margin - left_width;
  int row = 0;
  auto right_aligned = [&](const std::string& s, const cv::Scalar& colour) {
    const std::string shown = elided(s, right_width, text);
    put_haloed_text(image, shown, {image.cols - margin - text_width(shown, text), first_baseline + row * text.line_height},
                    text, colour, colours.halo);
    ++row;
  };
  right_aligned(o.controller_name.empty() ? "(unnamed controller)" : o.controller_name, colours.text);
  if (!o.status.empty()) right_aligned(o.status, o.fell ? colours.fell : colours.text);
  // A small frame has no room for the stance leg's own line on the left.
  if (compact) right_aligned(stance, colours.stance_leg);
}

}  // namespace walklab::render
