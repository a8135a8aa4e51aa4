#pragma once
// The simulated arm behind the controller's Robot interface (the only door between them).
#include "graspkit/control/robot.hpp"
#include "graspkit/world/sim_arm.hpp"

namespace graspkit::world {

class SimRobot final : public control::Robot {
 public:
  explicit SimRobot(SimulatedArm& arm) : arm_(arm) {}
  control::JointLimits limits() const override { return {arm_.model().lower_rad, arm_.model().upper_rad}; }
  control::JointVector MeasuredJoints() const override { return arm_.joints(); }
  cv::Mat Capture() override { return arm_.Capture(); }
  std::vector<control::RobotFrame> MoveJoints(const control::JointVector& target) override {
    return Convert(arm_.MoveTo(target));
  }
  bool MoveCamera(const control::CameraIncrement& increment, std::vector<control::RobotFrame>& frames) override {
    std::vector<SimFrame> f;
    const bool ok = arm_.MoveCamera(increment, f);
    frames = Convert(std::move(f));
    return ok;
  }

 private:
  static std::vector<control::RobotFrame> Convert(std::vector<SimFrame> in) {
    std::vector<control::RobotFrame> out;
    out.reserve(in.size());
    for (auto& f : in) out.push_back({std::move(f.image), f.joints});
    return out;
  }
  SimulatedArm& arm_;
};

}  // namespace graspkit::world
