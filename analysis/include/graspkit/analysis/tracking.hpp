#pragma once
// Overhead-video marker tracking and LED states (thesis §5.2.1, §5.4.1; FORMATS.md markers.csv,
// leds.csv).
//
// Detection: in the first frame, blobs brighter (or darker) than a local background are found over
// the whole image and named by the layout rule (object markers o1..oN left to right, ties top
// first, or object.marker_layout_mm; finger markers split into the shortest 4-point index and
// 3-point thumb chains, each oriented proximal-segment-longest). After that, work
// is limited to a window around each marker's constant-velocity prediction: candidate blobs there
// are refined to a sub-pixel centroid (intensity-weighted over a background-subtracted window, the
// background being the median of the window's border) and matched to tracks by a minimum-cost
// assignment (assignment.hpp) on squared distance, with a gate. A marker with no blob in its gate,
// or whose blob is much smaller than its first-frame size (partly covered), is missing in that frame
// and has no row — never a made-up position.
//
// LEDs: the mean grey level in each spot per frame; the on/off level is Otsu's threshold over all
// spots' means in the trial, with hysteresis (a state changes only past ±h of the threshold).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graspkit/analysis/study.hpp"
#include "graspkit/analysis/study_io.hpp"

namespace graspkit::analysis {

struct TrackOptions {
  /// bright | dark | auto; empty = the camera spec's polarity. auto tries both polarities in the
  /// first frame and keeps the one whose blob count matches the expected markers best.
  std::string polarity;
  /// Markers whose radius (at half contrast) lies outside this range are not markers. Wide on
  /// purpose: a 6 mm mark at 600 mm is ~5 px, finger marks are smaller. The first frame's
  /// background median spans 4·max_radius_px, so a larger maximum costs time once.
  double min_radius_px = 1.5;
  double max_radius_px = 15.0;
  /// Largest distance between a marker's predicted and detected centroid, px. Object markers move
  /// ≤ 1 px per frame at 30 fps in the thesis's trials; fingers faster. A smaller gate is cheaper and
  /// safer against swaps; a larger one survives faster motion.
  double gate_px = 15.0;
  /// A blob smaller than this fraction of the marker's first-frame area is taken as partly
  /// occluded (reported missing): its centroid would be biased toward the visible part.
  double min_area_fraction = 0.6;
  /// Most pixels a marker may differ from a clean disc (ShapeResidual holes + spill + odd ring
  /// pixels beyond its first frame's) and still be measured. Even a 3-px cover of a 5 px-radius
  /// mark moves its centroid by ≈ 0.1 px, so more than one odd pixel means "missing" (FORMATS.md:
  /// a partly hidden marker has no row rather than a biased one).
  int max_shape_residual_px = 1;
  /// A blob larger than this multiple of the first-frame area is a merge (marker + occluder/LED).
  double max_area_factor = 1.8;
  /// After this many consecutive missing frames the prediction stops extrapolating the velocity.
  int coast_frames = 5;
  /// Frames searched at the start for one in which every expected marker is visible; markers get
  /// their identities there. Frames before it have no marker rows.
  int init_search_frames = 30;
  /// Use the container's frame timestamps (CAP_PROP_POS_MSEC) when they are present and strictly
  /// increasing; else k / fps.
  bool use_container_timestamps = true;
  /// Hysteresis half-width as a fraction of the gap between the mean on and off LED levels.
  double led_hysteresis_fraction = 0.15;
  /// LED levels whose on/off classes differ by less than this many grey levels are taken as one
  /// class (the LED never changes); the class is then decided against the image background.
  double led_min_contrast = 25.0;
  /// Refuse videos with more frames than this (a corrupt header can claim billions).
  std::int64_t max_frames = 200000;

