#pragma once
// Pixel comparisons shared by the rendering tests.

#include <cmath>
#include <opencv2/core.hpp>

namespace walklab::test {

/// Sum of the absolute channel differences between a pixel and a colour (0 to 765).
inline double colour_distance(const cv::Vec3b& a, const cv::Scalar& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

/// The pixel nearest a point given in (fractional) pixel coordinates.
inline cv::Vec3b pixel_at(const cv::Mat& image, const cv::Point2d& p) {
  return image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
}

/// Mean absolute difference of two images of the same size, averaged over the three channels.
inline double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3.0;
}

}  // namespace walklab::test
