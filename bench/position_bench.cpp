// Positioning benchmarks (issue 8):
//  1. rendering + cost of one 320x240 frame (target: <= 1 ms), per target object;
//  2. in the same run, NLopt's Nelder–Mead (LN_NELDERMEAD) against our strategies on the same
//     robot cost, joints 1,2,3,5,6, one robot move per evaluation, 150 moves each, from each
//     Table 4.3 start: the cup (combined cost; S, M, GN), the four-dot target (points cost;
//     B, Mi, GN, and ViSP's calibrated IBVS, which is given the true model) and the screw (eq. 4.1
//     + axis + grey-level moments; B, GN). NLopt runs through world::RunNloptNelderMead, the
//     function the Table 4.3 experiment uses. "first" is the
//     first move within the target, 2 mm and 0.5 deg (-1: never);
//  3. B from 40 starts jittered about the Table 4.3 ones: how typical the four are (the screw:
//     34/44 within 40 moves; 19/44 with full re-probes, ServoOptions::reprobe_keeps_last_step off).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "graspkit/control/image_cost.hpp"
#include "graspkit/world/servo/nlopt_baseline.hpp"
#include "graspkit/world/servo/tasks.hpp"
#include "graspkit/world/servo/visp_ibvs.hpp"
#include "graspkit/world/sim_arm.hpp"

namespace gw = graspkit::world;
namespace gc = graspkit::control;

namespace {

void BM_RenderAndCost(benchmark::State& state) {
  // 4: the teapot again, with the moments cost of the 24-goal test's B.
  const char* targets[] = {"cup", "screw", "four_dots", "teapot", "teapot"};
  gw::TaskOptions o;
  o.task = state.range(0) == 2 ? gw::Task::kPosition6 : (state.range(0) >= 3 ? gw::Task::kGoals24 : gw::Task::kApproach5);
  o.target = targets[state.range(0)];
  if (o.task == gw::Task::kGoals24) o.camera_space = true;
  const gw::TaskSetup s = gw::MakeTask(o);
  gc::CostOptions c = s.cost;
  if (c.kind != gc::CostKind::kDots && c.kind != gc::CostKind::kSsd) c.kind = gc::CostKind::kCombined;
  if (state.range(0) == 4) c.kind = gc::CostKind::kMoments;
  const gc::ImageCost cost(c, s.goal_image);
  gw::SimulatedArm arm(s.arm, s.intrinsics, gw::MakeTargetScene(s.target, s.world_T_object), s.start);
  gw::Joints q = s.goal_joints;
  double sum = 0;
  for (auto _ : state) {
    q[0] += 1e-4;  // a new pose every frame
    const cv::Mat img = arm.RenderAt(q);
    sum += cost.Evaluate(img).cost;
  }
  benchmark::DoNotOptimize(sum);
  state.SetLabel(std::string(targets[state.range(0)]) + " " + gc::CostKindName(c.kind));
}
BENCHMARK(BM_RenderAndCost)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

int FirstWithin(const std::vector<double>& mm, const std::vector<double>& deg) {
  for (std::size_t k = 0; k < mm.size() && k < deg.size(); ++k)
    if (mm[k] <= 2.0 && deg[k] <= 0.5) return static_cast<int>(k) + 1;
  return -1;
}

void CompareWithNlopt() {
  std::printf("Same cost per target, joints 1,2,3,5,6, 150 robot moves (first = first move within 2 mm, 0.5 deg):\n");
  std::printf("%-10s %-6s %-22s %10s %10s %10s %6s %6s\n", "target", "start", "optimizer", "cost", "error_mm", "error_deg",
              "moves", "first");
  for (const char* target : {"cup", "four_dots", "screw"}) {
    const bool dots = std::string(target) == "four_dots";
    const bool screw = std::string(target) == "screw";
    for (int i = 0; i < 4; ++i) {
      gw::TaskOptions o;
      o.task = gw::Task::kApproach5;
      o.target = target;
      o.index = i;
      const gw::TaskSetup s = gw::MakeTask(o);
      gw::NloptOptions no;
      no.max_moves = 150;
      const gw::PositioningResult n = gw::RunNloptNelderMead(s, no);  // the shared baseline (world_servo)
      std::printf("%-10s %-6d %-22s %10.4g %10.2f %10.2f %6d %6d\n", target, i + 1, "NLopt LN_NELDERMEAD", n.final_cost,
                  n.position_error_mm, n.angle_error_deg, n.robot_moves,
                  FirstWithin(n.position_error_trace_mm, n.angle_error_trace_deg));
      const std::vector<const char*> methods = dots    ? std::vector<const char*>{"B", "Mi", "GN", "IBVS"}
                                               : screw ? std::vector<const char*>{"B", "GN"}
                                                       : std::vector<const char*>{"S", "M", "GN"};
      for (const char* m : methods) {
        gw::PositioningSettings st;
        st.method = m;
        st.max_moves = 150;
        const gw::PositioningResult r = gw::RunPositioning(s, st);
        const std::string name = std::string(m) == "IBVS" ? "ViSP IBVS (true model)" : std::string("graspkit ") + m;
        std::printf("%-10s %-6d %-22s %10.4g %10.2f %10.2f %6d %6d\n", target, i + 1, name.c_str(), r.final_cost,
                    r.position_error_mm, r.angle_error_deg, r.robot_moves,
                    FirstWithin(r.position_error_trace_mm, r.angle_error_trace_deg));
      }
    }
  }
  std::fflush(stdout);
}

/// How typical the four Table 4.3 starts are: B from each of them and from 10 starts jittered by
/// up to ±0.03 rad per joint about each (seeds 101–110), 80 moves; counts of runs that reach
/// 2 mm / 0.5 deg, and within 40 moves.
void JitteredStarts() {
  std::printf("\nB from the 4 Table 4.3 starts and 40 jittered ones (+-0.03 rad per joint), 80 moves:\n");
  for (const char* target : {"four_dots", "screw"}) {
    const int n = 44;
    std::vector<int> first(n, -1);
    for (int k = 0; k < n; ++k) {
      gw::TaskOptions o;
      o.task = gw::Task::kApproach5;
      o.target = target;
      o.index = k % 4;
      if (k >= 4) {
        o.start_jitter_rad = 0.03;
        o.seed = static_cast<unsigned>(100 + k / 4);
      }
      gw::PositioningSettings st;
      st.method = "B";
      st.max_moves = 80;
      const gw::PositioningResult r = gw::RunPositioning(gw::MakeTask(o), st);
      first[static_cast<std::size_t>(k)] = FirstWithin(r.position_error_trace_mm, r.angle_error_trace_deg);
    }
    int reached = 0, within40 = 0, sum = 0;
    for (int f : first)
      if (f > 0) {
        ++reached;
        sum += f;
        within40 += f <= 40 ? 1 : 0;
      }
    std::printf("%-10s reached %d/%d, within 40 moves %d/%d, mean first move %.1f\n", target, reached, n, within40, n,
                reached > 0 ? static_cast<double>(sum) / reached : 0.0);
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CompareWithNlopt();
  JitteredStarts();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
