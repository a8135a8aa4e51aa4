#include "graspkit/control/optim/jacobian_estimator.hpp"

#include <Eigen/QR>
#include <cmath>

namespace graspkit::control::optim {

JacobianEstimate::JacobianEstimate(int n, int m, const JacobianOptions& options)
    : options_(options), j_(Matrix::Zero(n, m)), p_(options.rls_initial_p * Matrix::Identity(n, n)) {}

void JacobianEstimate::Set(const Eigen::Ref<const Matrix>& jacobian) {
  j_ = jacobian;
  p_ = options_.rls_initial_p * Matrix::Identity(j_.rows(), j_.rows());
}

double JacobianEstimate::Update(const Eigen::Ref<const Vector>& d_theta, const Eigen::Ref<const Vector>& d_f) {
  if (d_theta.squaredNorm() == 0) return std::nan("");
  // Innovation of the first-order model (2.19): Δf − J^T ΔΘ, as a row (Δf^T − ΔΘ^T J).
  const Eigen::RowVectorXd innovation = d_f.transpose() - d_theta.transpose() * j_;
  const double error = innovation.norm() / std::max(d_f.norm(), 1e-300);
  if (options_.estimator == JacobianEstimator::kBroyden) {
    // eq. 2.20 with Γ = g·I.
    const double g = options_.broyden_gain;
    j_ += (g * d_theta) * innovation / (1.0 + g * d_theta.squaredNorm());
  } else {
    // eq. 2.21, then eq. 2.22 (forgetting λ, stabilising δI − βP², kept symmetric).
    const Vector p_dt = p_ * d_theta;
    const double denom = 1.0 + d_theta.dot(p_dt);
    j_ += (options_.rls_gain * p_dt) * innovation / denom;
    const Eigen::Index n = p_.rows();
    Matrix p_new = (p_ - p_dt * p_dt.transpose() / denom) / options_.rls_forgetting +
                   options_.rls_delta * Matrix::Identity(n, n) - options_.rls_beta * p_ * p_;
    p_ = 0.5 * (p_new + p_new.transpose());
  }
  ++updates_;
  return error;
}

Vector JacobianEstimate::CalcGaussNewtonStep(const Eigen::Ref<const Vector>& f) const {
  // eq. 2.18 direction −(J J^T)^{-1} J f = least-squares solution of J^T Δ = −f; the complete
  // orthogonal decomposition returns the minimum-norm one when J J^T is singular (m < n).
  const Matrix jt = j_.transpose();
  return jt.completeOrthogonalDecomposition().solve(-f);
}

}  // namespace graspkit::control::optim
