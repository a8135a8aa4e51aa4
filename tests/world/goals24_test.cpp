// §4.3.2's 24-goal test (teapot, Fig. 4.13/4.14) with the strategy that meets the Table 4.3
// target: the Broyden servo B on the moments cost, model-less and uncalibrated. Golden numbers
// from `grasp position --experiment goals24` (README): 24/24 within 10 mm / 2 deg in joint space
// and in camera-pose space, in 19–151 robot moves. Here all 24 goals in both spaces, each within
// the 150-move budget, against the target (>= 23/24); the NLopt baseline on six goals
// (one of each tilt and direction group: 1, 5, 9, 13, 17, 21).
#include <gtest/gtest.h>

#include <tbb/parallel_for.h>

#include "graspkit/world/servo/nlopt_baseline.hpp"
#include "graspkit/world/servo/tasks.hpp"

namespace graspkit::world {
namespace {

struct Count {
  int ok = 0, fine = 0, violations = 0, over_budget = 0;
};

Count RunGoals(bool camera_space, const std::string& method, const std::vector<int>& goals) {
  std::vector<PositioningResult> r(goals.size());
  tbb::parallel_for(0, static_cast<int>(goals.size()), [&](int i) {
    TaskOptions o;
    o.task = Task::kGoals24;
    o.index = goals[static_cast<std::size_t>(i)];
    o.camera_space = camera_space;
    PositioningSettings st;
    st.method = method;  // goals24 + B/NM: the moments cost by default
    r[static_cast<std::size_t>(i)] = RunPositioning(MakeTask(o), st);
  });
  Count c;
  for (const PositioningResult& p : r) {
    c.ok += p.success ? 1 : 0;
    c.fine += p.position_error_mm <= 2.0 && p.angle_error_deg <= 0.5 ? 1 : 0;
    c.violations += p.limit_violations;
    c.over_budget += p.robot_moves > 151 ? 1 : 0;  // 150 + the final move to the best pose
  }
  return c;
}

TEST(Goals24, BroydenServoOnMomentsReachesAtLeast23Of24GoalsInBothSpaces) {
  // Measured (Release): 24/24 within 10 mm / 2 deg in each space; 22/24 in each within 2 mm /
  // 0.5 deg. The target, >= 23/24, leaves one goal for
  // floating-point differences between builds (the servo's path through a 30 deg orbit is
  // sensitive to them); the fine count is held to 19 for the same reason.
  std::vector<int> all(24);
  for (int i = 0; i < 24; ++i) all[static_cast<std::size_t>(i)] = i;
  for (bool camera : {false, true}) {
    const Count c = RunGoals(camera, "B", all);
    EXPECT_GE(c.ok, 23) << (camera ? "camera-pose space" : "joint space");
    EXPECT_GE(c.fine, 19) << (camera ? "camera-pose space" : "joint space");
    EXPECT_EQ(c.violations, 0);
    EXPECT_EQ(c.over_budget, 0);
  }
}

TEST(Goals24, NelderMeadOnTheSameCostAndBudgetDoesNotGetThere) {
  // NLopt's LN_NELDERMEAD on the same moments cost, one robot move per evaluation, 150 moves:
  // measured 0/6 in joint space (2/24 over all goals): the baseline the servo is compared with.
  const Count c = RunGoals(false, "NLopt", {0, 4, 8, 12, 16, 20});
  EXPECT_LE(c.ok, 2);
  EXPECT_EQ(c.violations, 0);
}

}  // namespace
}  // namespace graspkit::world
