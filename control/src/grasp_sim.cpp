#include "graspkit/control/grasp_sim.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <random>
#include <stdexcept>

#include "graspkit/control/pid.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::control {
namespace {

constexpr int kN = 14;             // plant state size
constexpr int kPhi = 10;           // gauge filter outputs φ1, φ2
constexpr int kObjX = 12, kObjV = 13;
constexpr int kRoots = 4;          // contact 1, contact 2, stick/slip, tipping
constexpr double kGravity = 9.81;
using Jet = ceres::Jet<double, kN>;

// ---------------------------------------------------------------------------------------------
// Plant: the continuous part, with the discrete modes that switch at root-found events.
struct Plant {
  std::array<models::FingerRhsParams<double>, 2> p;
  std::array<models::PadParams, 2> pad;
  double mass = 0, mu_s = 0, mu_k = 0, width = 0, h_c = 0;
  std::array<double, 2> gap0{};  // initial pad–face gaps [m]
  double tau_filter = 0;
  // Discrete state.
  std::array<double, 2> u{};     // held motor voltages
  bool sticking = true;
  double slip_dir = 0;           // ±1 while slipping
  bool tipped = false;

  // The finger equations on precomputed constants (no divisions per call), for doubles and for
  // the Jets that give CVODE the exact Jacobian.
  std::array<models::FingerRhsConstants<double>, 2> q;
  std::array<models::FingerRhsConstants<Jet>, 2> qj;

  void Prepare() {
    for (int f = 0; f < 2; ++f) {
      q[f] = models::FingerRhsConstants<double>::From(p[f]);
      const auto& a = p[f];
      const models::FingerRhsParams<Jet> pj{Jet(a.R), Jet(a.L), Jet(a.k_t), Jet(a.J), Jet(a.lead), Jet(a.m_carriage),
                                            Jet(a.c), Jet(a.F_c), Jet(a.F_s), Jet(a.v_s), Jet(a.v_eps), Jet(a.k_f),
                                            Jet(a.c_f), Jet(a.m_tip)};
      qj[f] = models::FingerRhsConstants<Jet>::From(pj);
    }
  }

  template <class T>
  T Penetration(const T* s, int f) const {
    return f == 0 ? s[models::kY] - s[kObjX] - gap0[0] : s[5 + models::kY] + s[kObjX] - gap0[1];
  }
  template <class T>
  T PenetrationRate(const T* s, int f) const {
    return f == 0 ? s[models::kW] - s[kObjV] : s[5 + models::kW] + s[kObjV];
  }
  template <class T>
  T PadForce(const T* s, int f) const {
    const T delta = Penetration(s, f);
    if (pad[f].n != 1.5)
      return models::CalcPadForce<T, double>(T(pad[f].k_N_per_m_n), pad[f].n, T(pad[f].alpha_s_per_m), delta,
                                             PenetrationRate(s, f));
    // Hertz (n = 1.5, every shipped pad): δ^1.5 = δ·√δ, the same force as models::CalcPadForce
    // to an ulp, without pow (which was ~15 % of an RK4 grasp's instructions).
    using std::sqrt;
    if (!(delta > T(0.0))) return T(0.0);
    const T force = T(pad[f].k_N_per_m_n) * delta * sqrt(delta) *
                    (T(1.0) + T(1.5 * pad[f].alpha_s_per_m) * PenetrationRate(s, f));
    return force > T(0.0) ? force : T(0.0);
  }
  double Gauge(const double* s, int f) const { return models::CalcGaugeForce(p[f], s + 5 * f); }
  double StaticLimit() const { return mu_s * mass * kGravity; }
  double TipLimit() const { return mass * kGravity * width / 2.0; }

  template <class T>
  void Derivatives(const std::array<models::FingerRhsConstants<T>, 2>& c, const T* s, T* ds) const {
    const T F1 = PadForce(s, 0), F2 = PadForce(s, 1);
    models::CalcFingerDerivatives(c[0], s, T(u[0]), F1, ds);
    models::CalcFingerDerivatives(c[1], s + 5, T(u[1]), F2, ds + 5);
    for (int f = 0; f < 2; ++f) ds[kPhi + f] = (c[f].k_f * (s[5 * f + models::kX] - s[5 * f + models::kY]) - s[kPhi + f]) / tau_filter;
    if (sticking) {
      ds[kObjX] = T(0.0);
      ds[kObjV] = T(0.0);
    } else {
      ds[kObjX] = s[kObjV];
      ds[kObjV] = (F1 - F2 - slip_dir * mu_k * mass * kGravity) / mass;
    }
  }

  /// Returns false if the state is not finite (the integrator then retries with a smaller step).
  bool Rhs(const double* s, double* ds) const {
    Derivatives(q, s, ds);
    for (int k = 0; k < kN; ++k)
      if (!std::isfinite(ds[k])) return false;
    return true;
  }

  /// Dense Jacobian ∂f/∂s (column-major, leading dimension kN) by forward-mode automatic
  /// differentiation of the same equations: exact, and cheaper than kN difference quotients.
  bool Jacobian(const double* s, double* jac_colmajor) const {
    std::array<Jet, kN> sj, dj;
    for (int k = 0; k < kN; ++k) sj[k] = Jet(s[k], k);
    Derivatives(qj, sj.data(), dj.data());
    for (int r = 0; r < kN; ++r)
      for (int c = 0; c < kN; ++c) {
        const double v = dj[r].v[c];
        if (!std::isfinite(v)) return false;
        jac_colmajor[c * kN + r] = v;
      }
    return true;
  }

  // Root functions, each scaled to O(1) (SUNDIALS 6.4's root finder dislikes tiny values):
  // penetrations in mm, forces in N, velocity in mm/s, tipping as a moment ratio.
  void Roots(const double* s, double* g) const {
    g[0] = 1e3 * Penetration(s, 0);
    g[1] = 1e3 * Penetration(s, 1);
    const double net = PadForce(s, 0) - PadForce(s, 1);
    g[2] = sticking ? StaticLimit() - std::abs(net) : 1e3 * slip_dir * s[kObjV];
    g[3] = tipped ? 1.0 : 1.0 - std::abs(net) * h_c / TipLimit();
  }
  static constexpr std::array<int, kRoots> kDirections = {0, 0, -1, -1};
};

// ---------------------------------------------------------------------------------------------
// Integrators behind one small interface so the event/controller driver is shared.
struct Advance {
  enum Kind { kReached, kRoot, kFailed } kind;
  double t;
  std::array<int, kRoots> roots{};  // +1 rising, −1 falling, 0 none
  std::string message;
};

// SUNDIALS's CVodeGetReturnFlagName / ERKStepGetReturnFlagName malloc() the name they return;
// the caller frees it (LeakSanitizer caught every solver failure leaking 24 bytes).
std::string FlagName(char* (*get)(long int), int flag) {
  char* name = get(flag);
  std::string out = name ? name : "flag " + std::to_string(flag);
  std::free(name);
  return out;
}

class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void Reset(double t, const double* y) = 0;
  /// Integrates toward tout (≤ tstop, never past tstop); y receives the state at the returned t.
  /// A stepper with dense output ignores tout and returns after one internal step (kReached at
  /// its end), at a root or at tstop; the driver interpolates the grid instants the step passed.
  virtual Advance Step(double tout, double tstop, double* y) = 0;
  /// Whether Interpolate() gives the state anywhere within the last internal step.
  virtual bool Dense() const = 0;
  virtual void Interpolate(double t, double* y) = 0;
  virtual void AddStats(SolverStats* st) = 0;
};

