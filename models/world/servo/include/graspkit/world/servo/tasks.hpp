#pragma once
// The thesis's positioning tasks in the simulated world, and RunPositioning — the entry point the
// demo uses to bring the hand over the object before the grasp.
//
//   center2    §2.4.3/§3.4: bring the cup to the image centre (eq. 2.23) with 2 joints (5, 6)
//   center6    the same with all 6 joints (redundant, m < n)
//   position6  §2.4.3: 6-DOF positioning on the four-dot target (barycentre + 4 distances)
//   approach5  §4.2/§4.5: bring the camera 40 cm above the object, optical axis vertical; joints
//              1–3 searched, joints 5–6 centre the image, joint 4 held at 0 (Table 4.3 starts)
//   goals24    §4.3.2: teapot, camera-pose space (pitch, yaw) with the translations servoed and
//              off-line rotated references; 24 goal views around the object
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "graspkit/control/positioning.hpp"
#include "graspkit/world/arm.hpp"
#include "graspkit/world/render.hpp"
#include "graspkit/world/targets.hpp"

namespace graspkit::world {

enum class Task { kCenter2, kCenter6, kPosition6, kApproach5, kGoals24 };
Task ParseTask(std::string_view name);  ///< one of TaskNames(); throws InputError otherwise
std::string TaskName(Task task);
/// The tasks' names in the enum's order: center2, center6, position6, approach5, goals24.
const NameList& TaskNames();

/// The target object a task runs on unless told otherwise: cup (center2, center6), four_dots
/// (position6), screw (approach5), teapot (goals24).
TargetKind DefaultTarget(Task task);
/// The cost only this task can be judged by, or nullopt: centering for center2/center6 (the
/// target's centroid in the image), dots for position6 (the goal pose's four dots). The other
/// tasks' goal is an image that every image cost can compare.
std::optional<control::CostKind> TaskOwnCost(Task task);
/// Whether `kind` can run on `task`: a task's own cost fits its own task(s) only.
bool CostFitsTask(control::CostKind kind, Task task);
/// The tasks a cost fits, for messages: "position6", "center2 or center6", or "every task".
std::string TasksFittingCost(control::CostKind kind);
/// Throws InputError("position", "cost", "the dots cost fits task position6 only, not center2")
/// unless CostFitsTask; `cost` is one of control::CostKindSpellings(). The job checks before any
/// run, RunPositioning per run.
void CheckCostFitsTask(const std::string& cost, Task task);

/// Table 4.3: the four initial base positions X_1 (rad) of the thesis's experiment.
const std::array<Joints, 4>& Table43Starts();

/// Everything the world knows about one run (the controller gets only the goal image, the
/// cost options and the positioner options).
struct TaskSetup {
  Task task = Task::kApproach5;
  TargetKind target = TargetKind::kScrew;
  ArmModel arm;
  Intrinsics intrinsics;
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  Joints start = Joints::Zero();
  Joints goal_joints = Joints::Zero();
  Eigen::Isometry3d goal_camera = Eigen::Isometry3d::Identity();
  /// Orientation error about the optical axis is not part of the task (cylinder, rotated refs).
  bool roll_free = false;
  /// Centering tasks have no unique goal pose: their error is the centroid error in pixels.
  bool centering_only = false;
  cv::Mat goal_image;
  control::CostOptions cost;
  control::PositionerOptions positioner;
};

struct TaskOptions {
  Task task = Task::kApproach5;
  /// Override the task's target object ("" = the task's default: cup, cup, four_dots, screw, teapot).
  std::string target;
  /// Table 4.3 start (0..3) for center*/position6/approach5; goal index (0..23) for goals24.
  int index = 0;
  /// Camera-pose variables (§4.3.2 "Cartesian space": pitch/yaw searched, translations servoed)
  /// instead of joints 1–3 (+ centering 5–6). goals24 defaults to true (Fig. 4.13; false = Fig. 4.14).
  bool camera_space = false;
  /// approach5: start from a Fig. 4.1(a)-like pose near the goal (the thesis's §4.2–4.3
  /// simulations, Tables 4.1/4.2, start there, not from Table 4.3): the goal joints offset by
  /// (0.12, -0.10, 0.10, 0, 0.06, 0) rad — about 10 cm and 10 deg away, object in view.
  bool near_start = false;
  /// Start-pose perturbation (rad, uniform per joint, seeded) for repeated runs (Tables 4.1/4.2).
  double start_jitter_rad = 0;
  std::uint64_t seed = 1;
};

/// Builds a task: world, goal pose (solved by the world's own IK), goal image, default costs and
/// controller variables. Throws InputError when the goal is unreachable.
TaskSetup MakeTask(const TaskOptions& options);

/// What `gains.yaml`'s `positioning:` section sets, plus the method and cost choice.
struct PositioningSettings {
  /// B (Broyden Gauss–Newton servo, ch. 2) by default, as control/defaults/gains.yaml and
  /// control::Gains: the strategy that meets issue 8's Table 4.3 target. Also a strategy (ParseStrategy), or the
  /// baselines "NLopt" (Nelder–Mead) and "IBVS" (ViSP, knows the model).
  std::string method = "B";
  std::string cost;              ///< "" = the task's default
  int max_moves = 0;             ///< 0 = the task's default
  double centering_gain = 0;     ///< 0 = default (0.8)
  double initial_step_rad = 0;   ///< simplex initial edge; 0 = default
  double tolerance_fraction = -1;  ///< < 0 = default
  int max_restarts = -1;           ///< < 0 = default
  /// Stop as soon as the true pose error is within this (mm); 0 = run to convergence. The world
  /// checks it (it stands for the grasp stage taking over), the controller never sees it.
  double handoff_tolerance_mm = 0;
  /// Keep the optimizer's advanced settings (simplex coefficients, Jacobian estimator, ...).
  control::optim::Options optimizer;
  /// The Broyden servo's settings (B, MB, MiB; gains.yaml `positioning.servo`); unset = the
  /// task's own (control::ServoOptions' defaults).
  std::optional<control::ServoOptions> servo;
};

/// Reads the `positioning:` section of a gains.yaml (format grasp-gains/1): centering_gain,
/// max_moves, handoff_tolerance_mm, simplex: {method, initial_step_rad, tolerance_fraction,
/// restart_fraction, max_restarts, reflection, expansion, contraction, shrink}, servo: {any
/// control::ServoOptions field by its name: probe_rad, gain, max_step_rad, ...}. Unknown keys are
/// ignored, except in `servo` (a misspelt servo setting would silently keep its default); bad
/// values throw InputError naming file, line and field.
PositioningSettings LoadPositioningSettings(const std::string& gains_yaml);

struct PositioningResult {
  std::string task;
  std::string method;
  std::string cost;    ///< the image cost the run used (CostKindNames(); "none" for IBVS), defaults resolved
  std::string target;  ///< the target object (TargetName), the task's default resolved
  std::string status;            ///< "ok" (converged or handed off) or why not
  bool success = false;          ///< within the task's success tolerance
  double position_error_mm = 0;  ///< camera position vs the goal pose
  double angle_error_deg = 0;    ///< rotation angle (optical-axis angle for roll-free tasks)
  double centroid_error_px = 0;  ///< centering tasks
  double final_size_error_percent = 0;  ///< |s/S − 1| of the final image, % (Table 4.2)
  double final_form_factor = 0;         ///< l_long/l_short of the final image (Table 4.2)
  /// Object position relative to the gripper (flange) now minus at the goal, in the flange frame
  /// [mm]: the initial offset of the grasp stage.
  Eigen::Vector3d object_offset_mm = Eigen::Vector3d::Zero();
  int robot_moves = 0;
  int optimizer_moves = 0;
  int servo_moves = 0;
  int iterations = 0;
  int restarts = 0;
  double final_cost = 0;
  double start_cost = 0;
  int limit_violations = 0;      ///< commands beyond a joint limit (must be 0)
  int handoff_move = -1;         ///< first move within handoff_tolerance_mm (-1 never / off)
  std::vector<control::MoveRecord> moves;
  std::vector<double> position_error_trace_mm;  ///< per move
  std::vector<double> angle_error_trace_deg;
  control::PositionerResult controller;
};

/// Success tolerance used in the tables (the 24-goal test and the Table 4.3 target): the pose is
/// within `mm` and `deg` of the goal.
struct SuccessTolerance {
  double mm = 10;
  double deg = 2;
};

/// Runs one positioning task from `setup.start` (or `start` when given).
PositioningResult RunPositioning(const TaskSetup& setup, const PositioningSettings& settings,
                                 const SuccessTolerance& tolerance = {});
/// Convenience: task + start pose + settings (the demo's call).
PositioningResult RunPositioning(Task task, const Joints& start, const PositioningSettings& settings);

/// The positioner options the settings give for a task (the CLI prints them).
control::PositionerOptions MakePositionerOptions(const TaskSetup& setup, const PositioningSettings& settings);

}  // namespace graspkit::world
