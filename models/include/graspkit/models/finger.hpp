#pragma once
// Ball-screw finger of the two-finger gripper (thesis §6.2.3, Fig. 6.7): a DC motor drives,
// through a coupling, a ball screw whose nut carries the finger; the finger is an acrylic beam
// with strain gauges (a stiff spring between the nut carriage and the fingertip), and the
// fingertip carries a pad (bare acrylic, rubber block, or gel finger-sack) that touches the object.
//
// Written once, templated on the scalar T, so the same equations serve CVODE simulation
// (T = double) and Ceres identification (T = ceres::Jet).
//
// State (SI), s = [i, x, v, y, w]:
//   i  armature current [A]
//   x  carriage (nut) position along the finger's closing axis [m]  — what the encoder logs
//   v  carriage velocity [m/s]
//   y  fingertip position [m]
//   w  fingertip velocity [m/s]
// Input: armature voltage u [V]; external force on the fingertip F_ext [N] (from the pad
// contact, positive opposing closing motion).
//
// Equations (r = lead / 2π is the screw's linear travel per radian):
//   L di/dt = u − R i − k_e ω,              ω = v / r                              (armature)
//   M dv/dt = (k_t / r) i − c v − F_fric(v) − F_beam,  M = J / r² + m_carriage     (rotor+screw+nut)
//   m_tip dw/dt = F_beam − F_ext
//   F_beam = k_f (x − y) + c_f (v − w)      — the strain gauge reads k_f (x − y)
//   F_fric(v) = (F_c + (F_s − F_c) exp(−(v/v_s)²)) tanh(v / v_eps)   (Coulomb + optional Stribeck,
//   smoothed with tanh so the right-hand side is differentiable for Ceres and BDF)
#include <cmath>
#include <string>

#include <ceres/jet.h>

#include "graspkit/models/names.hpp"

namespace graspkit::models {

/// Pad contact model: Hunt–Crossley nonlinear spring–damper on the penetration δ ≥ 0:
///   F = k δ^n (1 + (3/2) α δ̇),  clamped at F ≥ 0 (a pad never pulls).
/// Softer pads (smaller k, larger n·α) spread the impact and lower its peak (Fig. 6.4).
struct PadParams {
  std::string material = "rubber";
  // Defaults = PadByName("rubber") (they used to differ from it: k 2e4, α 0.5, under the same name).
  double k_N_per_m_n = 2.0e5;  ///< stiffness coefficient [N/m^n]
  double n = 1.5;              ///< exponent (1.5 = Hertz sphere on flat)
  double alpha_s_per_m = 0.6;  ///< Hunt–Crossley damping [s/m]
  bool operator==(const PadParams&) const = default;
};

/// Named pads with the defaults used by the simulator and the generator, one of PadNames():
/// "acrylic" (bare finger), "rubber", "gel". Throws std::invalid_argument for other names.
PadParams PadByName(const std::string& material);
const NameList& PadNames();

/// Finger parameters in SI units. Defaults are a plausible small lab gripper: 2.3 Ω motor,
/// 1 mm-lead screw, ~10 mm/s per volt of free speed.
struct FingerParams {
  double R_ohm = 2.3;                 ///< armature resistance
  double L_H = 2.0e-3;                ///< armature inductance
  double k_t_Nm_per_A = 0.02;         ///< torque constant = back-EMF constant k_e [V·s/rad]
  double J_kgm2 = 2.0e-6;             ///< rotor + coupling + screw inertia
  double lead_m = 1.0e-3;             ///< screw lead (travel per revolution)
  double m_carriage_kg = 0.05;        ///< nut + finger base
  double c_N_s_per_m = 5.0;           ///< viscous friction at the carriage
  double F_c_N = 0.8;                 ///< Coulomb friction
  double F_s_N = 0.8;                 ///< static (Stribeck peak) friction; = F_c disables Stribeck
  double v_s_m_per_s = 1.0e-3;        ///< Stribeck velocity
  double v_eps_m_per_s = 2.0e-4;      ///< tanh smoothing velocity of the friction sign
  double k_f_N_per_m = 5000.0;        ///< finger beam stiffness (what the strain gauge measures)
  double c_f_N_s_per_m = 0.5;         ///< finger beam damping
  double m_tip_kg = 0.005;            ///< fingertip mass
  PadParams pad;

