#include "graspkit/control/tune.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "graspkit/control/grasp_sim_io.hpp"
#include "graspkit/control/optim/optimizer.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/progress.hpp"

namespace graspkit::control {
namespace {

constexpr double kG = 9.81;

// The tuned variables and their bounds. Gains span decades, so they are tuned in log10.
struct Var {
  const char* name;
  double lo, hi;
  bool log;
};
constexpr Var kVars[] = {
    {"approach.kp", 1.0, 4.0, true},   {"approach.ki", -1.0, 3.0, true}, {"approach.alpha_d", 0.0, 2.0, false},
    {"approach.alpha_v", 0.0, 0.5, false}, {"first_contact.kp", -2.0, 1.5, true}, {"first_contact.ki", -2.0, 2.0, true},
    {"grip.kp", -2.0, 1.5, true},      {"grip.ki", -2.0, 2.0, true},     {"grip.beta_d", 1.0, 4.0, true},
    {"approach.aim_mm", 0.2, 5.0, false},
};
constexpr int kNumVars = sizeof(kVars) / sizeof(kVars[0]);
static_assert(kMinTuneEvaluations == 2 * kNumVars + 1, "tune.hpp names the fewest evaluations");

double* Field(Gains& g, int i) {
  switch (i) {
    case 0: return &g.approach.pid.kp;
    case 1: return &g.approach.pid.ki;
    case 2: return &g.approach.alpha_d;
    case 3: return &g.approach.alpha_v;
    case 4: return &g.first_contact.pid.kp;
    case 5: return &g.first_contact.pid.ki;
    case 6: return &g.grip.pid.kp;
    case 7: return &g.grip.pid.ki;
    case 8: return &g.grip.beta_d;
    default: return &g.approach.aim_mm;
  }
}

optim::Vector ToVector(Gains g) {
  optim::Vector x(kNumVars);
  for (int i = 0; i < kNumVars; ++i) {
    const double v = *Field(g, i);
    double z = kVars[i].log ? std::log10(std::max(v, 1e-12)) : v;
    x[i] = std::clamp(z, kVars[i].lo, kVars[i].hi);
  }
  return x;
}

Gains FromVector(const optim::Vector& x, Gains g) {
  for (int i = 0; i < kNumVars; ++i) *Field(g, i) = kVars[i].log ? std::pow(10.0, x[i]) : x[i];
  g.approach.mode = ApproachMode::kSyncPid;
  return g;
}

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  // Portable mapping (std::uniform_real_distribution differs across standard libraries).
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

ScenarioScore Score(const SimResult& r, const Scenario& s, const Gains& g, const TuneWeights& w) {
  ScenarioScore sc;
  sc.status = r.status;
  auto violate = [&](const std::string& why) {
    ++sc.violations;
    if (!sc.why.empty()) sc.why += ", ";
    sc.why += why;
  };
  if (!r.ok()) {
    // Worse than any run that completes (the most a completed one collects is 5: no contact ×2,
    // no second contact, no grip, tipped), so the optimizer never trades a grasp that works
    // badly for gains the simulator cannot run; it counted 1, below a grasp that did not grip.
    // Not more: a completed run's graded slide term can exceed it (a first finger at 6× the
    // sliding limit), but a failure priced above everything makes the tuner flee a scenario no
    // gains can run into gains that touch nothing. Measured with plain + a 1e-200 g feather
    // (tune_test's set) and a 1e4 cost per failure: tuned to violations 8 (no contact in either),
    // where 6 tunes plain and reports feather as out of the simulator's reach.
    violate(std::string("simulation ") + SimStatusName(r.status));
    sc.violations = kFailedRunViolations;
    return sc;
  }
  const SimMetrics& m = r.metrics;
  auto term = [](double v, double scale) { return std::isfinite(v) ? std::abs(v) / scale : 0.0; };
  sc.cost += w.lag * term(m.contact_lag_s, 0.020);
  sc.cost += w.velocity_diff * term(m.velocity_diff_mm_s, 5.0);
  sc.cost += w.displacement * term(m.max_object_disp_mm, 1.0);
  // The first finger's true pad force while it alone touches: its impact peak above the hold
  // force is the "impact" term, and above μ_s m g it slides the object (a constraint).
  const double solo = m.first_finger == 1 ? m.solo_peak1_N : m.first_finger == 2 ? m.solo_peak2_N : NAN;
  if (std::isfinite(solo)) sc.cost += w.impact * std::max(0.0, solo - g.first_contact.hold_N) / 0.1;
  if (std::isfinite(m.time_to_grip_s)) sc.cost += w.time_to_grip * m.time_to_grip_s / 1.0;
  else violate("no grip");
  if (!std::isfinite(m.t_contact1_s) && !std::isfinite(m.t_contact2_s)) {
    // Never reaching the object is the worst outcome: worse than any grasp that touches.
    violate("no contact");
    violate("no contact");
  }
  if (!std::isfinite(m.t_contact2_s) || !std::isfinite(m.t_contact1_s)) violate("no second contact");
  if (m.tipped) violate("tipped");
  const double slide_limit = s.mu_static * s.mass_g * 1e-3 * kG;
  if (std::isfinite(solo) && solo > slide_limit) {
    violate("first finger above the sliding limit");
    // Graded beyond the step, so the optimizer sees which way is better inside the violation.
    sc.cost += w.penalty * (solo - slide_limit) / slide_limit;
  }
  return sc;
}

SimOptions QuietSim(SimOptions o) {
  o.output_dt_s = 0.0;
  o.diagnose = false;  // StableTuningSim has checked the step; failing candidates cost no diagnosing reruns
  return o;
}

}  // namespace

bool TuneOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (max_evaluations < kMinTuneEvaluations)
    return fail("max_evaluations must be at least 2n + 1 = " + std::to_string(kMinTuneEvaluations) +
                " (the complex's first vertices), got " + std::to_string(max_evaluations));
  if (jobs < 0) return fail("jobs must be >= 0");
  if (!(envelope_step_mm > 0) || !(envelope_max_offset_mm > 0)) return fail("envelope step and max offset must be > 0");
  if (!(envelope_max_disp_mm > 0) || !(envelope_max_lag_s > 0)) return fail("envelope limits must be > 0");
  if (!(rk4_score_tolerance > 0)) return fail("rk4_score_tolerance must be > 0");
  return sim.IsValid(why);
}

