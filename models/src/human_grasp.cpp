// Human precision-grasp model: see human_grasp.hpp for the equations and the thesis sections.
#include "graspkit/models/human_grasp.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <Eigen/Dense>

namespace graspkit::models {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;
constexpr double kInf = std::numeric_limits<double>::infinity();

double Clamp01(double x) { return std::clamp(x, 0.0, 1.0); }
/// Minimum-jerk position profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (Flash & Hogan).
double MinJerk(double tau) {
  const double t = Clamp01(tau);
  return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
}
/// Aperture bump 64 τ³(1−τ)³: 1 at mid-reach, zero with zero velocity and acceleration at both
/// ends, so the digit lands along the surface normal at low speed.
double Bump(double tau) {
  const double t = Clamp01(tau);
  const double u = t * (1.0 - t);
  return 64.0 * u * u * u;
}

Vec3 Axis(const GraspPlan& p) { return {std::cos(p.axis_rad), std::sin(p.axis_rad), 0.0}; }
double DigitSign(int d) { return d == kIndex ? 1.0 : -1.0; }

Vec3 Transport(const GraspPlan& p, double t) {
  return p.transport_m * MinJerk((t - (p.t_first_contact_s - p.transport_lead_s)) / p.transport_duration_s);
}

/// The digit's planned path before it feels the object (no transport, no force loop).
Vec3 ReachPlan(const GraspPlan& p, const GraspObjectParams& o, int d, double t) {
  const Vec3 a = Axis(p);
  const double s = DigitSign(d);
  const Vec3 target = p.object_start_m + s * a * (o.radius_m - p.preload_depth_m) + Vec3(0, 0, o.grip_height_m);
  const Vec3 start = p.hand_start_m + s * a * 0.01;
  const double tau = (t - p.digit_start_s[d]) / p.reach_duration_s;
  return start + (target - start) * MinJerk(tau) + s * a * (p.aperture_bump_m * Bump(tau)) +
         Vec3(0, 0, p.lift_over_m * Bump(tau));
}

/// τ at which the reach plan crosses the object surface (bisection; the radial gap is monotone
/// on the final approach).
double CrossingFraction(const GraspPlan& p, const GraspObjectParams& o, int d) {
  GraspPlan q = p;
  q.digit_start_s[d] = 0.0;
  auto gap = [&](double tau) {
    const Vec3 x = ReachPlan(q, o, d, tau * q.reach_duration_s) - q.object_start_m;
    return std::hypot(x.x(), x.y()) - o.radius_m;
  };
  double lo = 0.6, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// 3×3 solve of the load-cell split: Σ L = N, Σ L x = M_y, Σ L y = −M_x.
std::array<double, 3> SplitLoads(const GraspObjectParams& o, double N, double Mx, double My) {
  static constexpr double kAngles[3] = {90.0, 210.0, 330.0};
  Eigen::Matrix3d A;
  for (int k = 0; k < 3; ++k) {
    const double th = kAngles[k] * kPi / 180.0;
    A(0, k) = 1.0;
    A(1, k) = o.load_cell_radius_m * std::cos(th);
    A(2, k) = o.load_cell_radius_m * std::sin(th);
  }
  Eigen::Vector3d L = A.partialPivLu().solve(Eigen::Vector3d(N, My, -Mx));
  // A centre of pressure outside the cells' triangle would tip the object: clamp and renormalise
  // so the cells never report tension.
  double sum = 0;
  for (int k = 0; k < 3; ++k) sum += (L[k] = std::max(0.0, L[k]));
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) out[k] = sum > 0 ? L[k] * N / sum : N / 3.0;
  return out;
}

}  // namespace

std::string ToString(FirstFinger f) {
  switch (f) {
    case FirstFinger::kIndex: return "index";
    case FirstFinger::kThumb: return "thumb";
    case FirstFinger::kBoth: return "both";
  }
  return "both";
}
std::string ToString(ContactPattern p) {
  switch (p) {
    case ContactPattern::kI: return "I";
    case ContactPattern::kII: return "II";
    case ContactPattern::kIII: return "III";
  }
  return "II";
}
std::string ToString(GraspSpeed s) {
  switch (s) {
    case GraspSpeed::kFast: return "fast";
    case GraspSpeed::kNatural: return "natural";
    case GraspSpeed::kSlow: return "slow";
  }
  return "natural";
}

