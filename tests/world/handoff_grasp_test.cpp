// Issue #9: the positioning reads its hand-off tolerance from gains.yaml, stops there, and the
// grasp simulated from its residual object offset succeeds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "graspkit/control/gains.hpp"
#include "graspkit/control/grasp_sim.hpp"
#include "graspkit/world/servo/tasks.hpp"

using namespace graspkit;

TEST(HandoffToGrasp, PositioningStopsAtTheGainsToleranceAndTheGraspFromItsResidualSucceeds) {
  control::Gains g;
  g.positioning.handoff_tolerance_mm = 100;  // what this arm's GN reaches from start 1 (README)
  g.positioning.simplex["method"] = "GN";
  const auto path = std::filesystem::temp_directory_path() / ("handoff_gains_" + std::to_string(::getpid()) + ".yaml");
  control::WriteGains(path, g);
  const world::PositioningSettings st = world::LoadPositioningSettings(path.string());
  EXPECT_EQ(st.handoff_tolerance_mm, 100);
  EXPECT_EQ(st.method, "GN");
  world::TaskOptions o;
  o.task = world::Task::kApproach5;
  o.target = "cup";
  o.index = 0;  // Table 4.3 start 1
  const world::PositioningResult pos = world::RunPositioning(world::MakeTask(o), st);
  ASSERT_GT(pos.handoff_move, 0) << pos.status;
  EXPECT_EQ(pos.robot_moves, pos.handoff_move);  // it stopped at the hand-off, not later
  EXPECT_LE(pos.position_error_mm, 100);
  EXPECT_EQ(pos.limit_violations, 0);

  // The grasp starts with the object off-centre by the residual along the closing axis; the
  // fingers open wide enough to start outside the object.
  control::Scenario sc;
  sc.offset_mm = pos.object_offset_mm.x();
  sc.d1_mm = sc.d2_mm = std::abs(sc.offset_mm) + 10.0;
  std::string why;
  ASSERT_TRUE(sc.IsValid(&why)) << why;
  const control::SimResult r = control::SimulateGrasp(control::MakeGraspModel(models::FingerModelFile{}), g, sc);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(r.metrics.tipped);
  EXPECT_TRUE(std::isfinite(r.metrics.time_to_grip_s)) << "offset " << sc.offset_mm << " mm";
  EXPECT_NEAR(r.metrics.final_force1_N, g.grip.target_N, 0.1 * g.grip.target_N);
  std::filesystem::remove(path);
}
