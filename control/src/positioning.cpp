#include "graspkit/control/positioning.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "graspkit/models/error.hpp"

namespace graspkit::control {

namespace {
// The one list of strategies (a function-local table: StrategyNames() may be called from other
// files' static initializers).
const std::vector<Strategy>& Strategies() {
  using optim::Method;
  static const std::vector<Strategy> all = {{Method::kNelderMead, false, "S"},
                                            {Method::kModifiedSimplex, false, "M"},
                                            {Method::kNelderMead, true, "Si"},
                                            {Method::kModifiedSimplex, true, "Mi"},
                                            {Method::kGaussNewton, false, "GN"},
                                            {Method::kHybrid, false, "H"},
                                            {Method::kHybrid, true, "Hi"},
                                            {Method::kModifiedSimplex, false, "B", false, true},
                                            {Method::kModifiedSimplex, false, "MB", true, true},
                                            {Method::kModifiedSimplex, true, "MiB", true, true}};
  return all;
}
}  // namespace

const NameList& StrategyNames() {
  static const NameList names = NamesOf(Strategies(), [](const Strategy& s) { return s.name; });
  return names;
}

Strategy ParseStrategy(std::string_view name) {
  for (const auto& s : Strategies())
    if (s.name == name) return s;
  throw InputError(
      "options", 0, "method",
      "unknown strategy '" + std::string(name) + "' (expected " + JoinNames(StrategyNames()) + ")");
}

void PositionerOptions::Validate() const {
  auto bad = [](const char* field, const std::string& what) { throw InputError("positioning", 0, field, what); };
  if (space == VariableSpace::kJoints) {
    if (simplex_joints.empty()) bad("simplex_joints", "needs at least one joint");
    for (int j : simplex_joints)
      if (j < 0 || j > 5) bad("simplex_joints", "joint indices are 0..5");
    for (int j : centering_joints) {
      if (j < 0 || j > 5) bad("centering_joints", "joint indices are 0..5");
      if (std::find(simplex_joints.begin(), simplex_joints.end(), j) != simplex_joints.end())
        bad("centering_joints", "a joint cannot be both searched and servoed");
    }
    if (strategy.centering && centering_joints.size() != 2) bad("centering_joints", "the centering loop needs 2 joints");
  }
  if (!(initial_step_rad > 0 && initial_step_rad < 1)) bad("initial_step_rad", "must be in (0, 1)");
  if (max_moves < 1) bad("max_moves", "must be >= 1");
  if (!(centering.gain > 0 && centering.gain <= 1.5)) bad("centering_gain", "must be in (0, 1.5]");
  if (centering.max_steps < 0) bad("centering.max_steps", "must be >= 0");
  if (!(tolerance_fraction >= 0)) bad("tolerance_fraction", "must be >= 0");
  if (!(restart_fraction >= 0)) bad("restart_fraction", "must be >= 0");
  if (max_restarts < 0) bad("max_restarts", "must be >= 0");
  if (sample_stride < 1) bad("sample_stride", "must be >= 1");
  if (!(limit_margin_rad >= 0)) bad("limit_margin_rad", "must be >= 0");
  if (strategy.servo) {
    const std::vector<int>& sj = servo_joints.empty() ? simplex_joints : servo_joints;
    if (space != VariableSpace::kJoints && servo_joints.empty() && strategy.simplex)
      bad("servo_joints", "needed when the simplex searches the camera pose");
    if (sj.empty() && !(space == VariableSpace::kCameraPose && !strategy.simplex)) bad("servo_joints", "needs at least one joint");
    for (int j : sj)
      if (j < 0 || j > 5) bad("servo_joints", "joint indices are 0..5");
    if (!(servo.probe_rad > 0 && servo.probe_rad < 0.5)) bad("servo.probe_rad", "must be in (0, 0.5)");
    if (!(servo.length_scale_m > 0)) bad("servo.length_scale_m", "must be > 0");
    if (!(servo.gain > 0 && servo.gain <= 1.5)) bad("servo.gain", "must be in (0, 1.5]");
    if (!(servo.max_step_rad > 0)) bad("servo.max_step_rad", "must be > 0");
    if (!(servo.damping >= 0)) bad("servo.damping", "must be >= 0");
    if (!(servo.tolerance_px >= 0)) bad("servo.tolerance_px", "must be >= 0");
    if (servo.reprobe_after < 1) bad("servo.reprobe_after", "must be >= 1");
    if (!(servo.switch_cost_fraction > 0 && servo.switch_cost_fraction < 1)) bad("servo.switch_cost_fraction", "must be in (0, 1)");
  }
}

namespace {

using optim::Vector;

/// One positioning run: the robot, the image cost, the centering servo and the bookkeeping.
class Session {
 public:
  Session(Robot& robot, const ImageCost& cost, const PositionerOptions& o, const StopHook& stop)
      : robot_(robot), cost_(cost), o_(o), stop_(stop) {
    const JointLimits lim = robot.limits();
    lower_ = lim.lower_rad.array() + o.limit_margin_rad;
    upper_ = lim.upper_rad.array() - o.limit_margin_rad;
    q_ = robot.MeasuredJoints().cwiseMax(lower_).cwiseMin(upper_);
    image_ = robot.Capture();
    value_ = cost.Evaluate(image_);
  }

