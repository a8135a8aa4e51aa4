// forces.csv parse throughput: graspkit's strict in-place reader (ReadForceLog → ParseCsv, with
// every check on: numbers, finiteness, ragged rows, strictly increasing time, sample rate) against
// a baseline reader (std::getline per line, std::getline(',') per cell, std::stod), on the same
// ~50 MB generated file, in one run. Prints MB/s for both and the ratio.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "graspkit/analysis/study_io.hpp"
#include "graspkit/models/file_io.hpp"

namespace fs = std::filesystem;
using namespace graspkit;

namespace {

fs::path g_file;
std::size_t g_bytes = 0;

// A 1 kHz, 6-column log like the generator writes (shortest round-trip numbers of noisy signals).
void MakeFile(std::size_t target_bytes) {
  g_file = fs::temp_directory_path() / ("graspkit_csv_bench_" + std::to_string(::getpid()) + ".csv");
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);  // portability of the values does not matter here
  std::string out = "t_s,index_N,thumb_N,load1_N,load2_N,load3_N\n";
  out.reserve(target_bytes + 256);
  for (std::size_t i = 0; out.size() < target_bytes; ++i) {
    const double t = static_cast<double>(i) / 1000.0;
    const double f = t > 1.0 ? 1.6 : 0.0;
    const double row[6] = {t, f + noise(rng), f + noise(rng), 0.77 + noise(rng), 0.77 + noise(rng), 0.77 + noise(rng)};
    for (int c = 0; c < 6; ++c) {
      if (c) out += ',';
      out += FormatNumber(row[c]);
    }
    out += '\n';
  }
  WriteFileAtomic(g_file, out);
  g_bytes = out.size();
}

analysis::ForcesSpec Spec() {
  analysis::ForcesSpec f;
  f.rate_hz = 1000;
  f.index.column = "index_N";
  f.thumb.column = "thumb_N";
  f.table = {{"load1_N"}, {"load2_N"}, {"load3_N"}};
  return f;
}

void BM_Graspkit(benchmark::State& state) {
  const auto spec = Spec();
  for (auto _ : state) {
    analysis::ForceLog log = analysis::ReadForceLog(spec, g_file);
    benchmark::DoNotOptimize(log.t_s.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * g_bytes));
}

// The baseline the issue names: line by line with std::getline, cells with std::getline(',')
// and std::stod, into the same columns.
void BM_GetlineStod(benchmark::State& state) {
  for (auto _ : state) {
    std::ifstream in(g_file);
    std::string line, cell;
    std::getline(in, line);
    std::vector<std::vector<double>> cols(6);
    while (std::getline(in, line)) {
      std::istringstream ss(line);
      for (std::size_t c = 0; c < 6 && std::getline(ss, cell, ','); ++c) cols[c].push_back(std::stod(cell));
    }
    benchmark::DoNotOptimize(cols[0].data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * g_bytes));
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      const auto it = r.counters.find("bytes_per_second");
      if (it != r.counters.end()) mbps[r.benchmark_name()] = it->second.value / 1e6;
    }
  }
  std::map<std::string, double> mbps;
};

}  // namespace

BENCHMARK(BM_Graspkit)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_GetlineStod)->Unit(benchmark::kMillisecond)->MinTime(2.0);

int main(int argc, char** argv) {
  MakeFile(std::size_t{50} << 20);
  benchmark::Initialize(&argc, argv);
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  const double fast = rep.mbps["BM_Graspkit/min_time:2.000"], base = rep.mbps["BM_GetlineStod/min_time:2.000"];
  std::printf("\nforces.csv (%.1f MB, 6 columns): graspkit %.0f MB/s, getline+stod %.0f MB/s, ratio %.1fx\n",
              static_cast<double>(g_bytes) / 1e6, fast, base, base > 0 ? fast / base : 0.0);
  fs::remove(g_file);
  benchmark::Shutdown();
  return 0;
}
