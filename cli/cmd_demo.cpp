// `grasp demo`: the whole chain on the shipped data (README "Quick start", first command).
#include <CLI/CLI.hpp>
#include <iostream>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/control/tune.hpp"
#include "graspkit/reports/demo.hpp"

namespace graspkit::cli {
namespace {

void setup_demo(CLI::App& app) {
  auto o = std::make_shared<reports::DemoOptions>();
  auto* sub = app.add_subcommand("demo", "Run the whole chain on the shipped data: analyse -> identify -> tune -> "
                                         "position -> grasp, with one HTML report");
  sub->add_option("--out", o->out, "Results folder")->capture_default_str();
  sub->add_option("--data", o->data, "The shipped datasets/ folder (default: the source tree's)")
      ->check(InputFolder("--data"));
  sub->add_option("--budget", o->tune_budget, "Tuning evaluations")
      ->capture_default_str()
      ->check(CLI::Range(static_cast<int>(control::kMinTuneEvaluations), 100000));
  sub->add_option("--scenarios", o->tune_scenarios, "Tuning (and held-out) scenarios")->capture_default_str()->check(CLI::Range(1, 1000));
  sub->add_option("--start", o->start, "Table 4.3 start pose of the positioning")->capture_default_str()->check(CLI::Range(1, 4));
  sub->add_option("--jobs", o->jobs, "Threads (0 = all cores)")->capture_default_str()->check(AtLeast(0));
  sub->callback([o] {
    CheckOutputFolder(o->out, "--out");
    const reports::DemoResult r = reports::RunDemo(*o);
    for (const auto& s : r.stages) std::cout << s.name << ": " << s.summary << " (" << s.seconds << " s)\n";
    // As `analyze` reports them (a --data study with a bad trial ended 0, silent on stderr).
    for (const auto& [trial, status] : r.failed_trials)
      std::cerr << "grasp: trial " << trial << ": " << status << "\n";
    std::cout << "demo finished in " << r.seconds << " s; open " << r.page.string() << "\n";
    if (!r.failed_trials.empty()) SetExitCode(kExitTrialsFailed);
  });
}

}  // namespace
GRASP_COMMAND(demo, setup_demo);
}  // namespace graspkit::cli