  bool BudgetLeft() const { return result_.robot_moves < o_.max_moves && !result_.stopped_by_supervisor; }

  /// Commands a joint move (clamped strictly inside the limits: never beyond them).
  bool MoveJoints(const JointVector& target_in, const char* kind, std::vector<RobotFrame>* frames_out = nullptr) {
    if (!BudgetLeft()) return false;
    const JointVector target = target_in.cwiseMax(lower_).cwiseMin(upper_);
    std::vector<RobotFrame> frames = robot_.MoveJoints(target);
    Record(frames, kind);
    if (frames_out) *frames_out = std::move(frames);
    return true;
  }

  bool MoveCamera(const CameraIncrement& inc, const char* kind, std::vector<RobotFrame>* frames_out = nullptr) {
    if (!BudgetLeft()) return false;
    std::vector<RobotFrame> frames;
    if (!robot_.MoveCamera(inc, frames)) return false;
    // The Cartesian controller of the robot may reach a joint limit; the robot refuses those, so
    // any accepted move is within the limits.
    pose_ = pose_ * Increment(inc);
    Record(frames, kind);
    if (frames_out) *frames_out = std::move(frames);
    return true;
  }

  // ---- the centering loop (§4.3.1) ----------------------------------------------------------

  /// Servo error: centroid minus its goal (px); in camera-pose space also the size error, as the
  /// difference of sqrt(size) (px), held by the translation along the optical axis.
  Eigen::VectorXd ServoError(const ImageFeatures& f) const {
    const ImageFeatures& g = cost_.goal_features();
    const bool cart = o_.space == VariableSpace::kCameraPose;
    Eigen::VectorXd e(cart ? 3 : 2);
    e[0] = f.x_px - g.x_px;
    e[1] = f.y_px - g.y_px;
    if (cart) e[2] = std::sqrt(f.size_px) - std::sqrt(g.size_px);
    return e;
  }

  Eigen::VectorXd ServoCommand(const Eigen::VectorXd& du) {
    if (o_.space == VariableSpace::kCameraPose) {
      CameraIncrement inc = CameraIncrement::Zero();
      Eigen::Vector3d t = du.head<3>();
      if (t.norm() > o_.centering.max_step_m) t *= o_.centering.max_step_m / t.norm();
      inc.head<3>() = t;
      if (!MoveCamera(inc, "servo")) return Eigen::VectorXd::Zero(3);
      return t;
    }
    JointVector q = q_;
    Eigen::VectorXd applied(2);
    for (int k = 0; k < 2; ++k) {
      const int j = o_.centering_joints[static_cast<std::size_t>(k)];
      const double d = std::clamp(du[k], -o_.centering.max_step_rad, o_.centering.max_step_rad);
      q[j] = std::clamp(q_[j] + d, lower_[j], upper_[j]);
      applied[k] = q[j] - q_[j];
    }
    if (!MoveJoints(q, "servo")) return Eigen::VectorXd::Zero(2);
    return applied;
  }

