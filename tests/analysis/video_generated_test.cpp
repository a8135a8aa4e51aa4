// Video analysis on a study from the generator (datasets/study_generator.hpp) against its truth:
// truth_markers.csv, truth_leds.csv and truth.yaml (read here by the test only; analysis never
// reads truth). GRASPKIT_VIDEO_STUDY=<folder> runs the same checks on any generated study.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

#include "graspkit/analysis/kinematics.hpp"
#include "graspkit/analysis/study_io.hpp"
#include "graspkit/analysis/video_trial.hpp"
#include "graspkit/datasets/study_generator.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::analysis {
namespace {
namespace fs = std::filesystem;

struct TruthRow {
  double x, y;
  bool visible;
};

std::map<std::pair<int, std::string>, TruthRow> ReadTruthMarkers(const fs::path& csv) {
  std::map<std::pair<int, std::string>, TruthRow> out;
  const std::string text = ReadFile(csv);
  std::size_t pos = text.find('\n') + 1;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string line = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? text.size() : end + 1;
    if (line.empty()) continue;
    std::vector<std::string> c;
    std::size_t s = 0;
    for (std::size_t e; (e = line.find(',', s)) != std::string::npos; s = e + 1) c.push_back(line.substr(s, e - s));
    c.push_back(line.substr(s));
    if (c.size() < 6 || c[3].empty()) continue;  // no true position (outside the view)
    out[{std::stoi(c[0]), c[2]}] = {std::stod(c[3]), std::stod(c[4]), c[5] == "1"};
  }
  return out;
}

// hidden_cap: the most hidden marker-frames (truth: a finger within half a pixel of the mark's
// rim) that may still be reported, as a fraction; a reported one must be where the truth has it.
// disp_tol_mm: the displacement tolerance (or 5 %, the larger).
// lift_err_mm: when given, collects disp_lift_mm − truth.yaml's disp_lift_mm of each trial.
void CheckStudy(const fs::path& folder, double hidden_cap = 1.0 / 50, double disp_tol_mm = 0.1,
                std::vector<double>* lift_err_mm = nullptr) {
  const Study st = LoadStudy(folder);
  ASSERT_FALSE(st.trials.empty());
  for (const auto& t : st.trials) {
    SCOPED_TRACE(t.id);
    if (!t.video) continue;
    const auto r = AnalyzeTrialVideo(st.spec, t);
    // Markers: RMS ≤ 0.1 px, no identity swaps (> 2 px from the named marker's truth), every
    // hidden frame missing, nothing reported that the truth does not have.
    const auto truth = ReadTruthMarkers(t.folder / "truth_markers.csv");
    double se = 0, hidden_se = 0;
    int n = 0, swaps = 0, hidden = 0, hidden_reported = 0;
    std::map<std::pair<int, std::string>, std::pair<double, double>> got;
    for (std::size_t i = 0; i < r.track.markers.frame.size(); ++i)
      got[{r.track.markers.frame[i], r.track.markers.marker[i]}] = {r.track.markers.x_px[i], r.track.markers.y_px[i]};
    for (const auto& [key, tr] : truth) {
      const auto it = got.find(key);
      if (it == got.end()) {
        hidden += !tr.visible;
        continue;
      }
      const double e = std::hypot(it->second.first - tr.x, it->second.second - tr.y);
      if (!tr.visible) {
        // A partly hidden mark may still be found where it is; anywhere else it is a neighbour's
        // blob taken as its own (a hidden marker's widened gate took o3's blob for o5 in S5-07).
        ++hidden;
        ++hidden_reported;
        if (e > 2.0) {
          ++swaps;
        } else {
          hidden_se += e * e;
        }
        continue;
      }
      if (e > 2.0) {
        ++swaps;
        continue;
      }
      se += e * e;
      ++n;
    }
    ASSERT_GT(n, 0);
    EXPECT_LE(std::sqrt(se / n), 0.1);
    EXPECT_EQ(swaps, 0);
    EXPECT_LE(hidden_reported, std::max(1, static_cast<int>(hidden * hidden_cap)))
        << "of " << hidden << " hidden marker-frames";
    if (hidden_reported > swaps) {
      EXPECT_LE(std::sqrt(hidden_se / (hidden_reported - swaps)), 0.5);
    }
    // LEDs: every frame.
    const auto tl = ReadLeds(t.folder / "truth_leds.csv");
    std::map<std::pair<int, std::string>, int> led;
    for (std::size_t i = 0; i < r.track.leds.frame.size(); ++i) led[{r.track.leds.frame[i], r.track.leds.led[i]}] = r.track.leds.on[i];
    int wrong = 0;
    for (std::size_t i = 0; i < tl.frame.size(); ++i)
      if (led[{tl.frame[i], tl.led[i]}] != tl.on[i]) ++wrong;
    EXPECT_EQ(wrong, 0);
    // Events and displacement (truth.yaml).
    const YAML::Node y = YAML::LoadFile((t.folder / "truth.yaml").string());
    if (st.spec.experiment == "displacement" || st.spec.experiment == "contact_force") {
      if (y["frame_contact_index"].IsScalar() && r.frame_contact_index) {
        EXPECT_NEAR(*r.frame_contact_index, y["frame_contact_index"].as<int>(), 1);
      }
      if (y["frame_contact_thumb"].IsScalar() && r.frame_contact_thumb) {
        EXPECT_NEAR(*r.frame_contact_thumb, y["frame_contact_thumb"].as<int>(), 1);
      }
      if (y["first_finger_video"].IsScalar()) {
        EXPECT_EQ(r.first_finger_video, y["first_finger_video"].as<std::string>());
      }
      // Displacement against the truth markers at the true event frames, by the thesis's definition
      // (mean over the object's top-face markers, Fig. 5.3). truth.yaml's disp_* are the base
      // centre's horizontal motion at the exact event times; the top face also tilts and the LED
      // frames lag the events by < 1 frame, so those differ by up to ~1 mm in fast lifts (reported,
      // not asserted).
      if (y["frame_contact_index"].IsScalar() && y["frame_contact_thumb"].IsScalar() && y["frame_liftoff"].IsScalar()) {
        MarkerTable tm;
        for (const auto& [key, tr] : truth) {
          tm.frame.push_back(key.first);
          tm.t_s.push_back(0);
          tm.marker.push_back(key.second);
          tm.x_px.push_back(tr.x);
          tm.y_px.push_back(tr.y);
          tm.quality.push_back(1);
        }
        const int fi = y["frame_contact_index"].as<int>(), ft = y["frame_contact_thumb"].as<int>();
        const auto want = CalcObjectDisplacement(
            ToSeries(tm, r.frames), st.spec.object.markers, r.mm_per_px, std::min(fi, ft), std::max(fi, ft),
            y["frame_liftoff"].as<int>(), VideoAnalysisOptions{}.pre_contact_frames, 0.5);
        const std::pair<std::optional<double>, std::optional<double>> pairs[3] = {
            {r.disp_first_mm, want.first_mm}, {r.disp_lift_mm, want.lift_mm}, {r.disp_total_mm, want.total_mm}};
        for (const auto& [g, w] : pairs) {
          ASSERT_TRUE(g && w);
          EXPECT_NEAR(*g, *w, std::max(disp_tol_mm, 0.05 * *w));
        }
        if (lift_err_mm && r.disp_lift_mm && y["disp_lift_mm"].IsScalar())
          lift_err_mm->push_back(*r.disp_lift_mm - y["disp_lift_mm"].as<double>());
      }
    }
  }
}

