#include "graspkit/control/grasp_sim.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "graspkit/control/grasp_sim_io.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit::control {
namespace {

GraspModel DefaultModel() { return MakeGraspModel(models::FingerModelFile{}); }

SimOptions Quiet() {
  SimOptions o;
  o.output_dt_s = 0;
  return o;
}

// Closed form of the linear finger (no Coulomb friction, no contact) under a constant voltage:
// s(t) = e^{At} s0 + ∫ e^{Aτ} dτ B u, from the exponential of the augmented matrix [[A, Bu], [0, 0]].
Eigen::Matrix<double, 5, 1> FreeMotion(const models::FingerParams& p, double u, double t) {
  const double r = p.screw_r_m_per_rad(), M = p.reflected_mass_kg(), k = p.k_t_Nm_per_A;
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A(0, 0) = -p.R_ohm / p.L_H;
  A(0, 2) = -k / (r * p.L_H);
  A(0, 5) = u / p.L_H;
  A(1, 2) = 1;
  A(2, 0) = k / (r * M);
  A(2, 1) = -p.k_f_N_per_m / M;
  A(2, 2) = -(p.c_N_s_per_m + p.c_f_N_s_per_m) / M;
  A(2, 3) = p.k_f_N_per_m / M;
  A(2, 4) = p.c_f_N_s_per_m / M;
  A(3, 4) = 1;
  A(4, 1) = p.k_f_N_per_m / p.m_tip_kg;
  A(4, 2) = p.c_f_N_s_per_m / p.m_tip_kg;
  A(4, 3) = -p.k_f_N_per_m / p.m_tip_kg;
  A(4, 4) = -p.c_f_N_s_per_m / p.m_tip_kg;
  Eigen::Matrix<double, 6, 1> s0 = Eigen::Matrix<double, 6, 1>::Zero();
  s0(5) = 1.0;
  const Eigen::Matrix<double, 6, 6> E = (A * t).exp();
  return (E * s0).head<5>();
}

// Every integrator, on the same linear problem: the variable-step ones at rtol 1e-10, RK4 at
// 50 µs (its error ∝ h⁴ is then ~1e-9 of the travel).
TEST(GraspSim, LinearFreeMotionMatchesTheClosedForm) {
  for (Integrator integrator :
       {Integrator::kCvodeBdf, Integrator::kCvodeAdams, Integrator::kArkodeErk, Integrator::kRk4}) {
    SCOPED_TRACE(IntegratorName(integrator));
    models::FingerModelFile f;
    f.params.F_c_N = f.params.F_s_N = 0.0;  // friction off: the finger ODE is linear
    const GraspModel model = MakeGraspModel(f);
    Gains g;
    g.approach.mode = ApproachMode::kConstantVoltage;
    g.approach.voltage_V = 1.0;
    Scenario s;
    s.d1_mm = s.d2_mm = 200.0;  // never touches
    s.duration_s = 0.5;
    SimOptions o;
    o.rtol = 1e-10;
    o.integrator = integrator;
    o.rk4_step_s = 5e-5;
    o.output_dt_s = 0.005;
    const SimResult r = SimulateGrasp(model, g, s, o);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_GT(r.series.size(), 90u);
    double max_x = 0, err_x = 0, err_tip = 0, max_v = 0, err_v = 0;
    for (const TimeSample& ts : r.series) {
      const auto exact = FreeMotion(f.params, 1.0, ts.t);
      const double tip1_m = (ts.tip_mm[0] + s.width_mm / 2 + s.d1_mm) * 1e-3;
      max_x = std::max(max_x, std::abs(exact(1)));
      max_v = std::max(max_v, std::abs(exact(4)));
      err_x = std::max(err_x, std::abs(ts.x_mm[0] * 1e-3 - exact(1)));
      err_tip = std::max(err_tip, std::abs(tip1_m - exact(3)));
      err_v = std::max(err_v, std::abs(ts.v_mm_s[0] * 1e-3 - exact(4)));
      // Finger 2 has the same parameters and voltage.
      EXPECT_NEAR(ts.x_mm[1], ts.x_mm[0], 1e-9);
    }
    EXPECT_GT(max_x, 3e-3);  // it really moved (≈ 7.8 mm/s for 0.5 s)
    EXPECT_LT(err_x / max_x, 1e-6);
    EXPECT_LT(err_tip / max_x, 1e-6);
    EXPECT_LT(err_v / max_v, 1e-6);
  }
}

TEST(GraspSim, ResultsConvergeAsTolerancesTighten) {
  const GraspModel model = DefaultModel();
  const Gains g;
  const Scenario s;
  SimOptions o = Quiet();
  o.rtol = 1e-10;
  const SimResult ref = SimulateGrasp(model, g, s, o);
  ASSERT_TRUE(ref.ok()) << ref.message;
  for (Integrator integrator : {Integrator::kCvodeBdf, Integrator::kCvodeAdams, Integrator::kArkodeErk}) {
    SCOPED_TRACE(IntegratorName(integrator));
    o.integrator = integrator;
    std::vector<double> err;
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
      o.rtol = rtol;
      const SimResult r = SimulateGrasp(model, g, s, o);
      ASSERT_TRUE(r.ok()) << r.message;
      err.push_back(std::max(std::abs(r.metrics.t_contact1_s - ref.metrics.t_contact1_s),
                             std::abs(r.metrics.t_contact2_s - ref.metrics.t_contact2_s)));
    }
    EXPECT_LT(err[1], err[0]);
    EXPECT_LE(err[2], err[1]);
    EXPECT_LT(err[2], 1e-7);  // contact instants to 0.1 µs at rtol 1e-8
  }
}

