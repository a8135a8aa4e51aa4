#pragma once
// Fixed-step simulation of one finger (finger.hpp) under a sampled voltage, optionally pressing
// against an obstacle face. Templated on the scalar so the identification residuals
// (identify.hpp) differentiate through exactly these steps with ceres::Jet: a fixed step count
// makes the derivative of the simulated output the exact derivative of the discrete map, which
// numeric differences through an adaptive integrator (step-size changes) never give.
//
// Sampling convention of the gripper logs: sample k is the state at t_k; the logged voltage u_k
// is held over [t_k, t_k+1) (zero-order hold of the D/A converter).
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "graspkit/models/finger.hpp"

namespace graspkit::models {

/// Tip contact with an obstacle face at `wall` [m] (pad = Hunt–Crossley, finger.hpp). The
/// exponent n is never differentiated, so it stays a double.
template <class T>
struct FingerContact {
  bool enabled = false;
  T k = T(0.0);
  double n = 1.5;
  T alpha = T(0.0), wall = T(0.0);
};

/// ds/dt with the contact force (if any) as F_ext.
template <class T>
void CalcFingerDerivativesWithContact(const FingerRhsConstants<T>& q, const FingerContact<T>& c, const T* s,
                                      const T& u, T* ds) {
  const T f_ext = c.enabled ? CalcPadWallForce<T, double>(c.k, c.n, c.alpha, s[kY], s[kW], c.wall) : T(0.0);
  CalcFingerDerivatives(q, s, u, f_ext, ds);
}

/// Advances s by dt with `substeps` classical RK4 steps at constant voltage u.
/// RK4 because its stability interval (|hλ| ≤ 2.78) covers the fastest mode here — the armature
/// (λ ≈ R/L ≈ 1.2e3 s⁻¹) and the tip on beam + pad (≈ 1.5e3 rad/s) — at h = 0.5 ms (the fit's
/// default; SimulateFinger defaults to 0.25 ms).
template <class T>
void AdvanceFinger(const FingerRhsConstants<T>& q, const FingerContact<T>& c, const T& u, double dt, int substeps,
                   T* s) {
  const double h = dt / substeps;
  T k1[kFingerStateSize], k2[kFingerStateSize], k3[kFingerStateSize], k4[kFingerStateSize], tmp[kFingerStateSize];
  for (int step = 0; step < substeps; ++step) {
    CalcFingerDerivativesWithContact(q, c, s, u, k1);
    for (int j = 0; j < kFingerStateSize; ++j) tmp[j] = s[j] + (0.5 * h) * k1[j];
    CalcFingerDerivativesWithContact(q, c, tmp, u, k2);
    for (int j = 0; j < kFingerStateSize; ++j) tmp[j] = s[j] + (0.5 * h) * k2[j];
    CalcFingerDerivativesWithContact(q, c, tmp, u, k3);
    for (int j = 0; j < kFingerStateSize; ++j) tmp[j] = s[j] + h * k3[j];
    CalcFingerDerivativesWithContact(q, c, tmp, u, k4);
    for (int j = 0; j < kFingerStateSize; ++j) s[j] += (h / 6.0) * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
  }
}

/// Convenience overload on the raw parameters (recomputes the constants on every call).
template <class T>
void AdvanceFinger(const FingerRhsParams<T>& p, const FingerContact<T>& c, const T& u, double dt, int substeps,
                   T* s) {
  AdvanceFinger(FingerRhsConstants<T>::From(p), c, u, dt, substeps, s);
}

/// Simulated encoder and gauge channels at every sample instant.
struct FingerTrajectory {
  std::vector<double> x_m;  ///< carriage position
  std::vector<double> f_N;  ///< gauge force k_f (x − y)
  std::vector<std::array<double, kFingerStateSize>> state;
};

/// No obstacle: pass this as wall_m.
inline constexpr double kNoWall = std::numeric_limits<double>::infinity();

/// Simulates from state s0 under the sampled voltages u (period dt); with a finite wall_m the tip
/// presses against a face at wall_m through params.pad. Output has u.size() samples (sample 0 = s0).
FingerTrajectory SimulateFinger(const FingerParams& params, const std::vector<double>& u_V, double dt_s,
                                const std::array<double, kFingerStateSize>& s0, double wall_m = kNoWall,
                                int substeps = 4);

}  // namespace graspkit::models
