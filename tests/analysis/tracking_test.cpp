// Marker tracking and LED states on synthetic frames with known truth (synth_frames.hpp).
#include "graspkit/analysis/tracking.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "graspkit/analysis/assignment.hpp"
#include "graspkit/models/error.hpp"
#include "synth_frames.hpp"

namespace graspkit::analysis {
namespace {
using graspkit::testing::Disc;
using graspkit::testing::DrawDisc;
using graspkit::testing::NoiseSource;
using graspkit::testing::Quantise;

double BruteForce(const std::vector<std::vector<double>>& c) {
  std::vector<int> p(c[0].size());
  std::iota(p.begin(), p.end(), 0);
  double best = 1e300;
  do {
    double s = 0;
    for (std::size_t i = 0; i < c.size(); ++i) s += c[i][p[i]];
    best = std::min(best, s);
  } while (std::next_permutation(p.begin(), p.end()));
  return best;
}

TEST(Assignment, MatchesBruteForceOnRandomMatrices) {
  NoiseSource rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 1 + trial % 6, m = n + trial % 3;
    std::vector<std::vector<double>> c(n, std::vector<double>(m));
    for (auto& r : c)
      for (auto& v : r) v = std::floor(rng.Uniform() * 100);
    const auto a = SolveAssignment(c);
    double s = 0;
    std::vector<int> used(m, 0);
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(a[i], 0);
      ASSERT_EQ(used[a[i]]++, 0);
      s += c[i][a[i]];
    }
    EXPECT_DOUBLE_EQ(s, BruteForce(c)) << "trial " << trial;
    // The transposed problem (more rows than columns) gives the same optimum.
    std::vector<std::vector<double>> t(m, std::vector<double>(n));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) t[j][i] = c[i][j];
    const auto b = SolveAssignment(t);
    double st = 0;
    int matched = 0;
    for (int j = 0; j < m; ++j)
      if (b[j] >= 0) st += t[j][b[j]], ++matched;
    EXPECT_EQ(matched, n);
    EXPECT_DOUBLE_EQ(st, s);
  }
}

TEST(Assignment, InfeasiblePairsAreLeftUnmatched) {
  const double X = kInfeasibleCost;
  const auto a = SolveAssignment({{1, X}, {X, X}, {X, 2}});
  EXPECT_EQ(a, (std::vector<int>{0, -1, 1}));
  // A feasible pair is never given up to lower the sum: row 0 could take column 0 cheaply, but then
  // row 1 (only column 0 feasible) would go unmatched.
  const auto b = SolveAssignment({{1, 50}, {2, X}});
  EXPECT_EQ(b, (std::vector<int>{1, 0}));
}

TEST(RefineCentroid, SubPixelRmsAtDefaultNoise) {
  // Default noise σ = 2 grey levels, contrast 160, radius 5 px — the generator's defaults.
  NoiseSource rng(42);
  for (double sigma : {2.0, 4.0}) {
    double se = 0;
    int n = 0;
    for (int i = 0; i < 200; ++i) {
      cv::Mat f(64, 64, CV_32F, cv::Scalar(60));
      const Disc d{32 + rng.Uniform() - 0.5, 32 + rng.Uniform() - 0.5, 4 + 2 * rng.Uniform(), 220};
      DrawDisc(f, d);
      const cv::Mat g = Quantise(f, sigma, rng);
      const auto b = RefineCentroid(g, 31.0, 33.0, int(std::ceil(1.5 * d.r + 2)), true, EstimateNoiseSigma(g));
      ASSERT_TRUE(b);
      se += (b->x_px - d.x) * (b->x_px - d.x) + (b->y_px - d.y) * (b->y_px - d.y);
      ++n;
    }
    const double rms = std::sqrt(se / n);
    RecordProperty("rms_px_sigma" + std::to_string(int(sigma)), std::to_string(rms));
    EXPECT_LE(rms, sigma <= 2.0 ? 0.1 : 0.15) << "sigma " << sigma;
  }
}

