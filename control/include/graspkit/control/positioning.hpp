#pragma once
// Uncalibrated, model-less positioning by simplex visual servoing (thesis ch. 3–4).
//
// The optimizer (graspkit/control/optim) proposes the next pose in the search variables; one
// request is one robot move; the cost of eq. 2.23/4.1/4.2 is measured from the image at the end
// of the move and, for the modified simplex, from the images taken along the move (its line
// search, §3.3.1). Strategies (Table 4.2 names):
//   S  classical (Nelder–Mead) simplex          M  modified simplex (§3.3.1)
//   Si / Mi  the same with the image-based centering loop (§4.3.1)
//   GN Gauss–Newton with an on-line (RLS) Jacobian estimate alone (ch. 2, eqs. 2.18, 2.21–2.22)
//   H / Hi  modified simplex switching to Gauss–Newton near the optimum (§4.4.1), without / with centering
//   B  the uncalibrated Gauss–Newton servo alone: eq. 2.18 on the cost's residual vector with the
//      Jacobian probed once (n moves) and then Broyden-updated from every move (eq. 2.20), in a
//      trust region — ch. 2's scheme run by the positioner itself (no optimizer object). Its
//      variables are the servo joints, or in camera-pose space (servo_joints empty) the 6-DOF
//      camera pose through the robot's Cartesian interface: an interaction matrix estimated
//      on-line, without intrinsics or depth
//   MB modified simplex until it has converged or brought the cost below ServoOptions::
//      switch_cost_fraction of the start, then B from its best vertex (§4.4.1's hybrid)
//   MiB Mi (in joint or camera-pose space) the same way, then B on `servo_joints`: the centred
//      simplex gets near, the servo finishes (against the one rotated reference matched at the
//      hand-off, so that its residual stays continuous)
// Every variant restarts out of a local minimum (§4.4.3) through optim's RestartOptions.
// Variables: joints (a subset; §4.3.2 "joint space") or the camera orientation (pitch, yaw)
// through the robot's Cartesian interface, with translations held by the centering loop
// (§4.3.2 "Cartesian space"; roll handled by off-line rotated references in the cost).
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/control/optim/optimizer.hpp"
#include "graspkit/control/robot.hpp"

