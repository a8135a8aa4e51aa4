// Tracking throughput vs a plain cv::VideoCapture::read loop over the same file, in one run, for
// MJPG (.avi) and FFV1 (.mkv) at 640×480 (issue #10's target: ≥ 70 % of the decode-only rate).
// The video: 5 bright object markers drifting, 3 LEDs switching, noise σ = 2, 300 frames.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "../tests/analysis/synth_frames.hpp"
#include "graspkit/analysis/tracking.hpp"

namespace {
namespace fs = std::filesystem;
using namespace graspkit;

constexpr int kFrames = 300;

analysis::TrackTargets Targets() {
  analysis::TrackTargets t;
  t.object = {"o1", "o2", "o3", "o4", "o5"};
  t.leds = {{"object_table", {24, 20, 7}}, {"index_object", {64, 20, 7}}, {"thumb_object", {104, 20, 7}}};
  t.fps = 30;
  t.polarity = "bright";
  return t;
}

fs::path MakeVideo(const std::string& fourcc, const std::string& ext) {
  const fs::path p = fs::temp_directory_path() / ("graspkit_track_bench_" + fourcc + ext);
  if (fs::exists(p)) return p;
  cv::VideoWriter w(p.string(), cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), 30,
                    cv::Size(640, 480), true);
  if (!w.isOpened()) throw std::runtime_error("cannot write " + p.string());
  cv::RNG rng(12345);
  const auto t = Targets();
  for (int k = 0; k < kFrames; ++k) {
    cv::Mat f(480, 640, CV_32F, cv::Scalar(50));
    testing::DrawDisc(f, {320 + 0.2 * k, 240, 90, 80});
    static const double ox[5] = {-60, 0, 0, 30, 60}, oy[5] = {0, -40, 40, 0, 10};
    for (int m = 0; m < 5; ++m) testing::DrawDisc(f, {320 + ox[m] + 0.2 * k, 240 + oy[m] + 0.05 * k, 5, 215});
    int i = 0;
    for (const auto& [name, s] : t.leds) testing::DrawDisc(f, {s.x_px, s.y_px, s.r_px, (k / 40 + i++) % 2 ? 250.0 : 70.0});
    cv::Mat noise(480, 640, CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 2.0);
    f += noise;
    cv::Mat g, c;
    f.convertTo(g, CV_8U);
    cv::cvtColor(g, c, cv::COLOR_GRAY2BGR);
    w.write(c);
  }
  return p;
}

void Decode(benchmark::State& state, const std::string& fourcc, const std::string& ext) {
  const auto p = MakeVideo(fourcc, ext);
  std::int64_t frames = 0;
  for (auto _ : state) {
    cv::VideoCapture cap(p.string(), cv::CAP_FFMPEG);
    cv::Mat f;
    while (cap.read(f)) ++frames;
    benchmark::DoNotOptimize(f.data);
  }
  state.SetItemsProcessed(frames);
  state.counters["fps"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
}

void Track(benchmark::State& state, const std::string& fourcc, const std::string& ext) {
  const auto p = MakeVideo(fourcc, ext);
  std::int64_t frames = 0;
  for (auto _ : state) {
    const auto v = analysis::TrackVideo(p, Targets());
    frames += v.frames;
    benchmark::DoNotOptimize(v.markers.x_px.data());
  }
  state.SetItemsProcessed(frames);
  state.counters["fps"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(Decode, MJPG, std::string("MJPG"), std::string(".avi"))->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK_CAPTURE(Track, MJPG, std::string("MJPG"), std::string(".avi"))->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK_CAPTURE(Decode, FFV1, std::string("FFV1"), std::string(".mkv"))->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK_CAPTURE(Track, FFV1, std::string("FFV1"), std::string(".mkv"))->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// Prints tracking / decode-only ratio per codec after the runs.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      const auto it = r.counters.find("fps");
      if (it != r.counters.end()) rate_[r.benchmark_name()] = it->second;
      // Frames per CPU-second of the whole process (decoder threads included): robust to other
      // processes competing for the cores, which the wall-clock rate is not.
      if (it != r.counters.end() && r.cpu_accumulated_time > 0)
        cpu_rate_[r.benchmark_name()] = it->second * r.real_accumulated_time / r.cpu_accumulated_time;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const char* c : {"MJPG", "FFV1"}) {
      const std::string d = std::string("Decode/") + c + "/min_time:2.000/real_time",
                        t = std::string("Track/") + c + "/min_time:2.000/real_time";
      if (rate_.count(d) && rate_.count(t))
        std::printf("%s 640x480: decode-only %.0f fps, tracking %.0f fps, ratio %.2f wall-clock, %.2f per CPU-second "
                    "(target >= 0.70)\n", c, rate_[d], rate_[t], rate_[t] / rate_[d], cpu_rate_[t] / cpu_rate_[d]);
    }
  }

 private:
  std::map<std::string, double> rate_, cpu_rate_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
  return 0;
}
