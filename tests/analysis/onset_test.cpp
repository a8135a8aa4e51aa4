// Baseline, crossing and hinge-fit primitives on signals with known answers.
#include "graspkit/analysis/onset.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "graspkit/analysis/filter.hpp"
#include "synthetic_trials.hpp"

namespace graspkit::analysis {
namespace {

TEST(Onset, DiffNoiseSigmaIsUnbiasedAndIgnoresDriftAndSteps) {
  synth::PortableRng rng(11);
  std::vector<double> x(4000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.01 * rng.Normal() + 0.5 * static_cast<double>(i) / 4000.0;
  x[2000] += 1.0;  // a single spike
  EXPECT_NEAR(DiffNoiseSigma(x), 0.01, 0.0006);
}

TEST(Onset, BaselineWindowStopsBeforeAContact) {
  synth::PortableRng rng(12);
  std::vector<double> x(400);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.3 + 0.01 * rng.Normal() + (i >= 60 ? 0.5 : 0.0);
  const auto sos = DesignButterworthLowpass(2, 10, 200);
  const auto y = FiltFilt(sos, x);
  BaselineOptions o;
  o.max_samples = 200;
  o.edge_samples = 10;
  const auto b = EstimateBaseline(x, y, FiltFiltNoiseGain(sos), o);
  ASSERT_TRUE(b);
  EXPECT_LE(b->end, 60u);
  EXPECT_GE(b->end, 40u);
  EXPECT_NEAR(b->level, 0.3, 0.006);
  EXPECT_NEAR(b->sigma, 0.01, 0.003);
}

TEST(Onset, HingeFitRecoversSubSampleOnsetExactlyWithoutNoise) {
  std::vector<double> t(100), x(100);
  const double tau = 0.2337;  // between samples 46 and 47 at 200 Hz
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = static_cast<double>(i) / 200;
    const double s = std::max(0.0, t[i] - tau);
    x[i] = 0.05 + 3.0 * std::pow(s, 1.5);
  }
  const std::vector<double> p15{1.5};
  const auto f = FitHinge(t, x, 20, 80, 0.15, 0.3, p15, +1);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->tau, tau, 2e-5);  // the fit stops refining at 1/500 sample
  EXPECT_NEAR(f->level, 0.05, 1e-4);
  // Mirror image (arrival at a level, lift-off).
  for (std::size_t i = 0; i < t.size(); ++i) x[i] = 2.0 * std::max(0.0, tau - t[i]);
  const std::vector<double> p1{1.0};
  const auto g = FitHinge(t, x, 20, 80, 0.15, 0.3, p1, -1);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->tau, tau, 2e-5);
  EXPECT_NEAR(PredictHinge(*g, p1, 0.2, -1), 2.0 * (tau - 0.2), 1e-4);
}

TEST(Onset, SustainedCrossingNeedsMinimumDuration) {
  std::vector<double> f(50, 0.0);
  f[10] = f[11] = 1.0;  // two-sample blip
  for (std::size_t i = 30; i < 50; ++i) f[i] = 1.0;
  EXPECT_EQ(FindSustainedCrossing(f, 0.0, 0.5, 0, 4).value(), 30u);
  EXPECT_EQ(FindSustainedCrossing(f, 0.0, 0.5, 0, 2).value(), 10u);
  EXPECT_FALSE(FindSustainedCrossing(f, 0.0, 2.0, 0, 4));
  EXPECT_EQ(FindSustainedCrossing(f, 1.0, 0.5, 25, 4, -1).value(), 25u);
}

TEST(Onset, ARunTheRecordCutsShortCountsFromTwoSamples) {
  EXPECT_FALSE(IsSustainedRun(0, 4, true));
  EXPECT_FALSE(IsSustainedRun(3, 4, false));
  EXPECT_TRUE(IsSustainedRun(4, 4, false));
  EXPECT_TRUE(IsSustainedRun(2, 4, true));   // cut by the end: two samples are enough
  EXPECT_FALSE(IsSustainedRun(1, 4, true));  // one is not
  EXPECT_TRUE(IsSustainedRun(1, 1, true));
  EXPECT_TRUE(IsSustainedRun(1, 0, false));  // min_samples 0 means one
  std::vector<double> f(50, 0.0);
  f[48] = f[49] = 1.0;  // a rise in the last two samples
  EXPECT_EQ(FindSustainedCrossing(f, 0.0, 0.5, 0, 10).value(), 48u);
  f[48] = 0.0;  // only the last one
  EXPECT_FALSE(FindSustainedCrossing(f, 0.0, 0.5, 0, 10));
}

}  // namespace
}  // namespace graspkit::analysis
