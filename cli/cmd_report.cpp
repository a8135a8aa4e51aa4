// `grasp report RESULTS_DIR`: (re)writes the figures and index.html of an analysis results folder.
#include <CLI/CLI.hpp>
#include <iostream>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/reports/trial_figures.hpp"

namespace graspkit::cli {
namespace {

struct ReportOptions {
  std::string results_dir;
  std::string title;
};

void setup_report(CLI::App& app) {
  auto opt = std::make_shared<ReportOptions>();
  auto* sub = app.add_subcommand("report", "Write figures (PNG+SVG) and index.html for an analysis results folder");
  sub->add_option("RESULTS_DIR", opt->results_dir, "Folder written by `grasp analyze` (holds trials.csv)")
      ->required()
      ->check(InputFolder("RESULTS_DIR"));
  sub->add_option("--title", opt->title, "Page title (default: \"Study report: <study name>\")");
  sub->callback([opt] {
    const auto s = reports::WriteReportFromResults(opt->results_dir, opt->title);
    for (const auto& n : s.notes) std::cerr << "grasp: note: " << n << "\n";
    std::cout << "report: " << s.figures << " figures, " << s.tables << " tables, " << s.failed_trials
              << " failed trial(s) -> " << (std::filesystem::path(opt->results_dir) / "index.html").string() << "\n";
  });
}

}  // namespace
GRASP_COMMAND(report, setup_report);
}  // namespace graspkit::cli
