#include "render/video_writer.hpp"

#include <cassert>
#include <iostream>
#include <string>

#include "core/error.hpp"
#include "render/media_api.hpp"
#include "render/media.hpp"

namespace walklab::render {

VideoWriter::VideoWriter(const std::filesystem::path& path, double fps, cv::Size size,
                         bool allow_h264)
    : size_(size), fps_(fps) {
  if (!(fps > 0.0)) throw InputError(path.string() + ": frame rate must be positive");
  if (size.width < 2 || size.height < 2)
    throw InputError(path.string() + ": frame size is too small");
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".avi") {
    if (try_open(path, "MJPG")) return;
  } else if (ext == ".webm") {
    if (try_open(path, "VP80")) return;
  } else if (ext != ".mp4" && !ext.empty()) {
    // OpenCV would guess a container from any name (and .gif is not one it writes): say so now.
    throw InputError(path.string() + ": not a video type WalkLab writes; give .mp4 (H.264), .avi (MJPG) or .webm (VP8)");
  } else {
    std::filesystem::path mp4 = path;
    if (ext.empty()) mp4 += ".mp4";
    if (allow_h264 && try_open(mp4, "avc1")) return;
    // No H.264 encoder (or it refused the size): MJPG in an AVI container always works.
    std::filesystem::path avi = mp4;
    avi.replace_extension(".avi");
    if (try_open(avi, "MJPG")) {
      fell_back_ = true;
      if (allow_h264)
        std::cerr << "walklab: H.264 (avc1) is not available for " << mp4.string()
                  << "; writing MJPG to " << avi.string() << " instead\n";
      return;
    }
  }
  throw InputError(path.string() + ": cannot open a video writer (is the folder writable?)");
}

bool VideoWriter::try_open(const std::filesystem::path& path, const char* fourcc) {
  std::error_code ignored;
  // The container follows the extension (OpenCV reads it), so the partial name keeps it; a name
  // no file has, so that an earlier interrupted take's frames stay where it said they are.
  std::filesystem::path partial;
  for (int n = 1;; ++n) {
    partial = path;
    partial.replace_filename(path.stem().string() + ".part" + (n > 1 ? std::to_string(n) : "") +
                             path.extension().string());
    if (!std::filesystem::exists(partial, ignored)) break;
  }
  writer_ = media::api().open_writer(partial.c_str(), fourcc, fps_, size_.width, size_.height);
  if (!writer_) {
    std::filesystem::remove(partial, ignored);  // a failed open may leave an empty file behind
    return false;
  }
  path_ = path;
  partial_ = partial;
  codec_ = fourcc;
  return true;
}

void VideoWriter::write(const cv::Mat& frame) {
  assert(frame.type() == CV_8UC3 && frame.size() == size_);
  if (!writer_) return;  // closed: nothing more goes into the file
  media::api().write_frame(writer_, frame);
  ++frames_;
}

void VideoWriter::finish() {
  media::api().close_writer(writer_);
  writer_ = nullptr;
}

bool VideoWriter::close(std::string* error) {
  if (!writer_) return true;
  finish();
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);  // in one folder: the old file goes at once
  if (!ec) return true;
  if (error)
    *error = "could not name the video " + path_.string() + " (" + ec.message() + "); its frames are in " +
             partial_.string();
  return false;
}

void VideoWriter::close_unfinished() {
  if (writer_) finish();
}

void VideoWriter::abandon() {
  if (!writer_) return;
  finish();
  if (frames_ == 0) {
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
  }
}

}  // namespace walklab::render
