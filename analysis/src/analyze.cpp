#include "graspkit/analysis/analyze.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <system_error>

#include "graspkit/analysis/csv.hpp"
#include "graspkit/analysis/filter.hpp"
#include "graspkit/analysis/study_io.hpp"
#include "graspkit/analysis/video_io.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/names.hpp"
#include "graspkit/models/progress.hpp"
#include "graspkit/models/version.hpp"
#include "graspkit/models/yaml_io.hpp"

namespace graspkit::analysis {

void AnalyzeOptions::Validate() const {
  force.Validate();
  if (jobs < 0) throw InputError("options", 0, "jobs", "must be >= 0 (0 = all cores), got " + std::to_string(jobs));
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw InputError("options", 0, "shard", "expected I/N with 0 <= I < N, got " + std::to_string(shard_index) + "/" +
                                                std::to_string(shard_count));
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
  if (!trial.load_error.empty()) {
    r.status = OneLine(trial.load_error);
    return r;
  }
  try {
    if (trial.forces_csv) {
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
    } else if (!trial.video && !trial.markers_csv) {
      // As `grasp validate` says it: such a trial was "ok" with every column empty.
      throw InputError(
          (trial.folder / "trial.yaml").string(), 0, "files",
          "trial has no data: expected forces.csv, video.* or markers.csv in " + trial.folder.string());
    } else if (!options.use_video) {
      throw InputError((trial.folder / "trial.yaml").string(), 0, "files",
                       "no forces.csv, and --no-video leaves its video/markers unread: nothing to analyse");
    } else {
      r.notes.push_back("no forces.csv: force events do not apply");
    }
    if (options.use_video && (trial.video || trial.markers_csv)) {
      const VideoTrialResult v = AnalyzeTrialVideo(study, trial, options.video);
      if (v.status != "ok") {
        if (r.ok()) r.status = OneLine(v.status);
      } else {
        r.first_finger_video = v.first_finger_video;
        r.t_contact_index_video_s = v.t_contact_index_video_s;
        r.t_contact_thumb_video_s = v.t_contact_thumb_video_s;
        r.disp_first_mm = v.disp_first_mm;
        r.disp_lift_mm = v.disp_lift_mm;
        r.disp_total_mm = v.disp_total_mm;
        r.ratio_index = v.ratio_index;
        if (v.theta_range_deg)
          for (std::size_t k = 0; k < 5; ++k) r.theta_range_deg[k] = (*v.theta_range_deg)[k];
        r.video_gaps_used = v.gaps_used;
        r.notes.insert(r.notes.end(), v.notes.begin(), v.notes.end());
        if (study.experiment == "finger_motion" && !v.ratio_index)
          r.notes.push_back(
              "finger motion: the tracked markers did not give both fingertips through the squeeze (ratio "
              "and angles left empty)");
        if (trial.forces_csv) {
          const VideoForceAlignment a = AlignVideoToForces(v, r.t_contact_index_s, r.t_contact_thumb_s);
          r.video_force_offset_s = a.offset_s;
        } else {
          // FORMATS.md: without forces, first finger and contact instants come from the video.
          r.first_finger = v.first_finger_video;
          r.t_contact_index_s = v.t_contact_index_video_s;
          r.t_contact_thumb_s = v.t_contact_thumb_video_s;
          r.t_liftoff_s = v.t_liftoff_video_s;
          r.notes.erase(std::remove(r.notes.begin(), r.notes.end(), std::string("no forces.csv: force events do not apply")),
                        r.notes.end());
          if (v.t_contact_index_video_s || v.t_contact_thumb_video_s)  // else the LED note says why none
            r.notes.push_back("no forces.csv: contact instants from the video LEDs");
        }
      }
    }
  } catch (const std::exception& e) {
    r.status = OneLine(e.what());
  }
  return r;
}

std::vector<std::pair<std::string, std::string>> AnalysisSettings(const AnalyzeOptions& options) {
  const ForceAnalysisOptions& f = options.force;
  auto list = [](const std::vector<double>& v) {
    std::string s;
    for (double x : v) {
      if (!s.empty()) s += ',';
      s += FormatNumber(x);
    }
    return s;
  };
  const VideoAnalysisOptions& v = options.video;
  return {
      {"lowpass_hz", f.lowpass_hz ? FormatNumber(*f.lowpass_hz) : "study.yaml"},
      {"lowpass_order", f.lowpass_order ? std::to_string(*f.lowpass_order) : "study.yaml"},
      {"baseline_s", FormatNumber(f.baseline_s)},
      {"baseline_min_samples", std::to_string(f.baseline_min_samples)},
      {"onset_k", FormatNumber(f.onset_k)},
      {"band_k", FormatNumber(f.band_k)},
      {"onset_powers", list(f.onset_powers)},
      {"drift_window_s", FormatNumber(f.drift_window_s)},
      {"drift_override_k", FormatNumber(f.drift_override_k)},
      {"confirm_k", FormatNumber(f.confirm_k)},
      {"confirm_s", FormatNumber(f.confirm_s)},
      {"min_duration_s", FormatNumber(f.min_duration_s)},
      {"simultaneity_window_s", FormatNumber(f.simultaneity_window_s)},
      {"pattern_ii_max_lag_s", FormatNumber(f.pattern_ii_max_lag_s)},
      {"pattern_settle_fraction", FormatNumber(f.pattern_settle_fraction)},
      {"pattern_rise_k", FormatNumber(f.pattern_rise_k)},
      {"pattern_min_slope_N_per_s", FormatNumber(f.pattern_min_slope_N_per_s)},
      {"liftoff_k", FormatNumber(f.liftoff_k)},
      {"liftoff_powers", list(f.liftoff_powers)},
      {"video", options.use_video ? "true" : "false"},
      {"max_gap_frames", std::to_string(v.max_gap_frames)},
      {"pre_contact_frames", std::to_string(v.pre_contact_frames)},
      {"simultaneity_frames", std::to_string(v.simultaneity_frames)},
      {"container_timestamps", v.track.use_container_timestamps ? "true" : "false"},
  };
}

StudyResult AnalyzeStudy(const std::filesystem::path& study_path, const AnalyzeOptions& options) {
  const std::filesystem::path study_dir = StudyFolderOf(study_path);  // the folder, or its study.yaml
  options.Validate();
  Study study = LoadStudy(study_dir);
  // Condition keys and the grouping come from the whole study, before sharding: every shard then
  // has the unsharded run's trials.csv columns and group_by (a shard whose trials lacked a key
  // grouped by less, and `merge` refused it as another run).
  std::vector<std::string> condition_keys, group_by;
  for (const auto& t : study.trials)
    for (const auto& [k, v] : t.condition)
      if (!IsOneOf(condition_keys, k)) condition_keys.push_back(k);
  for (const auto& k : options.group_by) {
    if (IsOneOf(condition_keys, k))
      group_by.push_back(k);
    else if (options.group_by_given)  // a misspelt key was dropped and the table grouped by subject only
      throw InputError(
          "--group-by", 0, "",
          "'" + k + "' is not a condition key of " + study_dir.string() + " (its trials have " +
              (condition_keys.empty() ? std::string("none") : JoinNames(condition_keys, ", ", " and ")) +
              ")");
  }
  if (options.shard_count > 1) {
    std::vector<TrialSpec> mine;
    for (std::size_t i = 0; i < study.trials.size(); ++i)
      if (static_cast<int>(i % static_cast<std::size_t>(options.shard_count)) == options.shard_index) mine.push_back(study.trials[i]);
    study.trials = std::move(mine);
  }
  if (options.use_video && std::any_of(study.trials.begin(), study.trials.end(),
                                       [](const TrialSpec& t) { return t.video.has_value(); }))
    RequireVideoSupport();  // once, before the batch (every video trial failed alike, exit 1)
  const std::string study_yaml = (study_dir / "study.yaml").string();
  if (study.spec.forces && (options.force.lowpass_hz || options.force.lowpass_order)) {
    // A study-wide setting: refuse it once, with the study's rate, rather than in every trial.
    const auto& f = *study.spec.forces;
    DesignButterworthLowpass(options.force.lowpass_order.value_or(f.lowpass_order),
                             options.force.lowpass_hz.value_or(f.lowpass_hz), f.rate_hz, "--lowpass-hz (" + study_yaml + ")");
  }
  StudyResult out;
  out.study_dir = study_dir;
  out.toolkit = ToolkitId();
  out.name = study.spec.name;
  out.experiment = study.spec.experiment;
  out.object_mass_g = study.spec.object.mass_g;
  out.shard_index = options.shard_index;
  out.shard_count = options.shard_count;
  out.condition_keys = std::move(condition_keys);
  out.group_by = std::move(group_by);
  out.options = AnalysisSettings(options);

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

}  // namespace

void CheckOutsideStudy(const std::filesystem::path& out_dir, const std::filesystem::path& study_dir,
                       const std::string& field) {
  const std::filesystem::path folder = study_dir.empty() ? study_dir : StudyFolderOf(study_dir);
  if (!folder.empty() && IsSameOrInside(out_dir, folder))
    throw InputError(
        out_dir.string(), 0, field,
        "is inside the study folder " + folder.string() + "; outputs never go into an input folder");
}

const std::vector<std::string>& FirstFingerLabels() {
  static const std::vector<std::string> names = {"index", "thumb", "both"};
  return names;
}

const std::vector<std::string>& PatternLabels() {
  static const std::vector<std::string> names = {"I", "II", "III"};
  return names;
}

const std::vector<std::string>& StudyTableNames() {
  static const std::vector<std::string> names = {"trials.csv", "first_finger_counts.csv", "patterns.csv",
                                                 "first_force.csv", "displacement.csv"};
  return names;
}

void CheckResultsFolder(const std::filesystem::path& out_dir, const std::filesystem::path& study_dir,
                        const std::string& field) {
  CheckOutsideStudy(out_dir, study_dir, field);
  CheckOutputFolder(out_dir, field);
  // The tables and figures replace an earlier run's; any other folder's files would be mixed in.
  // An earlier run is known by run.yaml (written last), or — a run cut off before it — by holding
  // nothing but these tables (that folder was refused as foreign).
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(out_dir, ec) && !fs::is_empty(out_dir, ec) && !fs::exists(out_dir / "run.yaml", ec) &&
      !HoldsOnlyFiles(out_dir, StudyTableNames()))
    throw InputError(out_dir.string(), 0, field,
                     "folder exists, is not empty and holds no earlier results (run.yaml); refusing to write "
                     "into it (give a new or empty one)");
  // Every name the tables and the page are written to (a folder named first_force.csv failed the
  // run after trials.csv and two more tables were written).
  std::vector<std::string> names = StudyTableNames();
  for (const char* n : {"run.yaml", "index.html", "figures/"}) names.emplace_back(n);
  CheckOutputNames(out_dir, names, field);
}

