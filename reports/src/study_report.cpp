#include "graspkit/reports/study_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <tuple>

#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/results.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/names.hpp"
#include "graspkit/models/version.hpp"
#include "graspkit/models/yaml_io.hpp"
#include "graspkit/reports/html.hpp"

namespace graspkit::reports {
namespace fs = std::filesystem;

namespace {

double Num(const std::string& s) {
  if (s.empty()) return std::nan("");
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() ? v : std::nan("");
}

struct MeanSd {
  double mean = std::nan(""), sd = std::nan("");
  std::size_t n = 0;
};

MeanSd Stats(const std::vector<double>& v) {
  MeanSd m;
  std::vector<double> f;
  for (double x : v)
    if (std::isfinite(x)) f.push_back(x);
  m.n = f.size();
  if (f.empty()) return m;
  double s = 0;
  for (double x : f) s += x;
  m.mean = s / static_cast<double>(f.size());
  double q = 0;
  for (double x : f) q += (x - m.mean) * (x - m.mean);
  m.sd = f.size() > 1 ? std::sqrt(q / static_cast<double>(f.size() - 1)) : 0.0;
  return m;
}

// Column accessor over trials.csv; rows whose status is not "ok" are skipped by callers.
struct Trials {
  TextTable t;
  std::string Get(std::size_t r, const std::string& col) const {
    const int c = t.Column(col);
    return c < 0 ? std::string() : t.rows[r][static_cast<std::size_t>(c)];
  }
  bool Ok(std::size_t r) const { return Get(r, "status") == "ok"; }
  bool Has(const std::string& col) const { return t.Column(col) >= 0; }
};

// What the figures count and plot, as analysis::ReadTrialsCsv reads it (results from another tool
// come here without it): a label outside its classes drew figures for 'pinky' and 'IV', and `nan`
// reached the page.
void CheckTrials(const Trials& tr, const fs::path& file) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> labels = {
      {"first_finger", analysis::FirstFingerLabels()},
      {"first_finger_video", analysis::FirstFingerLabels()},
      {"pattern", analysis::PatternLabels()}};
  auto numeric = [](const std::string& c) {
    for (const char* end : {"_s", "_N", "_mm", "_deg"})
      if (c.size() > std::strlen(end) && c.compare(c.size() - std::strlen(end), std::string::npos, end) == 0)
        return true;
    return c == "ratio_index" || c == "first_force_samples";
  };
  for (std::size_t r = 0; r < tr.t.rows.size(); ++r) {
    const std::size_t line = r + 2;  // header on line 1; cells hold no line breaks
    for (const auto& [col, allowed] : labels) {
      const std::string v = tr.Get(r, col);
      if (!v.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end())
        throw InputError(file.string(), line, col,
                         "expected " + JoinNames(allowed, " | ") + " or an empty cell, got '" + v + "'");
    }
    for (std::size_t c = 0; c < tr.t.header.size(); ++c) {
      const std::string& v = tr.t.rows[r][c];
      if (v.empty() || !numeric(tr.t.header[c])) continue;
      if (!std::isfinite(Num(v)))
        throw InputError(file.string(), line, tr.t.header[c],
                         "expected a finite number or an empty cell, got '" + v + "'");
      // The pooling weight of Fig. 5.10 (as analysis::ReadTrialsCsv checks it): a count.
      if (tr.t.header[c] == "first_force_samples" &&
          !(Num(v) >= 0 && Num(v) == std::floor(Num(v)) && Num(v) < 1e12))
        throw InputError(file.string(), line, "first_force_samples",
                         "expected a whole number of samples >= 0, got " + FormatNumber(Num(v)));
    }
  }
}

std::vector<std::string> SortedUnique(const Trials& tr, const std::string& col, bool ok_only = true) {
  std::set<std::string> s;
  for (std::size_t r = 0; r < tr.t.rows.size(); ++r)
    if (!ok_only || tr.Ok(r)) {
      const std::string v = tr.Get(r, col);
      if (!v.empty()) s.insert(v);
    }
  std::vector<std::string> v(s.begin(), s.end());
  // Numeric-aware ordering (mass 30 before 230).
  std::stable_sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) {
    const double x = Num(a), y = Num(b);
    if (std::isfinite(x) && std::isfinite(y)) return x < y;
    return a < b;
  });
  return v;
}

