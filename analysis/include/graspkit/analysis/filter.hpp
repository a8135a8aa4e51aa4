#pragma once
// Zero-phase Butterworth low-pass for force logs (DESIGN.md "analysis": strain gauges were read
// through a 10 Hz low-pass in the thesis, §5.3.1 / §6.4 sensor model).
//
// Written by hand because no library on the dependency list designs IIR filters (Eigen and
// OpenCV have none): the analog Butterworth prototype is mapped to z with the bilinear
// transform (with frequency pre-warping, so the -3 dB point of one pass is exactly at the
// cut-off), the poles are grouped into second-order sections (numerically safe at low
// cut-off/rate ratios, unlike one high-order polynomial), and FiltFilt runs the cascade forward
// and backward with odd-reflection edge padding and steady-state initial conditions — the same
// recipe as scipy.signal.butter(output="sos") + sosfiltfilt(padtype="odd"), so a user can check
// our numbers against SciPy.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace graspkit::analysis {

/// One biquad y = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²) x, unit gain at DC.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// Butterworth low-pass of `order` (1..12) with cut-off `cutoff_hz` at sampling rate `rate_hz`.
/// Throws graspkit::InputError(`source`, "lowpass_hz", ...) when the cut-off is not in
/// (0, Nyquist) or the order is out of range: one line that names the rate and the Nyquist limit.
std::vector<Biquad> DesignButterworthLowpass(int order, double cutoff_hz, double rate_hz,
                                             const std::string& source = "study.yaml");

/// Number of samples odd-reflected at each end before filtering, as scipy.sosfiltfilt
/// (3·(2·sections + 1), minus one for an odd order), clamped to n−1 for short records.
std::size_t FiltFiltPadLength(const std::vector<Biquad>& sos, std::size_t n);

/// Forward-backward (zero-phase) filtering: magnitude |H|², no delay. Records of fewer than two
/// samples are returned unchanged.
std::vector<double> FiltFilt(const std::vector<Biquad>& sos, std::span<const double> x);

/// Standard deviation of FiltFilt's output for unit-σ white input (√Σh² of the forward-backward
/// impulse response): converts the raw noise σ into the filtered signal's noise σ.
double FiltFiltNoiseGain(const std::vector<Biquad>& sos);

}  // namespace graspkit::analysis
