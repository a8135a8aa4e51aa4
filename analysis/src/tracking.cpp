#include "graspkit/analysis/tracking.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "graspkit/analysis/assignment.hpp"
#include "graspkit/analysis/video_io.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit::analysis {
namespace {

// Grey level of a BGR pixel with OpenCV's own fixed-point BT.601 weights, so LED levels read from a
// colour frame equal those of cv::cvtColor(BGR2GRAY).
inline int GrayOf(const cv::Mat& m, int y, int x) {
  if (m.channels() == 1) return m.ptr<std::uint8_t>(y)[x];
  const std::uint8_t* p = m.ptr<std::uint8_t>(y) + 3 * x;
  return (p[0] * 1868 + p[1] * 9617 + p[2] * 4899 + (1 << 13)) >> 14;
}

double MedianOf(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  double m = *mid;
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), mid));
  return m;
}

// Median of the border pixels of a window of a grey image (polarity-corrected): the local background.
double BorderMedian(const cv::Mat& gray, const cv::Rect& r, bool bright, std::vector<double>& buf) {
  buf.clear();
  auto val = [&](int y, int x) {
    const int g = gray.ptr<std::uint8_t>(y)[x];
    return static_cast<double>(bright ? g : 255 - g);
  };
  for (int x = r.x; x < r.x + r.width; ++x) {
    buf.push_back(val(r.y, x));
    buf.push_back(val(r.y + r.height - 1, x));
  }
  for (int y = r.y + 1; y < r.y + r.height - 1; ++y) {
    buf.push_back(val(y, r.x));
    buf.push_back(val(y, r.x + r.width - 1));
  }
  return MedianOf(buf);
}

// Connected blobs (4-connected) of pixels with polarity-corrected level > thr inside `roi` of
// `gray`. Labelling written by hand (a small BFS) because it runs on a few small windows per frame,
// where cv::connectedComponentsWithStats' set-up would cost more than the work.
struct RawBlob {
  double sx = 0, sy = 0;  // sums of coordinates (for the mask centroid)
  int area = 0;
  int peak_x = 0, peak_y = 0, peak = -1;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool touches_border = false;
};

void FindBlobs(const cv::Mat& gray, const cv::Rect& roi, bool bright, double thr, std::vector<RawBlob>& out,
               std::vector<std::uint8_t>& seen, std::vector<cv::Point>& stack) {
  out.clear();
  const int w = roi.width, h = roi.height;
  seen.assign(static_cast<std::size_t>(w) * h, 0);
  // Levels are integers, so "level > thr" is "level > floor(thr)"; the dark case compares the
  // raw grey value against the mirrored threshold, keeping the scan a plain byte compare.
  const int ithr = static_cast<int>(std::floor(thr));
  auto above = [&](const std::uint8_t* row, int x) { return bright ? row[x] > ithr : 255 - row[x] > ithr; };
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(roi.y + y) + roi.x;
    std::uint8_t* srow = seen.data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      if (!above(row, x) || srow[x]) continue;
      RawBlob b;
      b.x0 = b.x1 = x;
      b.y0 = b.y1 = y;
      stack.clear();
      stack.emplace_back(x, y);
      srow[x] = 1;
      while (!stack.empty()) {
        const cv::Point p = stack.back();
        stack.pop_back();
        const std::uint8_t* prow = gray.ptr<std::uint8_t>(roi.y + p.y) + roi.x;
        const int l = bright ? prow[p.x] : 255 - prow[p.x];
        b.sx += p.x;
        b.sy += p.y;
        ++b.area;
        if (l > b.peak) {
          b.peak = l;
          b.peak_x = p.x;
          b.peak_y = p.y;
        }
        b.x0 = std::min(b.x0, p.x);
        b.x1 = std::max(b.x1, p.x);
        b.y0 = std::min(b.y0, p.y);
        b.y1 = std::max(b.y1, p.y);
        if (p.x == 0 || p.y == 0 || p.x == w - 1 || p.y == h - 1) b.touches_border = true;
        const cv::Point nb[4] = {{p.x + 1, p.y}, {p.x - 1, p.y}, {p.x, p.y + 1}, {p.x, p.y - 1}};
        for (const auto& q : nb) {
          if (q.x < 0 || q.y < 0 || q.x >= w || q.y >= h) continue;
          auto& sq = seen[static_cast<std::size_t>(q.y) * w + q.x];
          if (sq || !above(gray.ptr<std::uint8_t>(roi.y + q.y) + roi.x, q.x)) continue;
          sq = 1;
          stack.push_back(q);
        }
      }
      out.push_back(b);
    }
  }
}

bool Round(const RawBlob& b) {
  const double bw = b.x1 - b.x0 + 1, bh = b.y1 - b.y0 + 1;
  const double aspect = bw / bh;
  const double fill = b.area / (M_PI * 0.25 * std::max(bw, bh) * std::max(bw, bh));
  return aspect > 0.6 && aspect < 1.0 / 0.6 && fill > 0.55;
}

}  // namespace