class Writer {
 public:
  Writer(fs::path dir, ReportSummary* summary) : dir_(std::move(dir)), summary_(summary) {}
  void Save(const Figure& fig, const std::string& stem, const std::string& caption, const std::string& section) {
    if (fig.empty()) return;
    for (auto& p : fig.Save(dir_ / "figures" / stem)) summary_->files.push_back(p);
    figures.push_back({"figures/" + stem + ".png", caption, section});
    ++summary_->figures;
  }
  std::vector<ReportFigure> figures;

 private:
  fs::path dir_;
  ReportSummary* summary_;
};

void FirstForceFigure(const Trials& tr, Writer& w) {
  if (!tr.Has("first_force_mean_N")) return;
  const auto subjects = SortedUnique(tr, "subject");
  // The statistic first_force.csv holds (PoolMeanSd: all t1..t2 samples of the subject's trials,
  // Fig. 5.10 "averaged in time and trials"), from the per-trial mean, SD and sample count; the
  // figure showed the unweighted mean ± SD of the trial means under the same label (S2 thumb:
  // 0.077 N in the figure, 0.029 N in the table). Without first_force_samples (results from
  // another tool) every trial weighs the same and the title says so.
  const bool pooled = tr.Has("first_force_samples");
  Figure fig(pooled ? "First-contact force of the first finger (mean \u00b1 SD over time and trials)"
                    : "First-contact force of the first finger (mean \u00b1 SD of the trial means)",
             "subject", "force [N]");
  bool any = false;
  int color = 0;
  for (const std::string finger : {"index", "thumb"}) {
    std::vector<double> x, y, e;
    for (std::size_t si = 0; si < subjects.size(); ++si) {
      std::vector<double> v;
      std::vector<std::tuple<double, double, double>> parts;
      for (std::size_t r = 0; r < tr.t.rows.size(); ++r)
        if (tr.Ok(r) && tr.Get(r, "subject") == subjects[si] && tr.Get(r, "first_finger") == finger) {
          const double mean = Num(tr.Get(r, "first_force_mean_N"));
          if (!std::isfinite(mean)) continue;
          v.push_back(mean);
          const double sd = Num(tr.Get(r, "first_force_sd_N")), n = Num(tr.Get(r, "first_force_samples"));
          parts.emplace_back(std::isfinite(n) ? std::max(n, 1.0) : 1.0, mean, std::isfinite(sd) ? sd : 0.0);
        }
      if (v.empty()) continue;
      const MeanSd m = Stats(v);
      const auto [pm, psd] = analysis::PoolMeanSd(parts);
      x.push_back(static_cast<double>(si) + (finger == "index" ? -0.1 : 0.1));
      y.push_back(pooled ? pm : m.mean);
      e.push_back(pooled ? psd : m.sd);
    }
    if (!x.empty()) {
      fig.AddErrorBars(x, y, e, finger + " first", color);
      any = true;
    }
    ++color;
  }
  if (!any) return;
  fig.SetXCategories(subjects);
  w.Save(fig, "first_force",
         pooled
             ? "First-contact force mean \u00b1 SD per subject and first finger, over time and trials as in "
               "first_force.csv (cf. thesis Fig. 5.10)"
             : "First-contact force mean \u00b1 SD of the trial means per subject and first finger (no "
               "first_force_samples column to pool the samples by; cf. thesis Fig. 5.10)",
         "Contact force");
}

void PatternFigures(const Trials& tr, Writer& w) {
  if (!tr.Has("pattern")) return;
  const auto subjects = SortedUnique(tr, "subject");
  for (const std::string finger : {"index", "thumb", "both"}) {
    std::vector<std::vector<double>> counts(3, std::vector<double>(subjects.size(), 0.0));
    std::size_t total = 0;
    for (std::size_t r = 0; r < tr.t.rows.size(); ++r) {
      if (!tr.Ok(r) || tr.Get(r, "first_finger") != finger) continue;
      const std::string p = tr.Get(r, "pattern");
      const int pi = p == "I" ? 0 : p == "II" ? 1 : p == "III" ? 2 : -1;
      if (pi < 0) continue;
      const auto it = std::find(subjects.begin(), subjects.end(), tr.Get(r, "subject"));
      counts[static_cast<std::size_t>(pi)][static_cast<std::size_t>(it - subjects.begin())] += 1;
      ++total;
    }
    if (total == 0) continue;
    Figure fig("dF/dt pattern occurrence, " + finger + " first", "subject", "trials");
    fig.SetBars(subjects, {"I rising", "II both rising", "III flat/oscillating"}, counts).SetIntegerY();
    w.Save(fig, "patterns_" + finger, "Pattern occurrence per subject for " + finger +
                                          "-first trials (cf. thesis Fig. 5.12/5.13)", "Contact force");
  }
}

