// Evaluations (and robot moves) to reach f − f* <= 1e-6 on the standard problems, for each of our
// methods and for NLopt's LN_NELDERMEAD, LN_SBPLX and LN_BOBYQA, in one run, as a Markdown table.
//
// A robot move is one commanded motion (one Tell); the costs sampled along it (20 per scan for
// the modified simplex and the hybrid, as a camera would deliver) are free: they count as
// evaluations, not moves. For every other method evaluations = moves.
//
// "Near the optimum" (the hybrid's target, thesis §4.4.1): within each run, the evaluations
// spent from the first time its best cost reached f − f* <= 1e-2 until f − f* <= 1e-6.
//
// Every problem gives Gauss–Newton (and the hybrid) its residual vector r(x), cost ‖r‖²
// (StandardProblem): sphere/ellipsoid/on-bound r = scaled (x − c), linear; Rosenbrock the
// 2(n − 1) residuals 10 (x_{i+1} − x_i²), 1 − x_i; ‖x‖₁ r_i = √|x_i|, with no derivative at the
// optimum; noisy sphere r_i = x_i (1 + 0.05 u). The simplex methods see only the cost.
#include <nlopt.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "graspkit/control/optim/optimizer.hpp"
#include "graspkit/control/optim/standard_problems.hpp"

using namespace graspkit::control::optim;

namespace {

constexpr double kTol = 1e-6;
constexpr double kNear = 1e-2;  // "near the optimum": from f − f* <= 1e-2 on
constexpr int kSamples = 20;
constexpr std::int64_t kBudget = 100000;

struct Ours {
  std::int64_t evals = -1, moves = -1, near = -1;
};

Ours RunOurs(const StandardProblem& p, Method m, Method hybrid_simplex = Method::kModifiedSimplex) {
  Options o;
  o.method = m;
  o.hybrid.simplex = hybrid_simplex;
  o.stopping.target_cost = p.f_star + kTol;
  o.stopping.max_evaluations = kBudget;
  const bool samples = m == Method::kModifiedSimplex || (m == Method::kHybrid && hybrid_simplex == Method::kModifiedSimplex);
  const Summary s = MinimizeResidual(p.residual, p.x0, o, p.problem, SegmentSampling{samples ? kSamples : 0, false});
  Ours r;
  r.evals = s.EvaluationsToReach(p.f_star + kTol);
  r.moves = s.MovesToReach(p.f_star + kTol);
  const std::int64_t at_near = s.EvaluationsToReach(p.f_star + kNear);
  if (r.evals >= 0 && at_near >= 0) r.near = r.evals - at_near;
  return r;
}

struct NloptRun {
  std::int64_t evals = -1, near = -1;
};

NloptRun RunNlopt(const StandardProblem& p, nlopt::algorithm alg) {
  const int n = static_cast<int>(p.x0.size());
  nlopt::opt opt(alg, n);
  struct Data {
    const StandardProblem* p;
    std::int64_t count = 0, reached = -1, near = -1;
  } data{&p};
  opt.set_min_objective(
      [](unsigned nn, const double* x, double*, void* ud) -> double {
        auto* d = static_cast<Data*>(ud);
        const Vector xv = Eigen::Map<const Vector>(x, nn);
        const double f = d->p->residual(xv).squaredNorm();
        ++d->count;
        if (d->near < 0 && f <= d->p->f_star + kNear) d->near = d->count;
        if (d->reached < 0 && f <= d->p->f_star + kTol) d->reached = d->count;
        return f;
      },
      &data);
  // Same initial step as ours (SimplexOptions default) so the comparison is like for like.
  std::vector<double> step(n), lb(n, -HUGE_VAL), ub(n, HUGE_VAL);
  for (int j = 0; j < n; ++j) {
    step[j] = 0.1 * std::max(1.0, std::abs(p.x0[j]));
    if (p.problem.lower.size()) {
      lb[j] = p.problem.lower[j];
      ub[j] = p.problem.upper[j];
      step[j] = std::min(step[j], 0.25 * (ub[j] - lb[j]));
    }
  }
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_initial_step(step);
  opt.set_stopval(p.f_star + kTol);
  opt.set_maxeval(static_cast<int>(kBudget));
  std::vector<double> x(p.x0.data(), p.x0.data() + n);
  double f = 0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // NLopt throws on roundoff-limited stops; the counters already hold what happened.
  }
  NloptRun r;
  r.evals = data.reached;
  if (data.reached >= 0 && data.near >= 0) r.near = data.reached - data.near;
  return r;
}

std::string Cell(std::int64_t v) { return v < 0 ? "—" : std::to_string(v); }

}  // namespace

