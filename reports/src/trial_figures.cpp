#include "graspkit/reports/trial_figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/filter.hpp"
#include "graspkit/analysis/kinematics.hpp"
#include "graspkit/analysis/study_io.hpp"
#include "graspkit/analysis/video_trial.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/yaml_io.hpp"
#include "graspkit/reports/figure.hpp"

namespace graspkit::reports {
namespace fs = std::filesystem;

namespace {

struct Traces {
  std::vector<double> t, index, thumb, table;
  std::vector<double> raw_index, raw_thumb;  ///< as recorded (the close-up shows both)
};

Traces Filtered(const analysis::StudySpec& spec, const analysis::TrialSpec& trial) {
  const analysis::ForceLog log = analysis::ReadForceLog(spec, trial);
  const auto sos = analysis::DesignButterworthLowpass(spec.forces->lowpass_order, spec.forces->lowpass_hz, log.rate_hz);
  Traces tr;
  tr.t = log.t_s;
  tr.index = analysis::FiltFilt(sos, log.index_N);
  tr.thumb = analysis::FiltFilt(sos, log.thumb_N);
  tr.raw_index = log.index_N;
  tr.raw_thumb = log.thumb_N;
  if (!log.table_N.empty()) {
    std::vector<double> sum(log.t_s.size(), 0.0);
    for (const auto& c : log.table_N)
      for (std::size_t k = 0; k < c.size(); ++k) sum[k] += c[k];
    tr.table = analysis::FiltFilt(sos, sum);
  }
  return tr;
}

struct Range2 {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  void Add(const cv::Point2d& p) {
    x_lo = std::min(x_lo, p.x);
    x_hi = std::max(x_hi, p.x);
    y_lo = std::min(y_lo, p.y);
    y_hi = std::max(y_hi, p.y);
  }
  double Span() const { return x_lo <= x_hi ? std::max({x_hi - x_lo, y_hi - y_lo, 1e-3}) : 1.0; }
};

std::string ConditionText(const analysis::TrialResult& t) {
  std::string c;
  for (const auto& [k, v] : t.condition) {
    if (!c.empty()) c += ", ";
    // "30 g", "fast"; other keys keep their name ("designated thumb" is not "thumb first").
    c += k == "mass_g" ? v + " g" : k == "speed" ? v : k + " " + v;
  }
  return c;
}

}  // namespace

std::vector<ReportFigure> WriteMarkerTrajectoryFigures(const analysis::StudySpec& spec, const analysis::TrialSpec& trial,
                                                       const analysis::TrialResult& t, const fs::path& results_dir) {
  if (!spec.camera || spec.object.markers.empty() || (!trial.video && !trial.markers_csv)) return {};
  // The same tracking `grasp analyze` ran (default options), so the phases match trials.csv's
  // video instants; only the example trials are tracked again.
  const analysis::VideoTrialResult v = analysis::AnalyzeTrialVideo(spec, trial);
  if (v.status != "ok" || v.mm_per_px <= 0 || (!v.frame_contact_index && !v.frame_contact_thumb)) return {};
  // A contact before the video: no frame shows the object at rest, and frames before the contact
  // seen are not "before contact" (they were drawn as such): no trajectory figure.
  if (v.contact_before_video) return {};
  const int f1 = std::min(v.frame_contact_index.value_or(1 << 30), v.frame_contact_thumb.value_or(1 << 30));
  const int f2 = v.frame_contact_index && v.frame_contact_thumb ? std::max(*v.frame_contact_index, *v.frame_contact_thumb) : f1;
  const int fu = v.frame_liftoff.value_or(1 << 30);
  // Raw tracked rows (no gap filling: a hidden marker shows as a gap, never a made-up position).
  const analysis::MarkerSeries series = analysis::ToSeries(v.track.markers, v.track.frames);
  // Rest positions: mean over the frames before the first contact (as the displacement of
  // analysis::CalcObjectDisplacement), origin = the object's rest centre.
  std::map<std::string, cv::Point2d> rest;
  cv::Point2d centre(0, 0);
  for (const auto& m : spec.object.markers) {
    const auto it = series.xy.find(m);
    if (it == series.xy.end()) continue;
    cv::Point2d sum(0, 0);
    int n = 0;
    for (int k = std::max(0, f1 - 5); k < std::min(f1, series.n_frames); ++k)
      if (std::isfinite(it->second[static_cast<std::size_t>(k)].x)) {
        sum += it->second[static_cast<std::size_t>(k)];
        ++n;
      }
    for (int k = 0; n == 0 && k < series.n_frames; ++k)  // contact at frame 0: first sighting
      if (std::isfinite(it->second[static_cast<std::size_t>(k)].x)) {
        sum = it->second[static_cast<std::size_t>(k)];
        n = 1;
      }
    if (n == 0) continue;
    rest[m] = sum / n;
    centre += rest[m];
  }
  if (rest.empty()) return {};
  centre /= static_cast<double>(rest.size());
  const double s = v.mm_per_px;
  // Image rows grow downwards; the plot's y grows upwards (as seen from the camera above).
  auto to_mm = [&](const cv::Point2d& p) { return cv::Point2d((p.x - centre.x) * s, -(p.y - centre.y) * s); };

  // Phases (thesis Fig. 5.4: start red, one fingertip blue, both green; plus the lift after t_u).
  struct Phase {
    const char* label;
    int color;
    LineStyle style;
  };
  const Phase phases[4] = {{"before contact", 1, LineStyle::kSolid},
                           {"first contact t#d1#u..t#d2#u (one finger)", 0, LineStyle::kSolid},
                           {"grip t#d2#u..t#du#u (both fingers)", 2, LineStyle::kSolid},
                           {"lift after t#du#u", 6, LineStyle::kDashed}};
  auto phase_of = [&](int k) { return k < f1 ? 0 : k < f2 ? 1 : k < fu ? 2 : 3; };
  const std::string finger = t.first_finger.empty() ? v.first_finger_video : t.first_finger;
  const std::string first = finger == "both" ? "both at once" : finger + " first";
  const std::string who = t.trial + " (" + t.subject + (t.condition.empty() ? "" : ", " + ConditionText(t)) + ", " + first + ")";
  // Two views: the markers where they are on the object (layout), and each marker's displacement
  // from its own rest position (the few-mm motions of Fig. 5.4 are invisible at the layout's scale).
  std::vector<ReportFigure> out;
  for (const bool relative : {false, true}) {
    Figure fig(relative ? "Marker displacement, " + who : "Object markers, " + who,
               relative ? "\u0394x [mm] (image right)" : "x [mm] (image right)",
               relative ? "\u0394y [mm] (image up)" : "y [mm] (image up)");
    fig.SetEqualAspect().SetSize(900, 680);
    // The displacement view ends at lift-off (as disp_total_mm): in the air the markers also
    // spread by perspective as the object rises towards the camera, which is not displacement.
    const int n_phases = relative ? 3 : 4;
    // Legend entries first, in phase order (empty series: they draw nothing).
    // A phase the trial does not have (both fingers at once: no one-finger phase) gets no entry.
    const bool present[4] = {f1 > 0, f2 > f1, fu > f2, fu < series.n_frames};
    for (int p = 0; p < n_phases; ++p) {
      if (!present[p]) continue;
      Series key;
      key.label = phases[p].label;
      key.color = phases[p].color;
      key.style = phases[p].style;
      key.points = p < 3;
      key.point_scale = 0.45;
      key.width = p < 3 ? 1.5 : 2.0;
      fig.Add(std::move(key));
    }
    std::vector<std::pair<cv::Point2d, std::string>> labels;
    Range2 extent;
    for (const auto& [m, r0] : rest) {
      const auto& xy = series.xy.at(m);
      const cv::Point2d origin = relative ? to_mm(r0) : cv::Point2d(0, 0);
      cv::Point2d label_at = to_mm(r0) - origin;  // layout: at rest; displacement: at lift-off
      int label_phase = -1;
      // One polyline per phase and visible run; a phase's line runs on to the next phase's first
      // sample so that the path stays connected across phase changes. The lift is drawn first,
      // so the small early-phase motions stay on top of it.
      for (int p = n_phases - 1; p >= 0; --p) {
        std::vector<double> x, y;
        auto flush = [&] {
          if (x.empty()) return;
          Series ser;
          ser.x = std::move(x);
          ser.y = std::move(y);
          ser.color = phases[p].color;
          ser.style = phases[p].style;
          ser.points = p < 3;  // the lift as a dashed path only: it would hide the rest
          ser.point_scale = 0.45;
          ser.width = p < 3 ? 1.5 : 2.0;
          fig.Add(std::move(ser));
          x.clear();
          y.clear();
        };
        for (int k = 0; k < series.n_frames; ++k) {
          const auto& q = xy[static_cast<std::size_t>(k)];
          const bool in = phase_of(k) == p || (k > 0 && phase_of(k - 1) == p && phase_of(k) == p + 1);
          if (!in || !std::isfinite(q.x)) {
            flush();
            continue;
          }
          const cv::Point2d mm = to_mm(q) - origin;
          x.push_back(mm.x);
          y.push_back(mm.y);
          extent.Add(mm);
          if (relative && p >= label_phase) {  // the last visible position before the lift
            label_at = mm;
            label_phase = p;
          }
        }
        flush();
      }
      labels.emplace_back(label_at, m);
    }
    // Marker ids; ids that would print on top of each other (markers that moved alike) are
    // joined into one label "o1,o2,...".
    const double tol = 0.05 * extent.Span();
    std::vector<bool> used(labels.size(), false);
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (used[i]) continue;
      std::string text = labels[i].second;
      for (std::size_t j = i + 1; j < labels.size(); ++j)
        if (!used[j] && cv::norm(labels[j].first - labels[i].first) < tol) {
          text += "," + labels[j].second;
          used[j] = true;
        }
      fig.AddText(labels[i].first.x, labels[i].first.y, " " + text);
    }
    const std::string stem = std::string(relative ? "marker_disp_" : "markers_") + t.trial;
    fig.Save(results_dir / "figures" / stem);
    out.push_back(
        {"figures/" + stem + ".png",
         relative ? "Displacement of each object marker from its rest position, trial " + t.trial + " (" + first +
                        ") until lift-off, same phases and colours; the ids sit at the markers' positions at "
                        "lift-off (cf. thesis Fig. 5.4)"
                  : "Object marker trajectories of trial " + t.trial + " (" + first +
                        "), seen from the camera above, coloured by phase: before contact, first-contact phase "
                        "t1..t2 (one finger touches), grip t2..t_u (both fingers, until lift-off), lift after t_u; origin "
                        "= the object's centre at rest; a marker hidden by a finger has no points (cf. thesis Fig. 5.4)",
         "Object displacement"});
  }
  return out;
}

