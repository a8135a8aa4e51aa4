#pragma once
// NLopt's Nelder–Mead (LN_NELDERMEAD) driving the robot on the same image cost as our
// strategies — the off-the-shelf derivative-free baseline of issue 8. One cost evaluation is one
// robot move (joint targets through the same Robot interface, the image at the end of the move),
// over the same joints, from the same start and with the same move budget; it sees what the
// controller sees (images, measured joints, limits). NLopt does the search; this file only wires
// it to the robot and records the run like RunPositioning.
#include <vector>

#include "graspkit/world/servo/tasks.hpp"

namespace graspkit::world {

struct NloptOptions {
  int max_moves = 150;
  double initial_step_rad = 0.08;  ///< NLopt's initial simplex edge per joint
  /// The searched joints (empty: 1, 2, 3, 5, 6 — joint 4 held — or all six where the task's
  /// goal needs them: goals24 in camera-pose space).
  std::vector<int> joints;
};

/// Runs NLopt's Nelder–Mead from setup.start on `cost` (setup.cost when its kind is left at the
/// default of `PositioningSettings::cost` == ""); the robot ends at the best point found.
/// The result is filled as RunPositioning's (method "NM").
PositioningResult RunNloptNelderMead(const TaskSetup& setup, const control::CostOptions& cost,
                                     const NloptOptions& options = {}, const SuccessTolerance& tolerance = {});

}  // namespace graspkit::world
