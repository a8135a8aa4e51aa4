#pragma once
// Derivative-free optimizers of the thesis (ch. 3, §2.4.2, §4.4), behind one ask/tell interface.
//
// The caller evaluates. On a robot an evaluation is a *robot move*: one commanded straight-line
// motion (in the optimisation variables, e.g. joint angles) from where the robot is to
// Request::target, after which the cost at the target is measured. While the robot moves, a
// camera keeps taking images, so an evaluation may also return the costs of points sampled along
// the segment Request::start -> Request::target (Evaluation::samples). Those samples are free:
// they cost no extra move. The modified simplex (§3.3.1) uses them as its line search.
//
//   Optimizer opt(problem, x0, options);
//   while (!opt.Done()) {
//     const Request& rq = opt.Ask();
//     opt.Tell(MoveRobotAndMeasure(rq.start, rq.target));   // cost (+ residual, + samples)
//   }
//   const Summary& s = opt.summary();
//
// Counting (Summary): robot_moves = number of Tell() calls (every request is one commanded
// motion, including the "transfer" moves the modified simplex needs to reach the start of a
// scan); evaluations = robot_moves + samples (every cost value received).
//
// Bounds (3.16) are respected by every method, by projection: a trial point is clamped
// component-wise onto [lower, upper] before it is requested (Box's complex clamps too, as in
// Box 1965). General constraints g(x) <= 0 (3.15) are known, cheap functions evaluated by the
// optimizer itself (never a move): an infeasible trial point is moved toward the centroid of
// the other vertices by eq. 3.18 (simplex family) or toward the current point (Gauss–Newton)
// until feasible; it is never requested. Samples the caller reports outside the feasible set are
// ignored. Segments between two feasible points stay feasible when the constraints are convex.
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace graspkit::control::optim {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

enum class Method {
  kNelderMead,       ///< §3.2.1 reflection/expansion/contraction/shrink (Lagarias et al. 1998 rules).
  kBoxComplex,       ///< §3.2.2 Box's complex: k = 2n random feasible vertices (3.17/3.18).
  kModifiedSimplex,  ///< §3.3.1 best point along the scanned reflection segment, reduction (3.19).
  kGaussNewton,      ///< §2.4.2 eq. 2.18 with an on-line Jacobian estimate (2.20 or 2.21–2.22).
  kHybrid,           ///< §4.4.1 simplex, then Gauss–Newton once the estimated Jacobian predicts well.
};
std::string_view MethodName(Method method);
/// "nelder-mead", "box-complex", "modified-simplex", "gauss-newton", "hybrid"; throws InputError.
Method ParseMethod(std::string_view name);

/// The problem as the optimizer sees it. Only the cost (and residual) are measured by the caller.
struct Problem {
  /// Side constraints (3.16): empty = unbounded, else one entry per variable (±inf allowed).
  Vector lower;
  Vector upper;
  /// General constraints (3.15), g_v(x) <= 0, evaluated by the optimizer (cheap, known, e.g.
  /// joint-space limits); never sent to the caller.
  std::vector<std::function<double(const Vector&)>> constraints;
  /// m, the length of the residual vector f(Θ) of eq. 2.10. Required (> 0) by kGaussNewton and
  /// kHybrid; the caller then fills Evaluation::residual. 0 = cost only.
  int residual_size = 0;

  /// Inside the bounds and all g_v(x) <= 0.
  bool IsFeasible(const Eigen::Ref<const Vector>& x) const;
  /// Clamps onto the bounds (no effect on the general constraints).
  Vector Project(const Eigen::Ref<const Vector>& x) const;
};

enum class MoveKind {
  kProbe,     ///< evaluate a trial point (vertex, reflection, Gauss–Newton step, ...)
  kScan,      ///< scan start -> target; the samples along it are used (modified simplex)
  kTransfer,  ///< bring the robot to the start of the next scan (its cost is measured too)
};
std::string_view MoveKindName(MoveKind kind);

/// One commanded motion. The robot moves from `start` (where the optimizer believes it is: the
/// previous request's target, x0 for the first) straight to `target` and measures there.
struct Request {
  std::int64_t index = 0;  ///< 0, 1, 2, ... (= the move number)
  MoveKind kind = MoveKind::kProbe;
  Vector start;
  Vector target;
  /// True when the optimizer uses costs sampled along start -> target (kScan). Samples of other
  /// moves are accepted (they update the best point and the Jacobian estimate) but not needed.
  bool wants_samples = false;
};

/// A cost measured while moving (e.g. a camera frame during the motion): no extra move.
struct Sample {
  Vector x;        ///< where it was measured (need not lie exactly on the segment)
  double cost = 0;
  Vector residual; ///< empty, or Problem::residual_size entries
};

struct Evaluation {
  double cost = std::numeric_limits<double>::quiet_NaN();  ///< at Request::target; must be finite
  Vector residual;              ///< Problem::residual_size entries when > 0, else empty
  std::vector<Sample> samples;  ///< along the move, any order, endpoint excluded; may be empty
};

/// Nelder–Mead coefficients. The thesis's eqs. 3.13/3.14 print γ = 1/2, β = 2, swapping the
/// names of its own definitions (3.5: expansion γ > 1, 3.7: contraction 0 < β < 1); these are
/// the standard values with the definitions' meaning.
struct SimplexCoefficients {
  double reflection = 1.0;   ///< α (3.2), > 0
  double expansion = 2.0;    ///< γ (3.5), > 1 and > α
  double contraction = 0.5;  ///< β (3.7), in (0, 1)
  double shrink = 0.5;       ///< δ, shrink of every vertex toward the best, in (0, 1)
  /// The first coefficient outside its range, as {name ("reflection", …), reason}; {"", ""} if none.
  std::pair<std::string, std::string> Problem() const;
  /// The coefficient of that name ("reflection", "expansion", "contraction", "shrink"), for
  /// quoting it beside Problem()'s reason; NaN for another name.
  double Value(const std::string& name) const;
};

/// Gao & Han (2012), "Implementing the Nelder–Mead simplex algorithm with adaptive parameters":
/// α = 1, γ = 1 + 2/n, β = 0.75 − 1/(2n), δ = 1 − 1/n (equal to the standard ones for n = 2).
SimplexCoefficients GaoHanCoefficients(int n);

struct StoppingOptions {
  /// ε1 of eq. 3.10: stop when the standard deviation of the vertex costs is <= this.
  /// Absolute; default tight enough for a cost whose optimum is 0 to reach ~1e-10.
  double cost_spread = 1e-12;
  /// ε2 of eq. 3.11: stop when the RMS distance of the vertices from their centroid is <= this
  /// (for Gauss–Newton: when a step is shorter than this). Absolute, in variable units.
  double x_spread = 1e-10;
  /// Stop as soon as a measured cost is <= this (the thesis stops at a fraction of the initial
  /// mean cost, §4.3); -inf = off.
  double target_cost = -std::numeric_limits<double>::infinity();
  /// Budget of evaluations (endpoints + samples). The run stops before a request would exceed it.
  std::int64_t max_evaluations = 100000;
  /// Budget of robot moves (requests).
  std::int64_t max_robot_moves = std::numeric_limits<std::int64_t>::max();
  /// Stagnation: stop when the best cost has not decreased by more than
  /// stagnation_relative * |best| over this many iterations. 0 = max(50, 20 n).
  int stagnation_iterations = 0;
  double stagnation_relative = 1e-12;
  /// Simplex collapse: the volume of the unit-normalised edges X_i − X_l, sqrt(det(E E^T)) (1 for
  /// orthogonal edges, 0 when the vertices lie in a hyperplane), below this triggers a restart
  /// from the best vertex (or stops when no restart is left). Variables at which every vertex
  /// sits on the same bound are left out: a simplex lying in an active bound face is not
  /// collapsed, it works in that face. Checked only once the best vertex has not improved for
  /// n + 1 iterations (a flat simplex that still makes progress is left alone).
  double collapse = 1e-8;
};

/// §4.4.3: when the simplex converges (3.10/3.11) while the cost is still high, start a new
/// simplex whose base point X_1 is the best vertex X_l, of the initial size.
struct RestartOptions {
  int max_restarts = 3;
  /// "High" = above cost_fraction × the mean cost of the first simplex (thesis §4.3: 1 %), or
  /// above cost_threshold when that is set (not NaN).
  double cost_fraction = 0.01;
  double cost_threshold = std::numeric_limits<double>::quiet_NaN();
};

struct SimplexOptions {
  SimplexCoefficients coefficients;
  /// Use GaoHanCoefficients(n) instead of `coefficients`.
  bool adaptive = false;
  /// Initial simplex X_1 = x0, X_{j+1} = x0 + step_j e_j (−step_j when that leaves the bounds).
  /// Empty = step_j = initial_step_fraction * max(1, |x0_j|), capped at a quarter of a finite
  /// bound range.
  Vector initial_step;
  double initial_step_fraction = 0.1;
  /// true: vertex j + 1 is placed one step along e_j from the best vertex found so far rather
  /// than from x0 (what NLopt's LN_NELDERMEAD does), so the first simplex already leans downhill.
  bool greedy_initial_simplex = true;
};

struct ComplexOptions {
  /// Number of vertices k; 0 = 2n (Box 1965: k >= n + 1, 2n recommended).
  int size = 0;
  /// Over-reflection α > 1 (Box 1965: 1.3), keeps the complex from flattening.
  double reflection = 1.3;
  /// η of eq. 3.18: fraction of the way toward the centroid per retreat, in (0, 1).
  double retreat = 0.5;
  /// Retreats per trial point before the point is pulled toward the best vertex instead (Guin 1968).
  int max_retreats = 8;
  /// Random numbers r_ij of eq. 3.17 (64-bit Mersenne twister, portable uniform mapping).
  std::uint64_t seed = 1;
};

struct ModifiedSimplexOptions {
  /// Order in which the robot traverses the reflection segment X_h–X_r (§3.3.1).
  /// true (default): the robot first moves to X_r (one move, measuring f(X_r); no transfer to X_h
  /// is needed). If f(X_r) < f(X_l) it scans on from X_r to the expansion point X_e (3.5) and
  /// X_m = the best point of that scan; else if f(X_r) < f(X_s) it keeps X_r (the rest of the
  /// segment is not needed); else it scans back X_r -> X_h and X_m = the best point seen on the
  /// segment. So an iteration costs at most the moves a Nelder–Mead iteration costs, and the
  /// samples replace the contraction and expansion trials.
  /// false: the literal order of the thesis: a transfer move to X_h (when the robot is elsewhere),
  /// then one scan X_h -> X_os + scan_extent (X_os − X_h); X_m = the best point of the scan.
  /// Either way: X_m replaces X_h; when no point of the segment beats f(X_h), reduction 3.19.
  bool scan_from_reflection = true;
  /// Literal order only: 1 = the scan ends at X_r (3.2), 2 = at X_e (3.5).
  double scan_extent = 2.0;
  /// Points of the segment closer to the centroid X_os than centroid_exclusion · ‖X_h − X_os‖
  /// are not taken as X_m: a vertex at the centroid would flatten the simplex into the face
  /// opposite X_h (it then converges inside that face, off the optimum). 0.5 = the Nelder–Mead
  /// contraction β, the closest a Nelder–Mead vertex gets to the centroid.
  double centroid_exclusion = 0.5;
  /// Joint limits as an active set: once every vertex sits on the same bound of some variables,
  /// the simplex keeps only its best (free variables + 1) vertices and works inside that face.
  /// When it converges there, one probe per face variable is moved off the bound (by 10 × the
  /// converged extent); a better probe brings the simplex back to full dimension, else the run
  /// has converged. false = the n + 1 vertices stay (a flat simplex).
  bool bound_faces = true;
};

enum class JacobianEstimator {
  kBroyden,  ///< eq. 2.20 (Broyden / LMS)
  kRls,      ///< eqs. 2.21–2.22 (recursive least squares with forgetting and stabilising terms)
};

/// Jacobian estimation works in scaled variables z_j = x_j / s_j (s = the initial step), so that
/// the gains below are dimensionless.
struct JacobianOptions {
  JacobianEstimator estimator = JacobianEstimator::kBroyden;
  /// Γ = broyden_gain · I of eq. 2.20. Large values make the "1 +" of the denominator negligible,
  /// i.e. Broyden's rank-one secant update; small values give a damped LMS step.
  double broyden_gain = 1e6;
  /// eq. 2.21–2.22, typical ranges from the thesis: λ ∈ [0.95, 0.99], α ∈ [0.1, 0.5],
  /// 0 < β <= 0.01, 0 < δ <= 0.01. P_0 = rls_initial_p · I.
  double rls_forgetting = 0.97;  ///< λ
  double rls_gain = 0.5;         ///< α
  double rls_beta = 0.001;       ///< β
  double rls_delta = 0.001;      ///< δ
  double rls_initial_p = 10.0;
  /// A sample along a move updates the estimate only once it is at least this fraction of the
  /// move's length away from the last point used (the move's target always updates it): with
  /// noisy measurements, a secant over a short baseline is mostly noise.
  double min_update_fraction = 0.25;
};

struct GaussNewtonOptions {
  JacobianOptions jacobian;
  /// α_k of eq. 2.18 at the start; halved after a step that raised the cost, restored (×2, at
  /// most 1) after one that lowered it.
  double step = 1.0;
  /// Longest step, in units of the initial step vector (scaled variables); bounds a step taken
  /// with a poor Jacobian estimate.
  double max_step = 10.0;
  /// The initial Jacobian (standalone Gauss–Newton) is estimated by n probing moves of one
  /// initial step each (forward differences); again, with steps scaled to the recent progress,
  /// after `reprobe_after` rejected steps in a row (α_k halved each time) or a step shorter than
  /// x_spread that was not computed from a fresh probe (each re-probe counts as a restart).
  int reprobe_after = 8;
};

struct HybridOptions {
  /// The simplex that runs first: kNelderMead or kModifiedSimplex.
  Method simplex = Method::kModifiedSimplex;
  /// Switch to Gauss–Newton once the estimate predicted the residual change of each of the last
  /// `window` moves (window = 0: n + 1; start -> target, before learning from that move) to
  /// within this relative error: ‖Δf − J^T ΔΘ‖ / ‖Δf‖ <= switch_prediction_error. Loose
  /// enough for a few % measurement noise; the trial step (trial_ratio) guards the switch.
  double switch_prediction_error = 0.25;
  int window = 0;
  /// ... and once the simplex is near an optimum by one of three rules (the third,
  /// switch_step_ratio, always holds by default): its best cost below switch_cost_fraction × the
  /// mean cost of the first simplex (1 %, the thesis's "converged" level of §4.3; Gauss–Newton converges to the nearest local minimum, so
  /// switching while still far away can land in a worse one, e.g. the f ≈ 3.97 minimum of the
  /// 6-D Rosenbrock function).
  double switch_cost_fraction = 0.01;
  /// ... or once the simplex has shrunk below switch_size_fraction × its first size (eq. 3.11
  /// spread), which does not assume the optimal cost is 0.
  double switch_size_fraction = 0.2;
  /// Return to the simplex (a restart around the best point, of the size the simplex had when
  /// it switched or 10 × the last accepted Gauss–Newton step if smaller) after this many
  /// rejected Gauss–Newton steps in a row (after the trial step passed), or a short step
  /// (< x_spread) with a cost still above the restart threshold. After
  /// RestartOptions::max_restarts fallbacks the run goes on as a plain simplex.
  int fallback_after = 4;
  /// Third "near an optimum" rule: the Gauss–Newton step from the best vertex (projected onto
  /// the bounds) is at most switch_step_ratio × the simplex's extent, i.e. the model's minimum
  /// lies next to the simplex (needs no known optimal cost). Default inf: this rule always
  /// holds, so the switch waits only for the predictions; the trust region (trust_ratio) and the
  /// trial step keep a switch far from the optimum harmless. A finite value (with the cost and
  /// size rules above) holds the switch back until the simplex is near an optimum.
  double switch_step_ratio = std::numeric_limits<double>::infinity();
  /// The first Gauss–Newton step after a switch is a trial: when it achieves less than this
  /// fraction of the decrease ‖f‖² − ‖f + J^T ΔΘ‖² that the linear model (2.19) predicted, the
  /// model is wrong here (non-differentiable or noisy cost): the hybrid hands back to the
  /// simplex as it was, at the cost of that one move, and the next switch needs twice as many
  /// well-predicted moves. 0 = no trial (only fallback_after rejections hand back).
  double trial_ratio = 0.25;
  /// Trust region of the first Gauss–Newton step: at most trust_ratio × the simplex's extent
  /// (scaled variables), where the estimate was checked; doubles after each accepted step up to
  /// GaussNewtonOptions::max_step. 0 = only max_step.
  double trust_ratio = 1.0;
};

struct Options {
  Method method = Method::kNelderMead;
  StoppingOptions stopping;
  RestartOptions restart;
  SimplexOptions simplex;
  ComplexOptions complex;
  ModifiedSimplexOptions modified;
  GaussNewtonOptions gauss_newton;
  HybridOptions hybrid;
  /// Record one TraceEntry per move in Summary::trace.
  bool record_trace = true;

  /// Throws InputError ("options: <field>: <what>") naming the first bad field; checks against
  /// the problem and x0 too (sizes, bounds order, x0 feasible, residual_size for GN/hybrid).
  void Validate(const Problem& problem, const Eigen::Ref<const Vector>& x0) const;
};

enum class TerminationType {
  kRunning,          ///< not finished yet
  kCostSpread,       ///< eq. 3.10 held (converged)
  kSimplexSize,      ///< eq. 3.11 held, or a Gauss–Newton step shorter than x_spread (converged)
  kTargetCost,       ///< a cost <= StoppingOptions::target_cost was measured
  kEvaluationBudget, ///< max_evaluations reached
  kMoveBudget,       ///< max_robot_moves reached
  kStagnation,       ///< no progress over stagnation_iterations
  kSimplexCollapse,  ///< the simplex became degenerate and no restart was left
  kFailure,          ///< e.g. the initial point set could not be made feasible
};
std::string_view TerminationName(TerminationType type);

enum class Phase { kSimplex, kGaussNewton, kJacobianProbe };

struct TraceEntry {
  std::int64_t move = 0;         ///< request index
  std::int64_t evaluations = 0;  ///< evaluations so far, this move's samples included
  int iteration = 0;
  int restart = 0;
  MoveKind kind = MoveKind::kProbe;
  Phase phase = Phase::kSimplex;
  Vector x;                      ///< the move's target
  double cost = 0;               ///< at the target
  double best_cost = 0;          ///< best of everything measured so far (samples included)
};

struct Summary {
  Method method = Method::kNelderMead;
  TerminationType termination = TerminationType::kRunning;
  std::string message;
  std::int64_t evaluations = 0;  ///< robot_moves + samples
  std::int64_t robot_moves = 0;  ///< commanded motions (Tell calls)
  std::int64_t samples = 0;      ///< costs received along moves
  int iterations = 0;            ///< simplex iterations / Gauss–Newton steps
  int restarts = 0;              ///< §4.4.3 restarts, collapse restarts, re-probes, fallbacks
  std::int64_t switch_move = -1; ///< hybrid: the move at which Gauss–Newton took over, else -1
  int handbacks = 0;             ///< hybrid: failed Gauss–Newton trial steps (HybridOptions::trial_ratio)
  Vector best_x;
  double best_cost = std::numeric_limits<double>::infinity();
  std::vector<TraceEntry> trace;

  /// True for kCostSpread, kSimplexSize and kTargetCost.
  bool converged() const;
  /// Evaluations spent when the best cost first went <= `cost` (from the trace); -1 if never.
  std::int64_t EvaluationsToReach(double cost) const;
  /// Robot moves spent when the best cost first went <= `cost` (from the trace); -1 if never.
  std::int64_t MovesToReach(double cost) const;
};

/// The ask/tell driver. Not copyable; movable. Any method, chosen by Options::method.
class Optimizer {
 public:
  /// Validates (throws InputError). x0 must be feasible; it is the robot's position at start
  /// and the first vertex; it is requested first (as move 0) so its cost is measured.
  Optimizer(Problem problem, const Eigen::Ref<const Vector>& x0, Options options);
  ~Optimizer();
  Optimizer(Optimizer&&) noexcept;
  Optimizer& operator=(Optimizer&&) noexcept;
  Optimizer(const Optimizer&) = delete;
  Optimizer& operator=(const Optimizer&) = delete;

  /// True once a stopping rule or a budget ended the run (then Ask() must not be called).
  bool Done() const;
  /// The next move. Calling it again before Tell() returns the same request.
  const Request& Ask();
  /// The measurement for the last Ask(). Throws InputError on a non-finite cost or a residual of
  /// the wrong size.
  void Tell(const Evaluation& evaluation);
  const Summary& summary() const;
  const Problem& problem() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

using CostFunction = std::function<double(const Vector&)>;
/// Residual f(Θ) of eq. 2.10; the cost is then ‖f‖² (= 2 F of eq. 2.11).
using ResidualFunction = std::function<Vector(const Vector&)>;

/// How Minimize stands in for the camera: `samples_per_move` evenly spaced points
/// start + k/(N+1) (target − start), k = 1..N, evaluated on moves that want samples (all moves
/// when `sample_every_move`).
struct SegmentSampling {
  int samples_per_move = 0;
  bool sample_every_move = false;
};

/// Runs the ask/tell loop with f as the measurement.
Summary Minimize(const CostFunction& f, const Eigen::Ref<const Vector>& x0, const Options& options,
                 const Problem& problem = {}, const SegmentSampling& sampling = {});
/// Same with a residual (required by kGaussNewton and kHybrid); problem.residual_size is set
/// from the first residual if 0.
Summary MinimizeResidual(const ResidualFunction& r, const Eigen::Ref<const Vector>& x0,
                         const Options& options, Problem problem = {},
                         const SegmentSampling& sampling = {});

}  // namespace graspkit::control::optim
