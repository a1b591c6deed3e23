#include "render/media.hpp"

#include <dlfcn.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "render/media_api.hpp"

namespace walklab::render {

namespace media {

namespace {

/// Beside the executable first (a copied or installed walklab carries it along), then where this
/// build put it.
const Api& load() {
  std::vector<std::filesystem::path> candidates;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(self.parent_path() / "libwalklab_media.so");
  candidates.emplace_back(WALKLAB_MEDIA_MODULE);
  std::string tried;
  for (const std::filesystem::path& path : candidates) {
    if (void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      using Entry = const Api* (*)();
      const auto entry = reinterpret_cast<Entry>(dlsym(module, "walklab_media_api"));
      const Api* api = entry ? entry() : nullptr;
      if (api && api->version == kApiVersion) return *api;
      tried += "\n  " + path.string() + ": a module of another WalkLab build";
      continue;
    }
    tried += std::string("\n  ") + dlerror();  // names the path and why
  }
  throw std::runtime_error("cannot load libwalklab_media.so, which reads and writes images and videos; tried:" + tried);
}

}  // namespace

const Api& api() {
  static const Api& loaded = load();
  return loaded;
}

}  // namespace media

bool write_image(const std::filesystem::path& path, const cv::Mat& image) {
  return media::api().write_image(path.c_str(), image);
}

bool can_write_image(const std::filesystem::path& path) {
  return media::api().can_write_image(path.c_str());
}

cv::Mat read_image(const std::filesystem::path& path) {
  cv::Mat image;
  media::api().read_image(path.c_str(), image);
  return image;
}

std::vector<cv::Mat> read_video(const std::filesystem::path& path, int count) {
  std::vector<cv::Mat> frames;
  const media::Api& m = media::api();
  void* reader = m.open_reader(path.c_str());
  if (!reader) return frames;
  for (cv::Mat frame; static_cast<int>(frames.size()) < count && m.read_frame(reader, frame);)
    frames.push_back(frame.clone());
  m.close_reader(reader);
  return frames;
}

std::vector<cv::Mat> read_video(const std::filesystem::path& path) {
  return read_video(path, std::numeric_limits<int>::max());
}

}  // namespace walklab::render