// CVODE gets the exact Jacobian (forward-mode AD of the same equations): it must agree with
// central differences (truncation + round-off ~1e-7 of the row scale), for every pad.
TEST(GraspSim, JacobianMatchesCentralDifferences) {
  for (const char* pad : {"rubber", "acrylic", "gel"}) {
    Scenario s;
    s.pad1 = s.pad2 = pad;
    EXPECT_LT(JacobianCheck(DefaultModel(), s), 1e-6) << pad;
  }
}

// With it, Newton converges without failures at about 1.3 iterations per step.
TEST(GraspSim, NewtonConvergesWithTheExactJacobian) {
  const SimResult r = SimulateGrasp(DefaultModel(), Gains{}, Scenario{}, Quiet());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.stats.nonlinear_failures, 0);
  EXPECT_LT(r.stats.rhs_evals, 1.6 * r.stats.steps);  // no difference-quotient RHS calls
}

// For every variable-step integrator (RK4 cuts its fixed steps at output instants instead).
TEST(GraspSim, EventTimesDoNotMoveWithTheOutputRate) {
  const GraspModel model = DefaultModel();
  for (Integrator integrator : {Integrator::kCvodeBdf, Integrator::kCvodeAdams, Integrator::kArkodeErk}) {
    SCOPED_TRACE(IntegratorName(integrator));
    std::vector<SimResult> runs;
    for (double dt : {0.0, 1e-3, 1.7e-4}) {
      SimOptions o;
      o.integrator = integrator;
      o.output_dt_s = dt;
      runs.push_back(SimulateGrasp(model, Gains{}, Scenario{}, o));
      ASSERT_TRUE(runs.back().ok()) << dt << ": " << runs.back().message;
    }
    for (std::size_t k = 1; k < runs.size(); ++k) {
      ASSERT_EQ(runs[k].events.size(), runs[0].events.size());
      for (std::size_t e = 0; e < runs[0].events.size(); ++e) {
        EXPECT_EQ(runs[k].events[e].what, runs[0].events[e].what);
        // The output grid is read off the interpolant, never a stop: the very same steps and roots.
        EXPECT_EQ(runs[k].events[e].t_s, runs[0].events[e].t_s) << runs[0].events[e].what;
      }
      EXPECT_EQ(runs[k].metrics.t_contact1_s, runs[0].metrics.t_contact1_s);
      EXPECT_EQ(runs[k].metrics.time_to_grip_s, runs[0].metrics.time_to_grip_s);
      EXPECT_EQ(runs[k].stats.steps, runs[0].stats.steps);
      // CVODE's interpolant is its Nordsieck history; ARKODE's Hermite one may evaluate the RHS.
      if (integrator != Integrator::kArkodeErk) {
        EXPECT_EQ(runs[k].stats.rhs_evals, runs[0].stats.rhs_evals);
      }
    }
    EXPECT_GT(runs[2].series.size(), runs[1].series.size());
  }
}

