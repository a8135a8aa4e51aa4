#include "graspkit/control/optim/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "driver.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit::control::optim {

namespace {

[[noreturn]] void Bad(const std::string& field, const std::string& what) {
  throw InputError("options", 0, field, what);
}

std::string Str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::string_view MethodName(Method method) {
  switch (method) {
    case Method::kNelderMead: return "nelder-mead";
    case Method::kBoxComplex: return "box-complex";
    case Method::kModifiedSimplex: return "modified-simplex";
    case Method::kGaussNewton: return "gauss-newton";
    case Method::kHybrid: return "hybrid";
  }
  return "?";
}

Method ParseMethod(std::string_view name) {
  for (Method m : {Method::kNelderMead, Method::kBoxComplex, Method::kModifiedSimplex,
                   Method::kGaussNewton, Method::kHybrid}) {
    if (MethodName(m) == name) return m;
  }
  Bad("method", "unknown method '" + std::string(name) +
                    "' (expected nelder-mead, box-complex, modified-simplex, gauss-newton or hybrid)");
}

std::string_view MoveKindName(MoveKind kind) {
  switch (kind) {
    case MoveKind::kProbe: return "probe";
    case MoveKind::kScan: return "scan";
    case MoveKind::kTransfer: return "transfer";
  }
  return "?";
}

std::string_view TerminationName(TerminationType type) {
  switch (type) {
    case TerminationType::kRunning: return "running";
    case TerminationType::kCostSpread: return "cost-spread";
    case TerminationType::kSimplexSize: return "simplex-size";
    case TerminationType::kTargetCost: return "target-cost";
    case TerminationType::kEvaluationBudget: return "evaluation-budget";
    case TerminationType::kMoveBudget: return "move-budget";
    case TerminationType::kStagnation: return "stagnation";
    case TerminationType::kSimplexCollapse: return "simplex-collapse";
    case TerminationType::kFailure: return "failure";
  }
  return "?";
}

std::pair<std::string, std::string> SimplexCoefficients::Problem() const {
  if (!(reflection > 0)) return {"reflection", "α must be > 0"};
  if (!(expansion > 1 && expansion > reflection))
    return {"expansion", "γ must be > 1 and > α (eq. 3.5; the thesis's 3.13 swaps γ and β)"};
  if (!(contraction > 0 && contraction < 1))
    return {"contraction", "β must be in (0, 1) (eq. 3.7; the thesis's 3.14 swaps γ and β)"};
  if (!(shrink > 0 && shrink < 1)) return {"shrink", "δ must be in (0, 1)"};
  return {};
}

double SimplexCoefficients::Value(const std::string& name) const {
  if (name == "reflection") return reflection;
  if (name == "expansion") return expansion;
  if (name == "contraction") return contraction;
  if (name == "shrink") return shrink;
  return std::numeric_limits<double>::quiet_NaN();
}

SimplexCoefficients GaoHanCoefficients(int n) {
  const double nd = std::max(n, 1);
  SimplexCoefficients c;
  c.reflection = 1.0;
  c.expansion = 1.0 + 2.0 / nd;
  c.contraction = 0.75 - 1.0 / (2.0 * nd);
  c.shrink = 1.0 - 1.0 / nd;
  if (n <= 1) {  // the formulas degenerate for n = 1 (δ = 0); keep the standard ones there
    c = SimplexCoefficients{};
  }
  return c;
}

bool Problem::IsFeasible(const Eigen::Ref<const Vector>& x) const {
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    if (!std::isfinite(x[j])) return false;
    if (lower.size() && x[j] < lower[j]) return false;
    if (upper.size() && x[j] > upper[j]) return false;
  }
  const Vector xv = x;
  for (const auto& g : constraints) {
    if (!(g(xv) <= 0.0)) return false;  // NaN counts as violated
  }
  return true;
}

Vector Problem::Project(const Eigen::Ref<const Vector>& x) const {
  Vector p = x;
  if (lower.size()) p = p.cwiseMax(lower);
  if (upper.size()) p = p.cwiseMin(upper);
  return p;
}

