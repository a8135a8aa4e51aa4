#pragma once
// Gain tuning (thesis ch. 6 made systematic): minimise a weighted cost of the grasp simulation's
// figures of merit over a set of scenarios with the simplex optimizers (Box's complex, which
// handles the gain bounds), subject to constraints, and write everything the next stages need
// into gains.yaml.
//
// Cost of one scenario (each term normalised by a "just acceptable" scale, so 1 = acceptable):
//   J_s = w_lag  · lag / 20 ms  +  w_dv · |v1 − v2| at contact / 5 mm/s
//       + w_disp · max object displacement / 1 mm  +  w_impact · (impact peak − hold)+ / 0.1 N
//       + w_time · time to grip / 1 s
// Constraints (violations are penalties far larger than any admissible cost, so the complex
// retreats from them): the object never tips; the first finger's force stays below the object's
// sliding limit μ_s m g until the second contact; the simulation succeeds and the grip is reached.
//   J = mean_s (J_s + penalty · violations_s); a run that fails counts kFailedRunViolations,
//   more than any completed run can collect.
// Variables: log10 of every PID gain and β_d (gains span decades); α_d, α_v and the approach's
// aim depth linearly (a shallower aim arrives slower: smaller impact, longer approach).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "graspkit/control/gains.hpp"
#include "graspkit/control/grasp_sim.hpp"
#include "graspkit/control/scenario.hpp"

