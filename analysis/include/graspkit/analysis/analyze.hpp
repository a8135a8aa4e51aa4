#pragma once
// `grasp analyze STUDY --out DIR`: analyse every trial of a study in parallel (TBB) and write the
// study tables. One bad trial gets status = its error and the rest go on.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "graspkit/analysis/force_events.hpp"
#include "graspkit/analysis/results.hpp"
#include "graspkit/analysis/study.hpp"
#include "graspkit/analysis/video_trial.hpp"

namespace graspkit::analysis {

struct AnalyzeOptions {
  ForceAnalysisOptions force;
  /// Video / markers.csv analysis (thesis §5.2, §5.4) for trials that have a video or markers.
  VideoAnalysisOptions video;
  bool use_video = true;
  /// Analyse only every shard_count-th trial (in trial-id order) starting at shard_index, so a
  /// cluster job array can split a study; `grasp merge` joins the shards.
  int shard_index = 0, shard_count = 1;
  /// Worker threads; 0 = all cores (TBB's default).
  int jobs = 0;
  /// Condition keys for first_finger_counts.csv (Table 5.1 is subject × speed). With
  /// `group_by_given` unset (the default "speed"), keys no trial has are dropped; set (the user
  /// named them: `--group-by`), such a key is an InputError naming the study's keys.
  std::vector<std::string> group_by{"speed"};
  bool group_by_given = false;
  /// -1: progress bar if stderr is a terminal and CI is unset; 0 off; 1 on.
  int progress = -1;
  void Validate() const;
};

/// The settings that decide the results, as run.yaml's `options:` records them: the force-event
/// detector (ForceAnalysisOptions; lowpass_hz / lowpass_order read "study.yaml" when study.yaml's
/// value was used), whether videos were read, and the video analysis's own settings. Keys are
/// the options' names (a CLI flag's name with '_' for '-'), values as the CLI takes them (lists
/// comma-separated), so a results folder says how to make it again and `grasp merge` can refuse
/// shards made differently.
std::vector<std::pair<std::string, std::string>> AnalysisSettings(const AnalyzeOptions& options);

/// A results folder's run.yaml `options:` in file order (empty when it has none: written by an
/// older graspkit). Throws InputError at the line of a setting that is not one name: one value.
std::vector<std::pair<std::string, std::string>> ReadRunOptions(const std::filesystem::path& run_yaml);

/// Analyses one trial; never throws for the trial's own data (the error becomes `status`).
TrialResult AnalyzeTrial(const StudySpec& study, const TrialSpec& trial, const AnalyzeOptions& options);

/// Loads the study and analyses all trials. Throws InputError only for problems of the study as a
/// whole (unreadable study.yaml, bad options, a cut-off override ≥ Nyquist).
/// `study` is the study folder or its study.yaml (StudyFolderOf).
StudyResult AnalyzeStudy(const std::filesystem::path& study, const AnalyzeOptions& options);

/// Writes trials.csv, first_finger_counts.csv, patterns.csv, first_force.csv, displacement.csv
/// (when any trial has a displacement) and run.yaml (the study and shard) into out_dir
/// (created; each file atomically). Refuses an out_dir inside the study folder (CheckResultsFolder).
/// Returns the paths.
/// The tables WriteStudyTables writes (FORMATS.md names), in the order the report shows them.
const std::vector<std::string>& StudyTableNames();
/// The classes trials.csv's first_finger (and first_finger_video) and pattern take, besides empty.
const std::vector<std::string>& FirstFingerLabels();
const std::vector<std::string>& PatternLabels();
std::vector<std::filesystem::path> WriteStudyTables(const StudyResult& result, const std::filesystem::path& out_dir);

/// Throws InputError (naming `field`) unless `out_dir` can hold results: CheckOutputFolder, not
/// inside `study_dir` (outputs never go into an input folder; "" = no study), and new, empty or
/// an earlier results folder (with run.yaml), whose tables and figures are replaced. The CLI calls
/// it before the analysis, so a bad --out is told at once rather than after the last trial.
void CheckResultsFolder(const std::filesystem::path& out_dir, const std::filesystem::path& study_dir,
                        const std::string& field = "--out");
/// The first of those checks alone (for `grasp track`): throws InputError(out_dir, field) if out_dir
/// is the study folder (or its study.yaml's) or inside it.
void CheckOutsideStudy(const std::filesystem::path& out_dir, const std::filesystem::path& study_dir,
                       const std::string& field = "--out");

/// Reads a trials.csv written by WriteStudyTables back into results (for `grasp merge`).
/// Condition keys are the columns between `subject` and `status`.
StudyResult ReadTrialsCsv(const std::filesystem::path& trials_csv);
/// Joins shard result folders (each with trials.csv and run.yaml) into one StudyResult, trials
/// sorted by id; refuses shards of different studies or builds, of different splits (0/2 with
/// 1/3), a shard given twice, duplicate trials, and — unless `allow_partial` — a set that is not
/// the whole run (0/4 and 1/4 without 2/4 and 3/4). The result is shard 0/1 when the set is whole;
/// with allow_partial (`grasp report` reading one shard folder back) it keeps the shard's I/N.
StudyResult MergeShards(const std::vector<std::filesystem::path>& shard_dirs, bool allow_partial = false);

/// "I/N" → {I, N} for whole decimal numbers with 0 <= I < N and nothing else ("1/2/3", "0/1e9",
/// " 1/2" are not shards); nullopt otherwise. `--shard` and run.yaml's `shard` are read by it.
std::optional<std::pair<int, int>> ParseShard(std::string_view text);

}  // namespace graspkit::analysis
