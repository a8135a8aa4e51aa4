// Golden CLI test of `grasp tune`: the real binary on a scenario set with one scenario the
// default RK4 step cannot follow (a 5 kHz gauge filter, λ = −2π·5 kHz, stable only for h < 89 µs).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_grasp.hpp"

namespace {

TEST(TuneCli, ReducesTheRk4StepForAStiffScenarioAndSaysSo) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_cli_tune";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scenarios.yaml") << "format: grasp-scenarios/1\nscenarios:\n"
                                           "  - {name: fast-gauge, sensors: {gauge_lowpass_hz: 5000}}\n"
                                           "  - {name: plain}\n";
  int rc = -1;
  const std::string out =
      graspkit::test::RunGrasp("tune --scenarios " + (dir / "scenarios.yaml").string() +
                                   " --budget 21 --holdout 0 --jobs 2 --out " + (dir / "gains.yaml").string(),
                               &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("tuning set: RK4 step 0.2 ms diverged on scenario fast-gauge where CVODE BDF does not; "
                     "tuned with 0.05 ms\n"),
            std::string::npos)
      << out;
  std::ifstream in(dir / "gains.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("rk4_step_s: 5e-05"), std::string::npos) << ss.str();
}

// A scenario that fails for any gains is named, with what the failure is blamed on; the tune still
// writes its gains (exit 0): the other scenarios were tuned.
TEST(TuneCli, NamesAScenarioTheTunedGainsFailOn) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_cli_tune_feather";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scenarios.yaml") << "format: grasp-scenarios/1\nscenarios:\n"
                                           "  - {name: plain}\n"
                                           "  - {name: feather, object: {mass_g: 1.0e-200}}\n";
  int rc = -1;
  const std::string out =
      graspkit::test::RunGrasp("tune --scenarios " + (dir / "scenarios.yaml").string() +
                                   " --budget 21 --holdout 0 --jobs 2 --out " + (dir / "gains.yaml").string(),
                               &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("tuning set: the tuned gains fail on scenario feather: RK4 state became non-finite"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("this scenario is out of the simulator's reach, check it for an extreme value\n"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("scenario plain:"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "gains.yaml"));
}

}  // namespace
