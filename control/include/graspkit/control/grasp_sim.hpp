#pragma once
// Two-finger grasp simulation (thesis §6.2–6.3): the continuous plant — two ball-screw fingers
// (models/finger.hpp, each with its own parameters and pad), the strain gauges' analog 10 Hz
// low-pass, and the object sliding on the table with Coulomb stick–slip — is integrated by CVODE
// (BDF, dense direct linear solver, exact Jacobian by forward-mode AD; or, by SimOptions::integrator,
// CVODE Adams, ARKODE's explicit RK or a fixed-step RK4, with the same events). Pad contact, stick→slip,
// slip→stick and tipping are root-found events followed by CVodeReInit; the controller is a
// zero-order hold at its period, reached exactly through CVodeSetStopTime, and the BDF history is
// restarted at every tick whose voltage changed (measured: letting the error control absorb the
// jump in di/dt instead costs ~30 % more steps and fails at rtol 1e-8).
//
// Plant state (SI, 14 values): finger 1 [i, x, v, y, w], finger 2 [i, x, v, y, w] (each in its
// own closing coordinate), gauge filter outputs φ1, φ2 [N], object displacement X and velocity V
// along finger 1's closing direction.
//   pad penetration  δ1 = y1 − X − d1,   δ2 = y2 + X − d2      (d_i the initial gaps)
//   pad forces       F_i = CalcPadForce(δ_i, δ̇_i)               (Hunt–Crossley)
//   gauge filter     τ φ̇_i = k_f (x_i − y_i) − φ_i,   τ = 1 / (2π f_c)
//   object, slip     m V̇ = F1 − F2 − s μ_k m g        (s = slip direction)
//   object, stick    V = 0, while |F1 − F2| ≤ μ_s m g
//   tipping          |F1 − F2| h_c > m g W / 2        (moment about the base edge; flagged)
//
// Controller (zero-order hold, period T):
//   approach  u_i = PID(e_si), e_si = d̂_i + a + α_d (d̂_i − d̂_j) + α_v (ḋ_i − ḋ_j)   (eq. 6.7;
//             a = aim_mm) from vision distances (25 Hz, latency) advanced by the encoders, or a
//             constant voltage;
//   first contact (filtered gauge > threshold): that finger holds hold_N with a force PID
//             until the other one touches;
//   grip      u_i = PID(e_fi), e_fi = β_d d_i + β_f (F* − f_i)   (eq. 6.8; d_i = tip position at
//             first touch − tip position now, from the encoder minus the gauge's beam deflection);
//   done      both forces within tolerance of F* for settle_s (the grip law keeps running).
//
// Reentrant: no globals, one SUNContext per call, so a tuner may call it from many threads.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "graspkit/control/gains.hpp"
#include "graspkit/control/scenario.hpp"
#include "graspkit/models/finger.hpp"
#include "graspkit/models/finger_model_io.hpp"

