#pragma once
// Bit-reproducible random numbers for the generators: std::mt19937_64 (its output sequence is
// fixed by the C++ standard) with the distribution mappings written here, because
// std::uniform_real_distribution / std::normal_distribution differ across standard libraries.
#include <cmath>
#include <cstdint>
#include <random>

namespace graspkit::models {

/// SplitMix64 finaliser: derives well-mixed, independent seeds from (seed, stream ids), so that
/// every subject and trial has its own stream and trials can be generated in any order/thread.
inline std::uint64_t MixSeed(std::uint64_t seed, std::uint64_t a = 0, std::uint64_t b = 0) {
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(mix(seed) ^ a) ^ (b * 0xd6e8feb86659fd93ULL));
}

class SeededRng {
 public:
  explicit SeededRng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t Bits() { return engine_(); }
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal by the Box–Muller transform (both values of a pair are used).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = Uniform();
    while (u1 <= 0.0) u1 = Uniform();
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * 3.14159265358979323846 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }
  double Normal(double mean, double sd) { return mean + sd * Normal(); }
  /// Normal truncated to [lo, hi] by rejection (falls back to clamping after 64 tries).
  double TruncNormal(double mean, double sd, double lo, double hi) {
    for (int i = 0; i < 64; ++i) {
      const double v = Normal(mean, sd);
      if (v >= lo && v <= hi) return v;
    }
    return std::fmin(hi, std::fmax(lo, mean));
  }
  bool Bernoulli(double p) { return Uniform() < p; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace graspkit::models
