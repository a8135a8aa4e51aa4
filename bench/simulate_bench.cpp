// Real-time factor of a 3 s two-finger grasp (the shipped default scenario and gains) with CVODE
// (BDF, dense, exact Jacobian; rtol 1e-6 is the default), against the same simulation — same
// plant, events, controller — with a fixed-step RK4 at matching accuracy, in one process.
//
// Accuracy of a run = its largest deviation from a reference run (CVODE at rtol 1e-11, itself
// checked against RK4 at h = 12.5 µs): contact instants and time to grip [s], and, on a 1 ms grid,
// fingertip positions [mm] and filtered gauge forces [N]. The RK4 step is the largest of
// 0.5 ms / n (n = 1, 2, …: steps that never get split by the 0.5 ms metrics grid, so h is the step
// really taken) whose errors are all at most CVODE's. Timings are the best CPU time of repeated
// runs without a time series (as the tuner runs them); the machine may be shared, so the
// CPU-time ratio is the figure to quote. Also prints the same comparison at rtol 1e-4 and 1e-8,
// and at rtol 1e-2: far looser than any use needs, it shows the floor the 300 controller ticks
// put under CVODE (each ZOH tick is a CVodeReInit, and BDF restarts at order 1 from a small
// step), which no plant or tolerance choice removes. The same comparison for the two other
// SUNDIALS methods the simulator offers — CVODE Adams–Moulton (fixed-point iteration, no
// Jacobian) and ARKODE's explicit Cash–Karp 5(4), a one-step method whose step survives a tick —
// at rtol 1e-4, 1e-6 and 1e-8, shows the gap is not BDF's alone.
// Target (issue #6): CVODE ≥ 1000× real time and faster than RK4.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "graspkit/control/grasp_sim.hpp"

namespace gc = graspkit::control;