std::string TrackOptions::Validate() const {
  if (!(min_radius_px > 0) || !(max_radius_px > min_radius_px)) return "min_radius_px/max_radius_px: need 0 < min < max";
  if (!(gate_px > 0)) return "gate_px: must be > 0";
  if (!(min_area_fraction > 0 && min_area_fraction < 1)) return "min_area_fraction: must be in (0, 1)";
  if (!(max_area_factor > 1)) return "max_area_factor: must be > 1";
  if (coast_frames < 0) return "coast_frames: must be >= 0";
  if (max_shape_residual_px < 0) return "max_shape_residual_px: must be >= 0";
  if (init_search_frames < 1) return "init_search_frames: must be >= 1";
  if (!(led_hysteresis_fraction >= 0 && led_hysteresis_fraction < 0.5)) return "led_hysteresis_fraction: must be in [0, 0.5)";
  if (!(led_min_contrast > 0)) return "led_min_contrast: must be > 0";
  if (max_frames < 1) return "max_frames: must be >= 1";
  if (!polarity.empty() && !IsOneOf(PolarityNames(), polarity))
    return "polarity: expected " + JoinNames(PolarityNames(), ", ", " or ");
  return {};
}

TrackTargets TrackTargets::FromSpecs(const CameraSpec& camera, const ObjectSpec& object, const std::string& source) {
  TrackTargets t;
  t.object = !camera.object_markers.empty() ? camera.object_markers : object.markers;
  t.index = camera.index_markers;
  t.thumb = camera.thumb_markers;
  t.object_layout_mm = object.marker_layout_mm;
  t.leds = camera.leds;
  t.polarity = camera.polarity.empty() ? "auto" : camera.polarity;
  t.fps = camera.fps;
  t.source = source;
  return t;
}

double EstimateNoiseSigma(const cv::Mat& gray) {
  assert(gray.type() == CV_8UC1);
  std::vector<double> d;
  const int step = std::max(1, gray.rows / 64);
  d.reserve(static_cast<std::size_t>(gray.cols) * (gray.rows / step + 1));
  for (int y = 0; y < gray.rows; y += step) {
    const std::uint8_t* p = gray.ptr<std::uint8_t>(y);
    for (int x = 0; x + 1 < gray.cols; ++x) d.push_back(std::abs(int(p[x + 1]) - int(p[x])));
  }
  // The difference of two pixels has σ√2; MAD/0.6745 estimates σ for Gaussian noise. The floor keeps
  // the 2σ weight cut meaningful on noiseless synthetic frames (quantisation alone is ~0.3).
  const double mad = MedianOf(d);
  return std::max(0.5, mad / (0.6745 * std::sqrt(2.0)));
}

std::optional<Blob> RefineCentroid(const cv::Mat& gray, double x0, double y0, int half_px, bool bright,
                                   double noise_sigma, double disc_radius_px) {
  const double disc2 = disc_radius_px > 0 ? disc_radius_px * disc_radius_px : std::numeric_limits<double>::max();
  assert(gray.type() == CV_8UC1);
  std::vector<double> buf;
  double cx = x0, cy = y0;
  Blob out;
  const double cut = 2.0 * noise_sigma;
  for (int iter = 0; iter < 6; ++iter) {
    const int ix = static_cast<int>(std::lround(cx)), iy = static_cast<int>(std::lround(cy));
    const cv::Rect r = cv::Rect(ix - half_px, iy - half_px, 2 * half_px + 1, 2 * half_px + 1) &
                       cv::Rect(0, 0, gray.cols, gray.rows);
    if (r.width < 3 || r.height < 3) return std::nullopt;
    const double bg = BorderMedian(gray, r, bright, buf);
    double sw = 0, swx = 0, swy = 0, peak = 0;
    for (int y = r.y; y < r.y + r.height; ++y) {
      const std::uint8_t* p = gray.ptr<std::uint8_t>(y);
      const double dy2 = (y - cy) * (y - cy);
      for (int x = r.x; x < r.x + r.width; ++x) {
        const double d = (bright ? p[x] : 255 - p[x]) - bg;
        if (d <= cut || (x - cx) * (x - cx) + dy2 > disc2) continue;
        sw += d;
        swx += d * x;
        swy += d * y;
        peak = std::max(peak, d);
      }
    }
    if (sw <= 0) return std::nullopt;
    const double nx = swx / sw, ny = swy / sw;
    const bool settled = std::lround(nx) == ix && std::lround(ny) == iy;
    cx = nx;
    cy = ny;
    if (settled || iter == 5) {
      int area = 0;
      for (int y = r.y; y < r.y + r.height; ++y) {
        const std::uint8_t* p = gray.ptr<std::uint8_t>(y);
        for (int x = r.x; x < r.x + r.width; ++x)
          if ((bright ? p[x] : 255 - p[x]) - bg > 0.5 * peak) ++area;
      }
      out.x_px = cx;
      out.y_px = cy;
      out.area_px = area;
      out.contrast = peak;
      out.background = bg;
      return out;
    }
  }
  return std::nullopt;
}

ShapeResidual CalcShapeResidual(const cv::Mat& gray, const Blob& b, double R, double contrast, bool bright) {
  ShapeResidual r;
  const double half = b.background + 0.5 * contrast, odd = 0.25 * contrast;
  const double r_in = std::max(0.0, R - 1.5), r_out0 = R + 1.5, r_out1 = R + 3.0;
  const int x0 = std::max(0, int(std::floor(b.x_px - r_out1))), x1 = std::min(gray.cols - 1, int(std::ceil(b.x_px + r_out1)));
  const int y0 = std::max(0, int(std::floor(b.y_px - r_out1))), y1 = std::min(gray.rows - 1, int(std::ceil(b.y_px + r_out1)));
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* p = gray.ptr<std::uint8_t>(y);
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x - b.x_px, y - b.y_px);
      const int l = bright ? p[x] : 255 - p[x];
      if (d <= r_in) {
        ++r.core;
        if (l < half) ++r.holes;
      } else if (d >= r_out0 && d <= r_out1) {
        if (l > half) ++r.spill;
        if (std::abs(l - b.background) > odd) ++r.odd_ring;
      }
    }
  }
  return r;
}

