#pragma once
// `grasp demo`: the toolkit's whole chain on the shipped data, into one results folder with one
// HTML page:
//   1. analyse the human sample study (datasets/contact_force)      -> analysis/
//   2. identify the finger from the shipped gripper logs            -> finger_model.yaml, identify/
//   3. tune the grasp gains (small budget), the hold force from 1.  -> gains.yaml
//   4. position the hand from a Table 4.3 start (simplex VS)        -> positioning/
//   5. simulate the grasp from the positioning's residual offset    -> grasp/
//   6. index.html with every stage's tables and figures
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace graspkit::reports {

struct DemoOptions {
  std::filesystem::path out = "demo-out";
  std::filesystem::path data;     ///< the shipped datasets/ folder (default: the source tree's)
  std::int64_t tune_budget = 60;  ///< cost evaluations of the tuner
  int tune_scenarios = 6;
  int start = 1;                  ///< Table 4.3 start pose, 1..4
  int jobs = 0;
  bool progress = true;
};

struct DemoStage {
  std::string name;
  std::string summary;  ///< one line
  double seconds = 0;
};

struct DemoResult {
  std::vector<DemoStage> stages;
  /// Trials of the human study that failed (id, status): the demo goes on without them.
  std::vector<std::pair<std::string, std::string>> failed_trials;
  std::filesystem::path page;
  double seconds = 0;
};

/// Throws InputError when the shipped data are missing.
DemoResult RunDemo(const DemoOptions& options);

}  // namespace graspkit::reports
