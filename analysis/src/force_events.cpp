#include "graspkit/analysis/force_events.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>

#include "graspkit/analysis/csv.hpp"
#include "graspkit/analysis/filter.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::analysis {

void ForceAnalysisOptions::Validate() const {
  auto bad = [](const std::string& field, const std::string& what) { throw InputError("options", 0, field, what); };
  if (lowpass_hz && !(*lowpass_hz > 0)) bad("lowpass_hz", "must be > 0 Hz");
  if (lowpass_order && (*lowpass_order < 1 || *lowpass_order > kMaxLowpassOrder))
    bad("lowpass_order", "must be 1.." + std::to_string(kMaxLowpassOrder) + " (as study.yaml's)");
  if (!(baseline_s > 0)) bad("baseline_s", "must be > 0 s");
  if (baseline_min_samples < 3) bad("baseline_min_samples", "must be >= 3");
  if (!(onset_k > 0)) bad("onset_k", "must be > 0");
  if (!(band_k >= 0) || !(band_k < onset_k)) bad("band_k", "must be >= 0 and below onset_k");
  if (!(min_duration_s >= 0)) bad("min_duration_s", "must be >= 0 s");
  if (!(drift_window_s > 0)) bad("drift_window_s", "must be > 0 s");
  if (!(drift_override_k > onset_k)) bad("drift_override_k", "must be above onset_k");
  if (!(confirm_k >= onset_k)) bad("confirm_k", "must be at least onset_k");
  if (!(confirm_s >= 0)) bad("confirm_s", "must be >= 0 s");
  for (const auto* pw : {&onset_powers, &liftoff_powers}) {
    const char* name = pw == &onset_powers ? "onset_powers" : "liftoff_powers";
    if (pw->empty() || pw->size() > 4) bad(name, "needs 1 to 4 exponents");
    for (double p : *pw)
      if (!(p >= 0.5 && p <= 4)) bad(name, "exponents must be in [0.5, 4]");
  }
  if (!(simultaneity_window_s >= 0)) bad("simultaneity_window_s", "must be >= 0 s");
  if (!(pattern_ii_max_lag_s >= 0)) bad("pattern_ii_max_lag_s", "must be >= 0 s");
  if (!(pattern_settle_fraction >= 0 && pattern_settle_fraction < 1)) bad("pattern_settle_fraction", "must be in [0, 1)");
  if (!(pattern_rise_k >= 0)) bad("pattern_rise_k", "must be >= 0");
  if (!(pattern_min_slope_N_per_s >= 0)) bad("pattern_min_slope_N_per_s", "must be >= 0 N/s");
  if (!(liftoff_k > 0)) bad("liftoff_k", "must be > 0");
  if (!(saturation_min_run_s >= 0)) bad("saturation_min_run_s", "must be >= 0 s");
  if (saturation_min_samples < 2) bad("saturation_min_samples", "must be >= 2");
  if (!(noise_floor_N > 0)) bad("noise_floor_N", "must be > 0 N");
}

namespace {

std::string Num(double v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

struct Channel {
  std::string name;
  std::span<const double> raw;
  std::vector<double> filtered;
  std::vector<double> sharp;  ///< lightly low-passed copy (4× the cut-off) for the rise's shape
  Baseline base;
};

void CheckChannel(const std::string& file, const std::string& name, std::span<const double> x, double rate_hz,
                  const ForceAnalysisOptions& o) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (*lo == *hi)
    throw InputError(file, 0, name,
                     "channel is constant at " + Num(*hi) + " N over all " + std::to_string(x.size()) +
                         " samples (disconnected or not calibrated?)");
  // Clipping: the channel's maximum held for a run of identical samples.
  const std::size_t need = std::max<std::size_t>(static_cast<std::size_t>(o.saturation_min_samples),
                                                 static_cast<std::size_t>(std::ceil(o.saturation_min_run_s * rate_hz)));
  std::size_t run = 0, best = 0, best_end = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    run = x[i] == *hi ? run + 1 : 0;
    if (run > best) {
      best = run;
      best_end = i;
    }
  }
  if (best >= need)
    throw InputError(file, best_end + 2 - best, name,
                     "channel saturated: " + std::to_string(best) + " consecutive samples (" +
                         Num(static_cast<double>(best) / rate_hz, 3) + " s) stuck at its maximum " + Num(*hi) +
                         " N; re-record with more amplifier range");
}

