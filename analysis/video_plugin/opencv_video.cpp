// libgraspkit_video.so: the only graspkit code that links opencv_videoio (see
// graspkit/analysis/video_io.hpp for why it is a plugin). A thin adapter over cv::VideoCapture
// and cv::VideoWriter with the FFmpeg backend.
#include <memory>
#include <string>

#include <opencv2/videoio.hpp>

#include "graspkit/analysis/video_io.hpp"

namespace {

using graspkit::analysis::VideoBackend;
using graspkit::analysis::VideoReader;
using graspkit::analysis::VideoWriter;

class CaptureReader final : public VideoReader {
 public:
  explicit CaptureReader(const std::string& path) : cap_(path, cv::CAP_FFMPEG) {}
  bool IsOpened() const { return cap_.isOpened(); }
  bool Read(cv::Mat& frame) override { return cap_.read(frame); }
  double DeclaredFrames() const override { return cap_.get(cv::CAP_PROP_FRAME_COUNT); }
  double Seconds() const override { return cap_.get(cv::CAP_PROP_POS_MSEC) / 1000.0; }

 private:
  cv::VideoCapture cap_;
};

class FfmpegWriter final : public VideoWriter {
 public:
  // FFmpeg explicitly: its MJPEG output decodes everywhere and is byte-deterministic.
  FfmpegWriter(const std::string& path, const std::string& fourcc, double fps, cv::Size size)
      : w_(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), fps,
           size, true) {}
  bool IsOpened() const { return w_.isOpened(); }
  void Write(const cv::Mat& bgr) override { w_.write(bgr); }
  void Close() override { w_.release(); }

 private:
  cv::VideoWriter w_;
};

class FfmpegBackend final : public VideoBackend {
 public:
  std::unique_ptr<VideoReader> Open(const std::string& path) override {
    auto r = std::make_unique<CaptureReader>(path);
    if (!r->IsOpened()) return nullptr;
    return r;
  }
  std::unique_ptr<VideoWriter> Create(const std::string& path, const std::string& fourcc, double fps,
                                      cv::Size size) override {
    if (fourcc.size() != 4) return nullptr;
    auto w = std::make_unique<FfmpegWriter>(path, fourcc, fps, size);
    if (!w->IsOpened()) return nullptr;
    return w;
  }
};

}  // namespace

extern "C" __attribute__((visibility("default"))) VideoBackend* graspkit_video_backend_v2() {
  static FfmpegBackend backend;
  return &backend;
}
