#include "graspkit/world/servo/tasks.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <random>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/yaml_io.hpp"
#include "graspkit/world/servo/nlopt_baseline.hpp"
#include "graspkit/world/servo/sim_robot.hpp"
#include "graspkit/world/servo/visp_ibvs.hpp"
#include "graspkit/world/sim_arm.hpp"

namespace graspkit::world {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

/// Where every task puts its object on the table (in reach of the Table 4.3 views).
Eigen::Isometry3d ObjectPose(TargetKind kind) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.30, -0.10, 0.0);
  // The screw lies at 25 deg to the base's x axis, so its image orientation is informative.
  if (kind == TargetKind::kScrew) t.linear() = Eigen::AngleAxisd(25 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

double ObjectHeight(TargetKind kind) {
  switch (kind) {
    case TargetKind::kCup: return 0.11;
    case TargetKind::kScrew: return 0.021;
    case TargetKind::kFourDots: return 0.001;
    case TargetKind::kTeapot: return 0.142;
  }
  return 0;
}

/// Camera looking straight down (optical axis -z world), image x along world +x.
Eigen::Matrix3d LookDown() {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  return r;
}

double Uniform(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

bool SolveFromSeeds(const ArmModel& arm, const Eigen::Isometry3d& goal, Joints& q, const std::array<bool, 6>& free,
                    bool roll_free) {
  std::vector<Joints> seeds = {q};
  for (const Joints& s : Table43Starts()) seeds.push_back(s);
  for (const Joints& s : seeds) {
    Joints t = s;
    if (!free[3]) t[3] = q[3];
    if (SolveCameraIk(arm, goal, t, free, 3000, roll_free)) {
      q = t;
      return true;
    }
  }
  return false;
}
}  // namespace

namespace {
constexpr Task kTasks[] = {Task::kCenter2, Task::kCenter6, Task::kPosition6, Task::kApproach5,
                           Task::kGoals24};
}  // namespace

const NameList& TaskNames() {
  static const NameList names = NamesOf(kTasks, TaskName);
  return names;
}

Task ParseTask(std::string_view name) {
  for (Task t : kTasks)
    if (name == TaskName(t)) return t;
  throw InputError("options", 0, "task",
                   "unknown task '" + std::string(name) + "' (expected " + JoinNames(TaskNames()) + ")");
}

std::string TaskName(Task task) {
  switch (task) {
    case Task::kCenter2: return "center2";
    case Task::kCenter6: return "center6";
    case Task::kPosition6: return "position6";
    case Task::kApproach5: return "approach5";
    case Task::kGoals24: return "goals24";
  }
  return "?";
}

TargetKind DefaultTarget(Task task) {
  switch (task) {
    case Task::kCenter2:
    case Task::kCenter6:
      return TargetKind::kCup;
    case Task::kPosition6:
      return TargetKind::kFourDots;
    case Task::kApproach5:
      return TargetKind::kScrew;
    case Task::kGoals24:
      return TargetKind::kTeapot;
  }
  return TargetKind::kScrew;
}

std::optional<control::CostKind> TaskOwnCost(Task task) {
  switch (task) {
    case Task::kCenter2:
    case Task::kCenter6:
      return control::CostKind::kCentering;
    case Task::kPosition6:
      return control::CostKind::kDots;
    case Task::kApproach5:
    case Task::kGoals24:
      return std::nullopt;
  }
  return std::nullopt;
}

bool CostFitsTask(control::CostKind kind, Task task) {
  const bool owned =
      std::any_of(std::begin(kTasks), std::end(kTasks), [&](Task t) { return TaskOwnCost(t) == kind; });
  return !owned || TaskOwnCost(task) == kind;
}

std::string TasksFittingCost(control::CostKind kind) {
  std::string out;
  for (Task t : kTasks)
    if (TaskOwnCost(t) == kind) out += (out.empty() ? "" : " or ") + TaskName(t);
  return out.empty() ? "every task" : out;
}

void CheckCostFitsTask(const std::string& cost, Task task) {
  const control::CostKind kind = control::ParseCostKind(cost);
  if (!CostFitsTask(kind, task))
    throw InputError(
        "position", 0, "cost",
        "the " + cost + " cost fits task " + TasksFittingCost(kind) + " only, not " + TaskName(task));
}

const std::array<Joints, 4>& Table43Starts() {
  static const std::array<Joints, 4> starts = [] {
    std::array<Joints, 4> s;
    s[0] << -0.2085, 0.4945, 1.4900, 0.0, -0.2257, 0.2993;
    s[1] << -0.1163, 0.8548, 1.1452, 0.0, -0.0835, 0.4465;
    s[2] << 0.6638, 0.7770, 1.0119, 0.0, 0.1019, -0.4206;
    s[3] << 0.1509, 0.1155, 1.0804, 0.0, -0.2640, 0.5537;
    return s;
  }();
  return starts;
}

TaskSetup MakeTask(const TaskOptions& o) {
  TaskSetup s;
  s.task = o.task;
  s.arm = MakePuma560();
  s.target = o.target.empty() ? DefaultTarget(o.task) : ParseTargetKind(o.target);
  s.world_T_object = ObjectPose(s.target);
  const Eigen::Vector3d obj = s.world_T_object.translation();
  const int max_index = o.task == Task::kGoals24 ? 23 : 3;
  if (o.index < 0 || o.index > max_index)
    throw InputError("task", 0, "index", "must be in 0.." + std::to_string(max_index) + " for " + TaskName(o.task));

  control::PositionerOptions& p = s.positioner;
  control::CostOptions& c = s.cost;
  const bool goals = o.task == Task::kGoals24;
  s.start = Table43Starts()[static_cast<std::size_t>(goals ? 0 : o.index)];
  if (o.start_jitter_rad > 0) {
    std::mt19937_64 rng(o.seed);
    for (int j = 0; j < 6; ++j)
      if (j != 3) s.start[j] += o.start_jitter_rad * (2 * Uniform(rng) - 1);
  }

  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.linear() = LookDown();
  goal.translation() = obj + Eigen::Vector3d(0, 0, ObjectHeight(s.target) + 0.40);
  switch (o.task) {
    case Task::kCenter2:
    case Task::kCenter6:
      s.centering_only = true;
      c.kind = *TaskOwnCost(o.task);
      p.simplex_joints = o.task == Task::kCenter2 ? std::vector<int>{4, 5} : std::vector<int>{0, 1, 2, 3, 4, 5};
      p.centering_joints.clear();
      p.initial_step_rad = 0.05;
      p.max_moves = 150;
      // The centroid is known to the pixel: converge to ~0.1 px^2 rather than 0.25 % of the
      // starting cost (which would stop several pixels off), restart above 1 px^2.
      p.tolerance_fraction = 1e-5;
      p.restart_fraction = 1e-4;
      s.goal_joints = s.start;
      s.goal_camera = CalcCameraPose(s.arm, s.start);
      break;
    case Task::kPosition6: {
      c.kind = *TaskOwnCost(o.task);
      p.simplex_joints = {0, 1, 2, 3, 4, 5};
      p.centering_joints.clear();
      p.initial_step_rad = 0.05;
      p.max_moves = 250;
      Joints q = s.start;
      // Looking straight down from 40 cm; the roll is whatever the arm reaches first (the
      // goal is then the full 6-DOF pose of that solution).
      if (!SolveFromSeeds(s.arm, goal, q, {true, true, true, true, true, true}, true))
        throw InputError("task", 0, "goal", "position6 goal pose is out of reach");
      s.goal_joints = q;
      break;
    }
    case Task::kApproach5: {
      // §4.5: joints 1–3 searched, 5–6 centre the image, joint 4 held at 0.
      // The four-dot target's own features are its points (labelled, 8 residuals); the other
      // objects use eq. 4.1 + 4.2.
      c.kind = s.target == TargetKind::kFourDots ? control::CostKind::kPoints : control::CostKind::kCombined;
      if (s.target == TargetKind::kScrew) {
        // The screw: eq. 4.1 + its image orientation + the grey-level central moments of order
        // 2–3, which see its perspective (the nearer end imaged larger) and so the orbit about it
        // that eq. 4.1 and the SSD hardly see (a 1-degree orbit costs less than a 10 mm shift).
        // No SSD (its 4800 grey-level residuals drown the moments' few) and no contour form
        // factor: l_short, the screw's half-width of ~5 px, moves in whole-pixel steps (10 %
        // jumps of the residual); the order-2 moments carry the elongation smoothly. Weights
        // measured on the four Table 4.3 starts (README).
        c.kind = control::CostKind::kIllustrative;
        c.w4 = 0;
        c.w5 = 2000;
        c.w_moments = 2;
      }
      s.roll_free = s.target == TargetKind::kCup;
      p.simplex_joints = {0, 1, 2};
      p.centering_joints = {4, 5};
      p.initial_step_rad = 0.08;
      p.max_moves = 150;
      if (o.camera_space) {
        p.space = control::VariableSpace::kCameraPose;
        p.initial_step_rad = 0.1;
      }
      Joints q = s.start;
      q[3] = 0;
      if (!SolveFromSeeds(s.arm, goal, q, {true, true, true, false, true, true}, true))
        throw InputError("task", 0, "goal", "approach5 goal pose is out of reach with joint 4 at 0");
      s.goal_joints = q;
      if (o.near_start) {
        s.start = q + (Joints() << 0.12, -0.10, 0.10, 0.0, 0.06, 0.0).finished();
        if (o.start_jitter_rad > 0) {
          std::mt19937_64 rng(o.seed);
          for (int j = 0; j < 6; ++j)
            if (j != 3) s.start[j] += o.start_jitter_rad * (2 * Uniform(rng) - 1);
        }
      }
      break;
    }
    case Task::kGoals24: {
      // Start just above the teapot (pitch = pi/2 below the horizon, yaw = 0); goal k looks at
      // the same centre from a tilt of 10/20/30 deg toward one of 8 directions, with a roll the
      // rotated references must absorb.
      s.roll_free = true;
      c.kind = control::CostKind::kSsd;
      c.rotated_references = 360;  // 1 deg apart: a coarser roll grid leaves a residual floor that hides the tilt
      c.ssd_downsample = 8;         // 40x30: keeps 360 comparisons per frame near 0.5 ms
      Joints q0 = s.start;
      if (!SolveFromSeeds(s.arm, goal, q0, {true, true, true, false, true, true}, true))
        throw InputError("task", 0, "start", "goals24 start pose is out of reach");
      s.start = q0;
      goal = CalcCameraPose(s.arm, q0);  // the start view; goals are defined relative to it
      const Eigen::Vector3d centre = obj + Eigen::Vector3d(0, 0, 0.07);
      const double dist = (goal.translation() - centre).norm();
      const double tilt = (10.0 + 10.0 * (o.index / 8)) * kDeg;
      std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(o.index));
      const double roll = (2 * Uniform(rng) - 1) * 20 * kDeg;
      if (!o.camera_space) {
        p.space = control::VariableSpace::kJoints;
        p.simplex_joints = {0, 1, 2};
        p.centering_joints = {4, 5};
        p.initial_step_rad = 0.08;
      } else {
        p.space = control::VariableSpace::kCameraPose;
        p.initial_step_rad = 0.15;
      }
      // The 8 tilt directions are 45 deg apart; where the arm cannot reach one within its limits
      // the direction is shifted by up to 180 deg (the goal list stays 24 long and reachable).
      bool reached = false;
      Joints q = q0;
      for (double shift : {0.0, 10.0, -10.0, 20.0, -20.0, 30.0, -30.0, 40.0, -40.0, 60.0, -60.0, 90.0, -90.0, 135.0, -135.0, 180.0}) {
        const double dir = (45.0 * (o.index % 8) + shift) * kDeg;
        Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
        g.linear() = goal.linear() * Eigen::AngleAxisd(dir, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-dir + roll, Eigen::Vector3d::UnitZ());
        g.translation() = centre - dist * g.linear().col(2);
        q = q0;
        const std::array<bool, 6> free = o.camera_space ? std::array<bool, 6>{true, true, true, true, true, true}
                                                        : std::array<bool, 6>{true, true, true, false, true, true};
        if (SolveFromSeeds(s.arm, g, q, free, true)) {
          reached = true;
          break;
        }
      }
      if (!reached) throw InputError("task", 0, "goal", "goals24 goal " + std::to_string(o.index) + " is out of reach");
      // The thesis stops after 50 iterations; with up to three centering steps per search move
      // that is ~150 robot moves.
      p.max_moves = 150;
      s.goal_joints = q;
      break;
    }
  }
  if (!s.centering_only) s.goal_camera = CalcCameraPose(s.arm, s.goal_joints);
  // The goal image: the view the controller is taught (§4.2.2), rendered at the goal pose.
  SimulatedArm arm(s.arm, s.intrinsics, MakeTargetScene(s.target, s.world_T_object), s.goal_joints);
  s.goal_image = arm.Capture();
  return s;
}