void Options::Validate(const Problem& problem, const Eigen::Ref<const Vector>& x0) const {
  const Eigen::Index n = x0.size();
  if (n < 1) Bad("x0", "must have at least one variable");
  if (!x0.allFinite()) Bad("x0", "must be finite");
  if (problem.lower.size() != 0 && problem.lower.size() != n)
    Bad("problem.lower", "has " + std::to_string(problem.lower.size()) + " entries, x0 has " + std::to_string(n));
  if (problem.upper.size() != 0 && problem.upper.size() != n)
    Bad("problem.upper", "has " + std::to_string(problem.upper.size()) + " entries, x0 has " + std::to_string(n));
  for (Eigen::Index j = 0; j < n; ++j) {
    const double lo = problem.lower.size() ? problem.lower[j] : -INFINITY;
    const double hi = problem.upper.size() ? problem.upper[j] : INFINITY;
    if (std::isnan(lo) || std::isnan(hi) || !(lo < hi))
      Bad("problem.bounds", "variable " + std::to_string(j) + ": need lower < upper, got [" + Str(lo) + ", " +
                                Str(hi) + "]");
  }
  if (!problem.IsFeasible(x0)) Bad("x0", "is not feasible (outside the bounds or g(x0) > 0)");
  if (problem.residual_size < 0) Bad("problem.residual_size", "must be >= 0");
  if ((method == Method::kGaussNewton || method == Method::kHybrid) && problem.residual_size == 0)
    Bad("method", std::string(MethodName(method)) + " needs a residual vector (problem.residual_size > 0)");

  const auto& st = stopping;
  if (!(st.cost_spread >= 0)) Bad("stopping.cost_spread", "must be >= 0");
  if (!(st.x_spread >= 0)) Bad("stopping.x_spread", "must be >= 0");
  if (std::isnan(st.target_cost)) Bad("stopping.target_cost", "must not be NaN (use -inf for off)");
  if (st.max_evaluations < 1) Bad("stopping.max_evaluations", "must be >= 1");
  if (st.max_robot_moves < 1) Bad("stopping.max_robot_moves", "must be >= 1");
  if (st.stagnation_iterations < 0) Bad("stopping.stagnation_iterations", "must be >= 0");
  if (!(st.stagnation_relative >= 0)) Bad("stopping.stagnation_relative", "must be >= 0");
  if (!(st.collapse >= 0 && st.collapse < 1)) Bad("stopping.collapse", "must be in [0, 1)");

  if (restart.max_restarts < 0) Bad("restart.max_restarts", "must be >= 0");
  if (!(restart.cost_fraction >= 0)) Bad("restart.cost_fraction", "must be >= 0");

  if (const auto [name, why] = simplex.coefficients.Problem(); !name.empty())
    Bad("simplex.coefficients." + name, why);
  if (simplex.initial_step.size() != 0) {
    if (simplex.initial_step.size() != n)
      Bad("simplex.initial_step", "has " + std::to_string(simplex.initial_step.size()) + " entries, x0 has " +
                                      std::to_string(n));
    if (!(simplex.initial_step.array() != 0).all() || !simplex.initial_step.allFinite())
      Bad("simplex.initial_step", "every entry must be finite and non-zero");
  }
  if (!(simplex.initial_step_fraction > 0)) Bad("simplex.initial_step_fraction", "must be > 0");

  if (complex.size != 0 && complex.size < n + 1) Bad("complex.size", "must be 0 (= 2n) or >= n + 1");
  if (!(complex.reflection > 0)) Bad("complex.reflection", "must be > 0 (Box: 1.3)");
  if (!(complex.retreat > 0 && complex.retreat < 1)) Bad("complex.retreat", "η must be in (0, 1) (eq. 3.18)");
  if (complex.max_retreats < 0) Bad("complex.max_retreats", "must be >= 0");

  if (!(modified.scan_extent > 0)) Bad("modified.scan_extent", "must be > 0");

  const auto& j = gauss_newton.jacobian;
  if (!(j.broyden_gain > 0)) Bad("gauss_newton.jacobian.broyden_gain", "Γ must be > 0");
  if (!(j.rls_forgetting > 0 && j.rls_forgetting <= 1)) Bad("gauss_newton.jacobian.rls_forgetting", "λ must be in (0, 1]");
  if (!(j.rls_gain > 0 && j.rls_gain <= 1)) Bad("gauss_newton.jacobian.rls_gain", "α must be in (0, 1]");
  if (!(j.rls_beta >= 0)) Bad("gauss_newton.jacobian.rls_beta", "β must be >= 0");
  if (!(j.rls_delta >= 0)) Bad("gauss_newton.jacobian.rls_delta", "δ must be >= 0");
  if (!(j.rls_initial_p > 0)) Bad("gauss_newton.jacobian.rls_initial_p", "must be > 0");
  if (!(j.min_update_fraction >= 0 && j.min_update_fraction <= 1))
    Bad("gauss_newton.jacobian.min_update_fraction", "must be in [0, 1]");
  if (!(gauss_newton.step > 0 && gauss_newton.step <= 1)) Bad("gauss_newton.step", "α_k must be in (0, 1]");
  if (!(gauss_newton.max_step > 0)) Bad("gauss_newton.max_step", "must be > 0");
  if (gauss_newton.reprobe_after < 1) Bad("gauss_newton.reprobe_after", "must be >= 1");

  if (hybrid.simplex != Method::kNelderMead && hybrid.simplex != Method::kModifiedSimplex)
    Bad("hybrid.simplex", "must be nelder-mead or modified-simplex");
  if (!(hybrid.switch_prediction_error > 0)) Bad("hybrid.switch_prediction_error", "must be > 0");
  if (!(hybrid.switch_cost_fraction > 0)) Bad("hybrid.switch_cost_fraction", "must be > 0");
  if (!(hybrid.switch_size_fraction >= 0)) Bad("hybrid.switch_size_fraction", "must be >= 0");
  if (hybrid.window < 0) Bad("hybrid.window", "must be >= 0");
  if (hybrid.fallback_after < 1) Bad("hybrid.fallback_after", "must be >= 1");
  if (!(hybrid.switch_step_ratio >= 0)) Bad("hybrid.switch_step_ratio", "must be >= 0");
  if (!(hybrid.trial_ratio >= 0 && hybrid.trial_ratio < 1)) Bad("hybrid.trial_ratio", "must be in [0, 1)");
  if (!(hybrid.trust_ratio >= 0)) Bad("hybrid.trust_ratio", "must be >= 0");
}