namespace graspkit::control {

/// Violations a failed (or diverged, or capped) simulation counts: one more than the 5 a completed
/// run can collect at most (no contact ×2, no second contact, no grip, tipped).
inline constexpr int kFailedRunViolations = 6;

struct TuneWeights {
  double lag = 1.0;
  double velocity_diff = 1.0;
  double displacement = 2.0;
  double impact = 1.0;
  double time_to_grip = 0.5;
  double penalty = 100.0;  ///< per violated constraint (tip, slide, failure, no grip)
};

/// The scenario set of the tuning (thesis §6.3: the positioning leaves up to ±10–15 mm; pads of
/// Fig. 6.4; motors that differ, §6.1; sensor noise).
struct ScenarioSetOptions {
  int count = 8;
  double max_offset_mm = 15.0;
  double max_mismatch = 0.2;          ///< finger 2's k_t, R, friction scaled in [1 − m, 1 + m]
  double max_noise_scale = 2.0;       ///< sensor noise scaled in [0.5, max]
  std::vector<std::string> pads = {"acrylic", "rubber", "gel"};
  std::uint64_t seed = 1;
  double duration_s = 3.0;
  /// False (with the reason) for a set that cannot be drawn: count < 1, max_offset_mm outside
  /// [0, 245] mm (the fingers start max_offset + 10 mm away, and 2·245 + 10 = 500 mm is the
  /// furthest a scenario may start), max_mismatch outside [0, 1), max_noise_scale below 0.5, an
  /// unknown or no pad, duration outside (0, 600] s.
  bool IsValid(std::string* why) const;
};

/// Deterministic for the seed; throws InputError for invalid options. Offsets are stratified over [−max,
/// +max] so a small set covers it.
std::vector<Scenario> MakeScenarioSet(const Scenario& base, const ScenarioSetOptions& options);
/// Reads a scenarios list (grasp-scenarios/1, as `grasp simulate --sweep`) overlaying `base`.
std::vector<Scenario> LoadScenarioSet(const std::filesystem::path& path, const Scenario& base);

/// The fewest cost evaluations a tuning can take: 2n + 1 for the n = 10 tuned gains (the Box
/// complex's first vertices, eq. 3.17).
inline constexpr std::int64_t kMinTuneEvaluations = 21;

struct TuneOptions {
  TuneWeights weights;
  std::int64_t max_evaluations = 150;  ///< cost evaluations (each = one simulation per scenario)
  std::uint64_t seed = 1;              ///< Box complex initialisation (eq. 3.17)
  int jobs = 0;                        ///< threads over scenarios (0 = all cores)
  bool show_progress = true;
  // Limits of the robustness envelope (the hand-off tolerance to the positioning).
  double envelope_max_disp_mm = 1.0;
  double envelope_max_lag_s = 0.05;
  double envelope_step_mm = 0.5;
  double envelope_max_offset_mm = 25.0;
  /// How closely the tuner's RK4 must reproduce CVODE BDF's score of each scenario with the
  /// starting gains (|ΔJ_s| ≤ this × (1 + |J_s|), and the same violations); see StableTuningSim.
  double rk4_score_tolerance = 0.01;
  /// output_dt_s is forced to 0 (no time series while tuning). RK4 at 0.2 ms by default: on the
  /// thesis's plant it is ≈ 8× faster than CVODE BDF at matching accuracy (bench/simulate_bench);
  /// TuneGains checks the step against CVODE first (StableTuningSim).
  SimOptions sim = [] {
    SimOptions o;
    o.integrator = Integrator::kRk4;
    return o;
  }();
  bool IsValid(std::string* why) const;
};

struct ScenarioScore {
  double cost = 0;
  int violations = 0;
  std::string why;  ///< the violated constraints, comma-separated
  SimStatus status = SimStatus::kOk;  ///< how the simulation ended
};

struct Evaluation {
  double cost = 0;                  ///< J
  double mean_scenario_cost = 0;    ///< mean J_s without penalties
  int violations = 0;
  std::vector<ScenarioScore> per_scenario;
};

/// J for `gains` on `scenarios` (simulations in parallel over scenarios, results independent of
/// jobs).
Evaluation EvaluateGains(const GraspModel& model, const Gains& gains, const std::vector<Scenario>& scenarios,
                         const TuneWeights& weights, const SimOptions& sim, int jobs);

/// One line per scenario whose simulation failed or diverged in `ev` (EvaluateGains of `gains`),
/// "scenario NAME: <message>", the run repeated with SimOptions::diagnose to say what is to blame:
/// the gains, or a scenario or finger model no gains would rescue (the tuner's candidates run
/// undiagnosed). Empty when none failed.
std::vector<std::string> DiagnoseFailures(const GraspModel& model, const Gains& gains,
                                          const std::vector<Scenario>& scenarios, const Evaluation& ev,
                                          const SimOptions& sim);

/// Largest |object offset| such that every offset of at most that size (both signs, in steps)
/// keeps the max displacement and the contact lag within the limits. 0 if even a centred object
/// fails.
double RobustnessEnvelopeMm(const GraspModel& model, const Gains& gains, const Scenario& base,
                            const TuneOptions& options);

/// The simulation options to tune with. For RK4 (the tuner's default) the fixed step is checked
/// against CVODE BDF on the starting `gains`: it is halved, up to five times, until RK4 scores
/// every scenario as BDF does (the same violations, the cost within options.rk4_score_tolerance,
/// 1 %, of 1 + |J_s|), with `options.weights` and `options.sim.rk4_step_s` to start from. A finger
/// model stiffer than the thesis's, a fast gauge filter or a very light object needs a smaller step
/// than 0.2 ms, for stability or for accuracy. Scenarios where BDF itself fails are skipped. `note`
/// (if given) says what was changed and stays empty when nothing was. Throws InputError naming the
/// scenario when even 1/32 of the step disagrees.
SimOptions StableTuningSim(const GraspModel& model, const Gains& gains,
                           const std::vector<Scenario>& scenarios, const TuneOptions& options,
                           std::string* note = nullptr);

struct TuneResult {
  Gains gains;                 ///< tuned, with provenance and the hand-off tolerance filled in
  SimOptions sim;              ///< what the candidates were simulated with (StableTuningSim)
  std::string sim_note;        ///< non-empty when the RK4 step had to be reduced
  Evaluation initial, tuned;   ///< on the tuning scenarios
  std::vector<std::string> failures;  ///< DiagnoseFailures of the tuned gains on the tuning scenarios
  double envelope_mm = 0;
  std::int64_t evaluations = 0;
  int iterations = 0;
  std::string termination;
  double seconds = 0;
  double evaluations_per_s = 0;
};

/// Tunes starting from `start` (its threshold/hold are kept: they come from the human data).
TuneResult TuneGains(const GraspModel& model, const Gains& start, const std::vector<Scenario>& scenarios,
                     const TuneOptions& options);

}  // namespace graspkit::control
