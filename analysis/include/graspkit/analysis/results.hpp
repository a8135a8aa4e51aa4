#pragma once
// Per-trial and per-study analysis results (FORMATS.md "Analysis results") and the study
// aggregates of thesis §5.2–5.3: first finger per subject × condition (Table 5.1), pattern
// occurrence per subject × first finger (Fig. 5.12/5.13), first-contact force per subject ×
// finger (Fig. 5.10). Values that do not apply to a trial are empty optionals / strings.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace graspkit::analysis {

/// One row of trials.csv. The force helper fills the force columns; the video helper the
/// displacement, ratio, angle and *_video columns.
struct TrialResult {
  std::string trial, subject;
  std::vector<std::pair<std::string, std::string>> condition;  ///< trial.yaml order
  std::string status = "ok";  ///< "ok" or the one-line error for this trial
  std::string first_finger;   ///< index | thumb | both | ""
  std::string pattern;        ///< I | II | III | ""
  std::optional<double> t_contact_index_s, t_contact_thumb_s, t_liftoff_s;
  std::optional<double> first_force_mean_N, first_force_sd_N;
  std::size_t first_force_samples = 0;  ///< samples in t1..t2 (pooling weight for first_force.csv)
  std::optional<double> disp_first_mm, disp_lift_mm, disp_total_mm, ratio_index;
  std::array<std::optional<double>, 5> theta_range_deg{};
  std::string first_finger_video;
  std::optional<double> t_contact_index_video_s, t_contact_thumb_video_s;
  /// Video clock vs force clock from the contacts both saw: mean of (t_force − t_video).
  std::optional<double> video_force_offset_s;
  bool video_gaps_used = false;  ///< a reported video value used an interpolated marker position
  std::vector<std::string> notes;  ///< what does not apply to this trial and why
  bool ok() const { return status == "ok"; }
  /// Value of a condition key, "" if the trial does not have it.
  std::string Condition(const std::string& key) const;
};

struct StudyResult {
  std::filesystem::path study_dir;
  std::string name, experiment;
  double object_mass_g = 0;                 ///< study.yaml object.mass_g (displacement.csv default)
  std::vector<std::string> condition_keys;  ///< union over trials, first-appearance order
  std::vector<std::string> group_by;        ///< condition keys used for first_finger_counts.csv
  std::vector<TrialResult> trials;          ///< sorted by trial id
  int shard_index = 0, shard_count = 1;     ///< which part of the study these trials are
  std::string toolkit;                      ///< ToolkitId() of the build that analysed them
  /// The analysis settings the trials were analysed with (AnalysisSettings), as run.yaml's
  /// `options:` records them; empty for results read from an older run.yaml that has none.
  std::vector<std::pair<std::string, std::string>> options;
  std::size_t failed() const;
};

struct FirstFingerCount {
  std::string subject;
  std::vector<std::string> group;  ///< values of StudyResult::group_by
  int index = 0, thumb = 0, both = 0;
  int n() const { return index + thumb + both; }
};
struct PatternCount {
  std::string subject, first_finger;
  int I = 0, II = 0, III = 0;
  int n() const { return I + II + III; }
};
/// First-contact force pooled over time and trials (Fig. 5.10: "averaged to every subject, in
/// time and trials"): mean of all t1..t2 samples, SD of them (within- plus between-trial), n trials.
struct FirstForceStat {
  std::string subject, finger;
  double mean_N = 0, sd_N = 0;
  int n = 0;
};

/// Aggregates over the trials with status ok; groups sorted by subject then values.
std::vector<FirstFingerCount> CountFirstFingers(const StudyResult& r);
std::vector<PatternCount> CountPatterns(const StudyResult& r);
std::vector<FirstForceStat> PoolFirstForce(const StudyResult& r);
/// The pooling itself, over parts {samples w, mean, sd}: the mean of all samples and their SD
/// (within- plus between-part), as PoolFirstForce and the report's Fig. 5.10 compute it.
std::pair<double, double> PoolMeanSd(const std::vector<std::tuple<double, double, double>>& parts);

}  // namespace graspkit::analysis
