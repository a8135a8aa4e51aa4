#include "graspkit/analysis/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspkit/models/error.hpp"

namespace graspkit::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
bool Valid(const cv::Point2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

std::optional<cv::Point2d> MarkerSeries::At(const std::string& name, int k) const {
  const auto it = xy.find(name);
  if (it == xy.end() || k < 0 || k >= n_frames) return std::nullopt;
  const auto& p = it->second[k];
  if (!Valid(p)) return std::nullopt;
  return p;
}

MarkerSeries ToSeries(const MarkerTable& t, int n_frames) {
  MarkerSeries s;
  int n = n_frames;
  if (n <= 0)
    for (int f : t.frame) n = std::max(n, f + 1);
  s.n_frames = n;
  s.t_s.assign(n, kNaN);
  for (std::size_t i = 0; i < t.frame.size(); ++i) {
    const int k = t.frame[i];
    if (k < 0 || k >= n) continue;
    auto& v = s.xy[t.marker[i]];
    if (v.empty()) {
      v.assign(n, cv::Point2d(kNaN, kNaN));
      s.interpolated[t.marker[i]].assign(n, 0);
    }
    v[k] = {t.x_px[i], t.y_px[i]};
    s.t_s[k] = t.t_s[i];
  }
  return s;
}

int FillGaps(MarkerSeries& s, int max_gap) {
  int filled = 0;
  for (auto& [name, v] : s.xy) {
    auto& flag = s.interpolated[name];
    int last = -1;
    for (int k = 0; k < s.n_frames; ++k) {
      if (!Valid(v[k])) continue;
      const int gap = k - last - 1;
      if (last >= 0 && gap > 0 && gap <= max_gap) {
        for (int j = last + 1; j < k; ++j) {
          const double a = double(j - last) / (k - last);
          v[j] = v[last] * (1 - a) + v[k] * a;
          flag[j] = 1;
          ++filled;
        }
      }
      last = k;
    }
  }
  return filled;
}

double CalcMmPerPx(const CameraSpec& camera, const MarkerSeries& s, const std::string& source) {
  if (camera.mm_per_px) return *camera.mm_per_px;
  if (!camera.marker_spacing_mm)
    throw InputError(source, 0, "camera.scale",
                     "missing: give {mm_per_px: S} or {marker_spacing_mm: D, between: [a, b]} to turn pixels into mm");
  const auto& [a, b] = camera.spacing_between;
  double sum = 0;
  int n = 0;
  for (int k = 0; k < s.n_frames; ++k) {
    const auto pa = s.At(a, k), pb = s.At(b, k);
    if (!pa || !pb) continue;
    sum += cv::norm(*pa - *pb);
    ++n;
  }
  if (n == 0 || !(sum > 0))
    throw InputError(source, 0, "camera.scale.between",
                     "markers '" + a + "' and '" + b + "' are never both visible: no scale");
  return *camera.marker_spacing_mm / (sum / n);
}

LedEvents CalcLedEvents(const LedTable& leds, int simultaneity_frames, std::optional<int> first_frame) {
  LedEvents e;
  std::map<std::string, std::vector<std::pair<int, int>>> by;  // led → (frame, on), frame order
  std::map<int, double> time;
  for (std::size_t i = 0; i < leds.frame.size(); ++i) {
    by[leds.led[i]].emplace_back(leds.frame[i], leds.on[i]);
    time[leds.frame[i]] = leds.t_s[i];
  }
  for (auto& [n, v] : by) std::sort(v.begin(), v.end());
  auto first_on = [&](const std::string& name) -> std::optional<int> {
    const auto it = by.find(name);
    if (it == by.end()) return std::nullopt;
    for (const auto& [f, on] : it->second)
      if (on) return f;
    return std::nullopt;
  };
  // The recording's first frame: given (the video's), else the LED table's first. An LED whose
  // rows start later (another tracker's table) was not seen lit "before the video".
  const int start = first_frame          ? *first_frame
                    : leds.frame.empty() ? 0
                                         : *std::min_element(leds.frame.begin(), leds.frame.end());
  auto lit_at_start = [&](const std::string& name) {
    const auto it = by.find(name);
    return it != by.end() && !it->second.empty() && it->second.front().first <= start &&
           it->second.front().second;
  };
  const std::optional<int> index_on = first_on("index_object"), thumb_on = first_on("thumb_object");
  e.index_before_video = lit_at_start("index_object");
  e.thumb_before_video = lit_at_start("thumb_object");
  if (!e.index_before_video) e.index_frame = index_on;
  if (!e.thumb_before_video) e.thumb_frame = thumb_on;
  if (e.index_frame) e.index_s = time[*e.index_frame];
  if (e.thumb_frame) e.thumb_s = time[*e.thumb_frame];
  // A finger that touched before the video is not known to be first, nor to touch with the other,
  // unless the other lights later than the window (both censored light together: "").
  if (index_on && thumb_on) {
    const int d = *index_on - *thumb_on;
    if (std::abs(d) > simultaneity_frames)
      e.first_finger = d < 0 ? "index" : "thumb";
    else if (!e.index_before_video && !e.thumb_before_video)
      e.first_finger = "both";
  } else if (index_on && !e.index_before_video) {
    e.first_finger = "index";
  } else if (thumb_on && !e.thumb_before_video) {
    e.first_finger = "thumb";
  }
  if (const auto it = by.find("object_table"); it != by.end() && (index_on || thumb_on)) {
    const int after = std::max(index_on.value_or(-1), thumb_on.value_or(-1));
    bool was_on = false;
    for (const auto& [f, on] : it->second) {
      if (on) was_on = true;
      // The object must have stood on the table (LED lit) before it can leave it.
      if (f >= after && !on && was_on) {
        e.liftoff_frame = f;
        e.liftoff_s = time[f];
        break;
      }
    }
  }
  return e;
}

Displacement CalcObjectDisplacement(const MarkerSeries& s, const std::vector<std::string>& object_markers,
                                    double mm_per_px, int first_contact_frame,
                                    std::optional<int> second_contact_frame, std::optional<int> liftoff_frame,
                                    int pre_frames, double liftoff_fraction) {
  Displacement d;
  double sf = 0, sl = 0, st = 0;
  int nf = 0, nl = 0, nt = 0;
  auto flagged = [&](const std::string& m, int k) {
    const auto it = s.interpolated.find(m);
    return it != s.interpolated.end() && k >= 0 && k < s.n_frames && it->second[k];
  };
  for (const auto& m : object_markers) {
    cv::Point2d ref(0, 0);
    int nref = 0;
    const int k0 = std::max(0, first_contact_frame - pre_frames), k1 = std::max(1, first_contact_frame);
    for (int k = k0; k < k1; ++k)
      if (const auto p = s.At(m, k)) {
        ref += *p;
        ++nref;
        d.used_interpolated |= flagged(m, k);
      }
    if (nref == 0) continue;
    ref *= 1.0 / nref;
    ++d.markers_used;
    std::optional<cv::Point2d> p2, pl;
    if (second_contact_frame) p2 = s.At(m, *second_contact_frame);
    if (liftoff_frame) {
      pl = s.At(m, *liftoff_frame);
      const auto before = s.At(m, *liftoff_frame - 1);
      if (pl && before && liftoff_fraction < 1.0) {
        *pl = *before + std::clamp(liftoff_fraction, 0.0, 1.0) * (*pl - *before);
        d.used_interpolated |= flagged(m, *liftoff_frame - 1);
      }
    }
    if (p2) {
      sf += cv::norm(*p2 - ref);
      ++nf;
      d.used_interpolated |= flagged(m, *second_contact_frame);
    }
    if (pl) {
      st += cv::norm(*pl - ref);
      ++nt;
      d.used_interpolated |= flagged(m, *liftoff_frame);
    }
    if (p2 && pl) {
      sl += cv::norm(*pl - *p2);
      ++nl;
    }
  }
  if (nf) d.first_mm = sf / nf * mm_per_px;
  if (nl) d.lift_mm = sl / nl * mm_per_px;
  if (nt) d.total_mm = st / nt * mm_per_px;
  return d;
}

std::array<int, 2> CalcFlexionSense(const FingerPoints& p) {
  auto angle = [](const cv::Point2d& a, const cv::Point2d& b) { return std::atan2(b.y - a.y, b.x - a.x); };
  // Total turn from the proximal to the distal visible segment (image y down, so + is clockwise on
  // screen but counter-clockwise in the image's own x-right/y-down frame; only consistency matters).
  const double ti = std::remainder(angle(p[2], p[3]) - angle(p[0], p[1]), 2 * M_PI);
  const double tt = std::remainder(angle(p[5], p[6]) - angle(p[4], p[5]), 2 * M_PI);
  constexpr double kStraight = 2.0 * M_PI / 180.0;
  int si = std::abs(ti) > kStraight ? (ti > 0 ? 1 : -1) : 0;
  int st = std::abs(tt) > kStraight ? (tt > 0 ? 1 : -1) : 0;
  if (si == 0) si = st ? -st : 1;  // digits oppose each other in a pinch
  if (st == 0) st = -si;
  return {si, st};
}

std::array<double, 5> CalcSegmentAngles(const FingerPoints& p, const std::array<int, 2>& sense) {
  auto angle = [](const cv::Point2d& a, const cv::Point2d& b) { return std::atan2(b.y - a.y, b.x - a.x); };
  return {sense[0] * angle(p[2], p[3]), sense[0] * angle(p[1], p[2]), sense[0] * angle(p[0], p[1]),
          sense[1] * angle(p[4], p[5]), sense[1] * angle(p[5], p[6])};
}

FingerMotion CalcFingerMotion(const MarkerSeries& s, const std::vector<std::string>& index,
                              const std::vector<std::string>& thumb, double mm_per_px) {
  FingerMotion f;
  if (index.size() != 4 || thumb.size() != 3) return f;
  const std::array<std::string, 7> names = {index[0], index[1], index[2], index[3], thumb[0], thumb[1], thumb[2]};
  auto chain = [&](int k) -> std::optional<FingerPoints> {
    FingerPoints c;
    for (int i = 0; i < 7; ++i) {
      const auto p = s.At(names[i], k);
      if (!p) return std::nullopt;
      c[i] = *p;
    }
    return c;
  };
  int start = -1, end = -1;
  double best = std::numeric_limits<double>::max();
  for (int k = 0; k < s.n_frames; ++k) {
    const auto c = chain(k);
    if (!c) continue;
    if (start < 0) start = k;
    const double gap = cv::norm((*c)[3] - (*c)[6]);
    if (gap < best) {
      best = gap;
      end = k;
    }
  }
  if (start < 0 || end <= start) return f;
  const auto c0 = *chain(start), c1 = *chain(end);
  for (int i = 0; i < 7; ++i) {
    const auto& fl = s.interpolated.at(names[i]);
    f.used_interpolated |= fl[start] || fl[end];
  }
  f.start_frame = start;
  f.end_frame = end;
  const double di = cv::norm(c1[3] - c0[3]) * mm_per_px, dt = cv::norm(c1[6] - c0[6]) * mm_per_px;
  f.index_travel_mm = di;
  f.thumb_travel_mm = dt;
  if (di + dt > 0) f.ratio_index = di / (di + dt);
  const auto sense = CalcFlexionSense(c0);
  const auto a0 = CalcSegmentAngles(c0, sense), a1 = CalcSegmentAngles(c1, sense);
  std::array<double, 5> r{};
  for (int j = 0; j < 5; ++j) {
    double d = a1[j] - a0[j];
    d = std::remainder(d, 2 * M_PI);
    r[j] = d * 180.0 / M_PI;
  }
  f.theta_range_deg = r;
  return f;
}

}  // namespace graspkit::analysis