// Fixed-length (kN) versions of the serial N_Vector operations CVODE calls most. The library's
// generic loops (run-time length, dispatch on special coefficients) took ~45 % of all
// instructions for this 14-state system; these do the same arithmetic in the same order, with
// the length known to the compiler. Installed on the template vector, they are inherited by
// every clone CVODE makes.
namespace fastvec {
inline double* D(N_Vector v) { return NV_DATA_S(v); }
void LinearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const double *xd = D(x), *yd = D(y);
  double* zd = D(z);
  for (int i = 0; i < kN; ++i) zd[i] = a * xd[i] + b * yd[i];
}
void Const(sunrealtype c, N_Vector z) { std::fill_n(D(z), kN, c); }
void Prod(N_Vector x, N_Vector y, N_Vector z) {
  for (int i = 0; i < kN; ++i) D(z)[i] = D(x)[i] * D(y)[i];
}
void Div(N_Vector x, N_Vector y, N_Vector z) {
  for (int i = 0; i < kN; ++i) D(z)[i] = D(x)[i] / D(y)[i];
}
void Scale(sunrealtype c, N_Vector x, N_Vector z) {
  for (int i = 0; i < kN; ++i) D(z)[i] = c * D(x)[i];
}
void Abs(N_Vector x, N_Vector z) {
  for (int i = 0; i < kN; ++i) D(z)[i] = std::abs(D(x)[i]);
}
void Inv(N_Vector x, N_Vector z) {
  for (int i = 0; i < kN; ++i) D(z)[i] = 1.0 / D(x)[i];
}
void AddConst(N_Vector x, sunrealtype b, N_Vector z) {
  for (int i = 0; i < kN; ++i) D(z)[i] = D(x)[i] + b;
}
sunrealtype MaxNorm(N_Vector x) {
  double m = 0.0;
  for (int i = 0; i < kN; ++i) m = std::max(m, std::abs(D(x)[i]));
  return m;
}
sunrealtype WSqrSum(N_Vector x, N_Vector w) {
  double s = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double p = D(x)[i] * D(w)[i];
    s += p * p;
  }
  return s;
}
sunrealtype WrmsNorm(N_Vector x, N_Vector w) { return std::sqrt(WSqrSum(x, w) / kN); }
int LinearCombination(int n, sunrealtype* c, N_Vector* x, N_Vector z) {
  std::array<double, kN> acc;
  for (int i = 0; i < kN; ++i) acc[i] = c[0] * D(x[0])[i];
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < kN; ++i) acc[i] += c[j] * D(x[j])[i];
  std::copy(acc.begin(), acc.end(), D(z));
  return 0;
}
int ScaleAddMulti(int n, sunrealtype* a, N_Vector x, N_Vector* y, N_Vector* z) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < kN; ++i) D(z[j])[i] = a[j] * D(x)[i] + D(y[j])[i];
  return 0;
}
// The two dense-matrix operations of every linear-solver setup (M = I − γJ from the saved J).
int MatCopy(SUNMatrix a, SUNMatrix b) {
  std::copy_n(SUNDenseMatrix_Data(a), kN * kN, SUNDenseMatrix_Data(b));
  return 0;
}
int MatScaleAddI(sunrealtype c, SUNMatrix a) {
  double* d = SUNDenseMatrix_Data(a);
  for (int k = 0; k < kN * kN; ++k) d[k] *= c;
  for (int k = 0; k < kN; ++k) d[k * kN + k] += 1.0;
  return 0;
}
int MatZero(SUNMatrix a) {
  std::fill_n(SUNDenseMatrix_Data(a), kN * kN, 0.0);
  return 0;
}
void Install(SUNMatrix m) {
  m->ops->copy = MatCopy;
  m->ops->scaleaddi = MatScaleAddI;
  m->ops->zero = MatZero;
  // CVODE keeps the Jacobian in a clone of this matrix and copies it back at every linear-solver
  // setup: the clone must carry these operations too (SUNMatClone_Dense gives it the generic ones).
  m->ops->clone = [](SUNMatrix a) {
    SUNMatrix b = SUNMatClone_Dense(a);
    if (b != nullptr) Install(b);
    return b;
  };
}
void Install(N_Vector v) {
  v->ops->nvlinearsum = LinearSum;
  v->ops->nvconst = Const;
  v->ops->nvprod = Prod;
  v->ops->nvdiv = Div;
  v->ops->nvscale = Scale;
  v->ops->nvabs = Abs;
  v->ops->nvinv = Inv;
  v->ops->nvaddconst = AddConst;
  v->ops->nvmaxnorm = MaxNorm;
  v->ops->nvmaxnormlocal = MaxNorm;
  v->ops->nvwrmsnorm = WrmsNorm;
  v->ops->nvwsqrsumlocal = WSqrSum;
  v->ops->nvlinearcombination = LinearCombination;
  v->ops->nvscaleaddmulti = ScaleAddMulti;
}
}  // namespace fastvec

// Dense direct linear solver for CVODE's Newton systems, on Eigen's fixed-size (14×14) LU with
// partial pivoting. SUNDIALS' own dense solver (SUNLinSol_Dense) does the same algebra with
// run-time-sized loops and dominated the run time (about 30 % of all instructions in its GETRF/GETRS).
// The SUNLinearSolver is only glue: the factorization is Eigen's.
struct EigenLuContent {
  Eigen::PartialPivLU<Eigen::Matrix<double, kN, kN>> lu;
  long last_flag = 0;
};

SUNLinearSolver NewEigenLuSolver(SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (S == nullptr) return nullptr;
  S->content = new EigenLuContent;
  S->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  S->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  S->ops->initialize = [](SUNLinearSolver) { return static_cast<int>(SUNLS_SUCCESS); };
  S->ops->setup = [](SUNLinearSolver ls, SUNMatrix A) {
    auto* c = static_cast<EigenLuContent*>(ls->content);
    c->lu.compute(Eigen::Map<const Eigen::Matrix<double, kN, kN>>(SUNDenseMatrix_Data(A)));
    // A zero pivot: tell CVODE the setup failed recoverably (it then cuts the step), as the
    // SUNDIALS dense solver does with the failing column.
    const auto d = c->lu.matrixLU().diagonal();
    for (int k = 0; k < kN; ++k)
      if (!(std::abs(d[k]) > 0.0) || !std::isfinite(d[k])) return static_cast<int>(c->last_flag = k + 1);
    c->last_flag = 0;
    return static_cast<int>(SUNLS_SUCCESS);
  };
  S->ops->solve = [](SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
    // Forward and back substitution with Eigen's factors (P A = L U), written out for the fixed
    // size: Eigen's generic triangular solvers cost as much as the factorization here.
    const auto* c = static_cast<const EigenLuContent*>(ls->content);
    const auto& lu = c->lu.matrixLU();
    const auto& perm = c->lu.permutationP().indices();
    std::array<double, kN> z;
    const double* bd = N_VGetArrayPointer(b);
    for (int i = 0; i < kN; ++i) z[perm[i]] = bd[i];
    for (int j = 0; j < kN; ++j)
      for (int i = j + 1; i < kN; ++i) z[i] -= lu(i, j) * z[j];
    for (int j = kN - 1; j >= 0; --j) {
      z[j] /= lu(j, j);
      for (int i = 0; i < j; ++i) z[i] -= lu(i, j) * z[j];
    }
    std::copy(z.begin(), z.end(), N_VGetArrayPointer(x));
    return static_cast<int>(SUNLS_SUCCESS);
  };
  S->ops->lastflag = [](SUNLinearSolver ls) -> sunindextype { return static_cast<EigenLuContent*>(ls->content)->last_flag; };
  S->ops->free = [](SUNLinearSolver ls) {
    if (ls == nullptr) return static_cast<int>(SUNLS_SUCCESS);
    delete static_cast<EigenLuContent*>(ls->content);
    ls->content = nullptr;
    SUNLinSolFreeEmpty(ls);
    return static_cast<int>(SUNLS_SUCCESS);
  };
  return S;
}

// Absolute tolerances of the variable-step integrators = rtol × typical magnitudes: 0.1 A,
// 1 mm, 1 mm/s, 0.1 N.
void SetAbsoluteTolerances(double rtol, N_Vector atol) {
  double* a = N_VGetArrayPointer(atol);
  for (int f = 0; f < 2; ++f) {
    a[5 * f + models::kI] = 0.1 * rtol;
    a[5 * f + models::kX] = a[5 * f + models::kY] = 1e-3 * rtol;
    a[5 * f + models::kV] = a[5 * f + models::kW] = 1e-3 * rtol;
    a[kPhi + f] = 0.1 * rtol;
  }
  a[kObjX] = a[kObjV] = 1e-3 * rtol;
}

