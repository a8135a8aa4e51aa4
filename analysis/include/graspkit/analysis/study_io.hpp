#pragma once
// Readers for a study folder (FORMATS.md). Every reader throws graspkit::InputError naming the
// file, line (and column) and field on the first problem; ValidateStudy collects all problems.
// Implemented in analysis/src/study_io.cpp on top of the strict CSV reader (csv.hpp).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "graspkit/analysis/study.hpp"

namespace graspkit::analysis {

/// A force log calibrated to newtons (raw-volt channels converted with scale/offset).
/// When index and thumb map to the same column (a single pinch channel) both vectors hold it and
/// `shared_finger_channel` is true.
struct ForceLog {
  std::string file;
  double rate_hz = 0.0;
  std::vector<double> t_s, index_N, thumb_N;
  std::vector<std::vector<double>> table_N;  ///< one vector per load cell
  bool shared_finger_channel = false;
};

/// One row per marker per frame; a missing marker has no row.
struct MarkerTable {
  std::vector<int> frame;
  std::vector<double> t_s;
  std::vector<std::string> marker;
  std::vector<double> x_px, y_px, quality;
};

struct LedTable {
  std::vector<int> frame;
  std::vector<double> t_s;
  std::vector<std::string> led;
  std::vector<int> on;
};

/// What `grasp validate` reports: every problem plus what was checked.
struct StudyValidation {
  std::vector<std::string> problems;  ///< one line each, `file:line: field: what was expected`
  std::size_t trials = 0, force_logs = 0, marker_files = 0, led_files = 0, videos = 0;
  bool ok() const { return problems.empty(); }
  /// One line: `<folder>: ok: N trials (F force logs, M markers.csv, L leds.csv, V videos)`.
  std::string Summary(const std::filesystem::path& folder) const;
};

/// The study folder a path names: the folder itself, or the folder of a study.yaml given instead
/// (`grasp analyze my-study/study.yaml` is `grasp analyze my-study`). Every reader below takes both.
std::filesystem::path StudyFolderOf(const std::filesystem::path& path);

/// Reads study.yaml (and each trial.yaml). Trials are the sub-folders holding a trial.yaml.
Study LoadStudy(const std::filesystem::path& folder);
/// Every problem in the study, one line each: `file:line: field: what was expected`.
/// Checks study.yaml, every trial.yaml and every data file each trial names or holds.
std::vector<std::string> ValidateStudy(const std::filesystem::path& folder);
/// ValidateStudy plus the counts of what was checked (for the CLI's summary line).
StudyValidation ValidateStudyFolder(const std::filesystem::path& folder);

/// Reads a study.yaml file alone (no trials); `folder` of the result is its parent folder.
StudySpec ReadStudyYaml(const std::filesystem::path& study_yaml);
/// Reads one trial folder's trial.yaml and finds its data files (defaults: forces.csv, video.*,
/// markers.csv, leds.csv; trial.yaml `files: {forces, video, markers, leds}` names others,
/// resolved inside the trial folder).
TrialSpec ReadTrial(const std::filesystem::path& trial_folder);

/// Reads and calibrates a trial's forces.csv per the study's `forces` mapping.
ForceLog ReadForceLog(const StudySpec& study, const TrialSpec& trial);
/// Same on a forces.csv given directly (no trial folder).
ForceLog ReadForceLog(const ForcesSpec& forces, const std::filesystem::path& csv);
/// With `fps` (the study's camera.fps) each row's frame must agree with its t_s (FORMATS: frame k
/// is at k / fps), within 1 s + 10 % (container timestamps of a variable-rate video): a frame
/// number far off is refused at its line, before anything sizes a series by it.
MarkerTable ReadMarkers(const std::filesystem::path& csv, std::optional<double> fps = std::nullopt);
LedTable ReadLeds(const std::filesystem::path& csv, std::optional<double> fps = std::nullopt);
void WriteMarkers(const std::filesystem::path& csv, const MarkerTable& t);
void WriteLeds(const std::filesystem::path& csv, const LedTable& t);

}  // namespace graspkit::analysis