  /// Initial image Jacobian of the servo by one probing move per servo variable.
  void ProbeServoJacobian() {
    const int m = o_.space == VariableSpace::kCameraPose ? 3 : 2;
    servo_j_ = Eigen::MatrixXd::Zero(m, m);
    for (int k = 0; k < m; ++k) {
      const ImageFeatures before = value_.features;
      Eigen::VectorXd du = Eigen::VectorXd::Zero(m);
      du[k] = m == 3 ? o_.centering.probe_m : o_.centering.probe_rad;
      // Probe away from a nearby limit.
      if (m == 2) {
        const int j = o_.centering_joints[static_cast<std::size_t>(k)];
        if (q_[j] + du[k] > upper_[j]) du[k] = -du[k];
      }
      const Eigen::VectorXd applied = ServoCommand(du);
      if (applied.norm() == 0) continue;
      if (before.found && value_.features.found)
        servo_j_.col(k) = (ServoError(value_.features) - ServoError(before)) / applied[k];
    }
    servo_ready_ = servo_j_.fullPivLu().rank() == m;
  }

  void Center() {
    if (!o_.strategy.centering) return;
    if (!servo_ready_) ProbeServoJacobian();
    if (!servo_ready_) return;
    for (int step = 0; step < o_.centering.max_steps && BudgetLeft(); ++step) {
      if (!value_.features.found) return;
      const Eigen::VectorXd e0 = ServoError(value_.features);
      if (e0.head<2>().norm() <= o_.centering.tolerance_px && (e0.size() == 2 || std::abs(e0[2]) <= 0.25)) return;
      const Eigen::VectorXd du = -o_.centering.gain * servo_j_.fullPivLu().solve(e0);
      const Eigen::VectorXd applied = ServoCommand(du);
      if (applied.norm() == 0 || !value_.features.found) return;
      // Broyden update (eq. 2.20 with a large gain) of the servo Jacobian from this step.
      const Eigen::VectorXd de = ServoError(value_.features) - e0;
      servo_j_ += (de - servo_j_ * applied) * applied.transpose() / applied.squaredNorm();
    }
  }


  // ---- the uncalibrated Gauss–Newton servo (strategies B, MB; ch. 2) ----------------------------

  const std::vector<int>& ServoJoints() const { return o_.servo_joints.empty() ? o_.simplex_joints : o_.servo_joints; }
  /// B in camera-pose space: the servo's variables are the camera pose itself (through the
  /// robot's Cartesian interface) instead of joints.
  bool CameraServo() const { return o_.space == VariableSpace::kCameraPose && o_.servo_joints.empty(); }

  static Eigen::Isometry3d Increment(const CameraIncrement& inc) {
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    d.translation() = inc.head<3>();
    const double a = inc.tail<3>().norm();
    if (a > 0) d.linear() = Eigen::AngleAxisd(a, inc.tail<3>() / a).toRotationMatrix();
    return d;
  }
  /// Camera-pose servo variables of a pose (relative to where the run started, as composed from
  /// the controller's own commands): translation / length_scale_m, then the rotation vector.
  Eigen::VectorXd PoseVariables(const Eigen::Isometry3d& t) const {
    Eigen::VectorXd x(6);
    x.head<3>() = t.translation() / o_.servo.length_scale_m;
    const Eigen::AngleAxisd aa(t.linear());
    x.tail<3>() = aa.angle() * aa.axis();
    return x;
  }
  Eigen::Isometry3d PoseOf(const Eigen::VectorXd& x) const {
    CameraIncrement inc;
    inc.head<3>() = x.head<3>() * o_.servo.length_scale_m;
    inc.tail<3>() = x.tail<3>();
    return Increment(inc);
  }

  /// Sets the servoed joints to x (the rest as they are) and moves there.
  bool MoveSearched(const Eigen::VectorXd& x, const char* kind) {
    if (CameraServo()) {
      const Eigen::Isometry3d d = pose_.inverse() * chart_ * PoseOf(x);
      CameraIncrement inc;
      inc.head<3>() = d.translation();
      const Eigen::AngleAxisd aa(d.linear());
      inc.tail<3>() = aa.angle() * aa.axis();
      return MoveCamera(inc, kind);
    }
    JointVector q = q_;
    const std::vector<int>& sj = ServoJoints();
    for (std::size_t i = 0; i < sj.size(); ++i) q[sj[i]] = x[static_cast<Eigen::Index>(i)];
    return MoveJoints(q, kind);
  }

