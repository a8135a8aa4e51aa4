// `grasp identify LOG.csv [LOG2.csv ...] --out finger_model.yaml [--validate LOG3.csv] [--plot DIR]`:
// fits the ball-screw finger model to gripper logs (models/identify.hpp) and prints the estimates.
#include <CLI/CLI.hpp>
#include <glog/logging.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/models/identify.hpp"
#include "graspkit/reports/identify_figures.hpp"

namespace graspkit::cli {
namespace {

struct IdentifyCliOptions {
  models::IdentifyRun run;
  std::vector<std::string> fit_names;  // --fit a,b,c
  std::string pad = "rubber";
  IdentifyCliOptions() { run.options.num_threads = 2; }
};

void setup_identify(CLI::App& app) {
  auto opt = std::make_shared<IdentifyCliOptions>();
  auto* sub = app.add_subcommand("identify", "Fit the ball-screw finger model to gripper logs (t_s,u_V,x_mm[,f_N])");
  sub->add_option("logs", opt->run.logs, "Gripper logs to fit")->required()->check(InputFile("logs"));
  sub->add_option("--out", opt->run.out, "finger_model.yaml to write")->required();
  sub->add_option("--validate", opt->run.validate, "Logs for validation by free simulation")
      ->check(InputFile("--validate"));
  sub->add_option("--plot", opt->run.plot_dir, "Folder for measured-vs-simulated CSV, PNG and SVG");
  sub->add_option("--prior", opt->run.prior_model,
                  "finger_model.yaml with the fixed (datasheet) values and start values; default: built-in")
      ->check(InputFile("--prior"));
  // A list of names from the library's own list: a name outside it, or an empty list ("--fit ,"
  // fitted the defaults without a word), is a usage error (exit 2).
  sub->add_option("--fit", opt->fit_names,
                  "Comma-separated parameters to estimate, of " + Choices(models::FittableFingerParams()) +
                      " (default L_H,k_t_Nm_per_A,J_kgm2,F_c_N[,k_f_N_per_m])")
      ->delimiter(',')
      ->check(OneOf(models::FittableFingerParams()))
      ->each([](const std::string& v) {
        if (v.empty())
          throw CLI::ValidationError("--fit", "an empty name; give parameter names separated by commas");
      });
  sub->add_option(
         "--pad", opt->pad,
         "Pad on the fingertip in the logs: " + Choices(models::PadNames()) + "; ignored with --prior")
      ->check(OneOf(models::PadNames()))
      ->capture_default_str();
  sub->add_option("--loss", opt->run.options.loss,
                  Choices(models::LossNames()) + " (huber, cauchy: robust to outlier samples)")
      ->check(OneOf(models::LossNames()))
      ->capture_default_str();
  sub->add_option("--substeps", opt->run.options.substeps, "RK4 steps per sample")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  sub->add_option("--threads", opt->run.options.num_threads, "Ceres threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  sub->callback([opt] {
    // Ceres reports through glog; every outcome it logs (a rank-deficient covariance on the way
    // to a non-identifiability refusal, a rejected trial step) reaches the user through the
    // library's result or its one-line error instead.
    FLAGS_minloglevel = google::GLOG_FATAL;
    CheckOutputFile(opt->run.out, "--out");
    if (!opt->run.plot_dir.empty()) CheckOutputFolder(opt->run.plot_dir, "--plot");
    std::vector<std::filesystem::path> inputs(opt->run.logs.begin(), opt->run.logs.end());
    inputs.insert(inputs.end(), opt->run.validate.begin(), opt->run.validate.end());
    inputs.emplace_back(opt->run.prior_model);
    CheckOutputApartFromInputs(opt->run.out, inputs, "--out");  // `--out log.csv` replaced the log
    if (!opt->run.plot_dir.empty()) CheckOutputApartFromInputs(opt->run.plot_dir, inputs, "--plot");
    models::IdentifyRun run = opt->run;
    run.options.prior.pad = models::PadByName(opt->pad);
    run.options.fit = opt->fit_names;
    const models::IdentifyResult r = models::RunIdentify(run);
    if (!run.plot_dir.empty()) reports::WriteIdentifyFigures(r, run.plot_dir);
    std::printf("%-16s %14s %12s %9s\n", "parameter", "value", "std", "rel std");
    for (const auto& e : r.estimates)
      if (e.fitted) std::printf("%-16s %14.6g %12.3g %8.3f%%\n", e.name.c_str(), e.value, e.std, 100 * e.std / e.value);
    // A log without f_N has no force fit: "f -" rather than "f nan %".
    auto pct = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%.2f %%", v);
      return std::isnan(v) ? std::string("-") : std::string(b);
    };
    std::printf("fit: x %.2f %%, f %s over %zu samples (s^2 = %.3f)\n", r.x_percent, pct(r.f_percent).c_str(),
                r.samples, r.s2);
    if (!r.validation.empty())
      std::printf("validation: x %.2f %%, f %s\n", r.validation_x_percent,
                  pct(r.validation_f_percent).c_str());
    std::printf("wrote %s\n", run.out.string().c_str());
  });
}

}  // namespace
GRASP_COMMAND(identify, setup_identify);
}  // namespace graspkit::cli