std::vector<ReportFigure> WriteTrialFigures(const analysis::StudyResult& r, const fs::path& results_dir) {
  std::vector<ReportFigure> out;
  if (r.study_dir.empty() || !fs::exists(r.study_dir / "study.yaml")) return out;
  analysis::StudySpec spec;
  try {
    spec = analysis::ReadStudyYaml(r.study_dir / "study.yaml");
  } catch (const std::exception&) {
    return out;
  }
  // Fig. 5.4: one marker-trajectory example per first finger (index, thumb, both), from the
  // first ok trial with each; a trial whose video no longer tracks is skipped for the next.
  if (spec.camera && !spec.object.markers.empty()) {
    for (const std::string finger : {"index", "thumb", "both"}) {
      int tries = 0;
      for (const auto& t : r.trials) {
        if (!t.ok() || t.first_finger != finger || !t.disp_total_mm || tries >= 3) continue;
        ++tries;
        try {
          const auto figs = WriteMarkerTrajectoryFigures(spec, analysis::ReadTrial(r.study_dir / t.trial), t, results_dir);
          if (!figs.empty()) {
            out.insert(out.end(), figs.begin(), figs.end());
            break;
          }
        } catch (const std::exception&) {
          continue;
        }
      }
    }
  }
  if (!spec.forces) return out;
  std::map<std::string, const analysis::TrialResult*> example;  // first ok trial per pattern
  for (const auto& t : r.trials)
    if (t.ok() && !t.pattern.empty() && !example.count(t.pattern)) example[t.pattern] = &t;
  Figure dfdt("dF/dt of the first finger after its contact, one trial per pattern", "time from first contact t#d1#u [s]",
              "dF/dt [N/s]");
  int color = 0;
  for (const auto& [pattern, t] : example) {
    Traces tr;
    try {
      tr = Filtered(spec, analysis::ReadTrial(r.study_dir / t->trial));
    } catch (const std::exception&) {
      continue;
    }
    Figure f("Forces of trial " + t->trial + " (" + t->subject + ", pattern " + pattern + ", " + t->first_finger + " first)",
             "time [s]", "force [N]");
    f.AddLine(tr.t, tr.index, "index").AddLine(tr.t, tr.thumb, "thumb");
    if (!tr.table.empty()) f.AddLine(tr.t, tr.table, "load cells (sum)", -1, LineStyle::kDashed);
    const double ti = t->t_contact_index_s.value_or(NAN), tt = t->t_contact_thumb_s.value_or(NAN);
    const double t1 = std::fmin(ti, tt), t2 = std::fmax(ti, tt);
    // Thesis notation (Fig. 5.8/5.9): t1 first contact, t2 the other finger's contact, t_u lift-off.
    if (std::isfinite(t1)) f.AddVLine(t1, "t#d1#u");
    if (std::isfinite(t2) && t2 > t1) f.AddVLine(t2, "t#d2#u");
    if (t->t_liftoff_s) f.AddVLine(*t->t_liftoff_s, "t#du#u");
    const std::string stem = "forces_" + t->trial;
    f.Save(results_dir / "figures" / stem);
    out.push_back({"figures/" + stem + ".png",
                   "Force trajectories of trial " + t->trial + " (zero-phase filtered as analysed) with t1 = first contact, "
                   "t2 = the other finger's contact and t_u = lift-off from the table (cf. thesis Fig. 5.8/5.9)",
                   "Contact force"});
    if (!std::isfinite(t1)) continue;
    // Fig. 5.9: close-up of the first contact, from a little before t1 to a little after t2,
    // raw and filtered, with the first-contact force the analysis averaged over t1..t2 (Fig. 5.10).
    {
      const double gap = std::isfinite(t2) && t2 > t1 ? t2 - t1 : 0.0;
      const double margin = std::clamp(0.5 * gap, 0.05, 0.3);
      const double lo = t1 - margin, hi = t1 + gap + margin;
      Traces w;
      for (std::size_t k = 0; k < tr.t.size(); ++k) {
        if (tr.t[k] < lo || tr.t[k] > hi) continue;
        w.t.push_back(tr.t[k]);
        w.index.push_back(tr.index[k]);
        w.thumb.push_back(tr.thumb[k]);
        w.raw_index.push_back(tr.raw_index[k]);
        w.raw_thumb.push_back(tr.raw_thumb[k]);
      }
      if (w.t.size() >= 2) {
        Figure c("First contact of trial " + t->trial + " (" + t->first_finger + " first, pattern " + pattern + ")", "time [s]",
                 "force [N]");
        // The legend says which line is which (it named only the filtered ones; the caption alone said dotted
        // = raw).
        c.AddLine(w.t, w.index, "index, filtered", 0).AddLine(w.t, w.thumb, "thumb, filtered", 1);
        c.AddLine(w.t, w.raw_index, "raw (dotted)", 0, LineStyle::kDotted)
            .AddLine(w.t, w.raw_thumb, "", 1, LineStyle::kDotted);
        if (t->first_force_mean_N && gap > 0)
          c.AddLine({t1, t2}, {*t->first_force_mean_N, *t->first_force_mean_N},
                    "mean t#d1#u..t#d2#u = " + FormatNumber(std::round(*t->first_force_mean_N * 1000) / 1000) + " N", 2,
                    LineStyle::kDashed);
        c.AddVLine(t1, "t#d1#u");
        if (gap > 0) {
          // t2's label goes beside the data, not at the top, where the legend box would hide it.
          double peak = 0;
          for (std::size_t k = 0; k < w.t.size(); ++k) peak = std::max({peak, w.index[k], w.thumb[k], w.raw_index[k], w.raw_thumb[k]});
          c.AddVLine(t2, "");
          c.AddText(t2 + 0.006 * (hi - lo), 0.9 * peak, "t#d2#u");
        }
        c.SetXRange(lo, hi);
        const std::string cstem = "forces_closeup_" + t->trial;
        c.Save(results_dir / "figures" / cstem);
        out.push_back({"figures/" + cstem + ".png",
                       "Close-up of the first contact of trial " + t->trial + ": raw (dotted) and zero-phase-filtered forces from " +
                           FormatNumber(std::round(margin * 1000) / 1000) + " s before t1 to as long after t2, with the first-contact "
                           "force averaged over t1..t2 (the first_force_mean_N of trials.csv; cf. thesis Fig. 5.9/5.10)",
                       "Contact force"});
      }
    }
    // dF/dt of the first finger from t1 to t2 (+ a little), by central differences of the
    // zero-phase-filtered force.
    const auto& f1 = t->first_finger == "thumb" ? tr.thumb : tr.index;
    const double t_end = std::isfinite(t2) && t2 > t1 + 0.05 ? t2 : t1 + 0.1;
    std::vector<double> x, y;
    for (std::size_t k = 1; k + 1 < tr.t.size(); ++k) {
      if (tr.t[k] < t1 - 0.05 || tr.t[k] > t_end) continue;
      x.push_back(tr.t[k] - t1);
      y.push_back((f1[k + 1] - f1[k - 1]) / (tr.t[k + 1] - tr.t[k - 1]));
    }
    dfdt.AddLine(x, y, "pattern " + pattern + " (" + t->trial + ")", color++);
  }
  if (!dfdt.empty()) {
    dfdt.AddHLine(0.0, "");
    dfdt.Save(results_dir / "figures" / "dfdt_patterns");
    out.push_back({"figures/dfdt_patterns.png", "Time derivative of the first finger's force, one example per pattern, from 0.05 s before "
                   "the first contact t1 to that trial's second contact t2 (t1 + 0.1 s when t2 follows within 0.05 s); the zero-phase filter "
                   "starts the rise slightly before t1 (cf. thesis Fig. 5.11)",
                   "Contact force"});
  }
  return out;
}

}  // namespace graspkit::reports