std::vector<Blob> DetectBlobs(const cv::Mat& gray, bool bright, const TrackOptions& o,
                              const std::map<std::string, LedSpot>& exclude, double* noise_sigma) {
  assert(gray.type() == CV_8UC1);
  const double sigma = EstimateNoiseSigma(gray);
  if (noise_sigma) *noise_sigma = sigma;
  // Local background: a median over a window twice as wide as the largest marker. A median (unlike a
  // mean) keeps step edges — the object's top face against the table — so they leave no residue. It
  // is taken on a 4× smaller image (area-averaged) and scaled back: a 61-px median at full size costs
  // ~50 ms, a third of a whole MJPG video's decoding; the background is smooth, so nothing is lost.
  // (The median commutes with inverting the grey levels, so one background serves both polarities.)
  const int shrink = std::clamp(static_cast<int>(o.max_radius_px / 3), 1, 4);
  cv::Mat small, small_bg, bg;
  cv::resize(gray, small, cv::Size((gray.cols + shrink - 1) / shrink, (gray.rows + shrink - 1) / shrink), 0, 0,
             cv::INTER_AREA);
  const int k = 2 * static_cast<int>(std::ceil(2 * o.max_radius_px / shrink)) + 1;
  cv::medianBlur(small, small_bg, std::min(k, 255));
  cv::resize(small_bg, bg, gray.size(), 0, 0, cv::INTER_LINEAR);
  // Polarity-corrected excess over the background, saturated at 0 (8-bit subtraction saturates).
  cv::Mat d8;
  if (bright)
    cv::subtract(gray, bg, d8);
  else
    cv::subtract(bg, gray, d8);
  for (const auto& [name, s] : exclude)
    cv::circle(d8, cv::Point(int(std::lround(s.x_px)), int(std::lround(s.y_px))),
               int(std::ceil(s.r_px + 3 + o.max_radius_px * 0.25)), cv::Scalar(0), cv::FILLED);
  std::vector<RawBlob> raw;
  std::vector<std::uint8_t> seen;
  std::vector<cv::Point> stack;
  const cv::Rect all(0, 0, gray.cols, gray.rows);
  const double min_area = M_PI * o.min_radius_px * o.min_radius_px, max_area = M_PI * o.max_radius_px * o.max_radius_px;
  auto keep = [&](const RawBlob& b) { return b.area >= min_area * 0.5 && b.area <= max_area && Round(b); };
  // Pass 1 at a noise-relative level finds candidates and their contrast; pass 2 thresholds at half
  // the typical contrast so a blob's area is its area at half height (the marker's drawn size).
  FindBlobs(d8, all, true, std::max(6.0 * sigma, 8.0), raw, seen, stack);
  std::vector<RawBlob> cand;
  std::vector<double> contrasts;
  for (const auto& b : raw)
    if (keep(b)) {
      cand.push_back(b);
      contrasts.push_back(b.peak);
    }
  if (cand.empty()) return {};
  const double half = std::max(0.5 * MedianOf(contrasts), 3.0 * sigma);
  std::vector<Blob> blobs;
  std::vector<RawBlob> sub;
  for (const auto& c : cand) {
    if (c.peak < half) continue;  // far fainter than the typical mark: clutter
    // Pass 2 only inside the candidate's box: the area at half the typical contrast.
    const cv::Rect box = cv::Rect(c.x0 - 2, c.y0 - 2, c.x1 - c.x0 + 5, c.y1 - c.y0 + 5) & all;
    FindBlobs(d8, box, true, half, sub, seen, stack);
    for (const auto& b : sub) {
      if (!keep(b)) continue;
      const double r_eq = std::sqrt(b.area / M_PI);
      if (r_eq < o.min_radius_px || r_eq > o.max_radius_px) continue;
      const int hw = static_cast<int>(std::ceil(1.5 * r_eq + 2));
      auto r = RefineCentroid(gray, box.x + b.sx / b.area, box.y + b.sy / b.area, hw, bright, sigma, r_eq + 2.5);
      if (r) blobs.push_back(*r);
    }
  }
  return blobs;
}

