#include "graspkit/control/tune.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>

#include "graspkit/control/tune_run.hpp"
#include "graspkit/models/error.hpp"

using namespace graspkit::control;

namespace {
GraspModel Model() { return MakeGraspModel(graspkit::models::FingerModelFile{}); }
}  // namespace

TEST(ScenarioSet, DeterministicStratifiedAndValid) {
  ScenarioSetOptions o;
  o.count = 10;
  o.max_offset_mm = 15;
  const auto a = MakeScenarioSet(Scenario{}, o), b = MakeScenarioSet(Scenario{}, o);
  ASSERT_EQ(a.size(), 10u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].offset_mm, b[k].offset_mm);
    EXPECT_EQ(a[k].pad1, b[k].pad1);
    std::string why;
    EXPECT_TRUE(a[k].IsValid(&why)) << why;
    // One offset per stratum of width 3 mm over [-15, 15].
    EXPECT_GE(a[k].offset_mm, -15.0 + 3.0 * static_cast<double>(k) - 1e-12);
    EXPECT_LE(a[k].offset_mm, -15.0 + 3.0 * static_cast<double>(k + 1) + 1e-12);
    EXPECT_GE(a[k].k_t_scale, 0.8);
    EXPECT_LE(a[k].k_t_scale, 1.2);
  }
  o.seed = 2;
  EXPECT_NE(MakeScenarioSet(Scenario{}, o)[0].offset_mm, a[0].offset_mm);
}

// Options that cannot be drawn are refused with the reason (a negative --max-offset used to be
// taken as its absolute value, a NaN one blamed on the first generated scenario); the bounds of
// the range give valid scenarios.
TEST(ScenarioSet, RefusesOptionsItCannotDraw) {
  auto error_of = [](auto change) -> std::string {
    ScenarioSetOptions o;
    change(o);
    try {
      MakeScenarioSet(Scenario{}, o);
    } catch (const graspkit::InputError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) { o.max_offset_mm = -5; }),
            "scenario set options: max_offset_mm must be in [0, 245] mm, got -5");
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) { o.max_offset_mm = NAN; }),
            "scenario set options: max_offset_mm must be in [0, 245] mm, got nan");
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) { o.max_offset_mm = 245.5; }),
            "scenario set options: max_offset_mm must be in [0, 245] mm, got 245.5");
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) { o.count = 0; }),
            "scenario set options: count must be >= 1, got 0");
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) { o.max_mismatch = 1; }),
            "scenario set options: max_mismatch must be in [0, 1), got 1");
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) { o.max_noise_scale = 0.4; }),
            "scenario set options: max_noise_scale must be finite and >= 0.5, got 0.4");
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) { o.pads.clear(); }),
            "scenario set options: pads must name at least one pad");
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) {
              o.pads = {"gel", "velvet"};
            }),
            "scenario set options: pads: 'velvet' unknown (acrylic, rubber, gel or model)");
  EXPECT_EQ(error_of([](ScenarioSetOptions& o) { o.duration_s = 0; }),
            "scenario set options: duration_s must be in (0, 600], got 0");
  for (const double max : {0.0, 245.0}) {
    ScenarioSetOptions o;
    o.max_offset_mm = max;
    for (const Scenario& s : MakeScenarioSet(Scenario{}, o)) {
      std::string why;
      EXPECT_TRUE(s.IsValid(&why)) << max << ": " << why;
      EXPECT_LE(std::abs(s.offset_mm), max);
    }
  }
}

TEST(EvaluateGains, IndependentOfThreadCount) {
  ScenarioSetOptions o;
  o.count = 3;
  const auto set = MakeScenarioSet(Scenario{}, o);
  TuneOptions t;
  const Evaluation e1 = EvaluateGains(Model(), Gains{}, set, t.weights, t.sim, 1);
  const Evaluation e2 = EvaluateGains(Model(), Gains{}, set, t.weights, t.sim, 2);
  EXPECT_EQ(e1.cost, e2.cost);
  EXPECT_EQ(e1.violations, e2.violations);
  EXPECT_GT(e1.cost, 0.0);
}

TEST(EvaluateGains, NeverTouchingIsWorseThanAnyGrasp) {
  ScenarioSetOptions o;
  o.count = 2;
  const auto set = MakeScenarioSet(Scenario{}, o);
  TuneOptions t;
  Gains frozen;
  frozen.approach.pid = {1e-3, 0.0, 0.0};  // the fingers barely move in 3 s
  const Evaluation bad = EvaluateGains(Model(), frozen, set, t.weights, t.sim, 0);
  const Evaluation good = EvaluateGains(Model(), Gains{}, set, t.weights, t.sim, 0);
  EXPECT_GT(bad.cost, good.cost);
  EXPECT_GE(bad.violations, 2 * static_cast<int>(set.size()));
}