// CVODE, BDF with a dense direct solver and the exact Jacobian (or, as an alternative, Adams–
// Moulton with fixed-point iteration: no Jacobian, no linear solves). The plant is only mildly
// stiff: at the steps the accuracy needs (~0.1–0.5 ms) γ‖J‖ is O(1) (armature 1.2e3 s⁻¹, tip/beam
// and pad modes up to 2.6e3 rad/s), so most of the cost per step is CVODE's own bookkeeping.
class CvodeStepper final : public Stepper {
 public:
  CvodeStepper(Plant* plant, double rtol, bool adams, const double* y0) : plant_(plant), adams_(adams) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
    y_ = N_VNew_Serial(kN, ctx_);
    fastvec::Install(y_);
    atol_ = N_VClone(y_);
    tmp_ = N_VClone(y_);
    std::copy(y0, y0 + kN, N_VGetArrayPointer(y_));
    SetAbsoluteTolerances(rtol, atol_);
    mem_ = CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx_);
    Check(CVodeInit(mem_, &CvodeStepper::RhsFn, 0.0, y_), "CVodeInit");
    Check(CVodeSVtolerances(mem_, rtol, atol_), "CVodeSVtolerances");
    if (adams) {
      nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
      if (nls_ == nullptr) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
      Check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    } else {
      A_ = SUNDenseMatrix(kN, kN, ctx_);
      fastvec::Install(A_);
      ls_ = NewEigenLuSolver(ctx_);
      if (ls_ == nullptr) throw std::runtime_error("SUNLinSolNewEmpty failed");
      Check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
      Check(CVodeSetJacFn(mem_, &CvodeStepper::JacFn), "CVodeSetJacFn");
    }
    Check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    Check(CVodeRootInit(mem_, kRoots, &CvodeStepper::RootFn), "CVodeRootInit");
    int dirs[kRoots];
    std::copy(Plant::kDirections.begin(), Plant::kDirections.end(), dirs);
    Check(CVodeSetRootDirection(mem_, dirs), "CVodeSetRootDirection");
    CVodeSetNoInactiveRootWarn(mem_);
    Check(CVodeSetMaxNumSteps(mem_, 20000), "CVodeSetMaxNumSteps");  // per call: a stuck run fails, never hangs
    Check(CVodeSetErrHandlerFn(mem_, &CvodeStepper::ErrFn, this), "CVodeSetErrHandlerFn");
  }
  ~CvodeStepper() override {
    CVodeFree(&mem_);
    if (nls_ != nullptr) SUNNonlinSolFree(nls_);
    if (ls_ != nullptr) SUNLinSolFree(ls_);
    if (A_ != nullptr) SUNMatDestroy(A_);
    N_VDestroy(y_);
    N_VDestroy(atol_);
    N_VDestroy(tmp_);
    SUNContext_Free(&ctx_);
  }
  CvodeStepper(const CvodeStepper&) = delete;
  CvodeStepper& operator=(const CvodeStepper&) = delete;

  void Reset(double t, const double* y) override {
    Accumulate();  // CVodeReInit zeroes the counters
    std::copy(y, y + kN, N_VGetArrayPointer(y_));
    Check(CVodeReInit(mem_, t, y_), "CVodeReInit");
    taken_ = {};
    ++reinits_;
  }

  // One internal step toward the stop time (a tick, frame or the end, never a grid instant), so
  // the step sequence — and the event times — cannot depend on the output or metrics grids, and
  // no CVode call is spent per grid instant: the driver interpolates them (CVodeGetDky).
  Advance Step(double /*tout*/, double tstop, double* y) override {
    Advance r{Advance::kReached, tstop, {}, {}};
    CVodeSetStopTime(mem_, tstop);
    double t = 0;
    last_error_.clear();
    const int flag = CVode(mem_, tstop, y_, &t, CV_ONE_STEP);
    std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + kN, y);
    r.t = t;
    if (flag == CV_ROOT_RETURN) {
      int info[kRoots];
      CVodeGetRootInfo(mem_, info);
      std::copy(info, info + kRoots, r.roots.begin());
      r.kind = Advance::kRoot;
    } else if (flag < 0) {
      // Translate the SUNDIALS code at the boundary.
      CVodeGetCurrentTime(mem_, &r.t);
      r.kind = Advance::kFailed;
      r.message =
          "CVODE " + FlagName(CVodeGetReturnFlagName, flag) + (last_error_.empty() ? "" : ": " + last_error_);
    }
    return r;
  }
  bool Dense() const override { return true; }
  void Interpolate(double t, double* y) override {
    Check(CVodeGetDky(mem_, t, 0, tmp_), "CVodeGetDky");
    std::copy(N_VGetArrayPointer(tmp_), N_VGetArrayPointer(tmp_) + kN, y);
  }

  void AddStats(SolverStats* st) override {
    Accumulate();
    st->steps += acc_.steps;
    st->rhs_evals += acc_.rhs_evals;
    st->jac_evals += acc_.jac_evals;
    st->error_test_failures += acc_.error_test_failures;
    st->nonlinear_failures += acc_.nonlinear_failures;
    st->root_evals += acc_.root_evals;
    st->reinits += reinits_;
    acc_ = {};
    reinits_ = 0;
  }

 private:
  void Accumulate() {
    long v = 0, w = 0;
    CVodeGetNumSteps(mem_, &v);
    acc_.steps += v;
    CVodeGetNumRhsEvals(mem_, &v);
    if (!adams_) CVodeGetNumLinRhsEvals(mem_, &w);
    acc_.rhs_evals += v + w;
    v = 0;
    if (!adams_) CVodeGetNumJacEvals(mem_, &v);
    acc_.jac_evals += v;
    CVodeGetNumErrTestFails(mem_, &v);
    acc_.error_test_failures += v;
    CVodeGetNumNonlinSolvConvFails(mem_, &v);
    acc_.nonlinear_failures += v;
    CVodeGetNumGEvals(mem_, &v);
    acc_.root_evals += v;
    // Counters restart after CVodeReInit; reading twice without one would double count, so
    // remember what was already taken.
    acc_.steps -= taken_.steps;
    acc_.rhs_evals -= taken_.rhs_evals;
    acc_.jac_evals -= taken_.jac_evals;
    acc_.error_test_failures -= taken_.error_test_failures;
    acc_.nonlinear_failures -= taken_.nonlinear_failures;
    acc_.root_evals -= taken_.root_evals;
    CVodeGetNumSteps(mem_, &taken_.steps);
    CVodeGetNumRhsEvals(mem_, &v);
    w = 0;
    if (!adams_) CVodeGetNumLinRhsEvals(mem_, &w);
    taken_.rhs_evals = v + w;
    taken_.jac_evals = 0;
    if (!adams_) CVodeGetNumJacEvals(mem_, &taken_.jac_evals);
    CVodeGetNumErrTestFails(mem_, &taken_.error_test_failures);
    CVodeGetNumNonlinSolvConvFails(mem_, &taken_.nonlinear_failures);
    CVodeGetNumGEvals(mem_, &taken_.root_evals);
  }
  static void Check(int flag, const char* what) {
    if (flag < 0)
      throw std::runtime_error(std::string(what) + " failed: " + FlagName(CVodeGetReturnFlagName, flag));
  }
  static int RhsFn(sunrealtype, N_Vector y, N_Vector ydot, void* ud) {
    auto* self = static_cast<CvodeStepper*>(ud);
    return self->plant_->Rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;  // 1 = recoverable
  }
  static int JacFn(sunrealtype, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<CvodeStepper*>(ud);
    return self->plant_->Jacobian(N_VGetArrayPointer(y), SUNDenseMatrix_Data(J)) ? 0 : 1;  // 1 = recoverable
  }
  static int RootFn(sunrealtype, N_Vector y, sunrealtype* g, void* ud) {
    static_cast<CvodeStepper*>(ud)->plant_->Roots(N_VGetArrayPointer(y), g);
    return 0;
  }
  static void ErrFn(int, const char*, const char*, char* msg, void* ud) {
    static_cast<CvodeStepper*>(ud)->last_error_ = msg;
  }

  Plant* plant_;
  bool adams_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, atol_ = nullptr, tmp_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  std::string last_error_;
  SolverStats acc_, taken_;
  long reinits_ = 0;
};

// ARKODE's explicit Runge–Kutta (ERKStep) with an embedded error estimate. A one-step method:
// a discontinuity at a step boundary (a ZOH tick) costs it nothing, and ERKStepReset keeps the
// step size it had reached, so a tick is not a cold restart as it is for the BDF history.
class ArkErkStepper final : public Stepper {
 public:
  ArkErkStepper(Plant* plant, double rtol, const double* y0) : plant_(plant) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
    y_ = N_VNew_Serial(kN, ctx_);
    fastvec::Install(y_);
    atol_ = N_VClone(y_);
    tmp_ = N_VClone(y_);
    std::copy(y0, y0 + kN, N_VGetArrayPointer(y_));
    SetAbsoluteTolerances(rtol, atol_);
    mem_ = ERKStepCreate(&ArkErkStepper::RhsFn, 0.0, y_, ctx_);
    if (mem_ == nullptr) throw std::runtime_error("ERKStepCreate failed");
    Check(ERKStepSVtolerances(mem_, rtol, atol_), "ERKStepSVtolerances");
    // Cash–Karp 5(4): of ARKODE's ERK tables, the fewest RHS evaluations at equal accuracy here
    // (Zonneveld 4(3), Dormand–Prince 5(4), Verner 6(5) and Fehlberg 8(7) measured 10–150 % more).
    Check(ERKStepSetTableNum(mem_, ARKODE_CASH_KARP_6_4_5), "ERKStepSetTableNum");
    Check(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
    Check(ERKStepRootInit(mem_, kRoots, &ArkErkStepper::RootFn), "ERKStepRootInit");
    int dirs[kRoots];
    std::copy(Plant::kDirections.begin(), Plant::kDirections.end(), dirs);
    Check(ERKStepSetRootDirection(mem_, dirs), "ERKStepSetRootDirection");
    ERKStepSetNoInactiveRootWarn(mem_);
    Check(ERKStepSetMaxNumSteps(mem_, 20000), "ERKStepSetMaxNumSteps");  // per call, as CVODE
    Check(ERKStepSetErrHandlerFn(mem_, &ArkErkStepper::ErrFn, this), "ERKStepSetErrHandlerFn");
  }
  ~ArkErkStepper() override {
    ERKStepFree(&mem_);
    N_VDestroy(y_);
    N_VDestroy(atol_);
    N_VDestroy(tmp_);
    SUNContext_Free(&ctx_);
  }
  ArkErkStepper(const ArkErkStepper&) = delete;
  ArkErkStepper& operator=(const ArkErkStepper&) = delete;

  void Reset(double t, const double* y) override {
    std::copy(y, y + kN, N_VGetArrayPointer(y_));
    Check(ERKStepReset(mem_, t, y_), "ERKStepReset");
    ++reinits_;
  }

