#include "graspkit/world/servo/nlopt_baseline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <nlopt.hpp>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/world/servo/sim_robot.hpp"
#include "graspkit/world/sim_arm.hpp"

namespace graspkit::world {

PositioningResult RunNloptNelderMead(const TaskSetup& setup, const control::CostOptions& cost_options,
                                     const NloptOptions& o, const SuccessTolerance& tol) {
  PositioningResult r;
  r.task = TaskName(setup.task);
  r.method = "NM";
  SimulatedArm arm(setup.arm, setup.intrinsics, MakeTargetScene(setup.target, setup.world_T_object), setup.start);
  SimRobot robot(arm);
  const control::ImageCost cost(cost_options, setup.goal_image);
  std::vector<int> joints = o.joints;
  if (joints.empty())
    joints = setup.task == Task::kGoals24 && setup.positioner.space == control::VariableSpace::kCameraPose
                 ? std::vector<int>{0, 1, 2, 3, 4, 5}
                 : std::vector<int>{0, 1, 2, 4, 5};
  const std::size_t n = joints.size();
  const control::JointLimits lim = robot.limits();
  const control::JointVector start = robot.MeasuredJoints();
  std::vector<double> x(n), lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int j = joints[i];
    lo[i] = lim.lower_rad[j] + 0.01;  // the same margin as the positioner's
    hi[i] = lim.upper_rad[j] - 0.01;
    x[i] = std::clamp(start[j], lo[i], hi[i]);
  }
  auto errors = [&](const Joints& q) {
    const Eigen::Isometry3d cam = CalcCameraPose(setup.arm, q);
    const double ang = setup.roll_free ? CalcAxisAngle(cam, setup.goal_camera) : CalcPoseError(cam, setup.goal_camera).angle_rad;
    return std::pair<double, double>(CalcPoseError(cam, setup.goal_camera).position_m * 1000, ang * 180 / std::numbers::pi);
  };
  r.start_cost = cost.Evaluate(robot.Capture()).cost;
  struct Ctx {
    control::Robot* robot;
    const control::ImageCost* cost;
    const std::vector<int>* joints;
    control::JointVector start;
    PositioningResult* r;
    decltype(errors)* err;
  } ctx{&robot, &cost, &joints, start, &r, &errors};
  nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(n));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_initial_step(o.initial_step_rad);
  opt.set_maxeval(std::max(1, o.max_moves - 1));  // the last move goes to the best point
  opt.set_min_objective(
      [](const std::vector<double>& v, std::vector<double>&, void* data) {
        auto* c = static_cast<Ctx*>(data);
        control::JointVector q = c->start;
        for (std::size_t i = 0; i < v.size(); ++i) q[(*c->joints)[i]] = v[i];
        const std::vector<control::RobotFrame> frames = c->robot->MoveJoints(q);
        const control::JointVector measured = frames.empty() ? c->robot->MeasuredJoints() : frames.back().joints;
        const double f = c->cost->Evaluate(frames.empty() ? c->robot->Capture() : frames.back().image).cost;
        PositioningResult& res = *c->r;
        ++res.robot_moves;
        res.moves.push_back({res.robot_moves, "optimizer", f, measured});
        const auto [mm, deg] = (*c->err)(measured);
        res.position_error_trace_mm.push_back(mm);
        res.angle_error_trace_deg.push_back(deg);
        return f;
      },
      &ctx);
  double f = 0;
  try {
    const nlopt::result res = opt.optimize(x, f);
    r.status = res == nlopt::MAXEVAL_REACHED ? "move budget" : "converged";
  } catch (const std::exception& e) {
    r.status = std::string("nlopt: ") + e.what();
  }
  r.iterations = r.robot_moves;
  r.optimizer_moves = r.robot_moves;
  // End at the best point NLopt found (one more move).
  control::JointVector q = start;
  for (std::size_t i = 0; i < n; ++i) q[joints[i]] = x[i];
  const std::vector<control::RobotFrame> frames = robot.MoveJoints(q);
  ++r.robot_moves;
  const control::JointVector measured = robot.MeasuredJoints();
  r.final_cost = cost.Evaluate(robot.Capture()).cost;
  r.moves.push_back({r.robot_moves, "final", r.final_cost, measured});
  const auto [mm, deg] = errors(measured);
  r.position_error_trace_mm.push_back(mm);
  r.angle_error_trace_deg.push_back(deg);
  r.position_error_mm = mm;
  r.angle_error_deg = deg;
  r.limit_violations = arm.limit_violations();
  r.success = mm <= tol.mm && deg <= tol.deg;
  r.status = r.success ? "ok" : "not converged: " + r.status;
  return r;
}

}  // namespace graspkit::world
