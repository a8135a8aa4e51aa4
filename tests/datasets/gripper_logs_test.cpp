#include "graspkit/datasets/gripper_logs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/gripper_log.hpp"
#include "graspkit/models/identify.hpp"
#include "graspkit/models/yaml_io.hpp"

using namespace graspkit;
namespace fs = std::filesystem;

namespace {
fs::path TempDir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("gripper_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(GripperLogs, ShippedFilesRegenerateByteForByte) {
  const fs::path shipped = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "gripper";
  const fs::path dir = TempDir("regen");
  const auto written = datasets::GenerateGripperLogs({.seed = 1, .out = dir, .noise_scale = 1.0});
  ASSERT_EQ(written.size(), 6u);
  for (const auto& p : written) EXPECT_EQ(ReadFile(p), ReadFile(shipped / p.filename())) << p.filename();
  fs::remove_all(dir);
}

TEST(GripperLogs, SameSeedSameBytesOtherSeedOtherTruth) {
  const fs::path a = TempDir("a"), b = TempDir("b");
  datasets::GenerateGripperLogs({.seed = 7, .out = a, .noise_scale = 1.0});
  datasets::GenerateGripperLogs({.seed = 8, .out = b, .noise_scale = 1.0});
  EXPECT_NE(ReadFile(a / "truth.yaml"), ReadFile(b / "truth.yaml"));
  datasets::GenerateGripperLogs({.seed = 7, .out = b, .noise_scale = 1.0});
  EXPECT_EQ(ReadFile(a / "prbs.csv"), ReadFile(b / "prbs.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(GripperLogs, FormatAndSensorModel) {
  const fs::path dir = TempDir("fmt");
  datasets::GenerateGripperLogs({.seed = 3, .out = dir, .noise_scale = 1.0});
  const models::GripperLog log = models::ReadGripperLog(dir / "approach.csv");
  EXPECT_NEAR(log.dt_s, 1e-3, 1e-12);
  ASSERT_TRUE(log.has_force());
  // Encoder counts of 0.5 µm and ADC steps of 40/16384 N.
  for (std::size_t k = 0; k < log.size(); ++k) {
    const double counts = log.x_m[k] / 5e-7;
    ASSERT_NEAR(counts, std::round(counts), 1e-6) << k;
    const double lsb = log.f_N[k] / (40.0 / 16384);
    ASSERT_NEAR(lsb, std::round(lsb), 0.01) << k;  // printed to 10 µN
  }
  // Approach until contact: the force crosses the 0.16 N threshold and the truth says twice.
  const YAML::Node truth = LoadYamlFile(dir / "truth.yaml");
  EXPECT_EQ(truth["logs"]["approach"]["contacts"].as<int>(), 2);
  EXPECT_GT(*std::max_element(log.f_N.begin(), log.f_N.end()), 1.0);
  fs::remove_all(dir);
}

// A noise-free log (noise_scale 0: no noise, no quantisation of x and f) gives the truth to
// 0.1 % — the only model error left is the fit's RK4 at 0.5 ms against the generator's 25 µs.
TEST(GripperLogs, NoiseFreeLogsIdentifyWithin0p1Percent) {
  const fs::path dir = TempDir("clean");
  datasets::GenerateGripperLogs({.seed = 5, .out = dir, .noise_scale = 0.0});
  std::vector<models::GripperLog> logs;
  for (const char* n : {"chirp", "approach"}) logs.push_back(models::ReadGripperLog(dir / (std::string(n) + ".csv")));
  models::IdentifyOptions opt;
  opt.num_threads = 2;
  const models::IdentifyResult r = models::IdentifyFinger(logs, opt);
  const YAML::Node truth = LoadYamlFile(dir / "truth.yaml");
  int fitted = 0;
  for (const auto& e : r.estimates) {
    if (!e.fitted) continue;
    ++fitted;
    const double t = truth["parameters"][e.name].as<double>();
    EXPECT_NEAR(e.value, t, 1e-3 * std::abs(t)) << e.name;
  }
  EXPECT_EQ(fitted, 5);
  EXPECT_GT(r.x_percent, 99.9);
  fs::remove_all(dir);
}

// --out is new, empty or an earlier run's (truth.yaml, or only the logs of a run cut short before
// it): the logs were written into any folder, among whatever it held.
TEST(GripperLogs, AFolderOfOtherFilesIsRefusedAnEarlierRunReplaced) {
  const fs::path dir = TempDir("out");
  datasets::GenerateGripperLogs({.seed = 7, .out = dir, .noise_scale = 1.0});
  EXPECT_NO_THROW(datasets::GenerateGripperLogs({.seed = 8, .out = dir, .noise_scale = 1.0}));
  EXPECT_NE(ReadFile(dir / "truth.yaml").find("seed: 8"), std::string::npos);
  fs::remove(dir / "truth.yaml");  // a run cut short before its last file
  EXPECT_NO_THROW(datasets::GenerateGripperLogs({.seed = 8, .out = dir, .noise_scale = 1.0}));
  const fs::path other = TempDir("other");
  WriteFileAtomic(other / "notes.txt", "mine\n");
  try {
    datasets::GenerateGripperLogs({.seed = 1, .out = other, .noise_scale = 1.0});
    FAIL() << "a folder of other files must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--out");
    EXPECT_EQ(e.message(),
              "folder exists, is not empty and holds no earlier gripper logs (truth.yaml); refusing to write "
              "into it "
              "(give a new or empty one)");
  }
  EXPECT_FALSE(fs::exists(other / "chirp.csv"));
  fs::remove_all(dir);
  fs::remove_all(other);
}

// The reported std covers the error: over seeds 2–13 of the generator (fixed, so the test is
// deterministic), the RMS of (estimate − truth)/std is ≤ 1.5 for every fitted parameter, as it is
// ≈ 1 for an honest std (12 seeds: its standard error is ~0.2). With the residuals taken as white
// noise k_t's was 2.17 here (2.43 over 29 seeds): the quantised encoder's errors hold still with
// the finger; the Newey–West covariance (IdentifyOptions::hac_lag_s) gives 1.08, the largest 1.20
// (F_c).
TEST(GripperLogs, IdentifiedStdCoversTheErrorOverSeeds) {
  std::map<std::string, std::vector<double>> z;
  for (std::uint64_t seed = 2; seed <= 13; ++seed) {
    const fs::path dir = TempDir("cover" + std::to_string(seed));
    datasets::GenerateGripperLogs({.seed = seed, .out = dir, .noise_scale = 1.0});
    std::vector<models::GripperLog> logs;
    for (const char* n : {"chirp", "prbs", "steps", "approach"})
      logs.push_back(models::ReadGripperLog(dir / (std::string(n) + ".csv")));
    models::IdentifyOptions o;
    o.num_threads = 2;
    const models::IdentifyResult r = models::IdentifyFinger(logs, o);
    const YAML::Node truth = LoadYamlFile(dir / "truth.yaml");
    for (const auto& e : r.estimates) {
      if (!e.fitted) continue;
      ASSERT_GT(e.std, 0) << e.name << " seed " << seed;
      z[e.name].push_back((e.value - truth["parameters"][e.name].as<double>()) / e.std);
    }
    fs::remove_all(dir);
  }
  ASSERT_EQ(z.size(), 5u);
  for (const auto& [name, v] : z) {
    double ss = 0;
    for (double x : v) ss += x * x;
    const double rms = std::sqrt(ss / static_cast<double>(v.size()));
    EXPECT_LE(rms, 1.5) << name;
    EXPECT_GE(rms, 0.4) << name << ": the std is far larger than the error";
  }
}
