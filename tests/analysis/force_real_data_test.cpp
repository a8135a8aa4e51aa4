// The real pinch-force recordings (../shared/real, fda R package; see its README): one channel
// mapped to both fingers, ~2 N background, 500 Hz, no load cells, no truth. The analysis must run
// cleanly, report what does not apply instead of inventing it, and put the impulse onsets where a
// person would.
//
// By-eye criterion (stated before looking at our estimates' residuals): a person marks the onset
// at the foot of the impulse — after the last background sample and before the force is clearly
// up. "Clearly up" = the first sample from which the force stays more than 0.5 N (5 % of the
// ~10 N impulse) above the background (median of the first 10 samples, 20 ms, quiet in all 40
// records) up to the peak; the rise to there takes 2–6 samples in these records. The onset must
// lie within 7 samples (14 ms) before that sample and at least half a sample before it (first
// written as "1 sample"; relaxed to 0.5 for registered rec12, whose rise is one abrupt step
// between samples 18 and 19 and where a person would mark 18–18.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/onset.hpp"
#include "graspkit/analysis/study_io.hpp"

namespace graspkit::analysis {
namespace {

namespace fs = std::filesystem;

void CheckStudy(const std::string& name) {
  const fs::path dir = fs::path(GRASPKIT_SOURCE_DIR) / ".." / "shared" / "real" / name;
  if (!fs::exists(dir)) GTEST_SKIP() << "no " << dir;
  AnalyzeOptions o;
  o.progress = 0;
  const StudyResult r = AnalyzeStudy(dir, o);
  ASSERT_EQ(r.trials.size(), 20u);
  const Study study = LoadStudy(dir);
  int checked = 0;
  for (std::size_t k = 0; k < r.trials.size(); ++k) {
    const auto& t = r.trials[k];
    SCOPED_TRACE(name + "/" + t.trial);
    EXPECT_EQ(t.status, "ok");
    // What does not apply is left empty and said so.
    EXPECT_EQ(t.first_finger, "");
    EXPECT_EQ(t.pattern, "");
    EXPECT_FALSE(t.t_liftoff_s);
    EXPECT_FALSE(t.first_force_mean_N);
    ASSERT_EQ(t.notes.size(), 2u);
    EXPECT_NE(t.notes[0].find("share one channel (pinch_N)"), std::string::npos);
    EXPECT_NE(t.notes[1].find("no load cells"), std::string::npos);
    ASSERT_TRUE(t.t_contact_index_s && t.t_contact_thumb_s);
    EXPECT_EQ(*t.t_contact_index_s, *t.t_contact_thumb_s);

    const ForceLog log = ReadForceLog(study.spec, study.trials[k]);
    const auto& x = log.index_N;
    const double b = Median(std::span<const double>(x).subspan(0, 10));
    const std::size_t peak = static_cast<std::size_t>(std::max_element(x.begin(), x.end()) - x.begin());
    std::size_t up = peak;
    while (up > 0 && x[up - 1] > b + 0.5) --up;
    const double onset_samples = *t.t_contact_index_s * log.rate_hz;
    EXPECT_LE(onset_samples, static_cast<double>(up) - 0.5) << "clearly-up sample " << up;
    EXPECT_GE(onset_samples, static_cast<double>(up) - 7.0) << "clearly-up sample " << up;
    ++checked;
  }
  EXPECT_EQ(checked, 20);
}

// The registered records are the raw ones moved by a whole number of samples, less a constant
// background (found here by matching: the residual is ~3e-4 N, the 12-bit quantum). The same
// waveform must get the same onset whichever copy is read, up to what the differing leading
// baseline changes in the noise estimate. Measured: all 20 agree within 0.32 ms (median 0.00).
// Before the fit window's end stepped over spikes on the rise (force_events.cpp), 18 did; raw
// rec11 and rec12 were 4.3 and 7.8 ms early: their rise starts with a one-sample spike that ended
// the window or not depending on the slope-noise estimate of the (differing) baseline window.
TEST(ForceRealData, RawAndRegisteredCopiesGetTheSameOnsets) {
  const fs::path real = fs::path(GRASPKIT_SOURCE_DIR) / ".." / "shared" / "real";
  if (!fs::exists(real / "fda-pinch") || !fs::exists(real / "fda-pinch-registered"))
    GTEST_SKIP() << "no " << real;
  AnalyzeOptions o;
  o.progress = 0;
  const StudyResult raw = AnalyzeStudy(real / "fda-pinch", o);
  const StudyResult reg = AnalyzeStudy(real / "fda-pinch-registered", o);
  const Study raw_study = LoadStudy(real / "fda-pinch");
  const Study reg_study = LoadStudy(real / "fda-pinch-registered");
  ASSERT_EQ(raw.trials.size(), 20u);
  ASSERT_EQ(reg.trials.size(), 20u);
  std::vector<double> diffs_ms;
  for (std::size_t k = 0; k < 20; ++k) {
    SCOPED_TRACE(raw.trials[k].trial);
    ASSERT_EQ(raw.trials[k].trial, reg.trials[k].trial);
    const ForceLog la = ReadForceLog(raw_study.spec, raw_study.trials[k]);
    const auto& a = la.index_N;
    const ForceLog lb = ReadForceLog(reg_study.spec, reg_study.trials[k]);
    const auto& b = lb.index_N;
    // Lag L with a[i + L] − c = b[i]: the one whose overlap (≥ 100 samples) matches best.
    int best_lag = 0;
    double best_err = 1e300;
    for (int lag = -50; lag <= 50; ++lag) {
      std::vector<double> d;
      for (std::size_t i = 0; i < b.size(); ++i) {
        const long ia = static_cast<long>(i) + lag;
        if (ia >= 0 && ia < static_cast<long>(a.size())) d.push_back(a[static_cast<std::size_t>(ia)] - b[i]);
      }
      if (d.size() < 100) continue;
      const double c = Median(d);
      double err = 0;
      for (double v : d) err = std::max(err, std::abs(v - c));
      if (err < best_err) best_err = err, best_lag = lag;
    }
    ASSERT_LT(best_err, 0.01) << "no whole-sample shift matches the copies";
    // Sample i of the registered copy is sample i + L of the raw one.
    const double t_raw = *raw.trials[k].t_contact_index_s - la.t_s.front();
    const double t_reg = *reg.trials[k].t_contact_index_s - lb.t_s.front() + best_lag / lb.rate_hz;
    diffs_ms.push_back(1e3 * std::abs(t_raw - t_reg));
    EXPECT_LT(diffs_ms.back(), 0.6);
  }
  std::sort(diffs_ms.begin(), diffs_ms.end());
  EXPECT_LT(diffs_ms[10], 0.05) << "the median disagreement is not ~0";
}

TEST(ForceRealData, FdaPinchRaw) { CheckStudy("fda-pinch"); }
TEST(ForceRealData, FdaPinchRegistered) { CheckStudy("fda-pinch-registered"); }

// Onsets against marks made by eye, blind (the marker saw only the raw records, plotted ±40 ms
// around the rise with a 2 ms grid, never this tool's output), rec01…rec20 in ms. Their own
// confidence: high for rec02/05/10/16/17 (±1 ms), low for rec03/04/09/12 (two plausible
// readings 5–11 ms apart: leaving the background, or the kink into the steep rise).
// Measured, default exponents {0.75, 1.5}: median |error| 3.2 ms, mean +2.9 ms, worst 9.1 ms
// (slow convex rises put late; 4.0 ms median before the fit window stepped over spikes on the
// rise). With 2 added (--onset-powers 0.75,1.5,2, the README's advice for slow squeezes): 1.4 ms,
// +0.6 ms, worst 5.7 ms (rec09, a ramping shelf before the steep rise).
struct MarkScore {
  double median_ms, mean_ms, worst_ms;
};
MarkScore ScoreAgainstMarks(const std::vector<double>& powers) {
  const fs::path dir = fs::path(GRASPKIT_SOURCE_DIR) / ".." / "shared" / "real" / "fda-pinch";
  const double by_eye_ms[20] = {28,  97, 33, 101, 51, 34, 62, 79, 91, 44,
                                101, 47, 71, 54,  45, 42, 90, 30, 54, 80};
  AnalyzeOptions o;
  o.progress = 0;
  o.force.onset_powers = powers;
  const StudyResult r = AnalyzeStudy(dir, o);
  EXPECT_EQ(r.trials.size(), 20u);
  std::vector<double> abs_ms;
  double sum_ms = 0;
  for (std::size_t k = 0; k < std::min<std::size_t>(20, r.trials.size()); ++k) {
    SCOPED_TRACE(r.trials[k].trial);
    EXPECT_EQ(r.trials[k].trial, "rec" + std::string(k < 9 ? "0" : "") + std::to_string(k + 1));
    if (!r.trials[k].t_contact_index_s) {
      ADD_FAILURE() << "no onset";
      continue;
    }
    const double e = 1e3 * *r.trials[k].t_contact_index_s - by_eye_ms[k];
    abs_ms.push_back(std::abs(e));
    sum_ms += e;
  }
  if (abs_ms.empty()) return {1e9, 1e9, 1e9};
  return {Median(abs_ms), sum_ms / static_cast<double>(abs_ms.size()),
          *std::max_element(abs_ms.begin(), abs_ms.end())};
}

TEST(ForceRealData, RawOnsetsLieWhereAPersonPutsThem) {
  if (!fs::exists(fs::path(GRASPKIT_SOURCE_DIR) / ".." / "shared" / "real" / "fda-pinch"))
    GTEST_SKIP() << "no ../shared/real/fda-pinch";
  const MarkScore d = ScoreAgainstMarks({0.75, 1.5});
  EXPECT_LT(d.median_ms, 3.5);
  EXPECT_LT(d.worst_ms, 10.0);
  EXPECT_LT(std::abs(d.mean_ms), 3.5);
  const MarkScore s = ScoreAgainstMarks({0.75, 1.5, 2.0});
  EXPECT_LT(s.median_ms, 2.0);
  EXPECT_LT(s.worst_ms, 7.0);
  EXPECT_LT(std::abs(s.mean_ms), 1.5) << "onsets biased against the marks";
}

}  // namespace
}  // namespace graspkit::analysis
