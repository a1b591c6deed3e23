#include "render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "render/hershey.hpp"

namespace walklab::render {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kGrid{228, 228, 228};

double nice_step(double lo, double hi, int target) {
  const double span = hi - lo;
  if (!(span > 0.0)) return 1.0;
  const double raw = span / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw * 0.999) return m * magnitude;
  return 10.0 * magnitude;
}

cv::Point to_point(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

// A polyline as dashes of `dash` pixels with gaps as long, the pattern running on across corners.
void dashed_polyline(cv::Mat& image, const std::vector<cv::Point>& points, const cv::Scalar& colour, int thickness,
                     double dash) {
  double phase = 0.0;  // distance along the pattern of one dash and one gap
  for (std::size_t i = 1; i < points.size(); ++i) {
    const cv::Point2d a = points[i - 1], b = points[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    for (double done = 0.0; done < length;) {
      const bool on = phase < dash;
      const double run = std::min(length - done, (on ? dash : 2.0 * dash) - phase);
      if (on) {
        const cv::Point2d from = a + (b - a) * (done / length), to = a + (b - a) * ((done + run) / length);
        cv::line(image, to_point(from), to_point(to), colour, thickness, cv::LINE_AA);
      }
      done += run;
      phase = std::fmod(phase + run, 2.0 * dash);
    }
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo)) return {lo};
  const double step = nice_step(lo, hi, target);
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
    ticks.push_back(k * step);
  for (double& t : ticks)
    if (std::abs(t) < 1e-12 * step) t = 0.0;  // no "-0"
  return ticks;
}

std::pair<double, double> nice_range(double lo, double hi, int target) {
  if (!(hi > lo)) {
    const double pad = std::max(1.0, std::abs(lo) * 0.1);
    lo -= pad;
    hi += pad;
  }
  const double step = nice_step(lo, hi, target);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::string tick_label(double value, double step) {
  const int decimals =
      step >= 1.0 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

int text_width(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(hershey_text(text), kFont, scale, thickness, &baseline).width;
}

void draw_text(cv::Mat& image, const std::string& utf8, cv::Point anchor, double scale,
               const cv::Scalar& colour, Align align, int thickness, bool vertical_centre) {
  const std::string text = hershey_text(utf8);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  int x = anchor.x;
  if (align == Align::kCentre) x -= size.width / 2;
  if (align == Align::kRight) x -= size.width;
  const int y = vertical_centre ? anchor.y + size.height / 2 : anchor.y;
  cv::putText(image, text, {x, y}, kFont, scale, colour, thickness, cv::LINE_AA);
}

void draw_vertical_text(cv::Mat& image, const std::string& utf8, cv::Point centre, double scale,
                        const cv::Scalar& colour, int thickness) {
  const std::string text = hershey_text(utf8);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  // Draw horizontally on a patch of the background, turn it, and put it back.
  const cv::Rect horizontal(0, 0, size.width + 4, size.height + baseline + 4);
  const cv::Rect target(centre.x - horizontal.height / 2, centre.y - horizontal.width / 2,
                        horizontal.height, horizontal.width);
  const cv::Rect clipped = target & cv::Rect(0, 0, image.cols, image.rows);
  if (clipped != target) return;  // no room: leave it out rather than cut it
  cv::Mat patch;
  cv::rotate(image(target), patch, cv::ROTATE_90_CLOCKWISE);
  cv::putText(patch, text, {2, size.height + 2}, kFont, scale, colour, thickness, cv::LINE_AA);
  cv::rotate(patch, image(target), cv::ROTATE_90_COUNTERCLOCKWISE);
}

void draw_axes(cv::Mat& image, const PlotArea& area, const std::vector<double>& x_ticks,
               const std::vector<double>& y_ticks, double s, bool grid) {
  const cv::Rect& r = area.rect;
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  const int tick = std::max(4, static_cast<int>(6 * s / 0.55));
  for (double t : x_ticks) {
    const int x = static_cast<int>(std::lround(area.to_pixel(t, area.y_min).x));
    if (grid) cv::line(image, {x, r.y}, {x, r.y + r.height}, kGrid, 1);
    cv::line(image, {x, r.y + r.height}, {x, r.y + r.height + tick}, kFigureInk, 1);
    draw_text(image, tick_label(t, x_step),
              {x, r.y + r.height + tick + static_cast<int>(22 * s / 0.55)}, s, kFigureInk,
              Align::kCentre);
  }
  for (double t : y_ticks) {
    const int y = static_cast<int>(std::lround(area.to_pixel(area.x_min, t).y));
    if (grid) cv::line(image, {r.x, y}, {r.x + r.width, y}, kGrid, 1);
    cv::line(image, {r.x - tick, y}, {r.x, y}, kFigureInk, 1);
    draw_text(image, tick_label(t, y_step), {r.x - tick - 4, y}, s, kFigureInk, Align::kRight, 1, true);
  }
  cv::rectangle(image, r, kFigureInk, 1);
}

PlotArea draw_line_plot(const LinePlot& plot, cv::Mat& image) {
  image.setTo(kFigurePaper);
  const double k = std::min(image.cols / 1200.0, image.rows / 700.0);
  const double tick_scale = 0.55 * k, label_scale = 0.65 * k, title_scale = 0.8 * k;
  const int line_k = std::max(1, static_cast<int>(std::lround(k)));

  // Data ranges from the lines and bands, widened to whole ticks unless given.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const PlotSeries& s : plot.series) {
    for (double v : s.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
    for (const auto* values : {&s.y, &s.band_low, &s.band_high})
      for (double v : *values)
        if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
  }
  if (x0 > x1) x0 = 0.0, x1 = 1.0;
  if (y0 > y1) y0 = 0.0, y1 = 1.0;
  if (plot.x_min) x0 = *plot.x_min;
  if (plot.x_max) x1 = *plot.x_max;
  if (plot.y_min) y0 = *plot.y_min;
  if (plot.y_max) y1 = *plot.y_max;
  if (!(x1 > x0)) x1 = x0 + 1.0;
  if (!(y1 > y0)) {  // one value (a target line alone, say): a range around it, not of none
    const double pad = y0 != 0.0 ? 0.5 * std::abs(y0) : 1.0;
    if (!plot.y_min) y0 -= pad;
    if (!plot.y_max) y1 += pad;
  }
  const auto [ny0, ny1] = nice_range(y0, y1);
  PlotArea area;
  area.x_min = x0;
  area.x_max = x1;
  area.y_min = plot.y_min ? *plot.y_min : ny0;
  area.y_max = plot.y_max ? *plot.y_max : ny1;
  if (!(area.y_max > area.y_min)) area.y_max = area.y_min + 1.0;
  const int left = static_cast<int>(100 * k), right = static_cast<int>((plot.right ? 100 : 30) * k);
  const int top = static_cast<int>((plot.title.empty() ? 25 : 60) * k),
            bottom = static_cast<int>(80 * k);
  area.rect = cv::Rect(left, top, image.cols - left - right, image.rows - top - bottom);

  const std::vector<double> x_ticks = nice_ticks(area.x_min, area.x_max, 8);
  const std::vector<double> y_ticks = nice_ticks(area.y_min, area.y_max, 6);
  draw_axes(image, area, x_ticks, y_ticks, tick_scale, true);

  // Inside the data area, clipped to it: bands first (blended), then their edges, then lines.
  cv::Mat data = image(area.rect);
  const cv::Point origin = area.rect.tl();
  // On the left axis's scale, or on another's (the right axis).
  auto pixels = [&](const std::vector<double>& xs, const std::vector<double>& ys, const PlotArea* scale = nullptr) {
    const PlotArea& a = scale ? *scale : area;
    std::vector<cv::Point> points;
    points.reserve(xs.size());
    for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i)
      if (std::isfinite(ys[i])) points.push_back(to_point(a.to_pixel(xs[i], ys[i])) - origin);
    return points;
  };
  // The right axis's quantity first, under everything, with its ticks along the right edge.
  if (plot.right) {
    const RightAxis& ra = *plot.right;
    double r0 = 1e300, r1 = -1e300;
    for (double v : ra.series.y)
      if (std::isfinite(v)) r0 = std::min(r0, v), r1 = std::max(r1, v);
    if (r0 > r1) r0 = 0.0, r1 = 1.0;
    if (ra.y_min) r0 = *ra.y_min;
    if (ra.y_max) r1 = *ra.y_max;
    const auto [nr0, nr1] = nice_range(r0, r1);
    PlotArea right_area = area;
    right_area.y_min = ra.y_min ? *ra.y_min : nr0;
    right_area.y_max = ra.y_max ? *ra.y_max : nr1;
    if (!(right_area.y_max > right_area.y_min)) right_area.y_max = right_area.y_min + 1.0;
    cv::polylines(data, std::vector<std::vector<cv::Point>>{pixels(ra.series.x, ra.series.y, &right_area)}, false, ra.series.colour,
                  std::max(1, static_cast<int>(std::lround(ra.series.thickness * k))), cv::LINE_AA);
    const std::vector<double> ticks = nice_ticks(right_area.y_min, right_area.y_max, 6);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : right_area.y_max - right_area.y_min;
    const int edge = area.rect.x + area.rect.width, tick = static_cast<int>(6 * k);
    for (double t : ticks) {
      const int y = static_cast<int>(std::lround(right_area.to_pixel(right_area.x_min, t).y));
      cv::line(image, {edge, y}, {edge + tick, y}, kFigureInk, 1);
      draw_text(image, tick_label(t, step), {edge + tick + 4, y}, tick_scale, ra.series.colour, Align::kLeft, 1, true);
    }
    draw_vertical_text(image, ra.label, {image.cols - static_cast<int>(22 * k), area.rect.y + area.rect.height / 2},
                       label_scale, ra.series.colour);
  }

  // Drawn last to first, so the first series ends on top.
  const std::vector<PlotSeries> series(plot.series.rbegin(), plot.series.rend());
  for (const PlotSeries& s : series) {
    if (s.band_low.empty() || s.band_high.empty()) continue;
    std::vector<cv::Point> polygon = pixels(s.x, s.band_high);
    std::vector<cv::Point> lower = pixels(s.x, s.band_low);
    polygon.insert(polygon.end(), lower.rbegin(), lower.rend());
    cv::Mat tinted = data.clone();
    cv::fillPoly(tinted, std::vector<std::vector<cv::Point>>{polygon}, s.colour, cv::LINE_AA);
    cv::addWeighted(tinted, 0.18, data, 0.82, 0.0, data);
  }
  for (const PlotSeries& s : series) {
    if (s.band_low.empty() || s.band_high.empty()) continue;
    for (const auto* edge : {&s.band_low, &s.band_high})
      cv::polylines(data, std::vector<std::vector<cv::Point>>{pixels(s.x, *edge)}, false, s.colour,
                    line_k, cv::LINE_AA);
  }
  // Lines break where a value is missing, rather than bridging it.
  auto pieces = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
    std::vector<std::vector<cv::Point>> out(1);
    for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
      if (std::isfinite(ys[i])) out.back().push_back(to_point(area.to_pixel(xs[i], ys[i])) - origin);
      else if (!out.back().empty()) out.emplace_back();
    }
    return out;
  };
  for (const PlotSeries& s : series) {
    const int thickness = std::max(1, static_cast<int>(std::lround(s.thickness * k)));
    for (const std::vector<cv::Point>& piece : pieces(s.x, s.y)) {
      if (s.dashed) dashed_polyline(data, piece, s.colour, thickness, 10.0 * k);
      else cv::polylines(data, std::vector<std::vector<cv::Point>>{piece}, false, s.colour, thickness, cv::LINE_AA);
      if (s.marker > 0)
        for (const cv::Point& p : piece)
          cv::circle(data, p, std::max(2, static_cast<int>(std::lround(s.marker * k))), s.colour, cv::FILLED, cv::LINE_AA);
    }
  }
  cv::rectangle(image, area.rect, kFigureInk, 1);

  // Labels and title.
  if (!plot.title.empty()) {
    // Over the data area; a title too long for it moves towards the image's centre and, if it is
    // wider than the image, shrinks to fit, rather than running off the edge.
    const int margin = static_cast<int>(10 * k), room = image.cols - 2 * margin;
    const int width = text_width(plot.title, title_scale, line_k);
    const double scale = width > room ? title_scale * room / width : title_scale;
    const int half = std::min(width, room) / 2;
    const int centre = std::clamp(area.rect.x + area.rect.width / 2, margin + half, image.cols - margin - half);
    draw_text(image, plot.title, {centre, static_cast<int>(38 * k)}, scale, kFigureInk, Align::kCentre, line_k);
  }
  draw_text(image, plot.x_label,
            {area.rect.x + area.rect.width / 2, image.rows - static_cast<int>(18 * k)}, label_scale,
            kFigureInk, Align::kCentre);
  draw_vertical_text(image, plot.y_label,
                     {static_cast<int>(22 * k), area.rect.y + area.rect.height / 2}, label_scale,
                     kFigureInk);

  // Legend at the top left of the data area, on white.
  struct Entry {
    std::string text;
    cv::Scalar colour;
    bool band;
    int thickness;
    bool dashed = false;
    int marker = 0;
  };
  std::vector<Entry> entries;
  for (const PlotSeries& s : plot.series) {
    if (!s.label.empty()) entries.push_back({s.label, s.colour, false, s.thickness, s.dashed, s.marker});
    if (!s.band_label.empty()) entries.push_back({s.band_label, s.colour, true, 1});
  }
  if (plot.right && !plot.right->series.label.empty())
    entries.push_back({plot.right->series.label, plot.right->series.colour, false, plot.right->series.thickness});
  if (!entries.empty()) {
    const int row = static_cast<int>(28 * k), swatch = static_cast<int>(40 * k),
              pad = static_cast<int>(10 * k);
    int width = 0;
    for (const Entry& e : entries) {
      int baseline = 0;
      width = std::max(width, cv::getTextSize(hershey_text(e.text), kFont, tick_scale, 1, &baseline).width);
    }
    const cv::Size box_size(width + swatch + 3 * pad, static_cast<int>(entries.size()) * row + pad);
    const bool right_side = plot.legend == Corner::kTopRight || plot.legend == Corner::kBottomRight;
    const bool bottom_side =
        plot.legend == Corner::kBottomLeft || plot.legend == Corner::kBottomRight;
    const cv::Rect box(
        right_side ? area.rect.x + area.rect.width - pad - box_size.width : area.rect.x + pad,
        bottom_side ? area.rect.y + area.rect.height - pad - box_size.height : area.rect.y + pad,
        box_size.width, box_size.height);
    cv::rectangle(image, box, kFigurePaper, cv::FILLED);
    cv::rectangle(image, box, cv::Scalar(180, 180, 180), 1);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Entry& e = entries[i];
      const int y = box.y + pad / 2 + static_cast<int>(i) * row + row / 2;
      const cv::Point a(box.x + pad, y), b(box.x + pad + swatch, y);
      if (e.band) {
        cv::Mat patch = image(cv::Rect(a.x, y - row / 4, swatch, row / 2));
        cv::Mat tint(patch.size(), patch.type(), e.colour);
        cv::addWeighted(tint, 0.18, patch, 0.82, 0.0, patch);
        cv::rectangle(image, cv::Rect(a.x, y - row / 4, swatch, row / 2), e.colour, 1);
      } else {
        const int thickness = std::max(1, static_cast<int>(std::lround(e.thickness * k)));
        if (e.dashed) dashed_polyline(image, {a, b}, e.colour, thickness, 8.0 * k);
        else cv::line(image, a, b, e.colour, thickness, cv::LINE_AA);
        if (e.marker > 0)
          cv::circle(image, (a + b) / 2, std::max(2, static_cast<int>(std::lround(e.marker * k))), e.colour, cv::FILLED,
                     cv::LINE_AA);
      }
      draw_text(image, e.text, {b.x + pad, y}, tick_scale, kFigureInk, Align::kLeft, 1, true);
    }
  }
  if (!plot.note.empty())
    draw_text(image, plot.note,
              {area.rect.x + area.rect.width, image.rows - static_cast<int>(18 * k)},
              tick_scale * 0.9, cv::Scalar(120, 120, 120), Align::kRight);
  return area;
}

}  // namespace walklab::render
