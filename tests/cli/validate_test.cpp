// Golden tests: the real `grasp validate` on the shipped good and bad studies (exit codes and the
// exact text), and on the real fda-pinch recordings when ../shared is present.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "run_grasp.hpp"

namespace {

// Runs grasp from the source dir so paths in messages are the relative ones a user would type.
std::string RunGrasp(const std::string& args, int* rc) { return graspkit::test::RunGrasp(args, rc, GRASPKIT_SOURCE_DIR); }

TEST(GraspValidate, GoodStudyPrintsOneSummaryLineAndExitsZero) {
  int rc = -1;
  const std::string out = RunGrasp("validate tests/data/good/tiny", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(out, "tests/data/good/tiny: ok: 2 trials (2 force logs, 1 markers.csv, 1 leds.csv, 0 videos)\n");
}

TEST(GraspValidate, BadStudyListsEveryProblemAndExitsThree) {
  int rc = -1;
  const std::string out = RunGrasp("validate tests/data/bad/studies/many_problems", &rc);
  EXPECT_EQ(rc, 3);
  const std::string d = "tests/data/bad/studies/many_problems/";
  EXPECT_EQ(out,
            d + "t01/forces.csv:5:1: t_s: expected a number, got '0.03x'\n" +
            d + "t02/forces.csv:3: t_s: sample rate is 100 Hz (median spacing 0.01 s); study.yaml forces.rate_hz is 200 Hz (more than 1 % apart)\n" +
            d + "t02/markers.csv:3:11: row has 5 cells; the header has 6\n" +
            d + "t03/trial.yaml:2: subject: expected a text value\n" +
            d + "t03/forces.csv:3: t_s: sample rate is 100 Hz (median spacing 0.01 s); study.yaml forces.rate_hz is 200 Hz (more than 1 % apart)\n" +
            "tests/data/bad/studies/many_problems: 5 problems\n");
}

TEST(GraspValidate, HostileYamlAndPathEscapesAreInputErrors) {
  int rc = -1;
  std::string out = RunGrasp("validate tests/data/bad/studies/alias_bomb", &rc);
  EXPECT_EQ(rc, 3);
  EXPECT_NE(out.find("study.yaml: YAML document has 390 aliases, over the limit of 256 (alias bombs are refused)\n"),
            std::string::npos) << out;
  out = RunGrasp("validate tests/data/bad/studies/path_escape", &rc);
  EXPECT_EQ(rc, 3);
  EXPECT_NE(out.find("t01/trial.yaml:3: files.forces: path '../../../secret.csv' escapes its folder"), std::string::npos) << out;
  out = RunGrasp("validate tests/data/bad/studies/deep_nesting", &rc);
  EXPECT_EQ(rc, 3);
  EXPECT_NE(out.find("study.yaml:7: YAML nesting deeper than 64 levels is refused"), std::string::npos) << out;
}

TEST(GraspValidate, BadStudiesOfEachKindExitThree) {
  // A sample of kinds (syntax, missing file, data file, cross-field); the library test checks all.
  for (const char* name : {"yaml_syntax", "no_study_yaml", "forces_missing_column", "scale_unknown_marker"}) {
    int rc = -1;
    const std::string out = RunGrasp(std::string("validate tests/data/bad/studies/") + name, &rc);
    EXPECT_EQ(rc, 3) << name << "\n" << out;
    EXPECT_NE(out.find(std::string("tests/data/bad/studies/") + name + ": 1 problem\n"), std::string::npos) << out;
  }
}

TEST(GraspValidate, MissingFolderAndUsage) {
  int rc = -1;
  EXPECT_NE(RunGrasp("validate no/such/study", &rc)
                .find("no/such/study: folder not found (expected a study folder holding study.yaml)"),
            std::string::npos);
  EXPECT_EQ(rc, 3);
  EXPECT_NE(RunGrasp("validate README.md", &rc)
                .find("README.md: not a study folder (expected a folder holding study.yaml)"),
            std::string::npos);
  EXPECT_EQ(rc, 3);
  RunGrasp("validate", &rc);
  EXPECT_EQ(rc, 2);
}

// A study path that is a link loop is said to be one, by validate and by analyze (analyze said its
// --out folder was "inside the study folder": the loop resolved to "", a prefix of every path).
TEST(GraspValidate, AStudyThatIsALinkLoopIsSaidToBeOne) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("cli_validate_loop_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  std::filesystem::create_directory_symlink(d / "b", d / "a");
  std::filesystem::create_directory_symlink(d / "a", d / "b");
  const std::string loop = (d / "a").string() + ": cannot be read: a broken link or a link loop";
  for (const std::string cmd : {"validate ", "analyze "}) {
    int rc = -1;
    std::string args = cmd + (d / "a").string();
    if (cmd == "analyze ") args += " --out " + (d / "out").string();
    const std::string out = RunGrasp(args, &rc);
    EXPECT_EQ(rc, 3) << out;
    EXPECT_NE(out.find(loop), std::string::npos) << out;
    EXPECT_EQ(out.find("--out"), std::string::npos) << out;
  }
  EXPECT_FALSE(std::filesystem::exists(d / "out"));
  std::filesystem::remove_all(d);
}

TEST(GraspValidate, RealFdaPinch) {
  if (!std::filesystem::exists(std::string(GRASPKIT_SOURCE_DIR) + "/../shared/real/fda-pinch")) GTEST_SKIP() << "no ../shared";
  int rc = -1;
  const std::string out = RunGrasp("validate ../shared/real/fda-pinch", &rc);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_EQ(out, "../shared/real/fda-pinch: ok: 20 trials (20 force logs, 0 markers.csv, 0 leds.csv, 0 videos)\n");
}

}  // namespace
