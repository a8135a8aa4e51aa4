#include "graspkit/control/image_cost.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "graspkit/models/error.hpp"

namespace graspkit::control {
namespace {

double BorderMean(const cv::Mat& grey) {
  double sum = 0;
  int n = 0;
  for (int x = 0; x < grey.cols; ++x) {
    sum += grey.at<std::uint8_t>(0, x) + grey.at<std::uint8_t>(grey.rows - 1, x);
    n += 2;
  }
  for (int y = 0; y < grey.rows; ++y) {
    sum += grey.at<std::uint8_t>(y, 0) + grey.at<std::uint8_t>(y, grey.cols - 1);
    n += 2;
  }
  return sum / n;
}

cv::Mat AreaAverage(const cv::Mat& grey, int factor) {
  cv::Mat f, small;
  grey.convertTo(f, CV_32F, 1.0 / 255.0);
  if (factor <= 1) return f;
  cv::resize(f, small, cv::Size(grey.cols / factor, grey.rows / factor), 0, 0, cv::INTER_AREA);
  return small;
}

double WrapHalfTurn(double a) {
  // Orientation of an axis is defined modulo pi.
  const double pi = std::numbers::pi;
  a = std::fmod(a, pi);
  if (a > pi / 2) a -= pi;
  if (a <= -pi / 2) a += pi;
  return a;
}

}  // namespace

Polarity DetectPolarity(const cv::Mat& grey) {
  // The object raises the mean above the border's (the background) when it is brighter. (Otsu's
  // threshold is no good here: on a two-level image it equals the lower level.)
  return BorderMean(grey) < cv::mean(grey)[0] ? Polarity::kBrightObject : Polarity::kDarkObject;
}

namespace {

/// Raw moments up to order 3 of a weighted pixel set, about the image centre.
struct RawMoments {
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0, m30 = 0, m21 = 0, m12 = 0, m03 = 0;
  void Add(const RawMoments& o) {
    m00 += o.m00;
    m10 += o.m10;
    m01 += o.m01;
    m20 += o.m20;
    m11 += o.m11;
    m02 += o.m02;
    m30 += o.m30;
    m21 += o.m21;
    m12 += o.m12;
    m03 += o.m03;
  }
};

/// The most frequent grey level of [lo, hi] (a uniform background or face; robust to the mixed
/// edge pixels that would bias a mean).
int ModeLevel(const std::array<int, 256>& hist, int lo, int hi) {
  int best = lo;
  for (int v = lo; v <= hi; ++v)
    if (hist[static_cast<std::size_t>(v)] > hist[static_cast<std::size_t>(best)]) best = v;
  return best;
}

}  // namespace

ImageFeatures ExtractFeatures(const cv::Mat& grey, Polarity polarity) {
  ImageFeatures f;
  // A uniform image (object out of view) has no meaningful Otsu split.
  double lo = 0, hi = 0;
  cv::minMaxLoc(grey, &lo, &hi);
  if (hi - lo < 20) return f;
  cv::Mat mask;
  const int type = (polarity == Polarity::kBrightObject ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV) | cv::THRESH_OTSU;
  const double otsu = cv::threshold(grey, mask, 0, 255, type);
  const double count = cv::countNonZero(mask);
  const double total = static_cast<double>(grey.rows) * grey.cols;
  if (count < 4 || count > 0.9 * total) return f;
  f.found = true;

  // Grey-level (coverage-weighted) moments. The Otsu mask says which pixels belong to which blob;
  // its interior pixels (the mask eroded by one pixel) weigh 1, and each pixel of the band around
  // its edge (the mask dilated minus the interior) weighs its covered fraction on an
  // area-integrating (anti-aliased) image, w = (I − I_bg)/(I_obj − I_bg) clamped to [0, 1], with
  // I_obj the most object-like level of its 3×3 neighbourhood (the local shade of the object, so
  // shading does not count as coverage) and I_bg the mode of the background class (the uniform
  // table; a mean would be biased by the mixed edge pixels). The centroid then moves continuously
  // with sub-pixel motion of the edges instead of in steps of whole pixels (binary-mask
  // centroids: ~0.02 px on a 10-px dot, i.e. ~2 mm of orbit about the four-dot target). On a
  // point-sampled (hard-edged) image the band pixels are 0 or 1 and this is the binary moment.
  // Written by hand: OpenCV has no coverage-weighted blob moments.
  std::array<int, 256> hist{};
  for (int y = 0; y < grey.rows; ++y) {
    const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
    for (int x = 0; x < grey.cols; ++x) ++hist[row[x]];
  }
  const int t = static_cast<int>(otsu);
  const bool bright = polarity == Polarity::kBrightObject;
  const double level_bg = bright ? ModeLevel(hist, 0, t) : ModeLevel(hist, std::min(t + 1, 255), 255);

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  RawMoments all;
  const double ox = grey.cols / 2.0, oy = grey.rows / 2.0;
  std::vector<std::pair<double, Eigen::Vector2d>> blobs;
  std::size_t largest = 0;
  double largest_area = -1;
  cv::Mat blob_mask, support, inner;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    // The blob's pixels (its filled contour less its holes) in an ROI one pixel larger than its box.
    const cv::Rect box = cv::boundingRect(contours[i]);
    const cv::Rect roi = (box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, grey.cols, grey.rows);
    blob_mask = cv::Mat::zeros(roi.size(), CV_8UC1);
    cv::drawContours(blob_mask, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), 0,
                     -roi.tl());
    blob_mask &= mask(roi);  // holes stay out of the interior, their edges are in the band
    cv::dilate(blob_mask, support, kernel);
    cv::erode(blob_mask, inner, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    RawMoments bm;
    for (int y = 0; y < roi.height; ++y) {
      const std::uint8_t* sup = support.ptr<std::uint8_t>(y);
      const std::uint8_t* in = inner.ptr<std::uint8_t>(y);
      const int gy = y + roi.y;
      for (int x = 0; x < roi.width; ++x) {
        if (!sup[x]) continue;
        const int gx = x + roi.x;
        double w = 1;
        if (!in[x]) {
          const double v = grey.at<std::uint8_t>(gy, gx);
          double obj = v;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int yy = gy + dy, xx = gx + dx;
              if (yy < 0 || xx < 0 || yy >= grey.rows || xx >= grey.cols) continue;
              const double n = grey.at<std::uint8_t>(yy, xx);
              obj = bright ? std::max(obj, n) : std::min(obj, n);
            }
          const double contrast = obj - level_bg;
          w = std::abs(contrast) < 1 ? 0.0 : std::clamp((v - level_bg) / contrast, 0.0, 1.0);
        }
        if (w <= 0) continue;
        bm.m00 += w;
        bm.m10 += w * (gx - ox);
        bm.m01 += w * (gy - oy);
        // About the image centre (ox, oy): keeps the order-3 sums small (less cancellation).
        const double px = gx - ox, py = gy - oy;
        bm.m20 += w * px * px;
        bm.m11 += w * px * py;
        bm.m02 += w * py * py;
        bm.m30 += w * px * px * px;
        bm.m21 += w * px * px * py;
        bm.m12 += w * px * py * py;
        bm.m03 += w * py * py * py;
      }
    }
    all.Add(bm);
    const double area = std::abs(cv::contourArea(contours[i]));
    if (area > largest_area) {
      largest_area = area;
      largest = i;
    }
    if (area > 1 && bm.m00 > 0) blobs.emplace_back(bm.m00, Eigen::Vector2d(bm.m10 / bm.m00 + ox, bm.m01 / bm.m00 + oy));
  }
  if (all.m00 <= 0) {
    f.found = false;
    return f;
  }
  const double xc = all.m10 / all.m00, yc = all.m01 / all.m00;  // about (ox, oy)
  f.x_px = xc + ox;
  f.y_px = yc + oy;
  f.size_px = all.m00;
  const double mu20 = all.m20 - xc * all.m10, mu02 = all.m02 - yc * all.m01, mu11 = all.m11 - xc * all.m01;
  f.axis_rad = 0.5 * std::atan2(2 * mu11, mu20 - mu02);
  // Central moments of order 3 from the raw ones (shift by the centroid).
  const double mu30 = all.m30 - 3 * xc * all.m20 + 2 * xc * xc * all.m10;
  const double mu21 = all.m21 - 2 * xc * all.m11 - yc * all.m20 + 2 * xc * xc * all.m01;
  const double mu12 = all.m12 - 2 * yc * all.m11 - xc * all.m02 + 2 * yc * yc * all.m10;
  const double mu03 = all.m03 - 3 * yc * all.m02 + 2 * yc * yc * all.m01;
  f.central_moments = {mu20 / all.m00, mu11 / all.m00, mu02 / all.m00, mu30 / all.m00, mu21 / all.m00, mu12 / all.m00, mu03 / all.m00};
  std::sort(blobs.begin(), blobs.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& b : blobs) f.blobs.push_back(b.second);
  if (!contours.empty()) {
    double lmax = 0, lmin = 1e300;
    for (const cv::Point& p : contours[largest]) {
      const double d = std::hypot(p.x - f.x_px, p.y - f.y_px);
      lmax = std::max(lmax, d);
      lmin = std::min(lmin, d);
    }
    f.form_factor = lmax / std::max(lmin, 0.5);
  }
  return f;
}

