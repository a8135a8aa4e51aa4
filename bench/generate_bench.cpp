// Generation speed of `grasp generate` (issue #3: 100 contact_force trials with video < 60 s).
// Runs, in one process, 100 contact_force trials (5 subjects × 20) at the default 640 × 480
// MJPG, the same without video (the model + forces alone), and prints the times and the ratio.
// Plain timing rather than Google Benchmark loops: one run of this size is already ~seconds.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <filesystem>

#include "graspkit/datasets/study_generator.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / "graspkit_generate_bench";
  auto run = [&](bool video, const char* codec, int threads) {
    fs::remove_all(tmp);
    graspkit::datasets::StudyGeneratorOptions o;
    o.experiment = "contact_force";
    o.subjects = 5;
    o.trials = 20;
    o.seed = 1;
    o.out = tmp;
    o.video = video;
    o.codec = codec;
    o.threads = threads;
    o.progress = 0;
    const std::clock_t c0 = std::clock();
    const auto r = graspkit::datasets::GenerateStudy(o);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf("%-34s threads=%d  %3zu trials  %5zu frames  %6.1f MB  wall %6.2f s  cpu %6.2f s\n",
                video ? (std::string("video ") + codec).c_str() : "no video (model + forces)", threads,
                r.trial_ids.size(), r.frames, r.bytes / 1e6, r.seconds, cpu);
    return threads == 1 ? cpu : r.seconds;
  };
  const int threads = argc > 1 ? std::atoi(argv[1]) : 0;
  const double t_novideo = run(false, "mjpg", threads);
  const double t_mjpg = run(true, "mjpg", threads);
  const double t_mjpg1 = run(true, "mjpg", 1);
  // On a shared machine wall time depends on the load; single-thread CPU time is the figure
  // that says whether one core generates the 100 trials within the 60 s budget.
  std::printf("video / no-video wall ratio: %.1f; single-thread MJPG CPU: %.2f s (limit 60 s)\n", t_mjpg / t_novideo, t_mjpg1);
  fs::remove_all(tmp);
  return t_mjpg1 < 60.0 ? 0 : 1;
}
