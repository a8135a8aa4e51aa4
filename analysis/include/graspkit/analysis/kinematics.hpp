#pragma once
// Quantities derived from tracked markers (thesis §5.2.2, §5.4.2): contact instants from LED
// states, object displacement in the first-contact and lift-up phases (Fig. 5.3–5.5, Table 5.2),
// the index:thumb fingertip displacement ratio (Fig. 5.17/5.18) and the joint angles θ1..θ5
// (Fig. 5.19–5.21).
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "graspkit/analysis/study.hpp"
#include "graspkit/analysis/study_io.hpp"

namespace graspkit::analysis {

/// Markers per frame: NaN where a marker is missing. `interpolated` marks positions filled by
/// FillGaps (derived quantities only; markers.csv never holds them).
struct MarkerSeries {
  int n_frames = 0;
  std::vector<double> t_s;  ///< per frame (NaN for a frame with no row at all)
  std::map<std::string, std::vector<cv::Point2d>> xy;
  std::map<std::string, std::vector<std::uint8_t>> interpolated;
  /// Position of `name` at frame k, or nullopt when missing (or unknown name / out of range).
  std::optional<cv::Point2d> At(const std::string& name, int k) const;
};

/// Builds the per-frame series from markers.csv rows. `n_frames` ≤ 0: max frame + 1.
MarkerSeries ToSeries(const MarkerTable& t, int n_frames = 0);

/// Fills interior gaps of at most `max_gap_frames` missing frames by linear interpolation between
/// the frames either side (a gap at the start or end is never filled). Returns the number filled.
int FillGaps(MarkerSeries& s, int max_gap_frames);

/// mm per pixel from camera.scale: mm_per_px, or marker_spacing_mm / distance between the two
/// named markers (mean over the frames where both are visible). Throws InputError(`source`,
/// camera.scale) when the scale is missing or its markers never both visible.
double CalcMmPerPx(const CameraSpec& camera, const MarkerSeries& s, const std::string& source);

/// Contact events read from the LED states (FORMATS.md LED names object_table, index_object,
/// thumb_object). A contact is the first frame the LED is on; lift-off is the first frame after
/// the later contact in which object_table is off. Frames, not interpolated: the contact happened
/// in (t[k−1], t[k]].
/// Contact and lift-off frames from the LED table. A contact LED already lit in the LED's first
/// frame is a contact that began before the video: its instant is unknown (censored), so no
/// frame or time is given for it and `*_before_video` says so; the first finger is then the
/// censored one only if the other finger's LED lights more than `simultaneity_frames` later,
/// else "". `first_frame`: the recording's first frame (default: the LED table's first).
struct LedEvents {
  std::optional<int> index_frame, thumb_frame, liftoff_frame;
  std::optional<double> index_s, thumb_s, liftoff_s;
  bool index_before_video = false, thumb_before_video = false;
  /// index | thumb | both ("both": within `simultaneity_frames` frames, 0 = the same frame) | "".
  std::string first_finger;
};
LedEvents CalcLedEvents(const LedTable& leds, int simultaneity_frames = 0,
                        std::optional<int> first_frame = std::nullopt);

/// Object displacement (Fig. 5.3–5.5). Reference = each marker's mean position over the
/// `pre_frames` frames before the first contact (frame 0 when contact is at frame 0). With
/// p_m(k) the marker's position at frame k and the mean taken over the object markers visible
/// at both frames:
///   disp_first = mean_m |p_m(second contact) − ref_m|   (first-contact phase, t1..t2)
///   disp_lift  = mean_m |p_m(lift-off) − p_m(second contact)|   (lift-up phase)
///   disp_total = mean_m |p_m(lift-off) − ref_m|   (before contact → lift, Fig. 5.3)
/// p_m(lift-off) = p_m(L−1) + liftoff_fraction · (p_m(L) − p_m(L−1)), L = liftoff_frame (the
/// first frame with the table LED dark: lift-off lies in (t[L−1], t[L]]); 1 reads frame L itself.
struct Displacement {
  std::optional<double> first_mm, lift_mm, total_mm;
  int markers_used = 0;
  bool used_interpolated = false;  ///< a position came from FillGaps
};
Displacement CalcObjectDisplacement(const MarkerSeries& s, const std::vector<std::string>& object_markers,
                                    double mm_per_px, int first_contact_frame,
                                    std::optional<int> second_contact_frame, std::optional<int> liftoff_frame,
                                    int pre_frames = 5, double liftoff_fraction = 1.0);

/// The 7 finger markers in camera.markers order: index_mcp, index_pip, index_dip, index_tip,
/// thumb_mcp, thumb_ip, thumb_tip.
using FingerPoints = std::array<cv::Point2d, 7>;

/// Flexion sense of each digit (+1: counter-clockwise in image coordinates, −1: clockwise): the
/// sense in which the digit's chain already curls from its proximal to its distal segment (a finger
/// flexes further the way it is bent). A straight digit takes the opposite of the other digit's.
std::array<int, 2> CalcFlexionSense(const FingerPoints& p);

/// θ1..θ5 (Fig. 5.19: "the back of the finger is a straight line, the angle is its gradient"): the
/// direction of each segment's line in the image, radians — θ1 index DIP→tip, θ2 index PIP→DIP,
/// θ3 index MCP→PIP, θ4 thumb MCP→IP, θ5 thumb IP→tip — signed so that flexion (the segment's
/// distal end turning towards the other digit) is positive: angle × the digit's flexion sense.
std::array<double, 5> CalcSegmentAngles(const FingerPoints& p, const std::array<int, 2>& sense);

/// Finger motion in a squeeze (§5.4): from the first frame with all seven finger markers to the
/// frame of the smallest tip-to-tip distance (the object most compressed: the action complete).
///   ratio_index = |Δ index_tip| / (|Δ index_tip| + |Δ thumb_tip|)   (Fig. 5.17/5.18)
///   theta_range_deg[j] = θj(end) − θj(start), wrapped to (−180°, 180°], signed (Fig. 5.20/5.21),
///   with the flexion sense taken once, at the start frame
struct FingerMotion {
  std::optional<double> ratio_index, index_travel_mm, thumb_travel_mm;
  std::optional<std::array<double, 5>> theta_range_deg;
  int start_frame = -1, end_frame = -1;
  bool used_interpolated = false;
};
/// index = [mcp, pip, dip, tip], thumb = [mcp, ip, tip] (camera.markers order).
FingerMotion CalcFingerMotion(const MarkerSeries& s, const std::vector<std::string>& index,
                              const std::vector<std::string>& thumb, double mm_per_px);

}  // namespace graspkit::analysis
