// Finger identification (models/identify.hpp): fit time on 20 s of 1 kHz logs with Jacobians from
// ceres::Jet through the fixed-step RK4 simulation, against the baseline that differentiates the
// same simulation numerically (ceres::NumericDiffCostFunction, central differences), in one run.
// Both fit the same multiple-shooting + single-shooting problem from the same start, 2 threads.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "graspkit/datasets/gripper_logs.hpp"
#include "graspkit/models/identify.hpp"

namespace fs = std::filesystem;
using namespace graspkit;

namespace {
// chirp 5 s + prbs 5 s + steps 4 s + approach-and-press 6 s = 20 s at 1 kHz.
const std::vector<models::GripperLog>& Logs() {
  static const std::vector<models::GripperLog> logs = [] {
    const fs::path dir = fs::temp_directory_path() / ("identify_bench_" + std::to_string(::getpid()));
    datasets::GenerateGripperLogs({.seed = 1, .out = dir, .noise_scale = 1.0, .duration_scale = 2.0});
    std::vector<models::GripperLog> v;
    for (const char* n : {"chirp", "prbs", "steps", "approach"})
      v.push_back(models::ReadGripperLog(dir / (std::string(n) + ".csv")));
    fs::remove_all(dir);
    return v;
  }();
  return logs;
}

void Fit(benchmark::State& state, bool numeric) {
  models::IdentifyOptions opt;
  opt.num_threads = 2;
  opt.numeric_diff = numeric;
  std::size_t samples = 0;
  for (const auto& l : Logs()) samples += l.size();
  models::IdentifyResult r;
  for (auto _ : state) r = models::IdentifyFinger(Logs(), opt);
  std::fprintf(stderr, "%s:\n%s", numeric ? "numeric differences" : "Jets", r.report.c_str());
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["iterations"] = r.iterations;
  state.counters["x_percent"] = r.x_percent;
  for (const auto& e : r.estimates)
    if (e.name == "k_t_Nm_per_A") state.counters["k_t"] = e.value;
}

void BM_IdentifyAutoDiff(benchmark::State& s) { Fit(s, false); }
void BM_IdentifyNumericDiffBaseline(benchmark::State& s) { Fit(s, true); }
// CPU time is that of the whole process (both Ceres threads): on a shared machine it is the
// steadier measure of the work; the wall time is what the target (≤ 2 s on 2 cores) is about.
BENCHMARK(BM_IdentifyAutoDiff)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_IdentifyNumericDiffBaseline)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

// Prints the ratios of the two fits' wall and CPU times after the table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.benchmark_name().find("AutoDiff") != std::string::npos) {
        auto_s_ = r.GetAdjustedRealTime();
        auto_cpu_ = r.GetAdjustedCPUTime();
      }
      if (r.benchmark_name().find("NumericDiff") != std::string::npos) {
        numeric_s_ = r.GetAdjustedRealTime();
        numeric_cpu_ = r.GetAdjustedCPUTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (auto_s_ > 0 && numeric_s_ > 0)
      std::printf(
          "identify 20 s @ 1 kHz: wall Jet %.2f s, numeric differences %.2f s, ratio %.1fx (target <= 2 s, >= 5x);"
          " CPU Jet %.2f s, numeric %.2f s, ratio %.1fx\n",
          auto_s_, numeric_s_, numeric_s_ / auto_s_, auto_cpu_, numeric_cpu_, numeric_cpu_ / auto_cpu_);
  }

 private:
  double auto_s_ = 0, numeric_s_ = 0, auto_cpu_ = 0, numeric_cpu_ = 0;
};
}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
