#include "graspkit/world/servo/nlopt_baseline.hpp"

#include <cmath>
#include <numbers>

#include <nlopt.hpp>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/world/sim_arm.hpp"

namespace graspkit::world {

PositioningResult RunNloptNelderMead(const TaskSetup& setup, const NloptOptions& o, const SuccessTolerance& tol) {
  if (setup.centering_only)
    throw InputError("position", 0, "method", "the NLopt baseline runs the approach5 and position6 tasks");
  if (o.max_moves < 2) throw InputError("position", 0, "max_moves", "the NLopt baseline needs at least 2 moves");
  PositioningResult r;
  r.task = TaskName(setup.task);
  r.method = "NLopt";
  SimulatedArm arm(setup.arm, setup.intrinsics, MakeTargetScene(setup.target, setup.world_T_object), setup.start);
  control::CostOptions copt = setup.cost;
  if (!o.cost.empty()) copt.kind = control::ParseCostKind(o.cost);
  const control::ImageCost cost(copt, setup.goal_image);
    std::vector<int> idx = o.joints;
  if (idx.empty()) {
    const bool six = setup.task == Task::kPosition6 ||
                     (setup.task == Task::kGoals24 && setup.positioner.space == control::VariableSpace::kCameraPose);
    idx = six ? std::vector<int>{0, 1, 2, 3, 4, 5} : std::vector<int>{0, 1, 2, 4, 5};
  }
  for (const int j : idx)
    if (j < 0 || j > 5) throw InputError("position", 0, "joints", "NLopt baseline joint index " + std::to_string(j) + " is not 0..5");
  const std::size_t n = idx.size();
  std::vector<double> x(n), lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = setup.start[idx[i]];
    lo[i] = setup.arm.lower_rad[idx[i]] + 0.01;
    hi[i] = setup.arm.upper_rad[idx[i]] - 0.01;
  }
  auto record = [&](const cv::Mat& image, const char* kind) {
    const double c = cost.Evaluate(image).cost;
    ++r.robot_moves;
    const Eigen::Isometry3d cam = arm.camera_pose();
    const PoseError e = CalcPoseError(cam, setup.goal_camera);
    r.position_error_trace_mm.push_back(e.position_m * 1000);
    r.angle_error_trace_deg.push_back((setup.roll_free ? CalcAxisAngle(cam, setup.goal_camera) : e.angle_rad) * 180 /
                                      std::numbers::pi);
    control::MoveRecord rec;
    rec.move = r.robot_moves;
    rec.kind = kind;
    rec.cost = c;
    rec.joints = arm.joints();
    r.moves.push_back(rec);
    return c;
  };
  struct Ctx {
    SimulatedArm* arm;
    const std::vector<int>* idx;
    decltype(record)* rec;
  } ctx{&arm, &idx, &record};
  r.start_cost = cost.Evaluate(arm.Capture()).cost;
  nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(n));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_initial_step(o.initial_step_rad);
  opt.set_maxeval(o.max_moves - 1);  // keep one move to go back to the best vertex
  opt.set_min_objective(
      [](const std::vector<double>& v, std::vector<double>&, void* data) {
        auto* c = static_cast<Ctx*>(data);
        Joints q = c->arm->joints();
        for (std::size_t i = 0; i < v.size(); ++i) q[(*c->idx)[i]] = v[i];
        const auto frames = c->arm->MoveTo(q);  // one robot move per evaluation
        return (*c->rec)(frames.back().image, "optimizer");
      },
      &ctx);
  double f = 0;
  r.status = "move budget";
  try {
    const nlopt::result res = opt.optimize(x, f);
    if (res != nlopt::MAXEVAL_REACHED) r.status = "ok";
  } catch (const std::exception& e) {
    // NLopt throws on roundoff-limited / forced stops; x holds the best point it has.
    r.status = std::string("nlopt: ") + e.what();
  }
  Joints q = arm.joints();
  for (std::size_t i = 0; i < n; ++i) q[idx[i]] = x[i];
  if ((q - arm.joints()).cwiseAbs().maxCoeff() > 0) f = record(arm.MoveTo(q).back().image, "final");
  r.final_cost = f;
  r.optimizer_moves = r.robot_moves;
  r.iterations = r.robot_moves;
  r.limit_violations = arm.limit_violations();
  const PoseError e = CalcPoseError(arm.camera_pose(), setup.goal_camera);
  r.position_error_mm = e.position_m * 1000;
  r.angle_error_deg = (setup.roll_free ? CalcAxisAngle(arm.camera_pose(), setup.goal_camera) : e.angle_rad) * 180 / std::numbers::pi;
  const control::ImageFeatures feat = control::ExtractFeatures(arm.Capture(), cost.polarity());
  r.final_size_error_percent = feat.found ? 100 * std::abs(feat.size_px / cost.goal_features().size_px - 1) : 100;
  r.final_form_factor = feat.found ? feat.form_factor : 0;
  r.success = r.position_error_mm <= tol.mm && r.angle_error_deg <= tol.deg;
  if (r.limit_violations > 0) r.status = "joint limit commanded";
  return r;
}

}  // namespace graspkit::world