  // One internal step toward the stop time, as CvodeStepper::Step.
  Advance Step(double /*tout*/, double tstop, double* y) override {
    Advance r{Advance::kReached, tstop, {}, {}};
    ERKStepSetStopTime(mem_, tstop);
    double t = 0;
    last_error_.clear();
    const int flag = ERKStepEvolve(mem_, tstop, y_, &t, ARK_ONE_STEP);
    std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + kN, y);
    r.t = t;
    if (flag == ARK_ROOT_RETURN) {
      int info[kRoots];
      ERKStepGetRootInfo(mem_, info);
      std::copy(info, info + kRoots, r.roots.begin());
      r.kind = Advance::kRoot;
    } else if (flag < 0) {
      ERKStepGetCurrentTime(mem_, &r.t);
      r.kind = Advance::kFailed;
      r.message = "ARKODE " + FlagName(ERKStepGetReturnFlagName, flag) +
                  (last_error_.empty() ? "" : ": " + last_error_);
    }
    return r;
  }
  bool Dense() const override { return true; }
  void Interpolate(double t, double* y) override {
    Check(ERKStepGetDky(mem_, t, 0, tmp_), "ERKStepGetDky");
    std::copy(N_VGetArrayPointer(tmp_), N_VGetArrayPointer(tmp_) + kN, y);
  }

  void AddStats(SolverStats* st) override {
    long v = 0;
    ERKStepGetNumSteps(mem_, &v);
    st->steps += v - taken_.steps;
    taken_.steps = v;
    ERKStepGetNumRhsEvals(mem_, &v);
    st->rhs_evals += v - taken_.rhs_evals;
    taken_.rhs_evals = v;
    ERKStepGetNumErrTestFails(mem_, &v);
    st->error_test_failures += v - taken_.error_test_failures;
    taken_.error_test_failures = v;
    ERKStepGetNumGEvals(mem_, &v);
    st->root_evals += v - taken_.root_evals;
    taken_.root_evals = v;
    st->reinits += reinits_;
    reinits_ = 0;
  }

 private:
  static void Check(int flag, const char* what) {
    if (flag < 0)
      throw std::runtime_error(std::string(what) + " failed: " + FlagName(ERKStepGetReturnFlagName, flag));
  }
  static int RhsFn(sunrealtype, N_Vector y, N_Vector ydot, void* ud) {
    auto* self = static_cast<ArkErkStepper*>(ud);
    return self->plant_->Rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
  }
  static int RootFn(sunrealtype, N_Vector y, sunrealtype* g, void* ud) {
    static_cast<ArkErkStepper*>(ud)->plant_->Roots(N_VGetArrayPointer(y), g);
    return 0;
  }
  static void ErrFn(int, const char*, const char*, char* msg, void* ud) {
    static_cast<ArkErkStepper*>(ud)->last_error_ = msg;
  }

  Plant* plant_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, atol_ = nullptr, tmp_ = nullptr;
  void* mem_ = nullptr;
  std::string last_error_;
  SolverStats taken_;
  long reinits_ = 0;
};

// Fixed-step classical RK4 with the same root functions: sign changes over a step are located by
// the Illinois (regula falsi) method on the step fraction, re-integrating a partial RK4 step.
class Rk4Stepper final : public Stepper {
 public:
  Rk4Stepper(const Plant* plant, double h, const double* y0) : plant_(plant), h_(h) { Reset(0.0, y0); }

  void Reset(double t, const double* y) override {
    t_ = t;
    std::copy(y, y + kN, y_.begin());
    plant_->Roots(y_.data(), g_.data());
    ++stats_.reinits;
  }

  Advance Step(double tout, double tstop, double* y) override {
    Advance r{Advance::kReached, tout, {}, {}};
    std::array<double, kN> y1;
    std::array<double, kRoots> g1;
    while (t_ < tout) {
      // Land on tout exactly when it is within round-off of a full step: t_ accumulates sums of
      // h, and a sliver step of ~1e-19 s would cost four RHS evaluations for nothing.
      const double hh = tout - t_ <= h_ * (1.0 + 1e-9) ? tout - t_ : h_;
      if (!RkStep(y_.data(), hh, y1.data())) {
        r.kind = Advance::kFailed;
        r.t = t_;
        r.message = "RK4 state became non-finite";
        std::copy(y_.begin(), y_.end(), y);
        return r;
      }
      ++stats_.steps;
      plant_->Roots(y1.data(), g1.data());
      ++stats_.root_evals;
      // Earliest crossing over this step.
      double best = 2.0;
      std::array<double, kN> ybest{};
      std::array<int, kRoots> dir{};
      for (int k = 0; k < kRoots; ++k) {
        const int d = Crossing(g_[k], g1[k], Plant::kDirections[k]);
        if (d == 0) continue;
        std::array<double, kN> yr;
        const double th = Locate(k, hh, g_[k], g1[k], yr.data());
        if (th < best - 1e-12) {
          best = th;
          ybest = yr;
          dir = {};
          dir[k] = d;
        } else if (std::abs(th - best) <= 1e-12) {
          dir[k] = d;
        }
      }
      if (best <= 1.0) {
        t_ += best * hh;
        y_ = ybest;
        plant_->Roots(y_.data(), g_.data());
        std::copy(y_.begin(), y_.end(), y);
        r.kind = Advance::kRoot;
        r.t = t_;
        r.roots = dir;
        return r;
      }
      t_ = (hh == tout - t_) ? tout : t_ + hh;
      y_ = y1;
      g_ = g1;
    }
    (void)tstop;
    std::copy(y_.begin(), y_.end(), y);
    r.t = t_;
    return r;
  }
  // No dense output: the driver stops RK4 at every grid instant (the fixed step is cut there).
  bool Dense() const override { return false; }
  void Interpolate(double, double*) override { throw std::logic_error("RK4 stepper has no dense output"); }

  void AddStats(SolverStats* st) override {
    st->steps += stats_.steps;
    st->rhs_evals += stats_.rhs_evals;
    st->root_evals += stats_.root_evals;
    st->reinits += stats_.reinits;
    stats_ = {};
  }

 private:
  static int Crossing(double g0, double g1, int direction) {
    if (g0 == 0.0) return 0;  // an initially-zero root is inactive until it moves away (as CVODE)
    if (g0 < 0.0 && g1 >= 0.0 && direction >= 0) return 1;
    if (g0 > 0.0 && g1 <= 0.0 && direction <= 0) return -1;
    return 0;
  }
  bool RkStep(const double* y0, double h, double* y1) {
    std::array<double, kN> k1, k2, k3, k4, tmp;
    bool ok = plant_->Rhs(y0, k1.data());
    for (int i = 0; i < kN; ++i) tmp[i] = y0[i] + 0.5 * h * k1[i];
    ok = plant_->Rhs(tmp.data(), k2.data()) && ok;
    for (int i = 0; i < kN; ++i) tmp[i] = y0[i] + 0.5 * h * k2[i];
    ok = plant_->Rhs(tmp.data(), k3.data()) && ok;
    for (int i = 0; i < kN; ++i) tmp[i] = y0[i] + h * k3[i];
    ok = plant_->Rhs(tmp.data(), k4.data()) && ok;
    stats_.rhs_evals += 4;
    for (int i = 0; i < kN; ++i) y1[i] = y0[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    return ok;
  }
  // Returns the step fraction θ ∈ (0, 1] of the crossing of root k and the state there (the
  // state just past the crossing, so the event sees the new side).
  double Locate(int k, double h, double ga, double gb, double* yr) {
    double a = 0.0, b = 1.0;
    std::array<double, kN> ytmp;
    std::array<double, kRoots> g;
    int side = 0;
    for (int it = 0; it < 60 && (b - a) * h > 1e-12; ++it) {
      double th = b - gb * (b - a) / (gb - ga);
      if (!(th > a && th < b)) th = 0.5 * (a + b);
      RkStep(y_.data(), th * h, ytmp.data());
      plant_->Roots(ytmp.data(), g.data());
      ++stats_.root_evals;
      if ((g[k] > 0.0) == (ga > 0.0) && g[k] != 0.0) {
        a = th;
        ga = g[k];
        if (side == -1) gb *= 0.5;
        side = -1;
      } else {
        b = th;
        gb = g[k];
        if (side == 1) ga *= 0.5;
        side = 1;
      }
    }
    RkStep(y_.data(), b * h, yr);
    return b;
  }

  const Plant* plant_;
  double h_;
  double t_ = 0;
  std::array<double, kN> y_{};
  std::array<double, kRoots> g_{};
  SolverStats stats_;
};

// ---------------------------------------------------------------------------------------------
// Portable normal deviates: std::normal_distribution differs between standard libraries, so the
// polar Box–Muller method is written out on top of the (fully specified) mt19937_64.
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (have_) {
      have_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * Uniform() - 1.0;
      v = 2.0 * Uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double m = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * m;
    have_ = true;
    return u * m;
  }

 private:
  double Uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 rng_;
  bool have_ = false;
  double spare_ = 0;
};

// ---------------------------------------------------------------------------------------------
// The controller: a state machine per finger over three laws (see the header).
enum class FingerLaw { kApproach, kHold, kGrip };

struct VisionFrame {
  double t_capture;
  std::array<double, 2> gap_m;     // measured pad–face distances
  std::array<double, 2> encoder_m; // carriage positions at capture (to advance the stale image)
  double object_m = 0;             // object centre along the closing axis
};

class Controller {
 public:
  Controller(const Gains& g, const std::array<double, 2>& k_f, double vision_latency_s)
      : g_(g),
        k_f_(k_f),
        latency_(vision_latency_s),
        approach_{Pid(g.approach.pid, g.period_s, g.u_max_V, g.period_s),
                  Pid(g.approach.pid, g.period_s, g.u_max_V, g.period_s)},
        hold_{Pid(g.first_contact.pid, g.period_s, g.u_max_V, g.period_s),
              Pid(g.first_contact.pid, g.period_s, g.u_max_V, g.period_s)},
        grip_{Pid(g.grip.pid, g.period_s, g.u_max_V, g.period_s), Pid(g.grip.pid, g.period_s, g.u_max_V, g.period_s)} {}

  void OnFrame(const VisionFrame& f) { frames_.push_back(f); }