namespace {
// Splits the finger markers into an index chain of ni points and a thumb chain of nt points with
// the least total segment length (brute force over orders: 7! = 5040 for the thesis's 7 markers),
// then orients each chain so its proximal segment is the longer end (phalanges shorten distally:
// index ≈ 45/26/20 mm, thumb ≈ 34/28 mm). Returns the point order: index mcp…tip, thumb mcp…tip.
std::vector<int> SplitFingerChains(const std::vector<cv::Point2d>& p, std::size_t ni, std::size_t nt) {
  const int n = static_cast<int>(p.size());
  std::vector<int> order(n), best;
  std::iota(order.begin(), order.end(), 0);
  double best_len = std::numeric_limits<double>::max();
  auto chain_len = [&](const std::vector<int>& o, std::size_t from, std::size_t count) {
    double len = 0;
    for (std::size_t i = from; i + 1 < from + count; ++i) len += cv::norm(p[o[i]] - p[o[i + 1]]);
    return len;
  };
  do {
    const double len = chain_len(order, 0, ni) + chain_len(order, ni, nt);
    if (len < best_len - 1e-9) {
      best_len = len;
      best = order;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  auto orient = [&](std::size_t from, std::size_t count) {
    if (count < 3) return;
    const double first = cv::norm(p[best[from]] - p[best[from + 1]]);
    const double last = cv::norm(p[best[from + count - 2]] - p[best[from + count - 1]]);
    if (first < last) std::reverse(best.begin() + from, best.begin() + from + count);
  };
  orient(0, ni);
  orient(ni, nt);
  return best;
}
}  // namespace

std::map<std::string, int> NameMarkers(const std::vector<Blob>& blobs, const TrackTargets& t,
                                       const std::string& source, int frame) {
  std::map<std::string, int> names;
  const std::size_t need = t.count();
  if (blobs.size() < need)
    throw InputError(source, static_cast<std::size_t>(frame), "markers",
                     "found " + std::to_string(blobs.size()) + " of the " + std::to_string(need) + " expected markers");
  // More blobs than markers: keep the most typical ones. A study's markers are printed alike, so
  // clutter is what differs from the typical mark in area or contrast, either way: a faint speck,
  // or a pocket of table framed by the fingers and the palm (finger_motion: ~40× a mark's area at
  // half its contrast, which ranking by prominence, contrast × area, alone kept instead of a mark).
  // The typical mark is the median of the `need` most prominent blobs: marks, unless clutter
  // outranks more than half of them (many faint specks do not move it).
  std::vector<int> idx(blobs.size());
  std::iota(idx.begin(), idx.end(), 0);
  if (blobs.size() > need) {
    std::vector<int> top = idx;
    std::stable_sort(top.begin(), top.end(), [&](int a, int b) {
      return blobs[a].contrast * blobs[a].area_px > blobs[b].contrast * blobs[b].area_px;
    });
    top.resize(need);
    auto median = [&](double Blob::*field) {
      std::vector<double> v;
      for (int i : top) v.push_back(std::max(blobs[i].*field, 1e-9));
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    const double area = median(&Blob::area_px), contrast = median(&Blob::contrast);
    std::vector<double> odd(blobs.size());
    for (std::size_t i = 0; i < blobs.size(); ++i)
      odd[i] = std::abs(std::log(std::max(blobs[i].area_px, 1e-9) / area)) +
               std::abs(std::log(std::max(blobs[i].contrast, 1e-9) / contrast));
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return odd[a] < odd[b]; });
    idx.resize(need);
    std::sort(idx.begin(), idx.end());  // detection order, as when nothing is dropped
  }
  std::vector<int> fingers, objects;
  const std::size_t nf = t.index.size() + t.thumb.size();
  if (nf > 0 && !t.object.empty()) {
    // Both kinds: the object markers are the ones farthest from the finger group's... not
    // decidable from geometry alone; the object layout template is required.
    if (t.object_layout_mm.empty())
      throw InputError(source, static_cast<std::size_t>(frame), "object.marker_layout_mm",
                       "finger and object markers in one video need the object marker layout to tell them apart");
  }
  if (nf > 0 && t.object.empty()) fingers = idx;
  if (nf == 0) objects = idx;
  if (nf > 0 && !t.object.empty()) {
    // Template: the object markers are the subset best matching the layout up to a translation and
    // scale; tried as: the N blobs whose pairwise distance pattern matches (greedy over anchors).
    const std::size_t no = t.object.size();
    std::vector<cv::Point2d> tmpl;
    for (const auto& n : t.object) {
      auto it = t.object_layout_mm.find(n);
      if (it == t.object_layout_mm.end())
        throw InputError(source, 0, "object.marker_layout_mm." + n, "missing from the layout");
      tmpl.emplace_back(it->second.first, it->second.second);
    }
    // Choose every subset of size no (need ≤ ~16 → C(16,5) = 4368 subsets) minimising the residual
    // of a similarity fit without rotation (the overhead camera keeps the object's orientation).
    double best = std::numeric_limits<double>::max();
    std::vector<int> best_subset;
    std::vector<int> sel(no);
    std::function<void(std::size_t, std::size_t)> rec = [&](std::size_t start, std::size_t depth) {
      if (depth == no) {
        // Names by left-to-right order in both; fit scale + translation; residual.
        std::vector<int> bs(sel.begin(), sel.end());
        std::vector<std::size_t> ti(no);
        std::iota(ti.begin(), ti.end(), 0);
        std::sort(bs.begin(), bs.end(), [&](int a, int b) { return blobs[a].x_px < blobs[b].x_px; });
        std::sort(ti.begin(), ti.end(), [&](std::size_t a, std::size_t b) { return tmpl[a].x < tmpl[b].x; });
        cv::Point2d cb(0, 0), ct(0, 0);
        for (std::size_t i = 0; i < no; ++i) {
          cb += cv::Point2d(blobs[bs[i]].x_px, blobs[bs[i]].y_px);
          ct += tmpl[ti[i]];
        }
        cb *= 1.0 / no;
        ct *= 1.0 / no;
        double num = 0, den = 0;
        for (std::size_t i = 0; i < no; ++i) {
          const cv::Point2d b = cv::Point2d(blobs[bs[i]].x_px, blobs[bs[i]].y_px) - cb, m = tmpl[ti[i]] - ct;
          num += b.dot(m);
          den += m.dot(m);
        }
        const double s = den > 0 ? num / den : 0;
        double res = 0;
        for (std::size_t i = 0; i < no; ++i) {
          const cv::Point2d b = cv::Point2d(blobs[bs[i]].x_px, blobs[bs[i]].y_px) - cb, m = tmpl[ti[i]] - ct;
          res += (b - s * m).dot(b - s * m);
        }
        if (s > 0 && res < best) {
          best = res;
          best_subset = bs;
        }
        return;
      }
      for (std::size_t i = start; i < idx.size(); ++i) {
        sel[depth] = idx[i];
        rec(i + 1, depth + 1);
      }
    };
    rec(0, 0);
    objects = best_subset;
    for (int i : idx)
      if (std::find(objects.begin(), objects.end(), i) == objects.end()) fingers.push_back(i);
  }
  if (!objects.empty()) {
    if (!t.object_layout_mm.empty() && nf == 0) {
      // Template only: assign by the similarity fit's residual (rotation-free), via the assignment
      // solver on centred, scaled coordinates.
      std::vector<cv::Point2d> tm, bl;
      for (const auto& n : t.object) {
        auto it = t.object_layout_mm.find(n);
        if (it == t.object_layout_mm.end())
          throw InputError(source, 0, "object.marker_layout_mm." + n, "missing from the layout");
        tm.emplace_back(it->second.first, it->second.second);
      }
      for (int i : objects) bl.emplace_back(blobs[i].x_px, blobs[i].y_px);
      auto normalise = [](std::vector<cv::Point2d>& v) {
        cv::Point2d c(0, 0);
        for (auto& p : v) c += p;
        c *= 1.0 / v.size();
        double s = 0;
        for (auto& p : v) s += (p - c).dot(p - c);
        s = std::sqrt(s / v.size());
        for (auto& p : v) p = (p - c) * (s > 0 ? 1.0 / s : 1.0);
      };
      normalise(tm);
      normalise(bl);
      std::vector<std::vector<double>> cost(tm.size(), std::vector<double>(bl.size()));
      for (std::size_t i = 0; i < tm.size(); ++i)
        for (std::size_t j = 0; j < bl.size(); ++j) cost[i][j] = (tm[i] - bl[j]).dot(tm[i] - bl[j]);
      const auto a = SolveAssignment(cost);
      for (std::size_t i = 0; i < tm.size(); ++i) names[t.object[i]] = objects[a[i]];
    } else {
      // o1..oN left to right; markers within a radius in x count as a tie, broken top first.
      std::sort(objects.begin(), objects.end(), [&](int a, int b) { return blobs[a].x_px < blobs[b].x_px; });
      for (std::size_t s = 0; s < objects.size();) {
        std::size_t e = s + 1;
        const double tol = std::sqrt(blobs[objects[s]].area_px / M_PI);
        while (e < objects.size() && blobs[objects[e]].x_px - blobs[objects[s]].x_px < tol) ++e;
        std::sort(objects.begin() + s, objects.begin() + e, [&](int a, int b) { return blobs[a].y_px < blobs[b].y_px; });
        s = e;
      }
      for (std::size_t i = 0; i < objects.size(); ++i) names[t.object[i]] = objects[i];
    }
  }
  if (!fingers.empty()) {
    // Finger markers: an index chain (mcp, pip, dip, tip) and a thumb chain (mcp, ip, tip); see
    // SplitFingerChains. Which of the 4- and 3-point chains is which follows from their sizes.
    std::vector<cv::Point2d> p;
    for (int i : fingers) p.emplace_back(blobs[i].x_px, blobs[i].y_px);
    const std::size_t ni = t.index.size(), nt = t.thumb.size();
    if (ni + nt > 9)
      throw InputError(source, static_cast<std::size_t>(frame), "camera.markers",
                       "at most 9 finger markers can be named from their layout");
    const auto ord = SplitFingerChains(p, ni, nt);
    for (std::size_t i = 0; i < ni; ++i) names[t.index[i]] = fingers[ord[i]];
    for (std::size_t i = 0; i < nt; ++i) names[t.thumb[i]] = fingers[ord[ni + i]];
  }
  return names;
}

MarkerTracker::MarkerTracker(TrackTargets targets, TrackOptions options, std::string source)
    : targets_(std::move(targets)), options_(std::move(options)), source_(std::move(source)) {
  if (const auto err = options_.Validate(); !err.empty()) throw InputError(source_, 0, "options", err);
  if (options_.polarity.empty()) options_.polarity = targets_.polarity;
  if (!IsOneOf(PolarityNames(), options_.polarity))
    throw InputError(
        targets_.source, 0, "camera.polarity",
        "expected " + JoinNames(PolarityNames(), ", ", " or ") + ", got '" + options_.polarity + "'");
  if (targets_.count() == 0)
    throw InputError(targets_.source, 0, "camera.markers", "no markers to track (object.markers or camera.markers)");
  for (const auto& [name, s] : targets_.leds) led_levels_[name];
}

void MarkerTracker::MeasureLeds(const cv::Mat& frame) {
  if (led_pixels_.empty() && !targets_.leds.empty()) {
    for (const auto& [name, s] : targets_.leds) {
      if (const std::string problem = LedSpotProblem(s, frame.cols, frame.rows); !problem.empty())
        throw InputError(targets_.source, 0, "camera.leds." + name, problem);
      auto& px = led_pixels_[name];
      for (int y = int(std::floor(s.y_px - s.r_px)); y <= int(std::ceil(s.y_px + s.r_px)); ++y)
        for (int x = int(std::floor(s.x_px - s.r_px)); x <= int(std::ceil(s.x_px + s.r_px)); ++x)
          if ((x - s.x_px) * (x - s.x_px) + (y - s.y_px) * (y - s.y_px) <= s.r_px * s.r_px) px.emplace_back(x, y);
      if (px.empty()) px.emplace_back(int(std::lround(s.x_px)), int(std::lround(s.y_px)));
    }
  }
  for (const auto& [name, px] : led_pixels_) {
    long sum = 0;
    for (const auto& p : px) sum += GrayOf(frame, p.y, p.x);
    led_levels_[name].push_back(static_cast<double>(sum) / px.size());
  }
}

void MarkerTracker::Push(const cv::Mat& frame, int k, double t_s) {
  assert(frame.type() == CV_8UC1 || frame.type() == CV_8UC3);
  MeasureLeds(frame);
  frames_.push_back(k);
  times_.push_back(t_s);
  ++frames_seen_;
  if (!initialized_) {
    cv::Mat gray;
    if (frame.channels() == 3)
      cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    else
      gray = frame;
    if (frames_seen_ == 1) {
      // Median grey level of the scene from its histogram (decides LEDs that never change).
      std::array<std::size_t, 256> hist{};
      std::size_t total = 0;
      for (int y = 0; y < gray.rows; y += 4) {  // every 4th row: a robust level needs no more
        const std::uint8_t* p = gray.ptr<std::uint8_t>(y);
        for (int x = 0; x < gray.cols; ++x) ++hist[p[x]];
        total += gray.cols;
      }
      const std::size_t half = total / 2;
      std::size_t acc = 0;
      for (int v = 0; v < 256; ++v)
        if ((acc += hist[v]) > half) {
          background_ = v;
          break;
        }
    }
    Initialize(gray, k, t_s);
    return;
  }
  Step(frame, k, t_s);
}

void MarkerTracker::Initialize(const cv::Mat& gray, int k, double t_s) {
  const std::size_t need = targets_.count();
  std::vector<Blob> blobs;
  double sigma = 1.0;
  if (options_.polarity == "auto") {
    double s1 = 1, s2 = 1;
    auto b1 = DetectBlobs(gray, true, options_, targets_.leds, &s1);
    auto b2 = DetectBlobs(gray, false, options_, targets_.leds, &s2);
    auto score = [&](const std::vector<Blob>& b) {
      // enough blobs first, then closeness of the count to the expected one
      return (b.size() >= need ? 0.0 : 1e6) + std::abs(double(b.size()) - double(need));
    };
    bright_ = score(b1) <= score(b2);
    blobs = bright_ ? std::move(b1) : std::move(b2);
    sigma = bright_ ? s1 : s2;
  } else {
    bright_ = options_.polarity == "bright";
    blobs = DetectBlobs(gray, bright_, options_, targets_.leds, &sigma);
  }
  if (blobs.size() < need) {
    if (frames_seen_ >= options_.init_search_frames)
      throw InputError(source_, static_cast<std::size_t>(k), "markers",
                       "markers never found: at most " + std::to_string(blobs.size()) + " of the " +
                           std::to_string(need) + " expected markers visible in the first " +
                           std::to_string(frames_seen_) + " frames");
    return;
  }
  const auto names = NameMarkers(blobs, targets_, source_, k);
  sigma_ = sigma;
  tracks_.clear();
  std::vector<std::string> order;
  for (const auto& v : {targets_.object, targets_.index, targets_.thumb}) order.insert(order.end(), v.begin(), v.end());
  for (const auto& n : order) {
    const Blob& b = blobs[names.at(n)];
    Track tr;
    tr.name = n;
    tr.x = b.x_px;
    tr.y = b.y_px;
    tr.last_frame = k;
    tr.area = b.area_px;
    tr.background = b.background;
    tr.object = std::find(targets_.object.begin(), targets_.object.end(), n) != targets_.object.end();
    tr.odd_ring = CalcShapeResidual(gray, b, std::sqrt(b.area_px / M_PI), b.contrast, bright_).odd_ring;
    tracks_.push_back(tr);
    contrast_.push_back(b.contrast);
    markers_.frame.push_back(k);
    markers_.t_s.push_back(t_s);
    markers_.marker.push_back(n);
    markers_.x_px.push_back(b.x_px);
    markers_.y_px.push_back(b.y_px);
    markers_.quality.push_back(1.0);
  }
  initialized_ = true;
  init_frame_ = k;
}

void MarkerTracker::Step(const cv::Mat& frame, int k, double t_s) {
  struct Cand {
    Blob b;
    int seed_x, seed_y;
  };
  std::vector<Cand> cands;
  std::vector<RawBlob> raw;
  std::vector<double> buf;
  const cv::Rect image(0, 0, frame.cols, frame.rows);
  std::vector<cv::Point2d> pred(tracks_.size());
  std::vector<double> gate(tracks_.size());
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const Track& tr = tracks_[i];
    const double dt = k - tr.last_frame;
    const bool coast = tr.missing <= options_.coast_frames;
    pred[i] = {tr.x + (coast ? tr.vx * dt : 0.0), tr.y + (coast ? tr.vy * dt : 0.0)};
    // The gate widens while a marker is hidden: it may have moved under the occluder.
    gate[i] = options_.gate_px * std::min(3.0, 1.0 + 0.25 * tr.missing);
    const double r = std::sqrt(tr.area / M_PI);
    const int half = static_cast<int>(std::ceil(gate[i] + 1.5 * r + 3));
    const cv::Rect roi = cv::Rect(int(std::lround(pred[i].x)) - half, int(std::lround(pred[i].y)) - half, 2 * half + 1,
                                  2 * half + 1) & image;
    if (roi.width < 3 || roi.height < 3) continue;
    // Only the window is converted to grey: tracking cost scales with the markers, not the frame.
    if (frame.channels() == 3)
      cv::cvtColor(frame(roi), gray_roi_, cv::COLOR_BGR2GRAY);
    else
      frame(roi).copyTo(gray_roi_);
    // Threshold at half contrast over the marker's own surroundings (its last refine window's
    // background): a finger mark sits on skin, while most of this window may be table.
    FindBlobs(gray_roi_, cv::Rect(0, 0, roi.width, roi.height), bright_, tr.background + 0.5 * contrast_[i], raw, seen_,
              stack_);
    for (const auto& rb : raw) {
      // A blob cut by the window edge (not the image edge) lies beyond the gate; skip it.
      const bool at_image_edge = (roi.x == 0 && rb.x0 == 0) || (roi.y == 0 && rb.y0 == 0) ||
                                 (roi.x + roi.width == frame.cols && rb.x1 == roi.width - 1) ||
                                 (roi.y + roi.height == frame.rows && rb.y1 == roi.height - 1);
      if (rb.touches_border && !at_image_edge) continue;
      const int sx = roi.x + rb.peak_x, sy = roi.y + rb.peak_y;
      bool dup = false;
      for (const auto& c : cands)
        if (std::abs(c.seed_x - sx) <= 1 && std::abs(c.seed_y - sy) <= 1) dup = true;
      if (dup) continue;
      const double r_eq = std::sqrt(rb.area / M_PI);
      const int hw = static_cast<int>(std::ceil(1.5 * std::max(r_eq, r) + 2));
      auto c = RefineCentroid(gray_roi_, rb.sx / rb.area, rb.sy / rb.area, hw, bright_, sigma_, r + 2.5);
      if (!c) continue;
      // The same mark seen from two windows: each window thresholds at its own track's level, so
      // the seeds of one blob can lie apart, and a hidden marker's widened gate would then take a
      // neighbour's blob as its own. Two marks cannot be nearer than a radius.
      const double cx = c->x_px + roi.x, cy = c->y_px + roi.y;
      for (const auto& o : cands)
        if (std::hypot(o.b.x_px - cx, o.b.y_px - cy) < r) dup = true;
      if (dup) continue;
      const auto res = CalcShapeResidual(gray_roi_, *c, r, contrast_[i], bright_);
      // The odd-ring test applies to object markers only: they sit on a flat face, while a finger
      // marker's ring crosses the skin's edge, which turns with the segment.
      const int odd = tracks_[i].object ? std::max(0, res.odd_ring - tracks_[i].odd_ring) : 0;
      if (res.holes + res.spill + odd > options_.max_shape_residual_px) continue;  // partly covered or touched
      c->x_px += roi.x;
      c->y_px += roi.y;
      cands.push_back({*c, sx, sy});
    }
  }
  std::vector<std::vector<double>> cost(tracks_.size(), std::vector<double>(cands.size(), kInfeasibleCost));
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    for (std::size_t j = 0; j < cands.size(); ++j) {
      const Blob& b = cands[j].b;
      const double dx = b.x_px - pred[i].x, dy = b.y_px - pred[i].y, d2 = dx * dx + dy * dy;
      const double a = b.area_px / tracks_[i].area;
      if (d2 <= gate[i] * gate[i] && a >= options_.min_area_fraction && a <= options_.max_area_factor) cost[i][j] = d2;
    }
  const auto match = cands.empty() ? std::vector<int>(tracks_.size(), -1) : SolveAssignment(cost);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    Track& tr = tracks_[i];
    if (match[i] < 0) {
      ++tr.missing;
      continue;
    }
    const Blob& b = cands[match[i]].b;
    const double dt = k - tr.last_frame;
    if (dt > 0) {
      tr.vx = (b.x_px - tr.x) / dt;
      tr.vy = (b.y_px - tr.y) / dt;
    }
    tr.x = b.x_px;
    tr.y = b.y_px;
    tr.background = b.background;
    tr.last_frame = k;
    tr.missing = 0;
    markers_.frame.push_back(k);
    markers_.t_s.push_back(t_s);
    markers_.marker.push_back(tr.name);
    markers_.x_px.push_back(b.x_px);
    markers_.y_px.push_back(b.y_px);
    const double a = b.area_px / tr.area;
    markers_.quality.push_back(std::min(a, 1.0 / a));
  }
}

