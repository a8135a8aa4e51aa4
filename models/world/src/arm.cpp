#include "graspkit/world/arm.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace graspkit::world {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Isometry3d DhTransform(const DhLink& l, double theta) {
  // Standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha).
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(l.alpha_rad), sa = std::sin(l.alpha_rad);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, l.a_m * ct,  //
      st, ct * ca, -ct * sa, l.a_m * st,   //
      0, sa, ca, l.d_m,                    //
      0, 0, 0, 1;
  Eigen::Isometry3d t;
  t.matrix() = m;
  return t;
}
}  // namespace

ArmModel MakePuma560() {
  ArmModel arm;
  const double pi = std::numbers::pi;
  arm.links = {DhLink{0, 0, pi / 2}, DhLink{0, 0.4318, 0}, DhLink{0.15005, 0.0203, -pi / 2},
               DhLink{0.4318, 0, pi / 2}, DhLink{0, 0, -pi / 2}, DhLink{0, 0, 0}};
  const Joints dh_lower = (Joints() << -160, -45, -225, -110, -100, -266).finished() * kDeg;
  const Joints dh_upper = (Joints() << 160, 225, 45, 170, 100, 266).finished() * kDeg;
  // Encoder zeros: chosen (by a grid search over the zeros and the object placement) so that from
  // each start pose of the thesis's Table 4.3 the camera sees the object on the table with at
  // least ~60 px margin, and every Table 4.3 pose is at least 0.1 rad inside the DH limits.
  arm.sign << 1, -1, 1, 1, 1, 1;
  arm.zero_rad << 0, 1.375, -4.125, 0, -1.25, 0;
  for (int i = 0; i < 6; ++i) {
    const double a = (dh_lower[i] - arm.zero_rad[i]) * arm.sign[i], b = (dh_upper[i] - arm.zero_rad[i]) * arm.sign[i];
    arm.lower_rad[i] = std::min(a, b);
    arm.upper_rad[i] = std::max(a, b);
  }
  // Base: shoulder 0.5 m above the table plane z = 0.
  arm.world_T_base = Eigen::Translation3d(0, 0, 0.5) * Eigen::Isometry3d::Identity();
  // Camera on the flange, looking along the flange z axis, 6 cm off the wrist axis (a typical
  // eye-in-hand mount beside the gripper) and tilted 10 deg, so that joint 6 also moves the view.
  arm.flange_T_camera = Eigen::Translation3d(0.06, 0, 0.02) * Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitY());
  return arm;
}

Eigen::Isometry3d CalcFlangePose(const ArmModel& arm, const Joints& q) {
  Eigen::Isometry3d t = arm.world_T_base;
  for (int i = 0; i < 6; ++i) t = t * DhTransform(arm.links[static_cast<std::size_t>(i)], arm.sign[i] * q[i] + arm.zero_rad[i]);
  return t;
}

Eigen::Isometry3d CalcCameraPose(const ArmModel& arm, const Joints& q) {
  return CalcFlangePose(arm, q) * arm.flange_T_camera;
}

bool WithinLimits(const ArmModel& arm, const Joints& q, double slack_rad) {
  for (int i = 0; i < 6; ++i)
    if (!(q[i] >= arm.lower_rad[i] - slack_rad && q[i] <= arm.upper_rad[i] + slack_rad)) return false;
  return true;
}

namespace {
Eigen::Matrix<double, 6, 1> PoseResidual(const Eigen::Isometry3d& cur, const Eigen::Isometry3d& goal, bool roll_free) {
  Eigen::Matrix<double, 6, 1> r;
  r.head<3>() = goal.translation() - cur.translation();
  if (roll_free) {
    // Only the optical axis: the rotation taking the current z axis onto the goal's.
    r.tail<3>() = cur.linear().col(2).cross(goal.linear().col(2));
  } else {
    const Eigen::AngleAxisd aa(goal.linear() * cur.linear().transpose());
    r.tail<3>() = aa.angle() * aa.axis();
  }
  return r;
}
}  // namespace

bool SolveCameraIk(const ArmModel& arm, const Eigen::Isometry3d& goal, Joints& q, const std::array<bool, 6>& free,
                   int max_iterations, bool roll_free) {
  const double h = 1e-6;
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::Isometry3d cur = CalcCameraPose(arm, q);
    const Eigen::Matrix<double, 6, 1> r = PoseResidual(cur, goal, roll_free);
    if (r.head<3>().norm() < 1e-9 && r.tail<3>().norm() < 1e-9) return WithinLimits(arm, q);
    Eigen::Matrix<double, 6, 6> jac = Eigen::Matrix<double, 6, 6>::Zero();
    for (int j = 0; j < 6; ++j) {
      if (!free[static_cast<std::size_t>(j)]) continue;
      Joints qp = q;
      qp[j] += h;
      jac.col(j) = -PoseResidual(CalcCameraPose(arm, qp), goal, roll_free) / h + r / h;
    }
    const double lambda = 1e-4;
    const Eigen::Matrix<double, 6, 6> a = jac.transpose() * jac + lambda * Eigen::Matrix<double, 6, 6>::Identity();
    Joints dq = a.ldlt().solve(jac.transpose() * r);
    const double n = dq.norm();
    if (n > 0.2) dq *= 0.2 / n;
    q += dq;
  }
  const Eigen::Matrix<double, 6, 1> r = PoseResidual(CalcCameraPose(arm, q), goal, roll_free);
  return r.norm() < 1e-7 && WithinLimits(arm, q);
}

PoseError CalcPoseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  PoseError e;
  e.position_m = (a.translation() - b.translation()).norm();
  e.angle_rad = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return e;
}

double CalcAxisAngle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double c = std::clamp(a.linear().col(2).dot(b.linear().col(2)), -1.0, 1.0);
  return std::acos(c);
}

}  // namespace graspkit::world
