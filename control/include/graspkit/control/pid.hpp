#pragma once
// Discrete PID at a fixed controller period (thesis §6.2.3: "PID controller ... The period was
// 0.01 sec"). Written by hand because the form matters for the grasp: the derivative acts on the
// measurement (no derivative kick when the set-point jumps at a phase switch, e.g. 0.16 N → 1.6 N)
// and is low-pass filtered; the integrator is clamped (conditional integration) while the output
// saturates, so it does not wind up during a long saturated approach.
//
//   e_k = r_k − y_k
//   P_k = kp e_k
//   I_k = I_{k−1} + ki T e_k          (skipped when the output is saturated and e_k pushes further)
//   D_k = a D_{k−1} − kd (1 − a) (y_k − y_{k−1}) / T,   a = τ_d / (τ_d + T)
//   u_k = clamp(P_k + I_k + D_k, −u_max, u_max)
namespace graspkit::control {

struct PidGains {
  double kp = 0.0;  ///< proportional gain [output unit / error unit]
  double ki = 0.0;  ///< integral gain [output unit / (error unit · s)]
  double kd = 0.0;  ///< derivative gain [output unit · s / error unit]
  bool operator==(const PidGains&) const = default;
};

class Pid {
 public:
  /// period_s > 0; u_max > 0 is the symmetric output limit; tau_d_s the derivative filter
  /// time constant (0 = unfiltered difference).
  Pid(PidGains gains, double period_s, double u_max, double tau_d_s = 0.0);

  /// One controller tick: returns the saturated output for set-point r and measurement y.
  double Update(double r, double y);
  /// Forget the integrator and the derivative memory (a fresh phase).
  void Reset();
  /// Bumpless transfer: choose the integrator so the next output with the same P and D parts
  /// equals `u` (used when a finger changes law but should not jump).
  void SetIntegrator(double i) { integrator_ = i; }
  double integrator() const { return integrator_; }
  double last_output() const { return last_u_; }
  const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
  double period_s_, u_max_, a_;
  double integrator_ = 0.0;
  double d_state_ = 0.0;
  double last_y_ = 0.0;
  bool has_last_ = false;
  double last_u_ = 0.0;
};

}  // namespace graspkit::control