  /// Empty when valid, else the first problem (field: what).
  std::string Validate() const;
};

/// What to look for: names in the order they will be assigned, and the LED spots.
struct TrackTargets {
  std::vector<std::string> object, index, thumb;
  std::map<std::string, std::pair<double, double>> object_layout_mm;  ///< optional template
  std::map<std::string, LedSpot> leds;
  std::string polarity = "auto";
  double fps = 30.0;
  std::string source = "camera";  ///< names the origin (study.yaml) in messages
  static TrackTargets FromSpecs(const CameraSpec& camera, const ObjectSpec& object, const std::string& source);
  std::size_t count() const { return object.size() + index.size() + thumb.size(); }
};

/// One detected blob, refined.
struct Blob {
  double x_px = 0, y_px = 0;  ///< sub-pixel centroid (pixel centres at integer coordinates)
  double area_px = 0;         ///< pixels above half contrast
  double contrast = 0;        ///< peak minus local background, grey levels (polarity-corrected)
  double background = 0;      ///< the local background level (polarity-corrected)
};

/// How far a blob is from a clean disc of radius `radius_px` at its centroid: `holes` = pixels of
/// the disc's core (r ≤ R − 1.5) below half contrast, `spill` = pixels of the ring just outside it
/// (R + 1.5 ≤ r ≤ R + 3) above half contrast. A marker partly covered by a finger shows holes (the
/// finger differs from the mark) or spill (the finger looks like the mark and joins it); either
/// biases the centroid, so such a blob is reported missing, not measured. `odd_ring` counts ring
/// pixels more than a quarter of the contrast away from the background either way: something
/// (a finger, in any grey) touches the mark; the tracker compares it with the marker's first frame.
struct ShapeResidual {
  int holes = 0, spill = 0, odd_ring = 0, core = 0;
};
ShapeResidual CalcShapeResidual(const cv::Mat& gray, const Blob& blob, double radius_px, double contrast,
                                bool bright);

/// Sub-pixel centroid of the blob near (x0, y0): intensity-weighted over a window of half-size
/// `half_px`, background = median of the window border, weights = I − bg for pixels above 2σ noise
/// and (when disc_radius_px > 0) within that distance of the current estimate — so a finger or the
/// object's edge nearby does not pull the centroid. Iterates re-centring the window. `gray` is
/// CV_8UC1; dark marks are handled by `bright = false`.
std::optional<Blob> RefineCentroid(const cv::Mat& gray, double x0, double y0, int half_px, bool bright,
                                   double noise_sigma, double disc_radius_px = 0);

/// All marker-like blobs in a whole frame (first frame only: costs a full-frame filter).
/// `exclude` spots (LEDs) are masked out.
std::vector<Blob> DetectBlobs(const cv::Mat& gray, bool bright, const TrackOptions& options,
                              const std::map<std::string, LedSpot>& exclude, double* noise_sigma = nullptr);

/// Robust noise σ of an 8-bit image from the median absolute difference of horizontal neighbours.
double EstimateNoiseSigma(const cv::Mat& gray);

/// Names blobs by the layout rule (see the file comment). Throws InputError (source, frame) if
/// the blobs cannot be named. Returns name → blob index.
std::map<std::string, int> NameMarkers(const std::vector<Blob>& blobs, const TrackTargets& targets,
                                       const std::string& source, int frame);

/// Frame-by-frame tracker: the state kept between frames (a Pinocchio-style workspace).
class MarkerTracker {
 public:
  MarkerTracker(TrackTargets targets, TrackOptions options, std::string source);
  /// Feeds frame k (CV_8UC1 or CV_8UC3 BGR) taken at t_s. Appends rows to markers()/leds-levels.
  void Push(const cv::Mat& frame, int k, double t_s);
  bool initialized() const { return initialized_; }
  int init_frame() const { return init_frame_; }
  bool bright() const { return bright_; }
  const MarkerTable& markers() const { return markers_; }
  /// Mean grey level in each LED spot per pushed frame (LED name → levels, in push order).
  const std::map<std::string, std::vector<double>>& led_levels() const { return led_levels_; }
  const std::vector<int>& frames() const { return frames_; }
  const std::vector<double>& times() const { return times_; }
  double background_level() const { return background_; }

