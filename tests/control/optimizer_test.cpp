// Derivative-free optimizers (control/optim): every method on the standard problems, bounds and
// constraints never violated, ask/tell contract, stopping rules, reproducibility.
#include "graspkit/control/optim/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "graspkit/control/optim/jacobian_estimator.hpp"
#include "graspkit/control/optim/standard_problems.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit::control::optim {
namespace {

constexpr double kTolerance = 1e-6;  // every method must get within this of the optimal cost

struct Case {
  Method method;
  int samples;  // samples per move handed back (the modified simplex and the hybrid use them)
};

const std::vector<Case> kCases = {{Method::kNelderMead, 0},      {Method::kBoxComplex, 0},
                                  {Method::kModifiedSimplex, 20}, {Method::kGaussNewton, 0},
                                  {Method::kHybrid, 20}};

/// Runs a method on a problem while recording every point it made us evaluate (samples too).
Summary RunCase(const StandardProblem& p, const Case& c, std::vector<Vector>* evaluated, Options o = {}) {
  o.method = c.method;
  o.stopping.target_cost = p.f_star + kTolerance;
  o.stopping.max_evaluations = 200000;
  SegmentSampling sampling;
  sampling.samples_per_move = c.samples;
  auto residual = [&](const Vector& x) {
    if (evaluated) evaluated->push_back(x);
    return p.residual(x);
  };
  return MinimizeResidual(residual, p.x0, o, p.problem, sampling);
}

class EveryMethod : public ::testing::TestWithParam<Case> {};

TEST_P(EveryMethod, ReachesToleranceOnStandardProblems) {
  const Case c = GetParam();
  for (const StandardProblem& p : MakeStandardProblems()) {
    // Gauss–Newton needs a Jacobian at the optimum; ‖x‖₁ has none (√|x| is not differentiable
    // at 0), so it is not a Gauss–Newton problem (the hybrid handles it by falling back).
    if (c.method == Method::kGaussNewton && !p.smooth) continue;
    std::vector<Vector> evaluated;
    const Summary s = RunCase(p, c, &evaluated);
    SCOPED_TRACE(std::string(MethodName(c.method)) + " on " + p.name + ": " + s.message);
    EXPECT_EQ(s.termination, TerminationType::kTargetCost);
    EXPECT_LE(s.best_cost, p.f_star + kTolerance);
    // The reported best point really has that cost (noise-free problems).
    if (p.name.rfind("noisy", 0) != 0) {
      EXPECT_NEAR(p.residual(s.best_x).squaredNorm(), s.best_cost, 1e-12);
    }
    EXPECT_EQ(s.evaluations, static_cast<std::int64_t>(evaluated.size()));
    EXPECT_EQ(s.evaluations, s.robot_moves + s.samples);
    for (const Vector& x : evaluated) ASSERT_TRUE(p.problem.IsFeasible(x)) << x.transpose();
  }
}

std::string CaseName(const ::testing::TestParamInfo<Case>& param_info) {
  std::string name(MethodName(param_info.param.method));
  for (char& ch : name)
    if (ch == '-') ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Optim, EveryMethod, ::testing::ValuesIn(kCases), CaseName);

TEST(Optimizer, OptimumOnBoundIsFoundFromInsideAndBoundsHold) {
  const StandardProblem p = MakeBoundedOptimum();
  for (const Case& c : kCases) {
    std::vector<Vector> evaluated;
    const Summary s = RunCase(p, c, &evaluated);
    SCOPED_TRACE(std::string(MethodName(c.method)));
    EXPECT_NEAR(s.best_x[0], 1.0, 1e-3);  // on the upper bound
    EXPECT_NEAR(s.best_x[1], -0.5, 2e-3);
    EXPECT_NEAR(s.best_x[2], 0.3, 2e-3);
    for (const Vector& x : evaluated) {
      ASSERT_TRUE((x.array() >= -1.0).all() && (x.array() <= 1.0).all()) << x.transpose();
    }
  }
}

TEST(Optimizer, GeneralConstraintsAreNeverViolated) {
  // min ‖x − (1, 1)‖² subject to x_0 + x_1 <= 1 (3.15) and the box [−2, 2]² (3.16): optimum
  // (0.5, 0.5) on the constraint, cost 0.5.
  Problem problem;
  problem.lower = Vector::Constant(2, -2.0);
  problem.upper = Vector::Constant(2, 2.0);
  problem.constraints.push_back([](const Vector& x) { return x[0] + x[1] - 1.0; });
  const Vector x0 = (Vector(2) << -1.0, -0.5).finished();
  for (Method m : {Method::kBoxComplex, Method::kNelderMead, Method::kModifiedSimplex}) {
    std::vector<Vector> evaluated;
    Options o;
    o.method = m;
    o.stopping.max_evaluations = 5000;
    const Summary s = Minimize(
        [&](const Vector& x) {
          evaluated.push_back(x);
          return (x - Vector::Ones(2)).squaredNorm();
        },
        x0, o, problem, SegmentSampling{10, false});
    SCOPED_TRACE(std::string(MethodName(m)) + ": " + s.message);
    EXPECT_TRUE(s.converged());
    EXPECT_NEAR(s.best_cost, 0.5, 1e-4);
    for (const Vector& x : evaluated) ASSERT_TRUE(problem.IsFeasible(x)) << x.transpose();
  }
}

TEST(Optimizer, ReproducibleForASeed) {
  const StandardProblem p = MakeRosenbrock(2);
  for (const Case& c : kCases) {
    const Summary a = RunCase(p, c, nullptr);
    const Summary b = RunCase(p, c, nullptr);
    ASSERT_EQ(a.trace.size(), b.trace.size());
    for (std::size_t i = 0; i < a.trace.size(); ++i) {
      ASSERT_EQ(a.trace[i].x, b.trace[i].x);
      ASSERT_EQ(a.trace[i].cost, b.trace[i].cost);
    }
  }
  // Box's random initial complex (3.17) depends on the seed and only on it.
  Options o;
  o.complex.seed = 2;
  const Summary s1 = RunCase(p, {Method::kBoxComplex, 0}, nullptr);
  const Summary s2 = RunCase(p, {Method::kBoxComplex, 0}, nullptr, o);
  EXPECT_NE(s1.trace[1].x, s2.trace[1].x);
  // The noisy problem is reproducible through its own seed.
  const Summary n1 = RunCase(MakeNoisySphere(3, 11), {Method::kNelderMead, 0}, nullptr);
  const Summary n2 = RunCase(MakeNoisySphere(3, 11), {Method::kNelderMead, 0}, nullptr);
  EXPECT_EQ(n1.best_x, n2.best_x);
}

TEST(Optimizer, AskTellContract) {
  const StandardProblem p = MakeSphere(2);
  Options o;
  Optimizer opt(p.problem, p.x0, o);
  EXPECT_THROW(opt.Tell(Evaluation{1.0, Vector::Zero(2), {}}), InputError);  // no Ask yet
  const Request& r0 = opt.Ask();
  EXPECT_EQ(r0.index, 0);
  EXPECT_EQ(r0.target, p.x0);  // x0 is measured first, where the robot stands
  EXPECT_EQ(opt.Ask().index, 0);  // asking again repeats the request
  EXPECT_THROW(opt.Tell(Evaluation{std::nan(""), Vector::Zero(2), {}}), InputError);
  EXPECT_THROW(opt.Tell(Evaluation{1.0, Vector::Zero(3), {}}), InputError);  // residual size
  opt.Tell(Evaluation{p.residual(p.x0).squaredNorm(), p.residual(p.x0), {}});
  const Request& r1 = opt.Ask();
  EXPECT_EQ(r1.index, 1);
  EXPECT_EQ(r1.start, p.x0);  // the robot starts from the previous target
  EXPECT_EQ(opt.summary().robot_moves, 1);
}

TEST(Optimizer, SamplesAlongAMoveAreUsedAndCountAsEvaluationsNotMoves) {
  // A scan whose sample beats every endpoint: the modified simplex must adopt it.
  const StandardProblem p = MakeSphere(2);
  Options o;
  o.method = Method::kModifiedSimplex;
  o.stopping.target_cost = 1e-6;
  const Summary with = MinimizeResidual(p.residual, p.x0, o, p.problem, SegmentSampling{20, false});
  const Summary without = MinimizeResidual(p.residual, p.x0, o, p.problem, SegmentSampling{0, false});
  EXPECT_EQ(with.termination, TerminationType::kTargetCost);
  EXPECT_EQ(without.termination, TerminationType::kTargetCost);
  EXPECT_GT(with.samples, 0);
  EXPECT_EQ(without.samples, 0);
  EXPECT_LT(with.robot_moves, without.robot_moves);
}

TEST(Optimizer, ValidateNamesTheField) {
  const StandardProblem p = MakeSphere(2);
  Options o;
  o.simplex.coefficients.expansion = 0.5;  // the thesis's misprinted 3.13
  try {
    Optimizer opt(p.problem, p.x0, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("simplex.coefficients.expansion"), std::string::npos) << e.what();
  }
  Options gn;
  gn.method = Method::kGaussNewton;
  Problem no_residual;
  EXPECT_THROW(Optimizer(no_residual, p.x0, gn), InputError);
  Problem bounded = MakeBoundedOptimum().problem;
  EXPECT_THROW(Optimizer(bounded, Vector::Constant(3, 2.0), Options{}), InputError);  // x0 outside
  EXPECT_THROW(ParseMethod("simplex"), InputError);
  Options h;
  h.method = Method::kHybrid;
  h.hybrid.trial_ratio = 1.0;
  try {
    Optimizer opt(p.problem, p.x0, h);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hybrid.trial_ratio"), std::string::npos) << e.what();
  }
  Options j;
  j.gauss_newton.jacobian.min_update_fraction = -0.1;
  EXPECT_THROW(Optimizer(p.problem, p.x0, j), InputError);
  EXPECT_EQ(ParseMethod("box-complex"), Method::kBoxComplex);
}

TEST(Optimizer, StoppingRulesAndBudget) {
  const StandardProblem p = MakeSphere(3);
  Options o;  // no target: must stop by 3.10 or 3.11
  const Summary s = MinimizeResidual(p.residual, p.x0, o, p.problem);
  EXPECT_TRUE(s.termination == TerminationType::kCostSpread || s.termination == TerminationType::kSimplexSize)
      << s.message;
  EXPECT_LT(s.best_cost, 1e-10);
  o.stopping.max_evaluations = 25;
  const Summary b = MinimizeResidual(p.residual, p.x0, o, p.problem);
  EXPECT_EQ(b.termination, TerminationType::kEvaluationBudget);
  EXPECT_EQ(b.evaluations, 25);
  o.stopping.max_evaluations = 100000;
  o.stopping.max_robot_moves = 7;
  const Summary m = MinimizeResidual(p.residual, p.x0, o, p.problem);
  EXPECT_EQ(m.termination, TerminationType::kMoveBudget);
  EXPECT_EQ(m.robot_moves, 7);
}

TEST(Optimizer, RestartsFromTheBestVertexWhenConvergedHigh) {
  // §4.4.3: a threshold below every cost makes each convergence "high".
  const StandardProblem p = MakeSphere(2);
  Options o;
  o.restart.cost_threshold = -1.0;
  o.restart.max_restarts = 2;
  const Summary s = MinimizeResidual(p.residual, p.x0, o, p.problem);
  EXPECT_EQ(s.restarts, 2);
  EXPECT_TRUE(s.converged());
  EXPECT_NE(s.message.find("no restart left"), std::string::npos) << s.message;
  // The restarted simplex starts at the best vertex: the first move after a restart is one
  // initial step away from it along a coordinate.
  for (std::size_t i = 1; i < s.trace.size(); ++i) {
    if (s.trace[i].restart != s.trace[i - 1].restart) {
      EXPECT_LT(s.trace[i - 1].best_cost, 1e-10);
      break;
    }
  }
}

TEST(Optimizer, HybridSwitchesToGaussNewtonAndBeatsTheSimplexNearTheOptimum) {
  const StandardProblem p = MakeRosenbrock(2);
  Options o;
  o.method = Method::kHybrid;
  o.stopping.target_cost = 1e-10;
  const Summary h = MinimizeResidual(p.residual, p.x0, o, p.problem, SegmentSampling{20, false});
  o.method = Method::kModifiedSimplex;
  const Summary ms = MinimizeResidual(p.residual, p.x0, o, p.problem, SegmentSampling{20, false});
  EXPECT_GE(h.switch_move, 0);
  EXPECT_EQ(h.termination, TerminationType::kTargetCost);
  EXPECT_LT(h.robot_moves, ms.robot_moves);
  bool saw_gn = false;
  for (const auto& t : h.trace) saw_gn = saw_gn || t.phase == Phase::kGaussNewton;
  EXPECT_TRUE(saw_gn);
}

/// Evaluations spent from the first best cost <= f* + near to the first <= f* + tol (-1 if never).
std::int64_t NearOptimumEvaluations(const Summary& s, double f_star, double near = 1e-2, double tol = kTolerance) {
  const std::int64_t a = s.EvaluationsToReach(f_star + near), b = s.EvaluationsToReach(f_star + tol);
  return a >= 0 && b >= 0 ? b - a : -1;
}

TEST(Optimizer, ModifiedSimplexWorksInsideTheActiveBoundFace) {
  // The optimum of on-bound-3d lies on x_0 = 1. Once every vertex sits there the simplex keeps
  // 3 vertices (a triangle in the face); it must need fewer robot moves than Nelder–Mead, and
  // without a target it must stop converged after the probe off the bound, at the optimum.
  const StandardProblem p = MakeBoundedOptimum();
  std::vector<Vector> evaluated;
  const Summary ms = RunCase(p, {Method::kModifiedSimplex, 20}, &evaluated);
  const Summary nm = RunCase(p, {Method::kNelderMead, 0}, nullptr);
  EXPECT_EQ(ms.termination, TerminationType::kTargetCost);
  EXPECT_LT(ms.MovesToReach(p.f_star + kTolerance), nm.MovesToReach(p.f_star + kTolerance));
  for (const Vector& x : evaluated) ASSERT_TRUE(p.problem.IsFeasible(x)) << x.transpose();

  Options o;
  o.method = Method::kModifiedSimplex;
  const Summary full = MinimizeResidual(p.residual, p.x0, o, p.problem, SegmentSampling{20, false});
  EXPECT_TRUE(full.converged()) << full.message;
  EXPECT_NE(full.message.find("bound face"), std::string::npos) << full.message;
  EXPECT_NEAR(full.best_cost, p.f_star, 1e-8);
  EXPECT_DOUBLE_EQ(full.best_x[0], 1.0);
  // The probe off the bound was requested: the last move leaves x_0 = 1 into the box.
  ASSERT_FALSE(full.trace.empty());
  EXPECT_LT(full.trace.back().x[0], 1.0);

  // Off: the n + 1 vertices stay (the old, flat simplex) and it still converges to the optimum.
  o.modified.bound_faces = false;
  o.stopping.target_cost = p.f_star + kTolerance;
  const Summary flat = MinimizeResidual(p.residual, p.x0, o, p.problem, SegmentSampling{20, false});
  EXPECT_EQ(flat.termination, TerminationType::kTargetCost);
}

TEST(Optimizer, BoundFaceProbeRejoinsWhenTheOptimumIsInside) {
  // The optimum (0.98, 0.2) is just inside x_0 <= 1; a start on the bound with steps that keep
  // the first vertices there makes the simplex enter the face, and the probe off the bound
  // (or the reflections before) must bring it back to the interior optimum.
  Problem pr;
  pr.lower = Vector::Constant(2, -1.0);
  pr.upper = Vector::Constant(2, 1.0);
  const Vector c = (Vector(2) << 0.98, 0.2).finished();
  Options o;
  o.method = Method::kModifiedSimplex;
  o.stopping.target_cost = 1e-10;
  const Vector x0 = (Vector(2) << 1.0, -0.5).finished();
  const Summary s = Minimize([&](const Vector& x) { return (x - c).squaredNorm(); }, x0, o, pr,
                             SegmentSampling{20, false});
  EXPECT_EQ(s.termination, TerminationType::kTargetCost) << s.message;
  EXPECT_NEAR(s.best_x[0], 0.98, 1e-4);
}

TEST(Optimizer, HybridHandsBackToTheSimplexWhenGaussNewtonFails) {
  // ‖x‖₁ (√|x_i| residuals, no derivative at 0): with the switch forced (any prediction error
  // passes), the trial steps fail and hand back to the simplex, each costing one move; the run
  // still reaches the tolerance and costs no more than a few moves over the plain simplex.
  const StandardProblem p = MakeL1();
  const Summary ms = RunCase(p, {Method::kModifiedSimplex, 20}, nullptr);
  Options o;
  o.hybrid.switch_prediction_error = 1e9;
  const Summary h = RunCase(p, {Method::kHybrid, 20}, nullptr, o);
  EXPECT_EQ(h.termination, TerminationType::kTargetCost) << h.message;
  EXPECT_GT(h.handbacks, 0);
  EXPECT_LE(h.robot_moves, ms.robot_moves + 5);
  // With the default switch rule the estimate never predicts √|x| well enough: the hybrid is
  // exactly its simplex (never worse).
  const Summary d = RunCase(p, {Method::kHybrid, 20}, nullptr);
  EXPECT_EQ(d.switch_move, -1);
  EXPECT_EQ(d.evaluations, ms.evaluations);
}

TEST(Optimizer, HybridBeatsBothSimplexesNearTheOptimumOnNoisyAndBoundedProblems) {
  // Near the optimum = from f − f* <= 1e-2 to <= 1e-6 in the same run (as bench/optim_bench).
  // Noisy: 5 % multiplicative noise; the Jacobian estimate skips short sample baselines.
  // Bounded: the Gauss–Newton step holds x_0 on its bound (active set).
  for (const StandardProblem& q : {MakeNoisySphere(), MakeBoundedOptimum(), MakeRosenbrock(6)}) {
    const Summary nm = RunCase(q.name.rfind("noisy", 0) == 0 ? MakeNoisySphere() : q, {Method::kNelderMead, 0}, nullptr);
    const Summary ms = RunCase(q.name.rfind("noisy", 0) == 0 ? MakeNoisySphere() : q, {Method::kModifiedSimplex, 20}, nullptr);
    const Summary h = RunCase(q.name.rfind("noisy", 0) == 0 ? MakeNoisySphere() : q, {Method::kHybrid, 20}, nullptr);
    SCOPED_TRACE(q.name);
    EXPECT_EQ(h.termination, TerminationType::kTargetCost) << h.message;
    EXPECT_GE(h.switch_move, 0);
    const std::int64_t hn = NearOptimumEvaluations(h, q.f_star);
    ASSERT_GE(hn, 0);
    EXPECT_LT(hn, NearOptimumEvaluations(nm, q.f_star));
    EXPECT_LT(hn, NearOptimumEvaluations(ms, q.f_star));
  }
}

TEST(Optimizer, GaoHanCoefficientsAndVariants) {
  const SimplexCoefficients c = GaoHanCoefficients(4);
  EXPECT_DOUBLE_EQ(c.expansion, 1.5);
  EXPECT_DOUBLE_EQ(c.contraction, 0.625);
  EXPECT_DOUBLE_EQ(c.shrink, 0.75);
  const SimplexCoefficients c2 = GaoHanCoefficients(2);  // equal to the standard ones
  EXPECT_DOUBLE_EQ(c2.expansion, 2.0);
  EXPECT_DOUBLE_EQ(c2.contraction, 0.5);
  const StandardProblem p = MakeEllipsoid(8);
  Options o;
  o.simplex.adaptive = true;
  o.stopping.target_cost = 1e-6;
  o.stopping.max_evaluations = 50000;
  EXPECT_EQ(MinimizeResidual(p.residual, p.x0, o, p.problem).termination, TerminationType::kTargetCost);
  // The literal traversal order of the thesis (transfer to X_h, scan to X_e) also converges.
  Options lit;
  lit.method = Method::kModifiedSimplex;
  lit.modified.scan_from_reflection = false;
  lit.stopping.target_cost = 1e-6;
  const StandardProblem s = MakeSphere(3);
  const Summary ls = MinimizeResidual(s.residual, s.x0, lit, s.problem, SegmentSampling{20, false});
  EXPECT_EQ(ls.termination, TerminationType::kTargetCost) << ls.message;
  bool transfer = false;
  for (const auto& t : ls.trace) transfer = transfer || t.kind == MoveKind::kTransfer;
  EXPECT_TRUE(transfer);
}

TEST(Optimizer, GaussNewtonWithRlsEstimator) {
  for (const StandardProblem& p : {MakeEllipsoid(), MakeRosenbrock(2), MakeBoundedOptimum()}) {
    Options o;
    o.method = Method::kGaussNewton;
    o.gauss_newton.jacobian.estimator = JacobianEstimator::kRls;
    o.stopping.target_cost = p.f_star + kTolerance;
    const Summary s = MinimizeResidual(p.residual, p.x0, o, p.problem);
    EXPECT_EQ(s.termination, TerminationType::kTargetCost) << p.name << ": " << s.message;
  }
}

TEST(JacobianEstimate, BroydenLearnsALinearMapFromIndependentSteps) {
  // f(Θ) = A^T Θ, so the true J (n × m, eq. 2.13) is A.
  const Matrix a = (Matrix(3, 2) << 1.0, -2.0, 0.5, 3.0, -1.0, 0.25).finished();
  JacobianOptions jo;
  jo.broyden_gain = 1e12;  // Γ → ∞: Broyden's secant update
  JacobianEstimate est(3, 2, jo);
  Vector theta = Vector::Zero(3);
  for (int k = 0; k < 3; ++k) {
    const Vector d = Vector::Unit(3, k) * 0.1;
    est.Update(d, a.transpose() * d);
    theta += d;
  }
  EXPECT_LT((est.jacobian() - a).norm(), 1e-9);
  // The Gauss–Newton step (2.18) of a residual f solves J^T Δ = −f.
  const Vector f = (Vector(2) << 1.0, -1.0).finished();
  const Vector step = est.CalcGaussNewtonStep(f);
  EXPECT_LT((a.transpose() * step + f).norm(), 1e-9);
}

TEST(JacobianEstimate, RlsConvergesUnderPersistentExcitation) {
  const Matrix a = (Matrix(2, 2) << 2.0, -1.0, 0.5, 1.5).finished();
  JacobianEstimate est(2, 2, JacobianOptions{.estimator = JacobianEstimator::kRls});
  std::mt19937_64 rng(3);
  double last_error = 1.0;
  for (int k = 0; k < 300; ++k) {
    const double u1 = ((rng() >> 11) * 0x1.0p-53) - 0.5, u2 = ((rng() >> 11) * 0x1.0p-53) - 0.5;
    const Vector d = (Vector(2) << u1, u2).finished();
    last_error = est.Update(d, a.transpose() * d);
  }
  EXPECT_LT(last_error, 1e-2);  // the stabilising terms δI − βP² leave a small bias
  EXPECT_LT((est.jacobian() - a).norm(), 2e-2);
}

}  // namespace
}  // namespace graspkit::control::optim
