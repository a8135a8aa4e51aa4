#include "graspkit/models/finger.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace graspkit::models {

namespace {
// Stiffness falls and damping rises from bare acrylic to the gel sack (thesis Fig. 6.4: the
// gel sack gave the smallest impact peak, bare acrylic the largest).
// (A function-local table: PadNames() may be called from other files' static initializers.)
const std::vector<PadParams>& Pads() {
  static const std::vector<PadParams> pads = {
      {"acrylic", 2.0e6, 1.5, 0.2}, {"rubber", 2.0e5, 1.5, 0.6}, {"gel", 2.0e4, 1.5, 2.0}};
  return pads;
}
}  // namespace

const NameList& PadNames() {
  static const NameList names = NamesOf(Pads(), [](const PadParams& p) { return p.material; });
  return names;
}

PadParams PadByName(const std::string& material) {
  for (const auto& p : Pads())
    if (p.material == material) return p;
  throw std::invalid_argument("unknown pad material '" + material + "' (expected " +
                              JoinNames(PadNames(), ", ", " or ") + ")");
}

double FingerParams::FreeSpeed_m_per_s(double u_V) const {
  // Steady state: i = (u − k ω)/R and (k/r) i = c v + F_c  ⇒  v = (k u / (R r) − F_c) / (c + k²/(R r²)).
  const double r = screw_r_m_per_rad();
  const double k = k_t_Nm_per_A;
  const double drive = k * std::abs(u_V) / (R_ohm * r);
  if (drive <= F_c_N) return 0.0;
  const double v = (drive - F_c_N) / (c_N_s_per_m + k * k / (R_ohm * r * r));
  return u_V >= 0 ? v : -v;
}

bool FingerParams::IsValid(std::string* why, std::string* field) const {
  struct Check {
    double v;
    const char* name;
    bool zero_ok;
  };
  const Check checks[] = {{R_ohm, "R_ohm", false},
                          {L_H, "L_H", false},
                          {k_t_Nm_per_A, "k_t_Nm_per_A", false},
                          {J_kgm2, "J_kgm2", false},
                          {lead_m, "lead_m", false},
                          {m_carriage_kg, "m_carriage_kg", true},
                          {c_N_s_per_m, "c_N_s_per_m", true},
                          {F_c_N, "F_c_N", true},
                          {F_s_N, "F_s_N", true},
                          {v_s_m_per_s, "v_s_m_per_s", false},
                          {v_eps_m_per_s, "v_eps_m_per_s", false},
                          {k_f_N_per_m, "k_f_N_per_m", false},
                          {c_f_N_s_per_m, "c_f_N_s_per_m", true},
                          {m_tip_kg, "m_tip_kg", false},
                          {pad.k_N_per_m_n, "pad.k_N_per_m_n", false},
                          {pad.n, "pad.n", false},
                          {pad.alpha_s_per_m, "pad.alpha_s_per_m", true}};
  for (const Check& c : checks) {
    if (std::isfinite(c.v) && (c.zero_ok ? c.v >= 0.0 : c.v > 0.0)) continue;
    if (why)
      *why = std::string(c.name) + (c.zero_ok ? ": must be finite and >= 0" : ": must be finite and > 0");
    if (field) *field = c.name;
    return false;
  }
  return true;
}

void FingerParams::Validate() const {
  std::string why;
  if (!IsValid(&why)) throw std::invalid_argument(why);
}

}  // namespace graspkit::models
