// `grasp position` golden tests: the default method is B (as gains.yaml and control::Gains), the
// help says so, the NLopt baseline is a --method, and a bad method, task or experiment is a usage
// error naming the option and the names it takes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "run_grasp.hpp"
#include "usage_errors.hpp"

using graspkit::test::RunGrasp;

namespace {

using graspkit::test::Slurp;

TEST(PositionCli, DefaultMethodIsBAndMeetsTheTargetOnTheFourDots) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_position_default";
  std::filesystem::remove_all(dir);
  int rc = -1;
  const std::string out = RunGrasp("position --task approach5 --target four_dots --start 1 --out '" + dir.string() + "'", &rc);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("approach5_B_start1"), std::string::npos) << out;
  const std::string summary = Slurp(dir / "summary.csv");
  // The cost and target the run used, defaults resolved (they were written as "default").
  EXPECT_NE(summary.find("approach5_B_start1,approach5,B,points,four_dots,joints,1,ok,"), std::string::npos)
      << summary;
  EXPECT_TRUE(std::filesystem::exists(dir / "runs" / "approach5_B_start1.csv"));
}

// A run that misses the goal says how its search ended, without reading as converged ("not
// converged: eq. 3.10: cost spread 48.5 <= 64.9") or as a contradiction ("not converged: running;
// then servo: move budget" when MiB's simplex had used its share of the budget).
TEST(PositionCli, AMissedGoalSaysHowTheSearchEnded) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_position_missed";
  std::filesystem::remove_all(dir);
  int rc = -1;
  std::string out =
      RunGrasp("position --task center2 --method S --max-moves 3 --out '" + dir.string() + "'", &rc);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(Slurp(dir / "summary.csv")
                .find(",missed the goal; the search ended: used the budget of 3 robot moves,"),
            std::string::npos)
      << Slurp(dir / "summary.csv");
  out = RunGrasp("position --task goals24 --method MiB --start 1 --max-moves 40 --out '" + dir.string() + "'",
                 &rc);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(
      Slurp(dir / "summary.csv")
          .find(",missed the goal; the search ended: simplex: its share of the move budget (24 moves); then "
                "servo: "),
      std::string::npos)
      << Slurp(dir / "summary.csv");
  std::filesystem::remove_all(dir);
}

TEST(PositionCli, HelpStatesTheDefaultMethod) {
  int rc = -1;
  const std::string out = RunGrasp("position --help", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("else B"), std::string::npos) << out;
  EXPECT_NE(out.find("NLopt"), std::string::npos) << out;
}

