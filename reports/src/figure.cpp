#include "graspkit/reports/figure.hpp"

#include "graspkit/models/file_io.hpp"

#include <plplot/plstream.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace graspkit::reports {
namespace fs = std::filesystem;

namespace {

// Okabe–Ito colour-blind-safe palette (plus grey); PLplot cmap0 index = 2 + palette index.
constexpr int kPalette[][3] = {{0, 114, 178},  {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                               {230, 159, 0},  {86, 180, 233}, {120, 120, 120}, {0, 0, 0}};
constexpr int kNumColors = sizeof(kPalette) / sizeof(kPalette[0]);
constexpr int kGridColor = 2 + kNumColors;

// PLplot keeps global state per stream and its drivers are not documented as thread-safe:
// figures are rendered one at a time.
std::mutex& PlplotMutex() {
  static std::mutex m;
  return m;
}

int Cmap0Index(int palette_index) { return 2 + ((palette_index % kNumColors) + kNumColors) % kNumColors; }

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  bool valid() const { return lo <= hi; }
  void Pad(double frac) {
    if (!valid()) {
      lo = 0;
      hi = 1;
      return;
    }
    double span = hi - lo;
    if (span <= 0) span = std::max(std::abs(hi), 1.0) * 0.1;
    lo -= frac * span;
    hi += frac * span;
  }
};

}  // namespace

int PaletteSize() { return kNumColors; }