  /// Forward-difference Jacobian ∂f/∂q of the residual from one probing move per searched joint
  /// (away from a nearby limit). The robot is not brought back between probes: each column is
  /// the secant at a slightly different pose, which Broyden's updates then refine.
  bool ProbeJacobian(Eigen::MatrixXd& jac, double h) {
    if (CameraServo()) {
      jac = Eigen::MatrixXd::Zero(cost_.residual_size(), 6);
      for (int k = 0; k < 6; ++k) {
        chart_ = pose_;  // each probe a motion along one axis of the current camera frame
        const Eigen::VectorXd x0 = Searched(), f0 = value_.residual;
        Eigen::VectorXd x = x0;
        x[k] += h;
        if (!MoveSearched(x, "probe")) {  // refused (out of reach): the other way
          if (!BudgetLeft()) return false;
          x[k] = x0[k] - h;
          if (!MoveSearched(x, "probe")) {
            if (!BudgetLeft()) return false;
            continue;
          }
        }
        jac.col(k) = (value_.residual - f0) / (x[k] - x0[k]);
      }
      return true;
    }
    const std::vector<int>& sj = ServoJoints();
    const int n = static_cast<int>(sj.size());
    jac = Eigen::MatrixXd::Zero(cost_.residual_size(), n);
    for (int k = 0; k < n; ++k) {
      const int j = sj[static_cast<std::size_t>(k)];
      const double d = q_[j] + h <= upper_[j] ? h : -h;
      const Eigen::VectorXd f0 = value_.residual;
      const double q0 = q_[j];
      JointVector q = q_;
      q[j] = std::clamp(q0 + d, lower_[j], upper_[j]);
      if (!MoveJoints(q, "probe")) return false;
      const double applied = q_[j] - q0;
      if (std::abs(applied) < 1e-9) continue;
      jac.col(k) = (value_.residual - f0) / applied;
    }
    return true;
  }

  /// Joint-space re-probe that keeps the secant of the last servo step: after Broyden's update J
  /// maps that step exactly onto the residual change it caused, so only the n − 1 directions
  /// orthogonal to it are probed (one move each; an orthonormal basis of the complement from a
  /// Householder QR of the step), and J keeps its image of the step: J ← J q qᵀ + Σ (Δf_k/h) p_kᵀ.
  /// One move fewer per re-probe. Only the last step: older secants are no longer exact after the
  /// later updates (keeping two or three measured worse, README).
  bool ProbeComplement(Eigen::MatrixXd& jac, double h, const Eigen::VectorXd& step) {
    const Eigen::Index n = jac.cols();
    const Eigen::VectorXd q = step.normalized();
    const Eigen::MatrixXd qm = q;
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(qm);
    const Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd updated = jac * q * q.transpose();
    const std::vector<int>& sj = ServoJoints();
    const auto inside = [&](const Eigen::VectorXd& x) {
      for (std::size_t i = 0; i < sj.size(); ++i) {
        const double v = x[static_cast<Eigen::Index>(i)];
        if (v < lower_[sj[i]] || v > upper_[sj[i]]) return false;
      }
      return true;
    };
    for (Eigen::Index k = 1; k < n; ++k) {
      const Eigen::VectorXd p = basis.col(k);
      const Eigen::VectorXd x0 = Searched(), f0 = value_.residual;
      Eigen::VectorXd x = x0 + h * p;
      if (!inside(x)) x = x0 - h * p;  // away from a nearby limit
      if (!inside(x)) {                // hemmed in both ways: keep the estimate along p
        updated += jac * p * p.transpose();
        continue;
      }
      if (!MoveSearched(x, "probe")) return false;
      const Eigen::VectorXd applied = Searched() - x0;
      updated += (value_.residual - f0) * applied.transpose() / applied.squaredNorm();
    }
    jac = updated;
    return true;
  }

  Eigen::VectorXd Searched() const {
    if (CameraServo()) return PoseVariables(chart_.inverse() * pose_);
    const std::vector<int>& sj = ServoJoints();
    Eigen::VectorXd x(static_cast<Eigen::Index>(sj.size()));
    for (std::size_t i = 0; i < sj.size(); ++i) x[static_cast<Eigen::Index>(i)] = q_[sj[i]];
    return x;
  }

