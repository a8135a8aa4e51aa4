#include <gtest/gtest.h>
#include <cstdio>
#include "graspkit/control/optim/standard_problems.hpp"
using namespace graspkit::control::optim;
TEST(OptimExplore, Table) {
  for (Method m : {Method::kNelderMead, Method::kBoxComplex, Method::kModifiedSimplex, Method::kGaussNewton, Method::kHybrid}) {
    for (auto& p : MakeStandardProblems()) {
      Options o; o.method = m; o.stopping.target_cost = p.f_star + 1e-6; o.stopping.max_evaluations = 200000;
      SegmentSampling smp; smp.samples_per_move = (m == Method::kModifiedSimplex || m == Method::kHybrid) ? 10 : 0;
      Summary s = MinimizeResidual(p.residual, p.x0, o, p.problem, smp);
      std::printf("%-18s %-16s best=%-12.4g evals=%-7lld moves=%-7lld it=%-5d rs=%d sw=%lld %s: %s\n", std::string(MethodName(m)).c_str(), p.name.c_str(),
        s.best_cost - p.f_star, (long long)s.evaluations, (long long)s.robot_moves, s.iterations, s.restarts, (long long)s.switch_move, std::string(TerminationName(s.termination)).c_str(), s.message.c_str());
    }
  }
}