Figure::Figure(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

Figure& Figure::Add(Series s) {
  if (s.color < 0) s.color = next_color_++;
  series_.push_back(std::move(s));
  return *this;
}

Figure& Figure::AddLine(std::vector<double> x, std::vector<double> y, std::string label, int color,
                        LineStyle style) {
  Series s;
  s.x = std::move(x);
  s.y = std::move(y);
  s.label = std::move(label);
  s.color = color;
  s.style = style;
  return Add(std::move(s));
}

Figure& Figure::AddPoints(std::vector<double> x, std::vector<double> y, std::string label, int color) {
  Series s;
  s.x = std::move(x);
  s.y = std::move(y);
  s.label = std::move(label);
  s.color = color;
  s.line = false;
  s.points = true;
  return Add(std::move(s));
}

Figure& Figure::AddErrorBars(std::vector<double> x, std::vector<double> y, std::vector<double> err,
                             std::string label, int color) {
  Series s;
  s.x = std::move(x);
  s.y = std::move(y);
  s.y_err = std::move(err);
  s.label = std::move(label);
  s.color = color;
  s.line = false;
  s.points = true;
  return Add(std::move(s));
}

Figure& Figure::AddVLine(double x, std::string label, int color) {
  vlines_.push_back({x, std::move(label), color < 0 ? kNumColors - 2 : color});
  return *this;
}

Figure& Figure::AddHLine(double y, std::string label, int color) {
  hlines_.push_back({y, std::move(label), color < 0 ? kNumColors - 2 : color});
  return *this;
}

Figure& Figure::SetXRange(double lo, double hi) {
  x_fixed_ = true;
  x_lo_ = lo;
  x_hi_ = hi;
  return *this;
}

Figure& Figure::SetYRange(double lo, double hi) {
  y_fixed_ = true;
  y_lo_ = lo;
  y_hi_ = hi;
  return *this;
}

Figure& Figure::SetXCategories(std::vector<std::string> names) {
  categories_ = std::move(names);
  return *this;
}

Figure& Figure::SetSize(int width_px, int height_px) {
  width_px_ = width_px;
  height_px_ = height_px;
  return *this;
}

Figure& Figure::SetEqualAspect(bool on) {
  equal_aspect_ = on;
  return *this;
}

Figure& Figure::SetIntegerY(bool on) {
  integer_y_ = on;
  return *this;
}

Figure& Figure::AddText(double x, double y, std::string text, int color) {
  texts_.push_back({x, y, std::move(text), color});
  return *this;
}

Figure& Figure::SetBars(std::vector<std::string> categories, std::vector<std::string> groups,
                        std::vector<std::vector<double>> values, std::vector<std::vector<double>> errors) {
  categories_ = std::move(categories);
  bar_groups_ = std::move(groups);
  bars_ = std::move(values);
  bar_err_ = std::move(errors);
  return *this;
}

double TickStep(double span) {  // pldtik's rule
  double t1 = std::log10(std::abs(span));
  double np = std::floor(t1), t2;
  t1 -= np;
  if (t1 > 0.7781512503)
    t2 = 2.0;
  else if (t1 > 0.4771212549)
    t2 = 1.0;
  else if (t1 > 0.1760912591)
    t2 = 5.0, np -= 1;
  else
    t2 = 2.0, np -= 1;
  return t2 * std::pow(10.0, np);
}

std::string TickText(double value, double step) {
  if (std::abs(value) < 1e-9 * step) value = 0;  // -1.4e-17 from the tick arithmetic is 0
  const int decimals = step > 0 && std::isfinite(step)
                           ? std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 12)
                           : 3;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

namespace {
// Custom tick labels (TickText): PLplot's own put a "(x10^-2)" factor above the frame, where the
// title's margin cut it off and a ±0.04 N axis read ±4 N. `data`: the tick steps {x, y}.
void TickLabel(PLINT axis, PLFLT value, char* label, PLINT length, PLPointer data) {
  const double* step = static_cast<const double*>(data);
  std::snprintf(label, static_cast<std::size_t>(length), "%s",
                TickText(value, axis == PL_X_AXIS ? step[0] : step[1]).c_str());
}
}  // namespace

void Figure::Render(const std::string& device, const fs::path& file) const {
  auto pls = std::make_unique<plstream>();
  pls->sdev(device.c_str());
  pls->sfnam(file.c_str());
  pls->spage(0, 0, width_px_, height_px_, 0, 0);
  // cmap0: 0 = white background, 1 = black axes/text, 2.. = palette.
  std::vector<PLINT> r{255, 0}, g{255, 0}, b{255, 0};
  for (const auto& c : kPalette) {
    r.push_back(c[0]);
    g.push_back(c[1]);
    b.push_back(c[2]);
  }
  r.push_back(225);  // light grey for the grid, index kGridColor
  g.push_back(225);
  b.push_back(225);
  pls->scmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(r.size()));
  pls->init();
  pls->font(1);
  pls->schr(0, 1.15);

  // Ranges.
  Range xr, yr;
  for (const auto& s : series_) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      xr.Add(s.x[i]);
      const double e = i < s.y_err.size() ? std::abs(s.y_err[i]) : 0.0;
      yr.Add(s.y[i] - e);
      yr.Add(s.y[i] + e);
    }
  }
  for (const auto& v : vlines_) xr.Add(v.x);
  for (const auto& h : hlines_) yr.Add(h.x);  // Marker::x holds the y value of a horizontal line
  for (const auto& t : texts_) {
    xr.Add(t.x);
    yr.Add(t.y);
  }
  const bool bar_mode = !bars_.empty();
  if (bar_mode) {
    xr.Add(-0.5);
    xr.Add(static_cast<double>(categories_.size()) - 0.5);
    yr.Add(0.0);
    for (std::size_t gi = 0; gi < bars_.size(); ++gi)
      for (std::size_t c = 0; c < bars_[gi].size(); ++c) {
        const double e = gi < bar_err_.size() && c < bar_err_[gi].size() && std::isfinite(bar_err_[gi][c]) ? bar_err_[gi][c] : 0.0;
        yr.Add(bars_[gi][c] + e);
        if (bars_[gi][c] < 0) yr.Add(bars_[gi][c] - e);  // negative bars (signed angle changes) must fit too
      }
  } else if (!categories_.empty()) {
    xr.Add(-0.5);
    xr.Add(static_cast<double>(categories_.size()) - 0.5);
  }
  if (!bar_mode && categories_.empty()) xr.Pad(0.02);
  yr.Pad(bar_mode ? 0.0 : 0.06);
  if (bar_mode && yr.lo < 0) yr.lo -= 0.04 * (yr.hi - yr.lo);  // negative bars do not touch the frame
  std::size_t legend_entries = bar_mode ? bars_.size() : 0;
  for (const auto& s : series_) legend_entries += s.label.empty() ? 0 : 1;
  // Head-room so the legend (top right) does not hide data: one legend line takes ~7 % of the
  // plot's height at the default size and font, so reserve that per entry plus a margin.
  if (legend_entries > 0) yr.hi += (0.12 * static_cast<double>(legend_entries) + 0.04) * (yr.hi - yr.lo);
  double x_lo = x_fixed_ ? x_lo_ : xr.lo, x_hi = x_fixed_ ? x_hi_ : xr.hi;
  double y_lo = y_fixed_ ? y_lo_ : yr.lo, y_hi = y_fixed_ ? y_hi_ : yr.hi;
  bool two_line_categories = false;
  for (const auto& c : categories_) two_line_categories = two_line_categories || c.find('\n') != std::string::npos;
  const double vp_x0 = 0.11, vp_x1 = 0.97, vp_y0 = categories_.empty() ? 0.13 : two_line_categories ? 0.2 : 0.16, vp_y1 = 0.91;
  if (equal_aspect_) {
    // mm per pixel the same on both axes: widen the range that is too small, about its centre.
    const double w_px = (vp_x1 - vp_x0) * width_px_, h_px = (vp_y1 - vp_y0) * height_px_;
    const double sx = (x_hi - x_lo) / w_px, sy = (y_hi - y_lo) / h_px;
    if (sx > sy) {
      const double c = 0.5 * (y_lo + y_hi), half = 0.5 * sx * h_px;
      y_lo = c - half;
      y_hi = c + half;
    } else {
      const double c = 0.5 * (x_lo + x_hi), half = 0.5 * sy * w_px;
      x_lo = c - half;
      x_hi = c + half;
    }
  }

  pls->adv(0);
  pls->vpor(vp_x0, vp_x1, vp_y0, vp_y1);
  pls->wind(x_lo, x_hi, y_lo, y_hi);
  const bool cat_axis = !categories_.empty();
  // Light grid first, then the black frame, ticks and numbers on top of it.
  pls->col0(kGridColor);
  pls->width(0.8);
  // Integer y ticks: a step of 1, 2, 5, 10... giving at most ~8 ticks.
  double y_tick = 0;
  if (integer_y_) {
    const double span = y_hi - y_lo;
    for (double step : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
      y_tick = step;
      if (span / step <= 8) break;
    }
  }
  const PLINT y_sub = integer_y_ && y_tick <= 1 ? 1 : 0;
  pls->box(cat_axis ? "" : "g", 0, 0, "g", y_tick, y_sub);
  pls->col0(1);
  pls->width(1.0);
  double steps[2] = {TickStep(x_hi - x_lo), y_tick > 0 ? y_tick : TickStep(y_hi - y_lo)};
  pls->slabelfunc(TickLabel, steps);
  pls->box(cat_axis ? "bc" : "bcnsto", 0, 0, "bcnstvo", y_tick, y_sub);
  pls->slabelfunc(nullptr, nullptr);
  if (cat_axis) {
    for (std::size_t c = 0; c < categories_.size(); ++c) {
      const double pos = (static_cast<double>(c) - x_lo) / (x_hi - x_lo);
      const std::string& name = categories_[c];
      const std::size_t nl = name.find('\n');
      pls->mtex("b", 1.5, pos, 0.5, name.substr(0, nl).c_str());
      if (nl != std::string::npos) pls->mtex("b", 2.9, pos, 0.5, name.substr(nl + 1).c_str());
    }
  }
  // The x label goes below two-line category names.
  pls->lab("", y_label_.c_str(), title_.c_str());
  pls->mtex("b", two_line_categories ? 4.5 : 3.2, 0.5, 0.5, x_label_.c_str());

  std::vector<std::string> legend_text;
  std::vector<PLINT> opt, line_colors, line_styles, sym_colors, sym_numbers, box_colors, box_patterns;
  std::vector<PLFLT> line_widths, sym_scales, box_scales, box_widths;
  std::vector<const char*> symbols;

  if (bar_mode) {
    const double n_groups = static_cast<double>(bars_.size());
    const double group_w = 0.8, bar_w = group_w / std::max(1.0, n_groups);
    for (std::size_t gi = 0; gi < bars_.size(); ++gi) {
      const int col = Cmap0Index(static_cast<int>(gi));
      for (std::size_t c = 0; c < bars_[gi].size(); ++c) {
        const double x0 = static_cast<double>(c) - group_w / 2 + bar_w * static_cast<double>(gi);
        const double v = bars_[gi][c];
        if (!std::isfinite(v)) continue;
        PLFLT bx[4] = {x0, x0, x0 + bar_w * 0.92, x0 + bar_w * 0.92};
        PLFLT by[4] = {0, v, v, 0};
        pls->col0(col);
        pls->fill(4, bx, by);
        pls->col0(1);
        pls->width(1.0);
        pls->line(4, bx, by);
        if (gi < bar_err_.size() && c < bar_err_[gi].size() && std::isfinite(bar_err_[gi][c])) {
          PLFLT ex[1] = {x0 + bar_w * 0.46}, lo[1] = {v - bar_err_[gi][c]}, hi[1] = {v + bar_err_[gi][c]};
          pls->erry(1, ex, lo, hi);
        }
      }
      legend_text.push_back(gi < bar_groups_.size() ? bar_groups_[gi] : "");
      opt.push_back(PL_LEGEND_COLOR_BOX);
      box_colors.push_back(col);
      box_patterns.push_back(0);
      box_scales.push_back(0.8);
      box_widths.push_back(1.0);
      line_colors.push_back(col);
      line_styles.push_back(1);
      line_widths.push_back(1.0);
      sym_colors.push_back(col);
      sym_scales.push_back(1.0);
      sym_numbers.push_back(1);
      symbols.push_back("");
    }
  }

  for (const auto& s : series_) {
    const int col = Cmap0Index(s.color);
    const PLINT n = static_cast<PLINT>(std::min(s.x.size(), s.y.size()));
    pls->col0(col);
    pls->width(s.width);
    pls->lsty(s.style == LineStyle::kSolid ? 1 : s.style == LineStyle::kDashed ? 3 : 2);
    if (s.line && n > 1) pls->line(n, s.x.data(), s.y.data());
    if (s.points && n > 0) {
      if (s.point_scale != 1.0) pls->schr(0, 1.15 * s.point_scale);
      pls->string(n, s.x.data(), s.y.data(), "\u25CF");  // filled circle (UTF-8; cairo and svg render it)
      if (s.point_scale != 1.0) pls->schr(0, 1.15);
    }
    if (!s.y_err.empty()) {
      std::vector<double> lo(static_cast<std::size_t>(n)), hi(static_cast<std::size_t>(n));
      for (PLINT i = 0; i < n; ++i) {
        lo[static_cast<std::size_t>(i)] = s.y[static_cast<std::size_t>(i)] - s.y_err[static_cast<std::size_t>(i)];
        hi[static_cast<std::size_t>(i)] = s.y[static_cast<std::size_t>(i)] + s.y_err[static_cast<std::size_t>(i)];
      }
      pls->width(1.5);
      pls->lsty(1);
      pls->erry(n, s.x.data(), lo.data(), hi.data());
    }
    pls->lsty(1);
    if (!s.label.empty()) {
      legend_text.push_back(s.label);
      PLINT o = 0;
      if (s.line) o |= PL_LEGEND_LINE;
      if (s.points) o |= PL_LEGEND_SYMBOL;
      opt.push_back(o);
      line_colors.push_back(col);
      line_styles.push_back(s.style == LineStyle::kSolid ? 1 : s.style == LineStyle::kDashed ? 3 : 2);
      line_widths.push_back(s.width);
      sym_colors.push_back(col);
      sym_scales.push_back(std::clamp(s.point_scale, 0.5, 1.0));
      sym_numbers.push_back(1);
      symbols.push_back("\u25CF");
      box_colors.push_back(col);
      box_patterns.push_back(0);
      box_scales.push_back(0.5);
      box_widths.push_back(1.0);
    }
  }

  int vline_index = 0;
  auto draw_ref = [&](const Marker& m, bool vertical) {
    const int col = Cmap0Index(m.color);
    pls->col0(col);
    pls->width(1.5);
    pls->lsty(2);
    if (vertical) {
      pls->join(m.x, y_lo, m.x, y_hi);
      pls->lsty(1);
      // Successive labels step down so that close event lines (t0, t2) stay readable.
      const double y_text = y_hi - (0.05 + 0.06 * (vline_index++ % 4)) * (y_hi - y_lo);
      pls->ptex(m.x + 0.006 * (x_hi - x_lo), y_text, 1.0, 0.0, 0.0, m.label.c_str());
    } else {
      pls->join(x_lo, m.x, x_hi, m.x);
      pls->lsty(1);
      pls->ptex(x_lo + 0.01 * (x_hi - x_lo), m.x + 0.015 * (y_hi - y_lo), 1.0, 0.0, 0.0, m.label.c_str());
    }
  };
  for (const auto& v : vlines_) draw_ref(v, true);
  for (const auto& h : hlines_) draw_ref(h, false);
  for (const auto& t : texts_) {
    pls->col0(t.color < 0 ? 1 : Cmap0Index(t.color));
    pls->ptex(t.x, t.y, 1.0, 0.0, 0.0, t.text.c_str());
  }

  if (!legend_text.empty()) {
    std::vector<const char*> text;
    for (const auto& t : legend_text) text.push_back(t.c_str());
    std::vector<PLINT> text_colors(text.size(), 1);
    PLFLT lw = 0, lh = 0;
    pls->col0(1);
    pls->width(1.0);
    pls->legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE, 0.01, 0.01, 0.06, 0, 1, 1, 0, 0,
                static_cast<PLINT>(text.size()), opt.data(), 0.8, 0.9, 2.0, 0.0, text_colors.data(),
                text.data(), box_colors.data(), box_patterns.data(), box_scales.data(), box_widths.data(),
                line_colors.data(), line_styles.data(), line_widths.data(), sym_colors.data(),
                sym_scales.data(), sym_numbers.data(), symbols.data());
  }
}

