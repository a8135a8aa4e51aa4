#pragma once
// A study folder per FORMATS.md: study.yaml, one folder per trial with trial.yaml and data files.
// These are plain descriptions; readers live in study_io.hpp.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "graspkit/models/names.hpp"

namespace graspkit::analysis {

/// The experiments a study.yaml may name: displacement, contact_force, finger_motion.
const NameList& StudyExperimentNames();
/// camera.polarity's values: bright (markers lighter than the background), dark, auto.
const NameList& PolarityNames();

/// One force channel: a column of forces.csv, either in newtons or raw volts.
/// N = (V − offset_V) · scale_N_per_V for a raw channel.
struct ChannelSpec {
  std::string column;
  bool raw_volts = false;
  double scale_N_per_V = 1.0;
  double offset_V = 0.0;
};

/// Highest Butterworth order study.yaml (forces.lowpass_order) and `grasp analyze --lowpass-order`
/// take; the filter itself goes to 12.
inline constexpr int kMaxLowpassOrder = 8;

struct ForcesSpec {
  double rate_hz = 200.0;
  std::string time_column = "t_s";
  ChannelSpec index, thumb;
  std::vector<ChannelSpec> table;  ///< load cells under the object (may be empty)
  double lowpass_hz = 10.0;        ///< zero-phase Butterworth cut-off
  int lowpass_order = 2;           ///< Butterworth order (applied forward and backward)
};

struct LedSpot {
  double x_px = 0, y_px = 0, r_px = 0;
};

/// Why an LED spot does not fit inside frames of width x height px ("spot at (x, y) r=R lies
/// outside the WxH frames"), or "" when its whole disc is on the image. The one rule `validate`
/// and the tracker both apply.
std::string LedSpotProblem(const LedSpot& spot, int width, int height);

struct CameraSpec {
  double fps = 30.0;
  std::optional<double> mm_per_px;
  std::optional<double> marker_spacing_mm;           ///< with spacing_between
  std::pair<std::string, std::string> spacing_between;
  std::map<std::string, LedSpot> leds;               ///< object_table, index_object, thumb_object
  std::vector<std::string> object_markers, index_markers, thumb_markers;
  std::string polarity = "auto";  ///< one of PolarityNames()
};

struct ObjectSpec {
  double mass_g = 0, width_mm = 0, height_mm = 0;
  std::vector<std::string> markers;
  std::map<std::string, std::pair<double, double>> marker_layout_mm;  ///< optional template
};

struct StudySpec {
  std::filesystem::path folder;
  std::string name;
  std::string experiment;  ///< one of StudyExperimentNames()
  ObjectSpec object;
  std::optional<ForcesSpec> forces;
  std::optional<CameraSpec> camera;
};

struct TrialSpec {
  std::string id;  ///< the folder name
  std::filesystem::path folder;
  std::string subject;
  std::vector<std::pair<std::string, std::string>> condition;  ///< in file order
  std::optional<std::filesystem::path> forces_csv, video, markers_csv, leds_csv;
  double video_offset_s = 0.0;  ///< time of video frame 0 on the force clock
  /// Set by LoadStudy when trial.yaml or the files it names cannot be read (the one-line error):
  /// the trial fails with it and the batch goes on past it.
  std::string load_error;
};

struct Study {
  StudySpec spec;
  std::vector<TrialSpec> trials;  ///< sorted by id
};

}  // namespace graspkit::analysis
