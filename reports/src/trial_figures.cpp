#include "graspkit/reports/trial_figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "graspkit/analysis/filter.hpp"
#include "graspkit/analysis/study_io.hpp"
#include "graspkit/reports/figure.hpp"

namespace graspkit::reports {
namespace fs = std::filesystem;

namespace {

struct Traces {
  std::vector<double> t, index, thumb, table;
};

Traces Filtered(const analysis::StudySpec& spec, const analysis::TrialSpec& trial) {
  const analysis::ForceLog log = analysis::ReadForceLog(spec, trial);
  const auto sos = analysis::DesignButterworthLowpass(spec.forces->lowpass_order, spec.forces->lowpass_hz, log.rate_hz);
  Traces tr;
  tr.t = log.t_s;
  tr.index = analysis::FiltFilt(sos, log.index_N);
  tr.thumb = analysis::FiltFilt(sos, log.thumb_N);
  if (!log.table_N.empty()) {
    std::vector<double> sum(log.t_s.size(), 0.0);
    for (const auto& c : log.table_N)
      for (std::size_t k = 0; k < c.size(); ++k) sum[k] += c[k];
    tr.table = analysis::FiltFilt(sos, sum);
  }
  return tr;
}

}  // namespace

std::vector<ReportFigure> WriteTrialFigures(const analysis::StudyResult& r, const fs::path& results_dir) {
  std::vector<ReportFigure> out;
  if (r.study_dir.empty() || !fs::exists(r.study_dir / "study.yaml")) return out;
  analysis::StudySpec spec;
  try {
    spec = analysis::ReadStudyYaml(r.study_dir / "study.yaml");
  } catch (const std::exception&) {
    return out;
  }
  if (!spec.forces) return out;
  std::map<std::string, const analysis::TrialResult*> example;  // first ok trial per pattern
  for (const auto& t : r.trials)
    if (t.ok() && !t.pattern.empty() && !example.count(t.pattern)) example[t.pattern] = &t;
  Figure dfdt("dF/dt of the first finger after its contact, one trial per pattern", "time from first contact t1 [s]",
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
    if (std::isfinite(t1)) f.AddVLine(t1, "t0");
    if (std::isfinite(t2) && t2 > t1) f.AddVLine(t2, "t2");
    if (t->t_liftoff_s) f.AddVLine(*t->t_liftoff_s, "t_u");
    const std::string stem = "forces_" + t->trial;
    f.Save(results_dir / "figures" / stem);
    out.push_back({"figures/" + stem + ".png",
                   "Force trajectories of trial " + t->trial + " with t0, t2 and t_u (cf. thesis Fig. 5.8/5.9)",
                   "Contact force"});
    // dF/dt of the first finger from t1 to t2 (+ a little), by central differences of the
    // zero-phase-filtered force.
    if (!std::isfinite(t1)) continue;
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
    out.push_back({"figures/dfdt_patterns.png", "Time derivative of the first finger's force, one example per pattern (cf. thesis Fig. 5.11)",
                   "Contact force"});
  }
  return out;
}

}  // namespace graspkit::reports

namespace graspkit::reports {
ReportSummary WriteAnalysisReport(const analysis::StudyResult& r, const std::filesystem::path& results_dir) {
  ReportExtras extras;
  extras.title = "Study report: " + (r.name.empty() ? r.study_dir.filename().string() : r.name);
  extras.inputs = {{"study", r.study_dir.string()},
                   {"experiment", r.experiment},
                   {"shard", std::to_string(r.shard_index) + "/" + std::to_string(r.shard_count)}};
  extras.figures = WriteTrialFigures(r, results_dir);
  return WriteStudyReport(results_dir, extras);
}
}  // namespace graspkit::reports
