#pragma once
// Gripper logs (FORMATS.md): `t_s,u_V,x_mm[,f_N]` for one finger, header row first, other
// columns allowed and ignored. A small strict reader of its own (models/ sits below analysis/,
// whose general CSV reader it must not use): every cell must be a finite number parsed whole by
// std::from_chars; any error names file:line:column and the column's name.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace graspkit::models {

struct GripperLog {
  std::string name;            ///< file path (or a label) used in messages
  std::vector<double> t_s;     ///< strictly increasing, uniformly sampled
  std::vector<double> u_V;     ///< armature voltage, held until the next sample
  std::vector<double> x_m;     ///< carriage position (file: x_mm)
  std::vector<double> f_N;     ///< gauge force; empty when the file has no f_N column
  double dt_s = 0;             ///< sampling period (median step)
  bool has_force() const { return !f_N.empty(); }
  std::size_t size() const { return t_s.size(); }
};

/// Fewest samples a log may have: the identification needs a few mechanical time constants.
inline constexpr std::size_t kMinGripperLogSamples = 50;

/// Parses the CSV text; `name` appears in messages. Throws InputError for: a missing t_s, u_V or
/// x_mm column, a row with the wrong number of cells, a cell that is not a finite number, time not
/// strictly increasing, non-uniform sampling (any step off the median by more than 1 %), fewer
/// than kMinGripperLogSamples rows.
GripperLog ParseGripperLog(std::string_view text, const std::string& name);
GripperLog ReadGripperLog(const std::filesystem::path& path);

}  // namespace graspkit::models