SubjectProfile MakeSubjectProfile(int number, std::uint64_t seed) {
  SubjectProfile s;
  // Built with a char buffer: GCC 12 warns falsely (-Wrestrict, PR 105329) on "S" + to_string().
  char id[16];
  std::snprintf(id, sizeof id, "S%d", number);
  s.id = id;
  SeededRng rng(MixSeed(seed, 0x5u, static_cast<std::uint64_t>(number)));
  // Table 5.1 read as tendencies (video counts of 20 per cell; a "simultaneous" video count also
  // holds true lags shorter than a frame, so the true-simultaneity share is taken lower).
  // Columns: fast, natural, slow.
  switch (number) {
    case 1: s.p_both = {0.25, 0.18, 0.10}; s.p_index = {0.97, 0.90, 0.82}; break;
    case 2: s.p_both = {0.35, 0.30, 0.25}; s.p_index = {0.90, 0.80, 0.67}; break;
    case 3: s.p_both = {0.35, 0.20, 0.05}; s.p_index = {0.70, 0.45, 0.21}; break;
    case 4: s.p_both = {0.30, 0.22, 0.15}; s.p_index = {0.85, 0.80, 0.75}; break;
    case 5: s.p_both = {0.25, 0.18, 0.10}; s.p_index = {0.20, 0.15, 0.10}; break;  // thumb-first (Fig. 5.12)
    default: {
      const double pb = rng.Uniform(0.15, 0.35);
      s.p_both = {pb, 0.75 * pb, 0.45 * pb};
      const double pi = rng.Uniform(0.3, 0.95);
      s.p_index = {pi, 0.9 * pi, 0.8 * pi};
    }
  }
  s.lag_fraction = rng.Uniform(0.05, 0.09);
  s.p_pattern_I = number == 5 ? 0.5 : rng.Uniform(0.65, 0.9);
  s.hold_force_N = {rng.Uniform(0.12, 0.18), rng.Uniform(0.12, 0.19)};
  s.hold_sd_N = {rng.Uniform(0.012, 0.025), rng.Uniform(0.06, 0.09)};
  s.tremor_N = {rng.Uniform(0.006, 0.012), rng.Uniform(0.035, 0.055)};
  s.reach_fast_s = rng.Uniform(0.5, 0.6);
  s.reach_slow_s = rng.Uniform(0.9, 1.1);
  s.transport_fast_m = rng.Uniform(0.007, 0.011);
  s.transport_slow_m = rng.Uniform(0.002, 0.004);
  s.grasp_axis_deg = rng.Uniform(15, 35);
  return s;
}