bool ScenarioSetOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  const auto show = [](double v) {  // FormatNumber writes NaN as "" (an empty CSV cell)
    return std::isnan(v) ? std::string("nan") : FormatNumber(v);
  };
  if (count < 1) return fail("count must be >= 1, got " + std::to_string(count));
  if (!(max_offset_mm >= 0.0 && max_offset_mm <= 245.0))
    return fail("max_offset_mm must be in [0, 245] mm, got " + show(max_offset_mm));
  if (!(max_mismatch >= 0.0 && max_mismatch < 1.0))
    return fail("max_mismatch must be in [0, 1), got " + show(max_mismatch));
  if (!(max_noise_scale >= 0.5) || !std::isfinite(max_noise_scale))
    return fail("max_noise_scale must be finite and >= 0.5, got " + show(max_noise_scale));
  if (pads.empty()) return fail("pads must name at least one pad");
  for (const std::string& p : pads)
    if (!IsPadName(p)) return fail("pads: '" + p + "' unknown (" + PadNameList() + ")");
  if (!(duration_s > 0.0 && duration_s <= 600.0))
    return fail("duration_s must be in (0, 600], got " + show(duration_s));
  return true;
}

std::vector<Scenario> MakeScenarioSet(const Scenario& base, const ScenarioSetOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError("scenario set options", 0, "", why);
  std::mt19937_64 rng(o.seed);
  std::vector<Scenario> out;
  // Offsets are measured from a symmetric start (both fingers max_offset + 10 mm from a centred
  // object) so that ±max_offset keeps both fingers outside the object.
  const double start_gap_mm = std::max(base.d1_mm, o.max_offset_mm + 10.0);
  for (int k = 0; k < o.count; ++k) {
    Scenario s = base;
    s.name = "tune-" + std::to_string(o.seed) + "-" + std::to_string(k);
    // Stratified offsets: one per equal-width stratum of [−max, max], jittered inside it.
    const double lo = -o.max_offset_mm + 2.0 * o.max_offset_mm * k / o.count;
    const double hi = lo + 2.0 * o.max_offset_mm / o.count;
    s.offset_mm = Uniform(rng, lo, hi);
    s.d1_mm = s.d2_mm = start_gap_mm;
    s.pad1 = o.pads[static_cast<std::size_t>(rng() % o.pads.size())];
    s.pad2 = o.pads[static_cast<std::size_t>(rng() % o.pads.size())];
    s.k_t_scale = Uniform(rng, 1.0 - o.max_mismatch, 1.0 + o.max_mismatch);
    s.R_scale = Uniform(rng, 1.0 - o.max_mismatch, 1.0 + o.max_mismatch);
    s.friction_scale = Uniform(rng, 1.0 - o.max_mismatch, 1.0 + o.max_mismatch);
    const double noise = Uniform(rng, 0.5, o.max_noise_scale);
    s.gauge_noise_N = base.gauge_noise_N * noise;
    s.vision_noise_mm = base.vision_noise_mm * noise;
    s.seed = rng();
    s.duration_s = o.duration_s;
    out.push_back(s);
  }
  return out;
}