// A simulation that fails scores worse than any that completes, even one that never touches (a
// failed run counted one violation, fewer than a grasp that slid the object and never gripped).
TEST(EvaluateGains, AFailedRunIsWorseThanAnyCompletedOne) {
  Scenario plain, feather;
  feather.mass_g = 1e-200;  // RK4's state becomes non-finite (see NamesTheScenariosItsGainsStillFailOn…)
  TuneOptions t;
  Gains frozen;
  frozen.approach.pid = {1e-3, 0.0, 0.0};
  const Evaluation failed = EvaluateGains(Model(), Gains{}, {feather}, t.weights, t.sim, 1);
  const Evaluation never = EvaluateGains(Model(), frozen, {plain}, t.weights, t.sim, 1);
  ASSERT_NE(failed.per_scenario[0].status, SimStatus::kOk);
  ASSERT_EQ(never.per_scenario[0].status, SimStatus::kOk);
  EXPECT_EQ(failed.violations, kFailedRunViolations);
  EXPECT_GT(failed.violations, never.violations);
  EXPECT_GT(failed.cost, never.cost);
  EXPECT_EQ(failed.per_scenario[0].why.rfind("simulation ", 0), 0u) << failed.per_scenario[0].why;
}

// The options a library caller gets wrong are named with the value given (the CLI refuses them
// earlier, with exit 2); the fewest evaluations is the constant the CLI checks with.
TEST(TuneOptions, RefusalsNameTheFieldAndTheValue) {
  TuneOptions t;
  std::string why;
  EXPECT_TRUE(t.IsValid(&why)) << why;
  t.max_evaluations = kMinTuneEvaluations - 1;
  EXPECT_FALSE(t.IsValid(&why));
  EXPECT_EQ(why, "max_evaluations must be at least 2n + 1 = 21 (the complex's first vertices), got 20");
  t.max_evaluations = kMinTuneEvaluations;
  EXPECT_TRUE(t.IsValid(&why)) << why;
  t.sim.output_dt_s = INFINITY;
  EXPECT_FALSE(t.IsValid(&why));
  EXPECT_EQ(why, "output_dt_s must be finite and >= 0");
}

// Issue #9 "must show": tuned gains beat the thesis's hand-set ones (α_d 0.75, α_v 0.1, fixed
// PIDs) on a held-out set the tuner never saw, by >= 30 % in cost, with no constraint violated.
TEST(TuneGains, BeatsHandSetGainsOnHeldOutScenarios) {
  TuneRequest rq;
#ifdef GRASPKIT_SANITIZED
  rq.set.count = 3;
  rq.holdout = 2;
  rq.options.max_evaluations = 25;
#else
  rq.set.count = 8;
  rq.holdout = 8;
  rq.options.max_evaluations = 150;
#endif
  rq.options.show_progress = false;
  rq.out = std::filesystem::temp_directory_path() / ("tune_test_" + std::to_string(::getpid()) + ".yaml");
  const TuneRun run = RunTune(rq);
  EXPECT_LE(run.result.tuned.cost, run.result.initial.cost);
  const Gains back = LoadGains(rq.out);
  EXPECT_EQ(back.approach.alpha_d, run.result.gains.approach.alpha_d);
  EXPECT_EQ(back.positioning.handoff_tolerance_mm, run.result.envelope_mm);
  EXPECT_GT(run.result.envelope_mm, 0.0);
#ifndef GRASPKIT_SANITIZED
  EXPECT_LE(run.holdout_tuned.cost, 0.7 * run.holdout_start.cost)
      << "held-out cost: hand-set " << run.holdout_start.cost << ", tuned " << run.holdout_tuned.cost;
  EXPECT_EQ(run.holdout_tuned.violations, 0);
  // Deterministic for a seed.
  const TuneRun again = RunTune(rq);
  EXPECT_EQ(again.result.gains.approach.pid.kp, run.result.gains.approach.pid.kp);
  EXPECT_EQ(again.result.tuned.cost, run.result.tuned.cost);
#endif
  std::filesystem::remove(rq.out);
}

// The tuner's fixed RK4 step is halved until it is inside RK4's stability limit on every scenario:
// with a 5 kHz gauge filter (λ = −2π·5000 s⁻¹, limit h·|λ| < 2.785, h < 88.7 µs) 0.2 ms → 0.1 → 0.05 ms.
TEST(StableTuningSim, HalvesTheRk4StepUntilEveryScenarioRuns) {
  Scenario plain, fast;
  fast.name = "fast-gauge";
  fast.gauge_lowpass_hz = 5000;
  TuneOptions rk4;
  rk4.jobs = 2;
  ASSERT_EQ(rk4.sim.integrator, Integrator::kRk4);
  std::string note;
  EXPECT_EQ(StableTuningSim(Model(), Gains{}, {plain}, rk4, &note).rk4_step_s, 2e-4);
  EXPECT_TRUE(note.empty()) << note;
  const SimOptions got = StableTuningSim(Model(), Gains{}, {plain, fast}, rk4, &note);
  EXPECT_EQ(got.rk4_step_s, 5e-5);
  EXPECT_LT(got.rk4_step_s * 2 * M_PI * 5000, 2.785);
  EXPECT_GT(2 * got.rk4_step_s * 2 * M_PI * 5000, 2.785);
  EXPECT_NE(note.find("diverged on scenario fast-gauge where CVODE BDF does not"), std::string::npos) << note;
  EXPECT_NE(note.find("tuned with 0.05 ms"), std::string::npos) << note;
  EXPECT_EQ(got.output_dt_s, rk4.sim.output_dt_s);
  // CVODE needs no such check; a filter 1/32 of the step cannot follow is refused by name.
  TuneOptions bdf = rk4;
  bdf.sim.integrator = Integrator::kCvodeBdf;
  EXPECT_EQ(StableTuningSim(Model(), Gains{}, {fast}, bdf).integrator, Integrator::kCvodeBdf);
  Scenario absurd = fast;
  absurd.name = "absurd-gauge";
  absurd.gauge_lowpass_hz = 1e6;
  try {
    StableTuningSim(Model(), Gains{}, {plain, absurd}, rk4);
    ADD_FAILURE() << "no error";
  } catch (const graspkit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at a step of 0.00625 ms still diverged on scenario absurd-gauge"),
              std::string::npos)
        << e.what();
  }
}

