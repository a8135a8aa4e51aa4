#include "graspkit/analysis/video_io.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace graspkit::analysis {
namespace {

// Candidates in order: $GRASPKIT_VIDEO_PLUGIN, the file the build wrote (an absolute path
// compiled in), libgraspkit_video.so next to the running executable (a build tree moved away).
std::vector<std::string> PluginCandidates() {
  std::vector<std::string> v;
  if (const char* env = std::getenv("GRASPKIT_VIDEO_PLUGIN"); env != nullptr && *env != '\0') return {env};
#ifdef GRASPKIT_VIDEO_PLUGIN_PATH
  v.emplace_back(GRASPKIT_VIDEO_PLUGIN_PATH);
#endif
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) v.push_back((exe.parent_path() / "libgraspkit_video.so").string());
  return v;
}

VideoBackend& LoadBackend() {
  std::string why;
  for (const std::string& path : PluginCandidates()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      why += (why.empty() ? "" : "; ") + path + ": not found";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: the backend lives on
    if (handle == nullptr) {
      const char* e = dlerror();
      why += (why.empty() ? "" : "; ") + std::string(e != nullptr ? e : path + ": cannot be loaded");
      continue;
    }
    using Entry = VideoBackend* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "graspkit_video_backend_v1"));
    if (entry == nullptr) {
      why += (why.empty() ? "" : "; ") + path + ": no graspkit_video_backend_v1";
      continue;
    }
    return *entry();
  }
  throw std::runtime_error(
      "video support: cannot load the video plugin libgraspkit_video.so (" + why +
      "); rebuild (bash scripts/graspkit.sh build) or set GRASPKIT_VIDEO_PLUGIN to its path");
}

VideoBackend& Backend() {
  static VideoBackend& backend = LoadBackend();  // thread-safe, once; a failure is retried next call
  return backend;
}

}  // namespace

void RequireVideoSupport() { Backend(); }

std::unique_ptr<VideoReader> OpenVideo(const std::string& path) { return Backend().Open(path); }

std::unique_ptr<VideoWriter> CreateVideo(const std::string& path, const std::string& fourcc, double fps,
                                         cv::Size size) {
  return Backend().Create(path, fourcc, fps, size);
}

}  // namespace graspkit::analysis