std::vector<Scenario> LoadScenarioSet(const std::filesystem::path& path, const Scenario& base) {
  std::vector<Scenario> out;
  for (const SweepEntry& e : LoadSweep(path, base, Gains{})) {
    if (e.error) throw *e.error;
    out.push_back(e.scenario);
  }
  if (out.empty()) throw InputError(path.string(), 0, "scenarios", "no scenarios in the file");
  return out;
}

SimOptions StableTuningSim(const GraspModel& model, const Gains& gains,
                           const std::vector<Scenario>& scenarios, const TuneOptions& options,
                           std::string* note) {
  const SimOptions& sim = options.sim;
  const TuneWeights& weights = options.weights;
  const int jobs = options.jobs;
  if (sim.integrator != Integrator::kRk4) return sim;
  const std::size_t n = scenarios.size();
  tbb::task_arena arena(jobs > 0 ? jobs : tbb::task_arena::automatic);
  auto run_all = [&](const SimOptions& o) {
    std::vector<SimResult> runs(n);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, n,
                        [&](std::size_t i) { runs[i] = SimulateGrasp(model, gains, scenarios[i], o); });
    });
    return runs;
  };
  // CVODE BDF gives the scores the fixed step must reproduce. At rtol 1e-8: at its default 1e-6 its
  // own score error (up to 4e-3 on the generated sets) is as large as RK4's at 0.2 ms.
  SimOptions o = QuietSim(sim);
  SimOptions bdf = o;
  bdf.integrator = Integrator::kCvodeBdf;
  bdf.rtol = 1e-8;
  const std::vector<SimResult> ref = run_all(bdf);
  std::vector<ScenarioScore> ref_score(n);
  for (std::size_t i = 0; i < n; ++i) ref_score[i] = Score(ref[i], scenarios[i], gains, weights);
  constexpr int kMaxHalvings = 5;
  for (int halvings = 0;; ++halvings) {
    const std::vector<SimResult> rk = run_all(o);
    std::string why;  // the first scenario the step gets wrong
    for (std::size_t i = 0; i < n && why.empty(); ++i) {
      if (!ref[i].ok()) continue;  // CVODE itself failed or hit a cap there: no reference
      if (!rk[i].ok()) {
        why = "diverged on scenario " + scenarios[i].name + " where CVODE BDF does not";
        continue;
      }
      const ScenarioScore sc = Score(rk[i], scenarios[i], gains, weights);
      const double tol = options.rk4_score_tolerance * (1.0 + std::abs(ref_score[i].cost));
      if (sc.why != ref_score[i].why || std::abs(sc.cost - ref_score[i].cost) > tol)
        why = "scores scenario " + scenarios[i].name + " " + FormatNumber(sc.cost) +
              (sc.why.empty() ? "" : " (" + sc.why + ")") + " where CVODE BDF scores " +
              FormatNumber(ref_score[i].cost) +
              (ref_score[i].why.empty() ? "" : " (" + ref_score[i].why + ")");
    }
    if (why.empty()) break;
    if (halvings == kMaxHalvings)
      throw InputError(
          "tune scenarios", 0, "",
          "the tuner's RK4 at a step of " + FormatNumber(1e3 * o.rk4_step_s) + " ms still " + why);
    if (note != nullptr && note->empty())
      *note = "RK4 step " + FormatNumber(1e3 * sim.rk4_step_s) + " ms " + why;
    o.rk4_step_s *= 0.5;
  }
  if (note != nullptr && !note->empty()) *note += "; tuned with " + FormatNumber(1e3 * o.rk4_step_s) + " ms";
  SimOptions stable = sim;
  stable.rk4_step_s = o.rk4_step_s;
  return stable;
}