namespace graspkit::control {

/// The two fingers as identified (finger 1 closes from the left, finger 2 from the right).
struct GraspModel {
  std::array<models::FingerParams, 2> fingers;
};
/// Both fingers from one identified model file; `finger2` (optional) gives finger 2 its own.
GraspModel MakeGraspModel(const models::FingerModelFile& finger1, const models::FingerModelFile* finger2 = nullptr);

/// All four run the same plant, events, sensors and controller; only the time stepping differs.
enum class Integrator {
  kCvodeBdf,    ///< CVODE, variable-step variable-order BDF, dense Newton, exact Jacobian — the default
  kCvodeAdams,  ///< CVODE, Adams–Moulton (orders 1–12) with fixed-point iteration: no Jacobian
  kArkodeErk,   ///< ARKODE ERKStep, adaptive explicit Cash–Karp 5(4): a one-step method with error control
  kRk4,  ///< fixed-step classical Runge–Kutta (rk4_step_s; no error control): the benchmark's baseline
};
/// "bdf", "adams", "erk", "rk4" (IntegratorNames(), in the enum's order).
const char* IntegratorName(Integrator i);
const NameList& IntegratorNames();
/// Inverse of IntegratorName; throws std::invalid_argument naming the accepted values.
Integrator IntegratorFromName(const std::string& name);

struct SimOptions {
  Integrator integrator = Integrator::kCvodeBdf;
  /// Relative tolerance of the variable-step integrators (CVODE, ARKODE); absolute tolerances are rtol × a
  /// typical scale per state (0.1 A, 1 mm, 1 mm/s, 0.1 N). 1e-6 puts contact instants within ~2e-8 s and tips
  /// within ~3e-6 mm of a tight reference (~16 k steps per 3 s grasp); 1e-4 within ~6e-7 s at half the steps.
  double rtol = 1e-6;
  /// Step of the RK4 alternative. 0.25 ms already matches CVODE at rtol 1e-6 on the default grasp
  /// (events and trajectories, bench/simulate_bench); 0.2 ms keeps a margin and is stable for all
  /// shipped pads (fastest mode ≈ 2.6e3 rad/s). Steps are cut only at events, ticks, frames and
  /// the 0.5 ms metrics grid (choose 0.5 ms / n to keep them whole).
  double rk4_step_s = 2e-4;
  double output_dt_s = 1e-3;     ///< time-series spacing (dense output, does not change the steps); 0 = none
  bool reinit_at_ticks = true;   ///< CVodeReInit at every controller tick (the ZOH input jumps there)
  long max_steps = 5'000'000;    ///< total integrator steps before giving up
  long max_events = 20'000;      ///< root-found events before giving up (chattering guard)
  double max_wall_s = 120.0;     ///< wall-clock cap of one run
  /// Stall guard: `stall_steps` steps that together advance t by less than `stall_span_s` end the
  /// run as a solver failure (kSolverFailed, diagnosed like one). A step size collapsed toward zero
  /// (a finger model with F_c = 1e200 N: 1e5 steps do not move t at all) would otherwise take 12 s
  /// to reach max_steps. A run resolving 1e11 Hz for 1e5 steps is not one that finishes (3 s of it
  /// would take 3e11 steps); the valid extremes tried advance ≥ 0.08 s per 1e5 steps.
  long stall_steps = 100'000;
  double stall_span_s = 1e-6;
  double stroke_mm = 80.0;       ///< a finger beyond this travel has diverged
  double impact_window_s = 0.1;  ///< impact peak: from contact to this long after the finger switched law
  /// When a run fails or diverges, find what is to blame (SimResult::cause) and say it in the
  /// message. RK4: the same grasp under CVODE BDF tells a step beyond RK4's stability limit from
  /// the rest. A failure CVODE BDF shares is re-run under BDF with the shipped default gains, then
  /// with the shipped finger model or the default scenario, which tells unstable gains from a
  /// scenario or finger model out of the simulator's reach. Costs a few extra runs, only on failure.
  bool diagnose = true;
  bool IsValid(std::string* why) const;
};

enum class SimStatus {
  kOk,
  kSolverFailed,  ///< CVODE (or RK4) could not continue; SimResult::cause says what is to blame
  kDiverged,      ///< a finger left its stroke or a state became non-finite
  kWorkLimit,     ///< step, event or wall-clock cap reached
  kInputError,    ///< (sweeps only) the entry's scenario or gains could not be used
};
const char* SimStatusName(SimStatus s);

/// What a failed run is blamed on, by re-running it with one thing changed (SimOptions::diagnose).
enum class FailureCause {
  kUnknown,     ///< not diagnosed, a check hit a work cap, or no single culprit
  kIntegrator,  ///< CVODE BDF runs the same grasp: RK4's step is too large (or Adams/ERK not stable)
  kGains,       ///< the shipped default gains run the same grasp: the gains are probably unstable
  kScenario,    ///< the shipped default gains and finger model fail on this scenario as well
  kModel,  ///< the shipped default gains run the default scenario with the shipped model, not with this one
};

enum class GraspMode { kApproach = 0, kFirstContact = 1, kGrip = 2, kDone = 3 };
const char* GraspModeName(GraspMode m);

/// Figures of merit (NaN where they do not apply, e.g. a finger never touched).
struct SimMetrics {
  double t_contact1_s = NAN, t_contact2_s = NAN;  ///< true pad contact instants (root-found)
  int first_finger = 0;                           ///< 1, 2, or 0 (no contact)
  double contact_lag_s = NAN;                     ///< |t_contact1 − t_contact2|
  double v_contact1_mm_s = NAN, v_contact2_mm_s = NAN;  ///< tip closing speed at own contact
  double velocity_diff_mm_s = NAN;                ///< |v1 − v2| of the tips at the first touch (Fig. 6.8b)
  double t_detect1_s = NAN, t_detect2_s = NAN;    ///< controller saw the threshold
  double impact_peak1_N = NAN, impact_peak2_N = NAN;  ///< peak filtered gauge force after contact (Fig. 6.4)
  double pad_peak1_N = NAN, pad_peak2_N = NAN;    ///< peak true pad force over the same window
  /// Peak true pad force of a finger while it alone touches the object (before the other
  /// finger's contact): above μ_s m g it pushes the object along the table.
  double solo_peak1_N = NAN, solo_peak2_N = NAN;
  double hold_mean_N = NAN, hold_max_dev_N = NAN; ///< first finger's filtered force while holding
  double max_object_disp_mm = 0.0;                ///< max |X| over the run
  double final_object_disp_mm = 0.0;
  double grip_object_disp_mm = 0.0;              ///< max object motion after the grip started (Fig. 6.9)
  bool tipped = false;
  double t_tipped_s = NAN;
  double t_grip_start_s = NAN;                    ///< second contact detected, grip law starts
  double time_to_grip_s = NAN;                    ///< first instant both forces stay within tolerance for settle_s
  double final_force1_N = NAN, final_force2_N = NAN;
  int slips = 0;                                  ///< stick→slip transitions of the object
};

struct SolverStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, error_test_failures = 0, nonlinear_failures = 0;
  long root_evals = 0, events = 0, reinits = 0;
  double wall_s = 0.0;
};

