// `grasp tune`: tunes the grasp controller's gains on simulated scenarios and writes gains.yaml
// (approach, first contact, grip, and the positioning's hand-off tolerance).
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/analysis/human_targets.hpp"
#include "graspkit/control/tune_run.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/yaml_io.hpp"
#include "graspkit/world/servo/tasks.hpp"

namespace graspkit::cli {
namespace {

void setup_tune(CLI::App& app) {
  auto r = std::make_shared<control::TuneRequest>();
  auto* sub = app.add_subcommand("tune", "Tune the grasp gains on a scenario set (simplex / Box complex) -> gains.yaml");
  sub->add_option("--model", r->model, "finger_model.yaml (default: the built-in finger model)")
      ->check(InputFile("--model"));
  sub->add_option("--human", r->human,
                  "human analysis results folder: its first_force.csv sets the first-contact threshold and "
                  "hold force (default: the thesis's 0.16 N)")
      ->check(InputFolder("--human"));
  auto* scenarios =
      sub->add_option("--scenarios", r->scenarios,
                      "scenarios.yaml (grasp-scenarios/1) to tune on (default: a generated set, see --count)")
          ->check(InputFile("--scenarios"));
  sub->add_option("--gains", r->start_gains, "starting gains.yaml (default: the thesis's hand-set gains)")
      ->check(InputFile("--gains"));
  sub->add_option("--out", r->out, "gains.yaml to write")->capture_default_str();
  // The generated set's options mean nothing with --scenarios (--count was ignored without a word).
  sub->add_option("--count", r->set.count,
                  "generated scenarios (offsets within ±max-offset, pads, motor mismatch, noise)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000))
      ->excludes(scenarios);
  sub->add_option("--max-offset", r->set.max_offset_mm, "largest object offset of the generated set [mm]")
      ->capture_default_str()
      ->check(Within(0, 245))
      ->excludes(scenarios);
  sub->add_option("--holdout", r->holdout, "held-out generated scenarios to compare tuned and starting gains on (0 = none)")
      ->capture_default_str()->check(CLI::Range(0, 1000));
  sub->add_option(
         "--budget", r->options.max_evaluations,
         "cost evaluations (each simulates every scenario); at least 2n + 1 for the n = 10 tuned gains")
      ->capture_default_str()
      ->check(AtLeast(static_cast<double>(control::kMinTuneEvaluations)));
  sub->add_option("--seed", r->seed, "seed of the scenario set and the optimizer")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--jobs", r->options.jobs, "threads over scenarios (0 = all cores)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->callback([r] {
    CheckOutputFile(r->out, "--out");
    // `--out` = the --model it read replaced the finger model with gains.
    CheckOutputApartFromInputs(r->out, {r->model, r->human, r->scenarios, r->start_gains}, "--out");
    // The starting file's positioning section is carried into the output as it stands: checked
    // here, before the tuning, by the module that reads it (an invalid one was copied, exit 0,
    // and `position` then refused the tuned file).
    if (!r->start_gains.empty()) {
      const YAML::Node start = LoadYamlFile(r->start_gains);
      if (start.IsMap() && start["positioning"]) world::LoadPositioningSettings(r->start_gains);
    }
    control::TuneRequest rq = *r;
    if (!rq.human.empty())
      rq.human_hold_N = analysis::ReadHumanFirstContactForceN(rq.human, &rq.human_source);
    const control::TuneRun run = control::RunTune(rq);
    const auto& t = run.result;
    std::cout << "first-contact threshold/hold " << FormatNumber(run.hold_N) << " N (" << run.hold_source
              << ")\n";
    if (!t.sim_note.empty()) std::cout << "tuning set: " << t.sim_note << "\n";
    if (!run.holdout_sim_note.empty()) std::cout << "held-out set: " << run.holdout_sim_note << "\n";
    std::cout << "tuning set (" << run.scenarios << " scenarios): cost " << FormatNumber(t.initial.cost)
              << " -> " << FormatNumber(t.tuned.cost) << ", violations " << t.initial.violations << " -> "
              << t.tuned.violations << "\n";
    for (const std::string& f : t.failures) std::cout << "tuning set: the tuned gains fail on " << f << "\n";
    for (const std::string& f : run.holdout_failures)
      std::cout << "held-out set: the tuned gains fail on " << f << "\n";
    if (run.holdout_scenarios > 0)
      std::cout << "held-out set (" << run.holdout_scenarios << " scenarios): start cost " << FormatNumber(run.holdout_start.cost)
                << " (" << run.holdout_start.violations << " violations), tuned " << FormatNumber(run.holdout_tuned.cost)
                << " (" << run.holdout_tuned.violations << " violations)\n";
    std::cout << "robustness envelope (hand-off tolerance) " << FormatNumber(t.envelope_mm) << " mm\n"
              << t.evaluations << " evaluations in " << FormatNumber(std::round(t.seconds * 10) / 10) << " s ("
              << FormatNumber(std::round(t.evaluations_per_s * 100) / 100) << "/s), " << t.termination << "\n"
              << "wrote " << r->out.string() << "\n";
  });
}

}  // namespace
GRASP_COMMAND(tune, setup_tune);
}  // namespace graspkit::cli