namespace {

const gc::GraspModel& Model() {
  static const gc::GraspModel m = gc::MakeGraspModel(graspkit::models::FingerModelFile{});
  return m;
}

gc::SimOptions Options(gc::Integrator integ, double rtol, double h, double output_dt) {
  gc::SimOptions o;
  o.integrator = integ;
  o.rtol = rtol;
  o.rk4_step_s = h;
  o.output_dt_s = output_dt;
  return o;
}
gc::SimOptions Cvode(double rtol, double output_dt = 0) { return Options(gc::Integrator::kCvodeBdf, rtol, 2e-4, output_dt); }
gc::SimOptions Variable(gc::Integrator integ, double rtol, double output_dt = 0) {
  return Options(integ, rtol, 2e-4, output_dt);
}
gc::SimOptions Rk4(double h, double output_dt = 0) { return Options(gc::Integrator::kRk4, 1e-6, h, output_dt); }

gc::SimResult Run(const gc::SimOptions& o) { return gc::SimulateGrasp(Model(), gc::Gains{}, gc::Scenario{}, o); }

struct Errors {
  double event_s = INFINITY, tip_mm = INFINITY, force_N = INFINITY;
  bool AtMost(const Errors& o) const { return event_s <= o.event_s && tip_mm <= o.tip_mm && force_N <= o.force_N; }
};

Errors Compare(const gc::SimResult& r, const gc::SimResult& ref) {
  Errors e;
  if (!r.ok() || r.series.size() != ref.series.size()) return e;
  const auto& a = r.metrics;
  const auto& b = ref.metrics;
  e.event_s = std::max({std::abs(a.t_contact1_s - b.t_contact1_s), std::abs(a.t_contact2_s - b.t_contact2_s),
                        std::abs(a.time_to_grip_s - b.time_to_grip_s)});
  e.tip_mm = e.force_N = 0;
  for (std::size_t k = 0; k < r.series.size(); ++k)
    for (int i = 0; i < 2; ++i) {
      e.tip_mm = std::max(e.tip_mm, std::abs(r.series[k].tip_mm[i] - ref.series[k].tip_mm[i]));
      e.force_N = std::max(e.force_N, std::abs(r.series[k].gauge_N[i] - ref.series[k].gauge_N[i]));
    }
  return e;
}

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double BestCpu(const gc::SimOptions& o, int reps) {
  double best = INFINITY;
  for (int k = 0; k < reps; ++k) {
    const double t0 = CpuSeconds();
    const gc::SimResult r = Run(o);
    benchmark::DoNotOptimize(r.metrics.contact_lag_s);
    best = std::min(best, CpuSeconds() - t0);
  }
  return best;
}

void PrintErrors(const Errors& e) {
  std::printf("errors: events %.2e s, tips %.2e mm, forces %.2e N", e.event_s, e.tip_mm, e.force_N);
}

struct Matched {
  double h = NAN;
  gc::SimResult rk;
  Errors err;
};

// The largest RK4 step 0.5 ms / n at least as accurate as `target` on every measure.
Matched MatchRk4(const Errors& target, const gc::SimResult& ref, bool verbose) {
  Matched m;
  for (int n = 1; n <= 64; ++n) {
    const double h = 5e-4 / n;
    const gc::SimResult rk = Run(Rk4(h, 1e-3));
    const Errors e = Compare(rk, ref);
    if (verbose) {
      std::printf("  RK4 h = %.4g ms: %s, ", 1e3 * h, gc::SimStatusName(rk.status));
      PrintErrors(e);
      std::printf("\n");
    }
    if (e.AtMost(target)) {
      m.h = h;
      m.rk = rk;
      m.err = e;
      return m;
    }
  }
  return m;
}

double g_rk4_step = 5e-4;

void BM_GraspCvode(benchmark::State& state) {
  const auto o = Cvode(1e-6);
  for (auto _ : state) benchmark::DoNotOptimize(Run(o).stats.steps);
  state.counters["real_time_factor"] = benchmark::Counter(3.0 * static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate);
}

void BM_GraspRk4(benchmark::State& state) {
  const auto o = Rk4(g_rk4_step);
  for (auto _ : state) benchmark::DoNotOptimize(Run(o).stats.steps);
  state.counters["real_time_factor"] = benchmark::Counter(3.0 * static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  const gc::SimResult ref = Run(Cvode(1e-11, 1e-3));
  const Errors ref_check = Compare(Run(Rk4(1.25e-5, 1e-3)), ref);
  std::printf("reference CVODE rtol 1e-11: %ld steps; against RK4 h = 12.5 us: ", ref.stats.steps);
  PrintErrors(ref_check);
  std::printf("\n\n");

  double ratio_default = NAN;
  // Each variable-step integrator at each tolerance against the RK4 step that matches it.
  struct Case {
    gc::Integrator integ;
    double rtol;
  };
  std::vector<Case> cases;
  for (const double rtol : {1e-6, 1e-4, 1e-8, 1e-2}) cases.push_back({gc::Integrator::kCvodeBdf, rtol});
  for (const double rtol : {1e-4, 1e-6, 1e-8})
    for (gc::Integrator integ : {gc::Integrator::kCvodeAdams, gc::Integrator::kArkodeErk})
      cases.push_back({integ, rtol});
  for (const Case& c : cases) {
    const double rtol = c.rtol;
    const bool main_case = c.integ == gc::Integrator::kCvodeBdf && rtol == 1e-6;
    const gc::SimResult cv = Run(Variable(c.integ, rtol, 1e-3));
    const Errors e_cv = Compare(cv, ref);
    std::printf("%s rtol %.0e: %ld steps, %ld RHS evaluations, %ld Jacobian evaluations, %ld restarts, ",
                gc::IntegratorName(c.integ), rtol, cv.stats.steps, cv.stats.rhs_evals, cv.stats.jac_evals,
                cv.stats.reinits);
    PrintErrors(e_cv);
    std::printf("\n");
    const Matched m = MatchRk4(e_cv, ref, main_case);
    if (std::isnan(m.h)) {
      std::printf("  no RK4 step down to 7.8 us is as accurate\n\n");
      continue;
    }
    const double t_cv = BestCpu(Variable(c.integ, rtol), main_case ? 7 : 3);
    const double t_rk = BestCpu(Rk4(m.h), main_case ? 7 : 3);
    std::printf("  matched RK4 h = %.4g ms: %ld steps, %ld RHS evaluations, ", 1e3 * m.h, m.rk.stats.steps,
                m.rk.stats.rhs_evals);
    PrintErrors(m.err);
    std::printf(
        "\n  3 s grasp, best CPU time: %s %.2f ms (%.0fx real time), RK4 %.2f ms (%.0fx real time); "
        "%s/RK4 speed ratio %.2f\n\n",
        gc::IntegratorName(c.integ), 1e3 * t_cv, 3.0 / t_cv, 1e3 * t_rk, 3.0 / t_rk,
        gc::IntegratorName(c.integ), t_rk / t_cv);
    if (main_case) {
      g_rk4_step = m.h;
      ratio_default = t_rk / t_cv;
    }
  }
  benchmark::RegisterBenchmark("grasp_3s/cvode_bdf_rtol1e-6", BM_GraspCvode)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("grasp_3s/rk4_matched", BM_GraspRk4)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nDefault settings (rtol 1e-6): CVODE is %.2fx as fast as RK4 at matching accuracy (target: > 1, and >= 1000x real time)\n",
              ratio_default);
  return 0;
}