// A scene: five object markers on a row that drift right, one hidden by an occluder for a while,
// three LEDs that switch at known frames.
struct Scene {
  int frames = 60;
  double sigma = 2.0;
  bool dark = false;
  bool occluder = true;
  std::vector<std::vector<Disc>> truth;  // per frame, per marker (o1..o5)
  std::vector<std::vector<bool>> visible;
  std::map<std::string, std::vector<int>> led_on;
  std::vector<cv::Mat> images;
  TrackTargets targets;
};

Scene MakeScene(int frames, double sigma, bool dark, bool occluder, bool bgr = false) {
  Scene s;
  s.frames = frames;
  s.sigma = sigma;
  s.dark = dark;
  s.targets.object = {"o1", "o2", "o3", "o4", "o5"};
  s.targets.leds = {{"object_table", {24, 20, 7}}, {"index_object", {64, 20, 7}}, {"thumb_object", {104, 20, 7}}};
  s.targets.polarity = "auto";
  s.targets.fps = 30;
  NoiseSource rng(1234);
  const double bg = dark ? 200 : 50, mk = dark ? 30 : 215;
  for (int k = 0; k < frames; ++k) {
    cv::Mat f(480, 640, CV_32F, cv::Scalar(bg));
    // The object top face (a lighter disc for bright marks, darker for dark) under the markers.
    DrawDisc(f, {320 + 0.3 * k, 240, 90, dark ? 170.0 : 80.0});
    std::vector<Disc> ds;
    std::vector<bool> vis;
    for (int m = 0; m < 5; ++m) {
      // Markers on a cross: o1 left, o2 top/o3 bottom share x (a tie: top first), o4, o5 right.
      static const double ox[5] = {-60, 0, 0, 30, 60}, oy[5] = {0, -40, 40, 0, 10};
      const double t = k / 30.0;
      Disc d{320 + ox[m] + 0.3 * k + 2.0 * std::sin(3 * t), 240 + oy[m] + 1.5 * t * t, 5.0, mk};
      DrawDisc(f, d);
      ds.push_back(d);
      vis.push_back(true);
    }
    // An occluder (the hand) covers o5 completely in frames 20..29.
    if (occluder && k >= 20 && k < 30) {
      cv::rectangle(f, cv::Rect(int(ds[4].x) - 12, int(ds[4].y) - 12, 30, 30), cv::Scalar(bg + (dark ? -20 : 20)), cv::FILLED);
      vis[4] = false;
    }
    const int on_index = k >= 15, on_thumb = k >= 18, on_table = k < 40;
    s.led_on["index_object"].push_back(on_index);
    s.led_on["thumb_object"].push_back(on_thumb);
    s.led_on["object_table"].push_back(on_table);
    for (const auto& [name, spot] : s.targets.leds)
      DrawDisc(f, {spot.x_px, spot.y_px, spot.r_px, s.led_on[name].back() ? 250.0 : 70.0});
    s.images.push_back(Quantise(f, sigma, rng, bgr));
    s.truth.push_back(ds);
    s.visible.push_back(vis);
  }
  return s;
}

void CheckTracks(const Scene& s, const VideoTrack& v, double max_rms) {
  std::map<std::pair<int, std::string>, std::pair<double, double>> rows;
  for (std::size_t i = 0; i < v.markers.frame.size(); ++i)
    rows[{v.markers.frame[i], v.markers.marker[i]}] = {v.markers.x_px[i], v.markers.y_px[i]};
  double se = 0;
  int n = 0, swaps = 0, missing_ok = 0, hidden = 0;
  for (int k = 0; k < s.frames; ++k)
    for (int m = 0; m < 5; ++m) {
      const std::string name = std::string("o").append(std::to_string(m + 1));  // GCC 12 -Wrestrict false positive otherwise
      auto it = rows.find({k, name});
      if (!s.visible[k][m]) {
        ++hidden;
        if (it == rows.end()) ++missing_ok;
        continue;
      }
      ASSERT_NE(it, rows.end()) << "frame " << k << " " << name << " not reported";
      const double dx = it->second.first - s.truth[k][m].x, dy = it->second.second - s.truth[k][m].y;
      if (std::hypot(dx, dy) > 2.0) ++swaps;
      se += dx * dx + dy * dy;
      ++n;
    }
  EXPECT_EQ(swaps, 0);
  EXPECT_EQ(missing_ok, hidden) << "every occluded frame must be reported missing";
  EXPECT_LE(std::sqrt(se / n), max_rms);
}