std::vector<std::filesystem::path> WriteStudyTables(const StudyResult& r, const std::filesystem::path& out_dir) {
  CheckResultsFolder(out_dir, r.study_dir);
  std::vector<std::filesystem::path> written;
  {
    // The tables are replaced: an earlier page, describing the earlier tables, must not stand
    // beside the new ones should the run stop before its report (the report rewrites it).
    std::error_code ec;
    std::filesystem::remove(out_dir / "index.html", ec);
  }

  // trials.csv: FORMATS.md column order; a condition key that collides with a fixed column is
  // written as condition_<key>.
  static const std::vector<std::string> fixed = {
      "trial", "subject", "status", "first_finger", "pattern", "t_contact_index_s", "t_contact_thumb_s",
      "t_liftoff_s", "first_force_mean_N", "first_force_sd_N", "disp_first_mm", "disp_lift_mm", "disp_total_mm",
      "ratio_index", "theta1_range_deg", "theta2_range_deg", "theta3_range_deg", "theta4_range_deg",
      "theta5_range_deg", "first_finger_video", "t_contact_index_video_s", "t_contact_thumb_video_s",
      "video_force_offset_s", "video_gaps_used", "first_force_samples", "notes"};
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
    Opt(trials, t.video_force_offset_s);
    trials.Add(t.video_gaps_used ? 1 : 0).Add(t.first_force_samples);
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

  // displacement.csv (Table 5.2, Fig. 5.3): subject × mass × speed; header-only when no trial has
  // one (as patterns.csv and first_force.csv: FORMATS.md names the file for every analysis).
  bool any_disp = false;
  for (const auto& t : r.trials) any_disp = any_disp || t.disp_first_mm || t.disp_lift_mm || t.disp_total_mm;
  Study st;  // no trials when none has a displacement: the header only
  std::vector<VideoTrialResult> v;
  if (any_disp) {
    st.spec.object.mass_g = r.object_mass_g;
    for (const auto& t : r.trials) {
      TrialSpec ts;
      ts.id = t.trial;
      ts.subject = t.subject;
      ts.condition = t.condition;
      st.trials.push_back(ts);
      VideoTrialResult x;
      x.trial = t.trial;
      x.subject = t.subject;
      x.status = t.status;
      x.disp_first_mm = t.disp_first_mm;
      x.disp_lift_mm = t.disp_lift_mm;
      x.disp_total_mm = t.disp_total_mm;
      v.push_back(std::move(x));
    }
  }
  written.push_back(out_dir / "displacement.csv");
  WriteDisplacementCsv(written.back(), st, v);

  // run.yaml: what these results are of, for `grasp report` and `grasp merge`.
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "grasp-results/1";
  // Absolute: `grasp report` and `grasp merge` run from another folder still find the recordings
  // (a relative path resolved only from where `analyze` ran; the per-trial figures were dropped).
  std::error_code abs_ec;
  const std::filesystem::path study_abs = std::filesystem::absolute(r.study_dir, abs_ec).lexically_normal();
  y << YAML::Key << "study" << YAML::Value << (abs_ec ? r.study_dir : study_abs).string();
  y << YAML::Key << "name" << YAML::Value << r.name;
  y << YAML::Key << "experiment" << YAML::Value << r.experiment;
  y << YAML::Key << "object_mass_g" << YAML::Value << FormatNumber(r.object_mass_g);
  y << YAML::Key << "group_by" << YAML::Value << YAML::Flow << r.group_by;
  y << YAML::Key << "shard" << YAML::Value << (std::to_string(r.shard_index) + "/" + std::to_string(r.shard_count));
  if (!r.toolkit.empty()) y << YAML::Key << "toolkit" << YAML::Value << r.toolkit;
  if (!r.options.empty()) {
    // Read back as text (RunOptions), so `0.75,1.5` and `true` need no quotes.
    y << YAML::Key << "options" << YAML::Value << YAML::BeginMap;
    for (const auto& [key, value] : r.options) y << YAML::Key << key << YAML::Value << value;
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
  written.push_back(out_dir / "run.yaml");
  WriteYamlAtomic(written.back(), y);
  return written;
}

}  // namespace graspkit::analysis