GraspPlan SampleGraspPlan(const SubjectProfile& subject, const GraspCondition& condition,
                          const GraspObjectParams& object, SeededRng& rng) {
  GraspPlan p;
  const int si = condition.speed == GraspSpeed::kFast ? 0 : condition.speed == GraspSpeed::kNatural ? 1 : 2;
  const double w_fast = si == 0 ? 1.0 : si == 1 ? 0.5 : 0.0;
  auto by_speed = [&](double fast, double slow) { return w_fast * fast + (1 - w_fast) * slow; };

  double p_both = subject.p_both[si], p_index = subject.p_index[si];
  if (condition.designated == "index") p_both = 0.08, p_index = 0.94;
  if (condition.designated == "thumb") p_both = 0.08, p_index = 0.06;
  const double u = rng.Uniform();
  p.first_finger = u < p_both ? FirstFinger::kBoth : rng.Bernoulli(p_index) ? FirstFinger::kIndex : FirstFinger::kThumb;

  p.reach_duration_s = by_speed(subject.reach_fast_s, subject.reach_slow_s) * rng.Uniform(0.92, 1.08);
  if (p.first_finger == FirstFinger::kBoth) {
    p.lag_s = rng.Uniform(-0.001, 0.001);
  } else {
    // Lag ∝ reach duration (so simultaneity grows with speed, Table 5.1), log-normal spread,
    // kept ≥ 25 ms so that the true lag stays clear of the 10 ms rule after correction.
    const double mag = std::clamp(subject.lag_fraction * p.reach_duration_s * std::exp(0.5 * rng.Normal()), 0.025, 0.22);
    p.lag_s = p.first_finger == FirstFinger::kIndex ? mag : -mag;
  }
  double p_I = subject.p_pattern_I;
  if (condition.designated == "index") p_I = std::max(p_I, 0.85);
  p.pattern = p.first_finger == FirstFinger::kBoth   ? ContactPattern::kII
              : p.first_finger == FirstFinger::kThumb ? ContactPattern::kIII
              : rng.Bernoulli(p_I)                    ? ContactPattern::kI
                                                      : ContactPattern::kIII;
  // A pattern is only visible when the first-contact phase outlasts the touch transient
  // (~40 ms): a flat/oscillating phase needs a longer wait than a rising one.
  if (p.first_finger != FirstFinger::kBoth) {
    const double min_lag = p.pattern == ContactPattern::kIII ? 0.080 : 0.045;
    if (std::abs(p.lag_s) < min_lag) p.lag_s = std::copysign(min_lag + rng.Uniform(0, 0.02), p.lag_s);
  }

  p.object_start_m = Vec3(rng.Normal(0, 0.003), rng.Normal(0, 0.003), 0);
  p.axis_rad = (subject.grasp_axis_deg + rng.Normal(0, 4)) * kPi / 180.0;
  p.hand_start_m = p.object_start_m + Vec3(rng.Normal(0, 0.01), -0.2 + rng.Normal(0, 0.015), 0.04);
  p.aperture_bump_m = by_speed(0.032, 0.022) * rng.Uniform(0.85, 1.15);
  p.lift_over_m = rng.Uniform(0.015, 0.03);
  p.preload_depth_m = 0.0008;
  for (int d = 0; d < 2; ++d) {
    p.hold_force_N[d] = rng.TruncNormal(subject.hold_force_N[d], subject.hold_sd_N[d], 0.06, 0.4);
    p.tremor_N[d] = subject.tremor_N[d] * rng.Uniform(0.7, 1.3);
    p.tremor_phase[d] = rng.Uniform(0, 2 * kPi);
  }
  p.tremor_hz = rng.Uniform(8, 12);
  if (p.pattern == ContactPattern::kI) {
    // Pattern I: the first digit's force keeps rising until the other digit touches; the hold
    // level is lower so that the phase mean stays in the 0.1–0.2 N band of Fig. 5.10.
    const int d = p.first_finger == FirstFinger::kThumb ? kThumb : kIndex;
    const double f = p.hold_force_N[d];
    p.hold_force_N[d] = 0.85 * f;
    p.ramp_N_per_s = std::clamp(0.7 * f / std::abs(p.lag_s), 0.5, 5.0);
  }
  p.droop_N_per_s = rng.Uniform(0.1, 0.4);
  if (p.pattern == ContactPattern::kIII) {
    // The touch transient takes part of a short phase: hold a little above the wanted mean.
    const int d = p.first_finger == FirstFinger::kIndex ? kIndex : kThumb;
    p.hold_force_N[d] *= 1.15;
  }
  const double mg = object.mass_kg * kG;
  p.grip_force_N = std::max(0.8, rng.Uniform(1.5, 2.0) * mg / (2 * object.mu_finger));
  p.grip_rise_s = rng.Uniform(0.15, 0.3);

  // The arm keeps moving after the first touch (§5.2.2), towards the object from the first
  // digit's side and away from the subject; much less when the thumb touched first.
  const Vec3 a = Axis(p);
  const Vec3 perp(-a.y(), a.x(), 0);
  const double psi = rng.Uniform(10, 25) * kPi / 180.0;
  const double side = p.first_finger == FirstFinger::kThumb ? 1.0 : p.first_finger == FirstFinger::kIndex ? -1.0 : 0.0;
  const double share = p.first_finger == FirstFinger::kThumb ? 0.35 : p.first_finger == FirstFinger::kBoth ? 0.7 : 1.0;
  const double amount = by_speed(subject.transport_fast_m, subject.transport_slow_m) * share * rng.Uniform(0.7, 1.3);
  p.transport_m = amount * (perp * std::cos(psi) + side * a * std::sin(psi)).normalized();
  p.transport_duration_s = by_speed(0.3, 0.5) * rng.Uniform(0.85, 1.15);

  p.lift_delay_s = rng.Uniform(0.1, 0.25);
  p.lift_duration_s = by_speed(0.35, 0.7) * rng.Uniform(0.9, 1.1);
  p.lift_m = Vec3(rng.Normal(0, 0.002), -rng.Uniform(0.002, 0.006) * by_speed(1.5, 1.0), rng.Uniform(0.045, 0.055));

  // Digit start times: each plan must cross the surface at its wanted contact instant.
  p.reach_start_s = 0.25;
  const double tau_i = CrossingFraction(p, object, kIndex);
  const double tau_t = CrossingFraction(p, object, kThumb);
  const double t_first = p.reach_start_s + std::max(tau_i, tau_t) * p.reach_duration_s;
  const double t_ix = p.lag_s >= 0 ? t_first : t_first - p.lag_s;
  const double t_th = p.lag_s >= 0 ? t_first + p.lag_s : t_first;
  p.t_first_contact_s = std::min(t_ix, t_th);
  p.digit_start_s = {t_ix - tau_i * p.reach_duration_s, t_th - tau_t * p.reach_duration_s};
  const double t_end = std::max(t_ix, t_th) + 0.04 + p.lift_delay_s + p.lift_duration_s + p.hold_after_s;
  p.duration_s = std::ceil(t_end * 20.0) / 20.0;
  return p;
}

const GraspSample& GraspSimulation::At(double t) const {
  assert(!samples.empty());
  const auto k = static_cast<std::size_t>(std::clamp(std::floor(t / dt_s + 1e-6), 0.0, double(samples.size() - 1)));
  return samples[k];
}

