#pragma once
// Noise-adaptive event detection on one sampled channel: baseline from a quiet pre-contact
// window, onset (force leaves the noise band and stays out), and sub-sample timing by a
// two-phase ("hinge") least-squares fit on the unfiltered samples.
//
// Why this shape of detector (defaults in ForceAnalysisOptions, force_events.hpp):
//  * Users' gauges differ in offset, gain and noise, so every level is baseline + k·σ, with the
//    baseline (median) and σ (MAD of first differences / √2, insensitive to slow drift and to a
//    few outliers) measured on the record itself; no level is a fixed number of newtons.
//  * Detection runs on the zero-phase low-passed signal (σ_f = σ · noise gain of the filter), so a
//    single spike cannot trigger it, and must stay above threshold for a minimum duration.
//  * The zero-phase filter spreads a rise symmetrically in time, so the filtered crossing is
//    early or late by an amount that depends on the slope. The instant is therefore refined on
//    the raw samples: fit x = b + Σ_d β_d·max(0, t − τ)^d (a flat baseline that bends into a
//    polynomial rise at τ) over a window around the back-tracked band exit, τ continuous.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace graspkit::analysis {

/// Level and noise of the quiet window [begin, end) at the start of a record.
struct Baseline {
  double level = 0;           ///< median of the raw samples
  double sigma = 0;           ///< raw white-noise σ
  double sigma_filtered = 0;  ///< σ of the low-passed signal = sigma · noise gain
  std::size_t begin = 0, end = 0;
};

struct BaselineOptions {
  std::size_t max_samples = 100;  ///< longest window tried
  std::size_t min_samples = 8;    ///< shortest window accepted
  double k = 5.0;                 ///< a filtered sample beyond level ± k·σ_f ends the quiet window
  double band_k = 1.0;            ///< back-track to level ± band_k·σ_f before cutting
  double noise_floor = 1e-6;      ///< σ never below this (quantised or noise-free signals)
  /// Leading samples not tested against the band: forward-backward filtering with odd padding
  /// pins the output to the first raw sample, which is off the level by the raw noise (≫ σ_f).
  std::size_t edge_samples = 0;
};

/// Robust median of a span (copies).
double Median(std::span<const double> v);
/// Raw white-noise σ from first differences: 1.4826·MAD(Δx)/√2; falls back to the RMS of the
/// differences when more than half of them are exactly zero (coarse quantisation).
double DiffNoiseSigma(std::span<const double> x);

/// Shrinks a start window until the filtered signal stays inside level ± k·σ_f in it.
/// Returns nullopt when fewer than min_samples quiet samples lead the record.
std::optional<Baseline> EstimateBaseline(std::span<const double> raw, std::span<const double> filtered,
                                         double noise_gain, const BaselineOptions& options);

/// Whether `run` consecutive samples over a threshold are sustained: min_samples of them (at least
/// one), or, for a run the record's end cuts short, at least min(min_samples, 2) that reach the last
/// sample. The one rule FindSustainedCrossing and the contact detector apply.
bool IsSustainedRun(std::size_t run, std::size_t min_samples, bool reaches_end);

/// First index ≥ from where `sign`·(filtered − level) ≥ threshold for a sustained run
/// (IsSustainedRun); nullopt if none.
std::optional<std::size_t> FindSustainedCrossing(std::span<const double> filtered, double level, double threshold,
                                                 std::size_t from, std::size_t min_samples, int sign = +1);

/// Two-phase regression. direction +1: x = b for t < τ, b + Σ β_k (t−τ)^p_k after (an onset);
/// direction −1: x = b for t > τ, b + Σ β_k (τ−t)^p_k before (an arrival at a level, lift-off).
/// Samples [begin, end) of (t, x); τ searched in [tau_lo, tau_hi]. Returns nullopt if the window
/// has fewer than powers.size() + 3 samples. `powers` are the exponents p_k (1..4 of them).
struct HingeFit {
  double tau = 0;
  double rss = 0;
  double level = 0;  ///< b
  double slope = 0;  ///< β_1
  std::vector<double> beta;  ///< b, β_1, β_2, …
};
/// The fitted model's value at t.
double PredictHinge(const HingeFit& fit, std::span<const double> powers, double t, int direction);
std::optional<HingeFit> FitHinge(std::span<const double> t, std::span<const double> x, std::size_t begin,
                                 std::size_t end, double tau_lo, double tau_hi, std::span<const double> powers,
                                 int direction);

}  // namespace graspkit::analysis
