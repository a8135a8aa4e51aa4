#include "graspkit/world/sim_arm.hpp"

#include <algorithm>
#include <cmath>

namespace graspkit::world {

SimulatedArm::SimulatedArm(ArmModel arm, Intrinsics intrinsics, Scene scene, const Joints& start, SimArmOptions options)
    : arm_(std::move(arm)), renderer_(intrinsics), scene_(std::move(scene)), q_(start), options_(options),
      rng_(options.seed) {
  if (scene_.shade.size() != scene_.mesh.positions.size()) scene_.Prepare();
}

cv::Mat SimulatedArm::RenderAt(const Joints& q) {
  cv::Mat img;
  renderer_.Render(scene_, CalcCameraPose(arm_, q), img);
  ++frames_rendered_;
  if (options_.noise_grey > 0) {
    // Box–Muller on our own uniform draws: std::normal_distribution is not portable bit-for-bit.
    auto uniform = [&] { return (static_cast<double>(rng_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); };
    for (int i = 0; i < img.rows * img.cols; ++i) {
      const double n = std::sqrt(-2 * std::log(uniform())) * std::cos(6.283185307179586 * uniform());
      img.data[i] = static_cast<std::uint8_t>(std::clamp(img.data[i] + options_.noise_grey * n + 0.5, 0.0, 255.0));
    }
  }
  return img;
}

cv::Mat SimulatedArm::Capture() { return RenderAt(q_); }

std::vector<SimFrame> SimulatedArm::MoveTo(const Joints& target_in) {
  Joints target = target_in;
  if (!WithinLimits(arm_, target)) {
    ++limit_violations_;
    target = target.cwiseMax(arm_.lower_rad).cwiseMin(arm_.upper_rad);
  }
  ++moves_;
  const double dist = (target - q_).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(dist / options_.frame_step_rad)));
  std::vector<SimFrame> frames;
  frames.reserve(static_cast<std::size_t>(n));
  const Joints q0 = q_;
  for (int i = 1; i <= n; ++i) {
    const Joints q = q0 + (target - q0) * (static_cast<double>(i) / n);
    frames.push_back({RenderAt(q), q});
  }
  q_ = target;
  return frames;
}

bool SimulatedArm::MoveCamera(const Eigen::Matrix<double, 6, 1>& inc, std::vector<SimFrame>& frames) {
  const Eigen::Isometry3d cur = camera_pose();
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.translation() = inc.head<3>();
  const double ang = inc.tail<3>().norm();
  if (ang > 0) delta.linear() = Eigen::AngleAxisd(ang, inc.tail<3>() / ang).toRotationMatrix();
  Joints q = q_;
  if (!SolveCameraIk(arm_, cur * delta, q)) {
    frames.clear();
    return false;
  }
  frames = MoveTo(q);
  return true;
}

}  // namespace graspkit::world