namespace graspkit::analysis {

StudyResult ReadTrialsCsv(const std::filesystem::path& trials_csv) {
  const std::string file = trials_csv.string();
  // Read the header first to learn the condition columns (between subject and status).
  CsvOptions probe;
  probe.min_rows = 0;
  probe.columns = {{"trial", CsvKind::kText}, {"subject", CsvKind::kText}, {"status", CsvKind::kText}};
  const CsvTable head = ReadCsv(trials_csv, probe);
  const auto status_at = std::find(head.header.begin(), head.header.end(), "status");
  if (head.header.size() < 3 || head.header[0] != "trial" || head.header[1] != "subject" || status_at == head.header.end())
    throw InputError(file, 1, "header", "expected trial,subject,<condition keys>,status,... as `grasp analyze` writes");
  const std::vector<std::string> cond_cols(head.header.begin() + 2, status_at);
  CsvOptions o;
  o.min_rows = 0;
  for (const auto& h : head.header) o.columns.push_back({h, CsvKind::kText});
  const CsvTable t = ReadCsv(trials_csv, o);
  auto col = [&](const std::string& name) -> const std::vector<std::string>* {
    for (std::size_t i = 0; i < t.header.size(); ++i)
      if (o.columns[i].name == name) return &t.texts[i];
    return nullptr;
  };
  auto num = [&](const std::string& name, std::size_t r, std::optional<double>& dst) {
    const auto* c = col(name);
    if (!c || (*c)[r].empty()) return;
    double v = 0;
    const std::string& s = (*c)[r];
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (res.ec != std::errc() || res.ptr != s.data() + s.size())
      throw InputError(file, CsvTable::LineOfRow(r), name, "expected a number, got '" + s + "'");
    if (!std::isfinite(v))  // `nan` parsed, and reached the page as "nan"
      throw InputError(file, CsvTable::LineOfRow(r), name,
                       "expected a finite number or an empty cell, got '" + s + "'");
    dst = v;
  };
  auto text = [&](const std::string& name, std::size_t r) { const auto* c = col(name); return c ? (*c)[r] : std::string(); };
  // The labels the tables and figures count: another value would be counted as a class of its own.
  auto label = [&](const std::string& name, std::size_t r, const std::vector<std::string>& allowed) {
    std::string v = text(name, r);
    if (!v.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end())
      throw InputError(file, CsvTable::LineOfRow(r), name,
                       "expected " + JoinNames(allowed, " | ") + " or an empty cell, got '" + v + "'");
    return v;
  };
  StudyResult out;
  for (const auto& c : cond_cols) out.condition_keys.push_back(c.rfind("condition_", 0) == 0 ? c.substr(10) : c);
  for (std::size_t r = 0; r < t.rows; ++r) {
    TrialResult x;
    x.trial = text("trial", r);
    x.subject = text("subject", r);
    for (std::size_t k = 0; k < cond_cols.size(); ++k) {
      const std::string v = text(cond_cols[k], r);
      if (!v.empty()) x.condition.emplace_back(out.condition_keys[k], v);
    }
    x.status = text("status", r);
    x.first_finger = label("first_finger", r, FirstFingerLabels());
    x.pattern = label("pattern", r, PatternLabels());
    num("t_contact_index_s", r, x.t_contact_index_s);
    num("t_contact_thumb_s", r, x.t_contact_thumb_s);
    num("t_liftoff_s", r, x.t_liftoff_s);
    num("first_force_mean_N", r, x.first_force_mean_N);
    num("first_force_sd_N", r, x.first_force_sd_N);
    num("disp_first_mm", r, x.disp_first_mm);
    num("disp_lift_mm", r, x.disp_lift_mm);
    num("disp_total_mm", r, x.disp_total_mm);
    num("ratio_index", r, x.ratio_index);
    for (int k = 0; k < 5; ++k) num("theta" + std::to_string(k + 1) + "_range_deg", r, x.theta_range_deg[static_cast<std::size_t>(k)]);
    x.first_finger_video = label("first_finger_video", r, FirstFingerLabels());
    num("t_contact_index_video_s", r, x.t_contact_index_video_s);
    num("t_contact_thumb_video_s", r, x.t_contact_thumb_video_s);
    num("video_force_offset_s", r, x.video_force_offset_s);
    x.video_gaps_used = text("video_gaps_used", r) == "1";
    std::optional<double> n;
    num("first_force_samples", r, n);
    // The pooling weight of first_force.csv and Fig. 5.10: a count (-12 and 1.5 were taken).
    if (n && !(*n >= 0 && *n == std::floor(*n) && *n < 1e12))
      throw InputError(file, CsvTable::LineOfRow(r), "first_force_samples",
                       "expected a whole number of samples >= 0, got " + FormatNumber(*n));
    x.first_force_samples = n ? static_cast<std::size_t>(*n) : 0;
    const std::string notes = text("notes", r);
    for (std::size_t a = 0; a < notes.size();) {
      std::size_t b = notes.find("; ", a);
      if (b == std::string::npos) b = notes.size();
      x.notes.push_back(notes.substr(a, b - a));
      a = b + 2;
    }
    out.trials.push_back(std::move(x));
  }
  return out;
}

std::optional<std::pair<int, int>> ParseShard(std::string_view s) {
  const auto slash = s.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  auto whole = [](std::string_view t, int& v) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && ec == std::errc() && end == t.data() + t.size();
  };
  int i = 0, n = 0;
  if (!whole(s.substr(0, slash), i) || !whole(s.substr(slash + 1), n) || i < 0 || i >= n) return std::nullopt;
  return std::pair{i, n};
}

