#pragma once
// The derivative-free library baseline of issue 8: NLopt's Nelder–Mead (LN_NELDERMEAD) on the
// SAME image cost as our strategies (the task's ImageCost, with the same override), searching the
// same joints (1, 2, 3, 5, 6; joint 4 held) within the joint limits, one robot move per cost
// evaluation (the simplex sees only images, like ours). It lives in world_servo beside the ViSP
// baseline so the Table 4.3 experiment and the bench share one implementation.
#include <string>
#include <vector>

#include "graspkit/world/servo/tasks.hpp"

namespace graspkit::world {

struct NloptOptions {
  int max_moves = 150;           ///< robot moves = cost evaluations (plus one move back to the best)
  double initial_step_rad = 0.08;  ///< NLopt's initial simplex step, as our simplex's (approach5)
  std::string cost;                ///< "" = the task's default cost (PositioningSettings::cost)
  /// The searched joints (0-based). Empty: all six for position6 and for goals24 in camera-pose
  /// space (whose goals need the wrist roll), else 1, 2, 3, 5, 6 with joint 4 held.
  std::vector<int> joints;
};

/// Runs NLopt's Nelder–Mead from setup.start on the approach5 / position6 / goals24 tasks. The result is
/// filled as RunPositioning's (method "NLopt"): traces per move, final errors, moves; after the
/// budget the arm moves to the best vertex NLopt returned (counted as a move).
PositioningResult RunNloptNelderMead(const TaskSetup& setup, const NloptOptions& options = {},
                                     const SuccessTolerance& tolerance = {});

}  // namespace graspkit::world
