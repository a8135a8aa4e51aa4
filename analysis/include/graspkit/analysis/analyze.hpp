#pragma once
// `grasp analyze STUDY --out DIR`: analyse every trial of a study in parallel (TBB) and write the
// study tables. One bad trial gets status = its error and the rest go on.
#include <filesystem>
#include <string>
#include <vector>

#include "graspkit/analysis/force_events.hpp"
#include "graspkit/analysis/results.hpp"
#include "graspkit/analysis/study.hpp"

namespace graspkit::analysis {

struct AnalyzeOptions {
  ForceAnalysisOptions force;
  /// Worker threads; 0 = all cores (TBB's default).
  int jobs = 0;
  /// Condition keys for first_finger_counts.csv (Table 5.1 is subject × speed); keys no trial
  /// has are dropped.
  std::vector<std::string> group_by{"speed"};
  /// -1: progress bar if stderr is a terminal and CI is unset; 0 off; 1 on.
  int progress = -1;
  void Validate() const;
};

/// Analyses one trial; never throws for the trial's own data (the error becomes `status`).
TrialResult AnalyzeTrial(const StudySpec& study, const TrialSpec& trial, const AnalyzeOptions& options);

/// Loads the study and analyses all trials. Throws InputError only for problems of the study as a
/// whole (unreadable study.yaml, bad options, a cut-off override ≥ Nyquist).
StudyResult AnalyzeStudy(const std::filesystem::path& study_dir, const AnalyzeOptions& options);

/// Writes trials.csv, first_finger_counts.csv, patterns.csv and first_force.csv into out_dir
/// (created; each file atomically). Refuses an out_dir inside the study folder. Returns the paths.
std::vector<std::filesystem::path> WriteStudyTables(const StudyResult& result, const std::filesystem::path& out_dir);

}  // namespace graspkit::analysis