  /// Eq. 2.18 with a Levenberg term and a trust region, Broyden's secant update (eq. 2.20 with a
  /// large gain) after every move, a fresh probe after repeated failures. A step that loses the
  /// features (the cost jumps) is undone and not used for the update.
  void BroydenServo() {
    const ServoOptions& so = o_.servo;
    const int m = cost_.residual_size();
    if (m == 0) return;
    // From here on the residual is measured against the reference the current view matches
    // best (rotated references, §4.3.2): the best-of switch would make it discontinuous.
    fixed_reference_ = value_.reference;
    value_ = cost_.EvaluateAgainst(image_, fixed_reference_);
    Eigen::MatrixXd jac;
    const JointVector q_start = q_;
    const Eigen::Isometry3d pose_start = pose_;
    double probe_h = so.probe_rad;  // the largest probe of this attempt
    int restarts_left = so.restarts;
    if (!ProbeJacobian(jac, probe_h)) return;
    Eigen::VectorXd best_x = Searched();
    best_pose_ = pose_;
    double best_cost = value_.cost;
    double probe_cost = value_.cost;  // the cost where the Jacobian was last probed
    // The residual is in pixels for the feature costs; the SSD's is in grey levels, for which
    // the run ends when fresh probes stop bringing progress instead.
    const CostKind kind = cost_.options().kind;
    const bool pixel_residual = kind == CostKind::kPoints || kind == CostKind::kDots || kind == CostKind::kCentering ||
                                kind == CostKind::kMoments;
    double best_at_probe = value_.cost;
    int idle_probes = 0;
    double radius = so.max_step_rad;
    int failures = 0;
    // Steps since this attempt's lowest cost last fell by 1 %: a servo that dithers (small ups and downs that
    // never make `reprobe_after` failures in a row) is stalled just the same.
    int since_progress = 0;
    double progress_mark = value_.cost;
    servo_message_ = "servo: move budget";
    // After a step that lost the features the robot is not brought back: the next step is taken
    // from the last good point (its residual is known; the world holds still), straight from where
    // the robot is. It goes back only to probe. Saves one move per such failure.
    // (base_x: the searched variables there; in camera-pose space, relative to base_pose, zero.)
    bool off_base = false;
    Eigen::VectorXd last_step;  // the last servo step used in an update since the last probe
    Eigen::VectorXd base_f, base_x;
    double base_cost = 0;
    Eigen::Isometry3d base_pose = pose_;
    const auto back_to_base = [&]() {
      if (!off_base) return true;
      off_base = false;
      chart_ = base_pose;
      return MoveSearched(base_x, "servo");
    };
    while (BudgetLeft()) {
      const Eigen::VectorXd f = off_base ? base_f : value_.residual;
      const double cost = off_base ? base_cost : value_.cost;
      if (pixel_residual && std::sqrt(cost / m) <= so.tolerance_px) {
        servo_message_ = "servo: residual below tolerance";
        break;
      }
      const Eigen::MatrixXd jtj = jac.transpose() * jac;
      const double mu = so.damping * std::max(jtj.diagonal().maxCoeff(), 1e-12);
      Eigen::VectorXd dx = -so.gain * (jtj + mu * Eigen::MatrixXd::Identity(jtj.rows(), jtj.cols())).ldlt().solve(jac.transpose() * f);
      if (!dx.allFinite()) dx.setZero();
      if (dx.norm() > radius) dx *= radius / dx.norm();
      if (dx.norm() < 1e-7) {
        servo_message_ = "servo: step below 1e-7 rad";
        break;
      }
      // Camera-pose servo: the variables are the motion from the current pose in the current
      // camera frame (the frame in which the image Jacobian — the interaction matrix — depends
      // on the image only, so that the estimate carries over from move to move).
      chart_ = off_base ? base_pose : pose_;
      const Eigen::VectorXd x0 = off_base ? base_x : Searched();
      bool refused = false;
      if (!MoveSearched(x0 + dx, "servo")) {
        // Joint moves fail only at the end of the budget; a Cartesian move is refused when the
        // arm cannot reach it: a failed step, the region shrinks.
        if (!BudgetLeft() || !CameraServo()) break;
        refused = true;
      }
      const Eigen::VectorXd applied = Searched() - x0;
      if (refused) {
        radius *= 0.25;
        ++failures;
      } else if (value_.cost > 4 * cost + 1e-9) {
        // Features lost or a bad linearisation: back to where we were, smaller region.
        radius *= 0.25;
        ++failures;
        if (!off_base) {
          off_base = true;
          base_f = f;
          base_cost = cost;
          base_x = x0;
          base_pose = chart_;
        }
      } else {
        off_base = false;
        if (applied.squaredNorm() > 1e-14) {
          jac += (value_.residual - f - jac * applied) * applied.transpose() / applied.squaredNorm();
          last_step = applied;  // its secant now holds exactly
        }
        if (value_.cost < cost) {
          radius = std::min(so.max_step_rad, 2 * radius);
          failures = 0;
        } else {
          radius *= 0.5;
          ++failures;
        }
      }
      if (value_.cost < best_cost) {
        best_cost = value_.cost;
        best_x = Searched();
        best_pose_ = pose_;
      }
      if (value_.cost < 0.99 * progress_mark) {  // this attempt's own progress (not the best of all)
        progress_mark = value_.cost;
        since_progress = 0;
      } else if (so.stall_steps > 0 && ++since_progress >= so.stall_steps) {
        since_progress = 0;
        failures = so.reprobe_after;  // counts as a stale model: re-probe (and maybe restart)
      }
      // Re-probe when the secant model has gone stale (repeated failures), or once the cost has
      // fallen by `reprobe_drop` since the last probe: Broyden's updates only learn the Jacobian
      // along the directions actually moved, and near the goal the weakly observable directions
      // (the orbit about the object) need the full, local Jacobian.
      if (failures >= so.reprobe_after || value_.cost < so.reprobe_drop * probe_cost) {
        failures = 0;
        if (!back_to_base()) break;
        // Probes scaled with the remaining error (the residual ~ distance), so that they stay in the
        // region the next steps will cover.
        const double h = std::clamp(std::sqrt(value_.cost / probe_cost) * probe_h, so.min_probe_rad, probe_h);
        probe_cost = value_.cost;
        // Two fresh Jacobians in a row that brought no 1 % progress: at the cost's floor.
        idle_probes = best_cost > 0.99 * best_at_probe ? idle_probes + 1 : 0;
        best_at_probe = best_cost;
        if (idle_probes >= 2) {
          servo_message_ = "servo: no progress after two fresh Jacobians";
          // §4.4.3: stuck far from a zero residual (a local minimum of the cost, not its floor):
          // back to where the servo started, and again with smaller probes — a Jacobian from
          // nearer the start, hence another path.
          if (!(pixel_residual && std::sqrt(best_cost / m) > so.restart_rms_px && restarts_left > 0)) break;
          --restarts_left;
          if (!MoveJoints(q_start, "servo")) break;
          pose_ = pose_start;
          probe_h = std::max(so.min_probe_rad, so.restart_probe_factor * probe_h);
          idle_probes = 0;
          failures = 0;
          radius = so.max_step_rad;
          if (!ProbeJacobian(jac, probe_h)) break;
          last_step.resize(0);
          probe_cost = best_at_probe = value_.cost;
          progress_mark = value_.cost;
          since_progress = 0;
          servo_message_ = "servo: move budget";
          ++result_.summary.restarts;
          continue;
        }
        const bool keep_step = so.reprobe_keeps_last_step && !CameraServo() && last_step.size() > 0;
        if (!(keep_step ? ProbeComplement(jac, h, last_step) : ProbeJacobian(jac, h))) break;
        last_step.resize(0);
        radius = so.max_step_rad;
        ++result_.summary.restarts;
      }
    }
    if (best_cost < value_.cost && !result_.stopped_by_supervisor) {
      const int budget = o_.max_moves;
      o_.max_moves = result_.robot_moves + 1;  // the final move is always allowed
      if (CameraServo()) best_x = PoseVariables(chart_.inverse() * best_pose_);
      MoveSearched(best_x, "final");
      o_.max_moves = budget;
    }
  }