  /// One tick at time t with the sampled gauge forces and encoder positions; returns voltages.
  std::array<double, 2> Tick(double t, const std::array<double, 2>& force, const std::array<double, 2>& enc) {
    // Frames become usable after the latency.
    while (!frames_.empty() && frames_.front().t_capture + latency_ <= t + 1e-12) {
      latest_ = frames_.front();
      have_frame_ = true;
      frames_.pop_front();
    }
    std::array<double, 2> vel{};
    if (have_prev_)
      for (int i = 0; i < 2; ++i) vel[i] = (enc[i] - prev_enc_[i]) / g_.period_s;
    prev_enc_ = enc;
    have_prev_ = true;

    // Contact detection (§6.2.3): the filtered gauge force crosses the threshold.
    for (int i = 0; i < 2; ++i) {
      if (law_[i] != FingerLaw::kApproach || !(force[i] > g_.first_contact.threshold_N)) continue;
      detect_t_[i] = t;
      // The object where the first finger touched it (the last image before the touch), the
      // reference of the grip's position errors.
      if (law_[1 - i] == FingerLaw::kApproach) object_ref_ = latest_.object_m;
      law_[i] = FingerLaw::kHold;
      hold_[i].Reset();
      events_.push_back({t, "finger " + std::to_string(i + 1) + " detects contact"});
    }
    if (law_[0] != FingerLaw::kApproach && law_[1] != FingerLaw::kApproach && law_[0] != FingerLaw::kGrip) {
      // Both touched: position + force control (eq. 6.8). The holding finger's integrator carries
      // over (bumpless); the newcomer starts fresh.
      for (int i = 0; i < 2; ++i) {
        grip_[i].Reset();
        if (!std::isnan(detect_t_[i]) && detect_t_[i] < t) grip_[i].SetIntegrator(hold_[i].integrator());
        law_[i] = FingerLaw::kGrip;
      }
      // References for d_i of eq. 6.8: where the tips and the object are when both touch.
      for (int i = 0; i < 2; ++i) tip_ref_[i] = enc[i] - force[i] / k_f_[i];
      grip_start_ = t;
      events_.push_back({t, "mode grip"});
    }

    std::array<double, 2> u{};
    // Distances from the latest frame, advanced by the encoder motion since its capture.
    std::array<double, 2> d{}, ddot{};
    for (int i = 0; i < 2; ++i) {
      if (law_[i] != FingerLaw::kApproach) continue;
      d[i] = have_frame_ ? latest_.gap_m[i] - (enc[i] - latest_.encoder_m[i]) : 0.0;
      ddot[i] = -vel[i];
    }
    // Grip position errors d_i (eq. 6.8), positive when finger i should close further.
    std::array<double, 2> dg{};
    if (g_.grip.position == GripPosition::kDifferential) {
      // Displacement of the touched surface point from where it was touched, from the camera
      // (object centre, §6.3.4): the object moving toward finger 2 makes finger 1 back off and
      // finger 2 push. Pad compression does not enter.
      const double shift = latest_.object_m - object_ref_;
      dg = {-shift, shift};

    } else {
      // Literal §6.3.2: fingertip (encoder minus the gauge's beam deflection) from its position
      // at grip start.
      for (int i = 0; i < 2; ++i) dg[i] = tip_ref_[i] - (enc[i] - force[i] / k_f_[i]);
    }
    for (int i = 0; i < 2; ++i) {
      const int j = 1 - i;
      switch (law_[i]) {
        case FingerLaw::kApproach:
          if (g_.approach.mode == ApproachMode::kConstantVoltage) {
            u[i] = std::clamp(g_.approach.voltage_V, -g_.u_max_V, g_.u_max_V);
          } else if (have_frame_) {
            // eq. 6.7; a finger already in contact counts as d_j = 0, ḋ_j = 0.
            const double e = d[i] + 1e-3 * g_.approach.aim_mm + g_.approach.alpha_d * (d[i] - d[j]) +
                             g_.approach.alpha_v * (ddot[i] - ddot[j]);
            u[i] = approach_[i].Update(0.0, -e);
          }
          break;
        case FingerLaw::kHold:
          u[i] = hold_[i].Update(g_.first_contact.hold_N, force[i]);
          break;
        case FingerLaw::kGrip: {
          // eq. 6.8 with e_f = β_d d_i + β_f (F* − f_i) written as set-point − measurement so the
          // derivative acts on the measurement.
          u[i] = grip_[i].Update(g_.grip.beta_f * g_.grip.target_N, g_.grip.beta_f * force[i] - g_.grip.beta_d * dg[i]);
          break;
        }
      }
    }
    // Done: both forces within tolerance for settle_s.
    if (law_[0] == FingerLaw::kGrip && law_[1] == FingerLaw::kGrip && !done_) {
      const double tol = g_.grip.tolerance * g_.grip.target_N;
      const bool in = std::abs(force[0] - g_.grip.target_N) <= tol && std::abs(force[1] - g_.grip.target_N) <= tol;
      if (!in) settle_start_ = NAN;
      else if (std::isnan(settle_start_)) settle_start_ = t;
      if (in && t - settle_start_ >= g_.grip.settle_s - 1e-9) {
        done_ = true;
        time_to_grip_ = settle_start_;
        events_.push_back({t, "mode done"});
      }
    }
    return u;
  }

  GraspMode Mode() const {
    if (done_) return GraspMode::kDone;
    if (law_[0] == FingerLaw::kGrip) return GraspMode::kGrip;
    if (law_[0] == FingerLaw::kHold || law_[1] == FingerLaw::kHold) return GraspMode::kFirstContact;
    return GraspMode::kApproach;
  }
  FingerLaw law(int i) const { return law_[i]; }
  double detect_t(int i) const { return detect_t_[i]; }
  double grip_start() const { return grip_start_; }
  double time_to_grip() const { return time_to_grip_; }
  std::vector<SimEvent>& events() { return events_; }

 private:
  const Gains& g_;
  std::array<double, 2> k_f_;
  double latency_;
  std::array<Pid, 2> approach_, hold_, grip_;
  std::array<FingerLaw, 2> law_{FingerLaw::kApproach, FingerLaw::kApproach};
  std::deque<VisionFrame> frames_;
  VisionFrame latest_{};
  bool have_frame_ = false;
  std::array<double, 2> prev_enc_{};
  bool have_prev_ = false;
  std::array<double, 2> detect_t_{NAN, NAN};
  std::array<double, 2> tip_ref_{};
  double object_ref_ = 0;
  double grip_start_ = NAN, settle_start_ = NAN, time_to_grip_ = NAN;
  bool done_ = false;
  std::vector<SimEvent> events_;
};

models::FingerParams ApplyPad(models::FingerParams p, const std::string& pad) {
  if (pad != "model") p.pad = models::PadByName(pad);
  return p;
}

std::string At(double t) { return "t = " + FormatNumber(std::round(t * 1e6) / 1e6) + " s"; }
// Two significant digits ("3e+07", "6e-07", "0.00012"), for sizes quoted in messages.
std::string Sig2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", v);
  return b;
}

// The fingers of the plant: the model with the scenario's pads and finger 2's motor mismatch.
std::array<models::FingerParams, 2> PlantFingers(const GraspModel& model, const Scenario& sc) {
  std::array<models::FingerParams, 2> fp = {ApplyPad(model.fingers[0], sc.pad1), ApplyPad(model.fingers[1], sc.pad2)};
  fp[1].k_t_Nm_per_A *= sc.k_t_scale;
  fp[1].R_ohm *= sc.R_scale;
  fp[1].F_c_N *= sc.friction_scale;
  fp[1].F_s_N *= sc.friction_scale;
  fp[1].c_N_s_per_m *= sc.friction_scale;
  for (int i = 0; i < 2; ++i) {
    try {
      fp[i].Validate();
    } catch (const std::invalid_argument& e) {
      throw InputError("finger model " + std::to_string(i + 1), e.what());
    }
  }
  return fp;
}