TEST(PositionCli, NloptBaselineRunsAndABadMethodIsAUsageError) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_position_nlopt";
  std::filesystem::remove_all(dir);
  int rc = -1;
  const std::string out =
      RunGrasp("position --task approach5 --target four_dots --start 3 --method NLopt --max-moves 30 --out '" + dir.string() + "'", &rc);
  EXPECT_EQ(rc, 1) << out;  // Nelder–Mead does not get there in 30 moves: a failed run, not an error
  EXPECT_NE(Slurp(dir / "summary.csv").find("approach5_NLopt_start3,approach5,NLopt,"), std::string::npos);
  // Exit 2 like every other option value outside its set (it was exit 3, "method: method: unknown
  // strategy 'Q' (expected S, …, MiB)", without NLopt and IBVS); nothing is written.
  const auto bad = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_position_bad";
  std::filesystem::remove_all(bad);
  graspkit::test::ExpectUsageErrors(
      "position",
      {
          {"--task approach5 --method Q", "--method: Q not in {S,M,Si,Mi,GN,H,Hi,B,MB,MiB,NLopt,IBVS}"},
          {"--task approach6", "--task: approach6 not in {center2,center6,position6,approach5,goals24}"},
          {"--experiment table4.4",
           "--experiment: table4.4 not in {table3.1,table4.1,table4.2,table4.3,goals24}"},
          {"--task center2 --space world", "--space: world not in {joints,camera}"},
          {"--task center2 --seed -1", "--seed: Value -1 is below 0"},
          // These two were exit 3 ("cost: cost: unknown cost 'zz' …", "position: target: …").
          {"--task center2 --cost zz",
           "--cost: zz not in {centering,illustrative,ill,ssd,combined,cmb,dots,points,moments}"},
          {"--task center2 --target mug", "--target: mug not in {cup,screw,four_dots,teapot}"},
          {"--task goals24 --start 0", "--start: Value 0 not in range 1 to 24"},
      },
      "--out \'" + bad.string() + "\'");
  EXPECT_FALSE(std::filesystem::exists(bad));
  // A start the option allows but the task has not (center2 has Table 4.3's four) is refused with
  // the task's range, before anything runs.
  rc = -1;
  const std::string said = RunGrasp("position --task center2 --start 7 --out '" + bad.string() + "'", &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_NE(said.find("position: start: start 7 is not in 1..4 for task center2 (Table 4.3's starts)\n"),
            std::string::npos)
      << said;
  EXPECT_FALSE(std::filesystem::exists(bad));
  // Options the run would not use were ignored silently; they contradict the run (exit 3).
  for (const auto& [args, line] : std::vector<std::pair<std::string, std::string>>{
           {"--experiment table4.3 --start 2",
            "position: start: applies to --task runs; experiment table4.3 runs its own starts"},
           {"--task approach5 --runs 3",
            "position: runs: repeats the runs of experiment table4.1 or table4.2 only (a --task runs each "
            "start once)"},
           {"--experiment goals24 --runs 2",
            "position: runs: repeats the runs of experiment table4.1 or table4.2 only, not goals24"},
           // A task's own cost on another task failed every run (exit 1, "0/1 runs succeeded").
           {"--task center2 --cost dots",
            "position: cost: the dots cost fits task position6 only, not center2"},
           {"--task approach5 --cost centering",
            "position: cost: the centering cost fits task center2 or center6 only, not approach5"},
           // ViSP's IBVS on a task or target without the four dots failed every run, too.
           {"--task center2 --method IBVS",
            "position: method: the ViSP IBVS baseline runs task approach5 on target four_dots only, not "
            "center2 on cup (the task's default target)"},
           {"--task approach5 --target screw --method IBVS",
            "position: method: the ViSP IBVS baseline runs task approach5 on target four_dots only, not "
            "approach5 on screw"},
       }) {
    const std::string s = RunGrasp("position " + args + " --out '" + bad.string() + "'", &rc);
    EXPECT_EQ(rc, 3) << args << ": " << s;
    EXPECT_NE(s.find(line + "\n"), std::string::npos) << args << ": " << s;
  }
  EXPECT_FALSE(std::filesystem::exists(bad));
}

// The help text and the choice check come from the parser's own list (--cost's help once listed
// 5 of the 7 costs and neither short form).
TEST(PositionCli, HelpListsEveryNameTheOptionsAccept) {
  int rc = -1;
  const std::string help = RunGrasp("position --help", &rc);
  EXPECT_EQ(rc, 0) << help;
  for (const std::string line : {
           "centering | illustrative | ill | ssd | combined | cmb | dots | points | moments",
           "--cost TEXT:{centering,illustrative,ill,ssd,combined,cmb,dots,points,moments}",
           "S | M | Si | Mi | GN | H | Hi | B | MB | MiB | NLopt | IBVS",
           "center2 | center6 | position6 | approach5 | goals24",
           "table3.1 | table4.1 | table4.2 | table4.3 | goals24",
           "cup | screw | four_dots | teapot",
           "joints | camera",
       })
    EXPECT_NE(help.find(line), std::string::npos) << line << "\n" << help;
}

// A folder positioned into again holds the new job's files only: a --start 1 job, then a
// --start 2 job, left runs/center2_B_start1.csv beside the second summary.csv (and an
// experiment's table beside a task's summary).
TEST(PositionCli, PositioningAgainIntoAFolderLeavesNothingOfTheEarlierJob) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_position_again";
  std::filesystem::remove_all(dir);
  int rc = -1;
  std::string said = RunGrasp("position --experiment table3.1 --quick --out '" + dir.string() + "'", &rc);
  ASSERT_TRUE(std::filesystem::exists(dir / "table3.1.csv")) << said;
  said = RunGrasp("position --task center2 --start 2 --out '" + dir.string() + "'", &rc);
  EXPECT_EQ(rc, 0) << said;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(std::filesystem::relative(e.path(), dir).string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"cost_per_move.png", "cost_per_move.svg",
                                             "runs/center2_B_start2.csv", "summary.csv"}));
  std::filesystem::remove_all(dir);
}

}  // namespace
