// Butterworth design and zero-phase filtering against closed forms.
#include "graspkit/analysis/filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "graspkit/models/error.hpp"
#include "synthetic_trials.hpp"

namespace graspkit::analysis {
namespace {

std::complex<double> Response(const std::vector<Biquad>& sos, double f_hz, double fs) {
  const auto z1 = std::polar(1.0, -2 * std::numbers::pi * f_hz / fs), z2 = z1 * z1;
  std::complex<double> h = 1;
  for (const auto& q : sos) h *= (q.b0 + q.b1 * z1 + q.b2 * z2) / (1.0 + q.a1 * z1 + q.a2 * z2);
  return h;
}

TEST(Butterworth, SecondOrderMatchesBilinearClosedForm) {
  // Textbook bilinear 2nd-order Butterworth: K = tan(π fc/fs), norm = 1/(1 + √2K + K²).
  const double fs = 200, fc = 10, K = std::tan(std::numbers::pi * fc / fs);
  const double norm = 1 / (1 + std::sqrt(2.0) * K + K * K);
  const auto sos = DesignButterworthLowpass(2, fc, fs);
  ASSERT_EQ(sos.size(), 1u);
  EXPECT_NEAR(sos[0].b0, K * K * norm, 1e-15);
  EXPECT_NEAR(sos[0].b1, 2 * K * K * norm, 1e-15);
  EXPECT_NEAR(sos[0].a1, 2 * (K * K - 1) * norm, 1e-15);
  EXPECT_NEAR(sos[0].a2, (1 - std::sqrt(2.0) * K + K * K) * norm, 1e-15);
}

TEST(Butterworth, MagnitudeIsMaximallyFlatWithHalfPowerAtCutoff) {
  for (int order : {1, 2, 3, 4, 5, 8}) {
    const double fs = 500, fc = 50;
    const auto sos = DesignButterworthLowpass(order, fc, fs);
    EXPECT_EQ(sos.size(), static_cast<std::size_t>((order + 1) / 2));
    EXPECT_NEAR(std::abs(Response(sos, 0, fs)), 1.0, 1e-12) << order;
    EXPECT_NEAR(std::abs(Response(sos, fc, fs)), 1 / std::sqrt(2.0), 1e-12) << order;
    // Pre-warped analog prototype: |H|² = 1/(1 + (tan(πf/fs)/tan(πfc/fs))^(2n)).
    const double f = 80, r = std::tan(std::numbers::pi * f / fs) / std::tan(std::numbers::pi * fc / fs);
    EXPECT_NEAR(std::norm(Response(sos, f, fs)), 1 / (1 + std::pow(r, 2 * order)), 1e-12) << order;
  }
}

TEST(Butterworth, RefusesCutoffAtOrAboveNyquist) {
  try {
    DesignButterworthLowpass(2, 100, 200, "s/study.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s/study.yaml: lowpass_hz: cut-off 100 Hz must be above 0 and below the "
                                         "Nyquist frequency 100 Hz"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DesignButterworthLowpass(2, 0, 200), InputError);
  EXPECT_THROW(DesignButterworthLowpass(0, 10, 200), InputError);
}

TEST(FiltFilt, ZeroPhaseAndUnitDcGain) {
  const auto sos = DesignButterworthLowpass(2, 10, 200);
  std::vector<double> x(400, 3.0);
  auto y = FiltFilt(sos, x);
  for (double v : y) EXPECT_NEAR(v, 3.0, 1e-12);  // steady-state initial conditions: no edge transient
  // A sinusoid at the cut-off: amplitude |H|² = 1/2, no phase shift.
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * std::numbers::pi * 10 * static_cast<double>(i) / 200);
  y = FiltFilt(sos, x);
  for (std::size_t i = 100; i < 300; ++i) EXPECT_NEAR(y[i], 0.5 * x[i], 2e-3) << i;
  // A symmetric pulse keeps its peak where it was.
  std::fill(x.begin(), x.end(), 0.0);
  for (int i = -10; i <= 10; ++i) x[static_cast<std::size_t>(200 + i)] = 1.0 - std::abs(i) / 10.0;
  y = FiltFilt(sos, x);
  EXPECT_EQ(std::max_element(y.begin(), y.end()) - y.begin(), 200);
  EXPECT_NEAR(y[190], y[210], 1e-12);
}

TEST(FiltFilt, PadLengthLikeScipyAndShortRecords) {
  EXPECT_EQ(FiltFiltPadLength(DesignButterworthLowpass(2, 10, 200), 1000), 9u);   // 3·(2·1+1)
  EXPECT_EQ(FiltFiltPadLength(DesignButterworthLowpass(3, 10, 200), 1000), 12u);  // 3·(2·2+1) − 3
  EXPECT_EQ(FiltFiltPadLength(DesignButterworthLowpass(4, 10, 200), 5), 4u);
  const auto sos = DesignButterworthLowpass(4, 10, 200);
  const std::vector<double> one{2.0}, three{1.0, 2.0, 3.0};
  EXPECT_EQ(FiltFilt(sos, one), one);
  // Pad clamped to n − 1 instead of refusing the record (the output of a record far shorter than
  // the filter's response is only defined, not meaningful; AnalyzeForces needs ≥ 16 samples).
  const auto y = FiltFilt(sos, three);
  ASSERT_EQ(y.size(), 3u);
  for (double v : y) EXPECT_TRUE(std::isfinite(v));
}

TEST(FiltFilt, NoiseGainMatchesMonteCarlo) {
  const auto sos = DesignButterworthLowpass(2, 10, 200);
  // Analytic: ∫|H|⁴ ≈ 2·(3π/(8√2))·fc/fs for the analog prototype → σ gain ≈ 0.289.
  const double g = FiltFiltNoiseGain(sos);
  synth::PortableRng rng(3);
  std::vector<double> x(200000);
  for (double& v : x) v = rng.Normal();
  const auto y = FiltFilt(sos, x);
  double ss = 0;
  for (std::size_t i = 1000; i + 1000 < y.size(); ++i) ss += y[i] * y[i];
  const double sd = std::sqrt(ss / static_cast<double>(y.size() - 2000));
  EXPECT_NEAR(g, 0.289, 0.005);
  EXPECT_NEAR(sd, g, 0.01 * g);
}

}  // namespace
}  // namespace graspkit::analysis