GraspSimulation SimulateGrasp(const GraspObjectParams& o, const GraspPlan& p, const FingertipParams& h) {
  GraspSimulation sim;
  sim.plan = p;
  sim.object = o;
  sim.dt_s = h.dt_s;
  const double dt = h.dt_s;
  const std::size_t n = static_cast<std::size_t>(std::llround(p.duration_s / dt)) + 1;
  sim.samples.reserve(n);
  const Vec3 a = Axis(p);
  const double m = o.mass_kg, mg = m * kG;

  std::array<Vec3, 2> x, v, bristle, plan_prev, frozen, transport_at_felt;
  std::array<double, 2> u{0, 0}, delta_prev{-1, -1}, f_det{0, 0}, f_grip_start{0, 0}, t_det{kInf, kInf};
  std::array<bool, 2> touched{false, false}, felt{false, false};
  for (int d = 0; d < 2; ++d) {
    x[d] = plan_prev[d] = ReachPlan(p, o, d, 0.0);
    v[d] = bristle[d] = frozen[d] = transport_at_felt[d] = Vec3::Zero();
  }
  Vec3 P = p.object_start_m, V = Vec3::Zero();
  bool on_table = true;
  double t_both = kInf, t_lift0 = kInf, n_raw_prev = mg;
  GraspTruth& tr = sim.truth;

  auto lift = [&](double t) { return p.lift_m * MinJerk((t - t_lift0) / p.lift_duration_s); };
  auto first_reference = [&](int d, double t) {
    const double tt = t - t_det[d];
    if (p.pattern == ContactPattern::kIII) {
      // Held with physiological tremor and a slight decline: dF/dt ≤ 0 on average (pattern III).
      return p.hold_force_N[d] + p.tremor_N[d] * std::sin(2 * kPi * p.tremor_hz * tt + p.tremor_phase[d]) * (1 - std::exp(-tt / 0.02)) -
             p.droop_N_per_s * tt;
    }
    return f_det[d] + (p.hold_force_N[d] - f_det[d]) * (1 - std::exp(-tt / 0.03)) + p.ramp_N_per_s * tt;
  };

  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Vec3 P_k = P;  // object pose at t_k (before this step's update)
    GraspSample s;
    s.t_s = t;
    // --- plans
    std::array<Vec3, 2> plan, plan_dot;
    for (int d = 0; d < 2; ++d) {
      if (!felt[d]) {
        plan[d] = ReachPlan(p, o, d, t);
      } else {
        // The arm's transport carries a digit once it holds the object; a digit still on its
        // way keeps aiming at its contact point (digits are planned relative to the object).
        const Vec3 inward = -DigitSign(d) * a;
        plan[d] = frozen[d] + Transport(p, t) - transport_at_felt[d] + inward * u[d] + (std::isfinite(t_lift0) ? Vec3(lift(t)) : Vec3(Vec3::Zero()));
      }
      plan_dot[d] = k == 0 ? Vec3::Zero() : Vec3((plan[d] - plan_prev[d]) / dt);
      plan_prev[d] = plan[d];
    }
    // --- contacts (side of the cylinder; outward normal from its axis)
    std::array<Vec3, 2> f_on_digit{Vec3::Zero(), Vec3::Zero()};
    for (int d = 0; d < 2; ++d) {
      const Vec3 r = x[d] - P;
      const double rho = std::hypot(r.x(), r.y());
      const bool in_height = r.z() > 0.0 && r.z() < o.height_m;
      const double delta = in_height ? o.radius_m - rho : -1.0;
      if (delta > 0 && rho > 1e-9) {
        if (!touched[d]) {
          touched[d] = true;
          const double dp = std::min(delta_prev[d], 0.0);
          tr.t_contact_s[d] = t - dt * (delta / (delta - dp));
          t_det[d] = tr.t_contact_s[d] + h.neural_delay_s;
        }
        const Vec3 n_out(r.x() / rho, r.y() / rho, 0.0);
        const Vec3 v_rel = v[d] - V;
        const double delta_dot = -n_out.dot(v_rel);
        const double fn = std::max(0.0, h.pad_k * std::pow(delta, 1.5) * (1.0 + 1.5 * h.pad_alpha_s_per_m * delta_dot));
        // Elasto-plastic bristle: sticks like a spring, slips when |F_t| would exceed μ F_n.
        const Vec3 v_t = v_rel - n_out * n_out.dot(v_rel);
        bristle[d] += v_t * dt;
        bristle[d] -= n_out * n_out.dot(bristle[d]);
        Vec3 ft = h.bristle_N_per_m * bristle[d] + h.bristle_damping * v_t;
        const double limit = o.mu_finger * fn;
        if (ft.norm() > limit) {
          const double bn = bristle[d].norm();
          if (bn > 0) bristle[d] *= std::min(1.0, limit / (h.bristle_N_per_m * bn));
          ft = ft.norm() > 0 ? Vec3(ft * (limit / ft.norm())) : Vec3::Zero();
        }
        f_on_digit[d] = fn * n_out - ft;
        s.force_N[d] = fn;
        s.contact[d] = true;
      } else {
        bristle[d].setZero();
        if (touched[d]) tr.contact_lost = true;
      }
      delta_prev[d] = delta;
      s.force_on_object_N[d] = -f_on_digit[d];
      s.tip_m[d] = x[d];
    }
    // --- neural events: feeling contact freezes the reach and starts the force loop
    for (int d = 0; d < 2; ++d) {
      if (!felt[d] && t >= t_det[d]) {
        felt[d] = true;
        frozen[d] = ReachPlan(p, o, d, t);
        transport_at_felt[d] = Transport(p, t);
        f_det[d] = s.force_N[d];
      }
    }
    if (!std::isfinite(t_both) && felt[0] && felt[1]) {
      t_both = t;
      t_lift0 = t + p.lift_delay_s;
      for (int d = 0; d < 2; ++d) {
        const bool second = t_det[d] >= std::max(t_det[0], t_det[1]) && p.pattern != ContactPattern::kII;
        f_grip_start[d] = (second || p.pattern == ContactPattern::kII) ? s.force_N[d] : first_reference(d, t);
      }
    }
    for (int d = 0; d < 2; ++d) {
      if (!felt[d]) continue;
      double ref = std::isfinite(t_both)
                       ? f_grip_start[d] + (p.grip_force_N - f_grip_start[d]) * MinJerk((t - t_both) / p.grip_rise_s)
                       : first_reference(d, t);
      ref = std::max(ref, 0.04);  // never command letting go
      u[d] += dt * h.admittance_m_per_N_s * (ref - s.force_N[d]);
    }
    // --- fingertip dynamics (semi-implicit Euler)
    for (int d = 0; d < 2; ++d) {
      const Vec3 acc = (h.stiffness_N_per_m * (plan[d] - x[d]) + h.damping_N_s_per_m * (plan_dot[d] - v[d]) + f_on_digit[d]) / h.mass_kg;
      v[d] += dt * acc;
      x[d] += dt * v[d];
    }
    // --- object: table contact with Coulomb stick–slip, or free
    Vec3 F = s.force_on_object_N[0] + s.force_on_object_N[1] + Vec3(0, 0, -mg);
    const double n_raw = -F.z();
    double N = 0;
    if (on_table) {
      if (n_raw > 0) {
        N = n_raw;
        V.z() = 0;
        Eigen::Vector2d vh(V.x(), V.y()), fh(F.x(), F.y());
        const bool stuck = vh.norm() < 1e-12;
        if (stuck && fh.norm() <= o.mu_table_static * N) {
          vh.setZero();
        } else {
          const Eigen::Vector2d vt = vh + dt * fh / m;
          const double cap = o.mu_table_kinetic * N * dt / m;
          vh = vt.norm() <= cap ? Eigen::Vector2d::Zero() : Eigen::Vector2d(vt * (1 - cap / vt.norm()));
        }
        V.x() = vh.x();
        V.y() = vh.y();
        P += dt * V;
      } else {
        on_table = false;
        if (!std::isfinite(tr.t_liftoff_s)) tr.t_liftoff_s = t - dt * (n_raw / (n_raw - n_raw_prev));
      }
    }
    if (!on_table) {
      V += dt * F / m;
      P += dt * V;
      if (P.z() <= 0) {
        P.z() = 0;
        V.z() = 0;
        on_table = true;
      }
    }
    n_raw_prev = n_raw;
    // Sample k reports the state at t_k: object pose and table state before this step's update.
    s.object_m = P_k;
    s.on_table = N > 0;
    s.table_N = N;
    Vec3 M = Vec3::Zero();
    for (int d = 0; d < 2; ++d) M += (s.tip_m[d] - P_k).cross(s.force_on_object_N[d]);
    s.load_N = SplitLoads(o, N, M.x(), M.y());
    sim.samples.push_back(s);
  }

  // --- truth
  const double t_ix = tr.t_contact_s[kIndex], t_th = tr.t_contact_s[kThumb];
  if (std::isfinite(t_ix) && std::isfinite(t_th)) {
    const double lag = t_th - t_ix;
    tr.first_finger = std::abs(lag) <= 0.010 ? FirstFinger::kBoth : lag > 0 ? FirstFinger::kIndex : FirstFinger::kThumb;
    const double t1 = std::min(t_ix, t_th), t2 = std::max(t_ix, t_th);
    const int first = lag > 0 ? kIndex : kThumb;
    if (t2 - t1 > 0.003) {
      double sum = 0, sum2 = 0, st = 0, stt = 0, stf = 0, sh = 0;
      int cnt = 0;
      // Slope over the second half of the phase, after the touch transient (what tells pattern
      // I, rising, from III, flat/oscillating).
      const double th = 0.5 * (t1 + t2);
      int nh = 0;
      for (const auto& s : sim.samples) {
        if (s.t_s < t1 || s.t_s > t2) continue;
        const double f = s.force_N[first];
        sum += f, sum2 += f * f;
        ++cnt;
        if (s.t_s >= th) st += s.t_s, stt += s.t_s * s.t_s, stf += s.t_s * f, sh += f, ++nh;
      }
      if (cnt > 1) {
        tr.first_force_mean_N = sum / cnt;
        tr.first_force_sd_N = std::sqrt(std::max(0.0, sum2 / cnt - tr.first_force_mean_N * tr.first_force_mean_N));
        const double den = nh * stt - st * st;
        tr.first_force_slope_N_per_s = den > 0 ? (nh * stf - st * sh) / den : 0.0;
      }
    }
    auto horiz = [](const Vec3& a0, const Vec3& b0) { return std::hypot(a0.x() - b0.x(), a0.y() - b0.y()) * 1e3; };
    const Vec3 p0 = sim.At(t1).object_m, p2 = sim.At(t2).object_m;
    const Vec3 pl = std::isfinite(tr.t_liftoff_s) ? sim.At(tr.t_liftoff_s).object_m : sim.samples.back().object_m;
    tr.disp_first_mm = horiz(p2, p0);
    tr.disp_lift_mm = horiz(pl, p2);
    tr.disp_total_mm = horiz(pl, p0);
  }
  for (const auto& s : sim.samples) {
    tr.max_height_mm = std::max(tr.max_height_mm, s.object_m.z() * 1e3);
    for (int d = 0; d < 2; ++d) tr.peak_force_N[d] = std::max(tr.peak_force_N[d], s.force_N[d]);
  }
  return sim;
}