bool Summary::converged() const {
  return termination == TerminationType::kCostSpread || termination == TerminationType::kSimplexSize ||
         termination == TerminationType::kTargetCost;
}

std::int64_t Summary::EvaluationsToReach(double cost) const {
  for (const auto& t : trace)
    if (t.best_cost <= cost) return t.evaluations;
  return -1;
}

std::int64_t Summary::MovesToReach(double cost) const {
  for (const auto& t : trace)
    if (t.best_cost <= cost) return t.move + 1;
  return -1;
}

// ---- Optimizer ------------------------------------------------------------------------------

struct Optimizer::Impl {
  Impl(Problem problem, const Vector& x0, Options options) : driver(std::move(problem), x0, std::move(options)) {}
  detail::Driver driver;
};

Optimizer::Optimizer(Problem problem, const Eigen::Ref<const Vector>& x0, Options options) {
  options.Validate(problem, x0);
  impl_ = std::make_unique<Impl>(std::move(problem), Vector(x0), std::move(options));
}
Optimizer::~Optimizer() = default;
Optimizer::Optimizer(Optimizer&&) noexcept = default;
Optimizer& Optimizer::operator=(Optimizer&&) noexcept = default;

bool Optimizer::Done() const { return impl_->driver.Done(); }
const Request& Optimizer::Ask() { return impl_->driver.Ask(); }
void Optimizer::Tell(const Evaluation& evaluation) { impl_->driver.Tell(evaluation); }
const Summary& Optimizer::summary() const { return impl_->driver.summary(); }
const Problem& Optimizer::problem() const { return impl_->driver.problem(); }

// ---- Minimize ------------------------------------------------------------------------------

namespace {

template <typename Measure>
Summary RunLoop(Optimizer& opt, const SegmentSampling& sampling, Measure&& measure) {
  while (!opt.Done()) {
    const Request& rq = opt.Ask();
    Evaluation ev = measure(rq.target);
    const bool sample = sampling.samples_per_move > 0 && (rq.wants_samples || sampling.sample_every_move);
    if (sample && (rq.target - rq.start).norm() > 0) {
      const int ns = sampling.samples_per_move;
      for (int k = 1; k <= ns; ++k) {
        const double s = static_cast<double>(k) / (ns + 1);
        Vector xs = rq.start + s * (rq.target - rq.start);
        Evaluation e = measure(xs);
        ev.samples.push_back(Sample{std::move(xs), e.cost, std::move(e.residual)});
      }
    }
    opt.Tell(ev);
  }
  return opt.summary();
}

}  // namespace

Summary Minimize(const CostFunction& f, const Eigen::Ref<const Vector>& x0, const Options& options,
                 const Problem& problem, const SegmentSampling& sampling) {
  if (sampling.samples_per_move < 0) throw InputError("sampling", 0, "samples_per_move", "must be >= 0");
  Optimizer opt(problem, x0, options);
  return RunLoop(opt, sampling, [&](const Vector& x) {
    Evaluation e;
    e.cost = f(x);
    return e;
  });
}

Summary MinimizeResidual(const ResidualFunction& r, const Eigen::Ref<const Vector>& x0, const Options& options,
                         Problem problem, const SegmentSampling& sampling) {
  if (sampling.samples_per_move < 0) throw InputError("sampling", 0, "samples_per_move", "must be >= 0");
  // The residual size is learnt from x0's residual, which is then reused as move 0.
  const Vector x0v = x0;
  std::optional<Vector> r0 = r(x0v);
  if (problem.residual_size == 0) problem.residual_size = static_cast<int>(r0->size());
  Optimizer opt(std::move(problem), x0, options);
  return RunLoop(opt, sampling, [&](const Vector& x) {
    Evaluation e;
    if (r0 && x == x0v) {
      e.residual = std::move(*r0);
      r0.reset();
    } else {
      e.residual = r(x);
    }
    e.cost = e.residual.squaredNorm();
    return e;
  });
}

}  // namespace graspkit::control::optim
