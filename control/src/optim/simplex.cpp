// The simplex family (thesis §3.2.1, §3.2.2, §3.3.1, §4.4.1, §4.4.3) as ask/tell coroutines.
#include <algorithm>
#include <cmath>
#include <memory>
#include <limits>
#include <numeric>
#include <random>

#include "driver.hpp"

namespace graspkit::control::optim::detail {

namespace {

double Mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

double Lower(const Problem& p, int j) { return p.lower.size() ? p.lower[j] : -INFINITY; }
double Upper(const Problem& p, int j) { return p.upper.size() ? p.upper[j] : INFINITY; }

/// Largest extent of the simplex from its best vertex, in units of `step` (∞-norm of the scaled
/// edges): the size a restart simplex gets after a collapse or a Gauss–Newton fallback.
double CalcScaledExtent(const Simplex& s, int best, const Vector& step) {
  double e = 0;
  for (const auto& x : s.x) e = std::max(e, (x - s.x[best]).cwiseQuotient(step).cwiseAbs().maxCoeff());
  return e;
}

/// Variables at which every vertex sits on the same bound (the simplex lies in that face).
std::vector<int> CalcFaceVariables(const Simplex& s, const Problem& p) {
  std::vector<int> face;
  for (int j = 0; j < static_cast<int>(s.x[0].size()); ++j) {
    bool lo = p.lower.size() != 0, hi = p.upper.size() != 0;
    for (const auto& x : s.x) {
      lo = lo && x[j] == p.lower[j];
      hi = hi && x[j] == p.upper[j];
    }
    if (lo || hi) face.push_back(j);
  }
  return face;
}

void Replace(Simplex& s, int i, const Vector& x, double f, const Vector& r) {
  s.x[i] = x;
  s.f[i] = f;
  s.r[i] = r;
}

/// Initial simplex around `base` (whose cost is known): X_{j+1} = base + step_j e_j. A vertex
/// that leaves the bounds is pinned to the bound, or taken on the other side when the bound is
/// closer than a tenth of the step (so no edge degenerates); one that violates g(x) <= 0 is
/// moved toward the centroid of the accepted vertices (eq. 3.18).
Task BuildSimplex(Driver& d, const Vector& base, double f_base, const Vector& r_base, const Vector& step,
                  Simplex& s) {
  const Problem& p = d.problem();
  s.x = {base};
  s.f = {f_base};
  s.r = {r_base};
  int best = 0;
  for (int j = 0; j < d.n(); ++j) {
    const Vector& from = d.options().simplex.greedy_initial_simplex ? s.x[best] : base;
    Vector v = from;
    const double a = std::abs(step[j]);
    const double lo = Lower(p, j), hi = Upper(p, j);
    double t = from[j] + step[j];
    if (t > hi) t = (hi - from[j] > 0.1 * a) ? hi : from[j] - a;
    if (t < lo) {
      t = (from[j] - lo > 0.1 * a) ? lo : from[j] + a;
      if (t > hi) t = 0.5 * (from[j] + ((hi - from[j] > from[j] - lo) ? hi : lo));
    }
    v[j] = t;
    const auto feasible = d.MakeFeasible(v, CalcCentroid(s, -1), d.options().complex.retreat);
    if (!feasible) {
      d.Finish(TerminationType::kFailure, "could not place initial vertex " + std::to_string(j + 1) +
                                              " inside the constraints (eq. 3.18)");
      co_return;
    }
    const MoveResult m = co_await d.Move(*feasible, MoveKind::kProbe);
    s.x.push_back(*feasible);
    s.f.push_back(m.cost);
    s.r.push_back(m.residual);
    if (m.cost <= s.f[best]) best = s.size() - 1;  // ties move on, as NLopt's "<=" does
  }
}

/// One Nelder–Mead iteration (§3.2.1; acceptance rules of Lagarias et al. 1998: outside
/// contraction when f_s <= f_r < f_h, inside when f_r >= f_h, shrink toward X_l on failure).
Task NelderMeadIteration(Driver& d, Simplex& s, const SimplexCoefficients& co, const std::vector<int>& order) {
  const int l = order.front(), h = order.back(), sec = order[order.size() - 2];
  const Vector c = CalcCentroid(s, h);  // X_os, eq. 3.3
  const Vector xh = s.x[h];
  const double fh = s.f[h];
  auto feasible = [&](const Vector& v, const Vector& anchor) {
    auto f = d.MakeFeasible(v, anchor);
    return f ? *f : anchor;  // the anchor is feasible (a vertex or the centroid of vertices)
  };
  const Vector xr_raw = c + co.reflection * (c - xh);  // eq. 3.2
  const Vector xr = feasible(xr_raw, c);
  const MoveResult mr = co_await d.Move(xr, MoveKind::kProbe);
  if (mr.cost < s.f[l]) {
    const Vector xe = feasible(c + co.expansion * (xr_raw - c), c);  // eq. 3.5
    const MoveResult me = co_await d.Move(xe, MoveKind::kProbe);
    if (me.cost < mr.cost)
      Replace(s, h, xe, me.cost, me.residual);
    else
      Replace(s, h, xr, mr.cost, mr.residual);
    co_return;
  }
  if (mr.cost < s.f[sec]) {
    Replace(s, h, xr, mr.cost, mr.residual);
    co_return;
  }
  // eq. 3.7 (outside, toward X_r) or its mirror inside the simplex (toward X_h).
  const Vector xc_raw = mr.cost < fh ? Vector(c + co.contraction * (xr_raw - c)) : Vector(c + co.contraction * (xh - c));
  const Vector xc = feasible(xc_raw, c);
  const MoveResult mc = co_await d.Move(xc, MoveKind::kProbe);
  if (mc.cost < std::min(mr.cost, fh)) {
    Replace(s, h, xc, mc.cost, mc.residual);
    co_return;
  }
  // Shrink every vertex toward the best one (the thesis's reduction 3.9 moves X_h only, which is
  // an inside contraction; the standard shrink is used here).
  const Vector xl = s.x[l];
  for (int i = 0; i < s.size(); ++i) {
    if (i == l) continue;
    const Vector xi = feasible(xl + co.shrink * (s.x[i] - xl), xl);
    const MoveResult mi = co_await d.Move(xi, MoveKind::kProbe);
    Replace(s, i, xi, mi.cost, mi.residual);
  }
}

/// Best measured point of `m` better than `f_limit` and at least `min_dist` from `c`, or null.
const Sample* BestOnSegment(const MoveResult& m, const Vector& c, double min_dist, double f_limit,
                            const Sample* best) {
  for (const auto& p : m.seen) {
    if ((p.x - c).norm() < min_dist) continue;
    if (p.cost < f_limit && (!best || p.cost < best->cost)) best = &p;
  }
  return best;
}

/// Reduction 3.19 around vertex `keep`: every other vertex moves halfway toward it, one move each.
Task Reduce(Driver& d, Simplex& s, int keep, const Vector& center) {
  for (int i = 0; i < s.size(); ++i) {  // eq. 3.19
    if (i == keep) continue;
    auto xi = d.MakeFeasible(0.5 * (s.x[i] + center), center);
    const Vector v = xi ? *xi : center;
    const MoveResult mi = co_await d.Move(v, MoveKind::kProbe);
    Replace(s, i, v, mi.cost, mi.residual);
  }
}

/// One iteration of the modified simplex (§3.3.1): the best point X_m seen along the reflection
/// segment (samples included) replaces X_h; if X_h itself is the best of the segment, reduction
/// 3.19 halves every vertex toward X_l. No contraction step (the scan covers it). See
/// ModifiedSimplexOptions for the two traversal orders.
Task ModifiedSimplexIteration(Driver& d, Simplex& s, const SimplexCoefficients& co,
                              const ModifiedSimplexOptions& mo, const std::vector<int>& order) {
  const int l = order.front(), h = order.back(), sec = order[order.size() - 2];
  const Vector c = CalcCentroid(s, h);
  const Vector xh = s.x[h];
  const double fh = s.f[h];
  const double min_dist = mo.centroid_exclusion * (xh - c).norm();
  const Sample* best = nullptr;
  MoveResult first, second;
  Sample at_r;
  if (mo.scan_from_reflection) {
    const auto r = d.MakeFeasible(c + co.reflection * (c - xh), c);
    const Vector xr = r ? *r : c;
    first = co_await d.Move(xr, MoveKind::kProbe);
    at_r = Sample{xr, first.cost, first.residual};
    if (first.cost < s.f[l]) {
      // Going well: scan on to the expansion point; keep the best of X_r and the scan.
      const auto e = d.MakeFeasible(c + co.expansion * co.reflection * (c - xh), c);
      second = co_await d.Move(e ? *e : xr, MoveKind::kScan, /*wants_samples=*/true);
      best = BestOnSegment(second, c, min_dist, first.cost, &at_r);
    } else if (first.cost < s.f[sec]) {
      best = &at_r;
    } else {
      second = co_await d.Move(xh, MoveKind::kScan, /*wants_samples=*/true);  // back along the segment
      best = BestOnSegment(second, c, min_dist, fh, first.cost < fh ? &at_r : nullptr);
    }
  } else {
    const auto end = d.MakeFeasible(c + mo.scan_extent * (c - xh), c);
    const Vector xend = end ? *end : c;
    // The scan must start at X_h: if the robot is elsewhere, a transfer move brings it there.
    if ((d.robot() - xh).norm() > 1e-12 * (1.0 + xh.norm())) {
      co_await d.Move(xh, MoveKind::kTransfer);
    }
    first = co_await d.Move(xend, MoveKind::kScan, /*wants_samples=*/true);
    best = BestOnSegment(first, c, min_dist, fh, nullptr);
  }
  if (best) {
    Replace(s, h, best->x, best->cost, best->residual);
    co_return;
  }
  const Vector xl = s.x[l];
  Task reduce = Reduce(d, s, l, xl);
  co_await reduce;
}

/// Stopping rules 3.10 / 3.11 and the §4.4.3 restart decision shared by the simplex and the
/// complex. Returns true when the run must stop (Finish already called) and sets `restart`
/// when a new simplex/complex must be built from the best vertex.
bool CheckConvergence(Driver& d, const Simplex& s, int best, double restart_threshold, bool check_collapse,
                      bool& restart, bool& collapsed) {
  const auto& o = d.options();
  restart = false;
  const double cs = CalcCostSpread(s);
  const double xs = CalcXSpread(s);
  const bool c1 = cs <= o.stopping.cost_spread;
  const bool c2 = xs <= o.stopping.x_spread;
  collapsed = check_collapse && !c1 && !c2 && CalcDegeneracy(s, best, d.problem()) < o.stopping.collapse;
  if (!c1 && !c2 && !collapsed) return false;
  const bool high = s.f[best] > restart_threshold;
  if ((collapsed || high) && d.RestartLeft()) {
    restart = true;
    return false;
  }
  if (collapsed) {
    d.Finish(TerminationType::kSimplexCollapse, "the simplex became degenerate and no restart was left");
  } else if (c1) {
    d.Finish(TerminationType::kCostSpread, "eq. 3.10: cost spread " + std::to_string(cs) + " <= " +
                                               std::to_string(o.stopping.cost_spread) +
                                               (high ? " (at a high cost; no restart left)" : ""));
  } else {
    d.Finish(TerminationType::kSimplexSize, "eq. 3.11: vertex spread " + std::to_string(xs) + " <= " +
                                                std::to_string(o.stopping.x_spread) +
                                                (high ? " (at a high cost; no restart left)" : ""));
  }
  return true;
}

double RestartThreshold(const Options& o, const Simplex& first) {
  return std::isnan(o.restart.cost_threshold) ? o.restart.cost_fraction * Mean(first.f) : o.restart.cost_threshold;
}

bool ReadyToSwitch(const Driver& d, const JacobianEstimate& est, int window, double tolerance) {
  const auto& e = d.prediction_errors();
  if (est.updates() < window || static_cast<int>(e.size()) < window) return false;
  return std::all_of(e.end() - window, e.end(), [&](double v) { return v <= tolerance; });
}

/// HybridOptions::switch_step_ratio: the Gauss–Newton step from X_l (projected onto the bounds)
/// stays within ratio × the simplex's extent, i.e. the model's minimum lies near the simplex.
/// Does not assume the optimal cost is 0 (the cost rule does).
bool StepIsLocal(const Driver& d, const JacobianEstimate& est, const Simplex& s, int l, const Vector& step0,
                 double ratio) {
  if (std::isinf(ratio)) return true;
  if (!(ratio > 0) || s.r[l].size() == 0) return false;
  const Vector dz = CalcBoundedGaussNewtonStep(d.problem(), est.jacobian(), s.x[l], s.r[l]);
  if (!dz.allFinite()) return false;
  const Vector target = d.problem().Project(s.x[l] + dz.cwiseProduct(d.scale()));
  const double step = (target - s.x[l]).cwiseQuotient(step0).cwiseAbs().maxCoeff();
  return step <= ratio * CalcScaledExtent(s, l, step0);
}

}  // namespace

Task RunSimplexFamily(Driver& d) {
  const Options& o = d.options();
  const int n = d.n();
  const bool hybrid = o.method == Method::kHybrid;
  const Method variant = hybrid ? o.hybrid.simplex : o.method;
  const SimplexCoefficients co = o.simplex.adaptive ? GaoHanCoefficients(n) : o.simplex.coefficients;
  const Vector step0 = CalcInitialStep(d.problem(), d.x0(), o.simplex);
  std::unique_ptr<JacobianEstimate> est;
  if (hybrid) {
    // §4.4.1: the Jacobian is estimated from every move the simplex makes.
    est = std::make_unique<JacobianEstimate>(n, d.problem().residual_size, o.gauss_newton.jacobian);
    d.set_estimator(est.get());
  }
  const int window = o.hybrid.window > 0 ? o.hybrid.window : n + 1;
  int fallbacks = 0;  // after max_restarts of them the hybrid goes on as a plain simplex
  int failed_trials = 0;  // Gauss–Newton trials in a row that failed (HybridOptions::trial_ratio)

  const MoveResult m0 = co_await d.Move(d.x0(), MoveKind::kProbe);
  Simplex s;
  {
    Task build = BuildSimplex(d, d.x0(), m0.cost, m0.residual, step0, s);
    co_await build;
  }
  if (d.Done()) co_return;
  const double restart_threshold = RestartThreshold(o, s);
  const double switch_below = o.hybrid.switch_cost_fraction * Mean(s.f);
  const double switch_size = o.hybrid.switch_size_fraction * CalcXSpread(s);

  // A degenerate simplex that still improves is left alone (e.g. one flattened onto the bound
  // face that holds the optimum); one that has not improved its best vertex for n + 1
  // iterations is rebuilt.
  double simplex_best = std::numeric_limits<double>::infinity();
  int since_improvement = 0;
  // ModifiedSimplexOptions::bound_faces: the simplex works inside an active bound face with one
  // vertex per face dimension + 1.
  const bool faces = variant == Method::kModifiedSimplex && o.modified.bound_faces;
  while (true) {
    if (faces && s.size() > 2) {
      const int free_dims = n - static_cast<int>(CalcFaceVariables(s, d.problem()).size());
      if (s.size() > free_dims + 1) {
        // Every vertex sits on the same bound(s): n + 1 points in a lower-dimensional face are a
        // flat simplex whose extra vertices only slow the reflections down. Keep the best
        // free_dims + 1 (the worst ones go; no move).
        const std::vector<int> by_cost = CalcOrder(s);
        Simplex kept;
        for (int k = 0; k < std::max(free_dims + 1, 2); ++k) {
          kept.x.push_back(s.x[by_cost[k]]);
          kept.f.push_back(s.f[by_cost[k]]);
          kept.r.push_back(s.r[by_cost[k]]);
        }
        s = std::move(kept);
      }
    }
    const std::vector<int> order = CalcOrder(s);
    const int l = order.front();
    if (faces && s.size() < n + 1 &&
        (CalcCostSpread(s) <= o.stopping.cost_spread || CalcXSpread(s) <= o.stopping.x_spread)) {
      // Converged inside a bound face. Before stopping, check that the optimum really is on the
      // bound (the sign of the derivative across it): one probe per face variable, moved off the
      // bound into the box. A better probe rejoins the simplex (full dimension again), else the
      // run has converged.
      const std::vector<int> face = CalcFaceVariables(s, d.problem());
      // Ten times the converged simplex's extent: small enough that the first-order term
      // decides (an optimum just inside the bound is not stepped over), large enough to be
      // measurable.
      const double probe = std::max(10.0 * CalcScaledExtent(s, l, step0), 1e-9);
      bool improved = false;
      for (int j : face) {
        if (static_cast<int>(s.size()) >= n + 1) break;
        Vector v = s.x[l];
        const double inward = (v[j] == Upper(d.problem(), j) ? -1.0 : 1.0) * step0[j] * probe;
        v[j] += inward;
        const auto feasible = d.MakeFeasible(v, s.x[l]);
        if (!feasible || (*feasible - s.x[l]).norm() == 0) continue;
        const MoveResult m = co_await d.Move(*feasible, MoveKind::kProbe);
        s.x.push_back(*feasible);
        s.f.push_back(m.cost);
        s.r.push_back(m.residual);
        improved = improved || m.cost < s.f[l];
      }
      if (!improved) {
        d.Finish(CalcCostSpread(s) <= o.stopping.cost_spread ? TerminationType::kCostSpread : TerminationType::kSimplexSize,
                 "converged in a bound face (eqs. 3.10/3.11); probes off the bound did not improve");
        co_return;
      }
      continue;
    }
    if (s.f[l] < simplex_best) {
      simplex_best = s.f[l];
      since_improvement = 0;
    } else {
      ++since_improvement;
    }
    bool restart = false, collapsed = false;
    if (CheckConvergence(d, s, l, restart_threshold, /*check_collapse=*/since_improvement > n, restart, collapsed))
      co_return;
    if (restart) {
      // §4.4.3: new simplex with base point X_1 = X_l; of the initial size after convergence at a
      // high cost (to leave the local minimum), of the current extent after a collapse.
      d.TakeRestart();
      const double extent = CalcScaledExtent(s, l, step0);
      const Vector step = collapsed ? Vector(step0 * std::max(extent, 1e-6)) : step0;
      Simplex fresh;
      Task build = BuildSimplex(d, s.x[l], s.f[l], s.r[l], step, fresh);
      co_await build;
      if (d.Done()) co_return;
      s = std::move(fresh);
      simplex_best = std::numeric_limits<double>::infinity();
      continue;
    }
    if (d.Stagnated()) {
      d.Finish(TerminationType::kStagnation, "no decrease of the best cost over the stagnation window");
      co_return;
    }
    // §4.4.1: switch once the estimate predicted each of the last `need` moves well and the
    // simplex is near an optimum. `need` doubles with every Gauss–Newton trial that failed, so
    // on a cost Gauss–Newton cannot model (non-differentiable, noisy) trials become rare.
    const int need = window << std::min(failed_trials, 8);
    if (hybrid && fallbacks < o.restart.max_restarts && ReadyToSwitch(d, *est, need, o.hybrid.switch_prediction_error) &&
        (s.f[l] <= switch_below || CalcXSpread(s) <= switch_size ||
         StepIsLocal(d, *est, s, l, step0, o.hybrid.switch_step_ratio))) {
      if (d.summary().switch_move < 0) d.summary().switch_move = d.summary().robot_moves;
      Vector x = s.x[l];
      double fx = s.f[l];
      Vector rx = s.r[l];
      GaussNewtonOutcome outcome = GaussNewtonOutcome::kDone;
      double gn_step = INFINITY;  // scaled length of the last accepted Gauss–Newton step
      {
        Task gn = GaussNewtonPhase(d, *est, x, fx, rx, /*standalone=*/false, restart_threshold, outcome,
                                   o.hybrid.trial_ratio, &gn_step,
                                   o.hybrid.trust_ratio * CalcScaledExtent(s, l, step0));
        co_await gn;
      }
      if (d.Done()) co_return;
      d.set_phase(Phase::kSimplex);
      d.ClearPredictionErrors();
      if (outcome == GaussNewtonOutcome::kTrialFailed) {
        // The first step did not deliver the decrease its model predicted: hand back to the
        // simplex as it was (it is still valid; the trial cost one move).
        ++failed_trials;
        ++d.summary().handbacks;
        continue;
      }
      failed_trials = 0;
      ++d.summary().restarts;
      ++fallbacks;
      d.ResetStagnation();
      // Back to the simplex around the best point, as large as the simplex was when it switched
      // or, if smaller, as ten times the last accepted Gauss–Newton step (the scale at which
      // the progress stopped: a simplex of the old size would start the convergence again).
      const double size = std::min(CalcScaledExtent(s, l, step0), 10.0 * gn_step);
      const Vector step = step0 * std::max(size, 1e-6);
      Simplex fresh;
      Task build = BuildSimplex(d, x, fx, rx, step, fresh);
      co_await build;
      if (d.Done()) co_return;
      s = std::move(fresh);
      continue;
    }
    ++d.summary().iterations;
    if (variant == Method::kModifiedSimplex) {
      Task it = ModifiedSimplexIteration(d, s, co, o.modified, order);
      co_await it;
    } else {
      Task it = NelderMeadIteration(d, s, co, order);
      co_await it;
    }
    if (d.Done()) co_return;
  }
}

namespace {

/// Uniform in (0, 1) from 53 random bits: the same numbers on every platform (the standard
/// distributions are not specified bit-exactly).
double Uniform01(std::mt19937_64& rng) { return ((rng() >> 11) + 0.5) * 0x1.0p-53; }

/// Box's complex around `base` (known cost): the other k − 1 vertices are random in the box
/// (eq. 3.17) and pulled toward the centroid of the accepted ones until feasible (eq. 3.18).
/// An infinite side is replaced by x0 ± 10 initial steps for the sampling only.
Task BuildComplex(Driver& d, std::mt19937_64& rng, int k, const Vector& base, double f_base, const Vector& r_base,
                  Simplex& s) {
  const Problem& p = d.problem();
  const auto& co = d.options().complex;
  s.x = {base};
  s.f = {f_base};
  s.r = {r_base};
  for (int i = 1; i < k; ++i) {
    Vector v(d.n());
    for (int j = 0; j < d.n(); ++j) {
      const double lo = std::isfinite(Lower(p, j)) ? Lower(p, j) : d.x0()[j] - 10.0 * d.scale()[j];
      const double hi = std::isfinite(Upper(p, j)) ? Upper(p, j) : d.x0()[j] + 10.0 * d.scale()[j];
      v[j] = lo + Uniform01(rng) * (hi - lo);  // eq. 3.17
    }
    const auto feasible = d.MakeFeasible(v, CalcCentroid(s, -1), co.retreat);
    if (!feasible) {
      d.Finish(TerminationType::kFailure,
               "could not make complex vertex " + std::to_string(i + 1) + " feasible (eq. 3.18)");
      co_return;
    }
    const MoveResult m = co_await d.Move(*feasible, MoveKind::kProbe);
    s.x.push_back(*feasible);
    s.f.push_back(m.cost);
    s.r.push_back(m.residual);
  }
}

}  // namespace

Task RunBoxComplex(Driver& d) {
  const Options& o = d.options();
  const auto& co = o.complex;
  const int k = co.size > 0 ? co.size : 2 * d.n();
  std::mt19937_64 rng(co.seed);

  const MoveResult m0 = co_await d.Move(d.x0(), MoveKind::kProbe);
  Simplex s;
  {
    Task build = BuildComplex(d, rng, k, d.x0(), m0.cost, m0.residual, s);
    co_await build;
  }
  if (d.Done()) co_return;
  const double restart_threshold = RestartThreshold(o, s);

  while (true) {
    const std::vector<int> order = CalcOrder(s);
    const int l = order.front(), h = order.back(), sec = order[order.size() - 2];
    bool restart = false, collapsed = false;
    if (CheckConvergence(d, s, l, restart_threshold, /*check_collapse=*/false, restart, collapsed)) co_return;
    if (restart) {  // §4.4.3 with a new random complex around X_l
      d.TakeRestart();
      Simplex fresh;
      Task build = BuildComplex(d, rng, k, s.x[l], s.f[l], s.r[l], fresh);
      co_await build;
      if (d.Done()) co_return;
      s = std::move(fresh);
      continue;
    }
    if (d.Stagnated()) {
      d.Finish(TerminationType::kStagnation, "no decrease of the best cost over the stagnation window");
      co_return;
    }
    ++d.summary().iterations;
    const Vector c = CalcCentroid(s, h);
    const double f_others_max = s.f[sec];
    const auto first = d.MakeFeasible(c + co.reflection * (c - s.x[h]), c, co.retreat);
    Vector xr = first ? *first : c;
    MoveResult mr = co_await d.Move(xr, MoveKind::kProbe);
    // Box 1965: a trial point that would again be the worst is moved halfway toward the
    // centroid (eq. 3.18 with η); after max_retreats it is pulled toward the best vertex instead
    // (Guin 1968), which keeps the complex from stalling on a centroid that is itself bad.
    int retreats = 0;
    while (mr.cost >= f_others_max && retreats < co.max_retreats + 20) {
      const Vector target = retreats < co.max_retreats ? c : s.x[l];
      const double eta = retreats < co.max_retreats ? co.retreat : 0.5;
      const auto next = d.MakeFeasible(eta * target + (1.0 - eta) * xr, target, co.retreat);
      if (!next || (*next - xr).norm() <= 1e-15 * (1.0 + xr.norm())) break;
      xr = *next;
      mr = co_await d.Move(xr, MoveKind::kProbe);
      ++retreats;
    }
    Replace(s, h, xr, mr.cost, mr.residual);
  }
}

}  // namespace graspkit::control::optim::detail
