#pragma once
// Internal: the ask/tell machinery shared by every method.
//
// Each method is written as straight-line code (a C++20 coroutine) that `co_await`s a robot move
// and gets the measurement back; the driver suspends it at every move, hands the request to the
// caller through Ask(), and resumes it from Tell(). Sub-steps (building a simplex, a
// Gauss–Newton phase) are nested coroutines (Task) resumed by symmetric transfer. Written by hand
// because no library offers an inverted-control (ask/tell) form of these algorithms.
#include <coroutine>
#include <deque>
#include <exception>
#include <optional>
#include <utility>

#include "graspkit/control/optim/jacobian_estimator.hpp"
#include "graspkit/control/optim/optimizer.hpp"

namespace graspkit::control::optim::detail {

/// A nested, lazily started coroutine returning nothing. Awaiting it runs it until it finishes;
/// when it finishes it transfers control back to the awaiting coroutine.
class Task {
 public:
  struct promise_type {
    std::coroutine_handle<> continuation = std::noop_coroutine();
    std::exception_ptr error;

    Task get_return_object() { return Task(std::coroutine_handle<promise_type>::from_promise(*this)); }
    std::suspend_always initial_suspend() noexcept { return {}; }
    struct FinalAwaiter {
      bool await_ready() const noexcept { return false; }
      std::coroutine_handle<> await_suspend(std::coroutine_handle<promise_type> h) noexcept {
        return h.promise().continuation;
      }
      void await_resume() const noexcept {}
    };
    FinalAwaiter final_suspend() noexcept { return {}; }
    void return_void() {}
    void unhandled_exception() { error = std::current_exception(); }
  };

  Task() = default;
  explicit Task(std::coroutine_handle<promise_type> h) : h_(h) {}
  Task(Task&& other) noexcept : h_(std::exchange(other.h_, {})) {}
  Task& operator=(Task&& other) noexcept {
    if (this != &other) {
      if (h_) h_.destroy();
      h_ = std::exchange(other.h_, {});
    }
    return *this;
  }
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;
  ~Task() {
    if (h_) h_.destroy();
  }

  // Awaiting a Task (from another coroutine) starts it and resumes the awaiter when it is done.
  bool await_ready() const noexcept { return false; }
  std::coroutine_handle<> await_suspend(std::coroutine_handle<> awaiting) noexcept {
    h_.promise().continuation = awaiting;
    return h_;
  }
  void await_resume() {
    if (h_.promise().error) std::rethrow_exception(h_.promise().error);
  }

  std::coroutine_handle<promise_type> handle() const { return h_; }

 private:
  std::coroutine_handle<promise_type> h_;
};

/// What a method gets back from one move.
struct MoveResult {
  double cost = 0;        ///< at the target
  Vector residual;        ///< at the target (empty without residuals)
  Vector best_x;          ///< best of target and feasible samples
  double best_cost = 0;
  Vector best_residual;
  /// Every feasible point measured on this move (samples in travel order, then the target).
  std::vector<Sample> seen;
};

struct Simplex {
  std::vector<Vector> x;
  std::vector<double> f;
  std::vector<Vector> r;  ///< residuals (empty vectors when the problem has none)
  int size() const { return static_cast<int>(x.size()); }
};

class Driver;

struct MoveAwaiter {
  Driver* driver;
  bool await_ready() const noexcept { return false; }
  void await_suspend(std::coroutine_handle<> h) noexcept;
  MoveResult await_resume();
};

/// The state of one run: problem, options, counters, the pending request, the robot's position
/// and (optionally) a Jacobian estimate fed with every pair of consecutively visited points.
class Driver {
 public:
  Driver(Problem problem, const Vector& x0, Options options);
  ~Driver();

  bool Done() const { return summary_.termination != TerminationType::kRunning; }
  const Request& Ask();
  void Tell(const Evaluation& evaluation);

  // ---- used by the methods -------------------------------------------------------------
  /// Suspends the method until the caller has measured `target` (already projected/feasible).
  MoveAwaiter Move(const Vector& target, MoveKind kind, bool wants_samples = false);
  /// Ends the run with a reason (the method then co_returns).
  void Finish(TerminationType type, std::string message);

  const Problem& problem() const { return problem_; }
  const Options& options() const { return options_; }
  int n() const { return static_cast<int>(x0_.size()); }
  const Vector& x0() const { return x0_; }
  const Vector& robot() const { return robot_; }
  /// Per-variable scale s_j: the initial step (used for scaling Jacobians and steps).
  const Vector& scale() const { return scale_; }
  Summary& summary() { return summary_; }
  const Summary& summary() const { return summary_; }
  void set_phase(Phase phase) { phase_ = phase; }

  /// Clamps onto the bounds, then, while a general constraint is violated, moves the point
  /// toward `anchor` (a feasible point): x <- η anchor + (1 − η) x (eq. 3.18). Returns nullopt
  /// if still infeasible after 60 retreats.
  std::optional<Vector> MakeFeasible(const Vector& x, const Vector& anchor, double eta = 0.5) const;

