// `grasp position` golden tests: the default method is B (as gains.yaml and control::Gains), the
// help says so, the NLopt baseline is a --method, and a bad method is an input error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_grasp.hpp"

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
  EXPECT_NE(summary.find("approach5_B_start1,approach5,B,"), std::string::npos) << summary;
  EXPECT_TRUE(std::filesystem::exists(dir / "runs" / "approach5_B_start1.csv"));
}

TEST(PositionCli, HelpStatesTheDefaultMethod) {
  int rc = -1;
  const std::string out = RunGrasp("position --help", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("else B"), std::string::npos) << out;
  EXPECT_NE(out.find("NLopt"), std::string::npos) << out;
}

TEST(PositionCli, NloptBaselineRunsAndABadMethodIsAnInputError) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_position_nlopt";
  std::filesystem::remove_all(dir);
  int rc = -1;
  const std::string out =
      RunGrasp("position --task approach5 --target four_dots --start 3 --method NLopt --max-moves 30 --out '" + dir.string() + "'", &rc);
  EXPECT_EQ(rc, 1) << out;  // Nelder–Mead does not get there in 30 moves: a failed run, not an error
  EXPECT_NE(Slurp(dir / "summary.csv").find("approach5_NLopt_start3,approach5,NLopt,"), std::string::npos);
  RunGrasp("position --task approach5 --method Q --out '" + dir.string() + "'", &rc);
  EXPECT_EQ(rc, 3);
}

}  // namespace
