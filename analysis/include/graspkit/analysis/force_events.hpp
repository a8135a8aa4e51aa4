#pragma once
// Force-log events of one trial (thesis §5.3, Fig. 5.8–5.11): contact onset per finger, first
// finger, second contact t2, lift-off t_u from the load-cell sum, first-contact mean/SD over
// t1..t2 and the dF/dt pattern I / II / III.
//
// Decision rules (also in README "Force analysis"):
//  * Contact of a finger: its low-passed force exceeds baseline + onset_k·σ_f for at least
//    min_duration_s, and also onset_k·σ_f above its own median over the drift_window_s before
//    (gauge drift is not a contact) and then rising confirm_k·σ_f above that within confirm_s,
//    unless it is drift_override_k·σ_f above the baseline; the instant is where the raw force leaves the
//    baseline: a hinge fit x = b + β·max(0, t − τ)^p over the initial rise (onset.hpp), p the best of
//    onset_powers.
//  * First finger: the earlier contact; `both` when |t_index − t_thumb| ≤ simultaneity_window_s.
//    t1 = earlier contact, t2 = later contact (second contact).
//  * Pattern (Fig. 5.11), from the first finger's raw force in t1..t2:
//      II  — both rise together: t2 − t1 ≤ pattern_ii_max_lag_s (near-simultaneous contact; the
//            thesis: pattern II "appeared when both fingertips contacted almost at the same
//            time"), no phase long enough to judge a derivative in;
//      I   — rising: over the settled part [max(t1 + settle_fraction·(t2 − t1), end of the contact
//            transient), t2) the least-squares slope (mean dF/dt) is at least
//            pattern_min_slope_N_per_s and the rise it makes over that part exceeds
//            pattern_rise_k standard errors (from the fit's own residuals, tremor included);
//            or the transient itself lasts until t2 (the force is still rising when the other
//            finger arrives);
//      III — otherwise: flat or oscillating, mean dF/dt ≤ 0 or too small to be a rise.
//    The settled part skips the contact transient (every contact starts by rising); it ends
//    where the slope of the force (low-passed at 4× the cut-off) has fallen to half its peak.
//  * Lift-off t_u: after the second contact the low-passed load-cell sum falls to its lifted
//    level z + liftoff_k·σ_f(sum) and stays there for min_duration_s; z is measured where the sum
//    is lowest (load cells rarely read 0 N exactly); the object counts as lifted when that level
//    is ≥ 10 σ_f below its weight and below half of it. The instant is refined by a mirror-image
//    hinge fit (the sum reaches z with a slope, then stays flat).
#include <optional>
#include <string>
#include <vector>

#include "graspkit/analysis/onset.hpp"
#include "graspkit/analysis/study.hpp"
#include "graspkit/analysis/study_io.hpp"

