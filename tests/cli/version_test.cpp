#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {
std::string RunGrasp(const std::string& args, int* rc) {
  std::string cmd = std::string(GRASPKIT_GRASP_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int st = pclose(p);
  *rc = WEXITSTATUS(st);
  return out;
}
}  // namespace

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
