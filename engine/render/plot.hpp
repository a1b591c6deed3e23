#pragma once
// A small chart drawer for the paper's figures (line charts with ± bands, heat-map panels), on
// OpenCV so figures need nothing beyond the renderer. Everything here is layout and drawing; the
// numbers come from engine/analysis.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace walklab::render {

/// The ink and the paper of every plot and figure (BGR).
inline const cv::Scalar kFigureInk{40, 40, 40};
inline const cv::Scalar kFigurePaper{255, 255, 255};

/// Maps data coordinates to the pixels of a chart's data area (y up).
struct PlotArea {
  cv::Rect rect;  ///< the data area in the image [px]
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;

  cv::Point2d to_pixel(double x, double y) const {
    return {rect.x + (x - x_min) / (x_max - x_min) * rect.width,
            rect.y + rect.height - (y - y_min) / (y_max - y_min) * rect.height};
  }
};

/// Ticks inside [lo, hi] at multiples of 1, 2 or 5 × 10^k, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
/// [lo, hi] widened to whole steps of nice_ticks' step.
std::pair<double, double> nice_range(double lo, double hi, int target = 6);
/// A tick label with as many decimals as the step needs ("0.25", "1500").
std::string tick_label(double value, double step);

/// One line of a chart. A point whose y is not finite is left out, and the line breaks there.
struct PlotSeries {
  std::vector<double> x, y;
  cv::Scalar colour{0, 0, 0};  ///< BGR
  int thickness = 2;           ///< [px] at 1200x700; scales with the image
  std::string label;           ///< legend entry; empty: none
  /// A shaded band (e.g. ± sd), the length of x, or empty. Its edges get thin lines, as the
  /// paper's Figures 4 and 7 draw them.
  std::vector<double> band_low, band_high;
  std::string band_label;  ///< legend entry for the band; empty: none
  bool dashed = false;     ///< a dashed line (a target, a reference)
  int marker = 0;          ///< [px at 1200x700] radius of a dot at every point; 0: none
};

enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

/// A second quantity against the same x, on its own scale along the right edge (e.g. the
/// terrain roughness of a run's generations under its fitness).
struct RightAxis {
  PlotSeries series;  ///< its label goes in the legend, after the others'
  std::string label;
  std::optional<double> y_min, y_max;  ///< default: the data's, widened to ticks
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;  ///< the first is drawn on top and listed first in the legend
  std::optional<RightAxis> right;  ///< drawn under the series
  Corner legend = Corner::kTopLeft;
  std::optional<double> x_min, x_max, y_min, y_max;  ///< default: the data's, widened to ticks
  std::string note;  ///< small grey text at the bottom right, beside the x label
};

/// Draws a line chart filling `image` (CV_8UC3, cleared to white); returns its data area.
PlotArea draw_line_plot(const LinePlot& plot, cv::Mat& image);

/// Text helpers shared by the figures. Scale 1 suits a 1200-pixel-wide figure.
enum class Align { kLeft, kCentre, kRight };
/// [px] the width draw_text gives `text` (for laying out legends).
int text_width(const std::string& text, double scale, int thickness = 1);
void draw_text(cv::Mat& image, const std::string& text, cv::Point anchor, double scale,
               const cv::Scalar& colour, Align align = Align::kLeft, int thickness = 1,
               bool vertical_centre = false);
/// Text turned 90° anticlockwise (a y-axis label), centred on `centre`.
void draw_vertical_text(cv::Mat& image, const std::string& text, cv::Point centre, double scale,
                        const cv::Scalar& colour, int thickness = 1);
/// Ticks, tick labels and the frame of a data area; `grid` adds light lines at the ticks.
void draw_axes(cv::Mat& image, const PlotArea& area, const std::vector<double>& x_ticks,
               const std::vector<double>& y_ticks, double text_scale, bool grid);

}  // namespace walklab::render
