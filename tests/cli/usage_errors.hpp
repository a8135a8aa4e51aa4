// Golden check shared by the CLI tests: each option value outside its range is a usage error
// (exit 2) whose first line names the option and its bounds.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "run_grasp.hpp"

namespace graspkit::test {

/// For each {option, line}: `grasp BEFORE OPTION AFTER` (run from `cwd` when given) exits 2 and
/// prints one line, "grasp: <line> (grasp CMD --help lists the options)".
inline void ExpectUsageErrors(const std::string& before,
                              const std::vector<std::pair<std::string, std::string>>& cases,
                              const std::string& after, const std::string& cwd = "") {
  for (const auto& [option, line] : cases) {
    int rc = -1;
    const std::string said = RunGrasp(before + " " + option + " " + after, &rc, cwd);
    EXPECT_EQ(rc, 2) << option << ": " << said;
    EXPECT_EQ(said.rfind("grasp: " + line + " (grasp ", 0), 0u) << option << ": " << said;
    EXPECT_EQ(said.find('\n'), said.size() - 1) << option << ": one line, not " << said;
  }
}

}  // namespace graspkit::test
