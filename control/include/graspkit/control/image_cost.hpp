#pragma once
// Image costs for positioning by visual servoing (thesis §2.4.3 eq. 2.23, §4.2 eqs. 4.1, 4.2).
// Every cost is a sum of squared residuals, F = ‖f‖² (eq. 2.11 up to the factor 1/2), so the
// simplex (cost only) and Gauss–Newton (residual f) minimise the same function.
#include <array>
#include <complex>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "graspkit/models/names.hpp"

namespace graspkit::control {

/// Is the object brighter (white cup on black, teapot) or darker (screw, dots on white) than
/// its background? Decided from the goal image: the background is the image border.
enum class Polarity { kBrightObject, kDarkObject };

/// Features of the object's image (eq. 4.1, Fig. 4.2): the object's pixels from an Otsu-thresholded
/// mask (OpenCV), its moments grey-level (coverage-weighted: sub-pixel on area-integrating images).
struct ImageFeatures {
  bool found = false;      ///< something was segmented
  double x_px = 0;         ///< centroid (first moments)
  double y_px = 0;
  double size_px = 0;      ///< area s (zeroth moment)
  double form_factor = 1;  ///< l_long / l_short: longest / shortest distance centroid -> contour
  double axis_rad = 0;     ///< principal-axis angle from the second moments (in-plane orientation)
  /// Central moments of order 2 and 3 over the zeroth (μ20, μ11, μ02 in px², μ30, μ21, μ12, μ03
  /// in px³), image axes: the order-3 ones see perspective (the nearer end of an object imaged
  /// larger), which an orbit about the object changes while centroid, size and axis hardly move.
  std::array<double, 7> central_moments{};
  /// Centroids of the separate blobs, largest first (the four-dot target of §2.4.3).
  std::vector<Eigen::Vector2d> blobs;
};

ImageFeatures ExtractFeatures(const cv::Mat& grey, Polarity polarity);
/// Gives the blobs an identity that survives rotation, scaling and moderate perspective: the one
/// farthest from their barycentre first, then the others counter-clockwise (image y down) from
/// it. Empty when fewer than 3 blobs.
std::vector<Eigen::Vector2d> LabelBlobs(const std::vector<Eigen::Vector2d>& blobs);
/// Polarity from the image border (the background) against the Otsu threshold.
Polarity DetectPolarity(const cv::Mat& grey);

/// Moment features of an image (CostKind::kMoments). The density is the grey level minus the
/// background level (the goal's border mean), clipped at 0 — inverted for a dark object — so
/// that the shading inside the object counts, not only its silhouette (Tahri & Chaumette 2005
/// take the same moments of a dense image region).
struct MomentFeatures {
  bool found = false;
  double m00 = 0;             ///< zeroth moment (grey-level mass)
  double x_px = 0, y_px = 0;  ///< centroid (first moments / m00)
  double rho_px = 0;          ///< radius of gyration sqrt((mu20 + mu02) / m00): the size, in px
  /// Complex central moments c_pq = Σ w (u + iv)^p (u − iv)^q / (m00 rho^(p+q)) about the
  /// centroid (u, v): invariant to image translation, scale and the grey-level gain, and turned
  /// by e^{i(p−q)α} when the image turns by α about its centroid (Flusser's rotation rule).
  /// c11 = 1 by construction; c20 carries the order-2 shape, c21 and c30 the order-3 shape.
  std::complex<double> c20, c21, c30;
};
MomentFeatures ExtractMomentFeatures(const cv::Mat& grey, Polarity polarity, double background);
/// The in-plane rotation α (rad, in (−π, π]) that turns `goal`'s moment shape onto `current`'s:
/// argmin over α of Σ_pq w_pq |c_pq(current) e^{−i(p−q)α} − c_pq(goal)|² (weights w2 on c20,
/// w3 on c21 and c30), found on a 1° grid over the full turn and refined by Newton steps.
/// Unique thanks to the order-1 rotation of c21 when the object is not rotationally symmetric.
double AlignMomentsRoll(const MomentFeatures& current, const MomentFeatures& goal, double w2, double w3);

enum class CostKind {
  kCentering,     ///< eq. 2.23: (x − W/2)² + (y − H/2)²
  kIllustrative,  ///< eq. 4.1 (+ optional in-plane orientation term, for elongated objects)
  kSsd,           ///< eq. 4.2 on area-averaged images
  kCombined,      ///< eq. 4.1 + eq. 4.2 ("Cmb", §4.2.5)
  kDots,          ///< §2.4.3 6-DOF positioning: barycentre (x, y) + the 4 dot distances
  /// The image coordinates of every blob of the goal view, labelled without a model (see
  /// LabelBlobs): the classical point-feature vector of image-based servoing (§2.4.3, 2N
  /// residuals), well conditioned on all 6 DOF for the asymmetric four-dot target.
  kPoints,
  /// Image moments of the background-subtracted grey levels (Chaumette 2004; Tahri & Chaumette
  /// 2005): centroid, size (square root of the zeroth moment) and the scale-normalised central
  /// moments of order 2 and 3 (see MomentFeatures) — a short residual that varies smoothly with
  /// the pose over a wide basin, for textured or shaded objects without distinct points (the
  /// teapot of §4.3.2).
  kMoments,
};
/// One of CostKindSpellings(); throws InputError otherwise.
CostKind ParseCostKind(std::string_view name);
/// The cost's name, one of CostKindNames().
std::string CostKindName(CostKind kind);
/// The costs' names in the enum's order: centering, illustrative, ssd, combined, dots, points, moments.
const NameList& CostKindNames();
/// Every spelling ParseCostKind accepts: CostKindNames() with each short form after its name
/// (ill = illustrative, cmb = combined, as the thesis's tables write them).
const NameList& CostKindSpellings();

struct CostOptions {
  CostKind kind = CostKind::kCombined;
  /// Weights of eq. 4.1 (W1, W2 on pixels², W3 on the size ratio, W4 on the form factor) and the
  /// orientation weight W5 (0 = eq. 4.1 as printed; used for the elongated screw).
  double w1 = 1, w2 = 1, w3 = 2000, w4 = 2000, w5 = 0;
  /// Weight of the SSD term: F_ssd = w_ssd · mean over pixels of ((P − P_ref)/255)² (eq. 4.2
  /// divided by the pixel count, so the weight does not depend on the resolution).
  double w_ssd = 2000;
  /// SSD on the image area-averaged by this factor (4: 320×240 -> 80×60): the averaging makes
  /// the cost vary smoothly with sub-pixel motion of the edges, and keeps the residual short
  /// enough for a Jacobian estimate in the hybrid scheme.
  int ssd_downsample = 4;
  /// §4.3.2: compare with references rotated off-line about the image centre (roll-invariant
  /// SSD); 0 = off, else the number of rotated references over 360°.
  int rotated_references = 0;
  /// Weight of each blob-distance residual of kDots (pixels).
  double w_dots = 1;
  /// Weight of the moment residuals added to eq. 4.1 (kIllustrative, kCombined) when > 0: the 7
  /// central moments of ImageFeatures against the goal's, each scaled to pixels by the goal's
  /// size L = √S (μ_pq / L^(p+q−1)). 0 = eq. 4.1 as printed. Used for the screw.
  double w_moments = 0;
  /// kMoments: weights of the order-2 and order-3 shape residuals and of the roll residual.
  /// Each is multiplied by the goal's radius of gyration [px] so that it reads in pixels, like
  /// the centroid and size terms (the roll residual is then the arc the object's outline turns).
  /// Defaults from a sweep on the 24-goal test (README): shape ×2 so that the tilt, which shows
  /// only in the shape, is not drowned by the centroid; roll ×0.5 so that a large roll does not
  /// dominate the first steps.
  double w_moments2 = 2, w_moments3 = 2, w_roll = 0.5;

