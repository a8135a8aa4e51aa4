#include "graspkit/control/image_cost.hpp"
#include <opencv2/imgcodecs.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include "graspkit/world/servo/tasks.hpp"
using namespace graspkit::world;
TEST(Scratch, Run) {
  const char* t = std::getenv("T"); const char* m = std::getenv("M"); const char* i = std::getenv("I");
  TaskOptions o; o.task = ParseTask(t ? t : "approach5"); o.index = i ? std::atoi(i) : 0;
  if (const char* tg = std::getenv("TG")) o.target = tg; o.camera_space = std::getenv("CAM") != nullptr;
  TaskSetup s = MakeTask(o);
  cv::imwrite("/tmp/pos/run_goal.png", s.goal_image);
  if (const char* gj = std::getenv("GJ")) { double j = std::atof(gj); s.start = s.goal_joints; s.start[0] += j; s.start[1] -= j; s.start[2] += j; s.start[4] += j*0.5; }
  if (const char* ck = std::getenv("CK")) s.cost.kind = graspkit::control::ParseCostKind(ck);
  PositioningSettings st; if (const char* mm = std::getenv("MM")) st.max_moves = std::atoi(mm); if (const char* tl = std::getenv("TOL")) st.tolerance_fraction = std::atof(tl); st.method = m ? m : "Mi";
  auto r = RunPositioning(s, st);
  std::cout << r.task << " " << r.method << " status " << r.status << " mm " << r.position_error_mm << " deg " << r.angle_error_deg << " px " << r.centroid_error_px
            << " moves " << r.robot_moves << " opt " << r.optimizer_moves << " servo " << r.servo_moves << " it " << r.iterations << " rs " << r.restarts << " cost " << r.start_cost << " -> " << r.final_cost << " viol " << r.limit_violations << " msg " << r.controller.message << "\n";
  for (std::size_t k = 0; k < r.moves.size(); k += 5) std::cout << r.moves[k].move << ":" << r.moves[k].kind << " c=" << r.moves[k].cost << " e=" << r.position_error_trace_mm[k] << "mm " << r.angle_error_trace_deg[k] << "deg\n";
}
#include <opencv2/imgcodecs.hpp>
#include "graspkit/world/sim_arm.hpp"
TEST(Scratch, Dump) {
  TaskOptions o; o.task = Task::kApproach5; o.target = "cup";
  try { TaskSetup s = MakeTask(o); } catch (std::exception& e) { std::cout << e.what() << "\n"; }
  ArmModel arm = MakePuma560();
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity(); goal.linear() << 1,0,0,0,-1,0,0,0,-1; goal.translation() = Eigen::Vector3d(0.3,-0.1,0.51);
  Joints q = Table43Starts()[0]; q[3]=0;
  bool ok = SolveCameraIk(arm, goal, q, {true,true,true,false,true,true}, 400, true);
  std::cout << ok << " q " << q.transpose() << " cam " << CalcCameraPose(arm,q).translation().transpose() << "\n";
  SimulatedArm sa(arm, Intrinsics{}, MakeTargetScene(TargetKind::kCup, Eigen::Translation3d(0.3,-0.1,0)*Eigen::Isometry3d::Identity()), q);
  cv::imwrite("/tmp/pos/cupgoal.png", sa.Capture());
}
#include "graspkit/control/image_cost.hpp"
TEST(Scratch, Orbit) {
  Scene sc = MakeTargetScene(TargetKind::kCup, Eigen::Translation3d(0.3,-0.1,0)*Eigen::Isometry3d::Identity());
  Renderer r; cv::Mat goal, img;
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity(); g.linear() << 1,0,0,0,-1,0,0,0,-1; g.translation() = Eigen::Vector3d(0.3,-0.1,0.51);
  r.Render(sc, g, goal);
  graspkit::control::CostOptions co; co.kind = graspkit::control::CostKind::kCombined;
  graspkit::control::ImageCost cost(co, goal);
  for (double a : {0.0, 0.5, 1.0, 2.5, 5.0}) {
    Eigen::Vector3d c(0.3,-0.1,0.11);
    Eigen::Isometry3d p = g; p.linear() = g.linear() * Eigen::AngleAxisd(a*M_PI/180, Eigen::Vector3d::UnitX()); p.translation() = c - 0.40 * p.linear().col(2);
    r.Render(sc, p, img); auto v = cost.Evaluate(img);
    Eigen::Isometry3d t = g; t.translation() += Eigen::Vector3d(a*0.004,0,0); r.Render(sc, t, img); auto v2 = cost.Evaluate(img);
    std::cout << "orbit " << a << " deg cost " << v.cost << " ill " << v.residual.head(5).squaredNorm() << " ff " << v.features.form_factor << "  | translate " << a*4 << "mm cost " << v2.cost << "\n";
    if (a == 2.5) cv::imwrite("/tmp/pos/orbit.png", img);
  }
}
