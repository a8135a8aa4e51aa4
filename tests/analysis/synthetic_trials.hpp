#pragma once
// A documented ground-truth model of contact-force trials (thesis §5.3, Fig. 5.8–5.11), used by
// the force-analysis tests and bench independently of the dataset generator (datasets/).
//
// Model per trial (seeded, portable: mt19937_64 + Box–Muller, no std distributions):
//  * first contact t1 ~ U(0.8, 1.5) s; case: 40 % index first, 30 % thumb first, 30 % both;
//    lag t2 − t1 ~ U(0, 3 ms) for both, U(Tr + 30 ms, 250 ms) otherwise (FORMATS.md keeps true
//    lags away from the 10 ms label boundary; a pattern is a property of the force after its
//    contact transient Tr, so the other finger arrives at least 30 ms after that).
//  * a touching finger's force starts like a soft pad, F = Fc·(s/Tr)^1.5 for s = t − t_c < Tr,
//    Fc ~ U(0.08, 0.2) N (Fig. 5.10), Tr ~ U(20, 50) ms; then
//      pattern I  : F = Fc + r·(s − Tr), r ~ U(1.5, 3) N/s (rising until the other finger);
//      pattern III: F = Fc − d·(s − Tr) + A·sin(2π f (s − Tr)), d ~ U(0, 0.3) N/s,
//                   A ~ U(3, 10) mN, f ~ U(3, 8) Hz (flat / oscillating).
//    Index first → I with p = 0.7, thumb first → III with p = 0.7 (the thesis's tendency);
//    both → II (both rise together).
//  * after t2 both forces rise to a grip G ~ U(1.5, 3) N as u^1.5, u = (t − t2)/Tg, Tg ~ U(0.3, 0.6) s.
//  * the load-cell sum is the object weight W = 2.256 N (230 g) split over three cells, minus a
//    lift that starts at t2 + U(0.1, 0.3) s and reaches W as u^1.5 after T_l ~ U(0.15, 0.4) s; t_u
//    is that instant; after it the sum is 0.
//  * white noise σ = 8 mN per finger gauge, 20 mN per load cell, times noise_scale; finger
//    offsets ~ U(−50, 50) mN (the baseline removes them).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "graspkit/analysis/study_io.hpp"