int main() {
  const auto t0 = std::chrono::steady_clock::now();
  std::printf("Evaluations to reach f − f* <= 1e-6 (— = not reached within %lld evaluations).\n",
              static_cast<long long>(kBudget));
  std::printf("MS / hybrid: %d samples per scan; their robot moves in parentheses. hybrid = modified simplex\n"
              "then Gauss–Newton (default), hybrid-NM = Nelder–Mead then Gauss–Newton (no samples).\n\n", kSamples);
  std::printf("| problem | NM | NLopt NM | NM/NLopt | Box | MS evals (moves) | GN | hybrid evals (moves) | hybrid-NM | SBPLX | BOBYQA |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  struct Near {
    std::string name;
    std::int64_t nm, ms, hy, hy_nm;
  };
  std::vector<Near> near;
  int ms_wins = 0, nm_close = 0, problems = 0;
  const std::size_t count = MakeStandardProblems().size();
  for (std::size_t i = 0; i < count; ++i) {
    // A fresh copy per run: the noisy problem then starts every method on the same noise stream.
    auto fresh = [i] { return MakeStandardProblems()[i]; };
    const StandardProblem p = fresh();
    const Ours nm = RunOurs(fresh(), Method::kNelderMead);
    const Ours box = RunOurs(fresh(), Method::kBoxComplex);
    const Ours ms = RunOurs(fresh(), Method::kModifiedSimplex);
    const Ours gn = RunOurs(fresh(), Method::kGaussNewton);
    const Ours hy = RunOurs(fresh(), Method::kHybrid);
    const Ours hy_nm = RunOurs(fresh(), Method::kHybrid, Method::kNelderMead);
    const NloptRun lnm = RunNlopt(fresh(), nlopt::LN_NELDERMEAD);
    const NloptRun sbplx = RunNlopt(fresh(), nlopt::LN_SBPLX);
    const NloptRun bobyqa = RunNlopt(fresh(), nlopt::LN_BOBYQA);
    char ratio[32] = "—";
    if (nm.evals > 0 && lnm.evals > 0) {
      std::snprintf(ratio, sizeof ratio, "%.2f", double(nm.evals) / lnm.evals);
      if (nm.evals <= 1.1 * lnm.evals) ++nm_close;
    }
    std::printf("| %s | %s | %s | %s | %s | %s (%s) | %s | %s (%s) | %s | %s | %s |\n", p.name.c_str(),
                Cell(nm.evals).c_str(), Cell(lnm.evals).c_str(), ratio, Cell(box.evals).c_str(), Cell(ms.evals).c_str(),
                Cell(ms.moves).c_str(), Cell(gn.evals).c_str(), Cell(hy.evals).c_str(), Cell(hy.moves).c_str(),
                Cell(hy_nm.evals).c_str(), Cell(sbplx.evals).c_str(), Cell(bobyqa.evals).c_str());
    ++problems;
    if (ms.moves >= 0 && (nm.moves < 0 || ms.moves < nm.moves)) ++ms_wins;
    near.push_back({p.name, nm.near, ms.near, hy.near, hy_nm.near});
  }
  std::printf("\nOur Nelder–Mead within 10 %% of NLopt's LN_NELDERMEAD on %d of %d problems.\n", nm_close, problems);
  std::printf("Modified simplex needs fewer robot moves than Nelder–Mead on %d of %d problems.\n", ms_wins, problems);
  std::printf("\nNear the optimum: evaluations (samples included) from the first f − f* <= %g to f − f* <= %g\n"
              "in the same run. \"yes\" = both hybrids need fewer than both simplexes.\n\n", kNear, kTol);
  std::printf("| problem | NM | MS | hybrid | hybrid-NM | fewer |\n|---|---|---|---|---|---|\n");
  int hy_wins = 0;
  auto lt = [](std::int64_t a, std::int64_t b) { return a >= 0 && (b < 0 || a < b); };
  for (const auto& r : near) {
    const bool win = lt(r.hy, r.nm) && lt(r.hy, r.ms) && lt(r.hy_nm, r.nm) && lt(r.hy_nm, r.ms);
    hy_wins += win;
    std::printf("| %s | %s | %s | %s | %s | %s |\n", r.name.c_str(), Cell(r.nm).c_str(), Cell(r.ms).c_str(),
                Cell(r.hy).c_str(), Cell(r.hy_nm).c_str(), win ? "yes" : "no");
  }
  std::printf("\nBoth hybrids need fewer evaluations than both simplexes near the optimum on %d of %d problems.\n",
              hy_wins, problems);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\n(all runs: %.2f s)\n", secs);
  return 0;
}
