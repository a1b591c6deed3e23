#pragma once
// A stick-figure strip like the paper's Figure 5: the walker at successive times (0.5 s apart in
// the paper), each drawn where it was, over one stretch of terrain.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "render/draw2d.hpp"
#include "render/scene2d.hpp"

namespace walklab::render {

struct StripOptions {
  double pixels_per_metre = 180.0;
  double margin = 0.5;      ///< [m] of terrain before the first and after the last figure
  int max_width = 16000;    ///< [px] the scale shrinks to stay within it
  bool time_labels = true;  ///< each figure's time above it (see StripLabel)
};

/// Where a figure's time label goes. Figures crowd where the walker is slow (the start, a
/// stumble): a label that would touch one already placed goes a row higher, and only one that
/// would touch another in both rows is left out (row -1).
struct StripLabel {
  std::string text;
  cv::Rect box;  ///< [px] in the strip image, the text's extent
  int row = 0;   ///< 0 just above the head, 1 above that, -1 not drawn
};

/// The time labels of `frames` in the strip draw_strip makes of them: text, place and row.
std::vector<StripLabel> strip_labels(const std::vector<Scene2D>& frames,
                                     const StripOptions& options = {});

/// The strip of `frames` (snapshots in time order; their terrain windows are merged, so each
/// should reach a metre or so either side of its hip). Returns a CV_8UC3 image sized to the
/// figures. An empty `frames` gives an empty image.
cv::Mat draw_strip(const std::vector<Scene2D>& frames, const StripOptions& options = {});

/// The camera draw_strip uses for `frames` in an image of `size` (exposed for tests).
Camera2D strip_camera(const std::vector<Scene2D>& frames, const StripOptions& options,
                      cv::Size& size);

}  // namespace walklab::render