Plant MakePlant(const std::array<models::FingerParams, 2>& fp, const Scenario& sc) {
  Plant plant;
  for (int i = 0; i < 2; ++i) {
    plant.p[i] = models::FingerRhsParams<double>::FromParams(fp[i]);
    plant.pad[i] = fp[i].pad;
  }
  plant.mass = sc.mass_g * 1e-3;
  plant.mu_s = sc.mu_static;
  plant.mu_k = sc.mu_kinetic;
  plant.width = sc.width_mm * 1e-3;
  plant.h_c = sc.contact_height_mm * 1e-3;
  plant.gap0 = {sc.d1_effective_mm() * 1e-3, sc.d2_effective_mm() * 1e-3};
  plant.tau_filter = 1.0 / (2.0 * M_PI * sc.gauge_lowpass_hz);
  plant.Prepare();
  return plant;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

double JacobianCheck(const GraspModel& model, const Scenario& sc) {
  std::string why;
  if (!sc.IsValid(&why)) throw InputError("scenario " + sc.name, why);
  Plant plant = MakePlant(PlantFingers(model, sc), sc);
  // Both pads pressed (0.2 and 0.1 mm), beams deflected, fingers and object moving, the object
  // slipping; then the same with the object stuck and finger 2 free.
  std::array<double, kN> s{};
  s[models::kI] = 0.05, s[models::kY] = plant.gap0[0] + 2.1e-4, s[models::kX] = s[models::kY] + 1e-4;
  s[models::kV] = 5e-3, s[models::kW] = 6e-3;
  s[5 + models::kI] = -0.02, s[5 + models::kY] = plant.gap0[1] + 0.9e-4, s[5 + models::kX] = s[5 + models::kY] + 5e-5;
  s[5 + models::kV] = 2e-3, s[5 + models::kW] = 1e-3;
  s[kPhi] = 0.3, s[kPhi + 1] = 0.2, s[kObjX] = 1e-5, s[kObjV] = 1e-3;
  plant.u = {2.0, -1.0};
  double worst = 0.0;
  for (int variant = 0; variant < 2; ++variant) {
    plant.sticking = variant == 1;
    plant.slip_dir = variant == 1 ? 0.0 : 1.0;
    if (variant == 1) s[5 + models::kY] = plant.gap0[1] - 1e-3, s[kObjV] = 0.0;
    std::array<double, kN * kN> jac{};
    plant.Jacobian(s.data(), jac.data());
    for (int r = 0; r < kN; ++r) {
      std::array<double, kN> fd{};
      double row_scale = 0.0;
      for (int c = 0; c < kN; ++c) {
        // Central difference, step relative to the state's size (positions ~mm, speeds ~mm/s).
        const double h = 1e-6 * std::max(std::abs(s[c]), 1e-3);
        std::array<double, kN> sp = s, sm = s, fp{}, fm{};
        sp[c] += h;
        sm[c] -= h;
        plant.Rhs(sp.data(), fp.data());
        plant.Rhs(sm.data(), fm.data());
        fd[c] = (fp[r] - fm[r]) / (2 * h);
        row_scale = std::max(row_scale, std::abs(jac[c * kN + r]));
      }
      if (row_scale == 0.0) continue;
      for (int c = 0; c < kN; ++c) worst = std::max(worst, std::abs(jac[c * kN + r] - fd[c]) / row_scale);
    }
  }
  return worst;
}

GraspModel MakeGraspModel(const models::FingerModelFile& finger1, const models::FingerModelFile* finger2) {
  GraspModel m;
  m.fingers[0] = finger1.params;
  m.fingers[1] = finger2 ? finger2->params : finger1.params;
  return m;
}

const char* IntegratorName(Integrator i) {
  switch (i) {
    case Integrator::kCvodeBdf:
      return "bdf";
    case Integrator::kCvodeAdams:
      return "adams";
    case Integrator::kArkodeErk:
      return "erk";
    case Integrator::kRk4:
      return "rk4";
  }
  return "?";
}

namespace {
constexpr Integrator kIntegrators[] = {Integrator::kCvodeBdf, Integrator::kCvodeAdams, Integrator::kArkodeErk,
                                       Integrator::kRk4};
}  // namespace

const NameList& IntegratorNames() {
  static const NameList names = NamesOf(kIntegrators, IntegratorName);
  return names;
}

Integrator IntegratorFromName(const std::string& name) {
  for (Integrator i : kIntegrators)
    if (name == IntegratorName(i)) return i;
  throw std::invalid_argument("unknown integrator '" + name + "' (expected " +
                              JoinNames(IntegratorNames(), ", ", " or ") + ")");
}

const char* SimStatusName(SimStatus s) {
  switch (s) {
    case SimStatus::kOk: return "ok";
    case SimStatus::kSolverFailed: return "solver_failed";
    case SimStatus::kDiverged: return "diverged";
    case SimStatus::kWorkLimit: return "work_limit";
    case SimStatus::kInputError: return "input_error";
  }
  return "?";
}

const char* GraspModeName(GraspMode m) {
  switch (m) {
    case GraspMode::kApproach: return "approach";
    case GraspMode::kFirstContact: return "first_contact";
    case GraspMode::kGrip: return "grip";
    case GraspMode::kDone: return "done";
  }
  return "?";
}

bool SimOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(rtol >= 1e-14 && rtol <= 1e-2)) return fail("rtol must be in [1e-14, 1e-2]");
  // A step under the round-off of t (≈ 4e-16 s at t = 3 s) would not advance at all: refused, not
  // a hang. Whether a valid step finishes within max_steps depends on the duration: SimulateGrasp
  // checks that before it starts (a 3 s grasp needs at least 6e-7 s under the default cap).
  if (!(rk4_step_s >= 1e-7 && rk4_step_s <= 1e-2)) return fail("rk4_step_s must be in [1e-7, 0.01] s");
  if (!(output_dt_s >= 0.0) || !std::isfinite(output_dt_s))
    return fail("output_dt_s must be finite and >= 0");
  if (output_dt_s > 0.0 && output_dt_s < 1e-6) return fail("output_dt_s below 1 µs is refused");
  if (max_steps <= 0 || max_events <= 0 || !(max_wall_s > 0.0)) return fail("work caps must be positive");
  if (stall_steps <= 0 || !(stall_span_s >= 0.0) || !std::isfinite(stall_span_s))
    return fail("stall_steps must be > 0 and stall_span_s finite and >= 0");
  if (!(stroke_mm > 0.0)) return fail("stroke_mm must be positive");
  if (!(impact_window_s >= 0.0)) return fail("impact_window_s must be >= 0");
  return true;
}

