#pragma once
// Synthetic overhead-camera frames with known truth, for the tracking tests and the benchmark:
// anti-aliased discs (8×8 supersampling per edge pixel), LED spots, a rectangular occluder,
// Gaussian noise from a seeded generator (Box–Muller on mt19937_64: bit-exact across platforms).
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

namespace graspkit::testing {

struct Disc {
  double x, y, r;
  double level;  // grey level inside
};

class NoiseSource {
 public:
  explicit NoiseSource(std::uint64_t seed) : rng_(seed) {}
  double Gauss() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = 0;
    do u1 = (rng_() >> 11) * 0x1.0p-53;
    while (u1 <= 0);
    const double u2 = (rng_() >> 11) * 0x1.0p-53;
    const double m = std::sqrt(-2.0 * std::log(u1));
    spare_ = m * std::sin(2 * M_PI * u2);
    has_spare_ = true;
    return m * std::cos(2 * M_PI * u2);
  }
  double Uniform() { return (rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0;
};

/// Renders discs over a flat background into a float image (no noise yet). Coverage by 8×8
/// supersampling in the anti-aliased rim; pixel centres at integer coordinates.
inline void DrawDisc(cv::Mat& img, const Disc& d) {
  const int x0 = std::max(0, int(std::floor(d.x - d.r - 1))), x1 = std::min(img.cols - 1, int(std::ceil(d.x + d.r + 1)));
  const int y0 = std::max(0, int(std::floor(d.y - d.r - 1))), y1 = std::min(img.rows - 1, int(std::ceil(d.y + d.r + 1)));
  for (int y = y0; y <= y1; ++y) {
    float* p = img.ptr<float>(y);
    for (int x = x0; x <= x1; ++x) {
      const double dist = std::hypot(x - d.x, y - d.y);
      double cov;
      if (dist <= d.r - 0.75) cov = 1;
      else if (dist >= d.r + 0.75) cov = 0;
      else {
        int in = 0;
        for (int sy = 0; sy < 8; ++sy)
          for (int sx = 0; sx < 8; ++sx) {
            const double px = x - 0.5 + (sx + 0.5) / 8, py = y - 0.5 + (sy + 0.5) / 8;
            if ((px - d.x) * (px - d.x) + (py - d.y) * (py - d.y) <= d.r * d.r) ++in;
          }
        cov = in / 64.0;
      }
      p[x] = static_cast<float>(p[x] * (1 - cov) + d.level * cov);
    }
  }
}

/// Adds noise, rounds and clamps to 8-bit.
inline cv::Mat Quantise(const cv::Mat& f, double sigma, NoiseSource& noise, bool bgr = false) {
  cv::Mat out(f.rows, f.cols, CV_8UC1);
  for (int y = 0; y < f.rows; ++y) {
    const float* p = f.ptr<float>(y);
    std::uint8_t* q = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < f.cols; ++x) {
      const double v = p[x] + (sigma > 0 ? sigma * noise.Gauss() : 0.0);
      q[x] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  if (!bgr) return out;
  cv::Mat c;
  cv::Mat ch[3] = {out, out, out};
  cv::merge(ch, 3, c);
  return c;
}

}  // namespace graspkit::testing
