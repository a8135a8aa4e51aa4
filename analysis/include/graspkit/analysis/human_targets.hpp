#pragma once
// What the robot controller takes from the human analysis (thesis §6.2.1): the first-contact
// force the subjects kept (Fig. 5.10; 0.16 N in the thesis) becomes the gripper's contact
// threshold and hold force.
#include <filesystem>
#include <string>

#include "graspkit/analysis/results.hpp"

namespace graspkit::analysis {

/// n-weighted mean of first_force.csv's per-subject, per-finger means (columns subject, finger,
/// mean_N, n) in an analysis results folder. NaN when its first_force.csv has no rows (no trial
/// gave a first-contact force); `source` (optional) says what was used. Throws InputError for a
/// folder without first_force.csv (naming a study folder as such) and for a malformed file.
double ReadHumanFirstContactForceN(const std::filesystem::path& results_dir, std::string* source = nullptr);

/// The same from results in memory (PoolFirstForce).
double HumanFirstContactForceN(const StudyResult& result);

}  // namespace graspkit::analysis