namespace {

// Appended to every failure of the integration or of the state checks; SimulateGrasp replaces it
// once it knows what is to blame (SimOptions::diagnose).
constexpr const char* kUnstableHint = "; the gains are probably unstable";

SimResult SimulateOnce(const GraspModel& model, const Gains& gains, const Scenario& sc,
                       const SimOptions& opt) {
  std::string why;
  if (!sc.IsValid(&why)) throw InputError("scenario " + sc.name, why);
  if (!gains.IsValid(&why)) throw InputError("gains", why);
  if (!opt.IsValid(&why)) throw InputError("simulation options", why);
  const auto wall_start = std::chrono::steady_clock::now();

  const std::array<models::FingerParams, 2> fp = PlantFingers(model, sc);
  Plant plant = MakePlant(fp, sc);

  std::array<double, kN> y{};
  std::unique_ptr<Stepper> stepper;
  if (opt.integrator == Integrator::kCvodeBdf || opt.integrator == Integrator::kCvodeAdams)
    stepper =
        std::make_unique<CvodeStepper>(&plant, opt.rtol, opt.integrator == Integrator::kCvodeAdams, y.data());
  else if (opt.integrator == Integrator::kArkodeErk)
    stepper = std::make_unique<ArkErkStepper>(&plant, opt.rtol, y.data());
  else stepper = std::make_unique<Rk4Stepper>(&plant, opt.rk4_step_s, y.data());

  Controller ctl(gains, {fp[0].k_f_N_per_m, fp[1].k_f_N_per_m}, sc.vision_latency_s);
  NormalSource gauge_noise(sc.seed), vision_noise(sc.seed ^ 0x9e3779b97f4a7c15ULL);

  SimResult res;
  res.scenario = sc.name;
  res.integrator = opt.integrator;
  SimMetrics& m = res.metrics;
  std::array<double, 2> measured{};
  std::array<bool, 2> in_contact{false, false};
  std::array<double, 2> impact_end{INFINITY, INFINITY};
  double hold_sum = 0, hold_n = 0;
  double x_at_grip = NAN;
  m.hold_max_dev_N = NAN;

  const double T = gains.period_s;
  const double frame_dt = 1.0 / sc.vision_rate_hz;
  const double monitor_dt = 5e-4;  // metrics sampling grid (pad impacts last a few ms), independent of output_dt
  long tick = 0, frame = 0, mon = 0, out = 0;
  double t = 0.0;
  const double t_end = sc.duration_s;
  auto tick_time = [&](long k) { return static_cast<double>(k) * T; };
  auto frame_time = [&](long k) { return static_cast<double>(k) * frame_dt; };

  // Grid instants inside a dense stepper's step are interpolated: sample() and monitor() take the
  // state they read.
  auto sample = [&](double ts, const double* ys) {
    TimeSample s{};
    s.t = ts;
    s.mode = ctl.Mode();
    for (int i = 0; i < 2; ++i) {
      const double* f = ys + 5 * i;
      s.x_mm[i] = 1e3 * f[models::kX];
      s.v_mm_s[i] = 1e3 * f[models::kW];
      s.gap_mm[i] = -1e3 * plant.Penetration(ys, i);
      s.gauge_N[i] = ys[kPhi + i];
      s.measured_N[i] = measured[i];
      s.pad_N[i] = plant.PadForce(ys, i);
      s.u_V[i] = plant.u[i];
    }
    // World positions of the tips (object centre at 0 when centred): finger 1 from the left.
    s.tip_mm[0] = -sc.width_mm / 2 - sc.d1_mm + 1e3 * ys[models::kY];
    s.tip_mm[1] = sc.width_mm / 2 + sc.d2_mm - 1e3 * ys[5 + models::kY];
    s.object_x_mm = sc.offset_mm + 1e3 * ys[kObjX];
    s.object_v_mm_s = 1e3 * ys[kObjV];
    s.sticking = plant.sticking;
    res.series.push_back(s);
  };
  auto monitor = [&](double ts, const double* ys) {
    const double disp = std::abs(1e3 * ys[kObjX]);
    m.max_object_disp_mm = std::max(m.max_object_disp_mm, disp);
    if (ctl.Mode() == GraspMode::kGrip || ctl.Mode() == GraspMode::kDone) {
      if (std::isnan(x_at_grip)) x_at_grip = ys[kObjX];
      m.grip_object_disp_mm = std::max(m.grip_object_disp_mm, std::abs(1e3 * (ys[kObjX] - x_at_grip)));
    }
    for (int i = 0; i < 2; ++i) {
      const double tc_self = i == 0 ? m.t_contact1_s : m.t_contact2_s;
      const double tc_other = i == 0 ? m.t_contact2_s : m.t_contact1_s;
      if (!std::isnan(tc_self) && std::isnan(tc_other)) {
        double& solo = i == 0 ? m.solo_peak1_N : m.solo_peak2_N;
        const double fpad = plant.PadForce(ys, i);
        solo = std::isnan(solo) ? fpad : std::max(solo, fpad);
      }
    }
    for (int i = 0; i < 2; ++i) {
      if (!in_contact[i] && std::isnan(i == 0 ? m.t_contact1_s : m.t_contact2_s)) continue;
      const double tc = i == 0 ? m.t_contact1_s : m.t_contact2_s;
      if (std::isnan(tc) || ts > impact_end[i]) continue;
      double& peak = i == 0 ? m.impact_peak1_N : m.impact_peak2_N;
      double& pad = i == 0 ? m.pad_peak1_N : m.pad_peak2_N;
      peak = std::isnan(peak) ? ys[kPhi + i] : std::max(peak, ys[kPhi + i]);
      const double fpad = plant.PadForce(ys, i);
      pad = std::isnan(pad) ? fpad : std::max(pad, fpad);
    }
    // The first finger's hold quality, after its impact window and before the grip starts.
    if (ctl.Mode() == GraspMode::kFirstContact) {
      const int i = ctl.law(0) == FingerLaw::kHold ? 0 : 1;
      if (ts > ctl.detect_t(i) + opt.impact_window_s) {
        const double dev = std::abs(ys[kPhi + i] - gains.first_contact.hold_N);
        hold_sum += ys[kPhi + i];
        hold_n += 1;
        m.hold_max_dev_N = std::isnan(m.hold_max_dev_N) ? dev : std::max(m.hold_max_dev_N, dev);
      }
    }
  };
  auto fail = [&](SimStatus st, const std::string& msg) {
    res.status = st;
    res.message = msg;
  };
  auto check_state = [&]() -> bool {
    for (int k = 0; k < kN; ++k)
      if (!std::isfinite(y[k])) {
        fail(SimStatus::kDiverged, "state became non-finite at " + At(t) + kUnstableHint);
        return false;
      }
    for (int i = 0; i < 2; ++i) {
      const double travel = 1e3 * std::max(std::abs(y[5 * i + models::kX]), std::abs(y[5 * i + models::kY]));
      if (travel > opt.stroke_mm) {
        fail(SimStatus::kDiverged, "finger " + std::to_string(i + 1) + " left its " +
                                       FormatNumber(opt.stroke_mm) + " mm stroke at " + At(t) +
                                       kUnstableHint);
        return false;
      }
    }
    return true;
  };

  auto handle_event = [&](const Advance& a) {
    ++res.stats.events;
    for (int f = 0; f < 2; ++f) {
      if (a.roots[f] > 0) {
        in_contact[f] = true;
        double& tc = f == 0 ? m.t_contact1_s : m.t_contact2_s;
        if (std::isnan(m.t_contact1_s) && std::isnan(m.t_contact2_s))  // the first touch of all
          m.velocity_diff_mm_s = 1e3 * std::abs(y[models::kW] - y[5 + models::kW]);
        if (std::isnan(tc)) {
          tc = a.t;
          (f == 0 ? m.v_contact1_mm_s : m.v_contact2_mm_s) = 1e3 * y[5 * f + models::kW];
        }
        res.events.push_back({a.t, "contact finger " + std::to_string(f + 1)});
      } else if (a.roots[f] < 0) {
        in_contact[f] = false;
        res.events.push_back({a.t, "release finger " + std::to_string(f + 1)});
      }
    }
    if (a.roots[2] != 0) {
      const double net = plant.PadForce(y.data(), 0) - plant.PadForce(y.data(), 1);
      if (plant.sticking) {
        plant.sticking = false;
        plant.slip_dir = net >= 0 ? 1.0 : -1.0;
        ++m.slips;
        res.events.push_back({a.t, plant.slip_dir > 0 ? "slip +" : "slip -"});
      } else {
        y[kObjV] = 0.0;
        if (std::abs(net) <= plant.StaticLimit()) {
          plant.sticking = true;
          plant.slip_dir = 0.0;
          res.events.push_back({a.t, "stick"});
        } else {
          plant.slip_dir = net >= 0 ? 1.0 : -1.0;
          res.events.push_back({a.t, plant.slip_dir > 0 ? "slip +" : "slip -"});
        }
      }
    }
    if (a.roots[3] != 0 && !plant.tipped) {
      plant.tipped = true;
      m.tipped = true;
      m.t_tipped_s = a.t;
      res.events.push_back({a.t, "tipped"});
    }
    stepper->Reset(a.t, y.data());  // the right-hand side changed shape: restart the BDF history
  };

  // The root finder only sees crossings: a stuck object whose net force already exceeds the
  // static limit (μ_s = 0, or a jump across the limit within one event) starts slipping here.
  // Returns whether it restarted the integrator.
  auto start_slip_if_inconsistent = [&]() {
    if (!plant.sticking) return false;
    const double net = plant.PadForce(y.data(), 0) - plant.PadForce(y.data(), 1);
    if (std::abs(net) <= plant.StaticLimit() || net == 0.0) return false;
    plant.sticking = false;
    plant.slip_dir = net > 0 ? 1.0 : -1.0;
    ++m.slips;
    res.events.push_back({t, plant.slip_dir > 0 ? "slip +" : "slip -"});
    stepper->Reset(t, y.data());
    return true;
  };

  // Main loop over the merged sequence of controller ticks and camera frames.
  bool running = true;
  std::size_t ctl_events_seen = 0;
  // Work caps: checked at every discrete instant and every 256 advances between two (a step size
  // collapsing toward zero inside one tick must not hang the run). The stall guard looks at
  // consecutive windows of at least stall_steps steps; a stall is a solver failure, diagnosed as one.
  long stall_steps0 = 0;
  double stall_t0 = t;
  auto over_caps = [&]() -> bool {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (wall > opt.max_wall_s) {
      fail(SimStatus::kWorkLimit, "wall-clock cap of " + FormatNumber(opt.max_wall_s) + " s reached at " +
                                      At(t) + " (of " + FormatNumber(t_end) + " s)");
      return true;
    }
    stepper->AddStats(&res.stats);
    if (res.stats.steps > opt.max_steps) {
      fail(SimStatus::kWorkLimit, "more than " + std::to_string(opt.max_steps) + " integrator steps by " +
                                      At(t) + " (of " + FormatNumber(t_end) + " s)");
      return true;
    }
    if (res.stats.steps - stall_steps0 >= opt.stall_steps) {
      if (t - stall_t0 < opt.stall_span_s) {  // the integrator cannot continue: a solver failure
        fail(SimStatus::kSolverFailed,
             "the step size collapsed (" + std::to_string(res.stats.steps - stall_steps0) + " steps " +
                 (t > stall_t0 ? "advanced t by only " + Sig2(t - stall_t0) + " s"
                               : std::string("did not advance t")) +
                 ") at " + At(t) + " (of " + FormatNumber(t_end) + " s)" + kUnstableHint);
        return true;
      }
      stall_steps0 = res.stats.steps;
      stall_t0 = t;
    }
    return false;
  };
  // A fixed step takes at least duration / step steps: past the step cap the run cannot finish,
  // so it is not started (a 1e-7 s RK4 step used to run 5e6 steps to t = 0.5 s first).
  if (opt.integrator == Integrator::kRk4 && t_end / opt.rk4_step_s > static_cast<double>(opt.max_steps)) {
    fail(SimStatus::kWorkLimit, "the RK4 step of " + Sig2(opt.rk4_step_s) + " s takes at least " +
                                    Sig2(t_end / opt.rk4_step_s) + " steps for the " + FormatNumber(t_end) +
                                    " s grasp, more than the cap of " + std::to_string(opt.max_steps) +
                                    ": the step must be above " +
                                    Sig2(t_end / static_cast<double>(opt.max_steps)) + " s");
    running = false;
  }
  long advances = 0;
  while (running) {
    const double t_tick = tick_time(tick), t_frame = frame_time(frame);
    double t_stop = std::min(t_tick, t_frame);
    const bool is_end = t_stop >= t_end - 1e-9;
    if (is_end) t_stop = t_end;
    // Integrate from t to t_stop, sampling the metrics grid and the output grid on the way.
    // Instants closer than kTimeEps count as equal (CVODE refuses a tout that close to t).
    constexpr double kTimeEps = 1e-9;
    while (t < t_stop) {
      if (t_stop - t < kTimeEps) {
        t = t_stop;
        break;
      }
      const auto t_mon = [&] { return static_cast<double>(mon) * monitor_dt; };
      const auto t_out = [&] {
        return opt.output_dt_s > 0 ? static_cast<double>(out) * opt.output_dt_s : INFINITY;
      };
      const double tout = std::min({t_stop, t_mon(), t_out()});
      if (tout - t < kTimeEps) {  // a grid point at the current time (after an event): take it now
        if (t_mon() - t < kTimeEps) monitor(t, y.data()), ++mon;
        if (t_out() - t < kTimeEps) sample(t, y.data()), ++out;
        continue;
      }
      const Advance a = stepper->Step(tout, t_stop, y.data());
      t = a.t;
      if (a.kind == Advance::kFailed) {
        fail(SimStatus::kSolverFailed,
             a.message + " at " + At(t) + " (of " + FormatNumber(t_end) + " s)" + kUnstableHint);
        running = false;
        break;
      }
      if (!check_state() || (++advances % 256 == 0 && over_caps())) {
        running = false;
        break;
      }
      // A dense stepper's step may pass grid instants: interpolate them (at a root, only those
      // before it; one at the root itself is taken after the event, as on the fixed-step path).
      bool restarted = false;
      if (stepper->Dense()) {
        const std::array<double, kN> y_end = y;
        const double t_end_step = a.t;
        const bool at_root = a.kind == Advance::kRoot;
        const auto passed = [&](double tg) { return at_root ? tg < t_end_step : tg <= t_end_step; };
        for (double tg; !restarted && passed(tg = std::min(t_mon(), t_out()));) {
          stepper->Interpolate(tg, y.data());
          t = tg;
          if (t_mon() == tg) {
            restarted = start_slip_if_inconsistent();
            monitor(t, y.data());
            ++mon;
          }
          if (t_out() == tg) sample(t, y.data()), ++out;
        }
        if (restarted) continue;  // the rest of the step is void: the object slips from t on
        y = y_end;
        t = t_end_step;
      }
      if (a.kind == Advance::kRoot) {
        handle_event(a);
        start_slip_if_inconsistent();
        if (res.stats.events > opt.max_events) {
          fail(SimStatus::kWorkLimit, "more than " + std::to_string(opt.max_events) + " events by " + At(t) +
                                          " (of " + FormatNumber(t_end) + " s; stick–slip chattering?)");
          running = false;
          break;
        }
        continue;
      }
      if (t_mon() - t < kTimeEps)
        start_slip_if_inconsistent(), monitor(t, y.data()), ++mon;  // on the fixed grid only
      if (t_out() - t < kTimeEps) sample(t, y.data()), ++out;
    }
    if (!running) break;
    if (is_end) break;
    // Discrete instants at t_stop.
    if (std::abs(t_frame - t_stop) <= 1e-9) {
      VisionFrame f;
      f.t_capture = t_stop;
      for (int i = 0; i < 2; ++i) {
        f.gap_m[i] = -plant.Penetration(y.data(), i) + 1e-3 * sc.vision_noise_mm * vision_noise();
        f.encoder_m[i] = y[5 * i + models::kX];
      }
      f.object_m = y[kObjX] + 1e-3 * sc.vision_noise_mm * vision_noise();
      ctl.OnFrame(f);
      ++frame;
    }
    if (std::abs(t_tick - t_stop) <= 1e-9) {
      for (int i = 0; i < 2; ++i) measured[i] = y[kPhi + i] + sc.gauge_noise_N * gauge_noise();
      const auto u = ctl.Tick(t_stop, measured, {y[models::kX], y[5 + models::kX]});
      const bool changed = u != plant.u;
      plant.u = u;
      for (; ctl_events_seen < ctl.events().size(); ++ctl_events_seen) {
        res.events.push_back(ctl.events()[ctl_events_seen]);
        for (int i = 0; i < 2; ++i)
          if (std::isnan(i == 0 ? m.t_detect1_s : m.t_detect2_s) && !std::isnan(ctl.detect_t(i))) {
            (i == 0 ? m.t_detect1_s : m.t_detect2_s) = ctl.detect_t(i);
            impact_end[i] = ctl.detect_t(i) + opt.impact_window_s;
          }
      }
      if (changed && opt.reinit_at_ticks) stepper->Reset(t_stop, y.data());  // ZOH input jumps here
      ++tick;
    }
    if (over_caps()) break;
  }
  stepper->AddStats(&res.stats);
  res.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  res.t_reached_s = t;

  // Figures of merit.
  if (!std::isnan(m.t_contact1_s) || !std::isnan(m.t_contact2_s)) {
    if (std::isnan(m.t_contact2_s) || m.t_contact1_s < m.t_contact2_s) m.first_finger = 1;
    else if (std::isnan(m.t_contact1_s) || m.t_contact2_s < m.t_contact1_s) m.first_finger = 2;
    else m.first_finger = 1;
  }
  m.contact_lag_s = std::abs(m.t_contact1_s - m.t_contact2_s);
  m.hold_mean_N = hold_n > 0 ? hold_sum / hold_n : NAN;
  m.final_object_disp_mm = 1e3 * y[kObjX];
  m.t_grip_start_s = ctl.grip_start();
  m.time_to_grip_s = ctl.time_to_grip();
  m.final_force1_N = y[kPhi];
  m.final_force2_N = y[kPhi + 1];
  std::stable_sort(res.events.begin(), res.events.end(),
                   [](const SimEvent& a, const SimEvent& b) { return a.t_s < b.t_s; });
  return res;
}

bool Failed(const SimResult& r) {
  return r.status == SimStatus::kSolverFailed || r.status == SimStatus::kDiverged;
}
// The parts of the gains the grasp uses (not the provenance, not the positioning module's).
bool SameGraspGains(const Gains& a, const Gains& b) {
  return a.period_s == b.period_s && a.u_max_V == b.u_max_V && a.approach == b.approach &&
         a.first_contact == b.first_contact && a.grip == b.grip;
}
bool SameScenario(Scenario a, const Scenario& b) {
  a.name = b.name;
  return a == b;
}
std::string AtReached(const SimResult& r) { return "at " + At(r.t_reached_s); }

}  // namespace