namespace graspkit::control {

enum class VariableSpace { kJoints, kCameraPose };

struct Strategy {
  optim::Method method = optim::Method::kModifiedSimplex;
  bool centering = false;
  std::string name = "M";
  bool simplex = true;  ///< run the optimizer (false: B, the servo alone)
  bool servo = false;   ///< finish with the Broyden Gauss–Newton servo (B, MB)
};
/// One of StrategyNames(); throws InputError otherwise.
Strategy ParseStrategy(std::string_view name);
/// The strategies' names: S, M, Si, Mi, GN, H, Hi, B, MB, MiB.
const NameList& StrategyNames();

/// The image-based centering loop (§4.3.1): a proportional law on the centroid error (and, in
/// camera-pose space, on the size error) through an image Jacobian estimated from the robot's
/// own motion (two or three probing moves, then Broyden updates, eq. 2.20) — no model needed.
struct CenteringOptions {
  double gain = 0.8;          ///< fraction of the estimated correction applied per servo step
  int max_steps = 3;          ///< servo steps after each optimizer move
  double tolerance_px = 0.75; ///< centred when the centroid is this close to its goal
  double probe_rad = 0.03;    ///< joint probe for the initial Jacobian
  double probe_m = 0.01;      ///< camera translation probe (camera-pose space)
  double max_step_rad = 0.15; ///< longest servo correction per joint
  double max_step_m = 0.05;   ///< longest servo translation
};

/// The uncalibrated Gauss–Newton servo of strategies B and MB (ch. 2): Δq = −(JᵀJ + μI)⁻¹Jᵀf
/// with J ≈ ∂f/∂q estimated from the robot's own moves — no kinematics, no intrinsics.
struct ServoOptions {
  double probe_rad = 0.03;      ///< joint probe of the initial Jacobian (one move per joint)
  double gain = 1.0;            ///< α of eq. 2.18 (1 = the full Gauss–Newton step)
  double max_step_rad = 0.25;   ///< trust radius (Euclidean over the searched joints) at most
  double damping = 1e-8;        ///< μ relative to the largest eigenvalue of JᵀJ (Levenberg)
  double tolerance_px = 0.02;   ///< stop when the residual's RMS is below this (binary-mask centroids resolve ~0.02 px)
  int reprobe_after = 3;        ///< failed steps in a row before the Jacobian is probed again
  /// ... or servo steps without 1 % progress of the best cost (0 = off): catches a servo that
  /// dithers around a false minimum with alternating small gains and losses.
  int stall_steps = 15;
  double reprobe_drop = 0.01;   ///< ... or once the cost fell below this fraction of the cost at the last probe
  double min_probe_rad = 0.005; ///< smallest re-probe
  /// Joint space: a re-probe keeps the Jacobian along the last servo step (its secant is exact)
  /// and probes only the n − 1 directions orthogonal to it. On the screw from 44 starts about the
  /// Table 4.3 ones: 34/44 within 2 mm / 0.5 deg in 40 moves instead of 19/44 (README).
  bool reprobe_keeps_last_step = true;
  /// §4.4.3 for the servo: when it stalls (two fresh Jacobians without progress, or stall_steps
  /// steps without 1 % progress) with the residual's RMS still above restart_rms_px (a local
  /// minimum, not the cost's floor, which the converged runs reach at ~0.02 px), it moves back to
  /// where it started and runs again with probes restart_probe_factor as large; at most `restarts`
  /// times. Pixel residuals only. (0.2 px, 2 restarts: the 24-goal test's camera-space goal 10
  /// sat at 0.8 px 215 mm off and goal 19 needed a second attempt.)
  int restarts = 2;
  double restart_rms_px = 0.2;
  double restart_probe_factor = 0.5;
  /// B in camera-pose space (no servo_joints): the servo's variables are the camera translation
  /// divided by this length and the rotation vector, so that one unit of each moves the image
  /// comparably (a rough working distance, 1 rad about the object ~ this far; not a calibration).
  /// probe_rad, max_step_rad and min_probe_rad then apply to these scaled variables.
  double length_scale_m = 0.4;
  /// MB: hand over from the simplex once its best cost is below this fraction of the start cost.
  double switch_cost_fraction = 0.05;
  /// ... or at the latest once this share of the move budget is used.
  double switch_budget_fraction = 0.6;
};

struct PositionerOptions {
  Strategy strategy;
  VariableSpace space = VariableSpace::kJoints;
  std::vector<int> simplex_joints = {0, 1, 2};    ///< joint space: the search variables
  std::vector<int> centering_joints = {4, 5};     ///< joint space: driven by the centering loop
  /// B, MB, MiB: the joints the Broyden servo drives (empty = simplex_joints).
  std::vector<int> servo_joints;
  CenteringOptions centering;
  ServoOptions servo;
  /// Initial simplex edge per variable [rad] (joints, or pitch/yaw in camera-pose space).
  double initial_step_rad = 0.08;
  /// Budget of robot moves: optimizer moves + servo steps + probes + the final move.
  int max_moves = 150;
  /// Commands stay this far inside the joint limits (the controller never commands past them).
  double limit_margin_rad = 0.01;
  /// §4.3.1: convergence when the spread of the vertex costs (3.10) falls below this fraction
  /// of the cost at the start pose (the thesis: 0.25 % of the mean starting cost).
  double tolerance_fraction = 0.0025;
  /// §4.4.3: a converged simplex still above this fraction of the starting mean cost restarts.
  double restart_fraction = 0.01;
  int max_restarts = 3;
  /// Feed the images taken along a move to the optimizer (the modified simplex's line search).
  bool use_samples = true;
  /// Use every k-th frame taken along a move as a sample (1 = all).
  int sample_stride = 2;
  /// Gauss–Newton / hybrid Jacobian estimator settings and the rest (method is overwritten).
  optim::Options optimizer;

  void Validate() const;  ///< throws InputError naming the field
};

struct MoveRecord {
  int move = 0;          ///< 1, 2, ... (physical robot moves)
  std::string kind;      ///< "optimizer", "servo", "probe", "final"
  double cost = 0;       ///< at the end of the move
  JointVector joints;    ///< measured at the end of the move
};

struct PositionerResult {
  optim::Summary summary;
  std::vector<MoveRecord> moves;
  int robot_moves = 0;       ///< all physical moves
  int optimizer_moves = 0;   ///< of which requested by the optimizer
  int servo_moves = 0;       ///< of which centering steps and probes
  double final_cost = 0;
  JointVector final_joints = JointVector::Zero();
  bool stopped_by_supervisor = false;
  std::string message;
};

/// Called after every move with the measured joints; returning true ends the run (used by the
/// caller for the hand-off to the grasp stage).
using StopHook = std::function<bool(const JointVector&)>;

/// Runs one positioning from wherever the robot is. The robot ends at the best pose found.
PositionerResult RunPositioner(Robot& robot, const ImageCost& cost, const PositionerOptions& options,
                               const StopHook& stop = {});

}  // namespace graspkit::control