control::PositionerOptions MakePositionerOptions(const TaskSetup& setup, const PositioningSettings& st) {
  control::PositionerOptions p = setup.positioner;
  p.optimizer = st.optimizer;
  if (st.servo) p.servo = *st.servo;
  // The thesis's initial simplex (vertices one step from X_1 along each axis, §3.2.1): the
  // greedy NLopt-style construction walks the arm along each joint in turn before the simplex
  // starts, which on the approach task leaves it far from the goal.
  p.optimizer.simplex.greedy_initial_simplex = false;
  // And the thesis's literal order of the modified simplex's scan (§3.3.1: move to X_h, scan
  // through X_os), which is what the positioning was developed and measured with.
  p.optimizer.modified.scan_from_reflection = false;
  p.strategy = control::ParseStrategy(st.method);
  if (p.space == control::VariableSpace::kJoints && !p.strategy.centering && setup.task == Task::kApproach5) {
    // Without the centering loop (S, M, GN, H) joints 5–6 join the search (5 variables).
    p.simplex_joints = {0, 1, 2, 4, 5};
  }
  if (!p.strategy.centering) p.centering_joints.clear();
  // B alone servoes the camera pose itself; the simplex strategies search only its orientation
  // and need the centering loop for the translations.
  if (p.space == control::VariableSpace::kCameraPose && !p.strategy.centering && p.strategy.simplex)
    throw InputError(
        "position", 0, "method",
        "the camera-pose variables need the centering loop (Si, Mi, Hi, MiB) or the servo alone (B)");
  if (!p.strategy.centering && setup.task != Task::kApproach5 && p.space == control::VariableSpace::kJoints &&
      setup.task == Task::kGoals24) {
    p.simplex_joints = {0, 1, 2, 4, 5};
  }
  const bool camera_servo = p.space == control::VariableSpace::kCameraPose && !p.strategy.simplex;
  if (p.strategy.servo && p.servo_joints.empty() && !camera_servo) {
    // The Broyden servo drives every joint the goal was solved with: joints 1–3, 5, 6 (joint 4
    // held), or all six where the goal needs them (goals24 in camera-pose space).
    p.servo_joints = setup.task == Task::kGoals24 && p.space == control::VariableSpace::kCameraPose
                         ? std::vector<int>{0, 1, 2, 3, 4, 5}
                         : std::vector<int>{0, 1, 2, 4, 5};
    if (setup.centering_only) p.servo_joints = p.simplex_joints;
  }
  if (st.max_moves > 0) p.max_moves = st.max_moves;
  if (st.centering_gain > 0) p.centering.gain = st.centering_gain;
  if (st.initial_step_rad > 0) p.initial_step_rad = st.initial_step_rad;
  if (st.tolerance_fraction >= 0) p.tolerance_fraction = st.tolerance_fraction;
  if (st.max_restarts >= 0) p.max_restarts = st.max_restarts;
  if (st.optimizer.restart.cost_fraction != control::optim::RestartOptions{}.cost_fraction)
    p.restart_fraction = st.optimizer.restart.cost_fraction;
  return p;
}

