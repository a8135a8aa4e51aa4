#include "graspkit/control/tune.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>

#include "graspkit/control/tune_run.hpp"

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