  /// Throws InputError naming the bad field.
  void Validate() const;
};

/// A cost bound to one goal image (the "view at the right position", §4.2.2).
class ImageCost {
 public:
  ImageCost(const CostOptions& options, const cv::Mat& goal_image);

  struct Value {
    double cost = 0;
    Eigen::VectorXd residual;
    ImageFeatures features;
    int reference = 0;  ///< which (rotated) reference the SSD term used
  };
  /// Cost of an image. An image where the object is lost gets a large finite cost (the simplex
  /// must be able to rank it) built from the same residuals (features at the image corner).
  Value Evaluate(const cv::Mat& image) const;
  /// The same without the centroid terms: used for frames taken while the centering loop is not
  /// yet correcting them (Si/Mi samples, §4.3.1).
  Value EvaluateUncentered(const cv::Mat& image) const;
  /// The same against one given (rotated) reference instead of the best one: a residual that is
  /// a continuous function of the pose, for Jacobian-based servoing near the goal.
  Value EvaluateAgainst(const cv::Mat& image, int reference) const;
  int reference_count() const { return static_cast<int>(references_.size()); }

  int residual_size() const;
  const ImageFeatures& goal_features() const { return goal_; }
  const CostOptions& options() const { return options_; }
  Polarity polarity() const { return polarity_; }

 private:
  Value EvaluateImpl(const cv::Mat& image, bool with_centroid, int reference = -1) const;
  CostOptions options_;
  Polarity polarity_;
  ImageFeatures goal_;
  int width_ = 0, height_ = 0;
  std::vector<Eigen::Vector2d> goal_points_;  ///< labelled goal blobs (kPoints)
  std::vector<cv::Mat> references_;  ///< area-averaged goal, rotated copies when asked (CV_32F)
  double background_ = 0;            ///< kMoments: the goal's background grey level
  MomentFeatures goal_moments_;      ///< kMoments
};

}  // namespace graspkit::control