GraspSimulation GenerateGraspTrial(const SubjectProfile& subject, const GraspCondition& condition,
                                   const GraspObjectParams& object, SeededRng& rng, const FingertipParams& hand) {
  for (int attempt = 0; attempt < 16; ++attempt) {
    GraspPlan plan = SampleGraspPlan(subject, condition, object, rng);
    for (int iter = 0; iter < 4; ++iter) {
      GraspSimulation sim = SimulateGrasp(object, plan, hand);
      const auto& tr = sim.truth;
      if (!std::isfinite(tr.t_contact_s[0]) || !std::isfinite(tr.t_contact_s[1])) break;
      const double lag = tr.t_contact_s[kThumb] - tr.t_contact_s[kIndex];
      const bool want_both = plan.first_finger == FirstFinger::kBoth;
      const bool lag_ok = want_both ? std::abs(lag) <= 0.003
                                    : (plan.lag_s > 0 ? lag >= 0.020 : lag <= -0.020) && std::abs(lag - plan.lag_s) < 0.008;
      if (lag_ok) {
        const bool lifted = std::isfinite(tr.t_liftoff_s) && tr.max_height_mm > 30.0;
        if (lifted && !tr.contact_lost) return sim;
        break;
      }
      // Shift the later digit's reach by the timing error (the lag is nearly linear in it).
      const int later = plan.lag_s >= 0 ? kThumb : kIndex;
      const double err = plan.lag_s - lag;
      plan.digit_start_s[later] += later == kThumb ? err : -err;
    }
  }
  throw std::runtime_error("human grasp model: no valid trial after 16 attempts (model parameters out of range)");
}

