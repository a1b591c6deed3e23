#pragma once
// Sub-pixel drawing, shared by the 2D and 3D scenes: OpenCV takes fixed-point coordinates with
// kShift fractional bits, so a walker moving a fraction of a pixel per frame moves smoothly in a
// video rather than jumping a whole pixel at a time.

#include <algorithm>
#include <cmath>
#include <opencv2/core/types.hpp>

namespace walklab::render::subpixel {

inline constexpr int kShift = 4;
inline constexpr double kOne = 1 << kShift;

/// A point in OpenCV's fixed-point coordinates (pass kShift as the drawing call's `shift`).
inline cv::Point fixed(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * kOne)), static_cast<int>(std::lround(p.y * kOne))};
}

/// A line width or radius in whole pixels, at least one.
inline int px(double length) {
  return std::max(1, static_cast<int>(std::lround(length)));
}

}  // namespace walklab::render::subpixel
