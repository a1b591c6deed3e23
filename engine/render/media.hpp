#pragma once
// Image and video files. OpenCV's imgcodecs and videoio live in a module loaded on the first
// call (render/media_module.cpp says why), so that a walklab run that writes no file never
// loads them. A missing module is an std::runtime_error naming where it was looked for.
#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

namespace walklab::render {

/// Writes `image` (BGR) in the format its extension names; false when nothing is written (an
/// extension no encoder takes, an unwritable folder).
bool write_image(const std::filesystem::path& path, const cv::Mat& image);

/// Whether write_image takes the extension of `path` (before minutes of rendering, not after).
bool can_write_image(const std::filesystem::path& path);

/// The image in `path` as BGR, empty when it does not read.
cv::Mat read_image(const std::filesystem::path& path);

/// Every frame of the video in `path` (BGR), none when it does not open.
std::vector<cv::Mat> read_video(const std::filesystem::path& path);

/// The first `count` frames at most, for a look at the start of a long video.
std::vector<cv::Mat> read_video(const std::filesystem::path& path, int count);

namespace media {
struct Api;
/// The loaded module (loading it on the first call; thread-safe).
const Api& api();
}  // namespace media

}  // namespace walklab::render
