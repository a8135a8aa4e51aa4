#pragma once
// Gripper-log generator (issue: ball-screw finger identification): simulates one finger of the
// gripper from models/finger.hpp under chirp / PRBS / step / constant-voltage-until-contact
// inputs and writes logs per FORMATS.md (`t_s,u_V,x_mm,f_N`, 1 kHz) plus a truth file with the
// parameters. `grasp generate --experiment gripper --seed S --out DIR` calls this.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace graspkit::datasets {

struct GripperLogOptions {
  std::uint64_t seed = 1;
  std::filesystem::path out;
  double noise_scale = 1.0;  ///< multiplies every sensor noise level (0 = noise-free)
  double duration_scale = 1.0;  ///< multiplies every log's duration (1: 2–3 s each; benchmarks use more)
};

/// Writes chirp.csv, prbs.csv, steps.csv (free motion), approach.csv (constant voltage until the
/// gauge reads 0.16 N, then pressing at several hold voltages), validate.csv (PRBS then
/// approach-until-contact) and truth.yaml (parameters, obstacle positions, sensor models) into
/// options.out; returns the paths written. Same options, same bytes.
std::vector<std::filesystem::path> GenerateGripperLogs(const GripperLogOptions& options);

}  // namespace graspkit::datasets