PositioningSettings LoadPositioningSettings(const std::string& file) {
  PositioningSettings st;
  const YAML::Node root = LoadYamlFile(file);
  if (!root.IsMap()) throw InputError(file, 0, "", "expected a grasp-gains/1 mapping");
  const YAML::Node pos = root["positioning"];
  if (!pos) throw InputError(file, 0, "positioning", "missing section");
  if (!pos.IsMap())
    throw InputError(file, static_cast<std::size_t>(pos.Mark().line + 1), "positioning",
                     "expected a mapping");
  // A misspelt key was ignored in silence (`max_movez: 3` ran with the default), as `simulate`
  // and `tune` refuse it.
  RejectUnknownKeys(pos, "positioning",
                    {"centering_gain", "max_moves", "handoff_tolerance_mm", "simplex", "servo"}, file);
  st.centering_gain = GetOr<double>(pos, "centering_gain", file, 0.0);
  st.max_moves = GetOr<int>(pos, "max_moves", file, 0);
  st.handoff_tolerance_mm = GetOr<double>(pos, "handoff_tolerance_mm", file, 0.0);
  // Absent means the task's default; given, it must be a value the loop can use (0 was taken as
  // absent, against the messages' own ranges).
  if (pos["centering_gain"] && !(st.centering_gain > 0 && st.centering_gain <= 1.5))  // NaN too
    throw InputError(file, static_cast<std::size_t>(pos["centering_gain"].Mark().line + 1), "positioning.centering_gain", "must be in (0, 1.5]");
  if (pos["max_moves"] && st.max_moves < 1)
    throw InputError(file, static_cast<std::size_t>(pos["max_moves"].Mark().line + 1),
                     "positioning.max_moves", "must be >= 1");
  // As gains.yaml's own reader (control::GainsFromYaml) bounds it.
  if (pos["handoff_tolerance_mm"] && !(st.handoff_tolerance_mm > 0 && std::isfinite(st.handoff_tolerance_mm)))
    throw InputError(file, static_cast<std::size_t>(pos["handoff_tolerance_mm"].Mark().line + 1),
                     "positioning.handoff_tolerance_mm", "must be finite and > 0");
  if (const YAML::Node sx = pos["simplex"]; sx && !sx.IsMap())  // `simplex: B` was ignored in silence
    throw InputError(file, static_cast<std::size_t>(sx.Mark().line + 1), "positioning.simplex",
                     "expected a mapping {method, reflection, …}");
  if (const YAML::Node sx = pos["simplex"]; sx && sx.IsMap()) {
    RejectUnknownKeys(sx, "positioning.simplex",
                      {"method", "initial_step_rad", "tolerance_fraction", "max_restarts", "restart_fraction",
                       "reflection", "expansion", "contraction", "shrink"},
                      file);
    if (sx["method"]) st.method = Get<std::string>(sx, "method", file);
    st.initial_step_rad = GetOr<double>(sx, "initial_step_rad", file, 0.0);
    st.tolerance_fraction = GetOr<double>(sx, "tolerance_fraction", file, -1.0);
    st.max_restarts = GetOr<int>(sx, "max_restarts", file, -1);
    st.optimizer.restart.cost_fraction = GetOr<double>(sx, "restart_fraction", file, st.optimizer.restart.cost_fraction);
    // Given, each must be usable (0 or -1 read as "absent"; 5 rad failed every run with exit 1):
    // the ranges of control::PositionerOptions::Validate, at the value's line.
    const auto line_of = [&](const char* key) { return static_cast<std::size_t>(sx[key].Mark().line + 1); };
    if (sx["initial_step_rad"] && !(st.initial_step_rad > 0 && st.initial_step_rad < 1))
      throw InputError(file, line_of("initial_step_rad"), "positioning.simplex.initial_step_rad",
                       "must be in (0, 1)");
    if (sx["tolerance_fraction"] && !(st.tolerance_fraction >= 0 && std::isfinite(st.tolerance_fraction)))
      throw InputError(file, line_of("tolerance_fraction"), "positioning.simplex.tolerance_fraction",
                       "must be finite and >= 0");
    if (sx["max_restarts"] && st.max_restarts < 0)
      throw InputError(file, line_of("max_restarts"), "positioning.simplex.max_restarts", "must be >= 0");
    if (sx["restart_fraction"] &&
        !(st.optimizer.restart.cost_fraction >= 0 && std::isfinite(st.optimizer.restart.cost_fraction)))
      throw InputError(file, line_of("restart_fraction"), "positioning.simplex.restart_fraction",
                       "must be finite and >= 0");
    auto& k = st.optimizer.simplex.coefficients;
    k.reflection = GetOr<double>(sx, "reflection", file, k.reflection);
    k.expansion = GetOr<double>(sx, "expansion", file, k.expansion);
    k.contraction = GetOr<double>(sx, "contraction", file, k.contraction);
    k.shrink = GetOr<double>(sx, "shrink", file, k.shrink);
    // At load, at the value's line (each run failed with "options: simplex.coefficients…", exit 1).
    if (const auto [name, why] = k.Problem(); !name.empty())
      throw InputError(
          file, LineOfPath(root, "positioning.simplex." + name, LineOfPath(root, "positioning.simplex")),
          "positioning.simplex." + name, why + ", got " + FormatNumber(k.Value(name)));
    try {
      control::ParseStrategy(st.method);
    } catch (const InputError&) {
      throw InputError(file, static_cast<std::size_t>(sx["method"].Mark().line + 1), "positioning.simplex.method",
                       "unknown strategy '" + st.method + "' (expected S, M, Si, Mi, GN, H, Hi, B, MB, MiB)");
    }
  }
  if (const YAML::Node sv = pos["servo"]) {
    if (!sv.IsMap()) throw InputError(file, static_cast<std::size_t>(sv.Mark().line + 1), "positioning.servo", "expected a mapping");
    control::ServoOptions so;
    // name, field, lower bound, whether the bound is exclusive
    struct Real {
      const char* key;
      double control::ServoOptions::*field;
      double lower;
      bool exclusive;
    };
    struct Count {
      const char* key;
      int control::ServoOptions::*field;
      int lower;
    };
    using S = control::ServoOptions;
    const Real reals[] = {{"probe_rad", &S::probe_rad, 0, true},           {"gain", &S::gain, 0, true},
                          {"max_step_rad", &S::max_step_rad, 0, true},     {"damping", &S::damping, 0, false},
                          {"tolerance_px", &S::tolerance_px, 0, false},    {"reprobe_drop", &S::reprobe_drop, 0, false},
                          {"min_probe_rad", &S::min_probe_rad, 0, true},   {"restart_rms_px", &S::restart_rms_px, 0, false},
                          {"restart_probe_factor", &S::restart_probe_factor, 0, true},
                          {"length_scale_m", &S::length_scale_m, 0, true}, {"switch_cost_fraction", &S::switch_cost_fraction, 0, false},
                          {"switch_budget_fraction", &S::switch_budget_fraction, 0, false}};
    const Count counts[] = {{"reprobe_after", &S::reprobe_after, 1}, {"stall_steps", &S::stall_steps, 0}, {"restarts", &S::restarts, 0}};
    const std::pair<const char*, bool S::*> flags[] = {
        {"reprobe_keeps_last_step", &S::reprobe_keeps_last_step}};
    for (const auto& kv : sv) {
      const std::string key = kv.first.as<std::string>();
      const std::size_t line = static_cast<std::size_t>(kv.second.Mark().line + 1);
      const std::string field = "positioning.servo." + key;
      // Get's type error names the bare key; re-raised with the section's path.
      const auto read = [&]<class T>(T fallback) {
        try {
          return GetOr<T>(sv, key, file, fallback);
        } catch (const InputError& e) {
          throw InputError(file, line, field, e.message());
        }
      };
      bool known = false;
      for (const Real& r : reals)
        if (key == r.key) {
          const double v = read(so.*r.field);
          if (!std::isfinite(v) || (r.exclusive ? v <= r.lower : v < r.lower))
            throw InputError(file, line, field, std::string("must be ") + (r.exclusive ? "> 0" : ">= 0"));
          // The upper bounds of control::PositionerOptions::Validate, here at the value's line
          // (the run failed later with exit 1, naming no file).
          if (key == "probe_rad" && !(v < 0.5)) throw InputError(file, line, field, "must be in (0, 0.5)");
          if (key == "gain" && !(v <= 1.5)) throw InputError(file, line, field, "must be in (0, 1.5]");
          if (key == "switch_cost_fraction" && !(v > 0 && v < 1))
            throw InputError(file, line, field, "must be in (0, 1)");
          so.*r.field = v;
          known = true;
        }
      for (const Count& c : counts)
        if (key == c.key) {
          const int v = read(so.*c.field);
          if (v < c.lower) throw InputError(file, line, field, "must be >= " + std::to_string(c.lower));
          so.*c.field = v;
          known = true;
        }
      for (const auto& [name, member] : flags)
        if (key == name) {
          so.*member = read(so.*member);
          known = true;
        }
      if (!known) throw InputError(file, line, field, "unknown servo setting (see control::ServoOptions / README)");
    }
    if (so.min_probe_rad > so.probe_rad)
      throw InputError(file, static_cast<std::size_t>(sv.Mark().line + 1), "positioning.servo.min_probe_rad", "must not exceed probe_rad");
    st.servo = so;
  }
  return st;
}

