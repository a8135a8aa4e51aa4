// grasp — parse, run, print. Errors are caught once here and printed as one line.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "command.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/version.hpp"

namespace graspkit::cli {

std::vector<std::pair<std::string, SetupFn>>& Registry() {
  static std::vector<std::pair<std::string, SetupFn>> r;
  return r;
}
Registration::Registration(const char* name, SetupFn fn) { Registry().emplace_back(name, fn); }

namespace {
int g_exit = kExitOk;
}
void SetExitCode(int code) { g_exit = std::max(g_exit, code); }
int ExitCode() { return g_exit; }

}  // namespace graspkit::cli

int main(int argc, char** argv) {
  using namespace graspkit;
  // FFmpeg's own log lines ("[mjpeg @ 0x…] overread 8" before a truncated video's one-line error)
  // are silenced: every problem is said once, by grasp. OpenCV's FFmpeg backend reads this at its
  // first use; a user who sets it (e.g. 32 = AV_LOG_INFO) keeps their value.
  setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", /*overwrite=*/0);  // AV_LOG_QUIET
  RemoveTemporariesOnSignal();  // Ctrl-C or a kill leaves no *.tmp* file in an output folder
  CLI::App app{"grasp — human precision-grasp analysis and two-finger gripper tuning (graspkit)"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "Print version, git hash and library versions");
  auto& reg = cli::Registry();
  std::sort(reg.begin(), reg.end());
  for (auto& [name, fn] : reg) fn(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // One line, said by grasp, like every other problem (CLI11's own app.exit adds a second line,
    // "Run with --help for more information.").
    std::string help = "grasp";
    for (const CLI::App* sub : app.get_subcommands()) help += " " + sub->get_name();
    std::cerr << "grasp: " << e.what() << " (" << help << " --help lists the options)\n";
    return cli::kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "grasp: " << e.what() << "\n";
    return cli::kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "grasp: error: " << e.what() << "\n";
    return cli::kExitInput;
  }
  if (show_version) {
    std::cout << "grasp " << Version() << " (git " << GitHash() << ")\n" << LibraryVersions();
    return 0;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return cli::kExitUsage;
  }
  return cli::ExitCode();
}
