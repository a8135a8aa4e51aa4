#pragma once
// The simulated robot: arm + eye-in-hand camera + scene. It moves like an industrial arm under
// joint-level position control (straight line in joint space, or a Cartesian camera increment
// through its own inverse kinematics) and grabs images while it moves, at a fixed joint-space
// spacing (a 25 Hz camera on an arm at constant speed), each with the joints measured then.
#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "graspkit/world/arm.hpp"
#include "graspkit/world/render.hpp"

namespace graspkit::world {

struct SimArmOptions {
  /// Joint-space distance (max over joints) between two images taken while moving. 0.01 rad is a
  /// 25 Hz camera on an arm moving at 0.25 rad/s.
  double frame_step_rad = 0.01;
  /// Grey-level noise standard deviation (0 = none). Deterministic for a seed.
  double noise_grey = 0;
  std::uint64_t seed = 1;
};

struct SimFrame {
  cv::Mat image;
  Joints joints;
};

class SimulatedArm {
 public:
  SimulatedArm(ArmModel arm, Intrinsics intrinsics, Scene scene, const Joints& start, SimArmOptions options = {});

  const ArmModel& model() const { return arm_; }
  const Joints& joints() const { return q_; }
  Eigen::Isometry3d camera_pose() const { return CalcCameraPose(arm_, q_); }
  /// The image at the current joints.
  cv::Mat Capture();
  /// Renders the view at joints q without moving (world side only: goal images, figures).
  cv::Mat RenderAt(const Joints& q);
  /// Moves in a straight joint-space line to `target`; returns the images taken on the way (the
  /// last at `target`). A target beyond a joint limit is counted in limit_violations() and
  /// clamped, as a real controller would refuse it.
  std::vector<SimFrame> MoveTo(const Joints& target);
  /// Moves the camera by `increment` (translation m, rotation vector rad, both in the current
  /// camera frame) through the arm's own inverse kinematics. Returns false (no motion) if the
  /// pose is unreachable within the limits.
  bool MoveCamera(const Eigen::Matrix<double, 6, 1>& increment, std::vector<SimFrame>& frames);

  int moves() const { return moves_; }
  int limit_violations() const { return limit_violations_; }
  long long frames_rendered() const { return frames_rendered_; }

 private:
  ArmModel arm_;
  Renderer renderer_;
  Scene scene_;
  Joints q_;
  SimArmOptions options_;
  std::mt19937_64 rng_;
  int moves_ = 0;
  int limit_violations_ = 0;
  long long frames_rendered_ = 0;
};

}  // namespace graspkit::world
