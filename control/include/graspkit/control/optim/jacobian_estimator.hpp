#pragma once
// On-line estimation of the feature-error Jacobian from the robot's own motion (thesis §2.4.2).
// Convention of the thesis (2.13): J is n × m, J_ij = ∂f_j/∂θ_i, so the first-order model (2.19)
// is f(Θ_k) ≈ f(Θ_{k-1}) + J^T (Θ_k − Θ_{k-1}).
#include "graspkit/control/optim/optimizer.hpp"

namespace graspkit::control::optim {

class JacobianEstimate {
 public:
  /// n variables, m residuals; J starts at zero (P at rls_initial_p · I).
  JacobianEstimate(int n, int m, const JacobianOptions& options);

  /// One update from a displacement ΔΘ and the residual change Δf it produced:
  /// eq. 2.20 (kBroyden) or eqs. 2.21–2.22 (kRls). Returns the relative prediction error of the
  /// estimate *before* the update, ‖Δf − J^T ΔΘ‖ / max(‖Δf‖, tiny). A zero ΔΘ is ignored (NaN).
  double Update(const Eigen::Ref<const Vector>& d_theta, const Eigen::Ref<const Vector>& d_f);

  /// Replaces the estimate (e.g. by forward differences); resets P.
  void Set(const Eigen::Ref<const Matrix>& jacobian);

  /// Gauss–Newton direction of eq. 2.18 for residual f: −(J J^T)^{-1} J f, computed as the
  /// minimum-norm least-squares solution of J^T Δ = −f (complete orthogonal decomposition), so
  /// that a redundant task (m < n, J J^T singular) still gets a step.
  Vector CalcGaussNewtonStep(const Eigen::Ref<const Vector>& f) const;

  const Matrix& jacobian() const { return j_; }  ///< n × m
  const Matrix& covariance() const { return p_; } ///< P of eq. 2.22 (n × n)
  int updates() const { return updates_; }

 private:
  JacobianOptions options_;
  Matrix j_;
  Matrix p_;
  int updates_ = 0;
};

}  // namespace graspkit::control::optim
