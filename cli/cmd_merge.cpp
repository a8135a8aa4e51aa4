// `grasp merge SHARD_DIR... --out DIR`: joins the results of `grasp analyze --shard I/N` runs into
// one results folder (tables recomputed from the merged trials) and its report.
#include <CLI/CLI.hpp>
#include <iostream>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/analysis/analyze.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/reports/trial_figures.hpp"

namespace graspkit::cli {
namespace {

struct MergeOptions {
  std::vector<std::string> shards;
  std::string out;
  bool no_report = false;
};

void setup_merge(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  auto* sub = app.add_subcommand("merge", "Join shard results of `grasp analyze --shard I/N` into one results folder");
  sub->add_option("SHARD_DIR", o->shards, "Results folders of the shards")
      ->required()
      ->check(InputFolder("SHARD_DIR"));
  sub->add_option("--out", o->out, "Merged results folder")->required();
  sub->add_flag("--no-report", o->no_report, "Write the tables only");
  sub->callback([o] {
    analysis::CheckResultsFolder(o->out, "");
    std::vector<std::filesystem::path> dirs(o->shards.begin(), o->shards.end());
    CheckOutputApartFromInputs(o->out, dirs, "--out");  // into a shard it rewrote that shard's run.yaml
    const analysis::StudyResult r = analysis::MergeShards(dirs);
    analysis::WriteStudyTables(r, o->out);
    if (o->no_report)
      reports::RemoveReport(o->out);
    else
      reports::WriteAnalysisReport(r, o->out);
    std::cout << "merged " << dirs.size() << " shards: " << r.trials.size() << " trials (" << r.failed()
              << " failed) -> " << o->out << "\n";
    if (r.failed() > 0) SetExitCode(kExitTrialsFailed);
  });
}

}  // namespace
GRASP_COMMAND(merge, setup_merge);
}  // namespace graspkit::cli