// Thesis §6.3.3 / Fig. 6.8: d1 = 30 mm, d2 = 10 mm, object 50 mm.
TEST(GraspSim, SynchronizationHalvesTheContactLagAndMatchesVelocities) {
  const GraspModel model = DefaultModel();
  Gains sync;  // α_d = 0.75, α_v = 0.1
  Gains none = sync;
  none.approach.alpha_d = none.approach.alpha_v = 0.0;
  const Scenario s;
  const SimResult a = SimulateGrasp(model, sync, s, Quiet());
  const SimResult b = SimulateGrasp(model, none, s, Quiet());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT(a.metrics.contact_lag_s, 0.5 * b.metrics.contact_lag_s)
      << a.metrics.contact_lag_s << " vs " << b.metrics.contact_lag_s;
  EXPECT_LT(a.metrics.velocity_diff_mm_s, b.metrics.velocity_diff_mm_s);
  // Also with finger 2's motor 30 % weaker in torque.
  Scenario mm = s;
  mm.k_t_scale = 0.7;
  const SimResult c = SimulateGrasp(model, sync, mm, Quiet());
  const SimResult d = SimulateGrasp(model, none, mm, Quiet());
  EXPECT_LT(c.metrics.contact_lag_s, 0.5 * d.metrics.contact_lag_s);
  EXPECT_LT(c.metrics.velocity_diff_mm_s, d.metrics.velocity_diff_mm_s);
}

// Fig. 6.9: from touching (d ≈ 0) to 1 N, mismatched motors and pads, a slippery object.
TEST(GraspSim, PositionAndForceControlMovesTheObjectLessThanForceOnly) {
  const GraspModel model = DefaultModel();
  Scenario s;
  s.d1_mm = s.d2_mm = 0.3;
  s.mu_static = s.mu_kinetic = 0.0;
  s.pad2 = "gel";
  s.k_t_scale = 0.6;
  s.duration_s = 2.0;
  Gains pf;
  pf.grip.target_N = 1.0;
  Gains fo = pf;
  fo.grip.beta_d = 0.0;
  const SimResult a = SimulateGrasp(model, pf, s, Quiet());
  const SimResult b = SimulateGrasp(model, fo, s, Quiet());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT(a.metrics.max_object_disp_mm, b.metrics.max_object_disp_mm);
  EXPECT_LT(std::abs(a.metrics.final_object_disp_mm), 0.5 * std::abs(b.metrics.final_object_disp_mm));
  // Both reach the target force.
  EXPECT_FALSE(std::isnan(a.metrics.time_to_grip_s));
  EXPECT_FALSE(std::isnan(b.metrics.time_to_grip_s));
  EXPECT_NEAR(a.metrics.final_force1_N, 1.0, 0.1);
  EXPECT_NEAR(a.metrics.final_force2_N, 1.0, 0.1);
}

// Mean impact over three contact instants a few ms apart: the controller sees the threshold only
// at its 10 ms ticks, so one run's peak also depends on where the touch falls between two ticks.
struct Impact {
  double gauge_N = 0, pad_N = 0;
};
Impact PadImpact(const std::string& pad, double volts) {
  Gains g;
  g.approach.mode = ApproachMode::kConstantVoltage;
  g.approach.voltage_V = volts;
  Impact mean;
  for (double shift_mm : {0.0, 0.02, 0.04}) {
    Scenario s;
    s.d1_mm = 5.0 + shift_mm;  // finger 1 touches alone; finger 2 is far away
    s.d2_mm = 40.0;
    s.pad1 = s.pad2 = pad;
    s.duration_s = 0.3 + 5.0 / (7.8 * volts);
    const SimResult r = SimulateGrasp(DefaultModel(), g, s, Quiet());
    EXPECT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.metrics.first_finger, 1);
    mean.gauge_N += r.metrics.impact_peak1_N / 3;
    mean.pad_N += r.metrics.pad_peak1_N / 3;
  }
  return mean;
}

// Fig. 6.4: the gel sack gives the smallest impact, bare acrylic the largest; faster is harder.
// The impact is the pad force on the object; the 10 Hz gauge reading smooths it away (the thesis
// notes the same in §6.4: "strain gauges could not detect the peak of the impact force").
TEST(GraspSim, ImpactPeakIsOrderedByPadAndGrowsWithApproachSpeed) {
  const Impact acrylic = PadImpact("acrylic", 1.5), rubber = PadImpact("rubber", 1.5), gel = PadImpact("gel", 1.5);
  EXPECT_LT(gel.pad_N, rubber.pad_N);
  EXPECT_LT(rubber.pad_N, acrylic.pad_N);
  for (const std::string pad : {"gel", "acrylic"}) {
    double last = 0;
    for (double v : {0.75, 1.5, 3.0}) {
      const Impact r = PadImpact(pad, v);
      EXPECT_GT(r.pad_N, last) << pad << " " << v << " V";
      EXPECT_GT(r.gauge_N, 0.16);  // the gauge did see the contact
      last = r.pad_N;
    }
  }
}

