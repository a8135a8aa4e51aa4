#pragma once
// Grey-level frame rendering for the generated videos: shapes are painted with their exact area
// coverage per pixel (4 × 4 supersampling on the boundary pixels only), so the intensity centroid
// of a disc is its true projected centre to well below a pixel; then a slight optical blur and
// sensor noise. OpenCV's drawing functions are not used for the shapes because their
// anti-aliasing works on 1/16-px fixed-point outlines and does not give area coverage.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "graspkit/models/seeded_rng.hpp"

namespace graspkit::datasets {

class FrameCanvas {
 public:
  FrameCanvas(int width, int height, float background);
  /// Illumination fall-off towards the corners (×(1 − k r²), r = 1 at the corner).
  void Vignette(double k);
  void FillDisc(const Eigen::Vector2d& c, double r, float level);
  void FillCapsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, float level);
  /// Convex polygon, vertices in order (either orientation).
  void FillConvexPolygon(const std::vector<Eigen::Vector2d>& pts, float level);
  /// Gaussian blur (optics), then additive Gaussian noise of sd `noise_sd` grey levels, then
  /// rounding to 8 bits. Deterministic for the rng state.
  cv::Mat Finish(double blur_sigma_px, double noise_sd, models::SeededRng& rng) const;
  const cv::Mat& image() const { return img_; }

 private:
  template <class SignedDistance>
  void Fill(double x0, double y0, double x1, double y1, float level, SignedDistance sd);
  cv::Mat img_;  // CV_32F
};

/// Distance from p to the segment ab.
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace graspkit::datasets