namespace {
PositioningResult RunPositioningWith(const TaskSetup& setup, const PositioningSettings& st,
                                     const SuccessTolerance& tol, std::string* cost_name);
}  // namespace

// The run, with the cost and target it used named in the result (summary.csv wrote "default").
PositioningResult RunPositioning(const TaskSetup& setup, const PositioningSettings& st, const SuccessTolerance& tol) {
  std::string cost = "none";
  PositioningResult r = RunPositioningWith(setup, st, tol, &cost);
  r.cost = cost;
  r.target = TargetName(setup.target);
  return r;
}

namespace {
PositioningResult RunPositioningWith(const TaskSetup& setup, const PositioningSettings& st,
                                     const SuccessTolerance& tol, std::string* cost_name) {
  if (st.method == "IBVS") {  // the calibrated reference (knows the model), not the controller
    IbvsOptions io;
    if (st.max_moves > 0) io.max_moves = st.max_moves;
    return RunVispIbvs(setup, io, tol);
  }
  control::CostOptions cost_options = setup.cost;
  // goals24: the Broyden servo alone (B) and NLopt's Nelder–Mead run on the moments cost by
  // default — the SSD's basin is too narrow for them at 10–30 deg of tilt (README) — while the
  // simplex strategies keep the thesis's SSD against rotated references (§4.3.2).
  const bool servo_alone = st.method == "NLopt" || (st.method != "IBVS" && !control::ParseStrategy(st.method).simplex);
  if (setup.task == Task::kGoals24 && st.cost.empty() && servo_alone) cost_options.kind = control::CostKind::kMoments;
  if (!st.cost.empty()) {
    CheckCostFitsTask(st.cost, setup.task);
    cost_options.kind = control::ParseCostKind(st.cost);
  }
  *cost_name = control::CostKindName(cost_options.kind);
  if (st.method == "NLopt") {  // the off-the-shelf baseline on the same cost and budget
    NloptOptions no;
    no.max_moves = st.max_moves > 0 ? st.max_moves : setup.positioner.max_moves;
    if (st.initial_step_rad > 0) no.initial_step_rad = st.initial_step_rad;
    TaskSetup same_cost = setup;  // shallow (cv::Mat shares the goal image)
    same_cost.cost = cost_options;
    return RunNloptNelderMead(same_cost, no, tol);
  }
  PositioningResult r;
  r.task = TaskName(setup.task);
  r.method = st.method;
  SimulatedArm arm(setup.arm, setup.intrinsics, MakeTargetScene(setup.target, setup.world_T_object), setup.start);
  SimRobot robot(arm);
  const control::ImageCost cost(cost_options, setup.goal_image);
  const control::PositionerOptions popt = MakePositionerOptions(setup, st);
  const Eigen::Isometry3d goal_flange = CalcFlangePose(setup.arm, setup.goal_joints);

  auto errors = [&](const Joints& q) {
    const Eigen::Isometry3d cam = CalcCameraPose(setup.arm, q);
    const PoseError e = CalcPoseError(cam, setup.goal_camera);
    const double ang = setup.roll_free ? CalcAxisAngle(cam, setup.goal_camera) : e.angle_rad;
    return std::pair<double, double>(e.position_m * 1000, ang / kDeg);
  };
  r.start_cost = cost.Evaluate(arm.Capture()).cost;
  int move = 0;
  const control::StopHook hook = [&](const control::JointVector& q) {
    ++move;
    const auto [mm, deg] = errors(q);
    r.position_error_trace_mm.push_back(mm);
    r.angle_error_trace_deg.push_back(deg);
    if (st.handoff_tolerance_mm > 0 && !setup.centering_only && mm <= st.handoff_tolerance_mm) {
      if (r.handoff_move < 0) r.handoff_move = move;
      return true;
    }
    return false;
  };
  r.controller = control::RunPositioner(robot, cost, popt, hook);
  const control::PositionerResult& c = r.controller;
  r.moves = c.moves;
  r.robot_moves = c.robot_moves;
  r.optimizer_moves = c.optimizer_moves;
  r.servo_moves = c.servo_moves;
  r.iterations = c.summary.iterations;
  r.restarts = c.summary.restarts;
  r.final_cost = c.final_cost;
  r.limit_violations = arm.limit_violations();
  const auto [mm, deg] = errors(arm.joints());
  r.position_error_mm = mm;
  r.angle_error_deg = deg;
  const control::ImageFeatures f = control::ExtractFeatures(arm.Capture(), cost.polarity());
  r.final_size_error_percent = f.found ? 100 * std::abs(f.size_px / cost.goal_features().size_px - 1) : 100;
  r.final_form_factor = f.found ? f.form_factor : 0;
  r.centroid_error_px = f.found ? std::hypot(f.x_px - setup.intrinsics.width / 2.0, f.y_px - setup.intrinsics.height / 2.0) : 1e9;
  const Eigen::Isometry3d flange = CalcFlangePose(setup.arm, arm.joints());
  const Eigen::Vector3d obj = setup.world_T_object.translation();
  r.object_offset_mm = ((flange.inverse() * obj) - (goal_flange.inverse() * obj)) * 1000;
  if (setup.centering_only) {
    r.success = r.centroid_error_px <= 2.0;
  } else {
    r.success = (mm <= tol.mm && deg <= tol.deg) || c.stopped_by_supervisor;
  }
  // "not converged: eq. 3.10: cost spread 48.5 <= 64.9" read as if it had converged: the search did
  // stop by its own test, away from the goal.
  r.status = r.limit_violations > 0 ? "joint limit commanded"
                                    : (r.success ? "ok" : "missed the goal; the search ended: " + c.message);
  return r;
}
}  // namespace

PositioningResult RunPositioning(Task task, const Joints& start, const PositioningSettings& settings) {
  TaskOptions o;
  o.task = task;
  TaskSetup s = MakeTask(o);
  if (task != Task::kGoals24) s.start = start;
  return RunPositioning(s, settings);
}

}  // namespace graspkit::world