namespace {

// run.yaml's `options:` map in file order; empty when there is none (an older run.yaml).
std::vector<std::pair<std::string, std::string>> RunOptions(const YAML::Node& run, const std::string& file) {
  std::vector<std::pair<std::string, std::string>> v;
  const YAML::Node o = run["options"];
  if (!o) return v;
  if (!o.IsMap())
    throw InputError(file, LineOfPath(run, "options"), "options", "expected a mapping of setting: value");
  for (const auto& kv : o) {
    if (!kv.first.IsScalar())
      throw InputError(
          file, static_cast<std::size_t>(kv.first.Mark().line + 1), "options",
          "expected a setting name, got a " + std::string(kv.first.IsSequence() ? "sequence" : "mapping"));
    const std::string key = kv.first.as<std::string>();
    if (!kv.second.IsScalar())
      throw InputError(file, LineOfPath(run, "options." + key), "options." + key,
                       "expected one value, got " + std::string(kv.second.IsSequence() ? "a sequence"
                                                                : kv.second.IsMap()    ? "a mapping"
                                                                                       : "nothing"));
    v.emplace_back(key, kv.second.as<std::string>());
  }
  return v;
}

// Where a shard's options differ from the first shard's: the key ("" when one side has none, or
// the first shard has a key the shard lacks) and what differs, in words; nothing when alike (in
// any order: both are maps, and a key given twice is refused when run.yaml is read).
std::optional<std::pair<std::string, std::string>> OptionsDifference(
    const std::vector<std::pair<std::string, std::string>>& shard_options,
    const std::vector<std::pair<std::string, std::string>>& first_options) {
  const std::map<std::string, std::string> shard(shard_options.begin(), shard_options.end()),
      first(first_options.begin(), first_options.end());
  if (shard == first) return std::nullopt;
  const char* older = "written by an older graspkit?";
  if (shard.empty())
    return std::pair{"",
                     std::string("shard records no analysis options (") + older + "), the first shard does"};
  if (first.empty())
    return std::pair{"", std::string("shard records analysis options, the first shard none (") + older + ")"};
  for (const auto& [key, value] : shard) {
    const auto theirs = first.find(key);
    if (theirs == first.end())
      return std::pair{
          key, "shard analysed with " + key + " '" + value + "', a setting the first shard does not record"};
    if (theirs->second != value)
      return std::pair{key, "shard analysed with " + key + " '" + value + "', the first shard with '" +
                                theirs->second + "'"};
  }
  const auto& [key, value] =
      *std::find_if(first.begin(), first.end(), [&](const auto& kv) { return !shard.count(kv.first); });
  return std::pair{std::string(), "the first shard analysed with " + key + " '" + value +
                                      "', a setting this shard does not record"};
}

}  // namespace

