#pragma once
// What the media module (render/media_module.cpp, built as libwalklab_media.so) offers the rest
// of the renderer. Only render/media.cpp and the module include this: everyone else calls the
// functions of render/media.hpp.
#include <opencv2/core.hpp>

namespace walklab::render::media {

/// The module's functions. Handles are the module's own objects, opaque here.
struct Api {
  int version;  ///< kApiVersion of the module's build; a mismatch is refused at loading
  /// An FFMPEG video writer for `path`, or nullptr if none opens with this codec and size.
  void* (*open_writer)(const char* path, const char* fourcc, double fps, int width, int height);
  void (*write_frame)(void* writer, const cv::Mat& frame);
  void (*close_writer)(void* writer);  ///< finishes the file and frees the handle
  /// An FFMPEG reader for `path`, or nullptr if it does not open.
  void* (*open_reader)(const char* path);
  bool (*read_frame)(void* reader, cv::Mat& frame);
  void (*close_reader)(void* reader);
  /// cv::imwrite and cv::imread; false when the file is not written or read (no exception).
  bool (*write_image)(const char* path, const cv::Mat& image);
  bool (*read_image)(const char* path, cv::Mat& image);
  /// cv::haveImageWriter: whether an encoder takes the extension of `path`.
  bool (*can_write_image)(const char* path);
};

inline constexpr int kApiVersion = 1;

}  // namespace walklab::render::media

/// The module's one exported symbol.
extern "C" const walklab::render::media::Api* walklab_media_api();