void CheckLeds(const Scene& s, const VideoTrack& v) {
  int wrong = 0;
  for (std::size_t i = 0; i < v.leds.frame.size(); ++i)
    if (s.led_on.at(v.leds.led[i])[v.leds.frame[i]] != v.leds.on[i]) ++wrong;
  EXPECT_EQ(v.leds.frame.size(), 3u * s.frames);
  EXPECT_EQ(wrong, 0);
}

TEST(TrackFrames, BrightMarksWithOcclusionAndLeds) {
  const Scene s = MakeScene(60, 2.0, false, true);
  const auto v = TrackFrames(s.images, {}, s.targets);
  EXPECT_TRUE(v.bright);
  EXPECT_EQ(v.init_frame, 0);
  CheckTracks(s, v, 0.1);
  CheckLeds(s, v);
  EXPECT_DOUBLE_EQ(v.markers.t_s.back(), 59 / 30.0);
}

TEST(TrackFrames, DarkMarksDetectedAutomaticallyOnColourFrames) {
  const Scene s = MakeScene(40, 2.0, true, true, /*bgr=*/true);
  const auto v = TrackFrames(s.images, {}, s.targets);
  EXPECT_FALSE(v.bright);
  CheckTracks(s, v, 0.1);
  CheckLeds(s, v);
}

TEST(TrackFrames, NamesByLayoutTieTopFirst) {
  const Scene s = MakeScene(1, 1.0, false, false);
  const auto v = TrackFrames(s.images, {}, s.targets);
  ASSERT_EQ(v.markers.frame.size(), 5u);
  std::map<std::string, double> y;
  for (std::size_t i = 0; i < 5; ++i) y[v.markers.marker[i]] = v.markers.y_px[i];
  EXPECT_LT(y["o2"], y["o3"]);  // same x: top first
}

TEST(TrackFrames, TemplateLayoutOverridesLeftToRight) {
  Scene s = MakeScene(3, 1.0, false, false);
  // The template names the markers in another order (mm, same axes as the image, any scale).
  s.targets.object = {"a", "b", "c", "d", "e"};
  s.targets.object_layout_mm = {{"a", {30, 0}}, {"b", {-30, 0}}, {"c", {0, -20}}, {"d", {0, 20}}, {"e", {15, 5}}};
  const auto v = TrackFrames(s.images, {}, s.targets);
  std::map<std::string, double> x;
  for (std::size_t i = 0; i < 5; ++i) x[v.markers.marker[i]] = v.markers.x_px[i];
  EXPECT_NEAR(x["a"], s.truth[0][4].x, 0.2);
  EXPECT_NEAR(x["b"], s.truth[0][0].x, 0.2);
  EXPECT_NEAR(x["e"], s.truth[0][3].x, 0.2);
}

TEST(TrackFrames, FingerChainNames) {
  TrackTargets t;
  t.index = {"index_mcp", "index_pip", "index_dip", "index_tip"};
  t.thumb = {"thumb_mcp", "thumb_ip", "thumb_tip"};
  t.fps = 30;
  // Index above (smaller y), thumb below; the chain runs tip→mcp (index), mcp→tip (thumb).
  const std::vector<std::pair<std::string, cv::Point2d>> pts = {
      {"index_tip", {400, 150}}, {"index_dip", {370, 140}}, {"index_pip", {335, 145}}, {"index_mcp", {290, 170}},
      {"thumb_mcp", {280, 230}}, {"thumb_ip", {330, 260}},  {"thumb_tip", {380, 250}}};
  cv::Mat f(480, 640, CV_32F, cv::Scalar(40));
  for (const auto& [n, p] : pts) DrawDisc(f, {p.x, p.y, 4, 230});
  NoiseSource rng(3);
  const auto v = TrackFrames({Quantise(f, 2, rng)}, {}, t);
  ASSERT_EQ(v.markers.frame.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    const auto it = std::find_if(pts.begin(), pts.end(), [&](auto& q) { return q.first == v.markers.marker[i]; });
    ASSERT_NE(it, pts.end());
    EXPECT_NEAR(v.markers.x_px[i], it->second.x, 0.2) << it->first;
    EXPECT_NEAR(v.markers.y_px[i], it->second.y, 0.2) << it->first;
  }
}

