#pragma once
// Writes frames to a video file through OpenCV's FFMPEG backend (DESIGN.md: `avc1` in .mp4 is
// H.264; MJPG in .avi is the fallback that always works), in the media module that the first
// video loads (render/media.hpp). `walklab record` and the GUI's recorder both use it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace walklab::render {

/// [s] The simulated time between two video frames, `interval` rounded to a whole number of
/// simulation steps of `h` (at least one). A frame can only show the state after a whole step:
/// an interval of 1.67 steps (the 3D walker at a tenth of real time, 60 fps) would show the
/// walker 2, 1, 2, 2, 1 ... steps apart, a visible judder in slow motion. Rounded, the frames are
/// evenly spaced and the video plays a little faster or slower than asked (2 steps: 8.3× slower
/// rather than 10×); callers report the factor they got.
inline double frame_interval_in_steps(double interval, double h) {
  const double steps = std::max(1.0, std::round(interval / h));
  return steps * h;
}

class VideoWriter {
 public:
  /// Opens `path` for frames of `size` at `fps` [1/s]. By extension: .avi writes MJPG, .webm VP8;
  /// .mp4 (none adds .mp4) tries H.264 (`avc1`) and, if no H.264 encoder opens, writes MJPG to the
  /// same name with .avi, saying so on stderr. Throws InputError for any other extension and when
  /// nothing opens (an unwritable folder, a size the codec rejects); std::runtime_error when the
  /// media module is missing (render/media.hpp). `allow_h264` false skips H.264 as if no
  /// encoder were present (tests of the fallback; a user's choice of a simpler file).
  VideoWriter(const std::filesystem::path& path, double fps, cv::Size size, bool allow_h264 = true);
  /// Without close(), nothing takes path()'s name: an exception on the way (bad input found
  /// after opening) leaves an earlier file of the name as it was. Frames written stay at
  /// partial_path(), finished; a partial file without frames is removed.
  ~VideoWriter() { abandon(); }
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends a frame (CV_8UC3, BGR, of the size given at opening; a bug otherwise).
  void write(const cv::Mat& frame);
  /// Finishes the file and gives it path()'s name (once; later calls do nothing and return
  /// true). Frames go to partial_path() while they are written and the file takes its name only
  /// here, so that a recording killed halfway leaves an earlier file of the name as it was.
  /// False, with the reason in `error`, if the rename fails: the frames are then at
  /// partial_path().
  bool close(std::string* error = nullptr);
  /// Finishes the file but leaves it at partial_path(): a recording interrupted before its end
  /// (Ctrl-C), playable, and not put in the place of a finished one.
  void close_unfinished();
  /// Finishes the file at partial_path(), or removes it if it has no frame.
  void abandon();

  /// Where the frames go until close(): "walk.part.mp4" for "walk.mp4" in the same folder, or
  /// "walk.part2.mp4" and on where an earlier interrupted take keeps that name.
  const std::filesystem::path& partial_path() const { return partial_; }

  const std::filesystem::path& path() const {
    return path_;
  }                                                    ///< the file written (after fallback)
  const std::string& codec() const { return codec_; }  ///< "avc1", "MJPG" or "VP80"
  bool fell_back() const { return fell_back_; }
  long long frames() const { return frames_; }
  cv::Size size() const { return size_; }

 private:
  bool try_open(const std::filesystem::path& path, const char* fourcc);

  void finish();

  void* writer_ = nullptr;  ///< the module's writer; null before opening and after close()
  std::filesystem::path path_;
  std::filesystem::path partial_;
  std::string codec_;
  cv::Size size_;
  double fps_;
  bool fell_back_ = false;
  long long frames_ = 0;
};

}  // namespace walklab::render
