#include "graspkit/analysis/onset.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace graspkit::analysis {

double Median(std::span<const double> v) {
  if (v.empty()) return 0;
  std::vector<double> c(v.begin(), v.end());
  const std::size_t mid = c.size() / 2;
  std::nth_element(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(mid), c.end());
  double m = c[mid];
  if (c.size() % 2 == 0) m = (m + *std::max_element(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(mid))) / 2;
  return m;
}

double DiffNoiseSigma(std::span<const double> x) {
  if (x.size() < 3) return 0;
  std::vector<double> d(x.size() - 1);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) d[i] = x[i + 1] - x[i];
  const double md = Median(d);
  std::vector<double> a(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) a[i] = std::abs(d[i] - md);
  const double mad = Median(a);
  if (mad > 0) {
    // MAD is robust but only ~37 % efficient; refine with the RMS of the differences inside
    // ±4 robust σ (≈ 95 % efficient for Gaussian noise, still blind to the few big steps of a
    // contact). 1.0007 undoes the variance lost by the ±4σ truncation.
    const double s_mad = 1.4826 * mad;
    double ss = 0;
    std::size_t m = 0;
    for (double v : d) {
      if (std::abs(v - md) > 4 * s_mad) continue;
      ss += (v - md) * (v - md);
      ++m;
    }
    if (m >= 2) return 1.0007 * std::sqrt(ss / static_cast<double>(m - 1) / 2.0);
    return s_mad / std::sqrt(2.0);
  }
  double ss = 0;
  for (double v : d) ss += v * v;
  return std::sqrt(ss / static_cast<double>(d.size()) / 2.0);
}

std::optional<Baseline> EstimateBaseline(std::span<const double> raw, std::span<const double> filtered,
                                         double noise_gain, const BaselineOptions& o) {
  const std::size_t n = raw.size();
  std::size_t end = std::min(n, std::max(o.min_samples, o.max_samples));
  if (end < o.min_samples) return std::nullopt;
  Baseline b;
  auto measure = [&](std::size_t e) {
    b.begin = 0;
    b.end = e;
    const auto win = raw.subspan(0, e);
    b.level = Median(win);
    b.sigma = std::max(DiffNoiseSigma(win), o.noise_floor);
    b.sigma_filtered = std::max(b.sigma * noise_gain, o.noise_floor);
  };
  // First index in [from, to) where the filtered signal leaves level ± k·σ_f, moved back to where
  // it left the ±band_k·σ_f band and 2 samples more (the filter's own spread ahead of it).
  auto quiet_until = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      if (std::abs(filtered[i] - b.level) > o.k * b.sigma_filtered) {
        std::size_t cut = i;
        while (cut > 0 && std::abs(filtered[cut - 1] - b.level) > o.band_k * b.sigma_filtered) --cut;
        return cut > 2 ? cut - 2 : std::size_t{0};
      }
    }
    return to;
  };
  // Then grow the quiet window again with its own level and σ: a first window that started
  // mostly inside a contact shrinks too far.
  auto grow = [&] {
    const std::size_t limit = std::min(n, std::max(o.min_samples, o.max_samples));
    for (int pass = 0; pass < 4; ++pass) {
      const std::size_t e = quiet_until(b.end, limit);
      if (e <= b.end + 1) break;
      measure(e);
    }
    return b;
  };
  // Each pass measures level and σ on the window and cuts it where the filtered signal first
  // leaves level ± k·σ_f (back-tracked to the noise band). A window that starts mostly inside a
  // contact has a high median, so the quiet start itself falls outside and the window shrinks
  // towards it; a few passes converge.
  for (int pass = 0; pass < 8; ++pass) {
    measure(end);
    std::size_t cut = quiet_until(std::min(o.edge_samples, end), end);
    if (cut == end) return grow();
    if (cut < o.min_samples) {
      if (end == o.min_samples) return std::nullopt;
      cut = o.min_samples;
    }
    end = cut;
  }
  return grow();
}

bool IsSustainedRun(std::size_t run, std::size_t min_samples, bool reaches_end) {
  if (run == 0) return false;
  return run >= std::max<std::size_t>(min_samples, 1) ||
         (reaches_end && run >= std::min<std::size_t>(min_samples, 2));
}

std::optional<std::size_t> FindSustainedCrossing(std::span<const double> f, double level, double threshold,
                                                 std::size_t from, std::size_t min_samples, int sign) {
  std::size_t run = 0;
  for (std::size_t i = from; i < f.size(); ++i) {
    run = sign * (f[i] - level) >= threshold ? run + 1 : 0;
    if (IsSustainedRun(run, min_samples, i + 1 == f.size())) return i + 1 - run;
  }
  return std::nullopt;
}

