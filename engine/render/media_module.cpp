// The media module: OpenCV's imgcodecs and videoio behind the functions of render/media_api.hpp.
// On Debian 12 those two libraries bring 250 shared objects with them (FFmpeg, GStreamer, GDAL),
// and loading them took 0.3 s of every start of walklab and of every test process, most of it
// spent resolving symbols. Loaded with dlopen when the first image or video is read or written,
// they cost that only where a file is made.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "render/media_api.hpp"

namespace {

using walklab::render::media::Api;

// While it lives, what is written to stderr goes to a temporary file; it then gives back every
// line but one FFmpeg notice that is not a problem. WebM has no codec tags, so OpenCV says of
// any tag WalkLab could give ("VP80") that it "is not supported with codec id 139 and format
// 'webm / WebM'", and then writes a good VP8 file: a user would read that as a failure. Other
// threads' lines in that moment are kept and given back, later but whole. fd 2 is the
// process's: one guard at a time (the desktop's 2D and 3D threads may both open a writer).
class QuietWebmTagNotice {
 public:
  QuietWebmTagNotice() : one_at_a_time_(mutex()) {
    std::fflush(stderr);
    saved_ = dup(STDERR_FILENO);
    capture_ = std::tmpfile();
    if (saved_ < 0 || capture_ == nullptr || dup2(fileno(capture_), STDERR_FILENO) < 0) restore();
  }
  ~QuietWebmTagNotice() {
    if (saved_ < 0 || capture_ == nullptr) {
      restore();
      return;
    }
    std::fflush(stderr);
    if (dup2(saved_, STDERR_FILENO) < 0) {  // stderr still the capture: replaying would read its own output
      restore();
      return;
    }
    std::rewind(capture_);
    char line[1024];
    while (std::fgets(line, sizeof line, capture_) != nullptr)
      if (!harmless(line)) std::fputs(line, stderr);
    restore();
  }
  QuietWebmTagNotice(const QuietWebmTagNotice&) = delete;
  QuietWebmTagNotice& operator=(const QuietWebmTagNotice&) = delete;

 private:
  static bool harmless(const char* line) {
    return std::strstr(line, "OpenCV: FFMPEG: tag ") == line && std::strstr(line, "is not supported with codec id") &&
           std::strstr(line, "format 'webm / WebM'");
  }
  void restore() {
    if (saved_ >= 0) {
      dup2(saved_, STDERR_FILENO);
      close(saved_);
      saved_ = -1;
    }
    if (capture_ != nullptr) std::fclose(capture_);
    capture_ = nullptr;
  }
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> one_at_a_time_;
  int saved_ = -1;
  std::FILE* capture_ = nullptr;
};

void* open_writer(const char* path, const char* fourcc, double fps, int width, int height) {
  const QuietWebmTagNotice quiet;
  auto writer = std::make_unique<cv::VideoWriter>();
  const int code = cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]);
  try {
    if (writer->open(path, cv::CAP_FFMPEG, code, fps, cv::Size(width, height), true) && writer->isOpened())
      return writer.release();
  } catch (const cv::Exception&) {
  }
  return nullptr;
}

void write_frame(void* writer, const cv::Mat& frame) {
  static_cast<cv::VideoWriter*>(writer)->write(frame);
}

void close_writer(void* writer) {
  delete static_cast<cv::VideoWriter*>(writer);  // releases, which finishes the file
}

void* open_reader(const char* path) {
  auto reader = std::make_unique<cv::VideoCapture>();
  try {
    if (reader->open(path, cv::CAP_FFMPEG) && reader->isOpened()) return reader.release();
  } catch (const cv::Exception&) {
  }
  return nullptr;
}

bool read_frame(void* reader, cv::Mat& frame) {
  return static_cast<cv::VideoCapture*>(reader)->read(frame);
}

void close_reader(void* reader) {
  delete static_cast<cv::VideoCapture*>(reader);
}

bool write_image(const char* path, const cv::Mat& image) {
  try {
    return cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    return false;  // an extension no encoder takes
  }
}

bool read_image(const char* path, cv::Mat& image) {
  try {
    image = cv::imread(path);
  } catch (const cv::Exception&) {
    image.release();
  }
  return !image.empty();
}

bool can_write_image(const char* path) {
  try {
    return cv::haveImageWriter(path);
  } catch (const cv::Exception&) {
    return false;
  }
}

constexpr Api kApi{walklab::render::media::kApiVersion,
                   open_writer, write_frame, close_writer,
                   open_reader, read_frame,  close_reader,
                   write_image, read_image,  can_write_image};

}  // namespace

extern "C" __attribute__((visibility("default"))) const Api* walklab_media_api() {
  return &kApi;
}