namespace graspkit::synth {

struct SyntheticTruth {
  std::string first_finger, pattern;
  double t_index_s = 0, t_thumb_s = 0, t_liftoff_s = 0, first_force_mean_N = 0;
};

struct SyntheticTrial {
  analysis::ForceLog log;
  SyntheticTruth truth;
};

class PortableRng {
 public:
  explicit PortableRng(std::uint64_t seed) : g_(seed) {}
  double Uniform() { return (static_cast<double>(g_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  double Uniform(double a, double b) { return a + (b - a) * Uniform(); }
  double Normal() {
    const double u1 = Uniform(), u2 = Uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 g_;
};

inline SyntheticTrial MakeSyntheticTrial(std::uint64_t seed, double noise_scale = 1.0, double rate_hz = 200.0,
                                         double duration_s = 4.0) {
  PortableRng rng(seed * 7919 + 17);
  SyntheticTrial st;
  auto& tr = st.truth;
  const double t1 = rng.Uniform(0.8, 1.5);
  const double c = rng.Uniform();
  const bool both = c >= 0.7;
  const bool index_first = c < 0.4;
  const double trise = rng.Uniform(0.02, 0.05);
  const double lag = both ? rng.Uniform(0.0, 0.003) : rng.Uniform(trise + 0.03, 0.25);
  const double t2 = t1 + lag;
  if (both) {
    tr.first_finger = "both";
    tr.pattern = "II";
  } else {
    tr.first_finger = index_first ? "index" : "thumb";
    const bool rising = index_first ? rng.Uniform() < 0.7 : rng.Uniform() < 0.3;
    tr.pattern = rising ? "I" : "III";
  }
  const bool idx_leads = both ? rng.Uniform() < 0.5 : index_first;
  tr.t_index_s = idx_leads ? t1 : t2;
  tr.t_thumb_s = idx_leads ? t2 : t1;
  const double fc = rng.Uniform(0.08, 0.2);
  const double r = rng.Uniform(1.5, 3.0), d = rng.Uniform(0.0, 0.3), amp = rng.Uniform(0.003, 0.01),
               fo = rng.Uniform(3, 8);
  const double grip = rng.Uniform(1.5, 3.0), tg = rng.Uniform(0.3, 0.6);
  const double lift_start = t2 + rng.Uniform(0.1, 0.3), tl = rng.Uniform(0.15, 0.4);
  tr.t_liftoff_s = lift_start + tl;
  const double weight = 0.230 * 9.80665;
  const double share[3] = {0.3, 0.33, 0.37};
  const double off_i = rng.Uniform(-0.05, 0.05), off_t = rng.Uniform(-0.05, 0.05);

  auto first_phase = [&](double s) {  // s = t − t1 ≥ 0, force of the first finger before t2
    if (s < trise) return fc * std::pow(s / trise, 1.5);
    const double q = s - trise;
    if (tr.pattern == "I") return fc + r * q;
    return fc - d * q + amp * std::sin(2 * std::numbers::pi * fo * q);
  };
  auto grip_rise = [&](double s) { return s >= tg ? 1.0 : std::pow(s / tg, 1.5); };
  const double f1_at_t2 = both ? 0.0 : first_phase(lag);
  auto first_force = [&](double t) {
    if (t < t1) return 0.0;
    if (both) return grip * grip_rise(t - t1);
    if (t < t2) return first_phase(t - t1);
    return f1_at_t2 + (grip - f1_at_t2) * grip_rise(t - t2);
  };
  auto second_force = [&](double t) { return t < t2 ? 0.0 : grip * grip_rise(t - t2); };

  auto& log = st.log;
  log.file = "synthetic-" + std::to_string(seed) + "/forces.csv";
  log.rate_hz = rate_hz;
  const std::size_t n = static_cast<std::size_t>(duration_s * rate_hz);
  log.table_N.assign(3, {});
  double sum_f = 0;
  std::size_t cnt = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    const double ff = first_force(t), sf = both ? (t < t2 ? 0.0 : grip * grip_rise(t - t2)) : second_force(t);
    const double fi = idx_leads ? ff : sf, fth = idx_leads ? sf : ff;
    if (!both && t >= t1 && t < t2) {
      sum_f += ff;
      ++cnt;
    }
    log.t_s.push_back(t);
    log.index_N.push_back(fi + off_i + 0.008 * noise_scale * rng.Normal());
    log.thumb_N.push_back(fth + off_t + 0.008 * noise_scale * rng.Normal());
    const double u = t <= lift_start ? 0.0 : std::min(1.0, (t - lift_start) / tl);
    const double load = t >= tr.t_liftoff_s ? 0.0 : weight * (1 - std::pow(u, 1.5));
    for (int cell = 0; cell < 3; ++cell)
      log.table_N[static_cast<std::size_t>(cell)].push_back(share[cell] * load + 0.02 * noise_scale * rng.Normal());
  }
  tr.first_force_mean_N = cnt ? sum_f / static_cast<double>(cnt) : 0.0;
  return st;
}

inline analysis::ForcesSpec SyntheticSpec(double rate_hz = 200.0) {
  analysis::ForcesSpec s;
  s.rate_hz = rate_hz;
  s.index.column = "index_N";
  s.thumb.column = "thumb_N";
  for (int i = 1; i <= 3; ++i) s.table.push_back({"load" + std::to_string(i) + "_N"});
  return s;
}

}  // namespace graspkit::synth

#include <filesystem>
#include <fstream>

namespace graspkit::synth {

/// Writes `count` model trials as a study folder per FORMATS.md (study.yaml, <trial>/trial.yaml,
/// forces.csv); subjects S1..S<subjects>, condition speed fast/slow alternating. Returns truths
/// in trial-id order.
inline std::vector<SyntheticTruth> WriteSyntheticStudy(const std::filesystem::path& dir, int count,
                                                       double noise_scale = 1.0, std::uint64_t seed0 = 1,
                                                       int subjects = 3, double duration_s = 4.0) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  {
    std::ofstream y(dir / "study.yaml");
    y << "format: grasp-study/1\nname: synthetic\nexperiment: contact_force\n"
         "object: {mass_g: 230, width_mm: 55, height_mm: 100}\n"
         "forces:\n  rate_hz: 200\n  columns: {time: t_s, index: index_N, thumb: thumb_N, "
         "table: [load1_N, load2_N, load3_N]}\n  lowpass_hz: 10\n";
  }
  std::vector<SyntheticTruth> truths;
  char id[32];
  for (int k = 0; k < count; ++k) {
    std::snprintf(id, sizeof id, "t%04d", k);
    const fs::path td = dir / id;
    fs::create_directories(td);
    const auto st = MakeSyntheticTrial(seed0 + static_cast<std::uint64_t>(k), noise_scale, 200.0, duration_s);
    {
      std::ofstream y(td / "trial.yaml");
      y << "format: grasp-trial/1\nsubject: S" << (k % subjects) + 1 << "\ncondition: {speed: "
        << ((k / subjects) % 2 ? "slow" : "fast") << "}\n";
    }
    std::string csv = "t_s,index_N,thumb_N,load1_N,load2_N,load3_N\n";
    char buf[160];
    for (std::size_t i = 0; i < st.log.t_s.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.4f,%.5f,%.5f,%.5f,%.5f,%.5f\n", st.log.t_s[i], st.log.index_N[i],
                    st.log.thumb_N[i], st.log.table_N[0][i], st.log.table_N[1][i], st.log.table_N[2][i]);
      csv += buf;
    }
    std::ofstream(td / "forces.csv") << csv;
    truths.push_back(st.truth);
  }
  return truths;
}

}  // namespace graspkit::synth
