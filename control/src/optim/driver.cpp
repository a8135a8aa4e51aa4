#include "driver.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include "graspkit/models/error.hpp"

namespace graspkit::control::optim::detail {

Vector CalcInitialStep(const Problem& problem, const Vector& x0, const SimplexOptions& options) {
  if (options.initial_step.size() == x0.size()) return options.initial_step;
  Vector s(x0.size());
  for (Eigen::Index j = 0; j < x0.size(); ++j) {
    s[j] = options.initial_step_fraction * std::max(1.0, std::abs(x0[j]));
    const double lo = problem.lower.size() ? problem.lower[j] : -INFINITY;
    const double hi = problem.upper.size() ? problem.upper[j] : INFINITY;
    if (std::isfinite(hi - lo)) s[j] = std::min(s[j], 0.25 * (hi - lo));
  }
  return s;
}

Driver::Driver(Problem problem, const Vector& x0, Options options)
    : problem_(std::move(problem)), options_(std::move(options)), x0_(x0), robot_(x0) {
  scale_ = CalcInitialStep(problem_, x0_, options_.simplex).cwiseAbs();
  summary_.method = options_.method;
  summary_.best_x = x0_;
  switch (options_.method) {
    case Method::kNelderMead:
    case Method::kModifiedSimplex:
    case Method::kHybrid: routine_ = RunSimplexFamily(*this); break;
    case Method::kBoxComplex: routine_ = RunBoxComplex(*this); break;
    case Method::kGaussNewton: routine_ = RunGaussNewton(*this); break;
  }
  resume_point_ = routine_.handle();
}

Driver::~Driver() = default;

const Request& Driver::Ask() {
  assert(!Done());
  if (!started_) {
    started_ = true;
    resume_point_.resume();
    if (routine_.handle().done()) routine_.await_resume();  // rethrows a method's exception
  }
  if (!Done() && !has_request_) {
    Finish(TerminationType::kFailure, "the method ended without a stopping rule (internal error)");
  }
  return request_;
}

MoveAwaiter Driver::Move(const Vector& target, MoveKind kind, bool wants_samples) {
  assert(target.size() == x0_.size());
  request_.index = summary_.robot_moves;
  request_.kind = kind;
  request_.start = robot_;
  request_.target = target;
  request_.wants_samples = wants_samples;
  has_request_ = true;
  return MoveAwaiter{this};
}

void Driver::Finish(TerminationType type, std::string message) {
  if (Done()) return;
  summary_.termination = type;
  summary_.message = std::move(message);
}

bool Driver::FeedEstimator(const Vector& x, const Vector& r, double min_dz) {
  if (!estimator_ || r.size() == 0) return false;
  if (have_last_) {
    const Vector dz = (x - last_x_).cwiseQuotient(scale_);
    // A displacement much shorter than the move would turn measurement noise into a large
    // secant slope (eq. 2.20 divides by ‖ΔΘ‖²): such samples wait for a longer baseline.
    if (dz.norm() == 0 || dz.norm() < min_dz) return false;
    estimator_->Update(dz, r - last_r_);
  }
  last_x_ = x;
  last_r_ = r;
  have_last_ = true;
  return true;
}

void Driver::Tell(const Evaluation& ev) {
  if (Done() || !has_request_) throw InputError("optimizer", "Tell() without a pending request from Ask()");
  const std::string where = "move " + std::to_string(request_.index);
  if (!std::isfinite(ev.cost)) throw InputError("optimizer", 0, "cost", where + ": not finite");
  const int m = problem_.residual_size;
  if (m > 0 && ev.residual.size() != m)
    throw InputError("optimizer", 0, "residual",
                     where + ": has " + std::to_string(ev.residual.size()) + " entries, expected " + std::to_string(m));
  has_request_ = false;

  // Samples in the order the robot passed them (by their position along the segment), so the
  // Jacobian estimate sees consecutive displacements; infeasible ones are ignored.
  const Vector seg = request_.target - request_.start;
  const double seg2 = seg.squaredNorm();
  std::vector<std::pair<double, const Sample*>> ordered;
  for (const auto& s : ev.samples) {
    if (s.x.size() != x0_.size())
      throw InputError("optimizer", 0, "samples.x", where + ": a sample has " + std::to_string(s.x.size()) +
                                                        " entries, expected " + std::to_string(x0_.size()));
    if (!std::isfinite(s.cost)) throw InputError("optimizer", 0, "samples.cost", where + ": not finite");
    if (m > 0 && s.residual.size() != 0 && s.residual.size() != m)
      throw InputError("optimizer", 0, "samples.residual", where + ": wrong size");
    ++summary_.samples;
    ++summary_.evaluations;
    if (!problem_.IsFeasible(s.x)) continue;
    const double t = seg2 > 0 ? (s.x - request_.start).dot(seg) / seg2 : 0.0;
    ordered.emplace_back(t, &s);
  }
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });

  ++summary_.robot_moves;
  ++summary_.evaluations;
  reply_.cost = ev.cost;
  reply_.residual = ev.residual;
  reply_.best_x = request_.target;
  reply_.best_cost = ev.cost;
  reply_.best_residual = ev.residual;
  reply_.seen.clear();
  // §4.4.1 "well estimated": how well the estimate predicted this whole move, start -> target
  // (before it learns from the move). One error per move, so a window of them covers as many
  // directions as moves (the samples of one move all lie along one direction).
  double move_dz = 0;
  if (estimator_ && m > 0 && have_last_) {
    const Vector dz = (request_.target - last_x_).cwiseQuotient(scale_);
    move_dz = dz.norm();
    if (move_dz > 0) {
      const Vector df = ev.residual - last_r_;
      const double e = (df - estimator_->jacobian().transpose() * dz).norm() / std::max(df.norm(), 1e-300);
      prediction_errors_.push_back(e);
      while (prediction_errors_.size() > 256) prediction_errors_.pop_front();
    }
  }
  const double min_dz = problem_.residual_size > 0 ? options_.gauss_newton.jacobian.min_update_fraction * move_dz : 0.0;
  for (const auto& [t, s] : ordered) {
    if (m == 0 || s->residual.size() == m) reply_.seen.push_back(*s);
    FeedEstimator(s->x, s->residual, min_dz);
    if (s->cost < summary_.best_cost) {
      summary_.best_cost = s->cost;
      summary_.best_x = s->x;
    }
    // With residuals, a method may only adopt a point whose residual it knows.
    if (s->cost < reply_.best_cost && (m == 0 || s->residual.size() == m)) {
      reply_.best_cost = s->cost;
      reply_.best_x = s->x;
      reply_.best_residual = s->residual;
    }
  }
  reply_.seen.push_back(Sample{request_.target, ev.cost, ev.residual});
  FeedEstimator(request_.target, ev.residual, 0.0);
  robot_ = request_.target;

  if (reply_.best_cost < summary_.best_cost) {
    summary_.best_cost = reply_.best_cost;
    summary_.best_x = reply_.best_x;
  }
  if (options_.record_trace) {
    TraceEntry t;
    t.move = request_.index;
    t.evaluations = summary_.evaluations;
    t.iteration = summary_.iterations;
    t.restart = summary_.restarts;
    t.kind = request_.kind;
    t.phase = phase_;
    t.x = request_.target;
    t.cost = ev.cost;
    t.best_cost = summary_.best_cost;
    summary_.trace.push_back(std::move(t));
  }
  if (summary_.best_cost <= options_.stopping.target_cost) {
    Finish(TerminationType::kTargetCost, "reached the target cost at " + where);
    return;
  }
  const auto& st = options_.stopping;
  if (summary_.evaluations >= st.max_evaluations) {
    Finish(TerminationType::kEvaluationBudget, "used the budget of " + std::to_string(st.max_evaluations) + " evaluations");
    return;
  }
  if (summary_.robot_moves >= st.max_robot_moves) {
    Finish(TerminationType::kMoveBudget, "used the budget of " + std::to_string(st.max_robot_moves) + " robot moves");
    return;
  }
  resume_point_.resume();
  if (routine_.handle().done()) {
    routine_.await_resume();  // rethrows a method's exception
    if (!Done()) Finish(TerminationType::kFailure, "the method ended without a stopping rule (internal error)");
  }
}

