#pragma once
// One trial's video analysis (thesis §5.2, §5.4) and the study-level video outputs: markers.csv /
// leds.csv per trial (`grasp track`), displacement.csv (Table 5.2, Fig. 5.3). The lead merges
// VideoTrialResult's columns into `grasp analyze`'s trials.csv.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "graspkit/analysis/kinematics.hpp"
#include "graspkit/analysis/study.hpp"
#include "graspkit/analysis/tracking.hpp"

namespace graspkit::analysis {

struct VideoAnalysisOptions {
  TrackOptions track;
  /// Interior gaps of at most this many frames are interpolated for derived quantities (never in
  /// markers.csv), and flagged. 3 frames = 0.1 s at 30 fps: an object marker moves < 1 mm then.
  int max_gap_frames = 3;
  /// Frames before the first contact averaged into each marker's rest position.
  int pre_contact_frames = 5;
  /// Contacts this many frames apart or fewer are "both"; 0 = the same frame (FORMATS.md).
  int simultaneity_frames = 0;
  std::string Validate() const;
};

struct VideoTrialResult {
  std::string trial, subject;
  std::string status = "ok";  ///< "ok" or the one-line error
  bool tracked = false;       ///< true: from the video; false: from markers.csv / leds.csv
  int frames = 0;
  double fps = 0;
  bool container_timestamps = false;
  double mm_per_px = 0;
  // Contact instants from the LEDs, on the force clock (frame time + trial video_offset_s).
  std::string first_finger_video;
  std::optional<double> t_contact_index_video_s, t_contact_thumb_video_s, t_liftoff_video_s;
  std::optional<int> frame_contact_index, frame_contact_thumb, frame_liftoff;
  bool contact_before_video = false;  ///< a contact LED lit in the first frame (LedEvents)
  // Object displacement (displacement and contact_force studies).
  std::optional<double> disp_first_mm, disp_lift_mm, disp_total_mm;
  // Finger motion (finger_motion studies).
  std::optional<double> ratio_index, index_travel_mm, thumb_travel_mm;
  std::optional<std::array<double, 5>> theta_range_deg;
  // Gaps: rows missing (marker × frame after identities were assigned), samples interpolated, and
  // whether any reported value used an interpolated position.
  int missing_samples = 0;
  int interpolated_samples = 0;
  bool gaps_used = false;
  VideoTrack track;  ///< markers / LEDs (from the video, or as read)
  std::vector<std::string> notes;  ///< what was ignored, and why (trials.csv `notes`)
};

/// Checks the names in a trial's markers.csv / leds.csv (from `grasp track` or another tracker;
/// either may be null: not checked) against study.yaml: the markers (or LEDs) the study names that
/// have no row throw one InputError naming the file, the field (`marker` / `led`) and every one of
/// them, since nothing derived from them could be measured; names the study does not list are
/// ignored, and returned as one note per file.
std::vector<std::string> CheckTrackNames(const TrackTargets& targets, const MarkerTable* markers,
                                         const std::string& markers_file, const LedTable* leds,
                                         const std::string& leds_file);

/// Tracks the trial's video (or reads its markers.csv/leds.csv when it has no video) and derives
/// the contact instants, displacement and finger motion. Throws InputError for bad input.
VideoTrialResult AnalyzeTrialVideo(const StudySpec& study, const TrialSpec& trial,
                                   const VideoAnalysisOptions& options = {});

/// The result as trials.csv cells (FORMATS.md names), "" where a value does not apply:
/// first_finger_video, t_contact_index_video_s, t_contact_thumb_video_s, t_liftoff_video_s,
/// disp_first_mm, disp_lift_mm, disp_total_mm, ratio_index, theta1_range_deg..theta5_range_deg,
/// video_missing_samples, video_gaps_used (0/1: a value used an interpolated position).
std::vector<std::pair<std::string, std::string>> VideoTrialCells(const VideoTrialResult& r);

/// Offset between the video and force clocks from the contact instants both saw:
/// offset_s = mean over fingers of (t_force − t_video); the LED instant is the first lit frame,
/// so it is late by up to one frame: expect offset ≈ −½ frame for a correctly aligned trial.
struct VideoForceAlignment {
  std::optional<double> offset_s;
  std::optional<double> spread_s;  ///< |index offset − thumb offset| when both exist
  int fingers = 0;
};
VideoForceAlignment AlignVideoToForces(const VideoTrialResult& video, std::optional<double> t_contact_index_force_s,
                                       std::optional<double> t_contact_thumb_force_s);

/// `grasp track STUDY`: every trial with a video → out/<trial>/markers.csv + leds.csv. A bad trial
/// is reported (status) and skipped; its outputs are not written.
struct TrackedTrial {
  std::string trial;
  std::string status = "ok";
  int frames = 0, marker_rows = 0;
  int skipped_frames = 0;  ///< VideoTrack::skipped_frames
  double fps = 0;
  bool unreadable = false;  ///< its trial.yaml could not be read: whether it has a video is unknown
};
std::vector<TrackedTrial> TrackStudy(const std::filesystem::path& study_folder, const std::filesystem::path& out,
                                     const TrackOptions& options = {}, bool progress = true);
/// `grasp track VIDEO --study S`: one video → out/markers.csv + leds.csv.
TrackedTrial TrackOneVideo(const std::filesystem::path& video, const StudySpec& study, const std::filesystem::path& out,
                           const TrackOptions& options = {});

/// displacement.csv (Table 5.2 / Fig. 5.3): one row per subject × mass_g × speed with the mean,
/// SD (n−1) and n of disp_first_mm, disp_lift_mm, disp_total_mm over trials that have them.
/// mass_g and speed come from the trial's condition (mass_g falls back to object.mass_g).
void WriteDisplacementCsv(const std::filesystem::path& csv, const Study& study,
                          const std::vector<VideoTrialResult>& results);

}  // namespace graspkit::analysis
