#include "graspkit/models/finger_sim.hpp"

namespace graspkit::models {

FingerTrajectory SimulateFinger(const FingerParams& params, const std::vector<double>& u_V, double dt_s,
                                const std::array<double, kFingerStateSize>& s0, double wall_m, int substeps) {
  const auto p = FingerRhsParams<double>::FromParams(params);
  const auto q = FingerRhsConstants<double>::From(p);
  FingerContact<double> c;
  c.enabled = std::isfinite(wall_m);
  c.k = params.pad.k_N_per_m_n;
  c.n = params.pad.n;
  c.alpha = params.pad.alpha_s_per_m;
  c.wall = c.enabled ? wall_m : 0.0;
  FingerTrajectory out;
  out.x_m.reserve(u_V.size());
  out.f_N.reserve(u_V.size());
  out.state.reserve(u_V.size());
  std::array<double, kFingerStateSize> s = s0;
  for (std::size_t k = 0; k < u_V.size(); ++k) {
    out.x_m.push_back(s[kX]);
    out.f_N.push_back(CalcGaugeForce(p, s.data()));
    out.state.push_back(s);
    if (k + 1 < u_V.size()) AdvanceFinger(q, c, u_V[k], dt_s, substeps, s.data());
  }
  return out;
}

}  // namespace graspkit::models