// ---------------------------------------------------------------------------------------------
// §5.4 deformable cylinder

namespace {

struct Chain {
  Eigen::Vector2d base;
  double beta = 0;               ///< direction of the segment before joint 0
  std::array<double, 3> len{};
  std::array<double, 3> q0{};    ///< joint angles at the start
  double coupling = 0.5, passive = 0;  ///< q2 = q2_0 + coupling (q1 − q1_0) + passive (F − F0)
  double flex_sign = 1;          ///< +1: flexion turns counter-clockwise (index); −1 (thumb)
};

std::array<Eigen::Vector2d, 4> ChainPoints(const Chain& c, const std::array<double, 3>& q) {
  std::array<Eigen::Vector2d, 4> pts;
  pts[0] = c.base;
  double ang = c.beta;
  for (int j = 0; j < 3; ++j) {
    ang += q[j];
    pts[j + 1] = pts[j] + c.len[j] * Eigen::Vector2d(std::cos(ang), std::sin(ang));
  }
  return pts;
}

/// Builds a chain whose tip is at `tip` with absolute segment directions `dirs`.
Chain MakeChain(const Eigen::Vector2d& tip, const std::array<double, 3>& len, const std::array<double, 3>& dirs, double beta,
                double flex_sign) {
  Chain c;
  c.len = len;
  c.beta = beta;
  c.flex_sign = flex_sign;
  Eigen::Vector2d p = tip;
  for (int j = 2; j >= 0; --j) p -= len[j] * Eigen::Vector2d(std::cos(dirs[j]), std::sin(dirs[j]));
  c.base = p;
  c.q0 = {dirs[0] - beta, dirs[1] - dirs[0], dirs[2] - dirs[1]};
  return c;
}

/// Solves joints 0 and 1 (joint 2 coupled) so the tip reaches `target`; Newton from `q`.
std::array<double, 3> SolveChain(const Chain& c, const Eigen::Vector2d& target, double dF, std::array<double, 3> q) {
  auto joint2 = [&](double q1) { return c.q0[2] + c.coupling * (q1 - c.q0[1]) + c.passive * dF; };
  for (int it = 0; it < 30; ++it) {
    q[2] = joint2(q[1]);
    const Eigen::Vector2d err = target - ChainPoints(c, q)[3];
    if (err.norm() < 1e-12) break;
    Eigen::Matrix2d J;
    for (int j = 0; j < 2; ++j) {
      auto qp = q;
      qp[j] += 1e-7;
      qp[2] = joint2(qp[1]);
      J.col(j) = (ChainPoints(c, qp)[3] - ChainPoints(c, q)[3]) / 1e-7;
    }
    const Eigen::Vector2d dq = J.partialPivLu().solve(err);
    q[0] += dq.x();
    q[1] += dq.y();
  }
  q[2] = joint2(q[1]);
  return q;
}

double SegmentAngle(const std::array<Eigen::Vector2d, 4>& pts, int seg) {
  const Eigen::Vector2d d = pts[seg + 1] - pts[seg];
  return std::atan2(d.y(), d.x());
}

}  // namespace