void FirstFingerFigure(const Trials& tr, Writer& w) {
  if (!tr.Has("first_finger")) return;
  const bool by_speed = tr.Has("speed");
  const auto subjects = SortedUnique(tr, "subject");
  std::vector<std::string> cats;
  std::vector<std::pair<std::string, std::string>> keys;
  const auto speeds = by_speed ? SortedUnique(tr, "speed") : std::vector<std::string>{""};
  for (const auto& s : subjects)
    for (const auto& sp : speeds) {
      cats.push_back(sp.empty() ? s : s + " " + sp);
      keys.emplace_back(s, sp);
    }
  std::vector<std::vector<double>> counts(3, std::vector<double>(cats.size(), 0.0));
  std::size_t total = 0;
  for (std::size_t r = 0; r < tr.t.rows.size(); ++r) {
    if (!tr.Ok(r)) continue;
    const std::string f = tr.Get(r, "first_finger");
    const int fi = f == "index" ? 0 : f == "thumb" ? 1 : f == "both" ? 2 : -1;
    if (fi < 0) continue;
    const auto k = std::make_pair(tr.Get(r, "subject"), by_speed ? tr.Get(r, "speed") : std::string());
    const auto it = std::find(keys.begin(), keys.end(), k);
    if (it == keys.end()) continue;
    counts[static_cast<std::size_t>(fi)][static_cast<std::size_t>(it - keys.begin())] += 1;
    ++total;
  }
  if (total == 0) return;
  // Recordings that start with both fingers already on the object (the finger-motion squeeze of
  // §5.3: both contacts at t = 0) have no first contact to count: an all-"both" figure would
  // only restate the protocol.
  bool held_from_start = true;
  for (std::size_t r = 0; r < tr.t.rows.size() && held_from_start; ++r) {
    if (!tr.Ok(r)) continue;
    held_from_start = tr.Get(r, "first_finger") == "both" && tr.Get(r, "t_contact_index_s") == "0" &&
                      tr.Get(r, "t_contact_thumb_s") == "0";
  }
  if (held_from_start) return;
  Figure fig(by_speed ? "First finger to touch, per subject and speed" : "First finger to touch, per subject",
             by_speed ? "subject, speed" : "subject", "trials");
  fig.SetBars(cats, {"index", "thumb", "both"}, counts).SetIntegerY();
  w.Save(fig, "first_finger", "First finger per subject" + std::string(by_speed ? " and speed" : "") +
                                  " (cf. thesis Table 5.1)", "Contact force");
}