// The step must also reproduce CVODE's scores, not only run. On the tuner's own generated sets
// (16 scenarios, seeds 1 and 1000004) RK4 at 0.2 ms scores within 1.5e-4 × (1 + |J_s|) of BDF at
// rtol 1e-8 (tune-1-6: 36.0257 against 36.0202): the default tolerance of 1e-2 keeps 0.2 ms with a
// wide margin. At 1e-4 that scenario needs 0.1 ms. A tolerance below what either resolves is
// refused, with both scores.
TEST(StableTuningSim, KeepsTheStepWhereRk4ScoresAsCvodeDoes) {
  ScenarioSetOptions set;
  TuneOptions o;
  o.jobs = 2;
  std::string note;
  EXPECT_EQ(StableTuningSim(Model(), Gains{}, MakeScenarioSet(Scenario{}, set), o, &note).rk4_step_s, 2e-4);
  EXPECT_TRUE(note.empty()) << note;
  o.rk4_score_tolerance = 1e-4;  // the other 7 differ by at most 5.5e-5 × (1 + |J_s|)
  EXPECT_EQ(StableTuningSim(Model(), Gains{}, MakeScenarioSet(Scenario{}, set), o, &note).rk4_step_s, 1e-4);
  EXPECT_NE(note.find("RK4 step 0.2 ms scores scenario tune-1-6 "), std::string::npos) << note;
  EXPECT_NE(note.find(" where CVODE BDF scores "), std::string::npos) << note;
  o.rk4_score_tolerance = 1e-12;
  EXPECT_THROW(StableTuningSim(Model(), Gains{}, {Scenario{}}, o), graspkit::InputError);
}

// TuneGains tunes with the step it checked, and says so in gains.yaml's provenance.
TEST(TuneGains, TunesAStiffScenarioWithAStableRk4Step) {
  Scenario fast;
  fast.name = "fast-gauge";
  fast.gauge_lowpass_hz = 5000;
  TuneOptions o;
  o.max_evaluations = 21;
  o.jobs = 2;
  o.envelope_max_offset_mm = 2;
  const TuneResult r = TuneGains(Model(), Gains{}, {fast}, o);
  EXPECT_EQ(r.sim.rk4_step_s, 5e-5);
  EXPECT_FALSE(r.sim_note.empty());
  EXPECT_EQ(r.gains.provenance.at("rk4_step_s"), "5e-05");
  // The hand-set gains simulate to the end once the step is stable (at 0.2 ms every candidate
  // would have scored "simulation solver_failed"); on this object their first impact still
  // exceeds the sliding limit.
  EXPECT_EQ(r.initial.per_scenario[0].why, "first finger above the sliding limit");
  EXPECT_EQ(r.tuned.per_scenario[0].why.find("simulation"), std::string::npos) << r.tuned.per_scenario[0].why;
}

// A scenario no gains can simulate (a 1e-200 g object collapses CVODE's step at the first
// contact) fails for every candidate. The tuner says which scenario and why, with the failure
// diagnosed (SimOptions::diagnose) instead of counting it silently.
TEST(TuneGains, NamesTheScenariosItsGainsStillFailOnAndWhatIsToBlame) {
  Scenario plain, feather;
  feather.name = "feather";
  feather.mass_g = 1e-200;
  TuneOptions o;
  o.max_evaluations = 21;
  o.jobs = 2;
  o.envelope_max_offset_mm = 2;
  const TuneResult r = TuneGains(Model(), Gains{}, {plain, feather}, o);
  EXPECT_EQ(r.tuned.per_scenario[0].status, SimStatus::kOk);
  EXPECT_EQ(r.tuned.per_scenario[1].status, SimStatus::kSolverFailed);  // RK4: the state became non-finite
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].rfind("scenario feather: RK4 state became non-finite at t = 0.7198", 0), 0u)
      << r.failures[0];
  EXPECT_NE(r.failures[0].find("CVODE BDF fails too"), std::string::npos) << r.failures[0];
  EXPECT_NE(r.failures[0].find("this scenario is out of the simulator's reach"), std::string::npos)
      << r.failures[0];
  // Nothing to say when every scenario runs.
  EXPECT_TRUE(TuneGains(Model(), Gains{}, {plain}, o).failures.empty());
}
