// Positioning in the simulated world (thesis ch. 2–4): centering converges, the 5-DOF approach
// makes progress from every Table 4.3 start, joint limits are never commanded beyond, the image
// features match closed forms, and the experiments write our numbers beside the thesis's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/control/positioning.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/world/servo/position_job.hpp"
#include "graspkit/world/servo/tasks.hpp"
#include "graspkit/world/servo/visp_ibvs.hpp"
#include "graspkit/world/sim_arm.hpp"

namespace graspkit::world {
namespace {

TEST(Features, DiscAndEllipseMatchClosedForms) {
  cv::Mat img(240, 320, CV_8UC1, cv::Scalar(10));
  cv::circle(img, cv::Point(100, 80), 30, cv::Scalar(220), cv::FILLED);
  const auto f = control::ExtractFeatures(img, control::DetectPolarity(img));
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(f.x_px, 100, 0.05);
  EXPECT_NEAR(f.y_px, 80, 0.05);
  EXPECT_NEAR(f.size_px, std::numbers::pi * 30 * 30, 0.03 * std::numbers::pi * 900);  // pixelised disc
  EXPECT_NEAR(f.form_factor, 1.0, 0.08);
  cv::Mat e(240, 320, CV_8UC1, cv::Scalar(230));
  cv::ellipse(e, cv::Point(160, 120), cv::Size(60, 20), 30.0, 0, 360, cv::Scalar(15), cv::FILLED);
  const auto g = control::ExtractFeatures(e, control::DetectPolarity(e));
  ASSERT_TRUE(g.found);
  EXPECT_EQ(control::DetectPolarity(e), control::Polarity::kDarkObject);
  EXPECT_NEAR(g.form_factor, 3.0, 0.2);                         // l_long / l_short = a / b
  EXPECT_NEAR(g.axis_rad, 30.0 * std::numbers::pi / 180, 0.02);  // principal axis
}

TEST(Cost, IsZeroAtTheGoalAndGrowsAway) {
  TaskOptions o;
  o.task = Task::kApproach5;
  o.target = "cup";
  const TaskSetup s = MakeTask(o);
  for (auto kind : {control::CostKind::kIllustrative, control::CostKind::kSsd, control::CostKind::kCombined}) {
    control::CostOptions c = s.cost;
    c.kind = kind;
    const control::ImageCost cost(c, s.goal_image);
    EXPECT_NEAR(cost.Evaluate(s.goal_image).cost, 0.0, 1e-12);
    SimulatedArm arm(s.arm, s.intrinsics, MakeTargetScene(s.target, s.world_T_object), s.goal_joints);
    Joints q = s.goal_joints;
    q[1] += 0.05;
    EXPECT_GT(cost.Evaluate(arm.RenderAt(q)).cost, 1e-3);
    EXPECT_EQ(cost.Evaluate(s.goal_image).residual.size(), cost.residual_size());
  }
}

TEST(Positioning, CentersWithTwoJointsFromEveryTable43Start) {
  for (int i = 0; i < 4; ++i) {
    TaskOptions o;
    o.task = Task::kCenter2;
    o.index = i;
    PositioningSettings st;
    st.method = "M";
    const PositioningResult r = RunPositioning(MakeTask(o), st);
    EXPECT_LE(r.centroid_error_px, 2.0) << "start " << i + 1 << ": " << r.status;
    EXPECT_TRUE(r.success) << r.status;
    EXPECT_EQ(r.limit_violations, 0);
    EXPECT_LE(r.robot_moves, 80);
  }
}

TEST(Positioning, ApproachMakesProgressFromEveryTable43Start) {
  // Honest bound on the cup, not the 2 mm target (see README): the default strategy B
  // lowers the cost by at least half from every start, and the best of B, Gauss–Newton with RLS
  // and Mi in camera-pose space ends within 60 mm of the goal from at least 3 of the 4 starts.
  // (Mi in joint space ends 240–740 mm off on the cup, at a cost that may exceed the start's.)
  int close = 0;
  for (int i = 0; i < 4; ++i) {
    TaskOptions o;
    o.task = Task::kApproach5;
    o.target = "cup";
    o.index = i;
    const TaskSetup s = MakeTask(o);
    const PositioningResult a = RunPositioning(s, PositioningSettings{});
    EXPECT_EQ(a.method, "B");  // the default
    EXPECT_EQ(a.limit_violations, 0);
    EXPECT_LT(a.final_cost, 0.5 * a.start_cost) << "start " << i + 1;
    PositioningSettings gn;
    gn.method = "GN";
    const PositioningResult b = RunPositioning(s, gn);
    o.camera_space = true;
    PositioningSettings mi;
    mi.method = "Mi";
    const PositioningResult c = RunPositioning(MakeTask(o), mi);
    EXPECT_EQ(b.limit_violations + c.limit_violations, 0);
    if (std::min({a.position_error_mm, b.position_error_mm, c.position_error_mm}) <= 60) ++close;
  }
  EXPECT_GE(close, 3);
}

TEST(Features, BlobLabelsSurviveRotationAndScale) {
  // LabelBlobs: the farthest blob from the barycentre first, then counter-clockwise.
  const std::vector<Eigen::Vector2d> pts = {{50, 50}, {-50, 50}, {-50, -50}, {75, -60}};
  for (double deg : {0.0, 37.0, 160.0, -95.0}) {
    const double a = deg * std::numbers::pi / 180;
    std::vector<Eigen::Vector2d> moved;
    for (const auto& p : pts) moved.push_back(0.8 * (Eigen::Rotation2Dd(a) * p) + Eigen::Vector2d(160, 120));
    std::vector<Eigen::Vector2d> shuffled = {moved[2], moved[0], moved[3], moved[1]};
    const auto l = control::LabelBlobs(shuffled);
    ASSERT_EQ(l.size(), 4u);
    EXPECT_NEAR((l[0] - moved[3]).norm(), 0, 1e-9) << deg;  // the far dot
    // Counter-clockwise in image coordinates (y down) from the far dot: 0, 1, 2 in angle order.
    EXPECT_NEAR((l[1] - moved[0]).norm(), 0, 1e-9) << deg;
    EXPECT_NEAR((l[2] - moved[1]).norm(), 0, 1e-9) << deg;
    EXPECT_NEAR((l[3] - moved[2]).norm(), 0, 1e-9) << deg;
  }
}

TEST(Positioning, BroydenServoMeetsTheTargetFromEveryTable43Start) {
  // Issue 8's target on the four-dot target (points cost, model-less B): within 2 mm and 0.5 deg
  // within 40 robot moves from each Table 4.3 start (measured: moves 20–27, ending 0.005–0.66 mm
  // with the grey-level centroids on 4×4-sample pixels; 27–34 and 0.8–2.1 mm with binary-mask
  // centroids on point-sampled images). ViSP's IBVS, given the true model, gets there in fewer
  // moves.
  for (int i = 0; i < 4; ++i) {
    TaskOptions o;
    o.task = Task::kApproach5;
    o.target = "four_dots";
    o.index = i;
    const TaskSetup s = MakeTask(o);
    PositioningSettings st;
    st.method = "B";
    st.max_moves = 60;
    const PositioningResult r = RunPositioning(s, st);
    EXPECT_EQ(r.limit_violations, 0);
    int first = -1;
    for (std::size_t k = 0; k < r.position_error_trace_mm.size(); ++k)
      if (r.position_error_trace_mm[k] <= 2.0 && r.angle_error_trace_deg[k] <= 0.5) {
        first = static_cast<int>(k) + 1;
        break;
      }
    EXPECT_GT(first, 0) << "start " << i + 1;
    EXPECT_LE(first, 40) << "start " << i + 1;
    EXPECT_LE(r.position_error_mm, 1.0) << "start " << i + 1 << ": " << r.status;
    EXPECT_LE(r.angle_error_deg, 0.5) << "start " << i + 1;
    const PositioningResult v = RunVispIbvs(s, {});
    EXPECT_LE(v.position_error_mm, 2.0) << "IBVS start " << i + 1 << ": " << v.status;
    EXPECT_LE(v.angle_error_deg, 0.5);
    EXPECT_LE(v.robot_moves, 20);
    EXPECT_EQ(v.limit_violations, 0);
  }
}

TEST(Positioning, BroydenServoReachesTheTargetOnTheScrewFromEveryTable43Start) {
  // The thesis's own object (§4.5, Table 4.3): the 12 cm screw, with eq. 4.1 + orientation +
  // grey-level central moments of order 2–3 (tasks.cpp). Measured: within 2 mm and 0.5 deg at
  // moves 36, 31, 44, 34 from the four starts, ending 2.5–3.6 mm off (the former eq. 4.1 + SSD
  // cost never got there, ending 5–115 mm off), and from all of 40 starts jittered by ±0.03 rad
  // per joint (bench/position_bench: 34 of the 44 within 40 moves). The 40-move target is
  // met from 3 of the 4 starts; the thesis's best (Mi) was 4.0 mm, 1.3 deg. The bounds leave room
  // for the chaotic paths of another floating-point build.
  int within40 = 0;
  for (int i = 0; i < 4; ++i) {
    TaskOptions o;
    o.task = Task::kApproach5;
    o.target = "screw";
    o.index = i;
    PositioningSettings st;
    st.method = "B";
    st.max_moves = 80;
    const PositioningResult r = RunPositioning(MakeTask(o), st);
    EXPECT_EQ(r.limit_violations, 0);
    int first = -1;
    for (std::size_t k = 0; k < r.position_error_trace_mm.size(); ++k)
      if (r.position_error_trace_mm[k] <= 2.0 && r.angle_error_trace_deg[k] <= 0.5) {
        first = static_cast<int>(k) + 1;
        break;
      }
    EXPECT_GT(first, 0) << "start " << i + 1 << ": " << r.status;
    if (first > 0 && first <= 40) ++within40;
    EXPECT_LE(r.position_error_mm, 4.0) << "start " << i + 1;  // the thesis's best
    EXPECT_LE(r.angle_error_deg, 1.3) << "start " << i + 1;
  }
  EXPECT_GE(within40, 2);  // measured 3
}

TEST(Positioning, BroydenReprobeKeepsTheLastStepAndProbesOnlyItsComplement) {
  // Joint space, five servoed joints: the first probe takes 5 moves; with
  // reprobe_keeps_last_step each re-probe after a servo step takes the 4 directions orthogonal to
  // it, without it all 5 again. Both reach the four-dot goal.
  TaskOptions o;
  o.task = Task::kApproach5;
  o.target = "four_dots";
  const TaskSetup setup = MakeTask(o);
  for (bool keep : {true, false}) {
    PositioningSettings st;
    st.method = "B";
    st.max_moves = 80;
    st.servo = control::ServoOptions{};
    st.servo->reprobe_keeps_last_step = keep;
    const PositioningResult r = RunPositioning(setup, st);
    std::vector<int> groups;  // lengths of the runs of consecutive probe moves
    for (std::size_t k = 0; k < r.moves.size(); ++k)
      if (r.moves[k].kind == "probe") {
        if (k == 0 || r.moves[k - 1].kind != "probe") groups.push_back(0);
        ++groups.back();
      }
    ASSERT_GE(groups.size(), 2u) << (keep ? "keep" : "full");
    EXPECT_EQ(groups.front(), 5);
    for (std::size_t g = 1; g < groups.size(); ++g) EXPECT_EQ(groups[g], keep ? 4 : 5) << "re-probe " << g;
    EXPECT_LE(r.position_error_mm, 2.0) << (keep ? "keep" : "full");
    EXPECT_LE(r.angle_error_deg, 0.5);
    EXPECT_EQ(r.limit_violations, 0);
  }
}

TEST(Positioning, NeverCommandsBeyondAJointLimit) {
  // A start hard against the limits of joints 5 and 6 and a wide initial simplex: every
  // commanded pose must stay inside (the world counts commands beyond a limit).
  TaskOptions o;
  o.task = Task::kCenter6;
  TaskSetup s = MakeTask(o);
  s.start[4] = s.arm.upper_rad[4] - 0.02;
  s.start[5] = s.arm.lower_rad[5] + 0.02;
  for (const char* m : {"S", "M", "GN", "H", "B"}) {
    PositioningSettings st;
    st.method = m;
    st.initial_step_rad = 0.5;
    st.max_moves = 60;
    const PositioningResult r = RunPositioning(s, st);
    EXPECT_EQ(r.limit_violations, 0) << m;
    for (const auto& mv : r.moves)
      for (int j = 0; j < 6; ++j) {
        EXPECT_GE(mv.joints[j], s.arm.lower_rad[j]) << m;
        EXPECT_LE(mv.joints[j], s.arm.upper_rad[j]) << m;
      }
  }
}

TEST(Positioning, HandoffStopsWithinTolerance) {
  TaskOptions o;
  o.task = Task::kApproach5;
  o.target = "cup";
  o.index = 0;
  PositioningSettings st;
  st.method = "GN";
  st.handoff_tolerance_mm = 100;
  const PositioningResult r = RunPositioning(MakeTask(o), st);
  ASSERT_GT(r.handoff_move, 0) << r.status;
  EXPECT_LE(r.position_error_mm, 100);
  EXPECT_EQ(r.robot_moves, r.handoff_move);
}

TEST(Experiments, Table31QuickWritesThesisBesideOurs) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "position_table31";
  std::filesystem::remove_all(dir);
  PositionJob job;
  job.experiment = "table3.1";
  job.quick = true;
  job.out = dir;
  const PositionJobResult r = RunPositionJob(job);
  ASSERT_EQ(r.runs.size(), 9u);
  const std::string csv = ReadFile(dir / "table3.1.csv");
  EXPECT_NE(csv.find("experiment,row,column,metric,thesis,ours,note"), std::string::npos);
  EXPECT_NE(csv.find("classical Simplex 2DOF centering,S,iterations (robot moves),26,"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "runs" / "table3.1_center2_M.csv"));
  // 2-DOF centering (Table 3.1's first rows): the modified simplex centres to within 2 px; the
  // classical one at least removes 95 % of the cost (it may stall a few pixels off, see README).
  for (const auto& run : r.runs) {
    if (run.task.task != Task::kCenter2) continue;
    if (run.settings.method == "M") {
      EXPECT_LE(run.result.centroid_error_px, 2.0) << run.label;
    }
    if (run.settings.method == "S") {
      EXPECT_LT(run.result.final_cost, 0.05 * run.result.start_cost) << run.label;
    }
  }
}

TEST(Experiments, Table43QuickHasNloptAndIbvsRowsBesideB) {
  // The comparison of issue 8 in one CSV: B, NLopt's Nelder–Mead (same cost, same 150-move
  // budget) and ViSP's IBVS, each with numbers, from starts 1 and 3 (quick) on the four dots.
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "position_table43";
  std::filesystem::remove_all(dir);
  PositionJob job;
  job.experiment = "table4.3";
  job.target = "four_dots";
  job.quick = true;
  job.out = dir;
  const PositionJobResult r = RunPositionJob(job);
  const std::string csv = ReadFile(dir / "table4.3.csv");
  int nlopt_numbers = 0;
  for (const ExperimentRow& e : r.table) {
    EXPECT_NE(e.metric, "error") << e.column << ": " << e.note;
    if (e.column == "NLopt (four_dots)" && e.metric == "final position error (mm)") {
      EXPECT_TRUE(std::isfinite(e.ours));
      EXPECT_GT(e.ours, 0);
      ++nlopt_numbers;
    }
  }
  EXPECT_EQ(nlopt_numbers, 2);
  EXPECT_NE(csv.find("table4.3,start 1,NLopt (four_dots),final position error (mm),,"), std::string::npos);
  EXPECT_NE(csv.find("table4.3,start 3,IBVS (four_dots),robot moves to <= 2 mm and <= 0.5 deg,86,"), std::string::npos);
  EXPECT_NE(csv.find("table4.3,all starts,B (four_dots),starts meeting <= 2 mm and <= 0.5 deg within 40 moves,,2,of 2"),
            std::string::npos);
  for (const RunRow& run : r.runs) {
    ASSERT_TRUE(run.error.empty()) << run.label << ": " << run.error;
    if (run.settings.method == "NLopt") {
      EXPECT_LE(run.result.robot_moves, 150) << run.label;  // the same budget as B's
      EXPECT_EQ(run.result.limit_violations, 0);
      EXPECT_EQ(run.result.moves.size(), static_cast<std::size_t>(run.result.robot_moves));
    }
    if (run.settings.method == "B") {
      EXPECT_LE(run.result.position_error_mm, 1.0) << run.label;
    }
  }
}

/// A gains.yaml with `text` after its `positioning:` line (line 3 on), under build/test_out.
std::string GainsFile(const std::string& name, const std::string& positioning) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out";
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / name, "format: grasp-gains/1\npositioning:\n" + positioning);
  return (dir / name).string();
}

