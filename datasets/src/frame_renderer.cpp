#include "graspkit/datasets/frame_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace graspkit::datasets {
namespace {

/// Inverse standard-normal CDF (Acklam's rational approximation, |error| < 1.2e-9), written
/// here so the noise table is the same on every platform.
double InverseNormalCdf(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  const double plow = 0.02425;
  if (p < plow) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - plow) return -InverseNormalCdf(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

/// 4096 equiprobable normal quantiles: per-pixel noise from 12 random bits (fast, and exactly
/// reproducible; the quantile grid is far finer than the 8-bit output).
const std::array<float, 4096>& NoiseTable() {
  static const std::array<float, 4096> table = [] {
    std::array<float, 4096> t{};
    for (int i = 0; i < 4096; ++i) t[i] = static_cast<float>(InverseNormalCdf((i + 0.5) / 4096.0));
    return t;
  }();
  return table;
}

}  // namespace

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

FrameCanvas::FrameCanvas(int width, int height, float background)
    : img_(height, width, CV_32F, cv::Scalar(background)) {}

void FrameCanvas::Vignette(double k) {
  const double cx = 0.5 * (img_.cols - 1), cy = 0.5 * (img_.rows - 1);
  const double r2max = cx * cx + cy * cy;
  for (int y = 0; y < img_.rows; ++y) {
    float* row = img_.ptr<float>(y);
    for (int x = 0; x < img_.cols; ++x) {
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r2max;
      row[x] = static_cast<float>(row[x] * (1.0 - k * r2));
    }
  }
}

template <class SignedDistance>
void FrameCanvas::Fill(double x0, double y0, double x1, double y1, float level, SignedDistance sd) {
  const int xa = std::max(0, static_cast<int>(std::floor(x0 - 1))), xb = std::min(img_.cols - 1, static_cast<int>(std::ceil(x1 + 1)));
  const int ya = std::max(0, static_cast<int>(std::floor(y0 - 1))), yb = std::min(img_.rows - 1, static_cast<int>(std::ceil(y1 + 1)));
  for (int y = ya; y <= yb; ++y) {
    float* row = img_.ptr<float>(y);
    for (int x = xa; x <= xb; ++x) {
      const double d = sd(Eigen::Vector2d(x, y));
      double cov;
      if (d <= -0.75) {
        cov = 1.0;
      } else if (d >= 0.75) {
        continue;
      } else {  // boundary pixel: area coverage from 4 × 4 sub-samples
        int in = 0;
        for (int j = 0; j < 4; ++j)
          for (int i = 0; i < 4; ++i)
            if (sd(Eigen::Vector2d(x - 0.375 + 0.25 * i, y - 0.375 + 0.25 * j)) < 0) ++in;
        cov = in / 16.0;
      }
      row[x] = static_cast<float>(row[x] + cov * (level - row[x]));
    }
  }
}

void FrameCanvas::FillDisc(const Eigen::Vector2d& c, double r, float level) {
  Fill(c.x() - r, c.y() - r, c.x() + r, c.y() + r, level, [&](const Eigen::Vector2d& p) { return (p - c).norm() - r; });
}

void FrameCanvas::FillCapsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, float level) {
  Fill(std::min(a.x(), b.x()) - r, std::min(a.y(), b.y()) - r, std::max(a.x(), b.x()) + r, std::max(a.y(), b.y()) + r, level,
       [&](const Eigen::Vector2d& p) { return DistanceToSegment(p, a, b) - r; });
}

void FrameCanvas::FillConvexPolygon(const std::vector<Eigen::Vector2d>& pts, float level) {
  if (pts.size() < 3) return;
  double area2 = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const auto& q = pts[(i + 1) % pts.size()];
    area2 += p.x() * q.y() - q.x() * p.y();
  }
  const double orient = area2 >= 0 ? 1.0 : -1.0;
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (const auto& p : pts) x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  // Max of the edge half-plane distances: exact inside, a lower bound outside (enough for the
  // inside/outside/boundary decision).
  Fill(x0, y0, x1, y1, level, [&](const Eigen::Vector2d& p) {
    double d = -1e30;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d e = pts[(i + 1) % pts.size()] - pts[i];
      const Eigen::Vector2d n = orient * Eigen::Vector2d(e.y(), -e.x()).normalized();
      d = std::max(d, n.dot(p - pts[i]));
    }
    return d;
  });
}

cv::Mat FrameCanvas::Finish(double blur_sigma_px, double noise_sd, models::SeededRng& rng) const {
  cv::Mat f;
  if (blur_sigma_px > 0)
    cv::GaussianBlur(img_, f, cv::Size(0, 0), blur_sigma_px, blur_sigma_px, cv::BORDER_REPLICATE);
  else
    f = img_.clone();
  cv::Mat out(f.rows, f.cols, CV_8U);
  const auto& table = NoiseTable();
  std::uint64_t bits = 0;
  int left = 0;
  for (int y = 0; y < f.rows; ++y) {
    const float* src = f.ptr<float>(y);
    std::uint8_t* dst = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < f.cols; ++x) {
      if (left == 0) bits = rng.Bits(), left = 5;
      const float n = table[bits & 4095u];
      bits >>= 12;
      --left;
      const float v = src[x] + static_cast<float>(noise_sd) * n;
      dst[x] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return out;
}

}  // namespace graspkit::datasets