namespace {

// s^p without std::pow for the exponents the detectors use (pow dominates the fit's cost).
inline double PowFast(double s, double p) {
  if (p == 1.0) return s;
  if (p == 2.0) return s * s;
  if (p == 1.5) return s * std::sqrt(s);
  if (p == 0.5) return std::sqrt(s);
  if (p == 0.75) return std::sqrt(s * std::sqrt(s));
  if (p == 3.0) return s * s * s;
  return std::pow(s, p);
}

// Least-squares RSS of the hinge model at a given τ (normal equations; ≤ 4 unknowns).
double HingeRss(std::span<const double> t, std::span<const double> x, std::size_t begin, std::size_t end, double tau,
                std::span<const double> powers, int direction, double* level, double* slope,
                std::vector<double>* coef = nullptr) {
  const int p = static_cast<int>(powers.size()) + 1;
  Eigen::Matrix<double, 5, 5> ata = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> atb = Eigen::Matrix<double, 5, 1>::Zero();
  double xx = 0;
  double phi[5];
  for (std::size_t i = begin; i < end; ++i) {
    const double s = std::max(0.0, direction * (t[i] - tau));
    phi[0] = 1;
    for (int d = 1; d < p; ++d) phi[d] = s > 0 ? PowFast(s, powers[static_cast<std::size_t>(d - 1)]) : 0.0;
    for (int r = 0; r < p; ++r) {
      atb[r] += phi[r] * x[i];
      for (int c = 0; c <= r; ++c) ata(r, c) += phi[r] * phi[c];
    }
    xx += x[i] * x[i];
  }
  for (int r = 0; r < p; ++r)
    for (int c = r + 1; c < p; ++c) ata(r, c) = ata(c, r);
  // Fixed-capacity matrices: no heap allocation in this inner loop.
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 5, 5>;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 5, 1>;
  const Mat A = ata.topLeftCorner(p, p);
  const Vec bvec = atb.head(p);
  const Vec beta = Eigen::LDLT<Mat>(A).solve(bvec);
  if (!beta.allFinite()) return std::numeric_limits<double>::infinity();
  if (level) *level = beta[0];
  if (slope) *slope = p > 1 ? beta[1] : 0.0;
  if (coef) coef->assign(beta.data(), beta.data() + p);
  return std::max(0.0, xx - beta.dot(bvec));
}

}  // namespace

std::optional<HingeFit> FitHinge(std::span<const double> t, std::span<const double> x, std::size_t begin,
                                 std::size_t end, double tau_lo, double tau_hi, std::span<const double> powers,
                                 int direction) {
  end = std::min(end, t.size());
  if (end <= begin || end - begin < powers.size() + 3 || !(tau_hi >= tau_lo)) return std::nullopt;
  const double dt = (t[end - 1] - t[begin]) / static_cast<double>(end - begin - 1);
  // Grid at one sample, a finer one (1/8 sample) around the best node, then golden-section
  // refinement: the RSS is continuous and piecewise smooth in τ (its pieces change at sample
  // instants), so the one-sample grid cannot miss the basin.
  double best_tau = tau_lo, best = std::numeric_limits<double>::infinity();
  auto scan = [&](double from, double to, double step) {
    const int nodes = std::max(1, static_cast<int>(std::ceil((to - from) / step)));
    for (int k = 0; k <= nodes; ++k) {
      const double tau = std::min(to, from + k * step);
      const double r = HingeRss(t, x, begin, end, tau, powers, direction, nullptr, nullptr);
      if (r < best) {
        best = r;
        best_tau = tau;
      }
    }
  };
  scan(tau_lo, tau_hi, dt);
  scan(std::max(tau_lo, best_tau - dt), std::min(tau_hi, best_tau + dt), dt / 8);
  const double step = dt / 8;
  double a = std::max(tau_lo, best_tau - step), c = std::min(tau_hi, best_tau + step);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = c - g * (c - a), x2 = a + g * (c - a);
  double f1 = HingeRss(t, x, begin, end, x1, powers, direction, nullptr, nullptr);
  double f2 = HingeRss(t, x, begin, end, x2, powers, direction, nullptr, nullptr);
  for (int it = 0; it < 30 && c - a > dt * 2e-3; ++it) {  // 10 µs at 200 Hz
    if (f1 < f2) {
      c = x2;
      x2 = x1;
      f2 = f1;
      x1 = c - g * (c - a);
      f1 = HingeRss(t, x, begin, end, x1, powers, direction, nullptr, nullptr);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (c - a);
      f2 = HingeRss(t, x, begin, end, x2, powers, direction, nullptr, nullptr);
    }
  }
  const double tau_ref = (a + c) / 2;
  HingeFit fit;
  const double r_ref = HingeRss(t, x, begin, end, tau_ref, powers, direction, &fit.level, &fit.slope, &fit.beta);
  if (r_ref <= best) {
    fit.tau = tau_ref;
    fit.rss = r_ref;
  } else {
    fit.tau = best_tau;
    fit.rss = HingeRss(t, x, begin, end, best_tau, powers, direction, &fit.level, &fit.slope, &fit.beta);
  }
  return fit;
}

double PredictHinge(const HingeFit& fit, std::span<const double> powers, double t, int direction) {
  const double s = std::max(0.0, direction * (t - fit.tau));
  double v = fit.beta.empty() ? fit.level : fit.beta[0];
  for (std::size_t k = 0; k + 1 < fit.beta.size() && k < powers.size(); ++k)
    v += fit.beta[k + 1] * (s > 0 ? PowFast(s, powers[k]) : 0.0);
  return v;
}

}  // namespace graspkit::analysis
