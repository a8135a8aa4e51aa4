// Issue #10 on the shipped finger_motion sample: fingertip travel ratio within 0.02 and θ1..θ5
// ranges within 1° of the generator's truth, for every trial (three of the ten used to come out
// empty: a pocket of table framed by the thumb and the palm was named a marker in place of thumb_ip).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "graspkit/analysis/analyze.hpp"

namespace fs = std::filesystem;
using namespace graspkit::analysis;

TEST(FingerMotionShipped, RatioAndThetaRangesMatchTruth) {
  const fs::path study = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "finger_motion";
  AnalyzeOptions o;
  o.progress = 0;
  const StudyResult r = AnalyzeStudy(study, o);
  ASSERT_EQ(r.trials.size(), 10u);
  int measured = 0;
  for (const auto& t : r.trials) {
    ASSERT_TRUE(t.ok()) << t.trial << ": " << t.status;
    const YAML::Node truth = YAML::LoadFile((study / t.trial / "truth.yaml").string());
    ASSERT_TRUE(t.ratio_index) << t.trial << ": " << ::testing::PrintToString(t.notes);
    ++measured;
    EXPECT_NEAR(*t.ratio_index, truth["ratio_index"].as<double>(), 0.02) << t.trial;
    for (std::size_t k = 0; k < 5; ++k) {
      ASSERT_TRUE(t.theta_range_deg[k]) << t.trial << " theta" << k + 1;
      EXPECT_NEAR(*t.theta_range_deg[k], truth["theta_range_deg"][k].as<double>(), 1.0) << t.trial << " theta" << k + 1;
    }
  }
  EXPECT_EQ(measured, 10);
}
