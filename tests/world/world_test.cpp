// The simulated world: kinematics against Corke's PUMA 560 numbers, the rasterizer's depth test,
// the targets' images, and the CMake wall between controller and world.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/world/arm.hpp"
#include "graspkit/world/render.hpp"
#include "graspkit/world/sim_arm.hpp"
#include "graspkit/world/targets.hpp"

namespace graspkit::world {
namespace {

TEST(Arm, ForwardKinematicsMatchesCorkePuma560AtZeroAngles) {
  // Corke, RVC §7.2: p560.fkine(qz) has translation (0.4521, -0.1500, 0.4318) m.
  ArmModel arm = MakePuma560();
  Joints q;
  for (int i = 0; i < 6; ++i) q[i] = -arm.zero_rad[i] / arm.sign[i];  // DH angles all zero
  const Eigen::Vector3d p = (arm.world_T_base.inverse() * CalcFlangePose(arm, q)).translation();
  EXPECT_NEAR(p.x(), 0.4521, 1e-4);
  EXPECT_NEAR(p.y(), -0.15005, 1e-4);
  EXPECT_NEAR(p.z(), 0.4318, 1e-4);
}

TEST(Arm, LimitsAreCorkesInJointCoordinates) {
  const ArmModel arm = MakePuma560();
  const double deg = std::numbers::pi / 180;
  const double dh_lo[6] = {-160, -45, -225, -110, -100, -266}, dh_hi[6] = {160, 225, 45, 170, 100, 266};
  for (int i = 0; i < 6; ++i) {
    const double a = arm.sign[i] * arm.lower_rad[i] + arm.zero_rad[i], b = arm.sign[i] * arm.upper_rad[i] + arm.zero_rad[i];
    EXPECT_NEAR(std::min(a, b), dh_lo[i] * deg, 1e-12);
    EXPECT_NEAR(std::max(a, b), dh_hi[i] * deg, 1e-12);
  }
}

TEST(Arm, InverseKinematicsReachesAPose) {
  const ArmModel arm = MakePuma560();
  Joints q;
  q << 0.1, 0.5, 1.2, 0.1, -0.1, 0.2;
  const Eigen::Isometry3d goal = CalcCameraPose(arm, q);
  Joints s = q + Joints::Constant(0.05);
  ASSERT_TRUE(SolveCameraIk(arm, goal, s));
  const PoseError e = CalcPoseError(CalcCameraPose(arm, s), goal);
  EXPECT_LT(e.position_m, 1e-7);
  EXPECT_LT(e.angle_rad, 1e-7);
}

TEST(Render, ZBufferKeepsTheNearerSurface) {
  // Two squares facing the camera: the far bright one is drawn after the near dark one.
  Scene scene;
  Mesh near = MakeBox({0.2, 0.2, 0.001}, 0.2f), far = MakeBox({0.6, 0.6, 0.001}, 1.0f);
  scene.mesh.Append(near, Eigen::Translation3d(0, 0, 0.5) * Eigen::Isometry3d::Identity());
  scene.mesh.Append(far, Eigen::Translation3d(0, 0, 0.0) * Eigen::Isometry3d::Identity());
  scene.light.towards_light = Eigen::Vector3d::UnitZ();
  scene.light.ambient = 0;
  scene.light.diffuse = 1;
  scene.Prepare();
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();  // 1 m above, looking down
  cam.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  cam.translation() = Eigen::Vector3d(0, 0, 1.0);
  Renderer r;
  cv::Mat img;
  r.Render(scene, cam, img);
  ASSERT_EQ(img.cols, 320);
  ASSERT_EQ(img.rows, 240);
  EXPECT_NEAR(img.at<std::uint8_t>(120, 160), 0.2 * 255, 1.0);   // centre: the near square
  // Near square: +-0.1 m at 0.5 m depth = +-76 px; the far one: +-0.3 m at 1 m = +-114 px.
  EXPECT_NEAR(img.at<std::uint8_t>(120, 160 + 90), 255, 1.0);    // outside the near one: far square
  EXPECT_EQ(img.at<std::uint8_t>(5, 5), 0);                       // background
}

TEST(Render, AreaSampledPixelsGiveTheEdgesCoverage) {
  // A 0.2 m square 1 m below the camera (±76 px at f = 380), moved sideways by fractions of a
  // pixel. With 4×4 samples per pixel the pixels along its edges take intermediate grey levels
  // and the grey-level centroid follows the projected centre to within 0.02 px (4 samples across a
  // pixel quantise each edge to 1/4 px, but the tilt-free edges' errors on both sides cancel);
  // point-sampled, the centroid moves in whole-pixel steps.
  for (int ss : {4, 1}) {
    double worst = 0;
    int mixed = 0;
    for (int k = 0; k <= 8; ++k) {
      const double shift_px = 0.5 + 0.125 * k;  // the top face is 0.9995 m from the camera
      Scene scene;
      scene.mesh.Append(MakeBox({0.2, 0.2, 0.001}, 0.9f),
                        Eigen::Translation3d(shift_px / 380.0 * 0.9995, 0, 0.0) * Eigen::Isometry3d::Identity());
      scene.light.towards_light = Eigen::Vector3d::UnitZ();
      scene.supersample = ss;
      scene.Prepare();
      Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
      cam.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
      cam.translation() = Eigen::Vector3d(0, 0, 1.0);
      Renderer r;
      cv::Mat img;
      r.Render(scene, cam, img);
      const control::ImageFeatures f = control::ExtractFeatures(img, control::Polarity::kBrightObject);
      ASSERT_TRUE(f.found);
      worst = std::max(worst, std::abs(f.x_px - (159.5 + shift_px)));
      for (int x = 0; x < img.cols; ++x) {
        const int v = img.at<std::uint8_t>(120, x);
        mixed += v > 5 && v < 224;
      }
    }
    if (ss == 4) {
      EXPECT_LE(worst, 0.02);
      EXPECT_GE(mixed, 9);  // an intermediate grey on (at least) one edge per frame
    } else {
      EXPECT_GT(worst, 0.1);
      EXPECT_EQ(mixed, 0);
    }
  }
}

TEST(Render, TargetsAreVisibleFromEveryTable43Start) {
  // The placement of the world guarantees the thesis's premise: the object is in view at start.
  ArmModel arm = MakePuma560();
  Joints starts[4];
  starts[0] << -0.2085, 0.4945, 1.4900, 0.0, -0.2257, 0.2993;
  starts[1] << -0.1163, 0.8548, 1.1452, 0.0, -0.0835, 0.4465;
  starts[2] << 0.6638, 0.7770, 1.0119, 0.0, 0.1019, -0.4206;
  starts[3] << 0.1509, 0.1155, 1.0804, 0.0, -0.2640, 0.5537;
  for (auto kind : {TargetKind::kCup, TargetKind::kScrew, TargetKind::kFourDots, TargetKind::kTeapot}) {
    Eigen::Isometry3d obj = Eigen::Isometry3d::Identity();
    obj.translation() = Eigen::Vector3d(0.30, -0.10, 0);
    SimulatedArm sim(arm, Intrinsics{}, MakeTargetScene(kind, obj), starts[0]);
    for (const Joints& q : starts) {
      EXPECT_TRUE(WithinLimits(arm, q));
      const cv::Mat img = sim.RenderAt(q);
      double lo = 0, hi = 0;
      cv::minMaxLoc(img, &lo, &hi);
      EXPECT_GT(hi - lo, 40) << TargetName(kind);
    }
  }
}

TEST(SimArm, ClampsAndCountsCommandsBeyondTheLimits) {
  ArmModel arm = MakePuma560();
  Joints q = Joints::Zero();
  q[1] = 0.5;
  q[2] = 1.2;
  SimulatedArm sim(arm, Intrinsics{}, MakeTargetScene(TargetKind::kCup, Eigen::Isometry3d::Identity()), q);
  Joints bad = q;
  bad[4] = arm.upper_rad[4] + 0.5;
  const auto frames = sim.MoveTo(bad);
  EXPECT_EQ(sim.limit_violations(), 1);
  EXPECT_TRUE(WithinLimits(arm, sim.joints()));
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.back().joints, sim.joints());
}

TEST(Cmake, ControllerDoesNotLinkTheWorld) {
  const std::string links = GRASPKIT_CONTROL_LINKS;
  EXPECT_EQ(links.find("world"), std::string::npos) << links;
  EXPECT_NE(links.find("graspkit::models"), std::string::npos) << links;
}

}  // namespace
}  // namespace graspkit::world
