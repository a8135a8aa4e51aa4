// Generated studies read back through the toolkit's own study reader (analysis/study_io.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "graspkit/analysis/study_io.hpp"
#include "graspkit/datasets/study_generator.hpp"

namespace graspkit::datasets {
namespace {
namespace fs = std::filesystem;

TEST(StudyRoundTrip, ReaderAcceptsEveryExperiment) {
  for (const char* ex : {"displacement", "contact_force", "finger_motion"}) {
    for (bool raw : {false, true}) {
      if (raw && std::string(ex) != "contact_force") continue;
      StudyGeneratorOptions o;
      o.experiment = ex;
      o.subjects = 1;
      o.trials = 1;
      o.seed = 3;
      o.raw_volts = raw;
      o.width_px = 320;
      o.height_px = 240;
      o.progress = 0;
      o.out = fs::temp_directory_path() / ("graspkit_roundtrip_" + std::string(ex) + (raw ? "_raw_" : "_") + std::to_string(::getpid()));
      fs::remove_all(o.out);
      GenerateStudy(o);
      const auto problems = analysis::ValidateStudy(o.out);
      for (const auto& p : problems) ADD_FAILURE() << ex << ": " << p;
      const auto study = analysis::LoadStudy(o.out);
      ASSERT_EQ(study.trials.size(), 1u);
      EXPECT_EQ(study.spec.experiment, ex);
      ASSERT_TRUE(study.spec.camera.has_value());
      EXPECT_EQ(study.spec.camera->leds.size(), 3u);
      EXPECT_TRUE(study.trials[0].video.has_value());
      if (std::string(ex) == "contact_force") {
        const auto log = analysis::ReadForceLog(study.spec, study.trials[0]);
        ASSERT_EQ(log.table_N.size(), 3u);
        // Calibrated load cells before any contact weigh the 230 g object (noise, offsets ≪ 0.2 N).
        double sum = 0;
        for (int c = 0; c < 3; ++c) sum += log.table_N[c][0];
        EXPECT_NEAR(sum, 0.230 * 9.80665, 0.2) << (raw ? "raw volts" : "newtons");
      }
      fs::remove_all(o.out);
    }
  }
}

}  // namespace
}  // namespace graspkit::datasets