TEST(GraspSim, FirstFingerHoldsTheHoldForceUntilTheSecondTouches) {
  Gains g;
  g.approach.mode = ApproachMode::kConstantVoltage;
  Scenario s;
  s.d1_mm = 10.0;
  s.d2_mm = 30.0;  // finger 2 arrives ≈ 1.7 s later
  s.duration_s = 4.0;
  const SimResult r = SimulateGrasp(DefaultModel(), g, s, Quiet());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.metrics.first_finger, 1) << r.metrics.time_to_grip_s << " " << r.metrics.final_force1_N << " " << r.metrics.final_force2_N;
  EXPECT_GT(r.metrics.t_grip_start_s - r.metrics.t_detect1_s, 1.0);
  EXPECT_NEAR(r.metrics.hold_mean_N, g.first_contact.hold_N, 0.02);
  EXPECT_LT(r.metrics.hold_max_dev_N, 0.1);
  // ... and then the grip reaches 1.6 N on both.
  EXPECT_FALSE(std::isnan(r.metrics.time_to_grip_s));
  EXPECT_NEAR(r.metrics.final_force1_N, 1.6, 0.16);
  EXPECT_NEAR(r.metrics.final_force2_N, 1.6, 0.16);
}

TEST(GraspSim, UnstableGainsEndWithAClearMessageAndTheTimeReached) {
  Gains g;
  g.u_max_V = 1e7;
  g.grip.pid = {1e4, 1e5, 10.0};
  for (Integrator integrator :
       {Integrator::kCvodeBdf, Integrator::kCvodeAdams, Integrator::kArkodeErk, Integrator::kRk4}) {
    SimOptions o = Quiet();
    o.integrator = integrator;
    const SimResult r = SimulateGrasp(DefaultModel(), g, Scenario{}, o);
    EXPECT_FALSE(r.ok()) << IntegratorName(integrator);
    EXPECT_LT(r.t_reached_s, Scenario{}.duration_s) << IntegratorName(integrator);
    EXPECT_GT(r.t_reached_s, 0.5) << IntegratorName(integrator);  // the approach was fine; the grip blew up
    EXPECT_NE(r.message.find("t = "), std::string::npos) << r.message;
    // The shipped default gains run the same grasp: the failure is the gains'.
    EXPECT_EQ(r.cause, FailureCause::kGains) << r.message;
    EXPECT_NE(r.message.find(
                  "the shipped default gains run the same grasp to t = 3 s: the gains are probably unstable"),
              std::string::npos)
        << r.message;
    // The other integrators have checked their failure against CVODE BDF, which fails too.
    EXPECT_EQ(r.message.find("CVODE BDF fails too") != std::string::npos, integrator != Integrator::kCvodeBdf)
        << r.message;
  }
}