 private:
  struct Track {
    std::string name;
    double x = 0, y = 0, vx = 0, vy = 0;
    int last_frame = 0, missing = 0;
    double area = 0;
    int odd_ring = 0;  ///< first-frame ShapeResidual::odd_ring (e.g. the object's edge nearby)
    bool object = false;  ///< an object marker (else a finger marker)
    double background = 0;  ///< local background of the last detection (polarity-corrected)
  };
  void Initialize(const cv::Mat& gray, int k, double t_s);
  void Step(const cv::Mat& frame, int k, double t_s);
  void MeasureLeds(const cv::Mat& frame);
  TrackTargets targets_;
  TrackOptions options_;
  std::string source_;
  bool initialized_ = false, bright_ = true;
  int init_frame_ = -1, frames_seen_ = 0;
  double sigma_ = 1.0, background_ = 0.0;
  std::vector<Track> tracks_;
  MarkerTable markers_;
  std::map<std::string, std::vector<double>> led_levels_;
  std::map<std::string, std::vector<cv::Point>> led_pixels_;  ///< offsets inside each spot
  std::vector<int> frames_;
  std::vector<double> times_;
  std::vector<double> contrast_;  ///< per track: first-frame peak contrast (threshold at half)
  cv::Mat gray_roi_;              ///< reused buffers
  std::vector<std::uint8_t> seen_;
  std::vector<cv::Point> stack_;
};

/// LED states from per-frame levels (Otsu over all spots + hysteresis; see file comment).
/// `background` decides the class of an LED that never changes when no other LED does either.
LedTable ClassifyLeds(const std::map<std::string, std::vector<double>>& levels, const std::vector<int>& frames,
                      const std::vector<double>& times, double background, const TrackOptions& options,
                      std::map<std::string, double>* thresholds = nullptr);

/// Otsu's threshold for a 1-D sample (maximises the between-class variance); written by hand
/// because cv::threshold's Otsu works only on 8-bit images. Returns the class means too.
double OtsuThreshold(std::vector<double> values, double* low_mean = nullptr, double* high_mean = nullptr);

struct VideoTrack {
  MarkerTable markers;
  LedTable leds;
  int frames = 0;                    ///< camera frames spanned (decoded + skipped_frames)
  double fps = 0;                    ///< the camera spec's (k / fps timing) or the container's
  bool container_timestamps = false; ///< true when t_s came from the container
  /// Frames the container's timestamps show missing (CameraFrameNumbers): dropped by the camera,
  /// or lost in a damaged part of the file. Then `frames` counts camera frames (decoded + these)
  /// and the tables' `frame` is the camera's number; 0 with frame times (k / fps).
  int skipped_frames = 0;
  bool bright = true;                ///< polarity used
  int init_frame = 0;                ///< frame where identities were assigned
  std::map<std::string, double> led_thresholds;
  int width = 0, height = 0;
};

/// Tracks a whole video. Throws InputError naming the video (and frame, field) for an unreadable
/// or truncated file, zero frames, markers never found, or an LED spot outside the image.
VideoTrack TrackVideo(const std::filesystem::path& video, const TrackTargets& targets, const TrackOptions& options = {});
/// Convenience: the camera spec + object spec of a study.
VideoTrack TrackVideo(const std::filesystem::path& video, const StudySpec& study, const TrackOptions& options = {});
/// Same on frames already in memory (tests, other sources); times_s may be empty (k / fps).
VideoTrack TrackFrames(const std::vector<cv::Mat>& frames, const std::vector<double>& times_s,
                       const TrackTargets& targets, const TrackOptions& options = {}, const std::string& source = "frames");

}  // namespace graspkit::analysis