std::optional<Vector> Driver::MakeFeasible(const Vector& x, const Vector& anchor, double eta) const {
  Vector p = problem_.Project(x);
  for (int k = 0; k < 60; ++k) {
    if (problem_.IsFeasible(p)) return p;
    p = problem_.Project(eta * anchor + (1.0 - eta) * p);  // eq. 3.18
  }
  if (problem_.IsFeasible(p)) return p;
  return std::nullopt;
}

bool Driver::Stagnated() {
  const auto& st = options_.stopping;
  const int limit = st.stagnation_iterations > 0 ? st.stagnation_iterations : std::max(50, 20 * n());
  if (summary_.best_cost < stagnation_best_ - st.stagnation_relative * std::abs(stagnation_best_) ||
      !std::isfinite(stagnation_best_)) {
    stagnation_best_ = summary_.best_cost;
    stagnation_count_ = 0;
    return false;
  }
  return ++stagnation_count_ >= limit;
}

// ---- simplex geometry --------------------------------------------------------------------------

double CalcCostSpread(const Simplex& s) {
  const double mean = std::accumulate(s.f.begin(), s.f.end(), 0.0) / s.size();
  double ss = 0;
  for (double f : s.f) ss += (f - mean) * (f - mean);
  return std::sqrt(ss / s.size());
}

