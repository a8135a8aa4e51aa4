// Tuning throughput (issue #9): cost evaluations per second of the gain tuner with 1 and 2
// threads over the scenarios, in one run, and the ratio. One evaluation = one grasp simulation
// per scenario (8 scenarios, 3 s each, RK4 at 0.2 ms).
#include <chrono>
#include <cstdio>

#include "graspkit/control/tune.hpp"

using namespace graspkit::control;

int main() {
  const GraspModel model = MakeGraspModel(graspkit::models::FingerModelFile{});
  ScenarioSetOptions so;
  so.count = 8;
  const auto scenarios = MakeScenarioSet(Scenario{}, so);
  TuneOptions t;
  const int evals = 6;
  double rate[3] = {0, 0, 0};
  for (int jobs : {1, 2}) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    double sink = 0;
    for (int k = 0; k < evals; ++k) {
      Gains g;
      g.approach.pid.kp *= 1.0 + 0.01 * k;  // a different point each time, as the optimizer asks
      sink += EvaluateGains(model, g, scenarios, t.weights, t.sim, jobs).cost;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    rate[jobs] = evals / wall;
    std::printf("jobs %d: %d evaluations (%d simulations) in %.2f s wall, %.2f s CPU -> %.2f evaluations/s "
                "(%.1f simulated s per wall s; cost sum %.3f)\n",
                jobs, evals, evals * so.count, wall, cpu, rate[jobs], evals * so.count * 3.0 / wall, sink);
  }
  std::printf("speed-up jobs 2 / jobs 1: %.2fx\n", rate[2] / rate[1]);
  return 0;
}
