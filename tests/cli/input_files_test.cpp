// Input files named on the command line. A YAML input that is not a mapping (a scalar, a list) is refused in
// one line naming the file, by every option that reads one: `simulate --scenario` and `position --gains` said
// "grasp: error: yaml-cpp: error at line 1, column 1: operator[] call on a scalar (key: "format")".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "run_grasp.hpp"

namespace {

using graspkit::test::RunGrasp;

TEST(YamlInputCli, AFileThatIsNotAMappingIsOneLineNamingIt) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_yaml_not_a_map";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "text.yaml") << "just text\n"; }
  { std::ofstream(dir / "list.yaml") << "- format: grasp-gains/1\n"; }
  { std::ofstream(dir / "pos.yaml") << "format: grasp-gains/1\npositioning: 5\n"; }
  const std::string data = std::string(GRASPKIT_SOURCE_DIR) + "/datasets";
  const std::string chirp = "'" + data + "/gripper/chirp.csv'";
  for (const auto& [args, line] : std::vector<std::pair<std::string, std::string>>{
           {"simulate --scenario text.yaml --out s", "grasp: text.yaml: expected a grasp-scenario/1 mapping"},
           {"simulate --scenario list.yaml --out s", "grasp: list.yaml: expected a grasp-scenario/1 mapping"},
           {"simulate --gains text.yaml --out s", "grasp: text.yaml: expected a grasp-gains/1 mapping"},
           {"simulate --model text.yaml --out s",
            "grasp: text.yaml:1: format: expected a mapping containing 'format'"},
           {"simulate --sweep list.yaml --out s",
            "grasp: list.yaml:1: format: expected a mapping containing 'format'"},
           {"position --task center2 --gains text.yaml --out p",
            "grasp: text.yaml: expected a grasp-gains/1 mapping"},
           {"position --task center2 --gains pos.yaml --out p",
            "grasp: pos.yaml:2: positioning: expected a mapping"},
           {"tune --scenarios text.yaml --out g.yaml",
            "grasp: text.yaml:1: format: expected a mapping containing 'format'"},
           {"identify " + chirp + " --prior list.yaml --out m.yaml",
            "grasp: list.yaml:1: format: expected a mapping containing 'format'"},
       }) {
    int rc = -1;
    const std::string said = RunGrasp(args, &rc, dir.string());
    EXPECT_EQ(rc, 3) << args << ": " << said;
    EXPECT_EQ(said, line + "\n") << args;
    for (const char* out : {"s", "p", "g.yaml", "m.yaml"})
      EXPECT_FALSE(std::filesystem::exists(dir / out)) << args;
  }
  std::filesystem::remove_all(dir);
}

// A missing input file or folder is an input error (exit 3) in every command, one line naming the
// path and the option: CLI11's ExistingFile made it exit 2 in identify, simulate, tune, merge,
// report, position and demo while validate, analyze and track said exit 3.
TEST(YamlInputCli, AMissingInputIsAnInputErrorNamingPathAndOption) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_missing_input";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "afolder");
  { std::ofstream(dir / "afile") << "x\n"; }
  for (const auto& [args, line] : std::vector<std::pair<std::string, std::string>>{
           {"identify nosuch.csv --out m.yaml",
            "grasp: nosuch.csv: logs: file not found or not a regular file"},
           {"simulate --scenario nosuch.yaml --out s",
            "grasp: nosuch.yaml: --scenario: file not found or not a regular file"},
           {"simulate --model afolder --out s", "grasp: afolder: --model: is a folder; expected a file"},
           {"tune --human nosuch --out g.yaml", "grasp: nosuch: --human: folder not found"},
           {"tune --gains nosuch.yaml --out g.yaml",
            "grasp: nosuch.yaml: --gains: file not found or not a regular file"},
           {"merge nosuch --out m", "grasp: nosuch: SHARD_DIR: folder not found"},
           {"report nosuch", "grasp: nosuch: RESULTS_DIR: folder not found"},
           {"report afile", "grasp: afile: RESULTS_DIR: is not a folder"},
           {"position --task center2 --gains nosuch.yaml --out p",
            "grasp: nosuch.yaml: --gains: file not found or not a regular file"},
           {"demo --data nosuch --out d", "grasp: nosuch: --data: folder not found"},
       }) {
    int rc = -1;
    const std::string said = RunGrasp(args, &rc, dir.string());
    EXPECT_EQ(rc, 3) << args << ": " << said;
    EXPECT_EQ(said, line + "\n") << args;
    for (const char* out : {"s", "p", "d", "m", "g.yaml", "m.yaml"})
      EXPECT_FALSE(std::filesystem::exists(dir / out)) << args;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