Evaluation EvaluateGains(const GraspModel& model, const Gains& gains, const std::vector<Scenario>& scenarios,
                         const TuneWeights& weights, const SimOptions& sim, int jobs) {
  Evaluation ev;
  ev.per_scenario.resize(scenarios.size());
  const SimOptions quiet = QuietSim(sim);
  tbb::task_arena arena(jobs > 0 ? jobs : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, scenarios.size(), [&](std::size_t i) {
      const SimResult r = SimulateGrasp(model, gains, scenarios[i], quiet);
      ev.per_scenario[i] = Score(r, scenarios[i], gains, weights);
    });
  });
  double sum = 0, pen = 0;
  for (const auto& s : ev.per_scenario) {
    sum += s.cost;
    pen += weights.penalty * s.violations;
    ev.violations += s.violations;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, scenarios.size()));
  ev.mean_scenario_cost = sum / n;
  ev.cost = (sum + pen) / n;
  return ev;
}

std::vector<std::string> DiagnoseFailures(const GraspModel& model, const Gains& gains,
                                          const std::vector<Scenario>& scenarios, const Evaluation& ev,
                                          const SimOptions& sim) {
  SimOptions o = sim;
  o.output_dt_s = 0.0;
  o.diagnose = true;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scenarios.size() && i < ev.per_scenario.size(); ++i) {
    const SimStatus st = ev.per_scenario[i].status;
    if (st != SimStatus::kSolverFailed && st != SimStatus::kDiverged) continue;
    out.push_back("scenario " + scenarios[i].name + ": " +
                  SimulateGrasp(model, gains, scenarios[i], o).message);
  }
  return out;
}

double RobustnessEnvelopeMm(const GraspModel& model, const Gains& gains, const Scenario& base,
                            const TuneOptions& options) {
  std::vector<double> offsets;
  for (double off = 0.0; off <= options.envelope_max_offset_mm + 1e-9; off += options.envelope_step_mm) offsets.push_back(off);
  // Each offset is tried toward both fingers; an offset that would put a finger inside the
  // object ends the envelope there.
  std::vector<int> pass(offsets.size(), 0);
  const SimOptions quiet = QuietSim(options.sim);
  tbb::task_arena arena(options.jobs > 0 ? options.jobs : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, offsets.size(), [&](std::size_t i) {
      bool ok = true;
      for (double sign : {1.0, -1.0}) {
        Scenario s = base;
        s.offset_mm = sign * offsets[i];
        s.name = "envelope";
        std::string why;
        if (!s.IsValid(&why)) {
          ok = false;
          break;
        }
        const SimResult r = SimulateGrasp(model, gains, s, quiet);
        const SimMetrics& m = r.metrics;
        ok = ok && r.ok() && !m.tipped && std::isfinite(m.contact_lag_s) && m.contact_lag_s <= options.envelope_max_lag_s &&
             m.max_object_disp_mm <= options.envelope_max_disp_mm && std::isfinite(m.time_to_grip_s);
        if (!ok) break;
      }
      pass[i] = ok ? 1 : 0;
    });
  });
  double envelope = 0.0;
  for (std::size_t i = 0; i < offsets.size() && pass[i]; ++i) envelope = offsets[i];
  return pass.empty() || !pass[0] ? 0.0 : envelope;
}

