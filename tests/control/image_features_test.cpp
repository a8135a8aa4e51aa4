// ExtractFeatures' grey-level (coverage-weighted) moments against closed forms: on an
// area-integrating image of a disc at a sub-pixel centre, the centroid is the centre and the
// zeroth moment the disc's area, to a small fraction of a pixel — where the binary-mask moments
// of the same image are off by whole hundredths of a pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "graspkit/control/image_cost.hpp"

namespace graspkit::control {
namespace {

/// An ellipse with semi-axes a (along x) and b at (cx, cy) (pixel centres at integer
/// coordinates), each pixel's grey level the mean of 16×16 point samples (its covered fraction to
/// 1/256), rounded to 8 bits.
cv::Mat AreaSampledEllipse(double cx, double cy, double a, double b, double bg, double fg) {
  cv::Mat img(120, 160, CV_8UC1);
  const int n = 16;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      int inside = 0;
      if (std::abs(x - cx) < a + 1 && std::abs(y - cy) < b + 1)
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const double sx = x - 0.5 + (i + 0.5) / n, sy = y - 0.5 + (j + 0.5) / n;
            inside += (sx - cx) * (sx - cx) / (a * a) + (sy - cy) * (sy - cy) / (b * b) <= 1;
          }
      const double cover = static_cast<double>(inside) / (n * n);
      img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::lround(bg + (fg - bg) * cover));
    }
  return img;
}

cv::Mat AreaSampledDisc(double cx, double cy, double r, double bg, double fg) { return AreaSampledEllipse(cx, cy, r, r, bg, fg); }

TEST(GreyLevelMoments, DiscCentroidIsSubPixelAccurate) {
  // 25 centres over a pixel, radius 8 px (a dot of the four-dot target is ~11 px), dark on white.
  // Error budget of the closed form: the 16x16 sampling of the edge (<= 1e-3 px on the centroid)
  // and the 8-bit rounding of the ~50 edge pixels (each weight off by <= 0.5/210, the centroid by
  // about sqrt(50) · 0.0024 · r / (pi r^2) ~ 5e-4 px): bound 0.004 px.
  double worst_grey = 0, worst_binary = 0, worst_area = 0;
  const double r = 8;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      const double cx = 80 + 0.2 * a + 0.03, cy = 60 + 0.2 * b + 0.07;
      const cv::Mat img = AreaSampledDisc(cx, cy, r, 230, 20);
      const ImageFeatures f = ExtractFeatures(img, DetectPolarity(img));
      ASSERT_TRUE(f.found);
      ASSERT_EQ(f.blobs.size(), 1u);
      worst_grey = std::max(worst_grey, std::hypot(f.x_px - cx, f.y_px - cy));
      worst_grey = std::max(worst_grey, (f.blobs[0] - Eigen::Vector2d(cx, cy)).norm());
      worst_area = std::max(worst_area, std::abs(f.size_px - std::numbers::pi * r * r));
      // The binary-mask centroid of the same image (what ExtractFeatures used before).
      cv::Mat mask;
      cv::threshold(img, mask, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
      const cv::Moments m = cv::moments(mask, true);
      worst_binary = std::max(worst_binary, std::hypot(m.m10 / m.m00 - cx, m.m01 / m.m00 - cy));
    }
  std::printf("disc r = 8 px over 25 sub-pixel centres: grey-level centroid error <= %.4f px, binary mask <= %.4f px, "
              "area error <= %.3f px^2\n", worst_grey, worst_binary, worst_area);
  EXPECT_LE(worst_grey, 0.004);
  EXPECT_LT(worst_grey, 0.25 * worst_binary);
  EXPECT_LE(worst_area, 0.5);  // of pi r^2 = 201 px^2
}

TEST(GreyLevelMoments, CentroidFollowsASubPixelShiftLinearly) {
  // A bright disc on black moved by 0.05 px steps: the centroid moves by the same steps (a
  // binary mask would stay put over most of them).
  const cv::Mat ref = AreaSampledDisc(70.0, 50.0, 10, 15, 220);
  const ImageFeatures f0 = ExtractFeatures(ref, DetectPolarity(ref));
  for (int k = 1; k <= 10; ++k) {
    const cv::Mat img = AreaSampledDisc(70.0 + 0.05 * k, 50.0, 10, 15, 220);
    const ImageFeatures f = ExtractFeatures(img, DetectPolarity(img));
    EXPECT_NEAR(f.x_px - f0.x_px, 0.05 * k, 0.004) << k;
    EXPECT_NEAR(f.y_px - f0.y_px, 0.0, 0.004) << k;
  }
}

TEST(GreyLevelMoments, CentralMomentsOfAnEllipseMatchTheClosedForm) {
  // Area-sampled ellipse, semi-axes a = 30, b = 10 along the image axes, at a sub-pixel centre:
  // μ20/μ00 = a²/4, μ02/μ00 = b²/4, μ11 = 0 and every order-3 central moment 0 (symmetric).
  // Moments taken at the pixel centres of an area-integrated image add the variance of the unit
  // box, 1/12 px², to each axis' order-2 moment (midpoint rule). Tolerances: 0.02 px² (sampling
  // and 8-bit rounding of the edge), 0.5 px³ on order 3 (vs a³ = 27000).
  const cv::Mat img = AreaSampledEllipse(80.37, 60.81, 30, 10, 230, 15);
  const ImageFeatures f = ExtractFeatures(img, DetectPolarity(img));
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(f.central_moments[0], 30.0 * 30.0 / 4 + 1.0 / 12, 0.02);
  EXPECT_NEAR(f.central_moments[2], 10.0 * 10.0 / 4 + 1.0 / 12, 0.02);
  EXPECT_NEAR(f.central_moments[1], 0.0, 0.05);
  for (std::size_t k = 3; k < 7; ++k) EXPECT_NEAR(f.central_moments[k], 0.0, 0.5) << k;
  EXPECT_NEAR(f.size_px, std::numbers::pi * 300, 0.5);
}

}  // namespace
}  // namespace graspkit::control
