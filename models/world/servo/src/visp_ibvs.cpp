#include "graspkit/world/servo/visp_ibvs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/world/sim_arm.hpp"
#include "visp_law.hpp"

namespace graspkit::world {
namespace {
constexpr int kJoints[5] = {0, 1, 2, 4, 5};

/// The arm's Jacobian of the camera twist, expressed in the camera frame (ViSP's cVe·eJe with
/// e = c), by central differences of the forward kinematics — the model the baseline is given.
std::vector<double> CameraJacobian(const ArmModel& arm, const Joints& q) {
  std::vector<double> j(6 * 5);
  const Eigen::Isometry3d c = CalcCameraPose(arm, q);
  const double h = 1e-6;
  for (int k = 0; k < 5; ++k) {
    Joints a = q, b = q;
    a[kJoints[k]] += h;
    b[kJoints[k]] -= h;
    const Eigen::Isometry3d ca = CalcCameraPose(arm, a), cb = CalcCameraPose(arm, b);
    const Eigen::Vector3d v = c.linear().transpose() * (ca.translation() - cb.translation()) / (2 * h);
    const Eigen::AngleAxisd w(cb.linear().transpose() * ca.linear());
    const Eigen::Vector3d om = c.linear().transpose() * cb.linear() * (w.angle() * w.axis()) / (2 * h);
    for (int r = 0; r < 3; ++r) {
      j[static_cast<std::size_t>(r * 5 + k)] = v[r];
      j[static_cast<std::size_t>((r + 3) * 5 + k)] = om[r];
    }
  }
  return j;
}

struct Point {
  double x = 0, y = 0, z = 0;  ///< normalised image coordinates and depth [m]
};

/// The labelled image points of a view in normalised coordinates (true intrinsics), each with the
/// depth of the true dot it images (the projected true dot nearest to it).
bool MeasurePoints(const cv::Mat& image, control::Polarity polarity, const Intrinsics& in, const Eigen::Isometry3d& world_T_cam,
                   const std::vector<Eigen::Vector3d>& dots_world, std::vector<Point>& out) {
  const control::ImageFeatures f = control::ExtractFeatures(image, polarity);
  if (f.blobs.size() != dots_world.size()) return false;
  const std::vector<Eigen::Vector2d> px = control::LabelBlobs(f.blobs);
  out.clear();
  for (const Eigen::Vector2d& p : px) {
    Point pt;
    pt.x = (p.x() - in.cx) / in.fx;
    pt.y = (p.y() - in.cy) / in.fy;
    double best = 1e300;
    for (const Eigen::Vector3d& d : dots_world) {
      const Eigen::Vector3d c = world_T_cam.inverse() * d;
      const double dist = std::hypot(c.x() / c.z() - pt.x, c.y() / c.z() - pt.y);
      if (dist < best) {
        best = dist;
        pt.z = c.z();
      }
    }
    out.push_back(pt);
  }
  return true;
}
}  // namespace

void CheckIbvsFits(Task task, TargetKind target, bool default_target) {
  if (task != Task::kApproach5 || target != TargetKind::kFourDots)
    throw InputError("position", 0, "method",
                     "the ViSP IBVS baseline runs task approach5 on target four_dots only, not " +
                         TaskName(task) + " on " + TargetName(target) +
                         (default_target ? " (the task's default target)" : ""));
}

PositioningResult RunVispIbvs(const TaskSetup& setup, const IbvsOptions& o, const SuccessTolerance& tol) {
  CheckIbvsFits(setup.task, setup.target);
  PositioningResult r;
  r.task = TaskName(setup.task);
  r.method = "IBVS";
  SimulatedArm arm(setup.arm, setup.intrinsics, MakeTargetScene(setup.target, setup.world_T_object), setup.start);
  std::vector<Eigen::Vector3d> dots;
  for (const Eigen::Vector3d& d : FourDotCentres()) dots.push_back(setup.world_T_object * d);
  const control::Polarity polarity = control::DetectPolarity(setup.goal_image);
  std::vector<Point> goal, cur;
  if (!MeasurePoints(setup.goal_image, polarity, setup.intrinsics, setup.goal_camera, dots, goal))
    throw InputError("position", 0, "goal", "the four dots are not all visible in the goal view");

  std::vector<double> xd, yd, zd;
  for (const Point& p : goal) {
    xd.push_back(p.x);
    yd.push_back(p.y);
    zd.push_back(p.z);
  }

  auto errors = [&](const Joints& q) {
    const Eigen::Isometry3d cam = CalcCameraPose(setup.arm, q);
    return std::pair<double, double>(CalcPoseError(cam, setup.goal_camera).position_m * 1000,
                                     CalcPoseError(cam, setup.goal_camera).angle_rad * 180 / std::numbers::pi);
  };
  const double fpx = setup.intrinsics.fx;
  r.status = "move budget";
  cv::Mat image = arm.Capture();
  for (int move = 0; move < o.max_moves; ++move) {
    if (!MeasurePoints(image, polarity, setup.intrinsics, arm.camera_pose(), dots, cur)) {
      r.status = "a dot left the view";
      break;
    }
    double sq = 0;
    std::vector<double> x, y, z;
    for (std::size_t i = 0; i < cur.size(); ++i) {
      x.push_back(cur[i].x);
      y.push_back(cur[i].y);
      z.push_back(cur[i].z);
      sq += std::pow((cur[i].x - goal[i].x) * fpx, 2) + std::pow((cur[i].y - goal[i].y) * fpx, 2);
    }
    if (move == 0) r.start_cost = sq;
    if (!r.moves.empty()) r.moves.back().cost = sq;
    r.final_cost = sq;
    if (std::sqrt(sq / (2.0 * static_cast<double>(cur.size()))) <= o.tolerance_px) {
      r.status = "ok";
      break;
    }
    // ViSP's law with the interaction matrix at the current features and true depths.
    const std::vector<double> qdot =
        visp_law::JointVelocity(x, y, z, xd, yd, zd, CameraJacobian(setup.arm, arm.joints()), 5, o.gain);
    Eigen::Matrix<double, 5, 1> dq;
    for (int k = 0; k < 5; ++k) dq[k] = qdot[static_cast<std::size_t>(k)];  // one move = one unit of time
    if (dq.norm() > o.max_step_rad) dq *= o.max_step_rad / dq.norm();
    Joints q = arm.joints();
    for (int k = 0; k < 5; ++k) q[kJoints[k]] = std::clamp(q[kJoints[k]] + dq[k], setup.arm.lower_rad[kJoints[k]] + 0.01,
                                                          setup.arm.upper_rad[kJoints[k]] - 0.01);
    image = arm.MoveTo(q).back().image;
    ++r.robot_moves;
    const auto [mm, deg] = errors(arm.joints());
    r.position_error_trace_mm.push_back(mm);
    r.angle_error_trace_deg.push_back(deg);
    control::MoveRecord rec;
    rec.move = r.robot_moves;
    rec.kind = "ibvs";
    rec.joints = arm.joints();
    r.moves.push_back(rec);
  }
  const auto [mm, deg] = errors(arm.joints());
  r.position_error_mm = mm;
  r.angle_error_deg = deg;
  r.optimizer_moves = r.robot_moves;
  r.limit_violations = arm.limit_violations();
  r.success = mm <= tol.mm && deg <= tol.deg;
  if (r.status == "ok" && !r.success) r.status = "converged outside the tolerance";
  return r;
}

}  // namespace graspkit::world
