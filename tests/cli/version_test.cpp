#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "run_grasp.hpp"
#include <sys/wait.h>

using graspkit::test::RunGrasp;

TEST(GraspCli, VersionNamesLibraries) {
  int rc = -1;
  const std::string out = RunGrasp("--version", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("grasp 0.1.0"), std::string::npos) << out;
  EXPECT_NE(out.find("Ceres"), std::string::npos) << out;
  EXPECT_NE(out.find("SUNDIALS"), std::string::npos) << out;
}

TEST(GraspCli, UnknownOptionIsUsageError) {
  int rc = -1;
  RunGrasp("--no-such-flag", &rc);
  EXPECT_EQ(rc, 2);
}

// The hash is read at build time: it is the checkout's HEAD (plus "-dirty" with local changes),
// not the one of whenever CMake was configured.
TEST(GraspCli, VersionNamesTheBuiltCommit) {
  const std::string cmd =
      std::string("git -C '") + GRASPKIT_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 64> buf{};
  std::string head = p && fgets(buf.data(), buf.size(), p) ? buf.data() : "";
  if (p) pclose(p);
  if (!head.empty() && head.back() == '\n') head.pop_back();
  if (head.size() != 12) GTEST_SKIP() << "not a git checkout";
  int rc = -1;
  const std::string out = RunGrasp("--version", &rc);
  EXPECT_EQ(rc, 0);
  const bool named = out.find("(git " + head + ")") != std::string::npos ||
                     out.find("(git " + head + "-dirty)") != std::string::npos;
  EXPECT_TRUE(named) << out << " vs HEAD " << head;
}

// Every subcommand `grasp --help` lists has a help page (exit 0) that renders each flag as a
// plain switch: a negated CLI11 flag ("!--no-video") printed its default as "--no-video{false}".
TEST(GraspCli, EverySubcommandHelpIsClean) {
  int rc = -1;
  const std::string top = RunGrasp("--help", &rc);
  ASSERT_EQ(rc, 0);
  const auto at = top.find("Subcommands:");
  ASSERT_NE(at, std::string::npos) << top;
  std::vector<std::string> names;
  std::istringstream lines(top.substr(at));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name;
    if (words >> name) names.push_back(name);
  }
  EXPECT_GE(names.size(), 12u) << top;
  for (const auto& name : names) {
    const std::string help = RunGrasp(name + " --help", &rc);
    EXPECT_EQ(rc, 0) << name;
    EXPECT_NE(help.find("Usage:"), std::string::npos) << name << ": " << help;
    EXPECT_EQ(help.find("{false}"), std::string::npos) << name << ": " << help;
    EXPECT_EQ(help.find("{true}"), std::string::npos) << name << ": " << help;
  }
}
