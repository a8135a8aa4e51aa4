#pragma once
// What the positioning controller knows about the robot (thesis §2.4.1, §3.1): it can command
// joint positions (or, where the robot offers a Cartesian interface, a camera-pose increment),
// it receives the images the eye-in-hand camera took while the robot moved together with the
// joints measured at each image, and it knows the joint limits. Nothing else: no kinematic model,
// no camera intrinsics. The simulated world implements this interface outside graspkit::control
// (graspkit::world_servo); graspkit::control never links the world.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace graspkit::control {

using JointVector = Eigen::Matrix<double, 6, 1>;
/// Camera-pose increment in the current camera frame: translation [m], then rotation vector [rad].
using CameraIncrement = Eigen::Matrix<double, 6, 1>;

/// An image taken by the eye-in-hand camera and the joints measured when it was taken.
struct RobotFrame {
  cv::Mat image;  ///< CV_8UC1
  JointVector joints;
};

struct JointLimits {
  JointVector lower_rad;
  JointVector upper_rad;
};

class Robot {
 public:
  virtual ~Robot() = default;
  virtual JointLimits limits() const = 0;
  virtual JointVector MeasuredJoints() const = 0;
  /// The image at the current pose (no motion).
  virtual cv::Mat Capture() = 0;
  /// Straight-line joint motion to `target` (which must lie inside the limits); returns the
  /// images taken on the way, the last one at the target.
  virtual std::vector<RobotFrame> MoveJoints(const JointVector& target) = 0;
  /// Cartesian variant (§4.3.2): moves the camera by `increment`; false (and no motion) when the
  /// robot cannot reach it within its limits.
  virtual bool MoveCamera(const CameraIncrement& increment, std::vector<RobotFrame>& frames) = 0;
};

}  // namespace graspkit::control