namespace graspkit::reports {
namespace {
// The report owns results/figures/: the figures of an earlier report into the same folder go
// first, so none is left that this one does not draw (an analysis of a displacement study, then
// of a finger-motion study, kept the first one's displacement and per-trial figures).
void ClearFigures(const std::filesystem::path& results_dir) {
  // The page first: killed while redrawing, a run left the earlier index.html linking figures
  // already deleted (28 of 40 broken images). No page is better than one that lies.
  std::error_code ec;
  std::filesystem::remove(results_dir / "index.html", ec);
  RemoveFilesWithExtensions(results_dir / "figures", {".png", ".svg"});
}
}  // namespace

void RemoveReport(const std::filesystem::path& results_dir) {
  ClearFigures(results_dir);
  std::error_code ec;
  std::filesystem::remove(results_dir / "index.html", ec);
  if (std::filesystem::is_directory(results_dir / "figures", ec) &&
      std::filesystem::is_empty(results_dir / "figures", ec))
    std::filesystem::remove(results_dir / "figures", ec);
}

ReportSummary WriteAnalysisReport(const analysis::StudyResult& r, const std::filesystem::path& results_dir,
                                  const std::string& title) {
  ClearFigures(results_dir);
  ReportExtras extras;
  extras.title = !title.empty() ? title : "Study report: " + (r.name.empty() ? r.study_dir.filename().string() : r.name);
  extras.inputs = {{"study", r.study_dir.string()},
                   {"experiment", r.experiment},
                   {"shard", std::to_string(r.shard_index) + "/" + std::to_string(r.shard_count)}};
  extras.figures = WriteTrialFigures(r, results_dir);
  return WriteStudyReport(results_dir, extras);
}
}  // namespace graspkit::reports

