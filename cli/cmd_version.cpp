// `grasp version`: the same as `grasp --version`, as a subcommand for scripts.
#include <CLI/CLI.hpp>
#include <iostream>

#include "command.hpp"
#include "graspkit/models/version.hpp"

namespace graspkit::cli {
namespace {
void setup_version(CLI::App& app) {
  auto* sub = app.add_subcommand("version", "Print version, git hash and library versions");
  sub->callback([] { std::cout << "grasp " << Version() << " (git " << GitHash() << ")\n" << LibraryVersions(); });
}
}  // namespace
GRASP_COMMAND(version, setup_version);
}  // namespace graspkit::cli
