#pragma once
// Figures through PLplot (a real plotting library): every figure is written as PNG (pngcairo)
// and SVG (svg), atomically, with axis labels and units, a legend and readable fonts.
//
//   reports::Figure fig("Contact forces, trial S1-03", "time [s]", "force [N]");
//   fig.AddLine(t, f_index, "index").AddLine(t, f_thumb, "thumb").AddVLine(t0, "t0");
//   fig.Save(out_dir / "forces_S1-03");   // forces_S1-03.png + forces_S1-03.svg
#include <filesystem>
#include <string>
#include <vector>

namespace graspkit::reports {

enum class LineStyle { kSolid, kDashed, kDotted };

struct Series {
  std::vector<double> x, y;
  std::vector<double> y_err;  ///< optional ± error bars (same length as y)
  std::string label;          ///< legend text ("" = no legend entry)
  int color = -1;             ///< palette index (-1 = next colour)
  bool line = true;           ///< draw a polyline
  bool points = false;        ///< draw a symbol at each point
  LineStyle style = LineStyle::kSolid;
  double width = 2.0;
  double point_scale = 1.0;   ///< symbol size relative to the default
};

struct Marker {
  double x = 0;
  std::string label;
  int color = -1;
};

class Figure {
 public:
  Figure(std::string title, std::string x_label, std::string y_label);

  Figure& Add(Series s);
  Figure& AddLine(std::vector<double> x, std::vector<double> y, std::string label, int color = -1,
                  LineStyle style = LineStyle::kSolid);
  Figure& AddPoints(std::vector<double> x, std::vector<double> y, std::string label, int color = -1);
  Figure& AddErrorBars(std::vector<double> x, std::vector<double> y, std::vector<double> err, std::string label,
                       int color = -1);
  /// A labelled vertical line across the plot (event instants: t0, t2, t_u...).
  Figure& AddVLine(double x, std::string label, int color = -1);
  /// A horizontal reference line (e.g. the hold force).
  Figure& AddHLine(double y, std::string label, int color = -1);
  Figure& SetXRange(double lo, double hi);
  Figure& SetYRange(double lo, double hi);
  /// Category names for integer x positions 0..n-1 (drawn under the axis instead of numbers);
  /// a '\n' in a name splits it over two lines (long condition names side by side).
  Figure& SetXCategories(std::vector<std::string> names);
  Figure& SetSize(int width_px, int height_px);
  /// Same scale on both axes (x–y plots of positions): the smaller range is widened to fit.
  Figure& SetEqualAspect(bool on = true);
  /// Integer tick step on the y axis (counts of trials): no "1.5 trials".
  Figure& SetIntegerY(bool on = true);
  /// Text at data coordinates (x, y), left-aligned (e.g. marker ids at their start positions).
  Figure& AddText(double x, double y, std::string text, int color = -1);

  /// Writes `<stem>.png` and `<stem>.svg`; returns both paths. Throws std::runtime_error if the
  /// figure has no data or PLplot fails.
  std::vector<std::filesystem::path> Save(const std::filesystem::path& stem) const;

  bool empty() const { return series_.empty() && vlines_.empty() && bars_.empty(); }

  /// Grouped bars: one group per category, one bar per entry of `values` in each group.
  /// `groups[g]` is the legend label of bar g; values[g][c] the height for category c.
  Figure& SetBars(std::vector<std::string> categories, std::vector<std::string> groups,
                  std::vector<std::vector<double>> values, std::vector<std::vector<double>> errors = {});

 private:
  void Render(const std::string& device, const std::filesystem::path& file) const;
  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  std::vector<Marker> vlines_, hlines_;
  struct Text {
    double x = 0, y = 0;
    std::string text;
    int color = -1;
  };
  std::vector<Text> texts_;
  bool equal_aspect_ = false, integer_y_ = false;
  std::vector<std::string> categories_;
  std::vector<std::string> bar_groups_;
  std::vector<std::vector<double>> bars_, bar_err_;
  bool x_fixed_ = false, y_fixed_ = false;
  double x_lo_ = 0, x_hi_ = 1, y_lo_ = 0, y_hi_ = 1;
  int width_px_ = 900, height_px_ = 560;
  int next_color_ = 0;
};

/// Number of distinct palette colours (a colour-blind-safe qualitative palette).
int PaletteSize();

/// PLplot's tick step for an axis span (1, 2 or 5 × 10^n).
double TickStep(double span);
/// A tick number in full with the decimals its step needs: TickText(0.04, 0.02) = "0.04",
/// TickText(-1.4e-17, 0.5) = "0.0", TickText(25000, 5000) = "25000" (never a "(x10^n)" factor).
std::string TickText(double value, double step);

}  // namespace graspkit::reports