namespace graspkit::analysis {

struct ForceAnalysisOptions {
  /// Override study.yaml forces.lowpass_hz / lowpass_order (unset = use the study's values).
  std::optional<double> lowpass_hz;
  std::optional<int> lowpass_order;
  /// Longest quiet pre-contact window for the baseline. 0.5 s: long enough for a σ estimate
  /// good to ~10 % at 200 Hz, short enough to stay before the reach ends in most protocols;
  /// the window shrinks automatically if a contact starts earlier.
  double baseline_s = 0.5;
  /// Shortest quiet window accepted (fewer samples give no usable σ).
  int baseline_min_samples = 8;
  /// Detection threshold in σ of the low-passed signal. 5σ: one false alarm in ~10⁶ independent
  /// filtered samples for Gaussian noise, while a 0.1 N first contact (Fig. 5.10) is still
  /// ≥ 10σ_f for gauge noise up to ~0.05 N at 200 Hz / 10 Hz.
  double onset_k = 5.0;
  /// Noise band for back-tracking, in σ_f: the instant sought is where the force leaves the
  /// baseline's noise, i.e. within ±1σ_f of it.
  double band_k = 1.0;
  /// Strain-gauge offsets drift (a few mN over a trial), so a crossing of the baseline level
  /// counts only where the force also stands onset_k·σ_f above its own recent past: the median
  /// of the low-passed force over drift_window_s, ending the filter's spread before the sample.
  /// A contact rises within that time; drift does not. 0.2 s: a squeeze of ≥ 0.04 N/s passes it
  /// for gauge noise of 3 mN at 200 Hz / 10 Hz.
  double drift_window_s = 0.2;
  /// A force this far above the baseline (in σ_f) is a contact whatever its recent past (a
  /// squeeze too slow for the drift test).
  double drift_override_k = 20.0;
  /// A crossing that passed the drift test must then rise confirm_k·σ_f above that recent past
  /// within confirm_s: a contact goes on rising, while drift plus a noise excursion falls back.
  /// 10σ_f within 0.1 s: ≥ 0.1 N/s at gauge noise of 3 mN at 200 Hz / 10 Hz.
  double confirm_k = 10.0;
  double confirm_s = 0.1;
  /// A crossing must last this long: a contact holds, a spike or an electrical glitch does not.
  /// 20 ms = 4 samples at 200 Hz, well under the shortest first-contact phase of interest.
  double min_duration_s = 0.020;
  /// Candidate exponents of the rise after an onset, x = b + β (t − τ)^p, the best fit wins.
  /// 0.75: an impact — the pad's Hunt–Crossley force k δ^1.5 while the fingertip decelerates
  /// rises faster than linearly at first (the generator's contacts and most real taps); 1.5: a
  /// soft pad pressed at a steady speed (F ∝ δ^1.5 ∝ (t − τ)^1.5). Several at once as a free
  /// polynomial would trade that prior for variance. Adding 2 (a squeeze that speeds up; `grasp
  /// analyze --onset-powers 0.75,1.5,2`) suits slow convex rises: on the 20 real fda pinch
  /// records the median |error| against blind by-eye marks falls from 3.2 to 1.4 ms (worst 9.1 →
  /// 5.7 ms), but on the human-model trials (ForceEvents tests) the p95 error grows from 9.8 to
  /// 14 ms and the first finger is right in 97.0 % instead of 99.5 %: a drifting or noisy
  /// baseline plus an impact is also fitted well by a late-curving parabola that starts early.
  std::vector<double> onset_powers{0.75, 1.5};
  /// Exponents of the load-cell sum's approach to zero before lift-off (mirror-image hinge).
  std::vector<double> liftoff_powers{1.0, 2.0};
  /// `both` when the two contacts are at most this far apart (FORMATS.md: 10 ms for forces).
  double simultaneity_window_s = 0.010;
  /// Pattern II when the second contact follows within this lag.
  double pattern_ii_max_lag_s = 0.010;
  /// Part of t1..t2 skipped before judging dF/dt (the contact transient).
  double pattern_settle_fraction = 0.3;
  /// Rise significance for pattern I, in standard errors of the fitted rise.
  double pattern_rise_k = 3.0;
  /// Smallest mean dF/dt over the settled phase that counts as "increasing" (pattern I).
  /// 1.2 N/s: a 0.1–0.2 N first contact (Fig. 5.10) that grows by ≥ 60 % in 100 ms; the
  /// tremor and force-loop settling of a held contact (pattern III) stay below ~1 N/s on average.
  double pattern_min_slope_N_per_s = 1.2;
  /// Lift-off level above the lifted level, in σ_f of the low-passed load-cell sum.
  double liftoff_k = 5.0;
  /// A run of identical samples at a channel's maximum at least this long means clipping.
  double saturation_min_run_s = 0.025;
  int saturation_min_samples = 5;
  /// Noise σ never below this (a perfectly quantised or noise-free channel).
  double noise_floor_N = 1e-6;

  /// Throws graspkit::InputError("options", field, ...) naming the first bad field.
  void Validate() const;
};

struct FingerContact {
  bool contact = false;
  double t_s = 0;        ///< contact instant (sub-sample)
  double baseline_N = 0;  ///< pre-contact level (subtracted from reported forces): the local one
                          ///< before the onset (the baseline window's when there is no contact)
  double noise_N = 0;    ///< raw σ
  double threshold_N = 0;///< detection level above baseline (onset_k·σ_f)
  std::size_t detect_index = 0;
  double rise_end_s = 0;  ///< end of the contact transient: the slope has fallen to half its peak
};

struct ForceEvents {
  FingerContact index, thumb;
  bool shared_channel = false;
  std::string first_finger;  ///< index | thumb | both | "" (does not apply)
  std::optional<double> t1_s, t2_s;
  std::string pattern;  ///< I | II | III | ""
  std::optional<double> first_force_mean_N, first_force_sd_N;
  std::size_t first_force_samples = 0;
  std::optional<double> t_liftoff_s;
  double lowpass_hz = 0;
  int lowpass_order = 0;
  /// Why a trial cannot be analysed (no contact, only one finger); empty = ok.
  std::string failure;
  /// What does not apply to this record and why (single channel, no load cells, never lifted).
  std::vector<std::string> notes;
};

/// Analyses one calibrated force log. `spec` names the channels (for messages) and gives the
/// low-pass settings. Throws graspkit::InputError (naming log.file and the channel) for a
/// cut-off ≥ Nyquist, a saturated channel, a constant channel (e.g. all zeros) or a record too
/// short for a baseline; returns events with `failure` set when no usable contact pair exists.
ForceEvents AnalyzeForces(const ForceLog& log, const ForcesSpec& spec, const ForceAnalysisOptions& options);

/// Throws InputError(log's file, time column) unless the record is long enough for AnalyzeForces
/// (2 × baseline_min_samples: a baseline and a contact). `grasp validate` checks it with the
/// default options, so a study it passes is not refused by `grasp analyze` for its length.
void CheckRecordLength(const ForceLog& log, const ForcesSpec& spec, const ForceAnalysisOptions& options);

}  // namespace graspkit::analysis