FingerMotionPlan SampleFingerMotionPlan(const SubjectProfile& subject, bool vision, SeededRng& rng) {
  FingerMotionPlan p;
  // Subject's share of the squeeze made by the index (Fig. 5.17/5.18: clearly > 1/2; S2 ≈ 0.6).
  const int num = std::atoi(subject.id.c_str() + 1);
  SeededRng srng(MixSeed(0x77u, static_cast<std::uint64_t>(num)));
  const double base_ratio = num == 2 ? 0.62 : num == 1 ? 0.85 : num == 3 ? 0.9 : num == 4 ? 0.8 : num == 5 ? 0.75
                                                                                                      : srng.Uniform(0.65, 0.92);
  p.ratio_index = std::clamp(base_ratio + rng.Normal(0, vision ? 0.03 : 0.05), 0.55, 0.97);
  p.hold_force_N = rng.Uniform(0.2, 0.3);
  p.peak_force_N = rng.Uniform(1.8, 3.2);
  p.squeeze_s = rng.Uniform(0.7, 0.9);
  p.release_s = rng.Uniform(0.7, 0.9);
  p.top_s = rng.Uniform(0.2, 0.35);
  p.object_centre_m = Vec3(rng.Normal(0, 0.004), rng.Normal(0, 0.004), 0);
  p.yaw_rad = rng.Normal(0, 0.08);
  p.finger_plane_height_m = rng.Uniform(0.055, 0.065);
  const double sc = rng.Uniform(0.93, 1.07);  // hand size
  p.index_len_m = {0.045 * sc, 0.026 * sc, 0.020 * sc};
  p.thumb_len_m = {0.034 * sc, 0.028 * sc};
  // Distal joints: active coupling vs passive yielding, different per subject and trial (§5.4.2).
  p.dip_coupling = rng.Uniform(0.1, 0.7);
  p.dip_passive_rad_per_N = -rng.Uniform(0.02, 0.12);
  p.ip_coupling = rng.Uniform(0.0, 0.6);
  p.ip_passive_rad_per_N = -rng.Uniform(0.02, 0.12);
  p.index_stiffness_N_per_m = rng.Uniform(350, 450);
  p.thumb_stiffness_N_per_m = rng.Uniform(1000, 1500);
  return p;
}

const FingerMotionSample& FingerMotionSimulation::At(double t) const {
  const auto k = static_cast<std::size_t>(std::clamp(std::floor(t / dt_s + 1e-6), 0.0, double(samples.size() - 1)));
  return samples[k];
}

