// The issue's accuracy claims on a study made by the dataset generator (datasets/, human grasp
// model of models/human_grasp.hpp) and scored against its truth.yaml, through the same entry point
// as `grasp analyze` (AnalyzeStudy + WriteStudyTables). truth.yaml is read by the test only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/results.hpp"
#include "graspkit/datasets/study_generator.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/yaml_io.hpp"

namespace graspkit::analysis {
namespace {

namespace fs = std::filesystem;

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

TEST(ForceGeneratedStudy, MeetsIssueAccuracyAgainstGeneratorTruth) {
  const fs::path dir = fs::path(GRASPKIT_BINARY_DIR) / "test-tmp" / "force-generated";
  fs::remove_all(dir);
  datasets::StudyGeneratorOptions g;
  g.experiment = "contact_force";
  g.subjects = 5;
  g.trials = 8;  // two passes through the designated {none, index, none, thumb} cells
  g.seed = 4;
  g.out = dir / "study";
  g.video = false;
  g.threads = 2;
  g.progress = 0;
  datasets::GenerateStudy(g);

  AnalyzeOptions o;
  o.progress = 0;
  const StudyResult r = AnalyzeStudy(g.out, o);
  fs::create_directories(dir / "out");
  WriteFileAtomic(dir / "out" / "index.html", "an earlier run's page");
  WriteFileAtomic(dir / "out" / "run.yaml", "format: grasp-run/1\n");
  WriteStudyTables(r, dir / "out");
  // The earlier page described the earlier tables: it goes with them (the report writes a new one).
  EXPECT_FALSE(fs::exists(dir / "out" / "index.html"));
  ASSERT_EQ(r.trials.size(), 40u);
  std::vector<double> ei, et;
  int first = 0, pattern = 0, force_n = 0, force_ok = 0, lift = 0;
  for (const auto& t : r.trials) {
    SCOPED_TRACE(t.trial);
    ASSERT_EQ(t.status, "ok");
    const YAML::Node truth = LoadYamlFile(g.out / t.trial / "truth.yaml");
    ei.push_back(std::abs(*t.t_contact_index_s - truth["t_contact_index_s"].as<double>()));
    et.push_back(std::abs(*t.t_contact_thumb_s - truth["t_contact_thumb_s"].as<double>()));
    first += t.first_finger == truth["first_finger"].as<std::string>();
    pattern += t.pattern == truth["pattern"].as<std::string>();
    if (truth["first_force_mean_N"].IsScalar() && truth["first_force_mean_N"].as<std::string>() != "~" &&
        !truth["first_force_mean_N"].IsNull()) {
      ++force_n;
      force_ok += t.first_force_mean_N &&
                  std::abs(*t.first_force_mean_N - truth["first_force_mean_N"].as<double>()) <= 0.02;
    }
    lift += t.t_liftoff_s && std::abs(*t.t_liftoff_s - truth["t_liftoff_s"].as<double>()) <= 0.010;
  }
  const double n = static_cast<double>(r.trials.size());
  std::printf("generated study (40 trials): contact |err| index median %.2f ms p95 %.2f ms, thumb median %.2f ms "
              "p95 %.2f ms; first finger %d/40, pattern %d/40, first-force %d/%d, lift-off %d/40\n",
              Quantile(ei, 0.5) * 1e3, Quantile(ei, 0.95) * 1e3, Quantile(et, 0.5) * 1e3, Quantile(et, 0.95) * 1e3,
              first, pattern, force_ok, force_n, lift);
  EXPECT_LE(Quantile(ei, 0.5), 0.0025);
  EXPECT_LE(Quantile(ei, 0.95), 0.010);
  EXPECT_LE(Quantile(et, 0.5), 0.0025);
  EXPECT_LE(Quantile(et, 0.95), 0.010);
  EXPECT_GE(first, 0.97 * n);
  EXPECT_GE(pattern, 0.90 * n);
  EXPECT_GE(force_ok, 0.95 * force_n);
  EXPECT_GE(lift, 0.95 * n);

  // The tables add up: every ok trial counted once in first_finger_counts and patterns.
  int counted = 0, pattern_counted = 0;
  for (const auto& c : CountFirstFingers(r)) counted += c.n();
  for (const auto& c : CountPatterns(r)) pattern_counted += c.n();
  EXPECT_EQ(counted, 40);
  EXPECT_EQ(pattern_counted, 40);
  EXPECT_TRUE(fs::exists(dir / "out" / "first_force.csv"));
}

// The pooling of first_force.csv (and the report's Fig. 5.10) against the closed form: trials of
// 3 samples at 1 N (SD 0) and 1 sample at 5 N are the samples {1, 1, 1, 5}: mean 2 N, SD 2 N.
TEST(PoolMeanSd, IsTheMeanAndSdOfAllSamples) {
  const auto [mean, sd] = PoolMeanSd({{3, 1.0, 0.0}, {1, 5.0, 0.0}});
  EXPECT_DOUBLE_EQ(mean, 2.0);
  EXPECT_DOUBLE_EQ(sd, 2.0);
  // With spread inside the trials: {0.9, 1.1} and {2.9, 3.1} (each SD sqrt(0.02)), all four samples.
  const std::vector<double> all = {0.9, 1.1, 2.9, 3.1};
  double ss = 0;
  for (double v : all) ss += (v - 2.0) * (v - 2.0);
  const auto [m2, s2] = PoolMeanSd({{2, 1.0, std::sqrt(0.02)}, {2, 3.0, std::sqrt(0.02)}});
  EXPECT_NEAR(m2, 2.0, 1e-12);
  EXPECT_NEAR(s2, std::sqrt(ss / 3), 1e-12);
  EXPECT_TRUE(std::isnan(PoolMeanSd({}).first));
}

// The shipped contact_force study, forces only, against its truth.yaml: every contact within
// 10 ms and every first finger right. Before the drift test (ForceAnalysisOptions::
// drift_window_s) S2-03's thumb, whose gauge drifted 4.5 mN in 0.2 s, was put at 0.45 s
// against a truth of 1.158 s.
TEST(ForceShippedStudy, EveryContactAndFirstFingerMatchesTruth) {
  const fs::path study = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "contact_force";
  AnalyzeOptions o;
  o.progress = 0;
  o.use_video = false;
  const StudyResult r = AnalyzeStudy(study, o);
  ASSERT_EQ(r.trials.size(), 40u);
  int first = 0;
  for (const auto& t : r.trials) {
    SCOPED_TRACE(t.trial);
    ASSERT_EQ(t.status, "ok");
    const YAML::Node truth = LoadYamlFile(study / t.trial / "truth.yaml");
    ASSERT_TRUE(t.t_contact_index_s && t.t_contact_thumb_s);
    EXPECT_NEAR(*t.t_contact_index_s, truth["t_contact_index_s"].as<double>(), 0.010);
    EXPECT_NEAR(*t.t_contact_thumb_s, truth["t_contact_thumb_s"].as<double>(), 0.010);
    first += t.first_finger == truth["first_finger"].as<std::string>();
  }
  EXPECT_EQ(first, 40);
}

}  // namespace
}  // namespace graspkit::analysis