struct TimeSample {
  double t;
  GraspMode mode;
  std::array<double, 2> x_mm, tip_mm, v_mm_s, gap_mm, gauge_N, measured_N, pad_N, u_V;
  double object_x_mm, object_v_mm_s;
  bool sticking;
};

struct SimEvent {
  double t_s;
  std::string what;  ///< "contact finger 1", "slip +", "stick", "tipped", "mode grip", ...
};

struct SimResult {
  SimStatus status = SimStatus::kOk;
  std::string message;     ///< empty when ok; else what failed and at which time
  double t_reached_s = 0;  ///< simulated time at the end
  std::string scenario;    ///< scenario name
  Integrator integrator = Integrator::kCvodeBdf;  ///< what stepped it
  SimMetrics metrics;
  SolverStats stats;
  std::vector<TimeSample> series;  ///< every output_dt_s (empty if output_dt_s = 0)
  std::vector<SimEvent> events;
  /// What a failure is blamed on (SimOptions::diagnose); kUnknown when ok or undiagnosed.
  FailureCause cause = FailureCause::kUnknown;
  bool ok() const { return status == SimStatus::kOk; }
};

/// Runs one grasp. Throws InputError for an invalid scenario or gains (names the field);
/// numerical failure is not an exception: it is reported in the result with the time reached.
SimResult SimulateGrasp(const GraspModel& model, const Gains& gains, const Scenario& scenario,
                        const SimOptions& options = SimOptions{});

/// Largest deviation of the plant's analytic Jacobian (forward-mode AD, what CVODE is given) from
/// central differences, relative to each row's largest entry, at two representative states
/// (both pads pressed with the object slipping; one finger free with the object stuck). For tests.
double JacobianCheck(const GraspModel& model, const Scenario& scenario);

}  // namespace graspkit::control
