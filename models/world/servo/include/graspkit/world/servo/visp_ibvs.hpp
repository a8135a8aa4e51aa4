#pragma once
// The calibrated reference of issue 8: ViSP's image-based visual servoing (vpServo, point
// features, eye-in-hand, joint-space law e = L (cVe eJe) q̇) GIVEN THE TRUE MODEL — the camera
// intrinsics (normalised coordinates), the depths of the dots and the arm's Jacobian, everything
// the model-less controller may not know. It runs on the four-dot target of approach5, with the
// same joints (1, 2, 3, 5, 6; joint 4 held), the same image features (ExtractFeatures +
// LabelBlobs on the rendered image) and the same count of robot moves (one control step = one
// move). It lives in world_servo because it needs the world; graspkit::control never sees it.
#include "graspkit/world/servo/tasks.hpp"

namespace graspkit::world {

/// Throws InputError("position", "method", "the ViSP IBVS baseline runs task approach5 on target
/// four_dots only, not center2 on cup") unless task and target are those: it needs the four
/// dots' points. `default_target` adds " (the task's default target)". The job checks before any
/// run, RunVispIbvs per run.
void CheckIbvsFits(Task task, TargetKind target, bool default_target = false);

struct IbvsOptions {
  double gain = 1.0;           ///< λ of ViSP's law per move (1: one Gauss–Newton step per move)
  int max_moves = 150;
  double tolerance_px = 0.01;  ///< stop when the RMS feature error is below this (pixels)
  double max_step_rad = 0.25;  ///< longest joint step per move (as the servo's trust radius)
};

/// Runs ViSP's IBVS from setup.start; setup.target must be the four-dot target. The result is
/// filled as RunPositioning's (method "IBVS").
PositioningResult RunVispIbvs(const TaskSetup& setup, const IbvsOptions& options = {},
                              const SuccessTolerance& tolerance = {});

}  // namespace graspkit::world
