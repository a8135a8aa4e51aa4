// Why the approach is accurate on the four-dot target and not on the cup: the weakest direction
// of the residual's Jacobian at the goal (the orbit about the object) and how much a 1-degree
// move along it changes the image residual, per target. Finite differences in the world (the
// test knows the model; the controller never does).
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include <Eigen/Geometry>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/world/servo/tasks.hpp"
#include "graspkit/world/sim_arm.hpp"

namespace graspkit::world {
namespace {

struct Sensitivity {
  double orbit = 0;      ///< cost F of the view after a 1-degree orbit about the object (camera kept aimed)
  double translate = 0;  ///< cost F after a 10 mm sideways translation
};

/// Cost of the view from the goal pose moved by `move` (world frame, about the object point),
/// reached by the world's IK with joint 4 held (what the 5 searched joints can do).
double CostAfter(const TaskSetup& s, const control::ImageCost& cost, const Eigen::Isometry3d& move) {
  Joints q = s.goal_joints;
  const bool ok = SolveCameraIk(s.arm, move * s.goal_camera, q, {true, true, true, false, true, true}, 3000, true);
  EXPECT_TRUE(ok);
  SimulatedArm arm(s.arm, s.intrinsics, MakeTargetScene(s.target, s.world_T_object), q);
  return cost.Evaluate(arm.Capture()).cost;
}

Sensitivity Measure(const char* target, bool eq41_and_ssd = false) {
  TaskOptions o;
  o.task = Task::kApproach5;
  o.target = target;
  const TaskSetup s = MakeTask(o);
  control::CostOptions c = s.cost;
  if (eq41_and_ssd) {  // the screw's former cost: eq. 4.1 (with form factor) + orientation + SSD
    c.kind = control::CostKind::kCombined;
    c.w4 = 2000;
    c.w_moments = 0;
  }
  const control::ImageCost cost(c, s.goal_image);
  const Eigen::Vector3d centre = s.world_T_object.translation();
  const Eigen::Isometry3d orbit = Eigen::Translation3d(centre) * Eigen::AngleAxisd(std::numbers::pi / 180, Eigen::Vector3d::UnitX()) *
                                  Eigen::Translation3d(-centre);
  const Eigen::Isometry3d shift(Eigen::Translation3d(0.01, 0, 0));
  Sensitivity r{CostAfter(s, cost, orbit), CostAfter(s, cost, shift)};
  std::printf("%-10s cost %-9s after a 1 deg orbit: %.3g, after 10 mm sideways: %.3g (ratio %.2g)\n", target,
              control::CostKindName(s.cost.kind).c_str(), r.orbit, r.translate, r.orbit / r.translate);
  return r;
}

TEST(Observability, TheFourDotTargetSeesTheOrbitTheCupHardlyDoes) {
  const Sensitivity dots = Measure("four_dots");
  const Sensitivity cup = Measure("cup");
  // Relative to a 10 mm translation, a 1-degree orbit (7 mm of camera motion, 40 cm above the
  // object) is far more visible in the dots' points than in the cup's combined cost.
  EXPECT_GT(dots.orbit / dots.translate, 10 * cup.orbit / cup.translate);
}

TEST(Observability, GreyLevelMomentsMakeTheScrewsOrbitVisible) {
  // The screw's cost (eq. 4.1 + orientation + central moments of order 2–3) against its former
  // one (eq. 4.1 + orientation + SSD): the order-3 moments see the perspective of the 12 cm body,
  // so the orbit costs about as much as a 10 mm shift (measured 1.1) instead of half of it (0.5).
  const Sensitivity moments = Measure("screw");
  const Sensitivity former = Measure("screw", true);
  EXPECT_GT(moments.orbit / moments.translate, 0.8);
  EXPECT_GT(moments.orbit / moments.translate, 1.6 * former.orbit / former.translate);
}

}  // namespace
}  // namespace graspkit::world