double OtsuThreshold(std::vector<double> v, double* low_mean, double* high_mean) {
  assert(!v.empty());
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + v[i];
  double best = -1, thr = v.back(), lo = prefix[n] / n, hi = lo;
  for (std::size_t i = 1; i < n; ++i) {
    if (v[i] == v[i - 1]) continue;  // split only between distinct values
    const double w0 = double(i) / n, w1 = 1.0 - w0;
    const double m0 = prefix[i] / i, m1 = (prefix[n] - prefix[i]) / (n - i);
    const double between = w0 * w1 * (m1 - m0) * (m1 - m0);
    if (between > best) {
      best = between;
      thr = 0.5 * (v[i - 1] + v[i]);
      lo = m0;
      hi = m1;
    }
  }
  if (low_mean) *low_mean = lo;
  if (high_mean) *high_mean = hi;
  return thr;
}

LedTable ClassifyLeds(const std::map<std::string, std::vector<double>>& levels, const std::vector<int>& frames,
                      const std::vector<double>& times, double background, const TrackOptions& o,
                      std::map<std::string, double>* thresholds) {
  LedTable out;
  std::vector<double> pooled;
  for (const auto& [n, l] : levels) pooled.insert(pooled.end(), l.begin(), l.end());
  if (pooled.empty()) return out;
  double plo = 0, phi = 0;
  const double pthr = OtsuThreshold(pooled, &plo, &phi);
  const bool pooled_split = phi - plo >= o.led_min_contrast;
  std::map<std::string, std::vector<int>> states;
  for (const auto& [name, l] : levels) {
    double lo = 0, hi = 0;
    double thr = OtsuThreshold(l, &lo, &hi);
    if (hi - lo < o.led_min_contrast) {
      // This LED never changes: its class comes from the other LEDs' levels, or, when none changes,
      // from the image background (a lit LED is far above the scene; halfway to white decides).
      if (pooled_split) {
        thr = pthr;
        lo = plo;
        hi = phi;
      } else {
        thr = 0.5 * (background + 255.0);
        lo = hi = thr;
      }
    }
    const double h = o.led_hysteresis_fraction * (hi - lo);
    auto& s = states[name];
    s.resize(l.size());
    int state = l.empty() ? 0 : (l[0] > thr ? 1 : 0);
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (state == 1 && l[i] < thr - h) state = 0;
      if (state == 0 && l[i] > thr + h) state = 1;
      s[i] = state;
    }
    if (thresholds) (*thresholds)[name] = thr;
  }
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (const auto& [name, s] : states) {
      out.frame.push_back(frames[i]);
      out.t_s.push_back(times[i]);
      out.led.push_back(name);
      out.on.push_back(s[i]);
    }
  return out;
}