std::vector<std::pair<std::string, std::string>> ReadRunOptions(const std::filesystem::path& run_yaml) {
  return RunOptions(LoadYamlFile(run_yaml), run_yaml.string());
}

StudyResult MergeShards(const std::vector<std::filesystem::path>& dirs, bool allow_partial) {
  if (dirs.empty()) throw InputError("grasp merge", "no shard folders given");
  StudyResult out;
  std::vector<int> seen_shards;  // I of each shard, all of one split N = out.shard_count
  std::filesystem::path first_run_yaml;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const auto run_yaml = dirs[k] / "run.yaml";
    const YAML::Node run = LoadYamlFile(run_yaml);
    const std::string format = Get<std::string>(run, "format", run_yaml.string());
    if (format != "grasp-results/1")  // a later format is not read as this one
      throw InputError(run_yaml.string(), LineOfPath(run, "format"), "format",
                       "expected grasp-results/1, got '" + format + "'");
    const std::string study = Get<std::string>(run, "study", run_yaml.string());
    // Shards analysed by different builds are not one result (older run.yaml files name none).
    const std::string toolkit = GetOr<std::string>(run, "toolkit", run_yaml.string(), "");
    StudyResult part = ReadTrialsCsv(dirs[k] / "trials.csv");
    const auto options = RunOptions(run, run_yaml.string());
    if (k == 0) {
      out.options = options;
      out.study_dir = study;
      out.toolkit = toolkit;
      out.name = Get<std::string>(run, "name", run_yaml.string());
      out.experiment = Get<std::string>(run, "experiment", run_yaml.string());
      if (!IsOneOf(StudyExperimentNames(), out.experiment))
        throw InputError(
            run_yaml.string(), LineOfPath(run, "experiment"), "experiment",
            "expected " + JoinNames(StudyExperimentNames(), ", ", " or ") + ", got '" + out.experiment + "'");
      // Written with FormatNumber: "" for an unknown mass.
      const std::string mass = Get<std::string>(run, "object_mass_g", run_yaml.string());
      out.object_mass_g = std::numeric_limits<double>::quiet_NaN();
      if (!mass.empty()) {
        const auto [end, ec] = std::from_chars(mass.data(), mass.data() + mass.size(), out.object_mass_g);
        if (ec != std::errc() || end != mass.data() + mass.size())
          throw InputError(run_yaml.string(), 0, "object_mass_g", "expected a number, got '" + mass + "'");
      }
      if (const YAML::Node g = run["group_by"])
        for (const auto& v : g) out.group_by.push_back(v.as<std::string>());
    } else if (study != out.study_dir.string()) {
      throw InputError(run_yaml.string(), 0, "study", "shard of '" + study + "', the first shard is of '" + out.study_dir.string() + "'");
    } else if (const std::string e = Get<std::string>(run, "experiment", run_yaml.string());
               e != out.experiment) {
      throw InputError(run_yaml.string(), LineOfPath(run, "experiment"), "experiment",
                       "shard of a " + e + " analysis, the first shard of a " + out.experiment + " one");
    } else if (!toolkit.empty() && !out.toolkit.empty() && toolkit != out.toolkit) {
      throw InputError(run_yaml.string(), 0, "toolkit",
                       "shard analysed by '" + toolkit + "', the first shard by '" + out.toolkit + "'");
    } else if (const auto difference = OptionsDifference(options, out.options)) {
      // Shards analysed with other settings (`--onset-k 4` on one) are not one run.
      const auto& [key, what] = *difference;
      const std::string field = key.empty() ? "options" : "options." + key;
      throw InputError(run_yaml.string(), LineOfPath(run, field, LineOfPath(run, "options")), field, what);
    } else {
      // Shards grouped differently are not one run (the first shard's grouping was used in silence).
      std::vector<std::string> g;
      if (const YAML::Node n = run["group_by"])
        for (const auto& v : n) g.push_back(v.as<std::string>());
      if (g != out.group_by)
        throw InputError(
            run_yaml.string(), LineOfPath(run, "group_by"), "group_by",
            "shard grouped by [" + JoinNames(g) + "], the first shard by [" + JoinNames(out.group_by) + "]");
    }
    const std::string shard = GetOr<std::string>(run, "shard", run_yaml.string(), "0/1");
    const auto in = ParseShard(shard);
    if (!in)
      throw InputError(run_yaml.string(), 0, "shard", "expected I/N with 0 <= I < N, got '" + shard + "'");
    if (k == 0) {
      out.shard_count = in->second;
      first_run_yaml = run_yaml;
    } else if (in->second != out.shard_count) {
      throw InputError(run_yaml.string(), 0, "shard",
                       "shard " + shard + " is one of " + std::to_string(in->second) + ", " +
                           first_run_yaml.string() + "'s one of " + std::to_string(out.shard_count) +
                           " (shards of different splits)");
    }
    if (std::find(seen_shards.begin(), seen_shards.end(), in->first) != seen_shards.end())
      throw InputError(run_yaml.string(), 0, "shard", "shard " + shard + " given twice");
    seen_shards.push_back(in->first);
    for (const auto& key : part.condition_keys)
      if (std::find(out.condition_keys.begin(), out.condition_keys.end(), key) == out.condition_keys.end()) out.condition_keys.push_back(key);
    {
      std::vector<std::string> ids;
      for (const auto& t : part.trials) ids.push_back(t.trial);
      std::sort(ids.begin(), ids.end());
      if (const auto d = std::adjacent_find(ids.begin(), ids.end()); d != ids.end())
        throw InputError((dirs[k] / "trials.csv").string(), 0, "trial", "trial '" + *d + "' is listed twice");
    }
    for (auto& t : part.trials) out.trials.push_back(std::move(t));
  }
  std::sort(out.trials.begin(), out.trials.end(), [](const TrialResult& a, const TrialResult& b) { return a.trial < b.trial; });
  for (std::size_t i = 1; i < out.trials.size(); ++i)
    if (out.trials[i].trial == out.trials[i - 1].trial)
      throw InputError("grasp merge", 0, "trial", "trial '" + out.trials[i].trial + "' is in two shards");
  if (static_cast<int>(seen_shards.size()) == out.shard_count) {
    out.shard_index = 0;  // the whole run
    out.shard_count = 1;
  } else if (allow_partial && dirs.size() == 1) {
    out.shard_index = seen_shards.front();
  } else {
    // The first few missing shards by name (a 1000-way split missing most would be a page).
    constexpr int kNamed = 8;
    std::string missing;
    int n_missing = 0;
    for (int i = 0; i < out.shard_count; ++i)
      if (std::find(seen_shards.begin(), seen_shards.end(), i) == seen_shards.end() && ++n_missing <= kNamed)
        missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(out.shard_count);
    if (n_missing > kNamed) missing += " and " + std::to_string(n_missing - kNamed) + " more";
    throw InputError(
        "grasp merge", 0, "shard",
        "shard" + std::string(out.shard_count - static_cast<int>(seen_shards.size()) > 1 ? "s " : " ") +
            missing + " missing: give all " + std::to_string(out.shard_count) + " shards of the run");
  }
  return out;
}

}  // namespace graspkit::analysis
