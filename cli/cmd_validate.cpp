// `grasp validate STUDY`: checks a study folder against FORMATS.md and prints every problem, one
// line each (`file:line: field: what was expected`); exit 3 if there is any, else a summary line.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "graspkit/analysis/study_io.hpp"

namespace graspkit::cli {
namespace {

struct ValidateOptions {
  std::string study;
};

void setup_validate(CLI::App& app) {
  auto opt = std::make_shared<ValidateOptions>();
  auto* sub = app.add_subcommand("validate", "Check a study folder (study.yaml, trial.yaml, forces/markers/leds CSV, "
                                             "videos) and list every problem");
  sub->add_option("STUDY", opt->study, "Study folder (holding study.yaml), or its study.yaml")->required();
  sub->callback([opt] {
    const analysis::StudyValidation v = analysis::ValidateStudyFolder(opt->study);
    for (const auto& p : v.problems) std::cout << p << "\n";
    if (v.ok()) {
      std::cout << v.Summary(opt->study) << "\n";
    } else {
      std::cout << opt->study << ": " << v.problems.size() << (v.problems.size() == 1 ? " problem" : " problems") << "\n";
      SetExitCode(kExitInput);
    }
  });
}

}  // namespace
GRASP_COMMAND(validate, setup_validate);
}  // namespace graspkit::cli
