#include "graspkit/models/gripper_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::models {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

GripperLog ParseGripperLog(std::string_view text, const std::string& name) {
  GripperLog log;
  log.name = name;
  std::size_t pos = 0, line_no = 0;
  std::vector<std::string> header;
  int col_t = -1, col_u = -1, col_x = -1, col_f = -1;
  std::vector<std::string_view> cells;
  std::vector<std::size_t> cell_col;
  std::vector<std::size_t> sample_line;
  // An optional UTF-8 byte-order mark, as the study CSV reader takes (spreadsheet exports add it;
  // it made the first column "\xEF\xBB\xBFt_s" and so "t_s: missing column").
  if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (const auto cr = line.find('\r');
        cr != std::string_view::npos)  // old-Mac line ends: rows run together
      throw InputError(name, line_no, "", "carriage return not followed by a line feed", cr + 1);
    if (Trim(line).empty()) continue;
    cells.clear();
    cell_col.clear();
    std::size_t a = 0;
    while (true) {
      const std::size_t b = line.find(',', a);
      cells.push_back(line.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a));
      cell_col.push_back(a + 1);
      if (b == std::string_view::npos) break;
      a = b + 1;
    }
    if (header.empty()) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string h(Trim(cells[c]));
        // A repeated name was taken twice, the later column winning: `t_s,u_V,x_mm,x_mm` fitted
        // the force as the position.
        const auto seen = std::find(header.begin(), header.end(), h);
        if (!h.empty() && seen != header.end())
          throw InputError(name, line_no, h,
                           "duplicate column (also column " + std::to_string(seen - header.begin() + 1) + ")",
                           cell_col[c]);
        header.push_back(h);
        const int ci = static_cast<int>(c);
        if (h == "t_s") col_t = ci;
        else if (h == "u_V") col_u = ci;
        else if (h == "x_mm") col_x = ci;
        else if (h == "f_N") col_f = ci;
      }
      const char* missing = col_t < 0 ? "t_s" : col_u < 0 ? "u_V" : col_x < 0 ? "x_mm" : nullptr;
      if (missing)
        throw InputError(name, line_no, missing,
                         "missing column (a gripper log needs t_s,u_V,x_mm[,f_N])" + SeparatorHint(header),
                         1);
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(name, line_no, "row",
                       "expected " + std::to_string(header.size()) + " cells, got " + std::to_string(cells.size()), 1);
    auto num = [&](int c) {
      const std::string_view cell = Trim(cells[static_cast<std::size_t>(c)]);
      double v = 0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      const std::size_t col = cell_col[static_cast<std::size_t>(c)];
      if (cell.empty())
        throw InputError(name, line_no, header[static_cast<std::size_t>(c)], "empty cell, expected a number", col);
      if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
        throw InputError(name, line_no, header[static_cast<std::size_t>(c)],
                         "expected a number, got '" + std::string(cell) + "'", col);
      if (!std::isfinite(v))
        throw InputError(name, line_no, header[static_cast<std::size_t>(c)],
                         "expected a finite number, got '" + std::string(cell) + "'", col);
      return v;
    };
    const double t = num(col_t);
    if (!log.t_s.empty() && !(t > log.t_s.back()))
      throw InputError(name, line_no, "t_s",
                       "time must increase strictly (" + FormatNumber(t) + " after " + FormatNumber(log.t_s.back()) +
                           ")",
                       cell_col[static_cast<std::size_t>(col_t)]);
    log.t_s.push_back(t);
    sample_line.push_back(line_no);
    // Magnitudes no bench gripper reaches: a corrupt cell (u_V = 1e300) made the fit fail with
    // Ceres's own words ("Number of consecutive invalid steps …"), naming no line.
    auto bounded = [&](int c, double limit, const char* unit) {
      const double v = num(c);
      if (!(std::abs(v) <= limit))
        throw InputError(name, line_no, header[static_cast<std::size_t>(c)],
                         "|value| above " + FormatNumber(limit) + " " + unit + ": " + FormatNumber(v),
                         cell_col[static_cast<std::size_t>(c)]);
      return v;
    };
    log.u_V.push_back(bounded(col_u, 1e3, "V"));
    log.x_m.push_back(bounded(col_x, 1e4, "mm") * 1e-3);
    if (col_f >= 0) log.f_N.push_back(bounded(col_f, 1e5, "N"));
  }
  if (header.empty()) throw InputError(name, "empty file (expected a header t_s,u_V,x_mm[,f_N])");
  if (log.size() < kMinGripperLogSamples)
    throw InputError(name, line_no, "rows",
                     "only " + std::to_string(log.size()) + " samples; identification needs at least " +
                         std::to_string(kMinGripperLogSamples));
  std::vector<double> dt(log.size() - 1);
  for (std::size_t k = 0; k + 1 < log.size(); ++k) dt[k] = log.t_s[k + 1] - log.t_s[k];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  log.dt_s = sorted[sorted.size() / 2];
  for (std::size_t k = 0; k < dt.size(); ++k) {
    if (std::abs(dt[k] - log.dt_s) > 0.01 * log.dt_s)
      // The fit integrates with a fixed step and needs uniform sampling.
      throw InputError(name, sample_line[k + 1], "t_s",
                       "non-uniform sampling: step " + FormatNumber(dt[k]) + " s vs median " + FormatNumber(log.dt_s) +
                           " s (the fit needs a constant sampling period)");
  }
  return log;
}

GripperLog ReadGripperLog(const std::filesystem::path& path) {
  // 512 MiB, as the study CSV reader: ~10 M samples, far beyond any bench log (a 600 MB file was
  // read whole into memory before its first line was checked).
  return ParseGripperLog(ReadFile(path, std::size_t{512} << 20), path.string());
}

}  // namespace graspkit::models
