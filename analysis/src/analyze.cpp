#include "graspkit/analysis/analyze.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <exception>
#include <system_error>

#include "graspkit/analysis/filter.hpp"
#include "graspkit/analysis/study_io.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/progress.hpp"

namespace graspkit::analysis {

void AnalyzeOptions::Validate() const {
  force.Validate();
  if (jobs < 0) throw InputError("options", 0, "jobs", "must be >= 0 (0 = all cores), got " + std::to_string(jobs));
}

namespace {

std::string OneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

}  // namespace

TrialResult AnalyzeTrial(const StudySpec& study, const TrialSpec& trial, const AnalyzeOptions& options) {
  TrialResult r;
  r.trial = trial.id;
  r.subject = trial.subject;
  r.condition = trial.condition;
  try {
    if (!trial.forces_csv) {
      r.notes.push_back("no forces.csv: force events do not apply");
      return r;
    }
    if (!study.forces) throw InputError((study.folder / "study.yaml").string(), 0, "forces", "missing; needed to read forces.csv");
    const ForceLog log = ReadForceLog(study, trial);
    const ForceEvents ev = AnalyzeForces(log, *study.forces, options.force);
    if (ev.index.contact) r.t_contact_index_s = ev.index.t_s;
    if (ev.thumb.contact) r.t_contact_thumb_s = ev.thumb.t_s;
    r.first_finger = ev.first_finger;
    r.pattern = ev.pattern;
    r.t_liftoff_s = ev.t_liftoff_s;
    r.first_force_mean_N = ev.first_force_mean_N;
    r.first_force_sd_N = ev.first_force_sd_N;
    r.first_force_samples = ev.first_force_samples;
    r.notes = ev.notes;
    if (!ev.failure.empty()) r.status = OneLine(log.file + ": " + ev.failure);
  } catch (const std::exception& e) {
    r.status = OneLine(e.what());
  }
  return r;
}

StudyResult AnalyzeStudy(const std::filesystem::path& study_dir, const AnalyzeOptions& options) {
  options.Validate();
  const Study study = LoadStudy(study_dir);
  const std::string study_yaml = (study_dir / "study.yaml").string();
  if (study.spec.forces && (options.force.lowpass_hz || options.force.lowpass_order)) {
    // A study-wide setting: refuse it once, with the study's rate, rather than in every trial.
    const auto& f = *study.spec.forces;
    DesignButterworthLowpass(options.force.lowpass_order.value_or(f.lowpass_order),
                             options.force.lowpass_hz.value_or(f.lowpass_hz), f.rate_hz, "--lowpass-hz (" + study_yaml + ")");
  }
  StudyResult out;
  out.study_dir = study_dir;
  out.name = study.spec.name;
  out.experiment = study.spec.experiment;
  for (const auto& t : study.trials)
    for (const auto& [k, v] : t.condition)
      if (std::find(out.condition_keys.begin(), out.condition_keys.end(), k) == out.condition_keys.end())
        out.condition_keys.push_back(k);
  for (const auto& k : options.group_by)
    if (std::find(out.condition_keys.begin(), out.condition_keys.end(), k) != out.condition_keys.end())
      out.group_by.push_back(k);

  out.trials.resize(study.trials.size());
  Progress progress("analyze", study.trials.size(), options.progress);
  auto body = [&] {
    tbb::parallel_for(std::size_t{0}, study.trials.size(), [&](std::size_t i) {
      out.trials[i] = AnalyzeTrial(study.spec, study.trials[i], options);
      progress.Tick();
    });
  };
  if (options.jobs > 0) {
    tbb::task_arena arena(options.jobs);
    arena.execute(body);
  } else {
    body();
  }
  progress.Finish();
  return out;
}

namespace {

void Opt(CsvWriter& w, const std::optional<double>& v) {
  if (v)
    w.Add(*v);
  else
    w.Empty();
}

std::string Joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
  return s;
}

bool Inside(const std::filesystem::path& child, const std::filesystem::path& parent) {
  std::error_code ec;
  const auto c = std::filesystem::weakly_canonical(std::filesystem::absolute(child), ec);
  const auto p = std::filesystem::weakly_canonical(std::filesystem::absolute(parent), ec);
  auto ci = c.begin();
  for (auto pi = p.begin(); pi != p.end(); ++pi, ++ci) {
    if (pi->empty()) continue;
    if (ci == c.end() || *ci != *pi) return false;
  }
  return true;
}

}  // namespace

