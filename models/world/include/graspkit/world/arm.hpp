#pragma once
// The simulated 6R anthropomorphic arm (simulation only: the controller never sees this model).
//
// Kinematics: PUMA 560, standard Denavit–Hartenberg parameters as tabulated by P. Corke,
// "Robotics, Vision and Control" (2nd ed., 2017), §7.2 / `mdl_puma560` of the Robotics Toolbox:
//
//   link | theta |   d [m]  |  a [m]  | alpha [rad] | joint limits [deg] (Corke's qlim)
//   -----+-------+----------+---------+-------------+--------------------
//     1  |  q1   | 0        | 0       |  +pi/2      | -160 .. 160
//     2  |  q2   | 0        | 0.4318  |   0         |  -45 .. 225
//     3  |  q3   | 0.15005  | 0.0203  |  -pi/2      | -225 ..  45
//     4  |  q4   | 0.4318   | 0       |  +pi/2      | -110 .. 170
//     5  |  q5   | 0        | 0       |  -pi/2      | -100 .. 100
//     6  |  q6   | 0        | 0       |   0         | -266 .. 266
//
// The joint coordinates q the robot reports and accepts map to the DH angles as
// theta = sign * q + zero_rad (encoder direction and zero, as on a real controller); the zeros below are chosen so that the start poses of the
// thesis's Table 4.3 (SCEMI 6P01 joint values) look down at the table in front of the arm.
// The limits the controller is told are the DH limits expressed in those joint coordinates.
#include <array>

#include <Eigen/Geometry>

namespace graspkit::world {

using Joints = Eigen::Matrix<double, 6, 1>;

struct DhLink {
  double d_m = 0;
  double a_m = 0;
  double alpha_rad = 0;
};

struct ArmModel {
  std::array<DhLink, 6> links{};
  Joints sign = Joints::Ones();      ///< encoder direction (+1 / -1)
  Joints zero_rad = Joints::Zero();   ///< DH angle = sign * joint coordinate + zero_rad
  Joints lower_rad = Joints::Zero();  ///< joint limits in joint coordinates
  Joints upper_rad = Joints::Zero();
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  /// Camera frame (x right, y down, z optical axis) relative to the flange (link-6 frame).
  Eigen::Isometry3d flange_T_camera = Eigen::Isometry3d::Identity();
};

/// PUMA 560 (Corke) with the encoder zeros, base placement and eye-in-hand camera mount used by
/// every task of the world.
ArmModel MakePuma560();

/// Forward kinematics: pose of the flange in the world for joint coordinates q.
Eigen::Isometry3d CalcFlangePose(const ArmModel& arm, const Joints& q);
/// Pose of the camera in the world (world_T_camera).
Eigen::Isometry3d CalcCameraPose(const ArmModel& arm, const Joints& q);

/// True when every joint is inside [lower, upper] (with `slack_rad` tolerance).
bool WithinLimits(const ArmModel& arm, const Joints& q, double slack_rad = 1e-9);

/// Damped least-squares inverse kinematics for the camera pose (the robot's own Cartesian
/// controller, used for the camera-pose variable space of §4.3.2 and to place goals). Joints whose
/// `free` flag is false are held; with `roll_free` only the position and the optical axis are
/// matched (5 DOF). Returns false when it did not converge within the limits.
bool SolveCameraIk(const ArmModel& arm, const Eigen::Isometry3d& world_T_camera_goal, Joints& q,
                   const std::array<bool, 6>& free = {true, true, true, true, true, true},
                   int max_iterations = 200, bool roll_free = false);

/// Position error [m] and rotation angle [rad] between two poses.
struct PoseError {
  double position_m = 0;
  double angle_rad = 0;
};
PoseError CalcPoseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
/// Angle between the optical (z) axes only, for 5-DOF tasks where the roll is free.
double CalcAxisAngle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace graspkit::world