// A failure CVODE BDF shares is blamed by re-running with one thing changed: the shipped default
// gains (do they run this grasp?), then the shipped finger model (do they run this scenario?) or
// the default scenario (do they run this model?). The values below are absurd on purpose: each
// makes BDF's step collapse (CV_CONV_FAILURE at h ≈ 1e-107 s), whatever the gains.
TEST(GraspSim, FailuresAreBlamedOnWhatCausesThem) {
  // What the diagnosis rests on: the shipped gains and model run the default scenario.
  ASSERT_TRUE(SimulateGrasp(DefaultModel(), Gains{}, Scenario{}, Quiet()).ok());
  Scenario feather;
  feather.mass_g = 1e-200;
  const SimResult s = SimulateGrasp(DefaultModel(), Gains{}, feather, Quiet());
  ASSERT_EQ(s.status, SimStatus::kSolverFailed) << s.message;
  EXPECT_EQ(s.cause, FailureCause::kScenario) << s.message;
  EXPECT_NE(s.message.find("these are the shipped default gains and finger model, which run the default "
                           "scenario: this scenario is out of the simulator's reach"),
            std::string::npos)
      << s.message;
  EXPECT_EQ(s.message.find("gains are probably unstable"), std::string::npos) << s.message;
  // With other gains (fine ones) the default gains are tried on it and fail as well.
  Gains other;
  other.approach.pid.kp = 300;
  ASSERT_TRUE(SimulateGrasp(DefaultModel(), other, Scenario{}, Quiet()).ok());
  const SimResult s2 = SimulateGrasp(DefaultModel(), other, feather, Quiet());
  EXPECT_EQ(s2.cause, FailureCause::kScenario) << s2.message;
  EXPECT_NE(
      s2.message.find("the shipped default gains and finger model fail on this scenario as well (at t = 0.7"),
      std::string::npos)
      << s2.message;
  // A fingertip of 1e-200 kg: the shipped gains fail with this model on the default scenario.
  models::FingerModelFile weightless;
  weightless.params.m_tip_kg = 1e-200;
  const SimResult m = SimulateGrasp(MakeGraspModel(weightless), Gains{}, Scenario{}, Quiet());
  ASSERT_EQ(m.status, SimStatus::kSolverFailed) << m.message;
  EXPECT_EQ(m.cause, FailureCause::kModel) << m.message;
  EXPECT_NE(m.message.find("this finger model fails on the default scenario"), std::string::npos)
      << m.message;
  EXPECT_EQ(m.message.find("gains are probably unstable"), std::string::npos) << m.message;
  // RK4 first asks CVODE BDF, which fails too, then the same chain.
  SimOptions rk4 = Quiet();
  rk4.integrator = Integrator::kRk4;
  const SimResult r = SimulateGrasp(DefaultModel(), Gains{}, feather, rk4);
  EXPECT_EQ(r.cause, FailureCause::kScenario) << r.message;
  EXPECT_NE(r.message.find("CVODE BDF fails too"), std::string::npos) << r.message;
  // Undiagnosed (how the tuner's candidates run): the generic hint.
  SimOptions quiet = Quiet();
  quiet.diagnose = false;
  const SimResult q = SimulateGrasp(DefaultModel(), Gains{}, feather, quiet);
  EXPECT_EQ(q.cause, FailureCause::kUnknown);
  EXPECT_NE(q.message.find("gains are probably unstable"), std::string::npos) << q.message;
}

// A Coulomb friction of 1e200 N makes the steps collapse within one controller tick (t stays at
// 0.040006 s). The work caps are checked between ticks and every 256 steps, so the run ends at its
// cap instead of hanging inside the tick (it used to run for hours).
TEST(GraspSim, AStepCollapseInsideATickEndsAtTheWorkCap) {
  models::FingerModelFile sticky;
  sticky.params.F_c_N = 1e200;
  SimOptions o = Quiet();
  o.max_steps = 20'000;
  const SimResult r = SimulateGrasp(MakeGraspModel(sticky), Gains{}, Scenario{}, o);
  EXPECT_EQ(r.status, SimStatus::kWorkLimit) << r.message;
  EXPECT_LT(r.t_reached_s, 0.05);
  EXPECT_LE(r.stats.steps, o.max_steps + 256);
  EXPECT_NE(r.message.find("more than 20000 integrator steps by t = 0.040006 s (of 3 s)"), std::string::npos)
      << r.message;
  o.max_steps = 1'000'000'000;
  o.max_wall_s = 0.2;
  o.stall_steps = 1'000'000'000;  // the stall guard off: the wall-clock cap alone
  const SimResult w = SimulateGrasp(MakeGraspModel(sticky), Gains{}, Scenario{}, o);
  EXPECT_EQ(w.status, SimStatus::kWorkLimit) << w.message;
  EXPECT_NE(w.message.find("wall-clock cap of 0.2 s reached at t = 0.040006 s (of 3 s)"), std::string::npos)
      << w.message;
  EXPECT_LT(w.stats.wall_s, 5.0);  // a generous bound: without the check inside the tick it never returns
}

