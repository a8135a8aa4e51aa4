// Derived video quantities against closed forms: gap filling, LED events, displacement phases,
// finger ratio and segment angles, scale.
#include "graspkit/analysis/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "graspkit/models/error.hpp"

namespace graspkit::analysis {
namespace {

MarkerTable Table(const std::map<std::string, std::vector<std::pair<int, cv::Point2d>>>& rows) {
  MarkerTable t;
  for (const auto& [name, v] : rows)
    for (const auto& [k, p] : v) {
      t.frame.push_back(k);
      t.t_s.push_back(k / 30.0);
      t.marker.push_back(name);
      t.x_px.push_back(p.x);
      t.y_px.push_back(p.y);
      t.quality.push_back(1);
    }
  return t;
}

TEST(FillGaps, InteriorShortGapsOnlyAndFlagged) {
  std::vector<std::pair<int, cv::Point2d>> a;
  for (int k : {0, 1, 4, 5, 12, 13}) a.push_back({k, {double(k), 2.0 * k}});
  auto s = ToSeries(Table({{"o1", a}}), 16);
  EXPECT_EQ(FillGaps(s, 3), 2);  // 2..3 filled; 6..11 (6 frames) too long; 14, 15 at the end
  ASSERT_TRUE(s.At("o1", 2));
  EXPECT_DOUBLE_EQ(s.At("o1", 3)->y, 6.0);
  EXPECT_TRUE(s.interpolated["o1"][2]);
  EXPECT_FALSE(s.interpolated["o1"][4]);
  EXPECT_FALSE(s.At("o1", 8));
  EXPECT_FALSE(s.At("o1", 15));
}

LedTable Leds(int n, int index_on, int thumb_on, int table_off) {
  LedTable l;
  for (int k = 0; k < n; ++k)
    for (const char* name : {"index_object", "object_table", "thumb_object"}) {
      l.frame.push_back(k);
      l.t_s.push_back(k / 30.0);
      l.led.push_back(name);
      const std::string s = name;
      l.on.push_back(s == "index_object" ? k >= index_on : s == "thumb_object" ? k >= thumb_on : k < table_off);
    }
  return l;
}

TEST(LedEvents, FirstFingerWithOneFrameWindow) {
  auto e = CalcLedEvents(Leds(60, 10, 14, 40));
  EXPECT_EQ(e.first_finger, "index");
  EXPECT_EQ(*e.index_frame, 10);
  EXPECT_EQ(*e.thumb_frame, 14);
  EXPECT_EQ(*e.liftoff_frame, 40);
  EXPECT_DOUBLE_EQ(*e.thumb_s, 14 / 30.0);
  EXPECT_EQ(CalcLedEvents(Leds(60, 12, 12, 40)).first_finger, "both");
  EXPECT_EQ(CalcLedEvents(Leds(60, 13, 12, 40)).first_finger, "thumb");
  EXPECT_EQ(CalcLedEvents(Leds(60, 13, 12, 40), 1).first_finger, "both");
  EXPECT_FALSE(CalcLedEvents(Leds(60, 10, 14, 100)).liftoff_frame);  // never lifted
}

// A contact LED lit in the first frame is a contact that began before the video: no instant, and
// no first finger unless the other finger's LED lights later (finger_motion trials, which hold
// the object throughout, were reported as first finger "both" at 0 s).
TEST(LedEvents, ALedLitFromTheFirstFrameIsAContactBeforeTheVideo) {
  const auto both = CalcLedEvents(Leds(60, 0, 0, 100));
  EXPECT_TRUE(both.index_before_video && both.thumb_before_video);
  EXPECT_FALSE(both.index_frame || both.thumb_frame || both.index_s || both.thumb_s);
  EXPECT_EQ(both.first_finger, "");
  const auto one = CalcLedEvents(Leds(60, 0, 9, 30));  // index before the video, thumb at frame 9
  EXPECT_TRUE(one.index_before_video);
  EXPECT_FALSE(one.thumb_before_video);
  EXPECT_FALSE(one.index_frame);
  EXPECT_EQ(*one.thumb_frame, 9);
  EXPECT_EQ(one.first_finger, "index");
  EXPECT_EQ(*one.liftoff_frame, 30);  // lift-off is still seen
  EXPECT_EQ(CalcLedEvents(Leds(60, 1, 0, 30), 1).first_finger,
            "");                                         // within the window: either could be first
  const auto later = CalcLedEvents(Leds(60, 1, 2, 30));  // frame 1 is not "before the video"
  EXPECT_FALSE(later.index_before_video);
  EXPECT_EQ(*later.index_frame, 1);
  EXPECT_EQ(later.first_finger, "index");
  // The only finger that touches, touching before the video: not known to be first either.
  const auto alone = CalcLedEvents(Leds(60, 0, 100, 30));
  EXPECT_TRUE(alone.index_before_video);
  EXPECT_EQ(alone.first_finger, "");
  // A table whose rows start at frame 1 of a video that starts at frame 0 (another tracker's): a
  // contact lit at frame 1 was seen happen, given the recording's first frame.
  LedTable from1 = Leds(60, 1, 2, 30);
  for (std::size_t i = 0; i < 3; ++i) {
    from1.frame.erase(from1.frame.begin());
    from1.t_s.erase(from1.t_s.begin());
    from1.led.erase(from1.led.begin());
    from1.on.erase(from1.on.begin());
  }
  EXPECT_TRUE(CalcLedEvents(from1).index_before_video);  // its own first frame, 1
  const auto seen = CalcLedEvents(from1, 0, 0);
  EXPECT_FALSE(seen.index_before_video);
  EXPECT_EQ(*seen.index_frame, 1);
  EXPECT_EQ(seen.first_finger, "index");
}

TEST(Displacement, PhasesClosedForm) {
  // Three markers at rest until frame 10, pushed by (3, 4) px by frame 15 (second contact), then
  // by another (0, 2) px by lift-off at frame 30; 0.5 mm/px.
  std::map<std::string, std::vector<std::pair<int, cv::Point2d>>> rows;
  const cv::Point2d base[3] = {{100, 100}, {150, 100}, {125, 130}};
  for (int m = 0; m < 3; ++m)
    for (int k = 0; k < 40; ++k) {
      cv::Point2d p = base[m];
      if (k > 10) p += cv::Point2d(3, 4) * std::min(1.0, (k - 10) / 5.0);
      if (k > 15) p += cv::Point2d(0, 2) * std::min(1.0, (k - 15) / 15.0);
      rows[std::string("o").append(std::to_string(m + 1))].push_back({k, p});
    }
  const auto s = ToSeries(Table(rows));
  const auto d = CalcObjectDisplacement(s, {"o1", "o2", "o3"}, 0.5, 10, 15, 30);
  EXPECT_EQ(d.markers_used, 3);
  EXPECT_NEAR(*d.first_mm, 2.5, 1e-12);
  EXPECT_NEAR(*d.lift_mm, 1.0, 1e-12);
  EXPECT_NEAR(*d.total_mm, std::hypot(3, 6) * 0.5, 1e-12);
  EXPECT_FALSE(d.used_interpolated);
  // Lift-off lies between frames 29 and 30 (the LED's last lit and first dark frame): halfway, the
  // lift has moved 2 · 14.5/15 px of its 2 px.
  const auto mid = CalcObjectDisplacement(s, {"o1", "o2", "o3"}, 0.5, 10, 15, 30, 5, 0.5);
  EXPECT_NEAR(*mid.lift_mm, 2.0 * 14.5 / 15.0 * 0.5, 1e-12);
  EXPECT_NEAR(*mid.first_mm, 2.5, 1e-12);
  const auto none = CalcObjectDisplacement(s, {"o1"}, 0.5, 10, std::nullopt, std::nullopt);
  EXPECT_FALSE(none.first_mm);
  EXPECT_FALSE(none.total_mm);
}

FingerPoints Hand(double flex_deg, double tip_shift) {
  // Index above (curling counter-clockwise in image coordinates), thumb below (clockwise).
  const double f = flex_deg * M_PI / 180;
  FingerPoints p;
  p[0] = {300, 200};
  const double ai[3] = {-0.6 + f, -0.1 + 1.5 * f, 0.4 + 2 * f}, li[3] = {45, 26, 20};
  for (int j = 0; j < 3; ++j) p[j + 1] = p[j] + cv::Point2d(std::cos(ai[j]), std::sin(ai[j])) * li[j];
  p[4] = {290, 260};
  const double at[2] = {-0.2 - 0.3 * f, -0.7 - 0.5 * f}, lt[2] = {34, 28};
  for (int j = 0; j < 2; ++j) p[j + 5] = p[j + 4] + cv::Point2d(std::cos(at[j]), std::sin(at[j])) * lt[j];
  p[6] += cv::Point2d(tip_shift, 0);
  return p;
}

TEST(FingerMotion, SegmentAnglesAreSignedFlexion) {
  const auto p0 = Hand(0, 0), p1 = Hand(10, 0);
  const auto s = CalcFlexionSense(p0);
  EXPECT_EQ(s[0], 1);
  EXPECT_EQ(s[1], -1);
  const auto a0 = CalcSegmentAngles(p0, s), a1 = CalcSegmentAngles(p1, s);
  const double expect[5] = {20, 15, 10, 3, 5};  // index 2f, 1.5f, f; thumb 0.3f, 0.5f (flexion +)
  for (int j = 0; j < 5; ++j) EXPECT_NEAR((a1[j] - a0[j]) * 180 / M_PI, expect[j], 1e-9) << "theta" << j + 1;
  // A mirrored image flips both senses and leaves the signed ranges unchanged.
  FingerPoints m0 = p0, m1 = p1;
  for (auto* q : {&m0, &m1})
    for (auto& pt : *q) pt.x = 640 - pt.x;
  const auto sm = CalcFlexionSense(m0);
  const auto b0 = CalcSegmentAngles(m0, sm), b1 = CalcSegmentAngles(m1, sm);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(std::remainder(b1[j] - b0[j], 2 * M_PI) * 180 / M_PI, expect[j], 1e-9);
}

TEST(FingerMotion, RatioAndRangesFromSeries) {
  const std::vector<std::string> idx = {"index_mcp", "index_pip", "index_dip", "index_tip"},
                                 th = {"thumb_mcp", "thumb_ip", "thumb_tip"};
  std::map<std::string, std::vector<std::pair<int, cv::Point2d>>> rows;
  // Squeeze to frame 20 then release: flexion 0→12°→0.
  for (int k = 0; k < 40; ++k) {
    const double f = 12.0 * (k <= 20 ? k / 20.0 : (40 - k) / 20.0);
    const auto p = Hand(f, 0);
    for (int i = 0; i < 4; ++i) rows[idx[i]].push_back({k, p[i]});
    for (int i = 0; i < 3; ++i) rows[th[i]].push_back({k, p[4 + i]});
  }
  const auto fm = CalcFingerMotion(ToSeries(Table(rows)), idx, th, 0.4);
  EXPECT_EQ(fm.start_frame, 0);
  EXPECT_EQ(fm.end_frame, 20);
  const auto p0 = Hand(0, 0), p1 = Hand(12, 0);
  const double di = cv::norm(p1[3] - p0[3]), dt = cv::norm(p1[6] - p0[6]);
  EXPECT_NEAR(*fm.ratio_index, di / (di + dt), 1e-12);
  EXPECT_NEAR(*fm.index_travel_mm, di * 0.4, 1e-12);
  const double expect[5] = {24, 18, 12, 3.6, 6};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR((*fm.theta_range_deg)[j], expect[j], 1e-9);
}

TEST(Scale, FromSpacingOrMissing) {
  std::map<std::string, std::vector<std::pair<int, cv::Point2d>>> rows;
  for (int k = 0; k < 5; ++k) {
    rows["o1"].push_back({k, {100, 100}});
    rows["o3"].push_back({k, {140, 130}});  // 50 px apart
  }
  const auto s = ToSeries(Table(rows));
  CameraSpec c;
  c.marker_spacing_mm = 20;
  c.spacing_between = {"o1", "o3"};
  EXPECT_DOUBLE_EQ(CalcMmPerPx(c, s, "study.yaml"), 0.4);
  CameraSpec none;
  try {
    CalcMmPerPx(none, s, "study.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "camera.scale");
  }
  c.spacing_between = {"o1", "o9"};
  EXPECT_THROW(CalcMmPerPx(c, s, "study.yaml"), InputError);
}

}  // namespace
}  // namespace graspkit::analysis