void DisplacementFigures(const Trials& tr, Writer& w) {
  if (!tr.Has("disp_first_mm") && !tr.Has("disp_total_mm")) return;
  const std::string mass_col = tr.Has("mass_g") ? "mass_g" : "";
  const std::string speed_col = tr.Has("speed") ? "speed" : "";
  const auto masses = mass_col.empty() ? std::vector<std::string>{""} : SortedUnique(tr, mass_col);
  const auto speeds = speed_col.empty() ? std::vector<std::string>{""} : SortedUnique(tr, speed_col);
  auto collect = [&](const std::string& col, const std::string& m, const std::string& s, const std::string& subject = "",
                     const std::string& finger = "") {
    std::vector<double> v;
    for (std::size_t r = 0; r < tr.t.rows.size(); ++r)
      if (tr.Ok(r) && (m.empty() || tr.Get(r, mass_col) == m) && (s.empty() || tr.Get(r, speed_col) == s) &&
          (subject.empty() || tr.Get(r, "subject") == subject) && (finger.empty() || tr.Get(r, "first_finger") == finger))
        v.push_back(Num(tr.Get(r, col)));
    return Stats(v);
  };
  // One mass and no speed (the contact-force study): per subject instead, as the thesis's
  // displacement table of §5.3 (one bar "all" says nothing).
  const auto subjects = SortedUnique(tr, "subject");
  if (masses.size() == 1 && speeds.size() == 1 && subjects.size() > 1) {
    std::vector<double> v, e;
    bool any = false;
    for (const auto& sub : subjects) {
      const MeanSd st = collect("disp_total_mm", masses[0], speeds[0], sub);
      v.push_back(st.mean);
      e.push_back(st.sd);
      any = any || st.n > 0;
    }
    if (any) {
      Figure fig("Object displacement per subject (mean \u00b1 SD)", "subject", "displacement [mm]");
      fig.SetBars(subjects, {"before contact \u2192 lift-off"}, {v}, {e});
      w.Save(fig, "displacement", "Object displacement from rest to lift-off per subject (cf. thesis Table 5.2 of \u00a75.3)",
             "Object displacement");
    }
  } else {
    // Fig. 5.3: total displacement by mass (categories) and speed (bar groups).
    std::vector<std::vector<double>> vals, errs;
    std::vector<std::string> groups;
    bool any = false;
    for (const auto& s : speeds) {
      std::vector<double> v, e;
      for (const auto& m : masses) {
        const MeanSd st = collect("disp_total_mm", m, s);
        v.push_back(st.mean);
        e.push_back(st.sd);
        any = any || st.n > 0;
      }
      vals.push_back(v);
      errs.push_back(e);
      groups.push_back(s.empty() ? "all" : s);
    }
    if (any) {
      std::vector<std::string> cats;
      for (const auto& m : masses) cats.push_back(m.empty() ? "all" : m + " g");
      Figure fig("Object displacement by mass and speed (mean \u00b1 SD)", "object mass", "displacement [mm]");
      fig.SetBars(cats, groups, vals, errs);
      w.Save(fig, "displacement", "Object displacement by mass and speed (cf. thesis Fig. 5.3, Table 5.2)",
             "Object displacement");
    }
    // Fig. 5.5 per condition (several masses or speeds).
    {
    std::vector<std::string> cats;
    std::vector<double> first, lift, first_e, lift_e;
    bool any_phase = false;
    for (const auto& m : masses)
      for (const auto& s : speeds) {
        const MeanSd a = collect("disp_first_mm", m, s), b = collect("disp_lift_mm", m, s);
        std::string c = m.empty() ? "" : m + " g";
        if (!s.empty()) c += (c.empty() ? "" : "\n") + s;  // two lines: 8 conditions side by side
        cats.push_back(c.empty() ? "all" : c);
        first.push_back(a.mean);
        first_e.push_back(a.sd);
        lift.push_back(b.mean);
        lift_e.push_back(b.sd);
        any_phase = any_phase || a.n > 0 || b.n > 0;
      }
    if (any_phase) {
      Figure fig("Object displacement per phase (mean \u00b1 SD)", "condition", "displacement [mm]");
      fig.SetBars(cats, {"first-contact phase t#d1#u..t#d2#u", "lift-up phase t#d2#u..t#du#u"}, {first, lift}, {first_e, lift_e});
      w.Save(fig, "displacement_phase", "Displacement in the first-contact phase (t1..t2, one finger on the object) and the "
                                        "lift-up phase (t2 to lift-off t_u) per condition (cf. thesis Fig. 5.5)",
             "Object displacement");
    }
    }
  }
  // Fig. 5.5 proper: the same two phases by the finger that touched first (thumb first left,
  // index first right in the thesis).
  {
    std::vector<std::string> cats;
    std::vector<double> first, lift, first_e, lift_e;
    bool any = false;
    for (const std::string finger : {"thumb", "index", "both"}) {
      const MeanSd a = collect("disp_first_mm", "", "", "", finger), b = collect("disp_lift_mm", "", "", "", finger);
      if (a.n == 0 && b.n == 0) continue;
      cats.push_back(finger == "both" ? "both at once (n=" + std::to_string(std::max(a.n, b.n)) + ")"
                                      : finger + " first (n=" + std::to_string(std::max(a.n, b.n)) + ")");
      first.push_back(a.mean);
      first_e.push_back(a.sd);
      lift.push_back(b.mean);
      lift_e.push_back(b.sd);
      any = true;
    }
    if (any) {
      Figure fig("Object displacement per phase by first finger (mean \u00b1 SD)", "first finger", "displacement [mm]");
      fig.SetBars(cats, {"first-contact phase t#d1#u..t#d2#u", "lift-up phase t#d2#u..t#du#u"}, {first, lift}, {first_e, lift_e});
      w.Save(fig, "displacement_phase_finger",
             "Displacement in the first-contact and lift-up phases by the finger that touched first, all conditions "
             "pooled (cf. thesis Fig. 5.5: thumb first left, index first right)",
             "Object displacement");
    }
  }
}