// The blobs of the shipped finger_motion trial S2-02's first frame (dark marks, 320×240): the seven
// marks plus a pocket of table framed by the thumb and the palm, ~45× a mark's area at ~0.6× its
// contrast, and a faint speck. Ranked by prominence (contrast × area) the pocket displaced thumb_ip
// and the chains came out crossed; the marks are the blobs most like the median one.
TEST(NameMarkers, KeepsTheBlobsMostLikeTheTypicalMark) {
  TrackTargets t;
  t.index = {"index_mcp", "index_pip", "index_dip", "index_tip"};
  t.thumb = {"thumb_mcp", "thumb_ip", "thumb_tip"};
  const std::vector<std::pair<std::string, Blob>> marks = {
      {"index_dip", {209.3, 114.7, 25, 139, 0}}, {"index_tip", {185.4, 119.1, 26, 137, 0}},
      {"thumb_tip", {122.3, 125.1, 25, 138, 0}}, {"thumb_ip", {89.0, 131.2, 23, 134, 0}},
      {"index_pip", {235.3, 132.6, 24, 139, 0}}, {"thumb_mcp", {62.7, 163.0, 24, 137, 0}},
      {"index_mcp", {245.1, 186.3, 24, 135, 0}}};
  std::vector<Blob> blobs;
  for (const auto& [n, b] : marks) blobs.push_back(b);
  blobs.push_back({207.5, 217.5, 1105, 78, 0});  // the pocket
  blobs.push_back({150.0, 60.0, 6, 25, 0});      // a speck
  const auto names = NameMarkers(blobs, t, "S2-02/video.avi", 0);
  ASSERT_EQ(names.size(), 7u);
  for (std::size_t i = 0; i < marks.size(); ++i)
    EXPECT_EQ(names.at(marks[i].first), static_cast<int>(i)) << marks[i].first;
}

TEST(TrackFrames, LedSpotOutsideTheImageIsOneClearError) {
  Scene s = MakeScene(2, 1.0, false, false);
  s.targets.leds["thumb_object"] = {700, 20, 7};
  s.targets.source = "study.yaml";
  try {
    TrackFrames(s.images, {}, s.targets);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "camera.leds.thumb_object");
    EXPECT_NE(std::string(e.what()).find("outside the 640x480 frames"), std::string::npos) << e.what();
  }
}

TEST(LedSpotProblem, TheWholeDiscMustLieOnTheImage) {
  // Pixel centres run 0 … 639 and 0 … 479: a disc of r = 7 fits from centre 7 to centre 632 / 472.
  EXPECT_EQ(LedSpotProblem({7, 7, 7}, 640, 480), "");
  EXPECT_EQ(LedSpotProblem({632, 472, 7}, 640, 480), "");
  EXPECT_EQ(LedSpotProblem({632.5, 100, 7}, 640, 480),
            "spot at (632.5, 100) r=7 lies outside the 640x480 frames");
  EXPECT_NE(LedSpotProblem({100, 6.5, 7}, 640, 480), "");
  EXPECT_NE(LedSpotProblem({100, 100, 0}, 640, 480), "");  // no disc at all
  EXPECT_NE(LedSpotProblem({std::nan(""), 100, 3}, 640, 480), "");
}

TEST(TrackFrames, MarkersNeverFound) {
  std::vector<cv::Mat> blank(5, cv::Mat(120, 160, CV_8UC1, cv::Scalar(80)));
  TrackTargets t;
  t.object = {"o1", "o2"};
  try {
    TrackFrames(blank, {}, t, {}, "v.avi");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "markers");
    EXPECT_NE(std::string(e.what()).find("never found"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TrackFrames({}, {}, t, {}, "v.avi"), InputError);
}

TEST(Otsu, SplitsTwoLevels) {
  double lo = 0, hi = 0;
  const double thr = OtsuThreshold({70, 71, 69, 250, 251, 70, 249}, &lo, &hi);
  EXPECT_GT(thr, 71);
  EXPECT_LT(thr, 249);
  EXPECT_NEAR(lo, 70, 1);
  EXPECT_NEAR(hi, 250, 1);
}

}  // namespace
}  // namespace graspkit::analysis