FingerMotionSimulation SimulateFingerMotion(const FingerMotionPlan& p, const DeformableCylinderParams& o, double dt) {
  FingerMotionSimulation sim;
  sim.plan = p;
  sim.dt_s = dt;
  constexpr double kStiff = 2.0e4, kStop = 2.0e4, kDamp = 2.0;
  const double c1 = o.preload_N / kStiff;
  // Cylinder force vs compression c: rigid up to the preload, then the 0.23 N/mm spring, then
  // the end stop after the 14 mm travel.
  auto cyl_force = [&](double c) {
    if (c <= 0) return 0.0;
    if (c < c1) return kStiff * c;
    double f = o.preload_N + o.stiffness_N_per_m * (c - c1);
    if (c - c1 > o.travel_m) f += kStop * (c - c1 - o.travel_m);
    return f;
  };
  const double Ki = p.index_stiffness_N_per_m, Kt = p.thumb_stiffness_N_per_m;
  const double Bi = 2 * 0.9 * std::sqrt(Ki * 0.0175), Bt = 2 * 0.9 * std::sqrt(Kt * 0.0175);
  const double mdig = 0.010 + o.mass_kg / 2;
  const double c_peak = c1 + (p.peak_force_N - o.preload_N) / o.stiffness_N_per_m;
  const double Ai = p.ratio_index * c_peak + (p.peak_force_N - p.hold_force_N) / Ki;
  const double At = (1 - p.ratio_index) * c_peak + (p.peak_force_N - p.hold_force_N) / Kt;
  const double w0 = o.width_m;
  const double c0 = p.hold_force_N / kStiff;
  double xi = w0 / 2 - c0 / 2, xt = -w0 / 2 + c0 / 2, vi = 0, vt = 0;
  const double pi0 = xi - p.hold_force_N / Ki, pt0 = xt + p.hold_force_N / Kt;
  const double T1 = p.t_hold_s, T2 = T1 + p.squeeze_s, T3 = T2 + p.top_s;
  auto squeeze = [&](double t) {
    if (t < T1) return 0.0;
    if (t < T2) return MinJerk((t - T1) / p.squeeze_s);
    if (t < T3) return 1.0;
    return 1.0 - MinJerk((t - T3) / p.release_s);
  };

  // Postures in the hand frame (x along the pinch axis, index at +x; y away from the wrist).
  const double d2r = kPi / 180.0;
  Chain index = MakeChain({xi, 0.0}, p.index_len_m, {95 * d2r, 140 * d2r, 185 * d2r}, 80 * d2r, 1.0);
  Chain thumb = MakeChain({xt, 0.0}, {0.040, p.thumb_len_m[0], p.thumb_len_m[1]}, {70 * d2r, 45 * d2r, 5 * d2r}, 80 * d2r, -1.0);
  index.coupling = p.dip_coupling;
  index.passive = p.dip_passive_rad_per_N;
  thumb.coupling = p.ip_coupling;
  thumb.passive = -p.ip_passive_rad_per_N;  // thumb flexion is clockwise: passive extension is +
  std::array<double, 3> qi = index.q0, qt = thumb.q0;
  const Eigen::Rotation2Dd R(p.yaw_rad);
  const Eigen::Vector2d off = p.object_centre_m.head<2>();
  auto to_world = [&](const Eigen::Vector2d& h) {
    const Eigen::Vector2d w = R * h + off;
    return Vec3(w.x(), w.y(), p.finger_plane_height_m);
  };

  const std::size_t n = static_cast<std::size_t>(std::llround(p.duration_s() / dt)) + 1;
  sim.samples.reserve(n);
  double pi_prev = pi0, pt_prev = pt0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double s = squeeze(t);
    const double pi = pi0 - Ai * s, pt = pt0 + At * s;
    const double pid = k ? (pi - pi_prev) / dt : 0.0, ptd = k ? (pt - pt_prev) / dt : 0.0;
    pi_prev = pi, pt_prev = pt;
    const double w = xi - xt;
    const double F = std::max(0.0, cyl_force(w0 - w) + kDamp * (vt - vi) * (w0 - w > 0 ? 1.0 : 0.0));

    FingerMotionSample smp;
    smp.t_s = t;
    smp.force_N = F;
    smp.width_m = w;
    const double dF = F - p.hold_force_N;
    qi = SolveChain(index, {xi, 0.0}, dF, qi);
    qt = SolveChain(thumb, {xt, 0.0}, dF, qt);
    const auto pts_i = ChainPoints(index, qi), pts_t = ChainPoints(thumb, qt);
    for (int j = 0; j < 4; ++j) smp.markers_m[j] = to_world(pts_i[j]);
    for (int j = 0; j < 3; ++j) smp.markers_m[4 + j] = to_world(pts_t[j + 1]);
    smp.theta_rad = {SegmentAngle(pts_i, 2), SegmentAngle(pts_i, 1), SegmentAngle(pts_i, 0), -SegmentAngle(pts_t, 1),
                     -SegmentAngle(pts_t, 2)};
    sim.samples.push_back(smp);

    // The cylinder pushes the index pad outwards (+x) and the thumb pad outwards (−x).
    const double ai = (Ki * (pi - xi) + Bi * (pid - vi) + F) / mdig;
    const double at = (Kt * (pt - xt) + Bt * (ptd - vt) - F) / mdig;
    vi += dt * ai, vt += dt * at;
    xi += dt * vi, xt += dt * vt;
  }

  auto& tr = sim.truth;
  std::size_t kp = 0;
  for (std::size_t k = 0; k < sim.samples.size(); ++k)
    if (sim.samples[k].force_N > sim.samples[kp].force_N) kp = k;
  const auto& s0 = sim.samples.front();
  const auto& sp = sim.samples[kp];
  const auto& se = sim.samples.back();
  tr.t_peak_s = sp.t_s;
  tr.peak_force_N = sp.force_N;
  tr.compression_mm = (w0 - sp.width_m) * 1e3;
  tr.index_tip_disp_mm = (sp.markers_m[3] - s0.markers_m[3]).norm() * 1e3;
  tr.thumb_tip_disp_mm = (sp.markers_m[6] - s0.markers_m[6]).norm() * 1e3;
  tr.ratio_index = tr.index_tip_disp_mm / (tr.index_tip_disp_mm + tr.thumb_tip_disp_mm);
  auto wrap = [](double a0) { return std::remainder(a0, 2 * kPi); };
  for (int j = 0; j < 5; ++j) {
    tr.theta_range_deg[j] = wrap(sp.theta_rad[j] - s0.theta_rad[j]) / d2r;
    tr.theta_release_deg[j] = wrap(se.theta_rad[j] - sp.theta_rad[j]) / d2r;
  }
  return sim;
}

}  // namespace graspkit::models