  // ---- search variables -----------------------------------------------------------------------

  Vector Variables() const {
    if (o_.space == VariableSpace::kCameraPose) return orientation_;
    Vector x(static_cast<Eigen::Index>(o_.simplex_joints.size()));
    for (std::size_t i = 0; i < o_.simplex_joints.size(); ++i) x[static_cast<Eigen::Index>(i)] = q_[o_.simplex_joints[i]];
    return x;
  }

  /// Camera-pose space: orientation (pitch about the camera x axis, yaw about y) relative to the
  /// start, R(x) = Ry(yaw) Rx(pitch); the controller composes its own commands (no model).
  static Eigen::Matrix3d Orientation(const Vector& x) {
    return (Eigen::AngleAxisd(x[1], Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(x[0], Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }

  /// Moves to the search point x; returns the frames taken along the move.
  bool MoveToVariables(const Vector& x, const char* kind, std::vector<RobotFrame>& frames) {
    if (o_.space == VariableSpace::kCameraPose) {
      const Eigen::Matrix3d delta = rotation_.transpose() * Orientation(x);
      const Eigen::AngleAxisd aa(delta);
      CameraIncrement inc = CameraIncrement::Zero();
      inc.tail<3>() = aa.angle() * aa.axis();
      if (!MoveCamera(inc, kind, &frames)) return false;
      rotation_ = Orientation(x);
      orientation_ = x;
      return true;
    }
    JointVector q = q_;
    for (std::size_t i = 0; i < o_.simplex_joints.size(); ++i) q[o_.simplex_joints[i]] = x[static_cast<Eigen::Index>(i)];
    return MoveJoints(q, kind, &frames);
  }

  void Run() {
    const bool cart = o_.space == VariableSpace::kCameraPose;
    const int n = cart ? 2 : static_cast<int>(o_.simplex_joints.size());
    orientation_ = Vector::Zero(2);
    rotation_ = Eigen::Matrix3d::Identity();
    if (!o_.strategy.simplex) {
      BroydenServo();
      Finish(servo_message_);
      return;
    }
    Center();

    optim::Problem problem;
    if (cart) {
      problem.lower = Vector::Constant(2, -1.2);
      problem.upper = Vector::Constant(2, 1.2);
    } else {
      problem.lower.resize(n);
      problem.upper.resize(n);
      for (int i = 0; i < n; ++i) {
        const int j = o_.simplex_joints[static_cast<std::size_t>(i)];
        problem.lower[i] = lower_[j];
        problem.upper[i] = upper_[j];
      }
    }
    const bool needs_residual = o_.strategy.method == optim::Method::kGaussNewton || o_.strategy.method == optim::Method::kHybrid;
    if (needs_residual) problem.residual_size = cost_.residual_size();

    optim::Options opts = o_.optimizer;
    opts.method = o_.strategy.method;
    opts.hybrid.simplex = optim::Method::kModifiedSimplex;
    const double start_cost = std::max(value_.cost, 1e-12);
    opts.stopping.cost_spread = o_.tolerance_fraction * start_cost;
    opts.stopping.x_spread = std::min(opts.stopping.x_spread, 1e-5);
    opts.stopping.max_robot_moves = o_.max_moves;
    opts.restart.max_restarts = o_.max_restarts;
    opts.restart.cost_fraction = o_.restart_fraction;
    opts.simplex.initial_step = Vector::Constant(n, o_.initial_step_rad);
    opts.record_trace = true;
    // MB (§4.4.1): the simplex hands over once it has brought the cost low enough.
    if (o_.strategy.servo) opts.stopping.target_cost = o_.servo.switch_cost_fraction * start_cost;

    const Vector x0 = Variables().cwiseMax(problem.lower).cwiseMin(problem.upper);
    optim::Optimizer opt(problem, x0, opts);
    // MB / MiB: the servo takes over at the latest after this share of the budget.
    const int simplex_budget = o_.strategy.servo ? static_cast<int>(o_.servo.switch_budget_fraction * o_.max_moves) : o_.max_moves;
    while (!opt.Done() && BudgetLeft() && result_.robot_moves < simplex_budget) {
      const optim::Request& rq = opt.Ask();
      optim::Evaluation ev;
      std::vector<RobotFrame> frames;
      const Vector here = Variables();
      if ((rq.target - here).norm() > 1e-12) {
        if (!MoveToVariables(rq.target, "optimizer", frames)) {
          if (!BudgetLeft()) break;
          // Unreachable through the Cartesian interface: rank it as bad without moving.
          ev.cost = 10 * std::max(start_cost, value_.cost);
          if (needs_residual) ev.residual = Vector::Constant(problem.residual_size, std::sqrt(ev.cost / problem.residual_size));
          opt.Tell(ev);
          continue;
        }
        ++result_.optimizer_moves;
        const bool sample_ok = o_.use_samples && (rq.wants_samples || needs_residual) &&
                               !(o_.strategy.centering && (cost_.options().kind == CostKind::kSsd ||
                                                           cost_.options().kind == CostKind::kCombined));
        if (sample_ok && frames.size() > 1) {
          for (std::size_t k = 0; k + 1 < frames.size(); k += static_cast<std::size_t>(o_.sample_stride)) {
            optim::Sample s;
            if (cart) {
              const double t = static_cast<double>(k + 1) / static_cast<double>(frames.size());
              s.x = here + t * (rq.target - here);
            } else {
              s.x.resize(n);
              for (int i = 0; i < n; ++i) s.x[i] = frames[k].joints[o_.simplex_joints[static_cast<std::size_t>(i)]];
            }
            // Frames taken before the centering loop corrects them: their centroid error is
            // left out (§4.3.1 keeps the object centred; the search ranks the rest).
            const ImageCost::Value v =
                o_.strategy.centering ? cost_.EvaluateUncentered(frames[k].image) : cost_.Evaluate(frames[k].image);
            s.cost = v.cost;
            if (needs_residual) s.residual = v.residual;
            ev.samples.push_back(std::move(s));
          }
        }
        Center();
      }
      ev.cost = value_.cost;
      if (needs_residual) ev.residual = value_.residual;
      opt.Tell(ev);
    }
    result_.summary = opt.summary();
    // End at the best point found (one more move when the search stopped elsewhere).
    if (result_.summary.best_x.size() == n && (result_.summary.best_x - Variables()).norm() > 1e-9 &&
        result_.summary.best_cost < value_.cost && !result_.stopped_by_supervisor) {
      std::vector<RobotFrame> frames;
      const int budget = o_.max_moves;
      o_.max_moves = budget + 1 + o_.centering.max_steps;  // the final move is always allowed
      if (MoveToVariables(result_.summary.best_x, "final", frames)) Center();
      o_.max_moves = budget;
    }
    std::string message = !result_.summary.message.empty() ? result_.summary.message
                                                            : std::string(optim::TerminationName(result_.summary.termination));
    // The search did not end itself: say what cut it ("running; then servo: …" read as a contradiction).
    if (result_.summary.termination == optim::TerminationType::kRunning) {
      if (result_.stopped_by_supervisor)
        message = "stopped at the hand-off tolerance";
      else if (o_.strategy.servo && result_.robot_moves >= simplex_budget && BudgetLeft())
        message = "simplex: its share of the move budget (" + std::to_string(simplex_budget) + " moves)";
      else
        message = "move budget (" + std::to_string(o_.max_moves) + " moves)";
    }
    if (o_.strategy.servo && BudgetLeft()) {
      BroydenServo();
      message += "; then " + servo_message_;
    }
    Finish(message);
  }

  void Finish(const std::string& message) {
    result_.final_cost = value_.cost;
    result_.final_joints = q_;
    result_.message = result_.stopped_by_supervisor ? "stopped at the hand-off tolerance" : message;
  }

  PositionerResult Take() { return std::move(result_); }

 private:
  void Record(const std::vector<RobotFrame>& frames, const char* kind) {
    ++result_.robot_moves;
    const std::string k = kind;
    if (k == "servo" || k == "probe") ++result_.servo_moves;
    if (!frames.empty()) {
      image_ = frames.back().image;
      q_ = frames.back().joints;
    } else {
      image_ = robot_.Capture();
      q_ = robot_.MeasuredJoints();
    }
    value_ = fixed_reference_ >= 0 ? cost_.EvaluateAgainst(image_, fixed_reference_) : cost_.Evaluate(image_);
    result_.moves.push_back({result_.robot_moves, k, value_.cost, q_});
    if (stop_ && stop_(q_)) result_.stopped_by_supervisor = true;
  }

  Robot& robot_;
  const ImageCost& cost_;
  PositionerOptions o_;
  StopHook stop_;
  JointVector lower_, upper_, q_;
  cv::Mat image_;
  ImageCost::Value value_;
  Eigen::MatrixXd servo_j_;
  bool servo_ready_ = false;
  std::string servo_message_;
  int fixed_reference_ = -1;  ///< >= 0 while the Broyden servo runs
  /// The camera pose relative to the start as composed from the Cartesian commands (the
  /// controller's own record of what it asked for, not a model).
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d chart_ = Eigen::Isometry3d::Identity();      ///< origin of the servo variables
  Eigen::Isometry3d best_pose_ = Eigen::Isometry3d::Identity();  ///< camera-pose servo's best
  Vector orientation_;
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  PositionerResult result_;
};

}  // namespace

PositionerResult RunPositioner(Robot& robot, const ImageCost& cost, const PositionerOptions& options, const StopHook& stop) {
  options.Validate();
  Session s(robot, cost, options, stop);
  s.Run();
  return s.Take();
}

}  // namespace graspkit::control
