// Golden CLI tests of `grasp tune`: the real binary on small scenario sets, one with a scenario the
// default RK4 step cannot follow (a 5 kHz gauge filter, λ = −2π·5 kHz, stable only for h < 89 µs),
// one with a scenario no gains can simulate.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "run_grasp.hpp"
#include "usage_errors.hpp"

namespace {

// Runs `grasp tune` (budget 21, no held-out set) on the scenario list `entries` in a fresh folder
// `name` under the temp directory; returns what it printed, *rc the exit code.
std::string TuneOn(const std::string& name, const std::string& entries, int* rc) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scenarios.yaml") << "format: grasp-scenarios/1\nscenarios:\n" << entries;
  return graspkit::test::RunGrasp("tune --scenarios " + (dir / "scenarios.yaml").string() +
                                      " --budget 21 --holdout 0 --jobs 2 --out " +
                                      (dir / "gains.yaml").string(),
                                  rc);
}

using graspkit::test::Slurp;

TEST(TuneCli, ReducesTheRk4StepForAStiffScenarioAndSaysSo) {
  int rc = -1;
  const std::string out = TuneOn("graspkit_cli_tune",
                                 "  - {name: fast-gauge, sensors: {gauge_lowpass_hz: 5000}}\n"
                                 "  - {name: plain}\n",
                                 &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("tuning set: RK4 step 0.2 ms diverged on scenario fast-gauge where CVODE BDF does not; "
                     "tuned with 0.05 ms\n"),
            std::string::npos)
      << out;
  const std::string gains =
      Slurp(std::filesystem::temp_directory_path() / "graspkit_cli_tune" / "gains.yaml");
  EXPECT_NE(gains.find("rk4_step_s: 5e-05"), std::string::npos) << gains;
  // FORMATS.md's provenance.created: when the gains were written, UTC to the second.
  const auto c = gains.find("  created: ");
  ASSERT_NE(c, std::string::npos) << gains;
  const std::string stamp = gains.substr(c + 11, 20);
  EXPECT_EQ(stamp.size(), 20u);
  EXPECT_EQ(stamp.substr(0, 2), "20");
  EXPECT_EQ(stamp[4], '-');
  EXPECT_EQ(stamp[10], 'T');
  EXPECT_EQ(stamp[19], 'Z');
}