std::vector<Eigen::Vector2d> LabelBlobs(const std::vector<Eigen::Vector2d>& blobs) {
  if (blobs.size() < 3) return {};
  Eigen::Vector2d bary = Eigen::Vector2d::Zero();
  for (const auto& b : blobs) bary += b / static_cast<double>(blobs.size());
  std::size_t far = 0;
  for (std::size_t i = 1; i < blobs.size(); ++i)
    if ((blobs[i] - bary).norm() > (blobs[far] - bary).norm()) far = i;
  const Eigen::Vector2d a = blobs[far] - bary;
  const double a0 = std::atan2(a.y(), a.x());
  std::vector<std::pair<double, Eigen::Vector2d>> order;
  for (const auto& b : blobs) {
    const Eigen::Vector2d d = b - bary;
    double t = std::atan2(d.y(), d.x()) - a0;
    while (t < 0) t += 2 * std::numbers::pi;
    while (t >= 2 * std::numbers::pi) t -= 2 * std::numbers::pi;
    order.emplace_back(t, b);
  }
  std::sort(order.begin(), order.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  std::vector<Eigen::Vector2d> out;
  for (const auto& o : order) out.push_back(o.second);
  return out;
}

MomentFeatures ExtractMomentFeatures(const cv::Mat& grey, Polarity polarity, double background) {
  MomentFeatures f;
  // Saturating 8-bit subtraction clips the background (and anything on its far side) to 0.
  cv::Mat density;
  if (polarity == Polarity::kBrightObject)
    cv::subtract(grey, cv::Scalar(background), density);
  else
    cv::subtract(cv::Scalar(background), grey, density);
  const cv::Moments m = cv::moments(density, false);
  // Less than a few pixels' worth of object: lost.
  if (m.m00 < 4 * 32) return f;
  const double var = (m.mu20 + m.mu02) / m.m00;
  if (!(var > 0.25)) return f;
  f.found = true;
  f.m00 = m.m00;
  f.x_px = m.m10 / m.m00;
  f.y_px = m.m01 / m.m00;
  f.rho_px = std::sqrt(var);
  const double r2 = m.m00 * var, r3 = r2 * f.rho_px;
  // (u + iv)^2 = u² − v² + 2iuv; (u + iv)^2 (u − iv) = (u + iv)(u² + v²); (u + iv)^3.
  f.c20 = {(m.mu20 - m.mu02) / r2, 2 * m.mu11 / r2};
  f.c21 = {(m.mu30 + m.mu12) / r3, (m.mu21 + m.mu03) / r3};
  f.c30 = {(m.mu30 - 3 * m.mu12) / r3, (3 * m.mu21 - m.mu03) / r3};
  return f;
}

namespace {
/// The terms of AlignMomentsRoll's objective: (value, first and second derivative in α).
std::array<double, 3> RollMismatch(const MomentFeatures& c, const MomentFeatures& g, double w2, double w3, double a) {
  // |z e^{−inα} − z*|² = |z|² + |z*|² − 2 Re(z conj(z*) e^{−inα}): a sum of cosines.
  std::array<double, 3> out{0, 0, 0};
  auto add = [&](std::complex<double> z, std::complex<double> zg, int n, double w) {
    const std::complex<double> p = z * std::conj(zg);
    const double r = std::abs(p), phi = std::arg(p);
    const double co = std::cos(phi - n * a), si = std::sin(phi - n * a);
    out[0] += w * (std::norm(z) + std::norm(zg) - 2 * r * co);
    out[1] += w * (-2 * r * n * si);
    out[2] += w * (2 * r * n * n * co);
  };
  add(c.c20, g.c20, 2, w2);
  add(c.c21, g.c21, 1, w3);
  add(c.c30, g.c30, 3, w3);
  return out;
}
}  // namespace

double AlignMomentsRoll(const MomentFeatures& current, const MomentFeatures& goal, double w2, double w3) {
  const double pi = std::numbers::pi;
  double best = 0, best_v = 1e300;
  for (int k = -179; k <= 180; ++k) {
    const double a = k * pi / 180;
    const double v = RollMismatch(current, goal, w2, w3, a)[0];
    if (v < best_v) {
      best_v = v;
      best = a;
    }
  }
  for (int it = 0; it < 4; ++it) {  // Newton on the smooth objective, kept within the grid cell
    const auto d = RollMismatch(current, goal, w2, w3, best);
    if (!(d[2] > 0)) break;
    best -= std::clamp(d[1] / d[2], -pi / 180, pi / 180);
  }
  return std::remainder(best, 2 * pi);
}

namespace {
struct CostSpelling {
  const char* name;
  CostKind kind;
  bool short_form;  ///< a second spelling of the name before it
};
// The one list of cost names: the enum's order, each short form after its name.
constexpr CostSpelling kCostSpellings[] = {
    {"centering", CostKind::kCentering, false}, {"illustrative", CostKind::kIllustrative, false},
    {"ill", CostKind::kIllustrative, true},     {"ssd", CostKind::kSsd, false},
    {"combined", CostKind::kCombined, false},   {"cmb", CostKind::kCombined, true},
    {"dots", CostKind::kDots, false},           {"points", CostKind::kPoints, false},
    {"moments", CostKind::kMoments, false}};

NameList CostSpellingNames(bool with_short_forms) {
  NameList v;
  for (const auto& s : kCostSpellings)
    if (with_short_forms || !s.short_form) v.push_back(s.name);
  return v;
}
}  // namespace

const NameList& CostKindNames() {
  static const NameList names = CostSpellingNames(false);
  return names;
}

const NameList& CostKindSpellings() {
  static const NameList names = CostSpellingNames(true);
  return names;
}

CostKind ParseCostKind(std::string_view name) {
  for (const auto& s : kCostSpellings)
    if (name == s.name) return s.kind;
  throw InputError("options", 0, "cost",
                   "unknown cost '" + std::string(name) + "' (expected " + JoinNames(CostKindNames()) + ")");
}

std::string CostKindName(CostKind kind) {
  for (const auto& s : kCostSpellings)
    if (s.kind == kind && !s.short_form) return s.name;
  return "?";
}

void CostOptions::Validate() const {
  auto nonneg = [](double v, const char* name) {
    if (!(v >= 0) || !std::isfinite(v)) throw InputError("cost options", 0, name, "must be finite and >= 0");
  };
  nonneg(w1, "w1");
  nonneg(w2, "w2");
  nonneg(w3, "w3");
  nonneg(w4, "w4");
  nonneg(w5, "w5");
  nonneg(w_ssd, "w_ssd");
  nonneg(w_dots, "w_dots");
  nonneg(w_moments, "w_moments");
  nonneg(w_moments2, "w_moments2");
  nonneg(w_moments3, "w_moments3");
  nonneg(w_roll, "w_roll");
  if (ssd_downsample < 1 || ssd_downsample > 16) throw InputError("cost options", 0, "ssd_downsample", "must be in 1..16");
  if (rotated_references < 0 || rotated_references > 720)
    throw InputError("cost options", 0, "rotated_references", "must be in 0..720");
}

ImageCost::ImageCost(const CostOptions& options, const cv::Mat& goal) : options_(options) {
  options_.Validate();
  if (goal.empty() || goal.type() != CV_8UC1) throw InputError("goal image", "must be a non-empty 8-bit grey image");
  width_ = goal.cols;
  height_ = goal.rows;
  polarity_ = DetectPolarity(goal);
  goal_ = ExtractFeatures(goal, polarity_);
  if (!goal_.found) throw InputError("goal image", "the object is not visible in the goal image");
  if (options_.kind == CostKind::kDots && goal_.blobs.size() != 4)
    throw InputError("goal image", "the dots cost needs exactly 4 blobs in the goal image, found " +
                                       std::to_string(goal_.blobs.size()));
  if (options_.kind == CostKind::kPoints) {
    goal_points_ = LabelBlobs(goal_.blobs);
    if (goal_points_.empty())
      throw InputError("goal image", "the points cost needs at least 3 blobs in the goal image, found " +
                                         std::to_string(goal_.blobs.size()));
  }
  if (options_.kind == CostKind::kMoments) {
    background_ = BorderMean(goal);
    goal_moments_ = ExtractMomentFeatures(goal, polarity_, background_);
    if (!goal_moments_.found) throw InputError("goal image", "the moments cost found no object mass in the goal image");
  }
  const bool ssd = options_.kind == CostKind::kSsd || options_.kind == CostKind::kCombined;
  if (ssd) {
    const int n = std::max(1, options_.rotated_references);
    const double bg = BorderMean(goal);
    for (int k = 0; k < n; ++k) {
      cv::Mat rotated = goal;
      if (k > 0) {
        // Off-line rotated references (§4.3.2): the goal view rolled about the image centre.
        const cv::Mat rot = cv::getRotationMatrix2D(cv::Point2f(width_ / 2.0f, height_ / 2.0f), 360.0 * k / n, 1.0);
        cv::warpAffine(goal, rotated, rot, goal.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(bg));
      }
      references_.push_back(AreaAverage(rotated, options_.ssd_downsample));
    }
  }
}

int ImageCost::residual_size() const {
  const int ssd = references_.empty() ? 0 : references_.front().rows * references_.front().cols;
  switch (options_.kind) {
    case CostKind::kCentering: return 2;
    case CostKind::kIllustrative: return 5 + (options_.w_moments > 0 ? 7 : 0);
    case CostKind::kSsd: return ssd;
    case CostKind::kCombined: return 5 + (options_.w_moments > 0 ? 7 : 0) + ssd;
    case CostKind::kDots: return 6;
    case CostKind::kPoints: return 2 * static_cast<int>(goal_points_.size());
    case CostKind::kMoments: return 10;
  }
  return 0;
}

ImageCost::Value ImageCost::Evaluate(const cv::Mat& image) const { return EvaluateImpl(image, true); }
ImageCost::Value ImageCost::EvaluateUncentered(const cv::Mat& image) const { return EvaluateImpl(image, false); }

ImageCost::Value ImageCost::EvaluateAgainst(const cv::Mat& image, int reference) const {
  if (reference < 0 || reference >= std::max(1, reference_count()))
    throw InputError("image cost", 0, "reference", "no reference " + std::to_string(reference));
  return EvaluateImpl(image, true, reference);
}

ImageCost::Value ImageCost::EvaluateImpl(const cv::Mat& image, bool with_centroid, int reference) const {
  Value v;
  if (options_.kind == CostKind::kMoments) {
    // Residuals in pixels: centroid, radius of gyration, and the goal's radius of gyration times
    // each normalised-moment difference (the displacement of the object's outline it stands
    // for). A lost object counts as a point at the image corner with the goal's shape turned
    // round: large, finite, rankable.
    v.features = ExtractFeatures(image, polarity_);
    MomentFeatures m = ExtractMomentFeatures(image, polarity_, background_);
    const MomentFeatures& g = goal_moments_;
    const double w2 = options_.w_moments2, w3 = options_.w_moments3;
    double roll = 0;
    if (m.found) {
      roll = AlignMomentsRoll(m, g, w2 * w2, w3 * w3);
    } else {
      m.x_px = m.y_px = m.rho_px = 0;
      m.c20 = -g.c20;
      m.c21 = -g.c21;
      m.c30 = -g.c30;
      roll = std::numbers::pi;
    }
    // The shape compared in the goal's orientation (the roll taken out), and the roll itself
    // as its own residual: the shape terms are then continuous however far the roll is off.
    const std::complex<double> d20 = m.c20 * std::polar(1.0, -2 * roll) - g.c20;
    const std::complex<double> d21 = m.c21 * std::polar(1.0, -roll) - g.c21;
    const std::complex<double> d30 = m.c30 * std::polar(1.0, -3 * roll) - g.c30;
    const double c = with_centroid ? 1.0 : 0.0;
    const double r = g.rho_px;
    v.residual.resize(residual_size());
    v.residual[0] = c * std::sqrt(options_.w1) * (m.x_px - g.x_px);
    v.residual[1] = c * std::sqrt(options_.w2) * (m.y_px - g.y_px);
    v.residual[2] = m.rho_px - g.rho_px;
    v.residual[3] = options_.w_roll * r * roll;
    v.residual[4] = w2 * r * d20.real();
    v.residual[5] = w2 * r * d20.imag();
    v.residual[6] = w3 * r * d21.real();
    v.residual[7] = w3 * r * d21.imag();
    v.residual[8] = w3 * r * d30.real();
    v.residual[9] = w3 * r * d30.imag();
    v.cost = v.residual.squaredNorm();
    return v;
  }
  v.features = ExtractFeatures(image, polarity_);
  ImageFeatures f = v.features;
  if (!f.found) {  // lost: rank it as "object at the corner, of zero size, very elongated"
    f.x_px = 0;
    f.y_px = 0;
    f.size_px = 0;
    f.form_factor = 2 * goal_.form_factor + 1;
    f.axis_rad = goal_.axis_rad + std::numbers::pi / 2;
    f.blobs.clear();
  }
  v.residual.resize(residual_size());
  int r = 0;
  const double c = with_centroid ? 1.0 : 0.0;
  switch (options_.kind) {
    case CostKind::kCentering:
      v.residual[r++] = c * std::sqrt(options_.w1) * (f.x_px - width_ / 2.0);
      v.residual[r++] = c * std::sqrt(options_.w2) * (f.y_px - height_ / 2.0);
      break;
    case CostKind::kIllustrative:
    case CostKind::kCombined:
      // eq. 4.1, with the goal view's own centroid and form factor as the desired values (the
      // thesis's W/2, H/2 and 1 are those of its cylinder goal view).
      v.residual[r++] = c * std::sqrt(options_.w1) * (f.x_px - goal_.x_px);
      v.residual[r++] = c * std::sqrt(options_.w2) * (f.y_px - goal_.y_px);
      v.residual[r++] = std::sqrt(options_.w3) * (f.size_px / goal_.size_px - 1.0);
      v.residual[r++] = std::sqrt(options_.w4) * (f.form_factor / goal_.form_factor - 1.0);
      v.residual[r++] = std::sqrt(options_.w5) * WrapHalfTurn(f.axis_rad - goal_.axis_rad);
      if (options_.w_moments > 0) {
        // Order-2 and -3 central moments against the goal's, in pixels (μ_pq / L^(p+q−1), L = √S of
        // the goal): the perspective of an elongated object, which eq. 4.1's terms hardly see.
        // A lost object counts as a point (all moments 0).
        const double l = std::sqrt(goal_.size_px);
        for (std::size_t k = 0; k < 7; ++k) {
          const double scale = k < 3 ? l : l * l;
          const double cur = v.features.found ? f.central_moments[k] : 0.0;
          v.residual[r++] = std::sqrt(options_.w_moments) * (cur - goal_.central_moments[k]) / scale;
        }
      }
      break;
    case CostKind::kSsd:
    case CostKind::kMoments:  // handled above
      break;
    case CostKind::kDots: {
      // §2.4.3: barycentre of the dots and the distances barycentre -> dot, sorted (dots carry
      // no identity); a lost dot counts as a distance of 0.
      Eigen::Vector2d bary = Eigen::Vector2d::Zero(), gbary = Eigen::Vector2d::Zero();
      for (const auto& b : goal_.blobs) gbary += b / 4.0;
      const std::size_t nb = std::min<std::size_t>(4, f.blobs.size());
      for (std::size_t i = 0; i < nb; ++i) bary += f.blobs[i] / static_cast<double>(nb);
      if (nb == 0) bary.setZero();
      std::vector<double> d(4, 0.0), gd;
      for (std::size_t i = 0; i < nb; ++i) d[i] = (f.blobs[i] - bary).norm();
      for (const auto& b : goal_.blobs) gd.push_back((b - gbary).norm());
      std::sort(d.begin(), d.end());
      std::sort(gd.begin(), gd.end());
      v.residual[r++] = c * std::sqrt(options_.w1) * (bary.x() - gbary.x());
      v.residual[r++] = c * std::sqrt(options_.w2) * (bary.y() - gbary.y());
      for (int i = 0; i < 4; ++i) v.residual[r++] = std::sqrt(options_.w_dots) * (d[static_cast<std::size_t>(i)] - gd[static_cast<std::size_t>(i)]);
      break;
    }
    case CostKind::kPoints: {
      // A view with another blob count (a dot out of view or merged) cannot be labelled: every
      // point counts as sitting at the image corner, a large finite cost the search can rank.
      std::vector<Eigen::Vector2d> p = f.blobs.size() == goal_points_.size() ? LabelBlobs(f.blobs) : std::vector<Eigen::Vector2d>{};
      if (p.empty()) p.assign(goal_points_.size(), Eigen::Vector2d::Zero());
      // The barycentre's share of the error is what the centering loop corrects.
      Eigen::Vector2d shift = Eigen::Vector2d::Zero();
      if (!with_centroid)
        for (std::size_t i = 0; i < p.size(); ++i) shift += (p[i] - goal_points_[i]) / static_cast<double>(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) {
        v.residual[r++] = std::sqrt(options_.w_dots) * (p[i].x() - goal_points_[i].x() - shift.x());
        v.residual[r++] = std::sqrt(options_.w_dots) * (p[i].y() - goal_points_[i].y() - shift.y());
      }
      break;
    }
  }
  if (!references_.empty()) {
    const cv::Mat cur = AreaAverage(image, options_.ssd_downsample);
    const int n = cur.rows * cur.cols;
    const double scale = std::sqrt(options_.w_ssd / n);
    // Best of the (rotated) references.
    std::size_t best = 0;
    double best_ssd = 1e300;
    if (reference >= 0) best = static_cast<std::size_t>(reference);
    for (std::size_t k = 0; reference < 0 && k < references_.size(); ++k) {
      const double ssd = cv::norm(cur, references_[k], cv::NORM_L2SQR);
      if (ssd < best_ssd) {
        best_ssd = ssd;
        best = k;
      }
    }
    const cv::Mat& ref = references_[best];
    v.reference = static_cast<int>(best);
    for (int y = 0; y < cur.rows; ++y) {
      const float* a = cur.ptr<float>(y);
      const float* b = ref.ptr<float>(y);
      for (int x = 0; x < cur.cols; ++x) v.residual[r++] = scale * (a[x] - b[x]);
    }
  }
  v.cost = v.residual.squaredNorm();
  return v;
}

}  // namespace graspkit::control