std::vector<std::filesystem::path> WriteStudyTables(const StudyResult& r, const std::filesystem::path& out_dir) {
  if (!r.study_dir.empty() && Inside(out_dir, r.study_dir))
    throw InputError(out_dir.string(), 0, "--out",
                     "is inside the study folder " + r.study_dir.string() + "; outputs never go into an input folder");
  std::vector<std::filesystem::path> written;

  // trials.csv: FORMATS.md column order; a condition key that collides with a fixed column is
  // written as condition_<key>.
  static const std::vector<std::string> fixed = {
      "trial", "subject", "status", "first_finger", "pattern", "t_contact_index_s", "t_contact_thumb_s",
      "t_liftoff_s", "first_force_mean_N", "first_force_sd_N", "disp_first_mm", "disp_lift_mm", "disp_total_mm",
      "ratio_index", "theta1_range_deg", "theta2_range_deg", "theta3_range_deg", "theta4_range_deg",
      "theta5_range_deg", "first_finger_video", "t_contact_index_video_s", "t_contact_thumb_video_s", "notes"};
  auto key_column = [&](const std::string& k) {
    return std::find(fixed.begin(), fixed.end(), k) != fixed.end() ? "condition_" + k : k;
  };
  std::vector<std::string> header = {"trial", "subject"};
  for (const auto& k : r.condition_keys) header.push_back(key_column(k));
  header.insert(header.end(), fixed.begin() + 2, fixed.end());
  CsvWriter trials(header);
  for (const auto& t : r.trials) {
    trials.Row().Add(t.trial).Add(t.subject);
    for (const auto& k : r.condition_keys) trials.Add(t.Condition(k));
    trials.Add(t.status).Add(t.first_finger).Add(t.pattern);
    Opt(trials, t.t_contact_index_s);
    Opt(trials, t.t_contact_thumb_s);
    Opt(trials, t.t_liftoff_s);
    Opt(trials, t.first_force_mean_N);
    Opt(trials, t.first_force_sd_N);
    Opt(trials, t.disp_first_mm);
    Opt(trials, t.disp_lift_mm);
    Opt(trials, t.disp_total_mm);
    Opt(trials, t.ratio_index);
    for (const auto& th : t.theta_range_deg) Opt(trials, th);
    trials.Add(t.first_finger_video);
    Opt(trials, t.t_contact_index_video_s);
    Opt(trials, t.t_contact_thumb_video_s);
    trials.Add(Joined(t.notes));
  }
  written.push_back(out_dir / "trials.csv");
  trials.WriteAtomic(written.back());

  std::vector<std::string> fh = {"subject"};
  for (const auto& k : r.group_by) fh.push_back(key_column(k));
  fh.insert(fh.end(), {"index", "thumb", "both", "n"});
  CsvWriter ff(fh);
  for (const auto& c : CountFirstFingers(r)) {
    ff.Row().Add(c.subject);
    for (const auto& g : c.group) ff.Add(g);
    ff.Add(c.index).Add(c.thumb).Add(c.both).Add(c.n());
  }
  written.push_back(out_dir / "first_finger_counts.csv");
  ff.WriteAtomic(written.back());

  CsvWriter pat({"subject", "first_finger", "I", "II", "III", "n"});
  for (const auto& c : CountPatterns(r)) pat.Row().Add(c.subject).Add(c.first_finger).Add(c.I).Add(c.II).Add(c.III).Add(c.n());
  written.push_back(out_dir / "patterns.csv");
  pat.WriteAtomic(written.back());

  CsvWriter force({"subject", "finger", "mean_N", "sd_N", "n"});
  for (const auto& s : PoolFirstForce(r)) force.Row().Add(s.subject).Add(s.finger).Add(s.mean_N).Add(s.sd_N).Add(s.n);
  written.push_back(out_dir / "first_force.csv");
  force.WriteAtomic(written.back());
  return written;
}

}  // namespace graspkit::analysis
