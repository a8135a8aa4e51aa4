#include "graspkit/control/tune_run.hpp"

#include <cmath>

#include "graspkit/models/file_io.hpp"
#include "graspkit/models/finger_model_io.hpp"
#include "graspkit/models/version.hpp"

namespace graspkit::control {

TuneRun RunTune(const TuneRequest& rq) {
  CheckOutputFile(rq.out, "--out");  // before the tuning, not after it
  TuneRun run;
  models::FingerModelFile model_file;
  if (!rq.model.empty()) model_file = models::LoadFingerModel(rq.model);
  const GraspModel model = MakeGraspModel(model_file);
  Gains start = rq.start_gains.empty() ? Gains{} : LoadGains(rq.start_gains);
  // The human first-contact force sets both the detection threshold and the hold force (§6.2.1:
  // the thesis took 0.16 N, the mean of its subjects, Fig. 5.10).
  if (std::isfinite(rq.human_hold_N) && rq.human_hold_N > 0) {
    start.first_contact.threshold_N = rq.human_hold_N;
    start.first_contact.hold_N = rq.human_hold_N;
    run.hold_source = rq.human_source.empty() ? "human analysis" : rq.human_source;
  } else {
    run.hold_source = rq.human.empty() ? "thesis value, no --human given" : "thesis value, no first-contact force in " + rq.human.string();
  }
  run.hold_N = start.first_contact.hold_N;

  ScenarioSetOptions set = rq.set;
  set.seed = rq.seed;
  const std::vector<Scenario> scenarios =
      rq.scenarios.empty() ? MakeScenarioSet(Scenario{}, set) : LoadScenarioSet(rq.scenarios, Scenario{});
  run.scenarios = scenarios.size();
  TuneOptions opt = rq.options;
  opt.seed = rq.seed;
  run.result = TuneGains(model, start, scenarios, opt);

  if (rq.holdout > 0) {
    ScenarioSetOptions hs = set;
    hs.count = rq.holdout;
    hs.seed = rq.seed + 1000003;  // a different, still deterministic set the tuner never saw
    const std::vector<Scenario> held = MakeScenarioSet(Scenario{}, hs);
    run.holdout_scenarios = held.size();
    // The step the tuner settled on, checked on these scenarios too (they are new to it).
    TuneOptions checked = opt;
    checked.sim = run.result.sim;
    const SimOptions sim = StableTuningSim(model, start, held, checked, &run.holdout_sim_note);
    run.holdout_start = EvaluateGains(model, start, held, opt.weights, sim, opt.jobs);
    run.holdout_tuned = EvaluateGains(model, run.result.gains, held, opt.weights, sim, opt.jobs);
    run.holdout_failures = DiagnoseFailures(model, run.result.gains, held, run.holdout_tuned, sim);
    run.result.gains.provenance["holdout_scenarios"] = std::to_string(held.size());
    run.result.gains.provenance["holdout_cost_start"] = FormatNumber(run.holdout_start.cost);
    run.result.gains.provenance["holdout_cost_tuned"] = FormatNumber(run.holdout_tuned.cost);
  }
  auto& prov = run.result.gains.provenance;
  prov["model"] = rq.model.empty() ? "built-in finger model" : rq.model.string();
  prov["human"] = rq.human.empty() ? "none" : rq.human.string();
  prov["hold_source"] = run.hold_source;
  prov["scenario_source"] = rq.scenarios.empty() ? "generated, seed " + std::to_string(rq.seed) : rq.scenarios.string();
  prov["toolkit"] = ToolkitId();
  prov["created"] = UtcTimestamp();
  WriteGains(rq.out, run.result.gains);
  return run;
}

}  // namespace graspkit::control
