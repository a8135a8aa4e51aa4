// The moments cost (CostKind::kMoments): closed forms of the grey-level moments on synthetic
// shapes, zero residual at the goal, and the invariances it claims — image translation shows only
// in the centroid terms, scale only in the size term, a grey-level gain in none, and an in-plane
// rotation of any angle only in the roll term (the shape compared in the goal's orientation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit::control {
namespace {

constexpr double kPi = std::numbers::pi;

/// A bright, asymmetric "teapot from above" on a dark background: a body, a spout, a knob, with
/// a grey-level ramp so that the shading matters. Drawn about `c`, scaled by `s`, turned by
/// `deg` (OpenCV's sense: counter-clockwise as displayed), grey levels times `gain`.
cv::Mat Shape(cv::Point2d c, double s = 1, double deg = 0, double gain = 1) {
  // Drawn 4x larger and area-averaged down: the edges are anti-aliased, so that the moments vary
  // smoothly with sub-pixel motion (as a rendered view's do at this size).
  const int k = 4;
  cv::Mat big(240 * k, 320 * k, CV_8UC1, cv::Scalar(0));
  const double a = -deg * kPi / 180;  // image y points down
  auto at = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround(k * (c.x + s * (x * std::cos(a) - y * std::sin(a))))),
                     static_cast<int>(std::lround(k * (c.y + s * (x * std::sin(a) + y * std::cos(a))))));
  };
  cv::ellipse(big, at(0, 0), cv::Size(static_cast<int>(k * s * 40), static_cast<int>(k * s * 30)), -deg, 0, 360,
              cv::Scalar(160 * gain), cv::FILLED);
  cv::ellipse(big, at(10, -5), cv::Size(static_cast<int>(k * s * 15), static_cast<int>(k * s * 12)), -deg, 0, 360,
              cv::Scalar(220 * gain), cv::FILLED);
  cv::line(big, at(35, 0), at(70, -15), cv::Scalar(200 * gain), static_cast<int>(k * s * 7));
  cv::circle(big, at(-20, 15), static_cast<int>(k * s * 6), cv::Scalar(250 * gain), cv::FILLED);
  cv::Mat out;
  cv::resize(big, out, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  return out;
}

CostOptions Moments() {
  CostOptions o;
  o.kind = CostKind::kMoments;
  return o;
}

TEST(MomentFeatures, UniformDiscAndEllipseMatchClosedForms) {
  cv::Mat disc(240, 320, CV_8UC1, cv::Scalar(0));
  cv::circle(disc, cv::Point(120, 100), 40, cv::Scalar(200), cv::FILLED);
  const MomentFeatures d = ExtractMomentFeatures(disc, Polarity::kBrightObject, 0);
  ASSERT_TRUE(d.found);
  EXPECT_NEAR(d.x_px, 120, 0.02);
  EXPECT_NEAR(d.y_px, 100, 0.02);
  EXPECT_NEAR(d.rho_px, 40 / std::sqrt(2.0), 0.3);  // radius of gyration of a disc: R/√2
  EXPECT_LT(std::abs(d.c20), 0.01);                  // no orientation, no skew
  EXPECT_LT(std::abs(d.c21), 0.01);
  EXPECT_LT(std::abs(d.c30), 0.01);
  // Ellipse (a, b) at angle θ (y down): c20 = (a² − b²)/(a² + b²) e^{2iθ}.
  cv::Mat e(240, 320, CV_8UC1, cv::Scalar(0));
  cv::ellipse(e, cv::Point(160, 120), cv::Size(60, 20), 30.0, 0, 360, cv::Scalar(200), cv::FILLED);
  const MomentFeatures f = ExtractMomentFeatures(e, Polarity::kBrightObject, 0);
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(std::abs(f.c20), (3600.0 - 400.0) / 4000.0, 0.01);
  EXPECT_NEAR(std::arg(f.c20) / 2, 30 * kPi / 180, 0.01);
  // A dark object on a bright background is the same density inverted.
  cv::Mat inv = 255 - e;
  const MomentFeatures g = ExtractMomentFeatures(inv, Polarity::kDarkObject, 255);
  EXPECT_NEAR(g.x_px, f.x_px, 1e-9);
  EXPECT_NEAR(std::abs(g.c20 - f.c20), 0.0, 1e-9);
}