TuneResult TuneGains(const GraspModel& model, const Gains& start, const std::vector<Scenario>& scenarios,
                     const TuneOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("tune options", 0, "", why);
  if (scenarios.empty()) throw InputError("tune scenarios", 0, "", "no scenarios to tune on");
  const auto t0 = std::chrono::steady_clock::now();
  TuneResult res;
  TuneOptions o = options;
  o.sim = StableTuningSim(model, start, scenarios, options, &res.sim_note);
  res.sim = o.sim;
  res.initial = EvaluateGains(model, start, scenarios, o.weights, o.sim, o.jobs);

  optim::Problem problem;
  problem.lower.resize(kNumVars);
  problem.upper.resize(kNumVars);
  for (int i = 0; i < kNumVars; ++i) {
    problem.lower[i] = kVars[i].lo;
    problem.upper[i] = kVars[i].hi;
  }
  optim::Options opt;
  opt.method = optim::Method::kBoxComplex;
  opt.complex.seed = options.seed;
  opt.stopping.max_evaluations = options.max_evaluations;
  opt.stopping.cost_spread = 1e-4;
  opt.stopping.x_spread = 1e-3;
  opt.record_trace = false;

  Progress progress("tune", static_cast<std::size_t>(options.max_evaluations), options.show_progress ? -1 : 0);
  const optim::Summary summary = optim::Minimize(
      [&](const optim::Vector& x) {
        const double c = EvaluateGains(model, FromVector(x, start), scenarios, o.weights, o.sim, o.jobs).cost;
        progress.Tick();
        return c;
      },
      ToVector(start), opt, problem);
  progress.Finish();

  Gains best = FromVector(summary.best_x, start);
  res.tuned = EvaluateGains(model, best, scenarios, o.weights, o.sim, o.jobs);
  if (res.tuned.cost > res.initial.cost) {  // never hand back something worse than the start
    best = start;
    res.tuned = res.initial;
  }
  res.failures = DiagnoseFailures(model, best, scenarios, res.tuned, o.sim);
  // The envelope is measured on the nominal grasp the positioning hands over: matched motors, the
  // first scenario's object and pads, both fingers starting the same distance from a centred object.
  Scenario base = scenarios.front();
  base.offset_mm = 0.0;
  base.k_t_scale = base.R_scale = base.friction_scale = 1.0;
  base.d1_mm = base.d2_mm = 0.5 * (scenarios.front().d1_mm + scenarios.front().d2_mm);
  res.envelope_mm = RobustnessEnvelopeMm(model, best, base, o);
  if (res.envelope_mm > 0) best.positioning.handoff_tolerance_mm = res.envelope_mm;
  best.provenance["envelope_mm"] = FormatNumber(res.envelope_mm);
  best.provenance["scenarios"] = std::to_string(scenarios.size());
  best.provenance["cost"] = FormatNumber(res.tuned.cost);
  best.provenance["initial_cost"] = FormatNumber(res.initial.cost);
  best.provenance["violations"] = std::to_string(res.tuned.violations);
  best.provenance["seed"] = std::to_string(options.seed);
  best.provenance["evaluations"] = std::to_string(summary.evaluations);
  best.provenance["optimizer"] = std::string(optim::MethodName(opt.method)) + ", " +
                                 std::string(optim::TerminationName(summary.termination));
  if (o.sim.integrator == Integrator::kRk4) best.provenance["rk4_step_s"] = FormatNumber(o.sim.rk4_step_s);
  best.provenance["source"] = "grasp tune";
  res.gains = best;
  res.evaluations = summary.evaluations;
  res.iterations = summary.iterations;
  res.termination = std::string(optim::TerminationName(summary.termination));
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.evaluations_per_s = res.seconds > 0 ? static_cast<double>(summary.evaluations) / res.seconds : 0.0;
  return res;
}

}  // namespace graspkit::control