std::vector<fs::path> Figure::Save(const fs::path& stem) const {
  if (empty()) throw std::runtime_error(stem.string() + ": figure has no data");
  if (stem.has_parent_path()) fs::create_directories(stem.parent_path());
  static std::atomic<int> counter{0};
  std::vector<fs::path> out;
  std::lock_guard lock(PlplotMutex());
  for (const auto& [device, ext] : {std::pair<std::string, std::string>{"pngcairo", ".png"}, {"svg", ".svg"}}) {
    fs::path final_path = stem;
    final_path += ext;
    fs::path tmp = stem;
    tmp += ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ext;
    const TempFileGuard guard(tmp);  // a stopped run leaves no half-drawn figure
    Render(device, tmp);  // plstream's destructor (end of Render) closes and flushes the file
    std::error_code ec;
    if (!fs::exists(tmp, ec) || fs::file_size(tmp, ec) == 0) {
      fs::remove(tmp, ec);
      throw std::runtime_error(final_path.string() + ": PLplot (" + device + ") wrote nothing");
    }
    fs::rename(tmp, final_path, ec);
    if (ec) throw std::runtime_error(final_path.string() + ": cannot move the figure into place: " + ec.message());
    out.push_back(final_path);
  }
  return out;
}

}  // namespace graspkit::reports
