// Real-time factor of a 3 s two-finger grasp (the shipped default scenario and gains) with CVODE
// (BDF, dense, rtol 1e-6), against the same simulation — same plant, events, controller — with a
// fixed-step RK4 whose step is chosen so that it is at least as accurate as CVODE: accuracy is
// the largest error of the two contact instants and the time to grip against a CVODE run at
// rtol 1e-11. Prints both real-time factors and their ratio (target: CVODE ≥ 1000× real time and
// faster than RK4).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "graspkit/control/grasp_sim.hpp"

namespace gc = graspkit::control;

namespace {

const gc::GraspModel& Model() {
  static const gc::GraspModel m = gc::MakeGraspModel(graspkit::models::FingerModelFile{});
  return m;
}

gc::SimOptions Options(gc::Integrator integ, double rtol, double h) {
  gc::SimOptions o;
  o.integrator = integ;
  o.rtol = rtol;
  o.rk4_step_s = h;
  o.output_dt_s = 0;  // metrics only, as the tuner runs it
  return o;
}

double Error(const gc::SimResult& r, const gc::SimResult& ref) {
  if (!r.ok()) return INFINITY;
  const auto& a = r.metrics;
  const auto& b = ref.metrics;
  return std::max({std::abs(a.t_contact1_s - b.t_contact1_s), std::abs(a.t_contact2_s - b.t_contact2_s),
                   std::abs(a.time_to_grip_s - b.time_to_grip_s)});
}

double BestWall(const gc::SimOptions& o, int reps) {
  double best = INFINITY;
  for (int k = 0; k < reps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const gc::SimResult r = gc::SimulateGrasp(Model(), gc::Gains{}, gc::Scenario{}, o);
    benchmark::DoNotOptimize(r.metrics.contact_lag_s);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

double g_rk4_step = 2e-5;

void BM_GraspCvode(benchmark::State& state) {
  const auto o = Options(gc::Integrator::kCvodeBdf, 1e-6, 2e-5);
  for (auto _ : state) benchmark::DoNotOptimize(gc::SimulateGrasp(Model(), gc::Gains{}, gc::Scenario{}, o).stats.steps);
  state.counters["real_time_factor"] = benchmark::Counter(3.0 * static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate);
}

void BM_GraspRk4(benchmark::State& state) {
  const auto o = Options(gc::Integrator::kRk4, 1e-6, g_rk4_step);
  for (auto _ : state) benchmark::DoNotOptimize(gc::SimulateGrasp(Model(), gc::Gains{}, gc::Scenario{}, o).stats.steps);
  state.counters["real_time_factor"] = benchmark::Counter(3.0 * static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  const gc::Scenario sc;
  const gc::SimResult ref = gc::SimulateGrasp(Model(), gc::Gains{}, sc, Options(gc::Integrator::kCvodeBdf, 1e-11, 2e-5));
  const gc::SimResult cv = gc::SimulateGrasp(Model(), gc::Gains{}, sc, Options(gc::Integrator::kCvodeBdf, 1e-6, 2e-5));
  const double err_cv = Error(cv, ref);
  std::printf("CVODE rtol 1e-6: %ld steps, %ld RHS evaluations, error %.3g s\n", cv.stats.steps, cv.stats.rhs_evals, err_cv);
  // Largest RK4 step (halving from 0.4 ms, near its stability limit) that is as accurate.
  gc::SimResult rk;
  for (double h = 4e-4; h > 1e-7; h /= 2) {
    rk = gc::SimulateGrasp(Model(), gc::Gains{}, sc, Options(gc::Integrator::kRk4, 1e-6, h));
    const double e = Error(rk, ref);
    std::printf("RK4 h = %.3g s: %s, error %.3g s\n", h, gc::SimStatusName(rk.status), e);
    g_rk4_step = h;
    if (e <= err_cv) break;
  }
  benchmark::RegisterBenchmark("grasp_3s/cvode_bdf", BM_GraspCvode)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("grasp_3s/rk4_matched", BM_GraspRk4)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const double w_cv = BestWall(Options(gc::Integrator::kCvodeBdf, 1e-6, 2e-5), 5);
  const double w_rk = BestWall(Options(gc::Integrator::kRk4, 1e-6, g_rk4_step), 3);
  std::printf("\n3 s grasp, best of runs: CVODE %.2f ms (%.0fx real time), RK4 h = %.3g s %.2f ms (%.0fx real time)\n",
              1e3 * w_cv, 3.0 / w_cv, g_rk4_step, 1e3 * w_rk, 3.0 / w_rk);
  std::printf("CVODE is %.2fx faster than RK4 at matching accuracy (RK4: %ld steps, %ld RHS evaluations)\n",
              w_rk / w_cv, rk.stats.steps, rk.stats.rhs_evals);
  return 0;
}
