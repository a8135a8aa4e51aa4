#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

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