double MedianAbsDeviation(std::vector<double> v) {
  const double m = Median(v);
  for (double& x : v) x = std::abs(x - m);
  return Median(v);
}

// Hinge fit with each candidate rise exponent alone; the best residual wins (an impact's near-step
// rise wants p ≤ 1, a soft pad pressed steadily p ≈ 1.5, a slow squeeze p ≈ 2).
std::optional<HingeFit> FitBestPower(std::span<const double> t, std::span<const double> x, std::size_t begin,
                                     std::size_t end, double lo, double hi, const std::vector<double>& powers) {
  std::optional<HingeFit> best;
  for (double p : powers) {
    const double one[1] = {p};
    auto f = FitHinge(t, x, begin, end, lo, hi, one, +1);
    if (f && (!best || f->rss < best->rss)) best = f;
  }
  return best;
}

// Interpolated instant where f crosses `level` between samples i−1 and i.
double CrossingTime(std::span<const double> t, std::span<const double> f, std::size_t i, double level) {
  if (i == 0) return t[0];
  const double d = f[i] - f[i - 1];
  const double a = d != 0 ? std::clamp((level - f[i - 1]) / d, 0.0, 1.0) : 0.0;
  return t[i - 1] + a * (t[i] - t[i - 1]);
}

FingerContact DetectContact(std::span<const double> t, Channel& ch, double rate_hz, double cutoff_hz,
                            const ForceAnalysisOptions& o) {
  FingerContact c;
  c.baseline_N = ch.base.level;
  c.noise_N = ch.base.sigma;
  c.threshold_N = o.onset_k * ch.base.sigma_filtered;
  const std::size_t min_n =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(o.min_duration_s * rate_hz)));
  const std::span<const double> y = ch.filtered;
  // The zero-phase filter lets a rise show up to about half its impulse response (≈ fs/(2 fc)
  // samples) before it happens, so the true onset lies in [band exit − that, detection].
  const std::size_t spread =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(0.5 * rate_hz / cutoff_hz)));
  // Detection: above the baseline level by the threshold for min_n samples, and above the local
  // level before each sample too (gauge drift crosses the first test but not the second), unless
  // far above the baseline. The local level is the median of the filtered force over the drift
  // window ending `spread` samples back (before the filter's spread of the rise itself).
  const std::size_t window =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(o.drift_window_s * rate_hz)));
  auto local_level = [&](std::size_t i) {
    if (i < spread + 2) return ch.base.level;
    const std::size_t e = i - spread, b = e > window ? e - window : 0;
    return Median(y.subspan(b, e - b));
  };
  const double override_N = o.drift_override_k * ch.base.sigma_filtered;
  const double confirm_N = o.confirm_k * ch.base.sigma_filtered;
  const std::size_t confirm_n = static_cast<std::size_t>(std::ceil(o.confirm_s * rate_hz));
  std::optional<std::size_t> j;
  double level = ch.base.level;  // the level the rise leaves: the local one where that decided
  std::size_t run = 0;
  for (std::size_t i = ch.base.end; i < y.size() && !j; ++i) {
    const double above = y[i] - ch.base.level;
    bool up = above >= c.threshold_N;
    if (up && above < override_N) up = y[i] - local_level(i) >= c.threshold_N;
    run = up ? run + 1 : 0;
    if (!IsSustainedRun(run, min_n, i + 1 == y.size())) continue;
    const std::size_t at = i + 1 - run;
    if (y[at] - ch.base.level >= override_N) {
      j = at;
      break;
    }
    const double here = local_level(at);
    const auto stop = y.begin() + static_cast<std::ptrdiff_t>(std::min(y.size(), at + confirm_n + 1));
    if (*std::max_element(y.begin() + static_cast<std::ptrdiff_t>(at), stop) - here >= confirm_N) {
      j = at;
      level = here;
    }
    run = 0;  // not confirmed: the next candidate starts after it (else `at` stayed put for the run)
  }
  if (!j) return c;
  c.contact = true;
  c.detect_index = *j;
  c.baseline_N = level;
  const double band = level + o.band_k * ch.base.sigma_filtered;
  std::size_t bt = *j;
  while (bt > 0 && y[bt - 1] > band) --bt;
  const double t_band = CrossingTime(t, y, bt, band);
  const std::size_t lo = bt > spread ? bt - spread : 0;
  const std::size_t begin = std::max(ch.base.begin, lo > spread ? lo - spread : 0);
  // The fit must see the initial rise and no more (its plateau, a pattern-I ramp or the second
  // finger's grip would pull τ early). The rise ends where its slope stops growing; that is found
  // on a copy filtered at 4× the cut-off (the detection filter merges an impact with the grip
  // rise that follows it): walking from detection, the first slope maximum that is 3 σ above the
  // slope's noise (measured on the baseline window — filtered neighbours are correlated) and is
  // then followed by a drop of max(20 % of it, 3 σ) (see below for spikes). The window ends two
  // samples past it.
  const std::size_t limit = std::min(t.size(), *j + 1 + static_cast<std::size_t>(std::ceil(0.3 * rate_hz)));
  const std::span<const double> ys = ch.sharp;
  auto slope = [&](std::size_t i) { return ys[std::min(i + 1, t.size() - 1)] - ys[i - 1]; };
  std::vector<double> noise_slopes;
  for (std::size_t i = std::max<std::size_t>(ch.base.begin + spread, 1); i + 1 < ch.base.end; ++i)
    noise_slopes.push_back(slope(i));
  const double tol = noise_slopes.size() >= 4 ? 3 * 1.4826 * MedianAbsDeviation(noise_slopes)
                                              : 3 * std::sqrt(2.0) * ch.base.sigma_filtered;
  std::size_t k = std::max<std::size_t>(*j, 1), peak = k;
  double best = slope(k);
  while (k + 2 < limit) {
    const double sk = slope(++k);
    if (sk > best) {
      best = sk;
      peak = k;
    } else if (best > tol && sk < best - std::max(0.2 * best, tol)) {
      // Unless it was a spike riding on the rise: the force fell back after the slope maximum and
      // within 3 samples climbs steeper than it (a one-sample outlier disturbs the centred slopes
      // two samples either side). A real rise's end (an impact settling, a hold before the grip)
      // does not climb steeper at once. Without this, raw fda rec11/rec12 ended their fit at the
      // spike and put τ 4–8 ms before the rise, where their registered copies (which differ only
      // in the baseline window, so in `tol`) put it.
      bool falls = false;
      for (std::size_t m = peak + 1; m <= std::min(k + 1, t.size() - 1); ++m)
        falls = falls || ys[m] < ys[m - 1];
      bool resumes = false;
      for (std::size_t m = k + 1; falls && m < std::min(limit, k + 4) && !resumes; ++m)
        resumes = slope(m) > best;
      if (!resumes) break;
    }
  }
  // End of the contact transient (for the pattern rule): the slope has fallen to half its peak.
  std::size_t knee = peak;
  while (knee + 2 < t.size() && slope(knee) > 0.5 * best) ++knee;
  c.rise_end_s = t[knee];
  const std::size_t end = std::min(t.size(), std::max(*j + 3, peak + 3));
  // The zero-phase filter also lets a sharp rise cross the threshold before it starts, so τ may
  // lie past detection — but not past the steepest point of the rise.
  const double tau_hi = t[std::min({peak, *j + spread, t.size() - 1})];
  // Longer windows, growing by ~30 %, are kept while the fit still explains them to within the
  // baseline noise (residual variance within 1 standard error of σ²): a slow squeeze keeps its
  // shape for a long time and every extra sample sharpens τ; an impact followed by a ramp does not.
  std::optional<HingeFit> fit = FitBestPower(t, ch.raw, begin, end, t[lo], tau_hi, o.onset_powers);
  const double s2 = ch.base.sigma * ch.base.sigma;
  auto consistent = [&](const HingeFit& f, std::size_t e) {
    const double dof = static_cast<double>(e - begin) - 3.0;
    return dof > 0 && f.rss / dof <= s2 * (1 + std::sqrt(2 / dof));
  };
  if (fit && consistent(*fit, end)) {
    for (std::size_t e = end; e < limit;) {
      e = std::min(limit, std::max(e + 1, e + (e - begin) * 3 / 10));
      // A longer window moves τ little: search ±2 samples around the last estimate.
      const double dt = 1.0 / rate_hz;
      const auto f = FitBestPower(t, ch.raw, begin, e, std::max(t[lo], fit->tau - 2 * dt),
                                  std::min(tau_hi, fit->tau + 2 * dt), o.onset_powers);
      if (!f || !consistent(*f, e)) break;
      fit = f;
    }
  }
  c.t_s = fit ? fit->tau : t_band;
  return c;
}

}  // namespace

