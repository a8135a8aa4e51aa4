#pragma once
// What the robot controller takes from the human analysis (thesis §6.2.1): the first-contact
// force the subjects kept (Fig. 5.10; 0.16 N in the thesis) becomes the gripper's contact
// threshold and hold force.
#include <filesystem>
#include <string>

#include "graspkit/analysis/results.hpp"

namespace graspkit::analysis {

/// n-weighted mean of first_force.csv's per-subject, per-finger means (columns subject, finger,
/// mean_N, n) in an analysis results folder. NaN when the folder has no first_force.csv or it
/// has no rows; `source` (optional) says what was used. Throws InputError for a malformed file.
double ReadHumanFirstContactForceN(const std::filesystem::path& results_dir, std::string* source = nullptr);

/// The same from results in memory (PoolFirstForce).
double HumanFirstContactForceN(const StudyResult& result);

}  // namespace graspkit::analysis
