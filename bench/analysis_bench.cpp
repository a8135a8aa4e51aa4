// Force-analysis cost (issue #4): 1000 trials of 10 s at 200 Hz (the documented trial model of
// tests/analysis/synthetic_trials.hpp, written as a study folder once).
//   ratio 1 = analysis time / reading time (ReadForceLog of every trial, one thread) — must be ≤ 2;
//   ratio 2 = AnalyzeStudy --jobs 1 / AnalyzeStudy --jobs 2 (read + analyse) — must be ≥ 1.7 on
//             2 free cores.
// Times are wall-clock medians of 3 runs, all in one process; ratios, not absolute times, matter.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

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
double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
// Median wall time of `runs` calls; *cpu gets the median process CPU time (for one-thread work
// the CPU time is the work itself, insensitive to other processes on a shared machine).
double MedianSeconds(int runs, const std::function<void()>& f, double* cpu = nullptr) {
  std::vector<double> s, c;
  for (int r = 0; r < runs; ++r) {
    const double c0 = CpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    c.push_back(CpuSeconds() - c0);
  }
  std::sort(s.begin(), s.end());
  std::sort(c.begin(), c.end());
  if (cpu) *cpu = c[c.size() / 2];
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
  double c_read = 0, c_analyze = 0;
  const double t_read = MedianSeconds(3, [&] {
    for (std::size_t i = 0; i < logs.size(); ++i) logs[i] = analysis::ReadForceLog(study.spec, study.trials[i]);
  }, &c_read);
  const analysis::ForceAnalysisOptions fo;
  const double t_analyze = MedianSeconds(3, [&] {
    for (const auto& log : logs) {
      auto ev = analysis::AnalyzeForces(log, *study.spec.forces, fo);
      benchmark::DoNotOptimize(ev);
    }
  }, &c_analyze);
  analysis::AnalyzeOptions o;
  o.progress = 0;
  o.jobs = 1;
  const double t_j1 = MedianSeconds(3, [&] { benchmark::DoNotOptimize(analysis::AnalyzeStudy(dir, o)); });
  o.jobs = 2;
  const double cpu0 = CpuSeconds();
  const double t_j2 = MedianSeconds(3, [&] { benchmark::DoNotOptimize(analysis::AnalyzeStudy(dir, o)); });
  const double cpu_per_run = (CpuSeconds() - cpu0) / 3;
  std::printf("trials %zu: read %.3f s wall / %.3f s CPU, analyse %.3f s wall / %.3f s CPU -> analysis/read = %.2f "
              "wall, %.2f CPU (issue: <= 2)\n",
              logs.size(), t_read, c_read, t_analyze, c_analyze, t_analyze / t_read, c_analyze / c_read);
  std::printf("AnalyzeStudy jobs 1: %.3f s, jobs 2: %.3f s -> speed-up = %.2f (issue: >= 1.7 on 2 cores)\n", t_j1, t_j2,
              t_j1 / t_j2);
  // On a loaded machine the second thread gets no core of its own; CPU/wall shows how many
  // cores the parallel run actually had (≈ 2 means the speed-up is limited by the machine).
  std::printf("jobs 2: CPU time / wall time = %.2f (cores actually obtained)\n", cpu_per_run / t_j2);
  return 0;
}