// A fixed step takes at least duration / step steps. Past the step cap the run is not started: it
// could only end at the cap (a 1e-7 s step ran 5e6 steps to t = 0.5 s first). Within the cap it runs.
TEST(GraspSim, AnRk4StepThatCannotFinishWithinTheStepCapIsNotStarted) {
  SimOptions o = Quiet();
  o.integrator = Integrator::kRk4;
  o.rk4_step_s = 1e-6;
  o.max_steps = 100'000;
  const SimResult r = SimulateGrasp(DefaultModel(), Gains{}, Scenario{}, o);
  EXPECT_EQ(r.status, SimStatus::kWorkLimit) << r.message;
  EXPECT_EQ(
      r.message,
      "the RK4 step of 1e-06 s takes at least 3e+06 steps for the 3 s grasp, more than the cap of 100000: "
      "the step must be above 3e-05 s");
  EXPECT_EQ(r.stats.steps, 0);
  EXPECT_EQ(r.t_reached_s, 0.0);
  EXPECT_EQ(r.cause, FailureCause::kUnknown);  // a work cap, not a failure to diagnose
  // 0.09 s at 1 µs: 90 000 steps and the cuts at ticks and grid points, within the cap.
  Scenario brief;
  brief.duration_s = 0.09;
  const SimResult b = SimulateGrasp(DefaultModel(), Gains{}, brief, o);
  EXPECT_TRUE(b.ok()) << b.message;
  EXPECT_GE(b.stats.steps, 90'000);
  EXPECT_LE(b.stats.steps, o.max_steps);
}

// With the default caps the same collapse is caught by the stall guard: 1e5 steps that leave t
// where it was (it took 5e6 steps and 12.5 s to reach the step cap). It is a solver failure, and
// the diagnosis blames the finger model, which fails with the shipped gains too.
TEST(GraspSim, AStepCollapseIsASolverFailureBlamedOnWhatCausesIt) {
  models::FingerModelFile sticky;
  sticky.params.F_c_N = 1e200;
  const SimOptions o = Quiet();
  const SimResult r = SimulateGrasp(MakeGraspModel(sticky), Gains{}, Scenario{}, o);
  EXPECT_EQ(r.status, SimStatus::kSolverFailed) << r.message;
  EXPECT_EQ(r.cause, FailureCause::kModel) << r.message;
  EXPECT_NE(r.message.find("the step size collapsed ("), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(" steps did not advance t) at t = 0.040006 s (of 3 s)"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("check the model for an extreme value"), std::string::npos) << r.message;
  // Caught within two windows of stall_steps (the first holds the steps before the collapse).
  EXPECT_LE(r.stats.steps, 2 * o.stall_steps + 512);
  EXPECT_GE(r.stats.steps, o.stall_steps);
  // A valid extreme does not stall: a 10 µs controller period restarts CVODE 1e5 times a second
  // (762 990 steps in 3 s; here the first 1.2 s, through both contacts).
  Gains fast;
  fast.period_s = 1e-5;
  Scenario first;
  first.duration_s = 1.2;
  const SimResult f = SimulateGrasp(DefaultModel(), fast, first, o);
  EXPECT_TRUE(f.ok()) << f.message;
  EXPECT_GT(f.stats.steps, 2 * o.stall_steps);
}

// A gauge low-pass of 5 kHz is a real mode at λ = −2π·5000 s⁻¹, far faster than the finger's (≈ 2.6e3
// rad/s in contact). RK4 is stable for h·|λ| < 2.785 (real axis): h < 88.7 µs. At the default 0.2 ms it
// diverges with gains that are fine; the failure must say so, not blame the gains.
TEST(GraspSim, Rk4StepBeyondItsStabilityLimitIsToldFromUnstableGains) {
  Scenario s;
  s.gauge_lowpass_hz = 5000;
  const double lambda = 2 * M_PI * s.gauge_lowpass_hz;
  SimOptions o = Quiet();
  o.integrator = Integrator::kRk4;
  ASSERT_GT(o.rk4_step_s * lambda, 2.785);
  const SimResult r = SimulateGrasp(DefaultModel(), Gains{}, s, o);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.cause, FailureCause::kIntegrator);
  EXPECT_NE(r.message.find("CVODE BDF runs the same grasp to t = 3 s"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("RK4 step (0.2 ms) is too large"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("gains are probably unstable"), std::string::npos) << r.message;
  // Without the check the message keeps the generic hint (the tuner's candidates run this way).
  o.diagnose = false;
  const SimResult quiet = SimulateGrasp(DefaultModel(), Gains{}, s, o);
  EXPECT_FALSE(quiet.ok());
  EXPECT_EQ(quiet.cause, FailureCause::kUnknown);
  EXPECT_NE(quiet.message.find("gains are probably unstable"), std::string::npos) << quiet.message;
  // Inside the limit RK4 runs it and agrees with CVODE on the contact instants.
  o.rk4_step_s = 5e-5;
  ASSERT_LT(o.rk4_step_s * lambda, 2.785);
  const SimResult rk = SimulateGrasp(DefaultModel(), Gains{}, s, o);
  ASSERT_TRUE(rk.ok()) << rk.message;
  const SimResult cv = SimulateGrasp(DefaultModel(), Gains{}, s, Quiet());
  ASSERT_TRUE(cv.ok()) << cv.message;
  EXPECT_NEAR(rk.metrics.t_contact1_s, cv.metrics.t_contact1_s, 1e-6);
  EXPECT_NEAR(rk.metrics.t_contact2_s, cv.metrics.t_contact2_s, 1e-6);
}

TEST(GraspSim, NonsenseScenariosAreRefused) {
  Scenario s;
  s.mass_g = -1;
  EXPECT_THROW(SimulateGrasp(DefaultModel(), Gains{}, s, Quiet()), InputError);
  s = Scenario{};
  s.offset_mm = -31;  // finger 1 (30 mm away) would start inside the object
  EXPECT_THROW(SimulateGrasp(DefaultModel(), Gains{}, s, Quiet()), InputError);
  Gains g;
  g.period_s = 0;
  EXPECT_THROW(SimulateGrasp(DefaultModel(), g, Scenario{}, Quiet()), InputError);
  // An RK4 step below round-off of t would never advance (it used to hang inside the first tick).
  SimOptions o = Quiet();
  o.integrator = Integrator::kRk4;
  for (double h : {1e-300, 1e-8, 0.0, 0.02}) {
    o.rk4_step_s = h;
    EXPECT_THROW(SimulateGrasp(DefaultModel(), Gains{}, Scenario{}, o), InputError) << h;
  }
}

TEST(GraspSim, Rk4BaselineAgreesWithCvode) {
  SimOptions o = Quiet();
  o.rtol = 1e-9;
  const SimResult cv = SimulateGrasp(DefaultModel(), Gains{}, Scenario{}, o);
  o.integrator = Integrator::kRk4;
  o.rk4_step_s = 2e-5;
  const SimResult rk = SimulateGrasp(DefaultModel(), Gains{}, Scenario{}, o);
  ASSERT_TRUE(cv.ok() && rk.ok()) << rk.message;
  EXPECT_NEAR(rk.metrics.t_contact1_s, cv.metrics.t_contact1_s, 1e-5);
  EXPECT_NEAR(rk.metrics.t_contact2_s, cv.metrics.t_contact2_s, 1e-5);
  EXPECT_EQ(rk.metrics.t_grip_start_s, cv.metrics.t_grip_start_s);
}

// The alternatives integrate the same hybrid system: on the default grasp (contacts, a slip,
// grip, 300 ZOH ticks) their events and figures of merit agree with a tight BDF run.
TEST(GraspSim, AdamsAndErkAgreeWithBdf) {
  SimOptions o = Quiet();
  o.rtol = 1e-10;
  const SimResult ref = SimulateGrasp(DefaultModel(), Gains{}, Scenario{}, o);
  ASSERT_TRUE(ref.ok()) << ref.message;
  for (Integrator integrator : {Integrator::kCvodeAdams, Integrator::kArkodeErk}) {
    SCOPED_TRACE(IntegratorName(integrator));
    o.integrator = integrator;
    o.rtol = 1e-8;
    const SimResult r = SimulateGrasp(DefaultModel(), Gains{}, Scenario{}, o);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.integrator, integrator);
    EXPECT_NEAR(r.metrics.t_contact1_s, ref.metrics.t_contact1_s, 1e-8);
    EXPECT_NEAR(r.metrics.t_contact2_s, ref.metrics.t_contact2_s, 1e-8);
    EXPECT_EQ(r.metrics.t_grip_start_s, ref.metrics.t_grip_start_s);  // the same controller tick
    EXPECT_EQ(r.metrics.time_to_grip_s, ref.metrics.time_to_grip_s);
    EXPECT_NEAR(r.metrics.impact_peak1_N, ref.metrics.impact_peak1_N, 1e-6);
    EXPECT_NEAR(r.metrics.impact_peak2_N, ref.metrics.impact_peak2_N, 1e-6);
    EXPECT_NEAR(r.metrics.max_object_disp_mm, ref.metrics.max_object_disp_mm, 1e-6);
    EXPECT_EQ(r.metrics.slips, ref.metrics.slips);
    EXPECT_EQ(r.stats.jac_evals, 0);  // neither needs a Jacobian
  }
}

TEST(GraspSim, IntegratorNamesRoundTrip) {
  for (Integrator i :
       {Integrator::kCvodeBdf, Integrator::kCvodeAdams, Integrator::kArkodeErk, Integrator::kRk4})
    EXPECT_EQ(IntegratorFromName(IntegratorName(i)), i);
  EXPECT_THROW(IntegratorFromName("euler"), std::invalid_argument);
}

TEST(GraspSim, SweepIsReentrantAndIndependentOfThreads) {
  const auto entries = LoadSweep(GRASPKIT_SOURCE_DIR "/control/defaults/scenarios.yaml", Scenario{}, Gains{});
  ASSERT_GE(entries.size(), 10u);
  std::vector<SweepEntry> few(entries.begin(), entries.begin() + 4);
  const auto one = RunSweep(DefaultModel(), few, Quiet(), 1, false);
  const auto two = RunSweep(DefaultModel(), few, Quiet(), 2, false);
  for (std::size_t k = 0; k < few.size(); ++k) {
    ASSERT_TRUE(one[k].ok()) << one[k].message;
    EXPECT_EQ(one[k].metrics.t_contact1_s, two[k].metrics.t_contact1_s);
    EXPECT_EQ(one[k].metrics.max_object_disp_mm, two[k].metrics.max_object_disp_mm);
    EXPECT_EQ(one[k].stats.steps, two[k].stats.steps);
  }
  EXPECT_EQ(entries[1].gains.approach.alpha_d, 0.0);  // the overlay reached the gains
  EXPECT_EQ(entries[1].scenario.d1_mm, 30.0);
}

}  // namespace
}  // namespace graspkit::control