TEST(GeneratedStudy, DisplacementVideoAgainstTruth) {
  const fs::path d = fs::temp_directory_path() / ("graspkit_video_gen_" + std::to_string(::getpid()));
  fs::remove_all(d);
  datasets::StudyGeneratorOptions o;
  o.experiment = "displacement";
  o.subjects = 1;
  o.trials = 2;
  o.seed = 3;
  o.threads = 1;
  o.progress = 0;
  o.out = d;
  datasets::GenerateStudy(o);
  CheckStudy(d);
  fs::remove_all(d);
}

// The shipped video studies, tracked from their videos: every contact_force and displacement trial.
TEST(ShippedStudy, VideoAgainstTruth) {
  for (const char* e : {"contact_force", "displacement"}) {
    SCOPED_TRACE(e);
    // Touched marks (a finger over the rim) are still found here, within 0.4 px of the truth:
    // 107 of the contact_force study's 1631 hidden marker-frames. So no cap, but no swap either.
    // Displacement within 0.15 mm: in S4-08 o5 is hidden at the lift-off frame, in a lift of
    // 2.4 px a frame, and the one-frame gap fill (max_gap_frames) puts it 0.13 mm off the truth.
    std::vector<double> err;
    CheckStudy(fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / e, 1.0, 0.15, &err);
    // The lift phase against truth.yaml (the object's motion at the exact lift-off instant): the
    // position is taken halfway between the last frame with the table LED lit and the first dark
    // one, where lift-off lies. Read at the dark frame, it was +0.455 mm (contact_force) and
    // +0.24 mm (displacement) off on average: the object had been rising for up to a frame.
    // Measured now: +0.060 / −0.009 mm mean, 0.147 / 0.091 mm median |error|.
    ASSERT_GE(err.size(), 20u);
    double mean = 0;
    for (double v : err) mean += v / static_cast<double>(err.size());
    std::vector<double> a;
    for (double v : err) a.push_back(std::abs(v));
    std::sort(a.begin(), a.end());
    EXPECT_LT(std::abs(mean), 0.15);
    EXPECT_LT(a[a.size() / 2], 0.2);
  }
}

TEST(GeneratedStudy, AnyStudyFromTheEnvironment) {
  const char* p = std::getenv("GRASPKIT_VIDEO_STUDY");
  if (!p) GTEST_SKIP() << "set GRASPKIT_VIDEO_STUDY to a generated study folder";
  CheckStudy(p);
}

}  // namespace
}  // namespace graspkit::analysis