double CalcXSpread(const Simplex& s) {
  const Vector c = CalcCentroid(s, -1);
  double ss = 0;
  for (const auto& x : s.x) ss += (x - c).squaredNorm();
  return std::sqrt(ss / s.size());
}

double CalcDegeneracy(const Simplex& s, int best, const Problem& problem) {
  const int n = static_cast<int>(s.x[0].size());
  std::vector<int> free_vars;
  for (int j = 0; j < n; ++j) {
    bool at_lower = problem.lower.size() != 0, at_upper = problem.upper.size() != 0;
    for (const auto& x : s.x) {
      at_lower = at_lower && x[j] == problem.lower[j];
      at_upper = at_upper && x[j] == problem.upper[j];
    }
    if (!at_lower && !at_upper) free_vars.push_back(j);
  }
  const int nf = static_cast<int>(free_vars.size());
  if (nf == 0) return 1.0;
  Matrix e(nf, s.size() - 1);
  int col = 0;
  for (int i = 0; i < s.size(); ++i) {
    if (i == best) continue;
    for (int k = 0; k < nf; ++k) e(k, col) = s.x[i][free_vars[k]] - s.x[best][free_vars[k]];
    const double len = e.col(col).norm();
    if (len == 0) return 0.0;
    e.col(col) /= len;  // normalise first so the determinant does not under/overflow
    ++col;
  }
  const Matrix g = e * e.transpose();
  return std::sqrt(std::max(0.0, g.determinant()));
}

std::vector<int> CalcOrder(const Simplex& s) {
  std::vector<int> idx(s.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return s.f[a] < s.f[b]; });
  return idx;
}

Vector CalcCentroid(const Simplex& s, int skip) {
  Vector c = Vector::Zero(s.x[0].size());
  int count = 0;
  for (int i = 0; i < s.size(); ++i) {
    if (i == skip) continue;
    c += s.x[i];
    ++count;
  }
  return c / count;
}

}  // namespace graspkit::control::optim::detail