namespace graspkit::reports {
ReportSummary WriteReportFromResults(const std::filesystem::path& results_dir, const std::string& title) {
  // Before any figure: a folder named index.html failed the report after every figure was redrawn.
  CheckOutputNames(results_dir, {"index.html", "figures/"}, "RESULTS_DIR");
  const std::filesystem::path run_yaml = results_dir / "run.yaml";
  if (!std::filesystem::exists(run_yaml) || !std::filesystem::exists(results_dir / "trials.csv")) {
    ReportExtras extras;
    extras.title = title;
    ClearFigures(results_dir);
    return WriteStudyReport(results_dir, extras);  // tables from another tool: summary figures only
  }
  // The results as `grasp merge` reads them (one folder = one shard), so the per-trial figures
  // can go back to the study's recordings named in run.yaml, when that folder is still there.
  // allow_partial: a shard's folder keeps its I/N.
  const analysis::StudyResult r = analysis::MergeShards({results_dir}, /*allow_partial=*/true);
  ReportSummary s = WriteAnalysisReport(r, results_dir, title);
  std::error_code ec;
  if (!r.study_dir.empty() && !std::filesystem::exists(r.study_dir / "study.yaml", ec))
    s.notes.push_back(run_yaml.string() + ": study: '" + r.study_dir.string() +
                      "' is not there (moved, or a relative path from an older run.yaml): the per-trial "
                      "figures are left out");
  return s;
}
}  // namespace graspkit::reports
