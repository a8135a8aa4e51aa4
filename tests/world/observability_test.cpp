// Why the approach is accurate on the four-dot target, borderline on the screw and not on the cup:
// the weakest direction of the residual's Jacobian at the goal (an orbit about the object) and how
// much a move along it changes the image residual, per target. Finite differences in the world
// (the test knows the model; the controller never does).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numbers>

#include <Eigen/Eigenvalues>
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

/// The residual's Jacobian at the goal over the five searched joints (1, 2, 3, 5, 6), by central
/// differences of rendered images, and the camera's motion along its weakest direction: how many
/// pixels of residual RMS one millimetre(-equivalent) of camera motion along that direction gives.
/// Unlike the orbit above (a 6-DOF pose that joint 4 held cannot quite reach, so its cost is partly
/// the IK's miss), these are the motions the five joints can make.
struct Weakest {
  double rms_px_per_mm = 0;  ///< along the weakest joint-space direction
  double strongest_px_per_mm = 0;
  double mm_per_deg = 0;     ///< that direction's camera translation per degree of camera rotation
};

Weakest MeasureWeakest(const char* target) {
  TaskOptions o;
  o.task = Task::kApproach5;
  o.target = target;
  const TaskSetup s = MakeTask(o);
  const control::ImageCost cost(s.cost, s.goal_image);
  const int idx[5] = {0, 1, 2, 4, 5};
  const double h = 4e-3;  // ~2 mm of camera motion: small probes drown in the edges' sub-pixel steps
  auto residual = [&](const Joints& q) {
    SimulatedArm arm(s.arm, s.intrinsics, MakeTargetScene(s.target, s.world_T_object), q);
    return cost.Evaluate(arm.Capture()).residual;
  };
  const int m = static_cast<int>(residual(s.goal_joints).size());
  Eigen::MatrixXd jr(m, 5), jp(3, 5), jw(3, 5);
  for (int k = 0; k < 5; ++k) {
    Joints qp = s.goal_joints, qm = s.goal_joints;
    qp[idx[k]] += h;
    qm[idx[k]] -= h;
    jr.col(k) = (residual(qp) - residual(qm)) / (2 * h);
    const Eigen::Isometry3d cp = CalcCameraPose(s.arm, qp), cm = CalcCameraPose(s.arm, qm);
    jp.col(k) = (cp.translation() - cm.translation()) * 1000 / (2 * h);  // mm per rad
    const Eigen::AngleAxisd dr(cp.linear() * cm.linear().transpose());
    jw.col(k) = dr.axis() * dr.angle() * 180 / std::numbers::pi / (2 * h);  // deg per rad
  }
  // Camera motion measured in the target's units: 1 mm of translation weighs as much as
  // 0.25 deg of rotation (2 mm and 0.5 deg). Generalised problem over joint directions v: residual
  // RMS ‖Jr v‖/√m per unit of motion ‖(Jp; 4 Jw) v‖ — the eigenvalues of (JrᵀJr/m, JpᵀJp + 16 JwᵀJw).
  const Eigen::MatrixXd a = jr.transpose() * jr / m, b = jp.transpose() * jp + 16 * jw.transpose() * jw;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(a, b);
  const Eigen::VectorXd v = es.eigenvectors().col(0);
  Weakest w;
  w.rms_px_per_mm = std::sqrt(std::max(0.0, es.eigenvalues()[0]));
  w.strongest_px_per_mm = std::sqrt(es.eigenvalues()[4]);
  w.mm_per_deg = (jp * v).norm() / std::max(1e-12, (jw * v).norm());
  std::printf("%-10s weakest direction: %.3g px RMS per mm-equivalent (%.2g mm per deg of camera rotation); strongest %.3g\n", target,
              w.rms_px_per_mm, w.mm_per_deg, w.strongest_px_per_mm);
  return w;
}

TEST(Observability, WeakestDirectionPerTarget) {
  // Measured: four dots 0.0094, screw 0.0029, cup 0.00049 px RMS per mm-equivalent, the dots' and
  // the screw's along an orbit about the object (7 mm per degree at 40 cm). The 2 mm +
  // 0.5 deg (2.8 mm-eq) is then 0.026 px on the dots — resolved: B meets the target from every
  // start — but 0.008 px on the screw, below the bumps of its rendered cost (next test).
  const Weakest dots = MeasureWeakest("four_dots");
  const Weakest screw = MeasureWeakest("screw");
  const Weakest cup = MeasureWeakest("cup");
  EXPECT_GT(dots.rms_px_per_mm, 2 * screw.rms_px_per_mm);
  EXPECT_GT(screw.rms_px_per_mm, 2 * cup.rms_px_per_mm);
  EXPECT_NEAR(screw.mm_per_deg, 7.0, 1.5);  // an orbit about the screw, 40 cm below
}

TEST(Observability, TheScrewsCostIsFlatAndBumpyAlongItsOrbit) {
  // The joints where B stalled from Table 4.3 start 3 in a trial version of the servo (15.4 mm,
  // 2.1 deg off; cost 0.004): along the straight joint-space line from the goal to them the cost
  // stays below 0.02 — while a 10 mm sideways shift costs ~88 — and is not monotone, so a search
  // on this cost can settle anywhere along it.
  TaskOptions o;
  o.task = Task::kApproach5;
  o.target = "screw";
  const TaskSetup s = MakeTask(o);
  const control::ImageCost cost(s.cost, s.goal_image);
  Joints end;
  end << 0.17249362181012073, 0.3334046048166301, 0.22106612919462135, 0, 1.1823414927568525, -1.9112769960151564e-05;
  double max_cost = 0, at_half = 0, at_end = 0, end_mm = 0, end_deg = 0;
  for (int k = 0; k <= 8; ++k) {
    const Joints q = s.goal_joints + (k / 8.0) * (end - s.goal_joints);
    SimulatedArm arm(s.arm, s.intrinsics, MakeTargetScene(s.target, s.world_T_object), q);
    const double c = cost.Evaluate(arm.Capture()).cost;
    max_cost = std::max(max_cost, c);
    if (k == 4) at_half = c;
    if (k == 8) {
      at_end = c;
      const PoseError e = CalcPoseError(arm.camera_pose(), s.goal_camera);
      end_mm = e.position_m * 1000;
      end_deg = e.angle_rad * 180 / std::numbers::pi;
    }
  }
  std::printf("screw: cost along the orbit <= %.3g; at 7.7 mm %.3g, at %.1f mm / %.2f deg %.3g\n", max_cost, at_half, end_mm,
              end_deg, at_end);
  EXPECT_NEAR(end_mm, 15.4, 0.5);
  EXPECT_NEAR(end_deg, 2.1, 0.1);
  EXPECT_LT(max_cost, 0.02);
  EXPECT_LT(at_end, at_half);  // bumpy: the far end is cheaper than the middle
}

}  // namespace
}  // namespace graspkit::world