SimResult SimulateGrasp(const GraspModel& model, const Gains& gains, const Scenario& sc,
                        const SimOptions& opt) {
  SimResult res = SimulateOnce(model, gains, sc, opt);
  if (!opt.diagnose || !Failed(res)) return res;
  // Each check re-runs the grasp under CVODE BDF, which picks its own steps, with one thing changed.
  SimOptions bdf = opt;
  bdf.integrator = Integrator::kCvodeBdf;
  bdf.output_dt_s = 0.0;
  const auto no_verdict = [&](const std::string& check, const SimResult& r) {  // a work cap: the hint stays
    res.message += " (the check " + check + " stopped: " + r.message + ")";
    return res;
  };
  std::string msg = res.message;  // a verdict replaces the generic hint
  if (const std::size_t h = msg.rfind(kUnstableHint); h != std::string::npos) msg.erase(h);
  const auto verdict = [&](FailureCause cause, const std::string& why) {
    res.cause = cause;
    res.message = msg + why;
    return res;
  };

  // 1. The time stepper. A fixed step has no error control: past its stability limit (h·|λ| ≈ 2.8
  // for RK4) a stiffer plant (a stiff finger model, a fast gauge filter) blows up exactly as
  // unstable gains do; Adams with fixed-point iteration and ERK likewise fail on stiff modes.
  SimResult own = res;  // the failure with the user's gains, as CVODE BDF sees it
  if (opt.integrator != Integrator::kCvodeBdf) {
    own = SimulateOnce(model, gains, sc, bdf);
    if (own.ok()) {
      const std::string which =
          opt.integrator == Integrator::kRk4
              ? "the RK4 step (" + FormatNumber(1e3 * opt.rk4_step_s) + " ms) is too large"
              : std::string(IntegratorName(opt.integrator)) + " is not stable";
      return verdict(FailureCause::kIntegrator,
                     "; CVODE BDF runs the same grasp to t = " + FormatNumber(own.t_reached_s) + " s, so " +
                         which + " for this plant: take a smaller step or another integrator");
    }
    if (!Failed(own)) return no_verdict("under CVODE BDF", own);
    msg += "; CVODE BDF fails too (" + AtReached(own) + ")";
  }

  // 2. The gains, the scenario or the finger model: the shipped default gains run the shipped
  // model on the default scenario (GraspSim.FailuresAreBlamedOnWhatCausesThem keeps it so).
  const Gains g0;
  const GraspModel m0 = MakeGraspModel(models::FingerModelFile{});
  const Scenario s0;
  const SimResult a = SameGraspGains(gains, g0) ? own : SimulateOnce(model, g0, sc, bdf);
  if (a.ok())
    return verdict(FailureCause::kGains,
                   "; the shipped default gains run the same grasp to t = " + FormatNumber(a.t_reached_s) +
                       " s: the gains are probably unstable");
  if (!Failed(a)) return no_verdict("with the shipped default gains", a);
  const bool shipped = SameGraspGains(gains, g0) && model.fingers == m0.fingers;
  const SimResult b = model.fingers == m0.fingers ? a : SimulateOnce(m0, g0, sc, bdf);
  if (Failed(b))
    return verdict(
        FailureCause::kScenario,
        (shipped ? std::string("; these are the shipped default gains and finger model")
                 : "; the shipped default gains and finger model fail on this scenario as well (" +
                       AtReached(b) + ")") +
            ", which run the default scenario: this scenario is out of the simulator's reach, check "
            "it for an extreme value");
  if (!b.ok()) return no_verdict("with the shipped gains and model", b);
  const SimResult c = SameScenario(sc, s0) ? a : SimulateOnce(model, g0, s0, bdf);
  if (Failed(c))
    return verdict(FailureCause::kModel,
                   "; with the shipped default gains this finger model fails on the default scenario (" +
                       AtReached(c) +
                       "), where the shipped model runs: check the model for an extreme "
                       "value, or tune gains for it (grasp tune)");
  if (!c.ok()) return no_verdict("on the default scenario", c);
  return verdict(FailureCause::kUnknown,
                 "; the shipped default gains fail here too (" + AtReached(a) +
                     "), though they run this scenario with the shipped finger model and "
                     "the default scenario with this model: check the two together for "
                     "extreme values");
}

}  // namespace graspkit::control