namespace graspkit::control {
namespace {

TEST(GraspSim, SweepGoesOnPastABadEntry) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_sweep_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "format: grasp-scenarios/1\nscenarios:\n"
                                   "  - {name: heavy-nonsense, object: {mass_g: -1}}\n"
                                   "  - {name: short, duration_s: 0.2}\n"
                                   "  - {name: slick, table: {mu_static: 0.3}}\n";
  const auto entries = LoadSweep(dir / "s.yaml", Scenario{}, Gains{});
  ASSERT_EQ(entries.size(), 3u);
  // An entry that breaks a relation with the base scenario's value quotes both values: the base's
  // mu_kinetic 0.4 is above the entry's mu_static.
  ASSERT_TRUE(entries[2].error);
  EXPECT_EQ(entries[2].error->line(), 5u);
  EXPECT_EQ(entries[2].error->field(), "table.mu_kinetic");
  EXPECT_EQ(entries[2].error->message(), "must be in [0, mu_static = 0.3], got 0.4");
  ASSERT_TRUE(entries[0].error);
  EXPECT_EQ(entries[0].error->line(), 3u);  // the entry's own line: overlaid nodes have none
  EXPECT_EQ(entries[0].error->field(), "object.mass_g");
  EXPECT_EQ(entries[0].error->message(), "must be finite and > 0, got -1");
  const auto res = RunSweep(MakeGraspModel(models::FingerModelFile{}), entries, SimOptions{}, 1, false);
  EXPECT_EQ(res[0].status, SimStatus::kInputError);
  EXPECT_TRUE(res[1].ok()) << res[1].message;
  EXPECT_EQ(res[1].scenario, "short");
  // A misspelt key in an entry or its gains is that entry's error, at the entry's line.
  std::ofstream(dir / "k.yaml") << "format: grasp-scenarios/1\nscenarios:\n  - {name: ok}\n"
                                   "  - {name: typo, object: {mas_g: 500}}\n"
                                   "  - {name: gtypo, gains: {grip: {targetN: 2}}}\n";
  const auto typos = LoadSweep(dir / "k.yaml", Scenario{}, Gains{});
  ASSERT_EQ(typos.size(), 3u);
  EXPECT_FALSE(typos[0].error);
  ASSERT_TRUE(typos[1].error);
  EXPECT_EQ(typos[1].error->line(), 4u);
  EXPECT_EQ(typos[1].error->field(), "object.mas_g");
  ASSERT_TRUE(typos[2].error);
  EXPECT_EQ(typos[2].error->line(), 5u);
  EXPECT_EQ(typos[2].error->field(), "gains.grip.targetN");
  // Duplicate names would overwrite each other's folders: refused.
  std::ofstream(dir / "d.yaml") << "format: grasp-scenarios/1\nscenarios:\n  - {name: a}\n  - {name: a}\n";
  EXPECT_THROW(LoadSweep(dir / "d.yaml", Scenario{}, Gains{}), InputError);
}

}  // namespace
}  // namespace graspkit::control
