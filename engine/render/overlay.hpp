#pragma once
// The text overlays the 2D and 3D views share (issue 6, issue 7): time, distance, speed and the
// torque budget left at the top left, with a bar; the controller's name and the trial's status at
// the top right. Sizes are relative to a 720-line image so every video size reads the same.
#include <opencv2/core.hpp>
#include <string>

namespace walklab::render {

/// What the overlays say, taken from a Scene2D or Scene3D.
struct OverlayText {
  double time = 0.0;           ///< [s]
  double distance = 0.0;       ///< [m]
  std::string speed;           ///< the speed line, e.g. "speed 1.52 m/s (mean 1.48)"
  double torque_cost = 0.0;    ///< [N m s]
  double torque_budget = 0.0;  ///< [N m s]
  int stance = 0;              ///< 0 right, 1 left
  std::string controller_name;
  std::string status;
  bool fell = false;
  bool work_budget = false;    ///< the budget counts work [J] (trial::TrialConfig::budget_counts_work)
  bool positive_work_only = false;  ///< ... only W⁺ (trial::TrialConfig::budget_counts_only_positive_work)
  bool pooled_power = false;        ///< ... of the motors' summed power (trial::TrialConfig::budget_pools_motor_power)
};

struct OverlayColours {
  cv::Scalar text, fell, budget_bar, stance_leg;
  /// Drawn around every letter (the sky's colour): the text stays readable where the walker
  /// passes behind it, as in a small video where the head reaches the budget's line.
  cv::Scalar halo;
};

/// Text size and weight for an image: scale 0.6, 26-pixel lines at 720 rows, in proportion to
/// the rows down to 540 rows, and no smaller below.
struct TextStyle {
  double scale;
  int thickness;
  int line_height;
};
TextStyle text_style(const cv::Mat& image);

/// Anti-aliased Hershey text at `origin` (its baseline's left end).
/// `value` as a figure printed to `decimals` shows it, but without the minus of a rounded zero:
/// a walker standing still reads "distance 0.00 m", not "-0.00 m".
double printable(double value, int decimals = 2);

void put_text(cv::Mat& image, const std::string& text, cv::Point origin, const TextStyle& style,
              const cv::Scalar& colour, double scale_factor = 1.0);

/// Whether `draw_overlays` uses its compact layout: under 540 rows, where the text stops
/// shrinking with the image (text_style), or under 720 columns. It merges the time and the
/// distance into one line, shortens the budget's, and moves the stance leg to the right column,
/// so that the text of a 480×270 video covers a fifth of it rather than two fifths.
bool compact_overlays(const cv::Mat& image);

/// `s` cut short with "..." (at a whole UTF-8 character) to fit `width` pixels in `style`.
std::string elided(const std::string& s, int width, const TextStyle& style);

/// The left column (time, distance, speed, budget and its bar, stance leg) and, right-aligned,
/// the controller's name and the trial's status, cut short where they would meet the left one.
void draw_overlays(const OverlayText& text, const OverlayColours& colours, cv::Mat& image);

/// [px] The row under the overlays' lowest text or bar in an image of this size (either layout,
/// both columns): a ghost's name is kept below it (it was drawn over the budget's line and the
/// status).
int overlays_bottom(const cv::Mat& image);

/// [px] overlays_bottom where columns `left` to `right` meet the overlays' text columns (the
/// left one to its widest usual line; the right one to the widest of `controller_name` and
/// `status` as draw_overlays cuts them), else 0: a ghost's name over its head mid-frame stays
/// there (it had been pushed down across its trunk).
int overlays_bottom_over(const cv::Mat& image, int left, int right, const std::string& controller_name,
                         const std::string& status);

}  // namespace walklab::render