  /// Feeds the estimator with each consecutive pair of visited points (null = off).
  void set_estimator(JacobianEstimate* estimator) { estimator_ = estimator; }
  /// Relative errors with which the estimate predicted the residual change of each of the most
  /// recent moves, start -> target, before learning from it (newest last).
  const std::deque<double>& prediction_errors() const { return prediction_errors_; }
  void ClearPredictionErrors() { prediction_errors_.clear(); }

  /// Stagnation bookkeeping: call once per iteration; true when no progress for too long.
  bool Stagnated();
  /// A restart is a new search: the stagnation window starts again.
  void ResetStagnation() {
    stagnation_best_ = std::numeric_limits<double>::infinity();
    stagnation_count_ = 0;
  }
  /// Counts a restart against RestartOptions::max_restarts (hybrid fallbacks have their own
  /// limit and are only counted in Summary::restarts). False when none is left.
  bool TakeRestart() {
    if (restarts_used_ >= options_.restart.max_restarts) return false;
    ++restarts_used_;
    ++summary_.restarts;
    ResetStagnation();
    return true;
  }
  bool RestartLeft() const { return restarts_used_ < options_.restart.max_restarts; }

 private:
  friend struct MoveAwaiter;
  /// Updates the estimate with the displacement from the last fed point (skipped, and the point
  /// not taken as the new base, when shorter than min_dz in scaled units). True if fed.
  bool FeedEstimator(const Vector& x, const Vector& r, double min_dz);

  Problem problem_;
  Options options_;
  Vector x0_;
  Vector scale_;
  Vector robot_;
  Summary summary_;
  Phase phase_ = Phase::kSimplex;

  Task routine_;
  std::coroutine_handle<> resume_point_;
  bool started_ = false;
  bool has_request_ = false;
  Request request_;
  MoveResult reply_;

  JacobianEstimate* estimator_ = nullptr;
  bool have_last_ = false;
  Vector last_x_, last_r_;
  std::deque<double> prediction_errors_;

  double stagnation_best_ = std::numeric_limits<double>::infinity();
  int stagnation_count_ = 0;
  int restarts_used_ = 0;
};

inline void MoveAwaiter::await_suspend(std::coroutine_handle<> h) noexcept { driver->resume_point_ = h; }
inline MoveResult MoveAwaiter::await_resume() { return driver->reply_; }

// ---- methods (each is the whole run: measures x0 first) ------------------------------------
Task RunSimplexFamily(Driver& d);  ///< kNelderMead, kModifiedSimplex, kHybrid
Task RunBoxComplex(Driver& d);
Task RunGaussNewton(Driver& d);

// ---- helpers shared by the methods ------------------------------------------------------------
/// Initial step s_j of SimplexOptions (explicit or the documented default).
Vector CalcInitialStep(const Problem& problem, const Vector& x0, const SimplexOptions& options);
/// eq. 3.10: standard deviation of the vertex costs.
double CalcCostSpread(const Simplex& s);
/// eq. 3.11: RMS distance of the vertices from their centroid.
double CalcXSpread(const Simplex& s);
/// sqrt(det(E E^T)) of the unit-normalised edges X_i − X_l, restricted to the variables not
/// held at one bound by every vertex (StoppingOptions::collapse).
double CalcDegeneracy(const Simplex& s, int best, const Problem& problem);
/// Indices sorted by cost (ties by index: deterministic).
std::vector<int> CalcOrder(const Simplex& s);
/// Centroid of all vertices except `skip` (eq. 3.3); skip = -1 for all.
Vector CalcCentroid(const Simplex& s, int skip);
enum class GaussNewtonOutcome {
  kDone,         ///< the run ended (Driver::Done)
  kFellBack,     ///< hybrid: steps kept failing after progress; x, fx, rx = the best point
  kTrialFailed,  ///< hybrid: the very first step missed its predicted decrease (one move spent)
};
/// Gauss–Newton steps (eq. 2.18) from x. standalone: re-probe on failure; else (hybrid) return
/// kFellBack after HybridOptions::fallback_after rejections, or kTrialFailed when the first
/// step achieved less than trial_ratio of the decrease ‖r‖² − ‖r + J^T Δ‖² its model predicted
/// (trial_ratio <= 0: no trial test). A short step ends the run as converged when
/// fx <= converged_below (hybrid) or right after a probe.
/// `last_accepted` (if given) receives the scaled length of each accepted step.
Task GaussNewtonPhase(Driver& d, JacobianEstimate& estimate, Vector& x, double& fx, Vector& rx,
                      bool standalone, double converged_below, GaussNewtonOutcome& outcome,
                      double trial_ratio = 0.0, double* last_accepted = nullptr, double first_max_step = 0.0);
/// Direction of eq. 2.18 in scaled variables (J as JacobianEstimate::jacobian()), with the
/// variables that sit on a bound and would step out of the box held fixed (active set).
Vector CalcBoundedGaussNewtonStep(const Problem& p, const Matrix& jacobian, const Vector& x, const Vector& r);
/// Forward-difference Jacobian in scaled variables from n probing moves of step h_j·s_j.
Task ProbeJacobian(Driver& d, JacobianEstimate& estimate, const Vector& x, const Vector& rx, double h);

}  // namespace graspkit::control::optim::detail
