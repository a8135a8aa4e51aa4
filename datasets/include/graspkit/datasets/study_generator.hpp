#pragma once
// Study generator: writes a human grasp study exactly per FORMATS.md (study.yaml, one folder per
// trial with trial.yaml, forces.csv, video, truth.yaml) from the human grasp model
// (models/human_grasp.hpp), so every analysis claim can be checked against known truth.
//
// Per trial, besides the FORMATS files, the generator writes the per-frame truth the video tools
// test against: truth_markers.csv (`frame,t_s,marker,x_px,y_px,visible`: true projected centres,
// also for hidden markers, visible = 0 when any part of the marker disc is covered) and
// truth_leds.csv (`frame,t_s,led,on`); contact_force trials also get truth_forces.csv (the
// noise-free forces at the sensor rate, same columns as forces.csv in newtons).
//
// Designs (thesis ch. 5), `trials` per subject cycle through the condition cells in this order:
//   displacement  (§5.2) the can (66 mm, 115 mm tall), video only:
//                 speed {fast, slow} × mass_g {30, 120, 210, 300}                 (8 cells)
//   contact_force (§5.3) the 230 g object (55 mm, 100 mm), forces + video:
//                 designated {none, index, none, thumb}                            (4 cells)
//   finger_motion (§5.4) the deformable cylinder (55 mm, 15 g), video of 7 finger markers:
//                 vision {false, true}                                             (2 cells)
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "graspkit/models/names.hpp"

namespace graspkit::datasets {

struct StudyGeneratorOptions {
  std::string experiment = "contact_force";  ///< one of StudyExperiments()
  int subjects = 0;        ///< 0: the thesis design (3 for displacement, 5 otherwise)
  int trials = 0;          ///< per subject; 0: one pass through the condition cells
  std::uint64_t seed = 1;
  std::filesystem::path out;
  double fps = 30.0;       ///< camera frame rate (the thesis camera: 30 Hz)
  double noise_scale = 1.0;  ///< multiplies every sensor noise level (0 = noise-free sensors)
  /// One of VideoCodecNames(): mjpg → video.avi (lossy, fast to decode); ffv1 → video.mkv (lossless).
  std::string codec = "mjpg";
  bool raw_volts = false;  ///< forces.csv in amplifier volts, scale/offset in study.yaml
  bool video = true;       ///< false: no video (truth CSVs are still written)
  int width_px = 640, height_px = 480;  ///< image size; the field of view stays that of 640 × 480
  int threads = 0;         ///< trials generated in parallel (0 = all cores); output is identical
  int progress = -1;       ///< -1 auto (terminal, not CI), 0 off, 1 on
  /// Generate only these trial ids (e.g. "S1-01"); empty = all. Each trial has its own random
  /// streams, so a subset is byte-identical to the same trials of a full run (used by the
  /// regression tests on the shipped samples).
  std::vector<std::string> only_trials;

  /// False with a reason for the first invalid field.
  bool Validate(std::string* why) const;
};

struct GenerateStudyResult {
  std::filesystem::path folder;
  std::vector<std::string> trial_ids;
  std::size_t frames = 0;     ///< video frames written in total
  std::uintmax_t bytes = 0;   ///< size of everything written
  double seconds = 0;         ///< wall time
};

/// Generates the study into options.out (created; refused if it exists and is not empty unless
/// it is an earlier generated study, which is then replaced file by file). Throws InputError for
/// invalid options.
GenerateStudyResult GenerateStudy(const StudyGeneratorOptions& options);

/// Object fiducials o1..o5 source layout on the top face [m, object frame: x right, y away from
/// the subject], in drawing order (not yet named left to right).
std::vector<std::array<double, 2>> ObjectMarkerLayout(const std::string& experiment);

/// The experiment names accepted by GenerateStudy: analysis::StudyExperimentNames(), the
/// experiments a study.yaml may name.
const std::vector<std::string>& StudyExperiments();
/// The video codecs GenerateStudy writes: mjpg, ffv1.
const NameList& VideoCodecNames();

}  // namespace graspkit::datasets
