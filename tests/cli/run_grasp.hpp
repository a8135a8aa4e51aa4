// Runs the real `grasp` binary for the golden CLI tests, and reads what it wrote.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace graspkit::test {

/// Runs `grasp ARGS` (from folder `cwd` when given, so messages show the relative paths a user
/// would type) and returns what it printed on stdout and stderr; *rc gets the exit code.
/// `stderr_only`: what it printed on stderr alone (stdout dropped).
inline std::string RunGrasp(const std::string& args, int* rc, const std::string& cwd = "",
                            bool stderr_only = false) {
  std::string cmd = cwd.empty() ? std::string() : "cd '" + cwd + "' && ";
  cmd += std::string("'") + GRASPKIT_GRASP_EXE + "' " + args + (stderr_only ? " 2>&1 1>/dev/null" : " 2>&1");
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int st = p ? pclose(p) : -1;
  *rc = st >= 0 && WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

/// The whole file as bytes ("" if it cannot be read).
inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace graspkit::test