  double screw_r_m_per_rad() const { return lead_m / (2.0 * M_PI); }
  double reflected_mass_kg() const { return J_kgm2 / (screw_r_m_per_rad() * screw_r_m_per_rad()) + m_carriage_kg; }
  /// Steady free-motion carriage speed at voltage u (no load, Coulomb included), m/s.
  double FreeSpeed_m_per_s(double u_V) const;
  /// False for a non-physical parameter, the reason naming it ("k_f_N_per_m: must be ..."); `field`
  /// receives the name alone (pad parameters as "pad.n").
  bool IsValid(std::string* why, std::string* field = nullptr) const;
  /// Throws std::invalid_argument with IsValid's reason.
  void Validate() const;
  bool operator==(const FingerParams&) const = default;
};

inline constexpr int kFingerStateSize = 5;
enum FingerStateIndex { kI = 0, kX = 1, kV = 2, kY = 3, kW = 4 };

/// Pad force for penetration delta [m] and penetration rate delta_dot [m/s] (Hunt–Crossley).
/// The exponent may be a plain double when it is not differentiated (pow(Jet, double) is far
/// cheaper than pow(Jet, Jet)).
template <class T, class N = T>
T CalcPadForce(const T& k, const N& n, const T& alpha, const T& delta, const T& delta_dot) {
  using std::pow;
  using std::max;
  if (!(delta > T(0.0))) return T(0.0);
  T f = k * pow(delta, n) * (T(1.0) + T(1.5) * alpha * delta_dot);
  return f > T(0.0) ? f : T(0.0);
}

/// Friction force opposing the carriage velocity v.
template <class T>
T CalcFriction(const T& v, const T& F_c, const T& F_s, const T& v_s, const T& v_eps) {
  using std::exp;
  using std::tanh;
  const T ratio = v / v_s;
  return (F_c + (F_s - F_c) * exp(-ratio * ratio)) * tanh(v / v_eps);
}

/// The parameters the right-hand side needs, as scalars of type T (Ceres fits a subset of them).
template <class T>
struct FingerRhsParams {
  T R, L, k_t, J, lead, m_carriage, c, F_c, F_s, v_s, v_eps, k_f, c_f, m_tip;
  static FingerRhsParams FromParams(const FingerParams& p) {
    return {T(p.R_ohm), T(p.L_H), T(p.k_t_Nm_per_A), T(p.J_kgm2), T(p.lead_m), T(p.m_carriage_kg),
            T(p.c_N_s_per_m), T(p.F_c_N), T(p.F_s_N), T(p.v_s_m_per_s), T(p.v_eps_m_per_s),
            T(p.k_f_N_per_m), T(p.c_f_N_s_per_m), T(p.m_tip_kg)};
  }
};

/// ds/dt for state s (see the header comment), voltage u and external tip force F_ext.
template <class T>
void CalcFingerDerivatives(const FingerRhsParams<T>& p, const T* s, const T& u, const T& F_ext, T* ds) {
  const T r = p.lead / T(2.0 * M_PI);
  const T M = p.J / (r * r) + p.m_carriage;
  const T omega = s[kV] / r;
  const T F_beam = p.k_f * (s[kX] - s[kY]) + p.c_f * (s[kV] - s[kW]);
  ds[kI] = (u - p.R * s[kI] - p.k_t * omega) / p.L;
  ds[kX] = s[kV];
  ds[kV] = ((p.k_t / r) * s[kI] - p.c * s[kV] - CalcFriction(s[kV], p.F_c, p.F_s, p.v_s, p.v_eps) - F_beam) / M;
  ds[kY] = s[kW];
  ds[kW] = (F_beam - F_ext) / p.m_tip;
}

/// Pad force when the fingertip presses against a rigid obstacle face at wall [m] (an object held
/// still, or the approach-until-contact stop): the pad is compressed by δ = y − wall while the
/// tip is past the face, at rate δ̇ = w. This is the F_ext of CalcFingerDerivatives.
template <class T, class N = T>
T CalcPadWallForce(const T& k, const N& n, const T& alpha, const T& y, const T& w, const T& wall) {
  return CalcPadForce<T, N>(k, n, alpha, T(y - wall), w);
}

/// The parameter combinations of CalcFingerDerivatives, computed once per parameter set: they are
/// constant along a simulation, and with ceres::Jet the divisions are the costly operations.
template <class T>
struct FingerRhsConstants {
  T R, inv_L, K, inv_M, c, F_c, dF_s, inv_v_s, inv_v_eps, k_f, c_f, inv_m_tip;
  bool stribeck = true;  ///< false when F_s == F_c (the exp term vanishes)
  static FingerRhsConstants From(const FingerRhsParams<T>& p) {
    FingerRhsConstants q;
    const T r = p.lead / T(2.0 * M_PI);
    q.R = p.R;
    q.inv_L = T(1.0) / p.L;
    q.K = p.k_t / r;
    q.inv_M = T(1.0) / (p.J / (r * r) + p.m_carriage);
    q.c = p.c;
    q.F_c = p.F_c;
    q.dF_s = p.F_s - p.F_c;
    q.stribeck = !(p.F_s == p.F_c);
    q.inv_v_s = T(1.0) / p.v_s;
    q.inv_v_eps = T(1.0) / p.v_eps;
    q.k_f = p.k_f;
    q.c_f = p.c_f;
    q.inv_m_tip = T(1.0) / p.m_tip;
    return q;
  }
};

/// The same equations as CalcFingerDerivatives(FingerRhsParams...), on precomputed constants.
template <class T>
void CalcFingerDerivatives(const FingerRhsConstants<T>& q, const T* s, const T& u, const T& F_ext, T* ds) {
  using std::exp;
  using std::tanh;
  const T F_beam = q.k_f * (s[kX] - s[kY]) + q.c_f * (s[kV] - s[kW]);
  T F_fric = q.F_c;
  if (q.stribeck) {
    const T ratio = s[kV] * q.inv_v_s;
    F_fric += q.dF_s * exp(-ratio * ratio);
  }
  F_fric *= tanh(s[kV] * q.inv_v_eps);
  ds[kI] = (u - q.R * s[kI] - q.K * s[kV]) * q.inv_L;  // k_e ω = (k_t / r) v
  ds[kX] = s[kV];
  ds[kV] = (q.K * s[kI] - q.c * s[kV] - F_fric - F_beam) * q.inv_M;
  ds[kY] = s[kW];
  ds[kW] = (F_beam - F_ext) * q.inv_m_tip;
}

/// What the strain gauge reads [N]: the beam's elastic force k_f (x − y).
template <class T>
T CalcGaugeForce(const FingerRhsParams<T>& p, const T* s) {
  return p.k_f * (s[kX] - s[kY]);
}

}  // namespace graspkit::models
