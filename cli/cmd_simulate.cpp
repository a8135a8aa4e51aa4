// `grasp simulate`: two-finger grasp simulation (thesis §6.2–6.3) with the shipped defaults for
// every input; writes timeseries.csv, events.csv, metrics.csv and figures under --out.
#include <CLI/CLI.hpp>
#include <iostream>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/reports/grasp_figures.hpp"

namespace graspkit::cli {
namespace {

struct SimulateOptions {
  control::SimulateRequest request;
  std::string integrator = "bdf";
  bool no_figures = false;
};

void setup_simulate(CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand(
      "simulate",
      "Simulate a two-finger grasp (approach, first contact, grip) with SUNDIALS (CVODE by default)");
  auto& r = opt->request;
  sub->add_option("--model", r.model,
                  "finger_model.yaml for both fingers (default: built-in = the FingerParams defaults of "
                  "models/finger.hpp)")
      ->check(InputFile("--model"));
  sub->add_option("--model2", r.model2, "finger_model.yaml for finger 2 only (default: same as --model)")
      ->check(InputFile("--model2"));
  sub->add_option("--gains", r.gains, "gains.yaml (default: built-in = control/defaults/gains.yaml)")
      ->check(InputFile("--gains"));
  sub->add_option("--scenario", r.scenario,
                  "scenario.yaml (default: built-in = control/defaults/scenario.yaml)")
      ->check(InputFile("--scenario"));
  sub->add_option("--sweep", r.sweep, "scenarios.yaml: run each overlay of the scenario in parallel")
      ->check(InputFile("--sweep"));
  sub->add_option("--out", r.out, "output folder")->capture_default_str();
  sub->add_option("--jobs", r.jobs, "parallel simulations for --sweep (0 = all cores)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--output-dt", r.options.output_dt_s,
                  "time-series spacing [s] (0 = timeseries.csv holds only its header)")
      ->capture_default_str()
      ->check(ZeroOrAtLeast(1e-6));
  sub->add_option("--integrator", opt->integrator,
                  "bdf (CVODE BDF, the default), adams (CVODE Adams), erk (ARKODE explicit RK 5(4)) or rk4 "
                  "(fixed step)")
      ->check(OneOf(control::IntegratorNames()))
      ->capture_default_str();
  CLI::Option* rtol = sub->add_option("--rtol", r.options.rtol, "relative tolerance of bdf, adams and erk")
                          ->capture_default_str()
                          ->check(Within(1e-14, 1e-2));
  CLI::Option* rk4_step = sub->add_option("--rk4-step", r.options.rk4_step_s, "step of rk4 [s]")
                              ->capture_default_str()
                              ->check(Within(1e-7, 1e-2));
  sub->add_flag("--no-figures", opt->no_figures, "write only the CSV files");
  sub->callback([opt, rtol, rk4_step] {
    CheckOutputFolder(opt->request.out, "--out");
    opt->request.options.integrator = control::IntegratorFromName(opt->integrator);
    // A step or tolerance the chosen integrator does not use is said, not refused: a scripted
    // sweep over integrators may pass both.
    const bool fixed_step = opt->request.options.integrator == control::Integrator::kRk4;
    if (fixed_step && rtol->count() > 0)
      std::cerr << "grasp: note: --rtol is not used by rk4 (a fixed step, --rk4-step)\n";
    if (!fixed_step && rk4_step->count() > 0)
      std::cerr << "grasp: note: --rk4-step is not used by " << opt->integrator
                << " (its steps follow --rtol)\n";
    const control::SimulateRun run = reports::SimulateWithFigures(opt->request, !opt->no_figures);
    for (std::size_t k = 0; k < run.results.size(); ++k) {
      const auto& res = run.results[k];
      const auto& m = res.metrics;
      if (!res.ok()) {  // a problem: one line on stderr, said by grasp (also in metrics.csv)
        std::cerr << "grasp: run " << run.names[k] << ": " << control::SimStatusName(res.status) << ": "
                  << res.message << "\n";
        continue;
      }
      std::cout << run.names[k] << ": " << control::SimStatusName(res.status);
      {
        if (std::isfinite(m.contact_lag_s))
          std::cout << "  lag " << FormatNumber(std::round(m.contact_lag_s * 1e5) / 1e2) << " ms"
                    << "  dv " << FormatNumber(std::round(m.velocity_diff_mm_s * 100) / 100) << " mm/s";
        else if (m.first_finger != 0)
          std::cout << "  finger " << m.first_finger << " touched at "
                    << FormatNumber(
                           std::round((m.first_finger == 1 ? m.t_contact1_s : m.t_contact2_s) * 1000) / 1000)
                    << " s, finger " << 3 - m.first_finger << " did not touch";
        else
          std::cout << "  no contact";
        std::cout << "  object " << FormatNumber(std::round(m.max_object_disp_mm * 1000) / 1000) << " mm"
                  << "  grip "
                  << (std::isnan(m.time_to_grip_s)
                          ? std::string("not reached")
                          : FormatNumber(std::round(m.time_to_grip_s * 1000) / 1000) + " s")
                  << (m.tipped ? "  TIPPED" : "") << "  (" << res.stats.steps << " steps)";
      }
      std::cout << "\n";
    }
    std::cout << "wrote " << run.written.size() << " files under " << opt->request.out.string() << "\n";
    if (run.failed > 0) SetExitCode(kExitTrialsFailed);
  });
}

}  // namespace
GRASP_COMMAND(simulate, setup_simulate);
}  // namespace graspkit::cli
