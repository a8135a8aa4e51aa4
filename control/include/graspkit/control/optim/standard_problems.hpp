#pragma once
// Standard test problems for the optimizers (used by tests/control and bench/optim_bench), each
// as a residual vector r(x) with cost ‖r‖², a start point, bounds and the known optimal cost.
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "graspkit/control/optim/optimizer.hpp"

namespace graspkit::control::optim {

struct StandardProblem {
  std::string name;
  Vector x0;
  Problem problem;     ///< bounds / constraints; residual_size set
  double f_star = 0;   ///< optimal cost
  ResidualFunction residual;
  bool smooth = true;  ///< false: the residual has no Jacobian at the optimum (Gauss–Newton not applicable)
};

/// Multiplicative measurement noise r_i (1 + σ u), u uniform in [−1, 1), from its own seeded
/// stream (so a run is reproducible and the noise vanishes at the optimum like a relative error).
class NoisyResidual {
 public:
  NoisyResidual(ResidualFunction clean, double sigma, std::uint64_t seed)
      : clean_(std::move(clean)), sigma_(sigma), rng_(std::make_shared<std::mt19937_64>(seed)) {}
  Vector operator()(const Vector& x) const {
    Vector r = clean_(x);
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      const double u = ((*rng_)() >> 11) * 0x1.0p-52 - 1.0;
      r[i] *= 1.0 + sigma_ * u;
    }
    return r;
  }

 private:
  ResidualFunction clean_;
  double sigma_;
  std::shared_ptr<std::mt19937_64> rng_;
};

inline StandardProblem MakeSphere(int n = 4) {
  StandardProblem p;
  p.name = "sphere-" + std::to_string(n) + "d";
  p.x0 = Vector::LinSpaced(n, 1.0, -0.6);
  p.residual = [](const Vector& x) { return Vector(x); };
  p.problem.residual_size = n;
  return p;
}

/// Σ (10^{i/(n−1)} x_i)²: axis ratio 10, cost condition number 100.
inline StandardProblem MakeEllipsoid(int n = 4) {
  StandardProblem p;
  p.name = "ellipsoid-" + std::to_string(n) + "d";
  p.x0 = Vector::LinSpaced(n, 1.0, -0.6);
  p.residual = [n](const Vector& x) {
    Vector r(n);
    for (int i = 0; i < n; ++i) r[i] = std::pow(10.0, static_cast<double>(i) / (n - 1)) * x[i];
    return r;
  };
  p.problem.residual_size = n;
  return p;
}

/// Chained Rosenbrock Σ 100 (x_{i+1} − x_i²)² + (1 − x_i)², from (−1.2, 1, −1.2, 1, ...).
inline StandardProblem MakeRosenbrock(int n = 2) {
  StandardProblem p;
  p.name = "rosenbrock-" + std::to_string(n) + "d";
  p.x0.resize(n);
  for (int i = 0; i < n; ++i) p.x0[i] = (i % 2 == 0) ? -1.2 : 1.0;
  p.residual = [n](const Vector& x) {
    Vector r(2 * (n - 1));
    for (int i = 0; i + 1 < n; ++i) {
      r[2 * i] = 10.0 * (x[i + 1] - x[i] * x[i]);
      r[2 * i + 1] = 1.0 - x[i];
    }
    return r;
  };
  p.problem.residual_size = 2 * (n - 1);
  return p;
}

/// ‖x − c‖² on the box [−1, 1]³ with c = (2, −0.5, 0.3): the optimum (1, −0.5, 0.3) sits on the
/// upper bound of x_0, with cost 1.
inline StandardProblem MakeBoundedOptimum() {
  StandardProblem p;
  p.name = "on-bound-3d";
  p.x0 = Vector::Constant(3, -0.5);
  const Vector c = (Vector(3) << 2.0, -0.5, 0.3).finished();
  p.residual = [c](const Vector& x) { return Vector(x - c); };
  p.problem.lower = Vector::Constant(3, -1.0);
  p.problem.upper = Vector::Constant(3, 1.0);
  p.problem.residual_size = 3;
  p.f_star = 1.0;
  return p;
}

/// ‖x‖₁ as Σ (√|x_i|)²: non-differentiable at the optimum 0.
inline StandardProblem MakeL1(int n = 3) {
  StandardProblem p;
  p.name = "l1-" + std::to_string(n) + "d";
  p.x0 = Vector::LinSpaced(n, 1.0, -0.6);
  p.residual = [](const Vector& x) { return Vector(x.cwiseAbs().cwiseSqrt()); };
  p.problem.residual_size = n;
  p.smooth = false;
  return p;
}

/// The sphere with 5 % multiplicative noise on every residual (seeded).
inline StandardProblem MakeNoisySphere(int n = 3, std::uint64_t seed = 7) {
  StandardProblem p = MakeSphere(n);
  p.name = "noisy-sphere-" + std::to_string(n) + "d";
  p.residual = NoisyResidual([](const Vector& x) { return Vector(x); }, 0.05, seed);
  return p;
}

inline std::vector<StandardProblem> MakeStandardProblems() {
  return {MakeSphere(), MakeEllipsoid(), MakeRosenbrock(2), MakeRosenbrock(6),
          MakeBoundedOptimum(), MakeL1(), MakeNoisySphere()};
}

}  // namespace graspkit::control::optim
