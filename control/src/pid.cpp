#include "graspkit/control/pid.hpp"

#include <algorithm>
#include <cassert>

namespace graspkit::control {

Pid::Pid(PidGains gains, double period_s, double u_max, double tau_d_s)
    : gains_(gains), period_s_(period_s), u_max_(u_max), a_(tau_d_s / (tau_d_s + period_s)) {
  assert(period_s > 0.0 && u_max > 0.0 && tau_d_s >= 0.0);
}

void Pid::Reset() {
  integrator_ = 0.0;
  d_state_ = 0.0;
  has_last_ = false;
  last_u_ = 0.0;
}

double Pid::Update(double r, double y) {
  const double e = r - y;
  const double p = gains_.kp * e;
  // Derivative on the measurement, first-order filtered; the first tick after a reset has no
  // previous measurement and contributes nothing (no kick).
  if (has_last_) d_state_ = a_ * d_state_ - gains_.kd * (1.0 - a_) * (y - last_y_) / period_s_;
  last_y_ = y;
  has_last_ = true;
  const double candidate_i = integrator_ + gains_.ki * period_s_ * e;
  const double u_free = p + candidate_i + d_state_;
  // Conditional integration: keep the new integral only if it does not drive a saturated output
  // further into saturation.
  const bool saturated_high = u_free > u_max_ && e > 0.0;
  const bool saturated_low = u_free < -u_max_ && e < 0.0;
  if (!saturated_high && !saturated_low) integrator_ = candidate_i;
  last_u_ = std::clamp(p + integrator_ + d_state_, -u_max_, u_max_);
  return last_u_;
}

}  // namespace graspkit::control