TEST(MomentsCost, ZeroAtTheGoalTenResidualsAndNamed) {
  const cv::Mat goal = Shape({160, 120});
  const ImageCost cost(Moments(), goal);
  const ImageCost::Value v = cost.Evaluate(goal);
  EXPECT_EQ(cost.residual_size(), 10);
  EXPECT_EQ(v.residual.size(), 10);
  EXPECT_NEAR(v.cost, 0.0, 1e-18);
  EXPECT_EQ(ParseCostKind("moments"), CostKind::kMoments);
  EXPECT_EQ(CostKindName(CostKind::kMoments), "moments");
  // The object lost (a uniform view): large, finite.
  const ImageCost::Value lost = cost.Evaluate(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)));
  EXPECT_TRUE(std::isfinite(lost.cost));
  EXPECT_GT(lost.cost, 1e4);
  // And a goal without an object is refused.
  EXPECT_THROW(ImageCost(Moments(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(40))), InputError);
}

TEST(MomentsCost, TranslationShowsOnlyInTheCentroidAndScaleOnlyInTheSize) {
  const ImageCost cost(Moments(), Shape({160, 120}));
  const Eigen::VectorXd t = cost.Evaluate(Shape({172, 113})).residual;
  EXPECT_NEAR(t[0], 12, 0.05);
  EXPECT_NEAR(t[1], -7, 0.05);
  for (int i = 2; i < 10; ++i) EXPECT_NEAR(t[i], 0, 0.05) << i;  // px
  const MomentFeatures m = ExtractMomentFeatures(Shape({160, 120}), Polarity::kBrightObject, 0);
  const Eigen::VectorXd s = cost.Evaluate(Shape({160, 120}, 1.2)).residual;
  EXPECT_NEAR(s[2], 0.2 * m.rho_px, 0.01 * m.rho_px);
  // Scaled about the drawing's origin (160, 120), so the centroid moves away from it by 20 %.
  EXPECT_NEAR(s[0], 0.2 * (m.x_px - 160), 0.2);  // the drawing rounds its radii to 1/4 px
  EXPECT_NEAR(s[1], 0.2 * (m.y_px - 120), 0.2);
  for (int i = 3; i < 10; ++i) EXPECT_NEAR(s[i], 0, 0.1) << i;
  // A grey-level gain (the lighting) changes nothing.
  const Eigen::VectorXd g = cost.Evaluate(Shape({160, 120}, 1, 0, 0.8)).residual;
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(g[i], 0, 0.1) << i;
}

TEST(MomentsCost, AnyInPlaneRotationShowsOnlyInTheRollTerm) {
  const cv::Mat goal = Shape({160, 120});
  const ImageCost cost(Moments(), goal);
  const double rho = ExtractMomentFeatures(goal, Polarity::kBrightObject, 0).rho_px;
  // Beyond ±90° too, where the order-2 moments alone confuse the view with its half-turn.
  for (double deg : {10.0, 60.0, 120.0, -150.0, 175.0}) {
    const Eigen::VectorXd r = cost.Evaluate(Shape({160, 120}, 1, deg)).residual;
    // OpenCV's counter-clockwise (y down) is a negative angle in the image coordinates.
    EXPECT_NEAR(r[3] / (cost.options().w_roll * rho) * 180 / kPi, -deg, 0.5) << deg;
    // The shape terms stay within 0.2 px per unit weight (the anti-aliased drawing of the turned
    // shape is not exactly the turned drawing), against ~25 px for the roll term at 60 deg.
    const double w = std::max(cost.options().w_moments2, cost.options().w_moments3);
    for (int i = 4; i < 10; ++i) EXPECT_NEAR(r[i], 0, 0.2 * w) << deg << " term " << i;
    // The centroid turns with the drawing about its origin, which is not the centroid: the
    // centroid terms see that, and nothing else does.
  }
  // The roll found by AlignMomentsRoll is continuous through small angles (no grid steps).
  const MomentFeatures g = ExtractMomentFeatures(goal, Polarity::kBrightObject, 0);
  const MomentFeatures a = ExtractMomentFeatures(Shape({160, 120}, 1, 0.3), Polarity::kBrightObject, 0);
  EXPECT_NEAR(AlignMomentsRoll(a, g, 1, 1) * 180 / kPi, -0.3, 0.1);
}

}  // namespace
}  // namespace graspkit::control