void CheckRecordLength(const ForceLog& log, const ForcesSpec& spec, const ForceAnalysisOptions& o) {
  const std::size_t n = log.t_s.size();
  if (n < static_cast<std::size_t>(2 * o.baseline_min_samples))
    throw InputError(log.file, 0, spec.time_column,
                     "record has " + std::to_string(n) + " samples; at least " +
                         std::to_string(2 * o.baseline_min_samples) + " are needed for a baseline and a contact");
}

ForceEvents AnalyzeForces(const ForceLog& log, const ForcesSpec& spec, const ForceAnalysisOptions& o_in) {
  const ForceAnalysisOptions& o = o_in;
  const std::size_t n = log.t_s.size();
  if (log.index_N.size() != n || log.thumb_N.size() != n)
    throw InputError(log.file, "index and thumb channels differ in length from the time column");
  CheckRecordLength(log, spec, o);
  double rate = log.rate_hz;
  if (!(rate > 0)) rate = static_cast<double>(n - 1) / (log.t_s.back() - log.t_s.front());
  ForceEvents ev;
  ev.lowpass_hz = o.lowpass_hz.value_or(spec.lowpass_hz);
  ev.lowpass_order = o.lowpass_order.value_or(spec.lowpass_order);
  const auto sos = DesignButterworthLowpass(ev.lowpass_order, ev.lowpass_hz, rate, log.file);
  const double gain = FiltFiltNoiseGain(sos);
  // The end of a contact's initial rise is located on a copy filtered at 4× the cut-off (at most
  // 0.35·rate): the detection filter smooths a step followed by the grip's rise into one bump.
  const auto sos_sharp = DesignButterworthLowpass(2, std::min(4 * ev.lowpass_hz, 0.35 * rate), rate, log.file);

  BaselineOptions bo;
  bo.max_samples = std::max<std::size_t>(static_cast<std::size_t>(o.baseline_min_samples),
                                         static_cast<std::size_t>(std::lround(o.baseline_s * rate)));
  bo.min_samples = static_cast<std::size_t>(o.baseline_min_samples);
  bo.k = o.onset_k;
  bo.band_k = o.band_k;
  bo.noise_floor = o.noise_floor_N;
  bo.edge_samples = std::min<std::size_t>(FiltFiltPadLength(sos, n),
                                          static_cast<std::size_t>(std::ceil(0.5 * rate / ev.lowpass_hz)));

  const std::span<const double> t = log.t_s;
  auto prepare = [&](const std::string& name, std::span<const double> raw) {
    CheckChannel(log.file, name, raw, rate, o);
    Channel ch;
    ch.name = name;
    ch.raw = raw;
    ch.filtered = FiltFilt(sos, raw);
    ch.sharp = FiltFilt(sos_sharp, raw);
    const auto b = EstimateBaseline(raw, ch.filtered, gain, bo);
    if (!b)
      throw InputError(log.file, 0, name,
                       "no quiet pre-contact window: the force is not steady for the first " +
                           std::to_string(bo.min_samples) + " samples, so no baseline can be measured");
    ch.base = *b;
    return ch;
  };

  // Dropped samples: the rate check (1 / median spacing) lets a few through, but the filter and
  // the min-duration rule count samples, so they run across a gap as if it were not there. Each
  // gap is noted; an event in one, or within the filter's spread of it, cannot be timed.
  struct Gap {
    std::size_t at;  // first sample after it
    double from, to;
  };
  std::vector<Gap> gaps;
  for (std::size_t i = 1; i < n; ++i)
    if (t[i] - t[i - 1] > 1.5 / rate) gaps.push_back({i, t[i - 1], t[i]});
  auto gap_text = [&](const Gap& g) {
    return spec.time_column + ": " + Num(std::round((g.to - g.from) * rate) - 1, 6) +
           " samples missing at line " + std::to_string(CsvTable::LineOfRow(g.at)) + " (" + Num(g.from, 6) +
           " to " + Num(g.to, 6) + " s)";
  };
  if (!gaps.empty()) {
    const auto longest = std::max_element(
        gaps.begin(), gaps.end(), [](const Gap& a, const Gap& b) { return a.to - a.from < b.to - b.from; });
    ev.notes.push_back(
        (gaps.size() == 1
             ? gap_text(gaps[0])
             : std::to_string(gaps.size()) + " gaps in the record, the longest " + gap_text(*longest)) +
        " of " + std::filesystem::path(log.file).filename().string() + ": the filter runs across it");
  }
  const double reach_s = 0.5 / ev.lowpass_hz;
  auto in_gap = [&](double when, const std::string& what) {
    for (const Gap& g : gaps)
      if (when >= g.from - reach_s && when <= g.to + reach_s) {
        ev.failure = gap_text(g) + ", and the " + what + " at " + Num(when, 6) +
                     " s falls in that gap or within " + Num(reach_s, 3) +
                     " s of it (the filter's spread): its instant cannot be measured";
        return true;
      }
    return false;
  };

  ev.shared_channel = log.shared_finger_channel;
  Channel index = prepare(spec.index.column, log.index_N);
  ev.index = DetectContact(t, index, rate, ev.lowpass_hz, o);
  Channel thumb;
  if (ev.shared_channel) {
    ev.thumb = ev.index;
  } else {
    thumb = prepare(spec.thumb.column, log.thumb_N);
    ev.thumb = DetectContact(t, thumb, rate, ev.lowpass_hz, o);
  }

  if (ev.index.contact && in_gap(ev.index.t_s, spec.index.column + " contact")) return ev;
  if (ev.thumb.contact && !ev.shared_channel && in_gap(ev.thumb.t_s, spec.thumb.column + " contact"))
    return ev;
  auto no_contact_text = [&](const std::string& name, const FingerContact& c) {
    return name + " never rises " + Num(c.threshold_N, 3) + " N (" + Num(o.onset_k, 3) +
           " sigma) above its baseline " + Num(c.baseline_N, 4) + " N for " + Num(o.min_duration_s * 1000, 3) + " ms";
  };
  if (!ev.index.contact && !ev.thumb.contact) {
    ev.failure = "no contact: " + no_contact_text(spec.index.column, ev.index) +
                 (ev.shared_channel ? "" : "; " + no_contact_text(spec.thumb.column, ev.thumb));
    return ev;
  }
  if (ev.shared_channel) {
    ev.t1_s = ev.index.t_s;
    ev.notes.push_back("index and thumb share one channel (" + spec.index.column +
                       "): first finger, second contact, first-contact force and pattern do not apply");
  } else if (!ev.index.contact || !ev.thumb.contact) {
    const bool idx = ev.index.contact;
    const auto& touched = idx ? ev.index : ev.thumb;
    ev.first_finger = idx ? "index" : "thumb";
    ev.t1_s = touched.t_s;
    ev.failure = "only one finger touches: " + (idx ? spec.index.column : spec.thumb.column) + " at " +
                 Num(touched.t_s, 6) + " s, but " +
                 no_contact_text(idx ? spec.thumb.column : spec.index.column, idx ? ev.thumb : ev.index);
    return ev;
  } else {
    const double ti = ev.index.t_s, tt = ev.thumb.t_s;
    const double lag = std::abs(ti - tt);
    ev.first_finger = lag <= o.simultaneity_window_s ? "both" : (ti < tt ? "index" : "thumb");
    ev.t1_s = std::min(ti, tt);
    ev.t2_s = std::max(ti, tt);
    const bool index_first = ti <= tt;
    const Channel& first = index_first ? index : thumb;
    const double t1 = *ev.t1_s, t2 = *ev.t2_s;

    // First-contact force (Fig. 5.10): raw samples (the filter would leak the second finger's
    // grip rise back into t1..t2), baseline removed; SD with the measured noise variance removed.
    if (ev.first_finger != "both") {
      double s = 0, ss = 0;
      std::size_t m = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (t[i] < t1 || t[i] >= t2) continue;
        const double f = first.raw[i] - (index_first ? ev.index : ev.thumb).baseline_N;
        s += f;
        ss += f * f;
        ++m;
      }
      ev.first_force_samples = m;
      if (m >= 1) {
        const double mean = s / static_cast<double>(m);
        ev.first_force_mean_N = mean;
        const double var = m > 1 ? (ss - static_cast<double>(m) * mean * mean) / static_cast<double>(m - 1) : 0.0;
        ev.first_force_sd_N = std::sqrt(std::max(0.0, var - first.base.sigma * first.base.sigma));
      }
    }

    // Pattern (Fig. 5.11); rule in force_events.hpp.
    if (lag <= o.pattern_ii_max_lag_s) {
      ev.pattern = "II";
    } else {
      // The settled part starts after the first finger's contact transient (its rise has
      // slowed to half its peak slope) and never before settle_fraction of the phase. A force
      // still in its initial rise when the other finger arrives is increasing: pattern I.
      const double rise_end = index_first ? ev.index.rise_end_s : ev.thumb.rise_end_s;
      const double from = std::max(t1 + o.pattern_settle_fraction * (t2 - t1), rise_end);
      double st = 0, sx = 0, stt = 0, stx = 0, sxx_x = 0;
      std::size_t m = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (t[i] < from || t[i] >= t2) continue;
        const double tc = t[i] - from, f = first.raw[i];
        st += tc;
        sx += f;
        stt += tc * tc;
        stx += tc * f;
        sxx_x += f * f;
        ++m;
      }
      bool rising = false;
      if (from >= t2 - 2 / rate) {
        rising = true;
      } else if (m >= 3) {
        const double md = static_cast<double>(m);
        const double sxx_t = stt - st * st / md;
        const double slope = (stx - st * sx / md) / sxx_t;
        const double rise = slope * (t2 - from);
        // Standard error from the regression's own residuals (tremor included), never below
        // the sensor noise.
        const double sxx = sxx_x - sx * sx / md;
        const double res_var = m > 2 ? std::max(0.0, (sxx - slope * slope * sxx_t) / (md - 2)) : 0.0;
        const double s_res = std::max(first.base.sigma, std::sqrt(res_var));
        const double se = s_res / std::sqrt(sxx_t) * (t2 - from);
        rising = slope >= o.pattern_min_slope_N_per_s && rise > o.pattern_rise_k * se;
      } else {
        ev.notes.push_back("first-contact phase has " + std::to_string(m) +
                           " samples after the contact transient: too few to see a rise, pattern III assumed");
      }
      ev.pattern = rising ? "I" : "III";
    }
  }

  // Lift-off t_u from the load-cell sum.
  if (log.table_N.empty()) {
    ev.notes.push_back("no load cells in the study: lift-off does not apply");
    return ev;
  }
  std::vector<double> sum(n, 0.0);
  for (std::size_t c = 0; c < log.table_N.size(); ++c) {
    const auto& col = log.table_N[c];
    if (col.size() != n) throw InputError(log.file, "load-cell channel differs in length from the time column");
    CheckChannel(log.file, c < spec.table.size() ? spec.table[c].column : "load" + std::to_string(c + 1), col, rate, o);
    for (std::size_t i = 0; i < n; ++i) sum[i] += col[i];
  }
  const auto ys = FiltFilt(sos, sum);
  const std::size_t first_detect = std::min(ev.index.contact ? ev.index.detect_index : n,
                                            ev.thumb.contact ? ev.thumb.detect_index : n);
  BaselineOptions lbo = bo;
  lbo.max_samples = std::min(bo.max_samples, first_detect);
  const auto lb = EstimateBaseline(sum, ys, gain, lbo);
  if (!lb) {
    ev.notes.push_back("load-cell sum is not steady before the first contact: lift-off not measured");
    return ev;
  }
  // Load cells rarely read exactly 0 N unloaded (tare drift): the lifted level z is measured
  // where the sum is lowest after the second contact (median of ±50 ms of raw samples there).
  // Lifted means that plateau lies ≥ 10 σ_f below the object's weight and below half of it.
  const std::size_t from = std::max(ev.index.detect_index, ev.thumb.detect_index);
  const std::size_t min_n = static_cast<std::size_t>(std::lround(o.min_duration_s * rate));
  std::size_t m = from;
  for (std::size_t k = from; k < n; ++k)
    if (ys[k] < ys[m]) m = k;
  const std::size_t w = std::max<std::size_t>(min_n, static_cast<std::size_t>(std::lround(0.05 * rate)));
  const std::size_t z0 = m > from + w ? m - w : from, z1 = std::min(n, m + w + 1);
  const double zero = Median(std::span<const double>(sum).subspan(z0, z1 - z0));
  const double level = zero + o.liftoff_k * lb->sigma_filtered;
  if (lb->level - 2 * o.liftoff_k * lb->sigma_filtered <= 0) {
    ev.notes.push_back("load cells carry no measurable object weight (" + Num(lb->level, 3) +
                       " N before contact): lift-off does not apply");
    return ev;
  }
  const bool lifted = lb->level - zero >= 10 * lb->sigma_filtered && zero < 0.5 * lb->level;
  const auto i = lifted ? FindSustainedCrossing(ys, level, 0.0, from, min_n, -1) : std::nullopt;
  if (!i) {
    ev.notes.push_back("object never lifts: the load-cell sum falls to " + Num(zero, 3) + " N at the lowest, from " +
                       Num(lb->level, 3) + " N before contact (lifted = below half the weight)");
    return ev;
  }
  const double t_cross = CrossingTime(t, ys, *i, level);
  const std::size_t spread =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(0.5 * rate / ev.lowpass_hz)));
  std::size_t begin = *i;
  while (begin > from && ys[begin - 1] < 0.5 * lb->level && *i - begin < 8 * spread) --begin;
  begin = begin > spread ? begin - spread : 0;
  const std::size_t end = std::min(n, *i + 1 + 2 * spread);
  const std::size_t lo = *i > spread ? *i - spread : 0;
  const auto fit = FitHinge(t, sum, begin, end, t[lo], t[std::min(n - 1, *i + spread)], o.liftoff_powers, -1);
  ev.t_liftoff_s = fit ? fit->tau : t_cross;
  if (in_gap(*ev.t_liftoff_s, "lift-off")) ev.t_liftoff_s.reset();
  return ev;
}

}  // namespace graspkit::analysis
