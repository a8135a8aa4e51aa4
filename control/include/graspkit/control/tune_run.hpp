#pragma once
// What `grasp tune` (and `grasp demo`) ask of the tuner: load the inputs, tune, compare on a
// held-out set, write gains.yaml with provenance.
#include <filesystem>
#include <string>
#include <vector>

#include "graspkit/control/tune.hpp"

namespace graspkit::control {

struct TuneRequest {
  std::filesystem::path model;        ///< finger_model.yaml ("" = built-in FingerParams)
  std::filesystem::path human;        ///< recorded in provenance; the hold force comes in hold_N
  double human_hold_N = NAN;          ///< first-contact force from the human analysis (NaN = thesis 0.16 N)
  std::string human_source;           ///< where human_hold_N came from
  std::filesystem::path scenarios;    ///< "" = MakeScenarioSet(set)
  std::filesystem::path start_gains;  ///< "" = Gains{} (the thesis's hand-set values)
  std::filesystem::path out = "gains.yaml";
  ScenarioSetOptions set;
  int holdout = 8;
  std::uint64_t seed = 1;
  TuneOptions options;
};

struct TuneRun {
  TuneResult result;
  double hold_N = 0.16;
  std::string hold_source;
  std::size_t scenarios = 0, holdout_scenarios = 0;
  Evaluation holdout_start, holdout_tuned;  ///< on the held-out set (if any)
  std::string holdout_sim_note;             ///< non-empty when the held-out set needed a smaller RK4 step
  std::vector<std::string> holdout_failures;  ///< DiagnoseFailures of the tuned gains on the held-out set
};

/// Throws InputError for unreadable inputs.
TuneRun RunTune(const TuneRequest& request);

}  // namespace graspkit::control