namespace {
VideoTrack Finish(MarkerTracker& tracker, const TrackTargets& targets, const TrackOptions& options,
                  const std::string& source, int n, const std::vector<double>& times) {
  if (n == 0) throw InputError(source, 0, "frames", "the video has no frames");
  if (!tracker.initialized())
    throw InputError(source, static_cast<std::size_t>(n - 1), "markers",
                     "markers never found: fewer than the " + std::to_string(targets.count()) +
                         " expected markers visible in every frame");
  VideoTrack v;
  v.markers = tracker.markers();
  for (std::size_t i = 0; i < v.markers.frame.size(); ++i) v.markers.t_s[i] = times[v.markers.frame[i]];
  v.leds = ClassifyLeds(tracker.led_levels(), tracker.frames(), times, tracker.background_level(), options,
                        &v.led_thresholds);
  v.frames = n;
  v.bright = tracker.bright();
  v.init_frame = tracker.init_frame();
  return v;
}
}  // namespace

VideoTrack TrackFrames(const std::vector<cv::Mat>& frames, const std::vector<double>& times_s,
                       const TrackTargets& targets, const TrackOptions& options, const std::string& source) {
  MarkerTracker tracker(targets, options, source);
  std::vector<double> times(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    times[k] = k < times_s.size() ? times_s[k] : k / targets.fps;
    tracker.Push(frames[k], static_cast<int>(k), times[k]);
  }
  auto v = Finish(tracker, targets, options, source, static_cast<int>(frames.size()), times);
  v.fps = targets.fps;
  v.container_timestamps = !times_s.empty();
  if (!frames.empty()) {
    v.width = frames[0].cols;
    v.height = frames[0].rows;
  }
  return v;
}

