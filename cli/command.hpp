#pragma once
// Subcommand registration: each cli/cmd_<name>.cpp defines `setup_<name>(CLI::App&)` (which
// adds the subcommand, binds its options into a struct and sets a callback that calls one library
// function) and registers it with GRASP_COMMAND(setup_<name>). main() calls them all, sorted by
// name, so adding a subcommand never touches main.cpp.
//
// Exit codes (README): 0 ok, 1 some trials failed, 2 usage error, 3 input error.
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace graspkit::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitTrialsFailed = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInput = 3;

using SetupFn = void (*)(CLI::App&);

struct Registration {
  Registration(const char* name, SetupFn fn);
};
std::vector<std::pair<std::string, SetupFn>>& Registry();

/// A subcommand callback reports its exit code here (the largest code set wins).
void SetExitCode(int code);
int ExitCode();

}  // namespace graspkit::cli

#define GRASP_COMMAND(name, fn) static ::graspkit::cli::Registration grasp_registration_##name(#name, fn)