/// Loading `file` is refused with an error naming it at line 3 and `field`.
void ExpectRefusedAtLine3(const std::string& file, const std::string& field) {
  try {
    LoadPositioningSettings(file);
    ADD_FAILURE() << "expected InputError for " << field;
  } catch (const InputError& e) {
    const std::string name = std::filesystem::path(file).filename().string();
    EXPECT_NE(std::string(e.what()).find(name + ":3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Settings, GainsSectionIsReadWithFileAndLineInErrors) {
  const PositioningSettings s =
      LoadPositioningSettings(GainsFile("gains_ok.yaml",
                                        "  centering_gain: 0.6\n  max_moves: 40\n  handoff_tolerance_mm: 10\n"
                                        "  simplex: {method: Si, initial_step_rad: 0.1, max_restarts: 2}\n"));
  EXPECT_EQ(s.method, "Si");
  EXPECT_DOUBLE_EQ(s.centering_gain, 0.6);
  EXPECT_EQ(s.max_moves, 40);
  EXPECT_DOUBLE_EQ(s.handoff_tolerance_mm, 10);
  EXPECT_EQ(s.max_restarts, 2);
  EXPECT_FALSE(s.servo.has_value());  // no servo section: the task's own servo settings
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  centering_gain: 7\n"), "centering_gain");
  // At load, not in every run (each failed with "options: simplex.coefficients.reflection", exit 1);
  // a NaN gain and a simplex that is no mapping were taken in silence.
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  simplex: {method: S, reflection: -1}\n"),
                       "positioning.simplex.reflection: α must be > 0, got -1");
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  simplex: {reflection: 3}\n"),
                       "positioning.simplex.expansion: γ must be > 1 and > α");
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  centering_gain: .nan\n"), "centering_gain");
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  simplex: B\n"),
                       "positioning.simplex: expected a mapping");
  // Taken in silence before: a misspelt key (the default ran), 0 where the range says otherwise
  // (read as "absent"), and a servo value the run refused later with exit 1 and no file.
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  max_movez: 3\n"),
                       "positioning.max_movez: unknown key (expected one of centering_gain, max_moves, "
                       "handoff_tolerance_mm, simplex or servo)");
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  simplex: {method: S, reflexion: 1}\n"),
                       "positioning.simplex.reflexion: unknown key (expected one of method,");
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  max_moves: 0\n"),
                       "positioning.max_moves: must be >= 1");
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  centering_gain: 0\n"),
                       "positioning.centering_gain: must be in (0, 1.5]");
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  servo: {switch_cost_fraction: 7}\n"),
                       "positioning.servo.switch_cost_fraction: must be in (0, 1)");
  ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", "  servo: {gain: 2}\n"),
                       "positioning.servo.gain: must be in (0, 1.5]");
  for (const auto& [text, said] : std::vector<std::pair<std::string, std::string>>{
           {"  simplex: {initial_step_rad: 0}\n", "positioning.simplex.initial_step_rad: must be in (0, 1)"},
           {"  simplex: {initial_step_rad: 5}\n", "positioning.simplex.initial_step_rad: must be in (0, 1)"},
           {"  simplex: {tolerance_fraction: -1}\n",
            "positioning.simplex.tolerance_fraction: must be finite and >= 0"},
           {"  simplex: {max_restarts: -3}\n", "positioning.simplex.max_restarts: must be >= 0"},
           {"  simplex: {restart_fraction: -1}\n",
            "positioning.simplex.restart_fraction: must be finite and >= 0"},
           {"  handoff_tolerance_mm: 0\n", "positioning.handoff_tolerance_mm: must be finite and > 0"}})
    ExpectRefusedAtLine3(GainsFile("gains_bad.yaml", text), said);
}