// A scenario that fails for any gains is named, with what the failure is blamed on; the tune still
// writes its gains (exit 0): the other scenarios were tuned.
TEST(TuneCli, NamesAScenarioTheTunedGainsFailOn) {
  int rc = -1;
  const std::string out = TuneOn("graspkit_cli_tune_feather",
                                 "  - {name: plain}\n"
                                 "  - {name: feather, object: {mass_g: 1.0e-200}}\n",
                                 &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("tuning set: the tuned gains fail on scenario feather: RK4 state became non-finite"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("this scenario is out of the simulator's reach, check it for an extreme value\n"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("scenario plain:"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::temp_directory_path() / "graspkit_cli_tune_feather" /
                                      "gains.yaml"));
}

// A generated set's largest offset outside [0, 245] mm is a usage error naming the option (a
// negative one used to be taken as its absolute value); a bad entry of a tuning set names its line.
TEST(TuneCli, RefusesASetItCannotDraw) {
  const auto out = std::filesystem::temp_directory_path() / "graspkit_cli_tune_bad" / "gains.yaml";
  int rc = -1;
  std::string said = graspkit::test::RunGrasp("tune --max-offset -5 --out " + out.string(), &rc);
  EXPECT_EQ(rc, 2) << said;
  EXPECT_EQ(said, "grasp: --max-offset: Value -5 not in [0, 245] (grasp tune --help lists the options)\n");
  // So are a NaN offset (it was blamed on the first generated scenario, then on the set's options
  // with exit 3), a negative seed (it wrapped to 2^64 - 1), a budget below the complex's 2n + 1
  // vertices and negative jobs (both exit 3 with the library's field names).
  graspkit::test::ExpectUsageErrors(
      "tune",
      {
          {"--max-offset nan", "--max-offset: Value nan is not a finite number"},
          {"--seed -1", "--seed: Value -1 is below 0"},
          {"--budget 20", "--budget: Value 20 is below 21"},
          {"--jobs -1", "--jobs: Value -1 is below 0"},
      },
      "--out " + out.string());
  EXPECT_FALSE(std::filesystem::exists(out));
  said = TuneOn("graspkit_cli_tune_badset", "  - {name: plain}\n  - name: heavy\n    object: {mass_g: -1}\n",
                &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_NE(said.find("scenarios.yaml:5: object.mass_g: must be finite and > 0, got -1\n"), std::string::npos)
      << said;
  // A starting file whose positioning section `position` would refuse is refused before the
  // tuning (it was copied into the tuned gains.yaml, exit 0).
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_cli_tune_badpos";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "start.yaml")
      << "format: grasp-gains/1\npositioning:\n  servo: {switch_cost_fraction: 7}\n";
  said = graspkit::test::RunGrasp("tune --gains start.yaml --budget 21 --out tuned.yaml", &rc, dir.string());
  EXPECT_EQ(rc, 3) << said;
  EXPECT_EQ(said, "grasp: start.yaml:3: positioning.servo.switch_cost_fraction: must be in (0, 1)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "tuned.yaml"));
  std::filesystem::remove_all(dir);
}

// Options that could not be used were taken without a word: --count and --max-offset with
// --scenarios (the generated set is not drawn), and --human naming a folder without
// first_force.csv (the thesis's 0.16 N was used) — a study folder above all.
TEST(TuneCli, OptionsItCannotUseAreRefused) {
  const std::string data = std::string(GRASPKIT_SOURCE_DIR) + "/datasets";
  const std::string sc = std::string(GRASPKIT_SOURCE_DIR) + "/control/defaults/scenarios.yaml";
  const auto out = std::filesystem::temp_directory_path() / "graspkit_cli_tune_unused" / "gains.yaml";
  graspkit::test::ExpectUsageErrors("tune --scenarios " + sc,
                                    {{"--count 3", "--scenarios excludes --count"},
                                     {"--max-offset 5", "--scenarios excludes --max-offset"}},
                                    "--out " + out.string());
  int rc = -1;
  std::string said =
      graspkit::test::RunGrasp("tune --human " + data + "/contact_force --out " + out.string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_EQ(said,
            "grasp: " + data +
                "/contact_force: --human: is a study folder; give the results folder `grasp analyze` wrote "
                "from it (it holds first_force.csv)\n");
  said = graspkit::test::RunGrasp("tune --human " + data + " --out " + out.string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_EQ(said,
            "grasp: " + data +
                ": --human: no first_force.csv here; expected an analysis results folder (`grasp analyze "
                "--out`)\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  // A first_force.csv whose force is no first-contact force names its line (1e300 N became the
  // threshold; a negative mean the thesis's 0.16 N, the folder blamed for having none).
  const auto human = out.parent_path() / "human";
  std::filesystem::create_directories(human);
  for (const auto& [mean, line] : std::vector<std::pair<std::string, std::string>>{
           {"1e300", ":3: mean_N: must be in (0, 20] N for a first-contact force, got 1e+300\n"},
           {"-0.1", ":3: mean_N: must be in (0, 20] N for a first-contact force, got -0.1\n"}}) {
    std::ofstream(human / "first_force.csv")
        << "subject,finger,mean_N,sd_N,n\nS1,index,0.1,0.01,3\nS1,thumb," << mean << ",0.01,2\n";
    said = graspkit::test::RunGrasp("tune --human " + human.string() + " --out " + out.string(), &rc);
    EXPECT_EQ(rc, 3) << said;
    EXPECT_EQ(said, "grasp: " + (human / "first_force.csv").string() + line);
  }
  std::ofstream(human / "first_force.csv") << "subject,finger,mean_N,sd_N,n\nS1,pinky,0.1,0.01,3\n";
  said = graspkit::test::RunGrasp("tune --human " + human.string() + " --out " + out.string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_EQ(said, "grasp: " + (human / "first_force.csv").string() +
                      ":2: finger: expected index or thumb, got 'pinky'\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(out.parent_path());
}

}  // namespace
