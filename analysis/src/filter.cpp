#include "graspkit/analysis/filter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>
#include <numbers>
#include <utility>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::analysis {

std::vector<Biquad> DesignButterworthLowpass(int order, double cutoff_hz, double rate_hz,
                                             const std::string& source) {
  if (!(rate_hz > 0) || !std::isfinite(rate_hz))
    throw InputError(source, 0, "rate_hz", "sampling rate must be a positive number, got " + FormatNumber(rate_hz));
  const double nyquist = rate_hz / 2;
  if (!(cutoff_hz > 0) || !(cutoff_hz < nyquist))
    throw InputError(source, 0, "lowpass_hz",
                     "cut-off " + FormatNumber(cutoff_hz) + " Hz must be above 0 and below the Nyquist frequency " +
                         FormatNumber(nyquist) + " Hz (half of rate_hz " + FormatNumber(rate_hz) + ")");
  if (order < 1 || order > 12)
    throw InputError(source, 0, "lowpass_order", "Butterworth order must be 1..12, got " + std::to_string(order));

  // Pre-warped analog cut-off for the bilinear map s = 2·fs·(z−1)/(z+1).
  const double fs2 = 2 * rate_hz;
  const double wa = fs2 * std::tan(std::numbers::pi * cutoff_hz / rate_hz);
  std::vector<Biquad> sos;
  // Analog poles wa·exp(jπ(2k+n+1)/(2n)), k = 0..n−1, in the left half-plane; take the upper
  // half of each conjugate pair, plus the real pole −wa when n is odd.
  for (int k = 0; k < order / 2; ++k) {
    const double theta = std::numbers::pi * (2.0 * k + order + 1) / (2.0 * order);
    const std::complex<double> p = wa * std::polar(1.0, theta);
    const std::complex<double> z = (1.0 + p / fs2) / (1.0 - p / fs2);
    Biquad q;
    q.a1 = -2 * z.real();
    q.a2 = std::norm(z);
    const double g = (1 + q.a1 + q.a2) / 4;  // both zeros at z = −1; unit gain at z = 1
    q.b0 = g;
    q.b1 = 2 * g;
    q.b2 = g;
    sos.push_back(q);
  }
  if (order % 2 == 1) {
    const double z = (1.0 - wa / fs2) / (1.0 + wa / fs2);
    Biquad q;
    q.a1 = -z;
    const double g = (1 - z) / 2;
    q.b0 = g;
    q.b1 = g;
    sos.push_back(q);
  }
  return sos;
}

std::size_t FiltFiltPadLength(const std::vector<Biquad>& sos, std::size_t n) {
  std::size_t first_order = 0;
  for (const auto& q : sos) first_order += (q.b2 == 0 && q.a2 == 0) ? 1 : 0;
  const std::size_t pad = 3 * (2 * sos.size() + 1 - std::min<std::size_t>(first_order, 1));
  return n == 0 ? 0 : std::min(pad, n - 1);
}

namespace {

// Transposed direct form II through the cascade, in place. zi per section: the steady state for a
// constant input equal to x[0] (sections have unit DC gain, so every section sees x[0]).
void SosFilterInPlace(const std::vector<Biquad>& sos, std::vector<double>& x) {
  if (x.empty()) return;
  const double x0 = x[0];
  for (const auto& q : sos) {
    // Steady state of z1, z2 for x = y = x0.
    double z2 = (q.b2 - q.a2) * x0;
    double z1 = (q.b1 - q.a1) * x0 + z2;
    for (double& v : x) {
      const double in = v;
      const double out = q.b0 * in + z1;
      z1 = q.b1 * in - q.a1 * out + z2;
      z2 = q.b2 * in - q.a2 * out;
      v = out;
    }
  }
}

}  // namespace

std::vector<double> FiltFilt(const std::vector<Biquad>& sos, std::span<const double> x) {
  const std::size_t n = x.size();
  if (n < 2) return {x.begin(), x.end()};
  const std::size_t pad = FiltFiltPadLength(sos, n);
  // Odd extension 2·x[0] − x[pad..1] and 2·x[n−1] − x[n−2..n−1−pad]: keeps value and slope
  // continuous at the edges so the filter does not ring there.
  std::vector<double> ext;
  ext.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) ext.push_back(2 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) ext.push_back(2 * x[n - 1] - x[n - 1 - i]);
  SosFilterInPlace(sos, ext);
  std::reverse(ext.begin(), ext.end());
  SosFilterInPlace(sos, ext);
  std::reverse(ext.begin(), ext.end());
  return {ext.begin() + static_cast<std::ptrdiff_t>(pad), ext.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

double FiltFiltNoiseGainUncached(const std::vector<Biquad>& sos);

double FiltFiltNoiseGain(const std::vector<Biquad>& sos) {
  // Every trial of a study uses the same design: remember the last few (thread-safe).
  static std::mutex mu;
  static std::vector<std::pair<std::vector<double>, double>> cache;
  std::vector<double> key;
  for (const auto& q : sos) key.insert(key.end(), {q.b0, q.b1, q.b2, q.a1, q.a2});
  {
    std::lock_guard<std::mutex> lock(mu);
    for (const auto& [k, g] : cache)
      if (k == key) return g;
  }
  const double g = FiltFiltNoiseGainUncached(sos);
  std::lock_guard<std::mutex> lock(mu);
  if (cache.size() >= 16) cache.erase(cache.begin());
  cache.emplace_back(std::move(key), g);
  return g;
}

double FiltFiltNoiseGainUncached(const std::vector<Biquad>& sos) {
  // Var of the output for unit white input = (1/π)∫₀^π |H(e^{jω})|⁴ dω (forward-backward
  // squares the magnitude). Midpoint rule on a grid fine enough to resolve the pass band.
  double wc = std::numbers::pi;  // estimate of the -3 dB frequency to size the grid
  for (const auto& q : sos) {
    // For a unit-DC Butterworth section the pass band scales with (1 − pole radius); a coarse,
    // safe bound for the grid size only.
    wc = std::min(wc, std::max(1e-6, 1.0 - std::sqrt(std::max(q.a2, std::abs(q.a1) / 2))));
  }
  const std::size_t n = std::clamp<std::size_t>(static_cast<std::size_t>(400 / wc), 1024, std::size_t{1} << 20);
  double sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double w = std::numbers::pi * (static_cast<double>(k) + 0.5) / static_cast<double>(n);
    const std::complex<double> z1 = std::polar(1.0, -w), z2 = z1 * z1;
    double mag2 = 1;
    for (const auto& q : sos) mag2 *= std::norm((q.b0 + q.b1 * z1 + q.b2 * z2) / (1.0 + q.a1 * z1 + q.a2 * z2));
    sum += mag2 * mag2;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace graspkit::analysis
