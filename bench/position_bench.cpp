// Positioning benchmarks (issue 8):
//  1. rendering + cost of one 320x240 frame (target: <= 1 ms), per target object;
//  2. in the same run, NLopt's Nelder–Mead (LN_NELDERMEAD) against our strategies on the same
//     robot cost, joints 1,2,3,5,6, one robot move per evaluation, 150 moves each, from each
//     Table 4.3 start: the cup (combined cost; S, M, GN) and the four-dot target (points cost;
//     B, Mi, GN, and ViSP's calibrated IBVS, which is given the true model). "first" is the
//     first move within the target, 2 mm and 0.5 deg (-1: never).
#include <benchmark/benchmark.h>
#include <nlopt.hpp>

#include <cstdio>

#include "graspkit/control/image_cost.hpp"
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

struct NloptRun {
  double cost = 0, mm = 0, deg = 0;
  int moves = 0;
  int first = -1;
};

int FirstWithin(const std::vector<double>& mm, const std::vector<double>& deg) {
  for (std::size_t k = 0; k < mm.size() && k < deg.size(); ++k)
    if (mm[k] <= 2.0 && deg[k] <= 0.5) return static_cast<int>(k) + 1;
  return -1;
}

NloptRun RunNlopt(const gw::TaskSetup& s, int budget) {
  gw::SimulatedArm arm(s.arm, s.intrinsics, gw::MakeTargetScene(s.target, s.world_T_object), s.start);
  const gc::ImageCost cost(s.cost, s.goal_image);
  const int idx[5] = {0, 1, 2, 4, 5};
  std::vector<double> x(5), lo(5), hi(5);
  for (int i = 0; i < 5; ++i) {
    x[static_cast<std::size_t>(i)] = s.start[idx[i]];
    lo[static_cast<std::size_t>(i)] = s.arm.lower_rad[idx[i]] + 0.01;
    hi[static_cast<std::size_t>(i)] = s.arm.upper_rad[idx[i]] - 0.01;
  }
  struct Ctx {
    gw::SimulatedArm* arm;
    const gc::ImageCost* cost;
    const int* idx;
    gw::Joints base;
    const gw::TaskSetup* setup;
    std::vector<double> mm, deg;
  } ctx{&arm, &cost, idx, s.start, &s, {}, {}};
  nlopt::opt opt(nlopt::LN_NELDERMEAD, 5);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_initial_step(0.08);
  opt.set_maxeval(budget);
  opt.set_min_objective(
      [](const std::vector<double>& v, std::vector<double>&, void* data) {
        auto* c = static_cast<Ctx*>(data);
        gw::Joints q = c->base;
        for (int i = 0; i < 5; ++i) q[c->idx[i]] = v[static_cast<std::size_t>(i)];
        const auto frames = c->arm->MoveTo(q);  // one robot move per evaluation
        const bool roll_free = c->setup->roll_free;
        c->mm.push_back(gw::CalcPoseError(c->arm->camera_pose(), c->setup->goal_camera).position_m * 1000);
        c->deg.push_back((roll_free ? gw::CalcAxisAngle(c->arm->camera_pose(), c->setup->goal_camera)
                                    : gw::CalcPoseError(c->arm->camera_pose(), c->setup->goal_camera).angle_rad) *
                         180 / 3.141592653589793);
        return c->cost->Evaluate(frames.back().image).cost;
      },
      &ctx);
  double f = 0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
  }
  gw::Joints q = s.start;
  for (int i = 0; i < 5; ++i) q[idx[i]] = x[static_cast<std::size_t>(i)];
  arm.MoveTo(q);
  NloptRun r;
  r.cost = f;
  r.moves = arm.moves();
  const auto e = gw::CalcPoseError(arm.camera_pose(), s.goal_camera);
  r.mm = e.position_m * 1000;
  r.deg = (s.roll_free ? gw::CalcAxisAngle(arm.camera_pose(), s.goal_camera) : e.angle_rad) * 180 / 3.141592653589793;
  r.first = FirstWithin(ctx.mm, ctx.deg);
  return r;
}

void CompareWithNlopt() {
  std::printf("Same cost per target, joints 1,2,3,5,6, 150 robot moves (first = first move within 2 mm, 0.5 deg):\n");
  std::printf("%-10s %-6s %-22s %10s %10s %10s %6s %6s\n", "target", "start", "optimizer", "cost", "error_mm", "error_deg",
              "moves", "first");
  for (const char* target : {"cup", "four_dots"}) {
    const bool dots = std::string(target) == "four_dots";
    for (int i = 0; i < 4; ++i) {
      gw::TaskOptions o;
      o.task = gw::Task::kApproach5;
      o.target = target;
      o.index = i;
      const gw::TaskSetup s = gw::MakeTask(o);
      const NloptRun n = RunNlopt(s, 150);
      std::printf("%-10s %-6d %-22s %10.4g %10.2f %10.2f %6d %6d\n", target, i + 1, "NLopt LN_NELDERMEAD", n.cost, n.mm, n.deg,
                  n.moves, n.first);
      const std::vector<const char*> methods = dots ? std::vector<const char*>{"B", "Mi", "GN", "IBVS"}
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

}  // namespace

int main(int argc, char** argv) {
  CompareWithNlopt();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