// A subset of the trials for the finger-motion figures: all of them (no label) or one condition.
struct FingerMotionSubset {
  std::function<bool(std::size_t)> keep;  // trials.csv row → in the subset
  std::string stem_suffix;                // appended to the figure files' stems
  std::string label;                      // "" = all trials pooled; else the condition, e.g. "with vision"
  std::string cf_ratio, cf_theta;         // the thesis figures they correspond to
};

// One ratio figure and one segment-angle figure over the subset's ok trials (none when it has none).
void FingerMotionFiguresOf(const Trials& tr, Writer& w, const FingerMotionSubset& sub) {
  const std::string title_suffix = sub.label.empty() ? "" : ", " + sub.label;
  const std::string caption_scope = sub.label.empty() ? "all conditions pooled" : sub.label;
  const auto subjects = SortedUnique(tr, "subject");
  const auto use = [&](std::size_t r, const std::string& s) {
    return tr.Ok(r) && tr.Get(r, "subject") == s && sub.keep(r);
  };
  if (tr.Has("ratio_index")) {
    std::vector<double> x, y, e;
    for (std::size_t si = 0; si < subjects.size(); ++si) {
      std::vector<double> v;
      for (std::size_t r = 0; r < tr.t.rows.size(); ++r)
        if (use(r, subjects[si]) && !tr.Get(r, "ratio_index").empty())
          v.push_back(Num(tr.Get(r, "ratio_index")));
      const MeanSd m = Stats(v);
      if (m.n == 0) continue;
      x.push_back(static_cast<double>(si));
      y.push_back(m.mean);
      e.push_back(m.sd);
    }
    if (!x.empty()) {
      Figure fig("Index share of fingertip travel" + title_suffix + " (mean \u00b1 SD)", "subject",
                 "index : (index + thumb) travel");
      fig.AddErrorBars(x, y, e, "index ratio", 0).AddHLine(0.5, "equal travel").SetXCategories(subjects).SetYRange(0, 1.05);
      w.Save(fig, "finger_ratio" + sub.stem_suffix,
             "Fingertip travel ratio index:thumb per subject, " + caption_scope + " (cf. thesis " +
                 sub.cf_ratio + ")",
             "Finger motion");
    }
  }
  std::vector<std::vector<double>> vals, errs;
  bool any = false;
  std::vector<std::string> cats;
  for (int k = 1; k <= 5; ++k) cats.push_back("\u03b8" + std::to_string(k));
  for (const auto& s : subjects) {
    std::vector<double> v, e;
    for (int k = 1; k <= 5; ++k) {
      std::vector<double> xs;
      const std::string col = "theta" + std::to_string(k) + "_range_deg";
      if (!tr.Has(col)) continue;
      for (std::size_t r = 0; r < tr.t.rows.size(); ++r)
        if (use(r, s) && !tr.Get(r, col).empty()) xs.push_back(Num(tr.Get(r, col)));
      const MeanSd m = Stats(xs);
      v.push_back(m.mean);
      e.push_back(m.sd);
      any = any || m.n > 0;
    }
    vals.push_back(v);
    errs.push_back(e);
  }
  if (any && vals.size() == subjects.size() && !vals.empty() && vals[0].size() == 5) {
    // theta*_range_deg is signed: θ(end) − θ(start) of the squeeze (analysis/kinematics.hpp).
    Figure fig("Segment-angle change during the squeeze" + title_suffix + " (mean \u00b1 SD)",
               "segment angle", "\u03b8(end) \u2212 \u03b8(start) [deg]");
    fig.SetBars(cats, subjects, vals, errs);
    fig.AddHLine(0.0, "");
    w.Save(fig, "theta_ranges" + sub.stem_suffix,
           "Change of the segment angles \u03b81..\u03b85 from the start to the end of the squeeze per "
           "subject, " +
               caption_scope + ", signed (trials.csv theta*_range_deg; cf. thesis " + sub.cf_theta + ")",
           "Finger motion");
  }
}

