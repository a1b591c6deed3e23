#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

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
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, style.scale * scale_factor, colour,
              style.thickness, cv::LINE_AA);
}

double printable(double value, int decimals) {
  return std::abs(value) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : value;
}

namespace {
// The text over a wider stroke of the halo's colour.
void put_haloed_text(cv::Mat& image, const std::string& s, cv::Point origin, const TextStyle& style,
                     const cv::Scalar& colour, const cv::Scalar& halo) {
  TextStyle wide = style;
  wide.thickness = 3 * style.thickness + 1;
  put_text(image, s, origin, wide, halo);
  put_text(image, s, origin, style, colour);
}
}  // namespace

void draw_overlays(const OverlayText& o, const OverlayColours& colours, cv::Mat& image) {
  const TextStyle text = text_style(image);
  const int margin = text.line_height / 2;
  int y = margin + text.line_height * 3 / 4;
  char line[160];
  auto next_line = [&](const std::string& s, const cv::Scalar& colour) {
    put_haloed_text(image, s, {margin, y}, text, colour, colours.halo);
    y += text.line_height;
  };
  std::snprintf(line, sizeof line, "t = %.2f s", o.time);
  next_line(line, colours.text);
  std::snprintf(line, sizeof line, "distance %.2f m", printable(o.distance));
  next_line(line, colours.text);
  next_line(o.speed, colours.text);
  const double left = std::max(0.0, o.torque_budget - o.torque_cost);
  std::snprintf(line, sizeof line, "%s left %.0f of %.0f %s",
                trial::budget_kind(o.work_budget, o.positive_work_only, o.pooled_power), left, o.torque_budget,
                o.work_budget ? "J" : "N m s");
  next_line(line, colours.text);
  // The budget as a bar under its line, clear of the line's descenders (the g of "budget").
  const int bar_width = text.line_height * 9;
  const int bar_height = std::max(4, text.line_height / 3);
  const cv::Rect bar(margin, y - text.line_height * 3 / 5, bar_width, bar_height);
  const double fraction = o.torque_budget > 0.0 ? left / o.torque_budget : 0.0;
  cv::rectangle(image, bar, colours.halo, 3);  // the ring, as the letters'
  cv::rectangle(image, cv::Rect(bar.x, bar.y, static_cast<int>(bar.width * fraction), bar.height),
                colours.budget_bar, cv::FILLED);
  cv::rectangle(image, bar, colours.text, 1);
  y += bar_height + text.line_height / 8;
  std::snprintf(line, sizeof line, "stance leg: %s", o.stance == 0 ? "right" : "left");
  next_line(line, colours.stance_leg);

  // Right column, right-aligned.
  auto right_aligned = [&](const std::string& s, int row, const cv::Scalar& colour) {
    int baseline = 0;
    const cv::Size extent = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, text.scale, text.thickness, &baseline);
    put_haloed_text(image, s,
                    {image.cols - margin - extent.width, margin + text.line_height * 3 / 4 + row * text.line_height},
                    text, colour, colours.halo);
  };
  right_aligned(o.controller_name.empty() ? "(unnamed controller)" : o.controller_name, 0, colours.text);
  if (!o.status.empty()) right_aligned(o.status, 1, o.fell ? colours.fell : colours.text);
}

}  // namespace walklab::render
