// Gauss–Newton with an on-line Jacobian estimate (thesis §2.4.2, eq. 2.18) as ask/tell coroutines.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

#include "driver.hpp"

namespace graspkit::control::optim::detail {

Task ProbeJacobian(Driver& d, JacobianEstimate& estimate, const Vector& x, const Vector& rx, double h) {
  // Forward differences in the scaled variables z = x / s: row j of J (n × m, eq. 2.13) is
  // (f(x + h s_j e_j) − f(x)) / h. A probe that would leave the bounds goes the other way.
  const Problem& p = d.problem();
  const int n = d.n();
  Matrix j(n, p.residual_size);
  for (int i = 0; i < n; ++i) {
    Vector v = x;
    const double dx = h * d.scale()[i];
    v[i] = x[i] + dx;
    if (!p.IsFeasible(v)) v[i] = x[i] - dx;
    const auto feasible = d.MakeFeasible(v, x);
    const Vector target = feasible ? *feasible : x;
    const double dz = (target[i] - x[i]) / d.scale()[i];
    const MoveResult m = co_await d.Move(target, MoveKind::kProbe);
    if (dz != 0) {
      j.row(i) = (m.residual - rx).transpose() / dz;
    } else {
      j.row(i) = estimate.jacobian().row(i);  // no room to probe: keep what was estimated
    }
  }
  estimate.Set(j);
}

Vector CalcBoundedGaussNewtonStep(const Problem& p, const Matrix& jacobian, const Vector& x, const Vector& r) {
  const int n = static_cast<int>(x.size());
  auto solve = [&](const std::vector<int>& free) {
    Matrix jf(static_cast<Eigen::Index>(free.size()), jacobian.cols());
    for (std::size_t k = 0; k < free.size(); ++k) jf.row(static_cast<Eigen::Index>(k)) = jacobian.row(free[k]);
    const Vector step = jf.transpose().completeOrthogonalDecomposition().solve(-r);
    Vector dz = Vector::Zero(n);
    for (std::size_t k = 0; k < free.size(); ++k) dz[free[k]] = step[static_cast<Eigen::Index>(k)];
    return dz;
  };
  std::vector<int> free(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) free[static_cast<std::size_t>(j)] = j;
  Vector dz = solve(free);
  if (p.lower.size() == 0 && p.upper.size() == 0) return dz;
  // Active set: a variable on a bound whose step points out of the box is held there and the
  // step is solved again over the others. Clamping the unconstrained step instead would keep the
  // part of it that was computed to compensate the held variable's motion.
  for (int round = 0; round < n; ++round) {
    std::vector<int> still;
    for (int j : free) {
      const bool out = (p.lower.size() && x[j] <= p.lower[j] && dz[j] < 0) ||
                       (p.upper.size() && x[j] >= p.upper[j] && dz[j] > 0);
      if (!out) still.push_back(j);
    }
    if (still.size() == free.size()) break;
    free = std::move(still);
    if (free.empty()) return Vector::Zero(n);
    dz = solve(free);
  }
  return dz;
}

Task GaussNewtonPhase(Driver& d, JacobianEstimate& estimate, Vector& x, double& fx, Vector& rx, bool standalone,
                      double converged_below, GaussNewtonOutcome& outcome, double trial_ratio,
                      double* last_accepted, double first_max_step) {
  const Options& o = d.options();
  const auto& g = o.gauss_newton;
  d.set_phase(Phase::kGaussNewton);
  outcome = GaussNewtonOutcome::kDone;
  bool trial = !standalone && trial_ratio > 0;  // the next step is the hybrid's trial step
  double alpha = g.step;
  // Trust region: the first step stays where the estimate was validated; it may double with
  // every accepted step, up to GaussNewtonOptions::max_step.
  double max_step = first_max_step > 0 ? std::min(first_max_step, g.max_step) : g.max_step;
  int rejections = 0;
  double last_step = 1.0;  // scaled length of the last accepted step
  bool fresh = standalone;  // the estimate comes straight from a probe
  while (true) {
    if (d.Stagnated()) {
      d.Finish(TerminationType::kStagnation, "no decrease of the best cost over the stagnation window");
      co_return;
    }
    // eq. 2.18: Θ_{k+1} = Θ_k − α_k (J J^T)^{-1} J f, in scaled variables, with a step bound.
    Vector dz = CalcBoundedGaussNewtonStep(d.problem(), estimate.jacobian(), x, rx);
    const double nz = dz.norm();
    if (nz > max_step) dz *= max_step / nz;
    const Vector full = x + dz.cwiseProduct(d.scale());
    bool short_step = (d.problem().Project(full) - x).norm() <= o.stopping.x_spread;
    if (short_step && (fresh || (!standalone && fx <= converged_below))) {
      d.Finish(TerminationType::kSimplexSize, "Gauss–Newton step shorter than x_spread");
      co_return;
    }
    const auto target = d.MakeFeasible(x + alpha * dz.cwiseProduct(d.scale()), x);
    bool accepted = false;
    if (!short_step && target && (*target - x).norm() > 0) {
      ++d.summary().iterations;
      // The decrease the linear model (2.19) predicts for this step: ‖r‖² − ‖r + J^T Δ‖².
      const Vector dzs = (*target - x).cwiseQuotient(d.scale());
      const double predicted = fx - (rx + estimate.jacobian().transpose() * dzs).squaredNorm();
      const MoveResult m = co_await d.Move(*target, MoveKind::kProbe);
      if (trial) {
        trial = false;
        if (!(predicted > 0) || fx - m.cost < trial_ratio * predicted) {
          outcome = GaussNewtonOutcome::kTrialFailed;
          co_return;
        }
      }
      if (m.cost < fx) {
        last_step = ((*target - x).cwiseQuotient(d.scale())).norm();
        if (last_accepted) *last_accepted = last_step;
        max_step = std::min(g.max_step, 2.0 * max_step);
        x = *target;
        fx = m.cost;
        rx = m.residual;
        alpha = std::min(g.step, 2.0 * alpha);
        rejections = 0;
        accepted = true;
        fresh = false;
      }
    }
    if (accepted) continue;
    alpha *= 0.5;
    if (!short_step && ++rejections < (standalone ? g.reprobe_after : o.hybrid.fallback_after)) continue;
    if (!standalone) {
      outcome = GaussNewtonOutcome::kFellBack;
      co_return;
    }
    // The estimate is wrong here: re-estimate by probing, with moves as small as the progress.
    if (!d.TakeRestart()) {
      d.Finish(TerminationType::kStagnation, "Gauss–Newton steps kept failing and no re-probe was left");
      co_return;
    }
    d.set_phase(Phase::kJacobianProbe);
    {
      Task probe = ProbeJacobian(d, estimate, x, rx, std::clamp(10.0 * last_step, 1e-4, 1.0));
      co_await probe;
    }
    d.set_phase(Phase::kGaussNewton);
    alpha = g.step;
    rejections = 0;
    fresh = true;
  }
}

Task RunGaussNewton(Driver& d) {
  const Options& o = d.options();
  JacobianEstimate estimate(d.n(), d.problem().residual_size, o.gauss_newton.jacobian);
  d.set_estimator(&estimate);  // on-line update (2.20 / 2.21–2.22) from every move
  const MoveResult m0 = co_await d.Move(d.x0(), MoveKind::kProbe);
  Vector x = d.x0();
  double fx = m0.cost;
  Vector rx = m0.residual;
  d.set_phase(Phase::kJacobianProbe);
  {
    Task probe = ProbeJacobian(d, estimate, x, rx, 1.0);
    co_await probe;
  }
  GaussNewtonOutcome outcome = GaussNewtonOutcome::kDone;
  Task gn = GaussNewtonPhase(d, estimate, x, fx, rx, /*standalone=*/true, 0.0, outcome);
  co_await gn;
  d.set_estimator(nullptr);
}

}  // namespace graspkit::control::optim::detail
