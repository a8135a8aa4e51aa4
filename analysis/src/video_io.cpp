#include "graspkit/analysis/video_io.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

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
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "graspkit_video_backend_v2"));
    if (entry == nullptr) {
      why += (why.empty() ? "" : "; ") + path + ": no graspkit_video_backend_v2";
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

namespace {

// Whether the file is an AVI, by its first bytes ("RIFF" size "AVI "), not its name: a one-short
// AVI renamed .mkv took MKV's allowance, and an MKV renamed .avi was held to AVI's count.
bool IsAvi(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  char head[12] = {};
  if (!in.read(head, sizeof head)) return false;
  return std::memcmp(head, "RIFF", 4) == 0 && std::memcmp(head + 8, "AVI ", 4) == 0;
}

}  // namespace

std::vector<int> CameraFrameNumbers(const std::vector<double>& t, double fps) {
  const std::size_t n = t.size();
  if (n < 3) return {};
  std::vector<double> steps(n - 1);
  for (std::size_t k = 1; k < n; ++k) {
    steps[k - 1] = t[k] - t[k - 1];
    if (!(steps[k - 1] > 0)) return {};
  }
  double nominal = fps > 0 ? 1.0 / fps : 0;
  if (!(nominal > 0)) {
    std::vector<double> sorted = steps;
    const auto mid =
        sorted.begin() + static_cast<std::ptrdiff_t>((sorted.size() - 1) / 2);  // the lower median
    std::nth_element(sorted.begin(), mid, sorted.end());
    nominal = *mid;
  }
  double sum = 0;
  int used = 0;
  for (const double step : steps)
    if (step >= 0.5 * nominal && step <= 1.5 * nominal) {
      sum += step;
      ++used;
    }
  if (used == 0) return {};  // no step near the camera's period: the timestamps cannot tell
  const double period = sum / used;
  std::vector<double> x(n);
  std::vector<int> number(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = (t[k] - t[0]) / period;
    // A gap beyond any camera numbering saturates (ReadEveryFrame refuses it past max_frames).
    number[k] = x[k] < 1e9 ? static_cast<int>(std::lround(x[k])) : 1'000'000'000;
  }
  // Strictly increasing: where a frame rounds onto its predecessor's number, the nearer of the
  // two keeps it and the other moves by one (the earlier down when there is room, else the later
  // up). Frame 0 keeps 0.
  for (std::size_t k = 1; k < n; ++k) {
    if (number[k] > number[k - 1]) continue;
    const bool room_below = k >= 2 && number[k] - 1 > number[k - 2];
    const double cost_down = std::abs(x[k - 1] - (number[k] - 1)) + std::abs(x[k] - number[k]);
    const double cost_up = std::abs(x[k - 1] - number[k - 1]) + std::abs(x[k] - (number[k - 1] + 1));
    if (room_below && cost_down < cost_up)
      number[k - 1] = number[k] - 1;
    else
      number[k] = number[k - 1] + 1;
  }
  return number;
}

DecodedVideo ReadEveryFrame(const std::filesystem::path& path, std::int64_t max_frames, double fps,
                            const std::function<void(const cv::Mat& frame, int index)>& on_frame) {
  const std::string source = path.string();
  std::unique_ptr<VideoReader> cap;
  try {
    cap = OpenVideo(source);
  } catch (const cv::Exception& e) {
    throw InputError(source, std::string("cannot be opened as a video: ") + e.what());
  }
  if (!cap)
    throw InputError(source, "cannot be opened as a video (unreadable, or not a format FFmpeg decodes)");
  DecodedVideo v;
  v.declared = cap->DeclaredFrames();
  if (v.declared > double(max_frames))
    throw InputError(source, 0, "frames",
                     "the container declares " + FormatNumber(v.declared) + " frames, over the limit of " +
                         std::to_string(max_frames));
  cv::Mat frame;
  std::vector<double>& times = v.container_s;
  for (;;) {
    bool ok = false;
    try {
      ok = cap->Read(frame);
    } catch (const cv::Exception& e) {
      throw InputError(source, static_cast<std::size_t>(v.frames), "frames",
                       std::string("decoding failed: ") + e.what());
    }
    if (!ok || frame.empty()) break;
    if (v.frames >= max_frames)
      throw InputError(source, static_cast<std::size_t>(v.frames), "frames",
                       "more than " + std::to_string(max_frames) + " frames");
    if (frame.type() != CV_8UC3 && frame.type() != CV_8UC1)
      throw InputError(source, static_cast<std::size_t>(v.frames), "frames", "unsupported pixel format");
    v.size = frame.size();
    times.push_back(cap->Seconds());
    on_frame(frame, v.frames);
    ++v.frames;
  }
  if (v.frames == 0)
    throw InputError(source, 0, "frames", "the video has no frames (or none could be decoded)");
  const long declared = v.declared > 0 ? std::lround(v.declared) : 0;
  const bool avi = IsAvi(path);
  if (!avi) {  // AVI timestamps count packets: they never show a frame missing
    v.camera_frame = CameraFrameNumbers(times, fps);
    if (!v.camera_frame.empty()) v.skipped = v.camera_frame.back() - (v.frames - 1);
    // A jump of hours would number the frames into the millions (each a gap to hold and fill).
    if (!v.camera_frame.empty() && v.camera_frame.back() >= max_frames) {
      std::size_t at = 1;
      for (std::size_t k = 1; k < times.size(); ++k)
        if (times[k] - times[k - 1] > times[at] - times[at - 1]) at = k;
      throw InputError(source, at, "frames",
                       "the container's timestamps jump by " + FormatNumber(times[at] - times[at - 1]) +
                           " s before frame " + std::to_string(at) + ", past " + std::to_string(max_frames) +
                           " camera frames");
    }
  }
  const long allowed_short = avi ? 0 : 1;
  // No frame number: a chunk skipped mid-file and a file cut short look alike from here.
  if (v.frames + v.skipped + allowed_short < declared)
    throw InputError(source, 0, "frames",
                     "truncated or damaged: " + std::to_string(v.frames) + " of the " +
                         FormatNumber(v.declared) + " frames the container declares could be decoded");
  return v;
}

}  // namespace graspkit::analysis
