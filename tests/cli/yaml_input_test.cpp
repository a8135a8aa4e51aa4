// A YAML input that is not a mapping (a scalar, a list) is refused in one line naming the file, by
// every option that reads one: `simulate --scenario` and `position --gains` said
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

}  // namespace