void FingerMotionFigures(const Trials& tr, Writer& w) {
  FingerMotionFiguresOf(tr, w,
                        {[](std::size_t) { return true; }, "", "", "Fig. 5.17/5.18", "Fig. 5.20/5.21"});
  // The thesis draws the two vision conditions apart: without (Fig. 5.17, 5.20), with (5.18, 5.21).
  if (!tr.Has("vision")) return;
  for (const std::string v : {"false", "true"}) {
    const bool with = v == "true";
    FingerMotionFiguresOf(tr, w,
                          {[&](std::size_t r) { return tr.Get(r, "vision") == v; }, "_vision_" + v,
                           with ? "with vision" : "without vision", with ? "Fig. 5.18" : "Fig. 5.17",
                           with ? "Fig. 5.21" : "Fig. 5.20"});
  }
}

}  // namespace

ReportSummary WriteStudyReport(const fs::path& results_dir, const ReportExtras& extras) {
  ReportSummary summary;
  const fs::path trials_csv = results_dir / "trials.csv";
  if (!fs::exists(trials_csv)) throw InputError(trials_csv.string(), "no trials.csv in the results folder (run `grasp analyze` first)");
  Trials tr{ReadCsvText(trials_csv)};
  CheckTrials(tr, trials_csv);
  Writer w(results_dir, &summary);
  FirstFingerFigure(tr, w);
  FirstForceFigure(tr, w);
  PatternFigures(tr, w);
  DisplacementFigures(tr, w);
  FingerMotionFigures(tr, w);

  std::vector<ReportFigure> figures = extras.figures;
  summary.figures += extras.figures.size();  // every figure the page shows
  figures.insert(figures.end(), w.figures.begin(), w.figures.end());

  HtmlPage page(extras.title.empty() ? "graspkit study report" : extras.title);
  std::vector<std::pair<std::string, std::string>> inputs = extras.inputs;
  inputs.emplace_back("results folder", results_dir.string());
  inputs.emplace_back("trials", std::to_string(tr.t.rows.size()));
  std::vector<std::pair<std::string, std::string>> settings;  // run.yaml's options: (ReadRunOptions)
  if (const fs::path run_yaml = results_dir / "run.yaml"; fs::exists(run_yaml)) {
    const std::string by = GetOr<std::string>(LoadYamlFile(run_yaml), "toolkit", run_yaml.string(), "");
    if (!by.empty()) inputs.emplace_back("analysed by", by);
    settings = analysis::ReadRunOptions(run_yaml);
  }
  inputs.emplace_back("toolkit", ToolkitId());
  page.Heading("Inputs").KeyValues(inputs);
  if (!settings.empty()) page.Heading("Analysis settings").KeyValues(settings);

  // Failed trials and why.
  TextTable failed{{"trial", "status"}, {}};
  for (std::size_t r = 0; r < tr.t.rows.size(); ++r)
    if (!tr.Ok(r)) failed.rows.push_back({tr.Get(r, "trial"), tr.Get(r, "status")});
  summary.failed_trials = failed.rows.size();
  page.Heading("Failed trials");
  if (failed.rows.empty()) page.Paragraph("None: every trial was analysed.");
  else page.Table(failed, std::to_string(failed.rows.size()) + " trial(s) could not be analysed");

  std::vector<std::string> sections;
  for (const auto& f : figures)
    if (std::find(sections.begin(), sections.end(), f.section) == sections.end()) sections.push_back(f.section);
  for (const auto& sec : sections) {
    page.Heading(sec.empty() ? "Figures" : sec);
    for (const auto& f : figures)
      if (f.section == sec) page.Figure(f.file, f.caption);
  }
  page.Heading("Tables");
  for (const auto& name : analysis::StudyTableNames()) {  // when present, in this order
    const fs::path p = results_dir / name;
    if (!fs::exists(p)) continue;
    page.Table(ReadCsvText(p), name);
    ++summary.tables;
  }
  page.Write(results_dir / "index.html");
  summary.files.push_back(results_dir / "index.html");
  return summary;
}

}  // namespace graspkit::reports