// An API caller's unknown name says which option and lists the names (the messages began with
// the field twice, "task: task: unknown task …"; the CLI refuses these names earlier, exit 2).
TEST(Settings, UnknownNamesSayWhichOptionOnce) {
  auto what = [](auto parse) {
    try {
      parse();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(
      what([] { ParseTask("center3"); }),
      "options: task: unknown task 'center3' (expected center2, center6, position6, approach5, goals24)");
  EXPECT_EQ(what([] { control::ParseStrategy("Q"); }),
            "options: method: unknown strategy 'Q' (expected S, M, Si, Mi, GN, H, Hi, B, MB, MiB)");
  EXPECT_EQ(
      what([] { control::ParseCostKind("zz"); }),
      "options: cost: unknown cost 'zz' (expected centering, illustrative, ssd, combined, dots, points, "
      "moments)");
  EXPECT_EQ(ParseTask("goals24"), Task::kGoals24);
  EXPECT_EQ(control::ParseCostKind("cmb"), control::CostKind::kCombined);
}

// One rule says which task a task's own cost fits; MakeTask, RunPositioning and the position job
// all use it (they stated it three times, and could drift apart).
TEST(Settings, ATasksOwnCostFitsThatTaskOnly) {
  using control::CostKind;
  EXPECT_EQ(TaskOwnCost(Task::kCenter2), CostKind::kCentering);
  EXPECT_EQ(TaskOwnCost(Task::kCenter6), CostKind::kCentering);
  EXPECT_EQ(TaskOwnCost(Task::kPosition6), CostKind::kDots);
  EXPECT_FALSE(TaskOwnCost(Task::kApproach5).has_value());
  EXPECT_FALSE(TaskOwnCost(Task::kGoals24).has_value());
  EXPECT_TRUE(CostFitsTask(CostKind::kDots, Task::kPosition6));
  EXPECT_FALSE(CostFitsTask(CostKind::kDots, Task::kCenter6));
  EXPECT_FALSE(CostFitsTask(CostKind::kCentering, Task::kApproach5));
  EXPECT_TRUE(CostFitsTask(CostKind::kSsd, Task::kApproach5));
  EXPECT_TRUE(CostFitsTask(CostKind::kMoments, Task::kPosition6));  // an image cost fits every task
  EXPECT_EQ(TasksFittingCost(CostKind::kCentering), "center2 or center6");
  EXPECT_EQ(TasksFittingCost(CostKind::kDots), "position6");
  EXPECT_EQ(TasksFittingCost(CostKind::kSsd), "every task");
  TaskOptions o;
  o.task = Task::kCenter2;
  const TaskSetup s = MakeTask(o);
  EXPECT_EQ(s.cost.kind, CostKind::kCentering);
  PositioningSettings st;
  st.cost = "dots";
  try {
    RunPositioning(s, st);
    ADD_FAILURE() << "the dots cost ran on center2";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "position: cost: the dots cost fits task position6 only, not center2");
  }
}

// One list per name set: every name parses to what it names and back, and a PositionJob refuses
// a name outside its lists with the whole list (its methods are the strategies plus the two
// baselines; it said "unknown strategy 'Q' (expected S, …, MiB)", without NLopt and IBVS).
TEST(Settings, NameListsRoundTripAndAJobRefusesOtherNamesWithTheList) {
  EXPECT_EQ(TaskNames(), (NameList{"center2", "center6", "position6", "approach5", "goals24"}));
  for (const auto& n : TaskNames()) EXPECT_EQ(TaskName(ParseTask(n)), n);
  EXPECT_EQ(TargetNames(), (NameList{"cup", "screw", "four_dots", "teapot"}));
  for (const auto& n : TargetNames()) EXPECT_EQ(TargetName(ParseTargetKind(n)), n);
  EXPECT_THROW(ParseTargetKind("mug"), std::invalid_argument);
  EXPECT_EQ(PositionExperimentNames(), (NameList{"table3.1", "table4.1", "table4.2", "table4.3", "goals24"}));
  NameList methods = control::StrategyNames();
  methods.push_back("NLopt");
  methods.push_back("IBVS");
  EXPECT_EQ(PositionMethodNames(), methods);
  EXPECT_EQ(PositionSpaceNames(), (NameList{"joints", "camera"}));
  const auto out = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "position_job_bad_names";
  std::filesystem::remove_all(out);
  auto refusal = [&](auto edit) {
    PositionJob job;
    job.task = "center2";
    job.out = out;
    edit(job);
    try {
      RunPositionJob(job);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(
      refusal([](PositionJob& j) { j.method = "Q"; }),
      "position: method: unknown method 'Q' (expected S, M, Si, Mi, GN, H, Hi, B, MB, MiB, NLopt, IBVS)");
  EXPECT_EQ(refusal([](PositionJob& j) { j.space = "world"; }),
            "position: space: expected joints or camera, got 'world'");
  EXPECT_EQ(
      refusal([](PositionJob& j) {
        j.task.clear();
        j.experiment = "table4.4";
      }),
      "position: experiment: unknown experiment 'table4.4' (expected table3.1, table4.1, table4.2, table4.3, "
      "goals24)");
  EXPECT_EQ(refusal([](PositionJob& j) { j.target = "mug"; }),
            "position: target: unknown target 'mug' (expected cup, screw, four_dots, teapot)");
  EXPECT_FALSE(std::filesystem::exists(out / "summary.csv"));
}

TEST(Settings, ServoSectionSetsTheBroydenServoAndReachesIt) {
  const PositioningSettings s = LoadPositioningSettings(GainsFile(
      "gains_servo.yaml",
      "  servo: {max_step_rad: 0.1, restarts: 0, stall_steps: 0, reprobe_keeps_last_step: false}\n"));
  ASSERT_TRUE(s.servo.has_value());
  EXPECT_DOUBLE_EQ(s.servo->max_step_rad, 0.1);
  EXPECT_EQ(s.servo->restarts, 0);
  EXPECT_EQ(s.servo->stall_steps, 0);
  EXPECT_FALSE(s.servo->reprobe_keeps_last_step);
  EXPECT_DOUBLE_EQ(s.servo->probe_rad, control::ServoOptions{}.probe_rad);  // the rest keep their defaults
  // It reaches the servo: with a 0.1 rad trust radius (no restarts) a servo move spans at most
  // 0.2 rad (a step taken from the last good point while the robot is still at a failed trial:
  // two radii); with the default 0.25 rad the same run moves further.
  TaskOptions o;
  o.task = Task::kApproach5;
  o.target = "four_dots";
  const TaskSetup setup = MakeTask(o);
  const auto largest_servo_move = [&](const PositioningSettings& st) {
    const PositioningResult r = RunPositioning(setup, st);
    double largest = 0;
    for (std::size_t k = 1; k < r.moves.size(); ++k)
      if (r.moves[k].kind == "servo") largest = std::max(largest, (r.moves[k].joints - r.moves[k - 1].joints).norm());
    return largest;
  };
  PositioningSettings st = s;
  st.method = "B";
  st.max_moves = 30;
  const double small = largest_servo_move(st);
  st.servo.reset();
  const double by_default = largest_servo_move(st);
  EXPECT_GT(small, 0.05);
  EXPECT_LE(small, 0.2 + 1e-9);
  EXPECT_GT(by_default, 0.2) << "small " << small;
  for (const char* bad : {"  servo: {max_step_rad: 0}\n", "  servo: {restarts: -1}\n",
                          "  servo: {max_stepp_rad: 0.1}\n", "  servo: {reprobe_keeps_last_step: maybe}\n"})
    ExpectRefusedAtLine3(GainsFile("gains_servo_bad.yaml", bad), "positioning.servo.");
}

}  // namespace
}  // namespace graspkit::world
