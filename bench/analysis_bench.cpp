// Force-analysis cost (issue #4): 1000 trials of 10 s at 200 Hz (the documented trial model of
// tests/analysis/synthetic_trials.hpp, written as a study folder once).
//   ratio 1 = analysis time / reading time (ReadForceLog of every trial, one thread) — must be ≤ 2;
//   ratio 2 = AnalyzeStudy --jobs 1 / AnalyzeStudy --jobs 2 (read + analyse) — must be ≥ 1.7 on
//             2 free cores.
// Times are wall-clock medians of 3 runs, all in one process; ratios, not absolute times, matter.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <vector>

#include "../tests/analysis/synthetic_trials.hpp"
#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/force_events.hpp"
#include "graspkit/analysis/study_io.hpp"

namespace fs = std::filesystem;
using namespace graspkit;

namespace {
double MedianSeconds(int runs, const std::function<void()>& f) {
  std::vector<double> s;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(s.begin(), s.end());
  return s[s.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  int trials = 1000;
  if (argc > 1) trials = std::max(10, std::atoi(argv[1]));
  const fs::path dir = fs::temp_directory_path() / ("graspkit-analysis-bench-" + std::to_string(trials));
  if (!fs::exists(dir / "study.yaml")) {
    std::printf("writing %d trials (10 s at 200 Hz) to %s ...\n", trials, dir.c_str());
    synth::WriteSyntheticStudy(dir, trials, 1.0, 1, 5, 10.0);
  }
  const analysis::Study study = analysis::LoadStudy(dir);
  std::vector<analysis::ForceLog> logs(study.trials.size());
  const double t_read = MedianSeconds(3, [&] {
    for (std::size_t i = 0; i < logs.size(); ++i) logs[i] = analysis::ReadForceLog(study.spec, study.trials[i]);
  });
  const analysis::ForceAnalysisOptions fo;
  const double t_analyze = MedianSeconds(3, [&] {
    for (const auto& log : logs) {
      auto ev = analysis::AnalyzeForces(log, *study.spec.forces, fo);
      benchmark::DoNotOptimize(ev);
    }
  });
  analysis::AnalyzeOptions o;
  o.progress = 0;
  o.jobs = 1;
  const double t_j1 = MedianSeconds(3, [&] { benchmark::DoNotOptimize(analysis::AnalyzeStudy(dir, o)); });
  o.jobs = 2;
  const double t_j2 = MedianSeconds(3, [&] { benchmark::DoNotOptimize(analysis::AnalyzeStudy(dir, o)); });
  std::printf("trials %zu: read %.3f s, analyse %.3f s -> analysis/read = %.2f (issue: <= 2)\n", logs.size(), t_read,
              t_analyze, t_analyze / t_read);
  std::printf("AnalyzeStudy jobs 1: %.3f s, jobs 2: %.3f s -> speed-up = %.2f (issue: >= 1.7 on 2 cores)\n", t_j1, t_j2,
              t_j1 / t_j2);
  return 0;
}
