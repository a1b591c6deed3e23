#pragma once
// A stick-figure strip like the paper's Figure 5: the walker at successive times (0.5 s apart in
// the paper), each drawn where it was, over one stretch of terrain.
#include <opencv2/core.hpp>
#include <vector>

#include "render/draw2d.hpp"
#include "render/scene2d.hpp"

namespace walklab::render {

struct StripOptions {
  double pixels_per_metre = 180.0;
  double margin = 0.5;      ///< [m] of terrain before the first and after the last figure
  int max_width = 16000;    ///< [px] the scale shrinks to stay within it
  bool time_labels = true;  ///< each figure's time above it (skipped where they would overlap)
};

/// The strip of `frames` (snapshots in time order; their terrain windows are merged, so each
/// should reach a metre or so either side of its hip). Returns a CV_8UC3 image sized to the
/// figures. An empty `frames` gives an empty image.
cv::Mat draw_strip(const std::vector<Scene2D>& frames, const StripOptions& options = {});

/// The camera draw_strip uses for `frames` in an image of `size` (exposed for tests).
Camera2D strip_camera(const std::vector<Scene2D>& frames, const StripOptions& options,
                      cv::Size& size);

}  // namespace walklab::render
