// `grasp position`: positioning by simplex visual servoing in the simulated world (thesis ch. 2–4).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/reports/figure.hpp"
#include "graspkit/world/servo/position_job.hpp"

namespace graspkit::cli {
namespace {

/// Figures: cost per move for every run (Fig. 4.17/4.18; log10 because the cost falls by decades)
/// and, for the 24-goal test, the pose error per goal (Fig. 4.13/4.14).
void WriteFigures(const world::PositionJob& job, const world::PositionJobResult& r) {
  // An earlier job's figures go first (the other kind would stay).
  RemoveOwnFiles(job.out, {"cost_per_move", "pose_error_position_per_goal", "pose_error_angle_per_goal"},
                 {".png", ".svg"});
  if (r.runs.empty()) return;
  const bool goals = job.experiment == "goals24" || (job.experiment.empty() && job.task == "goals24");
  if (!goals) {
    // One colour per method (and target), one line per start; costs below 1e-3 (an exact pixel
    // match gives 0) are drawn at 1e-3 so the curves are not dominated by spikes to −12.
    reports::Figure fig("Cost per robot move (cf. Fig. 4.17/4.18)", "robot move", "log10 cost (floor 1e-3)");
    std::map<std::string, int> colour;
    for (const auto& run : r.runs) {
      if (!run.error.empty() || run.result.moves.empty()) continue;
      const std::string group = run.result.method + (run.task.target.empty() ? "" : " (" + run.task.target + ")");
      const auto [it, is_new] = colour.emplace(group, static_cast<int>(colour.size()));
      if (it->second >= 8) continue;  // the palette's 8 colours
      reports::Series sr;
      for (const auto& m : run.result.moves) {
        sr.x.push_back(m.move);
        sr.y.push_back(std::log10(std::max(m.cost, 1e-3)));
      }
      sr.label = is_new ? group : "";
      sr.color = it->second;
      sr.width = 1.5;
      fig.Add(std::move(sr));
    }
    if (!fig.empty()) fig.Save(job.out / "cost_per_move");
  } else {
    for (const char* what : {"position", "angle"}) {
      const bool pos = std::string(what) == "position";
      reports::Figure fig(pos ? "Position error per goal (cf. Fig. 4.13/4.14)" : "Optical-axis angle error per goal",
                          "goal", pos ? "position error [mm]" : "angle error [deg]");
      std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> series;
      for (const auto& run : r.runs) {
        if (!run.error.empty()) continue;
        auto& s = series[std::string(run.task.camera_space ? "Cartesian space " : "joint space ") + run.result.method];
        s.first.push_back(run.task.index + 1);
        s.second.push_back(pos ? run.result.position_error_mm : run.result.angle_error_deg);
      }
      for (auto& [name, s] : series) fig.Add({s.first, s.second, {}, name, -1, false, true});
      if (!fig.empty()) fig.Save(job.out / (pos ? "pose_error_position_per_goal" : "pose_error_angle_per_goal"));
    }
  }
}

void setup_position(CLI::App& app) {
  auto job = std::make_shared<world::PositionJob>();
  auto out = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("position", "Uncalibrated positioning by simplex visual servoing (simulated arm)");
  sub->add_option("--task", job->task, Choices(world::TaskNames()))->check(OneOf(world::TaskNames()));
  sub->add_option("--experiment", job->experiment,
                  "Rerun a thesis experiment: " + Choices(world::PositionExperimentNames()))
      ->check(OneOf(world::PositionExperimentNames()));
  sub->add_option("--method", job->method,
                  Choices(world::PositionMethodNames()) +
                      " (NLopt: the Nelder-Mead baseline; IBVS: ViSP, knows the model; default: the --gains "
                      "file's method, else B, the strategy that meets the Table 4.3 target)")
      ->check(OneOf(world::PositionMethodNames()));
  sub->add_option("--cost", job->cost,
                  Choices(control::CostKindSpellings()) + " (ill, cmb: short forms; default: the task's)")
      ->check(OneOf(control::CostKindSpellings()));
  sub->add_option("--target", job->target, Choices(world::TargetNames()) + " (default: the task's)")
      ->check(OneOf(world::TargetNames()));
  sub->add_option("--space", job->space,
                  Choices(world::PositionSpaceNames()) + " (default: joints; camera for goals24)")
      ->check(OneOf(world::PositionSpaceNames()));
  sub->add_option("--start", job->starts,
                  "Table 4.3 start(s) 1..4, or goal(s) 1..24 (default: all; start 1 for center2 and center6)")
      ->check(CLI::Range(1, 24));
  sub->add_option("--gains", job->gains, "gains.yaml whose positioning section to use")
      ->check(InputFile("--gains"));
  sub->add_option("--runs", job->runs, "Repetitions for table4.1/table4.2 (default 11/5, as in the thesis)")
      ->check(AtLeast(0));
  sub->add_option(
         "--max-moves", job->max_moves,
         "Robot-move budget per run (default: the --gains file's positioning.max_moves, else the task's)")
      ->check(AtLeast(0));
  sub->add_option("--seed", job->seed, "Seed of the start perturbations")->check(AtLeast(0));
  sub->add_flag("--quick", job->quick, "Fewer runs and moves (smoke test)");
  sub->add_option("--out", *out, "Output folder")->required();
  sub->callback([job, out] {
    if (job->task.empty() == job->experiment.empty()) {
      std::cerr
          << "grasp: position: give exactly one of --task or --experiment (grasp position --help lists the "
             "options)\n";
      SetExitCode(kExitUsage);
      return;
    }
    job->out = *out;
    CheckOutputFolder(job->out, "--out");
    const world::PositionJobResult r = world::RunPositionJob(*job);
    WriteFigures(*job, r);
    std::printf("%-40s %-8s %10s %9s %7s %s\n", "run", "method", "error_mm", "error_deg", "moves", "status");
    for (const auto& run : r.runs) {
      if (!run.error.empty()) {
        std::printf("%-40s %-8s %10s %9s %7s %s\n", run.label.c_str(), run.settings.method.c_str(), "-", "-", "-", run.error.c_str());
        continue;
      }
      const auto& p = run.result;
      std::printf("%-40s %-8s %10.2f %9.2f %7d %s\n", run.label.c_str(), run.settings.method.c_str(), p.position_error_mm,
                  p.angle_error_deg, p.robot_moves, p.status.c_str());
    }
    if (!job->experiment.empty()) {
      std::printf("\n%-34s %-28s %-36s %10s %10s\n", "row", "column", "metric", "thesis", "ours");
      for (const auto& e : r.table)
        std::printf("%-34s %-28s %-36s %10.4g %10.4g\n", e.row.c_str(), e.column.c_str(), e.metric.c_str(), e.thesis, e.ours);
    }
    std::cout << r.runs.size() - static_cast<std::size_t>(r.failed) << "/" << r.runs.size() << " runs succeeded -> "
              << job->out.string() << "\n";
    if (r.failed > 0) SetExitCode(kExitTrialsFailed);
  });
}

}  // namespace
GRASP_COMMAND(position, setup_position);
}  // namespace graspkit::cli
