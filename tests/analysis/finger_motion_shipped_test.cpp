// Issue #10 on the shipped finger_motion sample: fingertip travel ratio within 0.02 and θ1..θ5
// ranges within 1° of the generator's truth, for every trial (three of the ten used to come out
// empty: a pocket of table framed by the thumb and the palm was named a marker in place of thumb_ip).
// Contacts that began before the video are left unknown.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/study_io.hpp"
#include "graspkit/analysis/video_trial.hpp"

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
    // The object is held from the first frame (truth: no contact instants, no first finger): those
    // cells stay empty and a note says why (they read "both" at 0 s).
    EXPECT_TRUE(truth["first_finger"].IsNull() && truth["t_contact_index_s"].IsNull()) << t.trial;
    EXPECT_EQ(t.first_finger, "") << t.trial;
    EXPECT_EQ(t.first_finger_video, "") << t.trial;
    EXPECT_FALSE(t.t_contact_index_s || t.t_contact_thumb_s || t.t_contact_index_video_s) << t.trial;
    EXPECT_NE(::testing::PrintToString(t.notes).find("both contacts began before the video"),
              std::string::npos)
        << t.trial;
    ++measured;
    EXPECT_NEAR(*t.ratio_index, truth["ratio_index"].as<double>(), 0.02) << t.trial;
    for (std::size_t k = 0; k < 5; ++k) {
      ASSERT_TRUE(t.theta_range_deg[k]) << t.trial << " theta" << k + 1;
      EXPECT_NEAR(*t.theta_range_deg[k], truth["theta_range_deg"][k].as<double>(), 1.0) << t.trial << " theta" << k + 1;
    }
  }
  EXPECT_EQ(measured, 10);
  // The video analysis says so too (the report then draws no trajectory with a "before contact").
  const Study st = LoadStudy(study);
  const VideoTrialResult v = AnalyzeTrialVideo(st.spec, st.trials.front());
  EXPECT_TRUE(v.contact_before_video);
  EXPECT_FALSE(v.frame_contact_index || v.frame_contact_thumb);
}