VideoTrack TrackVideo(const std::filesystem::path& video, const TrackTargets& targets, const TrackOptions& options) {
  const std::string source = video.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(video, ec)) throw InputError(source, "video file not found");
  if (!(targets.fps > 0)) throw InputError(targets.source, 0, "camera.fps", "must be > 0");
  MarkerTracker tracker(targets, options, source);
  std::vector<double> times_k;
  const DecodedVideo decoded =
      ReadEveryFrame(video, options.max_frames, targets.fps, [&](const cv::Mat& frame, int k) {
        times_k.push_back(k / targets.fps);
        tracker.Push(frame, k, times_k.back());
      });
  const std::vector<double>& times_c = decoded.container_s;
  const int n = decoded.frames;
  bool container_ok = options.use_container_timestamps && n > 1;
  for (int k = 1; container_ok && k < n; ++k)
    if (!(times_c[k] > times_c[k - 1])) container_ok = false;
  const auto& times = container_ok ? times_c : times_k;
  auto v = Finish(tracker, targets, options, source, n, times);
  v.container_timestamps = container_ok;
  const int spanned = container_ok && !decoded.camera_frame.empty() ? decoded.camera_frame.back() + 1 : n;
  v.fps = container_ok && n > 1 ? (spanned - 1) / (times_c[n - 1] - times_c[0]) : targets.fps;
  // With the container's times, frames carry the camera's numbers: a frame the timestamps show
  // missing (dropped by the camera, or lost in a damaged part of the file) leaves its number
  // free, so `frame` and `t_s` agree (markers.csv's k / fps rule) and the gap is a missing sample.
  if (container_ok && !decoded.camera_frame.empty() && decoded.skipped > 0) {
    const auto& number = decoded.camera_frame;
    for (int& f : v.markers.frame) f = number[static_cast<std::size_t>(f)];
    for (int& f : v.leds.frame) f = number[static_cast<std::size_t>(f)];
    v.init_frame = number[static_cast<std::size_t>(v.init_frame)];
    v.frames = number.back() + 1;
    v.skipped_frames = decoded.skipped;
  }
  v.width = decoded.size.width;
  v.height = decoded.size.height;
  return v;
}

VideoTrack TrackVideo(const std::filesystem::path& video, const StudySpec& study, const TrackOptions& options) {
  const std::string yaml = (study.folder / "study.yaml").string();
  if (!study.camera) throw InputError(yaml, 0, "camera", "the study has no camera section");
  return TrackVideo(video, TrackTargets::FromSpecs(*study.camera, study.object, yaml), options);
}

}  // namespace graspkit::analysis
