// Jet arithmetic (ceres::Jet = value + Eigen fixed-size derivative vector) calls Eigen's assignment
// loops, which GCC leaves out of line at EIGEN_STRONG_INLINE = `inline`: a function call per Jet
// operation. Forcing them inline in this file (before any Eigen header) is measured in
// bench/identify_bench.
#define EIGEN_STRONG_INLINE __attribute__((always_inline)) inline
#include "graspkit/models/identify.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <sstream>

#include "graspkit/models/file_io.hpp"
#include "graspkit/models/finger_sim.hpp"

namespace graspkit::models {
namespace {

const std::vector<std::string> kPlotColumns = {"t_s", "u_V", "x_mm", "x_sim_mm", "f_N", "f_sim_N"};

// An earlier `--plot` run's files in the folder, so it holds this run's logs only (a log fitted
// before, and no longer, kept its curves; a log now without force kept its force figure). A set
// is known by its CSV, `<log>_fit.csv` or `<log>_validation.csv` with this header; then it and
// its figures `<log>_<suffix>_{x,f}.{png,svg}` go. Other files in the folder are not touched.
void RemoveEarlierPlots(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::string header;
  for (const auto& c : kPlotColumns) header += (header.empty() ? "" : ",") + c;
  std::vector<fs::path> sets;  // collected first: removing while iterating is unspecified
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const fs::path& p = e.path();
    const std::string stem = p.stem().string();
    const bool named = stem.ends_with("_fit") || stem.ends_with("_validation");
    if (!named || p.extension() != ".csv" || !e.is_regular_file(ec)) continue;
    std::ifstream in(p);
    std::string first;
    std::getline(in, first);
    if (!first.empty() && first.back() == '\r') first.pop_back();
    if (first == header) sets.push_back(p);
  }
  for (const auto& csv : sets) {
    const fs::path base = csv.parent_path() / csv.stem();
    RemoveOwnFiles(base.parent_path(), {base.filename().string() + "_x", base.filename().string() + "_f"},
                   {".png", ".svg"});
    fs::remove(csv, ec);
  }
}

constexpr int kTheta = 9;  // size of the parameter block (FittableFingerParams)
constexpr int kZ = kFingerStateSize;
enum ThetaIndex { tR, tL, tKt, tJ, tC, tFc, tKf, tCf, tMtip };

// Segment states are stored scaled so that Ceres sees numbers of order one:
// z = [i (A), x (mm), v (mm/s), x − y (µm), v − w (mm/s)].
template <class T>
void ZToState(const T* z, T* s) {
  s[kI] = z[0];
  s[kX] = z[1] * 1e-3;
  s[kV] = z[2] * 1e-3;
  s[kY] = s[kX] - z[3] * 1e-6;
  s[kW] = s[kV] - z[4] * 1e-3;
}
template <class T>
void StateToZ(const T* s, T* z) {
  z[0] = s[kI];
  z[1] = s[kX] * 1e3;
  z[2] = s[kV] * 1e3;
  z[3] = (s[kX] - s[kY]) * 1e6;
  z[4] = (s[kV] - s[kW]) * 1e3;
}

// Everything the residuals need that does not change during a fit.
struct Setup {
  FingerParams prior;
  std::array<double, kTheta> nominal{};
  bool tie_stribeck = false;
  double dt = 1e-3;
  int substeps = 4;
  // Continuity weights per scaled state (relative to the x weight): a defect of 1 mA, 1 µm,
  // 0.1 mm/s, 1 µm of deflection or 0.1 mm/s of tip slip costs as much as a 1 µm-per-σ x residual.
  std::array<double, kZ> w_cont{};
};

template <class T>
FingerRhsParams<T> MakeRhs(const Setup& su, const T* th) {
  FingerRhsParams<T> p = FingerRhsParams<T>::FromParams(su.prior);
  p.R = T(su.nominal[tR]) * th[tR];
  p.L = T(su.nominal[tL]) * th[tL];
  p.k_t = T(su.nominal[tKt]) * th[tKt];
  p.J = T(su.nominal[tJ]) * th[tJ];
  p.c = T(su.nominal[tC]) * th[tC];
  p.F_c = T(su.nominal[tFc]) * th[tFc];
  if (su.tie_stribeck) p.F_s = p.F_c;
  p.k_f = T(su.nominal[tKf]) * th[tKf];
  p.c_f = T(su.nominal[tCf]) * th[tCf];
  p.m_tip = T(su.nominal[tMtip]) * th[tMtip];
  return p;
}

inline double Value(double x) { return x; }
template <class J>
double Value(const J& x) {
  return x.a;
}
template <class T>
bool FiniteValue(const T& x) {
  return std::isfinite(Value(x));
}

// One log as the residuals see it, with per-sample robust weights (1 without a loss).
struct LogData {
  const GripperLog* log = nullptr;
  bool contact = false;
  std::vector<double> rw_x, rw_f;
};

// Simulates samples [k0, k0 + n) of a log from the segment's start state z0 and returns the
// weighted output errors, then the weighted state reached at k0 + n (the continuity rows; zeros
// when there is no next segment). Single shooting is the case k0 = 0, n = the whole log.
struct SegmentResidual {
  const Setup* su;
  const LogData* ld;
  std::size_t k0, n;
  bool has_next;
  double wx, wf;  // 1/σ_x [1/m], 1/σ_f [1/N]

  int NumData() const { return static_cast<int>(n) * (ld->log->has_force() ? 2 : 1); }
  int NumResiduals() const { return NumData() + kZ; }
  double ContinuityWeight(int i) const { return su->w_cont[i] * wx * 1e-3; }

  template <class T>
  bool operator()(const T* th, const T* z0, const T* wall_mm, T* r) const {
    const FingerRhsParams<T> p = MakeRhs(*su, th);
    const FingerRhsConstants<T> q = FingerRhsConstants<T>::From(p);
    FingerContact<T> c;
    c.enabled = ld->contact;
    c.k = T(su->prior.pad.k_N_per_m_n);
    c.n = su->prior.pad.n;
    c.alpha = T(su->prior.pad.alpha_s_per_m);
    c.wall = wall_mm[0] * 1e-3;
    T s[kZ];
    ZToState(z0, s);
    // RK4's stability interval on the real axis is |hλ| < 2.78; the armature pole is −R/L.
    if (!(Value(p.R / p.L) * (su->dt / su->substeps) < 2.5)) return false;
    const GripperLog& log = *ld->log;
    const bool has_f = log.has_force();
    int m = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = k0 + j;
      r[m++] = (s[kX] - log.x_m[k]) * (wx * ld->rw_x[k]);
      if (has_f) r[m++] = (CalcGaugeForce(p, s) - log.f_N[k]) * (wf * ld->rw_f[k]);
      if (j + 1 < n || has_next) AdvanceFinger(q, c, T(log.u_V[k]), su->dt, su->substeps, s);
    }
    T zend[kZ];
    StateToZ(s, zend);
    for (int i = 0; i < kZ; ++i) r[m++] = has_next ? zend[i] * ContinuityWeight(i) : T(0.0);
    // A trial step outside RK4's stability region (e.g. L near its lower bound) blows up; report
    // it as a failed evaluation so Ceres shrinks the step instead of meeting non-finite values.
    for (int i = 0; i < kZ; ++i)
      if (!FiniteValue(zend[i])) return false;
    return true;
  }
};

// Forward-mode derivatives of a segment with ceres::Jet, seeded here instead of through
// ceres::AutoDiffCostFunction so that the Jet width can be chosen: 14 (θ, z_k) for a log without
// an obstacle, whose wall block is constant, and 16 (θ, z_k, wall, one idle lane) with one.
// Eigen vectorizes a fixed-size Jet's derivative part only when its length is a multiple of the
// SIMD packet (2 doubles with SSE2); the 15 of AutoDiffCostFunction<…, 9, 5, 1> is not, and ran
// scalar. Measured in bench/identify_bench (with the inlining above): 0.50 s CPU for the Jet fit
// against 0.58 s through AutoDiffCostFunction.
template <int N>
bool EvaluateSegmentJets(const SegmentResidual& f, double const* const* params, double* residuals,
                         double** jacobians) {
  using J = ceres::Jet<double, N>;
  constexpr bool kWithWall = N >= kTheta + kZ + 1;
  J th[kTheta], z0[kZ], wall[1];
  for (int i = 0; i < kTheta; ++i) th[i] = J(params[0][i], i);
  for (int i = 0; i < kZ; ++i) z0[i] = J(params[1][i], kTheta + i);
  wall[0] = kWithWall ? J(params[3][0], kTheta + kZ) : J(params[3][0]);
  const int nres = f.NumResiduals();
  thread_local std::vector<J> r;
  r.assign(static_cast<std::size_t>(nres), J());
  if (!f(th, z0, wall, r.data())) return false;
  double* jt = jacobians ? jacobians[0] : nullptr;
  double* jz = jacobians ? jacobians[1] : nullptr;
  double* jw = jacobians ? jacobians[3] : nullptr;
  for (int i = 0; i < nres; ++i) {
    const J& ri = r[static_cast<std::size_t>(i)];
    residuals[i] = ri.a;
    if (jt)
      for (int j = 0; j < kTheta; ++j) jt[i * kTheta + j] = ri.v[j];
    if (jz)
      for (int j = 0; j < kZ; ++j) jz[i * kZ + j] = ri.v[kTheta + j];
    if (jw) jw[i] = kWithWall ? ri.v[kTheta + kZ] : 0.0;
  }
  return true;
}

// The segment cost over (θ, z_k, z_k+1, wall): the simulation is differentiated (Jets or, for the
// benchmark baseline, central differences) only with respect to (θ, z_k, wall); the continuity
// defect w·(z_end − z_k+1) is linear in z_k+1, so that block's Jacobian is written directly and
// stays out of the Jet.
class SegmentCost : public ceres::CostFunction {
 public:
  SegmentCost(SegmentResidual* f, bool numeric) : f_(*f) {
    const int nres = f->NumResiduals();
    if (numeric)
      numeric_.reset(new ceres::NumericDiffCostFunction<SegmentResidual, ceres::CENTRAL, ceres::DYNAMIC, kTheta, kZ, 1>(
          f, ceres::TAKE_OWNERSHIP, nres));
    else
      delete f;
    set_num_residuals(nres);
    *mutable_parameter_block_sizes() = {kTheta, kZ, kZ, 1};
  }
  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    if (numeric_) {
      const double* inner_params[3] = {params[0], params[1], params[3]};
      double* inner_jac[3] = {nullptr, nullptr, nullptr};
      if (jacobians) {
        inner_jac[0] = jacobians[0];
        inner_jac[1] = jacobians[1];
        inner_jac[2] = jacobians[3];
      }
      if (!numeric_->Evaluate(inner_params, residuals, jacobians ? inner_jac : nullptr)) return false;
    } else if (!jacobians) {
      if (!f_(params[0], params[1], params[3], residuals)) return false;
    } else if (f_.ld->contact) {
      if (!EvaluateSegmentJets<kTheta + kZ + 2>(f_, params, residuals, jacobians)) return false;
    } else if (!EvaluateSegmentJets<kTheta + kZ>(f_, params, residuals, jacobians)) {
      return false;
    }
    const int nd = f_.NumData();
    if (f_.has_next)
      for (int i = 0; i < kZ; ++i) residuals[nd + i] -= f_.ContinuityWeight(i) * params[2][i];
    if (jacobians && jacobians[2]) {
      std::fill(jacobians[2], jacobians[2] + static_cast<std::size_t>(num_residuals()) * kZ, 0.0);
      if (f_.has_next)
        for (int i = 0; i < kZ; ++i) jacobians[2][(nd + i) * kZ + i] = -f_.ContinuityWeight(i);
    }
    return true;
  }

 private:
  SegmentResidual f_;  // a copy of the sizes and weights; numeric_ owns the baseline's functor
  std::unique_ptr<ceres::CostFunction> numeric_;
};

ceres::CostFunction* MakeCost(SegmentResidual* f, bool numeric) { return new SegmentCost(f, numeric); }

// Robust noise level of a channel: MAD of third differences (a smooth signal's third difference
// at 1 kHz is negligible, white noise's has variance 20 σ²).
double NoiseSigma(const std::vector<double>& y) {
  if (y.size() < 8) return 0;
  std::vector<double> d;
  d.reserve(y.size());
  for (std::size_t k = 3; k < y.size(); ++k) d.push_back(std::abs(y[k] - 3 * y[k - 1] + 3 * y[k - 2] - y[k - 3]));
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return 1.4826 * d[d.size() / 2] / std::sqrt(20.0);
}

double Range(const std::vector<double>& y) {
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  return *hi - *lo;
}

// Initial state at sample k from the data: x logged, v by a ±5-sample central difference,
// deflection from the gauge, current from the quasi-static force balance K i = c v + F_fric + f.
std::array<double, kZ> GuessZ(const GripperLog& log, std::size_t k, const FingerParams& p) {
  const std::size_t n = log.size();
  const std::size_t a = k >= 5 ? k - 5 : 0, b = std::min(n - 1, k + 5);
  const double v = (log.x_m[b] - log.x_m[a]) / ((b - a) * log.dt_s);
  const double f = log.has_force() ? log.f_N[k] : 0.0;
  const double K = p.k_t_Nm_per_A / p.screw_r_m_per_rad();
  const double i = (p.c_N_s_per_m * v + CalcFriction(v, p.F_c_N, p.F_s_N, p.v_s_m_per_s, p.v_eps_m_per_s) + f) / K;
  return {i, log.x_m[k] * 1e3, v * 1e3, f / p.k_f_N_per_m * 1e6, 0.0};
}

// A log presses against an obstacle when the gauge force stays clearly above its noise.
bool DetectContact(const GripperLog& log, double sigma_f, std::size_t* first) {
  if (!log.has_force()) return false;
  const double thr = std::max(0.05, 10 * sigma_f);
  std::size_t count = 0;
  *first = log.size();
  for (std::size_t k = 0; k < log.size(); ++k)
    if (log.f_N[k] > thr) {
      if (*first == log.size()) *first = k;
      ++count;
    }
  return count >= 10;
}

// Initial obstacle position [mm]: the tip position y = x − f/k_f just before the first contact.
double GuessWallMm(const GripperLog& log, std::size_t first, const FingerParams& p) {
  const std::size_t k = first > 0 ? first - 1 : 0;
  return (log.x_m[k] - log.f_N[k] / p.k_f_N_per_m) * 1e3;
}

struct Channels {
  std::vector<double> x, f;
};
FingerParams ParamsFromTheta(const Setup& su, const double* th) {
  FingerParams p = su.prior;
  const FingerRhsParams<double> rp = MakeRhs(su, th);
  p.R_ohm = rp.R;
  p.L_H = rp.L;
  p.k_t_Nm_per_A = rp.k_t;
  p.J_kgm2 = rp.J;
  p.c_N_s_per_m = rp.c;
  p.F_c_N = rp.F_c;
  p.F_s_N = rp.F_s;
  p.k_f_N_per_m = rp.k_f;
  p.c_f_N_s_per_m = rp.c_f;
  p.m_tip_kg = rp.m_tip;
  return p;
}

Channels Simulate(const Setup& su, const double* th, const LogData& ld, const double* z0, double wall_mm) {
  const FingerParams p = ParamsFromTheta(su, th);
  std::array<double, kZ> s0;
  ZToState(z0, s0.data());
  const FingerTrajectory tr = SimulateFinger(p, ld.log->u_V, ld.log->dt_s, s0,
                                             ld.contact ? wall_mm * 1e-3 : kNoWall, su.substeps);
  return {tr.x_m, tr.f_N};
}

std::string LogNames(const std::vector<GripperLog>& logs) {
  std::string s;
  for (const auto& l : logs) s += (s.empty() ? "" : ", ") + l.name;
  return s;
}

std::string Timing(const ceres::Solver::Summary& s) {
  return ", " + FormatNumber(std::round(s.total_time_in_seconds * 1000) / 1000) + " s (jacobians " +
         FormatNumber(std::round(s.jacobian_evaluation_time_in_seconds * 1000) / 1000) + " s, residuals " +
         FormatNumber(std::round(s.residual_evaluation_time_in_seconds * 1000) / 1000) + " s, linear solver " +
         FormatNumber(std::round(s.linear_solver_time_in_seconds * 1000) / 1000) + " s)";
}

std::string Percent(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v * 100 << " %";
  return o.str();
}

}  // namespace

const std::vector<std::string>& FittableFingerParams() {
  static const std::vector<std::string> names = {"R_ohm", "L_H",         "k_t_Nm_per_A",  "J_kgm2",  "c_N_s_per_m",
                                                 "F_c_N", "k_f_N_per_m", "c_f_N_s_per_m", "m_tip_kg"};
  return names;
}

const NameList& LossNames() {
  static const NameList names = {"none", "huber", "cauchy"};
  return names;
}

std::vector<std::string> DefaultFittedParams(bool any_contact) {
  std::vector<std::string> v = {"L_H", "k_t_Nm_per_A", "J_kgm2", "F_c_N"};
  if (any_contact) v.push_back("k_f_N_per_m");
  return v;
}

bool IdentifyOptions::Validate(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  const auto& names = FittableFingerParams();
  for (const auto& n : fit)
    if (!IsOneOf(names, n)) return fail("cannot fit '" + n + "' (fittable: " + JoinNames(names) + ")");
  if (!(segment_s > 0)) return fail("segment_s must be > 0");
  if (substeps < 1 || substeps > 100) return fail("substeps must be in 1..100");
  if (!IsOneOf(LossNames(), loss)) return fail("loss must be " + JoinNames(LossNames(), ", ", " or "));
  if (!(loss_scale > 0)) return fail("loss_scale must be > 0");
  if (!(bound_factor > 1)) return fail("bound_factor must be > 1");
  if (!(max_relative_std > 0)) return fail("max_relative_std must be > 0");
  if (!(hac_lag_s >= 0 && hac_lag_s <= 100)) return fail("hac_lag_s must be in [0, 100] s");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (num_threads < 1) return fail("num_threads must be >= 1");
  try {
    prior.Validate();
  } catch (const std::invalid_argument& e) {
    return fail(std::string("prior: ") + e.what());
  }
  return true;
}

IdentifiabilityError::IdentifiabilityError(std::string logs, std::string message, std::vector<std::string> parameters)
    : InputError(std::move(logs), std::move(message)), parameters_(std::move(parameters)) {}

double FitPercent(const std::vector<double>& y, const std::vector<double>& y_hat) {
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
  double num = 0, den = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    num += (y[k] - y_hat[k]) * (y[k] - y_hat[k]);
    den += (y[k] - mean) * (y[k] - mean);
  }
  if (den <= 0) return std::numeric_limits<double>::quiet_NaN();
  return 100.0 * (1.0 - std::sqrt(num / den));
}

FingerModelFile IdentifyResult::ToModelFile() const {
  FingerModelFile m;
  m.params = params;
  for (const auto& e : estimates) {
    if (e.fitted) m.std[e.name] = e.std;
  }
  for (const auto& n : FingerParamNames()) {
    const bool fitted = std::any_of(estimates.begin(), estimates.end(), [&](const auto& e) { return e.fitted && e.name == n; });
    if (!fitted) m.fixed.push_back(n);
  }
  m.fit["x_percent"] = x_percent;
  if (!std::isnan(f_percent)) m.fit["f_percent"] = f_percent;  // no f_N column: no force fit
  m.fit["samples"] = static_cast<double>(samples);
  m.fit["s2"] = s2;
  if (!std::isnan(validation_x_percent)) m.fit["validation_x_percent"] = validation_x_percent;
  if (!std::isnan(validation_f_percent)) m.fit["validation_f_percent"] = validation_f_percent;
  return m;
}

IdentifyResult IdentifyFinger(const std::vector<GripperLog>& logs, const IdentifyOptions& options,
                              const std::vector<GripperLog>& validation) {
  std::string why;
  if (!options.Validate(&why)) throw InputError("identify options", why);
  if (logs.empty()) throw InputError("identify", "no log to fit");
  const double dt = logs.front().dt_s;
  for (const auto* set : {&logs, &validation})
    for (const auto& l : *set) {
      if (l.size() < kMinGripperLogSamples)
        throw InputError(l.name, 0, "rows",
                         "only " + std::to_string(l.size()) + " samples; identification needs at least " +
                             std::to_string(kMinGripperLogSamples));
      if (std::abs(l.dt_s - dt) > 1e-3 * dt)
        throw InputError(l.name, 0, "t_s",
                         "sampling period " + FormatNumber(l.dt_s) + " s differs from the first log's " + FormatNumber(dt) +
                             " s (all logs must share one rate)");
    }

  Setup su;
  su.prior = options.prior;
  su.dt = dt;
  su.substeps = options.substeps;
  su.w_cont = {1.0, 1.0, 0.01, 1e-3, 0.01};
  for (int j = 0; j < kTheta; ++j) su.nominal[j] = FingerParamValue(su.prior, FittableFingerParams()[j]);

  // Noise levels (initial weights) and contact detection.
  double sig_x = 0, sig_f = 0, range_x = 0, range_f = 0;
  for (const auto& l : logs) {
    sig_x = std::max(sig_x, NoiseSigma(l.x_m));
    range_x = std::max(range_x, Range(l.x_m));
    if (l.has_force()) {
      sig_f = std::max(sig_f, NoiseSigma(l.f_N));
      range_f = std::max(range_f, Range(l.f_N));
    }
  }
  sig_x = std::max({sig_x, 1e-7 * range_x, 1e-12});
  sig_f = std::max({sig_f, 1e-7 * range_f, 1e-9});

  std::vector<LogData> data(logs.size());
  std::vector<double> walls(logs.size(), 1e6);
  bool any_contact = false;
  for (std::size_t l = 0; l < logs.size(); ++l) {
    data[l].log = &logs[l];
    data[l].rw_x.assign(logs[l].size(), 1.0);
    data[l].rw_f.assign(logs[l].size(), 1.0);
    std::size_t first = 0;
    data[l].contact = DetectContact(logs[l], sig_f, &first);
    if (data[l].contact) walls[l] = GuessWallMm(logs[l], first, su.prior);
    any_contact = any_contact || data[l].contact;
  }

  std::vector<std::string> fit = options.fit.empty() ? DefaultFittedParams(any_contact) : options.fit;
  std::array<bool, kTheta> fitted{};
  for (int j = 0; j < kTheta; ++j)
    fitted[j] = std::find(fit.begin(), fit.end(), FittableFingerParams()[j]) != fit.end();
  su.tie_stribeck = su.prior.F_s_N == su.prior.F_c_N;
  std::vector<int> fixed_idx, free_idx;
  for (int j = 0; j < kTheta; ++j) (fitted[j] ? free_idx : fixed_idx).push_back(j);
  if (free_idx.empty()) throw InputError("identify options", "nothing to fit");

  std::array<double, kTheta> theta;
  theta.fill(1.0);
  IdentifyResult res;

  auto add_theta = [&](ceres::Problem& pb, bool constant) {
    pb.AddParameterBlock(theta.data(), kTheta);
    if (constant) {
      pb.SetParameterBlockConstant(theta.data());
      return;
    }
    if (!fixed_idx.empty()) pb.SetManifold(theta.data(), new ceres::SubsetManifold(kTheta, fixed_idx));
    for (int j : free_idx) {
      pb.SetParameterLowerBound(theta.data(), j, 1.0 / options.bound_factor);
      pb.SetParameterUpperBound(theta.data(), j, options.bound_factor);
    }
  };
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = options.num_threads;
  // A relative cost change of 1e-9 at cost ≈ N/2 moves the estimates by ~1e-3 of their std.
  so.function_tolerance = 1e-9;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;

  // ---- Stage 1: multiple shooting ------------------------------------------------------------
  const std::size_t seg_len = std::max<std::size_t>(10, static_cast<std::size_t>(std::lround(options.segment_s / dt)));
  std::vector<std::vector<std::array<double, kZ>>> zseg(logs.size());
  std::array<double, kZ> no_next_segment{};
  {
    ceres::Problem pb;
    add_theta(pb, false);
    pb.AddParameterBlock(no_next_segment.data(), kZ);
    pb.SetParameterBlockConstant(no_next_segment.data());
    for (std::size_t l = 0; l < logs.size(); ++l) {
      const std::size_t n = logs[l].size();
      const std::size_t nseg = std::max<std::size_t>(1, n / seg_len);
      zseg[l].resize(nseg);
      for (std::size_t s = 0; s < nseg; ++s) zseg[l][s] = GuessZ(logs[l], s * seg_len, su.prior);
      for (std::size_t s = 0; s < nseg; ++s) {
        const std::size_t k0 = s * seg_len, k1 = s + 1 < nseg ? (s + 1) * seg_len : n;
        auto* f = new SegmentResidual{&su, &data[l], k0, k1 - k0, s + 1 < nseg, 1.0 / sig_x, 1.0 / sig_f};
        pb.AddResidualBlock(MakeCost(f, options.numeric_diff), nullptr, theta.data(), zseg[l][s].data(),
                            s + 1 < nseg ? zseg[l][s + 1].data() : no_next_segment.data(), &walls[l]);
      }
      if (!data[l].contact) pb.SetParameterBlockConstant(&walls[l]);
    }
    ceres::Solver::Summary sum;
    ceres::Solve(so, &pb, &sum);
    res.iterations += static_cast<int>(sum.iterations.size());
    res.report += "multiple shooting: " + sum.BriefReport() + Timing(sum) + "\n";
    if (!sum.IsSolutionUsable()) throw InputError(LogNames(logs), "the fit failed: " + sum.message);
  }

  // ---- Stage 2: single shooting over whole logs, reweighted ------------------------------------
  std::vector<std::array<double, kZ>> z0(logs.size());
  for (std::size_t l = 0; l < logs.size(); ++l) z0[l] = zseg[l][0];
  const bool robust = options.loss != "none";
  auto residual_stats = [&](std::vector<Channels>* sims) {
    double sx = 0, sf = 0;
    std::size_t nx = 0, nf = 0;
    sims->clear();
    for (std::size_t l = 0; l < logs.size(); ++l) {
      sims->push_back(Simulate(su, theta.data(), data[l], z0[l].data(), walls[l]));
      for (std::size_t k = 0; k < logs[l].size(); ++k) {
        const double ex = sims->back().x[k] - logs[l].x_m[k];
        sx += ex * ex;
        ++nx;
        if (logs[l].has_force()) {
          const double ef = sims->back().f[k] - logs[l].f_N[k];
          sf += ef * ef;
          ++nf;
        }
      }
    }
    sig_x = std::max(std::sqrt(sx / static_cast<double>(nx)), 1e-12);
    if (nf > 0) sig_f = std::max(std::sqrt(sf / static_cast<double>(nf)), 1e-9);
    if (robust) {
      // With a robust loss the scale must not be inflated by the outliers it is meant to
      // down-weight: 1.4826·MAD of the residuals instead of their RMS.
      std::vector<double> ex, ef;
      for (std::size_t l = 0; l < logs.size(); ++l)
        for (std::size_t k = 0; k < logs[l].size(); ++k) {
          ex.push_back(std::abs((*sims)[l].x[k] - logs[l].x_m[k]));
          if (logs[l].has_force()) ef.push_back(std::abs((*sims)[l].f[k] - logs[l].f_N[k]));
        }
      auto mad = [](std::vector<double>& v) {
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        return 1.4826 * v[v.size() / 2];
      };
      sig_x = std::max(mad(ex), 1e-12);
      if (!ef.empty()) sig_f = std::max(mad(ef), 1e-9);
    }
  };
  std::unique_ptr<ceres::LossFunction> loss;
  if (options.loss == "huber") loss = std::make_unique<ceres::HuberLoss>(options.loss_scale);
  if (options.loss == "cauchy") loss = std::make_unique<ceres::CauchyLoss>(options.loss_scale);
  std::vector<Channels> sims;
  const int rounds = loss ? 3 : 1;
  std::unique_ptr<ceres::Problem> ss;
  std::vector<double*> nuisance_blocks;
  std::size_t n_data = 0, free_z = 0;
  for (int round = 0; round < rounds; ++round) {
    residual_stats(&sims);
    if (loss) {
      // IRLS weights √ρ'(r²) of the chosen Ceres loss at the current residuals.
      for (std::size_t l = 0; l < logs.size(); ++l)
        for (std::size_t k = 0; k < logs[l].size(); ++k) {
          double rho[3];
          const double ex = (sims[l].x[k] - logs[l].x_m[k]) / sig_x;
          loss->Evaluate(ex * ex, rho);
          data[l].rw_x[k] = std::sqrt(rho[1]);
          if (logs[l].has_force()) {
            const double ef = (sims[l].f[k] - logs[l].f_N[k]) / sig_f;
            loss->Evaluate(ef * ef, rho);
            data[l].rw_f[k] = std::sqrt(rho[1]);
          }
        }
    }
    ss = std::make_unique<ceres::Problem>();
    add_theta(*ss, false);
    ss->AddParameterBlock(no_next_segment.data(), kZ);
    ss->SetParameterBlockConstant(no_next_segment.data());
    nuisance_blocks.clear();
    n_data = 0;
    free_z = 0;
    for (std::size_t l = 0; l < logs.size(); ++l) {
      auto* f = new SegmentResidual{&su, &data[l], 0, logs[l].size(), false, 1.0 / sig_x, 1.0 / sig_f};
      n_data += static_cast<std::size_t>(f->NumResiduals() - kZ);
      ss->AddResidualBlock(MakeCost(f, options.numeric_diff), nullptr, theta.data(), z0[l].data(), no_next_segment.data(),
                           &walls[l]);
      nuisance_blocks.push_back(z0[l].data());
      // A log that starts free of contact barely sees its initial current, beam deflection and
      // tip slip (they decay within a few ms, below the noise): keep the multiple-shooting values
      // so the covariance Jacobian stays full-rank; only x and v are re-estimated.
      if (logs[l].has_force() && std::abs(logs[l].f_N[0]) > std::max(0.05, 10 * sig_f)) {
        free_z += kZ;
      } else {
        ss->SetManifold(z0[l].data(), new ceres::SubsetManifold(kZ, {0, 3, 4}));
        free_z += 2;
      }
      if (data[l].contact)
        nuisance_blocks.push_back(&walls[l]);
      else
        ss->SetParameterBlockConstant(&walls[l]);
    }
    ceres::Solver::Options so2 = so;
    so2.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;  // ~40 columns, well scaled (multipliers of the prior)
    // A polish from the multiple-shooting optimum: a relative cost change of 1e-7 moves the
    // estimates by ~1 % of their std.
    so2.max_num_iterations = std::min(options.max_iterations, 10);
    so2.function_tolerance = 1e-7;
    ceres::Solver::Summary sum;
    ceres::Solve(so2, ss.get(), &sum);
    res.iterations += static_cast<int>(sum.iterations.size());
    res.report += "single shooting: " + sum.BriefReport() + Timing(sum) + "\n";
    if (!sum.IsSolutionUsable()) throw InputError(LogNames(logs), "the fit failed: " + sum.message);
  }

  // ---- Uncertainty and identifiability ---------------------------------------------------------
  const auto t_unc = std::chrono::steady_clock::now();
  const int nfree = static_cast<int>(free_idx.size());
  std::size_t p_count = static_cast<std::size_t>(nfree) + free_z;
  for (std::size_t l = 0; l < logs.size(); ++l) p_count += data[l].contact ? 1 : 0;
  if (n_data <= p_count) throw InputError(LogNames(logs), "fewer samples than parameters");
  double cost = 0;
  {
    ceres::Problem::EvaluateOptions eo;
    eo.apply_loss_function = false;
    eo.num_threads = options.num_threads;
    ss->Evaluate(eo, &cost, nullptr, nullptr, nullptr);
  }
  res.s2 = 2 * cost / static_cast<double>(n_data - p_count);
  Eigen::VectorXd scale(nfree);
  for (int i = 0; i < nfree; ++i) scale[i] = theta[free_idx[i]];
  // Uncertainty of the fitted multipliers (tangent space of the SubsetManifold) from one Jacobian
  // evaluation J = [J_θ J_n] (n: the nuisance — initial states, obstacle positions): the
  // information about θ with the nuisance profiled out is the Schur complement
  // I = A − B D⁺ Bᵀ of JᵀJ = [A B; Bᵀ D], and I⁻¹ is the θ block of (JᵀJ)⁻¹ — what
  // ceres::Covariance returns — without its SVD of the whole 40k-row Jacobian (measured: that SVD
  // was the largest serial step of the fit). D is pseudo-inverted after Jacobi scaling, so a
  // nuisance direction the logs do not see (e.g. a current that decays below the noise) drops out
  // instead of inflating the information; a null direction of I itself is reported by name below.
  ceres::CRSMatrix jac;
  std::vector<double>
      resid;  // weighted residuals, rows of jac: per log, per sample x (, f), then kZ continuity
  {
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks.push_back(theta.data());
    for (double* blk : nuisance_blocks) eo.parameter_blocks.push_back(blk);
    eo.apply_loss_function = false;
    eo.num_threads = options.num_threads;
    ss->Evaluate(eo, nullptr, &resid, nullptr, &jac);
  }
  const int ncols = jac.num_cols;
  Eigen::MatrixXd Jd = Eigen::MatrixXd::Zero(jac.num_rows, ncols);
  for (int r = 0; r < jac.num_rows; ++r)
    for (int q = jac.rows[r]; q < jac.rows[r + 1]; ++q) Jd(r, jac.cols[q]) = jac.values[q];
  Eigen::MatrixXd JtJ = Eigen::MatrixXd::Zero(ncols, ncols);
  JtJ.selfadjointView<Eigen::Lower>().rankUpdate(Jd.transpose());
  JtJ = JtJ.selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd A = JtJ.topLeftCorner(nfree, nfree);
  const Eigen::MatrixXd B = JtJ.topRightCorner(nfree, ncols - nfree);
  const Eigen::MatrixXd D = JtJ.bottomRightCorner(ncols - nfree, ncols - nfree);
  Eigen::VectorXd dscale = D.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ed(dscale.asDiagonal() * D * dscale.asDiagonal());
  Eigen::VectorXd dinv = ed.eigenvalues();
  const double dmax = std::max(dinv.cwiseAbs().maxCoeff(), 1e-300);
  for (int i = 0; i < dinv.size(); ++i) dinv[i] = dinv[i] > 1e-12 * dmax ? 1.0 / dinv[i] : 0.0;
  const Eigen::MatrixXd Dp =
      dscale.asDiagonal() * (ed.eigenvectors() * dinv.asDiagonal() * ed.eigenvectors().transpose()) * dscale.asDiagonal();
  const Eigen::MatrixXd info = A - B * Dp * B.transpose();
  // In relative units d p / p = d θ / θ (θ multiplies the prior): I_rel = diag(θ) I diag(θ).
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ei(scale.asDiagonal() * info * scale.asDiagonal());
  const double imax = std::max(ei.eigenvalues().cwiseAbs().maxCoeff(), 1e-300);
  std::vector<std::pair<double, Eigen::VectorXd>> directions;  // (relative std, direction)
  bool full_rank = true;
  for (int k = 0; k < nfree; ++k) {
    const double mu = ei.eigenvalues()[k];
    full_rank = full_rank && mu > 1e-13 * imax;
    directions.emplace_back(mu > 1e-13 * imax ? std::sqrt(res.s2 / mu) : std::numeric_limits<double>::infinity(),
                            ei.eigenvectors().col(k));
  }
  {
    std::vector<std::string> bad;
    std::ostringstream msg;
    for (const auto& [rel_std, v] : directions) {
      if (rel_std <= options.max_relative_std) continue;
      std::vector<int> order(nfree);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
      std::ostringstream names, dir;
      dir.precision(2);
      for (int i : order) {
        if (std::abs(v[i]) < 0.2) break;
        const std::string& name = FittableFingerParams()[free_idx[i]];
        if (std::find(bad.begin(), bad.end(), name) == bad.end()) bad.push_back(name);
        names << (names.tellp() > 0 ? ", " : "") << name;
        const double coef = v[i] * (v[order[0]] > 0 ? 1 : -1);
        dir << (dir.tellp() > 0 ? (coef > 0 ? " + " : " − ") : (coef > 0 ? "" : "−")) << std::abs(coef) << "·d" << name;
      }
      msg << (msg.tellp() > 0 ? "; " : "") << names.str()
          << (names.str().find(',') == std::string::npos ? " is not determined" : " are not determined separately")
          << ": the relative change "
          << dir.str() << " has "
          << (std::isinf(rel_std) ? std::string("no information") : "a standard deviation of " + Percent(rel_std));
    }
    if (!bad.empty()) {
      std::string reasons;
      bool u_const = true;
      for (const auto& l : logs) u_const = u_const && Range(l.u_V) < 1e-9;
      if (u_const)
        reasons += " u_V is constant in every log: one steady speed cannot separate the torque constant from "
                   "viscous and Coulomb friction, nor one transient the time constants;";
      else {
        std::size_t levels = 0;
        for (const auto& l : logs) {
          std::vector<double> u = l.u_V;
          std::sort(u.begin(), u.end());
          levels = std::max<std::size_t>(levels, static_cast<std::size_t>(std::unique(u.begin(), u.end()) - u.begin()));
        }
        if (levels < 3) reasons += " the voltage takes fewer than 3 levels;";
      }
      if (!any_contact && std::find(bad.begin(), bad.end(), "k_f_N_per_m") != bad.end())
        reasons += " no log presses against an obstacle (f_N never exceeds its noise), so the beam stiffness is never loaded;";
      if (!any_contact && std::find(bad.begin(), bad.end(), "L_H") != bad.end())
        reasons += " the electrical time constant L/R (" + FormatNumber(std::round(su.prior.L_H / su.prior.R_ohm * 1e5) / 100) +
                   " ms) is about one sample and, with no pressing log, f_N never shows the current's rise;";
      if (fitted[tR])
        reasons += " without a current measurement R scales with L and inversely with J, c and F_c (fix R from the "
                   "datasheet or an ohmmeter);";
      if (reasons.empty()) reasons = " the inputs do not excite these parameters separately;";
      reasons.pop_back();
      throw IdentifiabilityError(LogNames(logs),
                                 "not identifiable from these logs: " + msg.str() + ". Why:" + reasons +
                                     ". Fix them in the prior or log richer inputs (chirp, PRBS, pressing).",
                                 bad);
    }
  }
  if (!full_rank) throw InputError(LogNames(logs), "the covariance of the fit could not be computed");
  // Unscaled covariance of the multipliers, I⁻¹ = diag(θ) I_rel⁻¹ diag(θ).
  Eigen::VectorXd inv_mu = ei.eigenvalues().cwiseInverse();
  const Eigen::MatrixXd cov_theta =
      scale.asDiagonal() * (ei.eigenvectors() * inv_mu.asDiagonal() * ei.eigenvectors().transpose()) * scale.asDiagonal();

  // The residuals are serially correlated: the encoder's quantisation error holds still while the
  // finger does, so the x residuals of the step and approach logs correlate by up to 0.19 at lags
  // 2–10 samples. The white-noise covariance s² I⁻¹ ignores that and, in a 29-seed Monte Carlo
  // of the generator's logs, understated k_t's std 2.4× (RMS of (estimate − truth)/std: 2.43; the
  // correlation lasts ~0.2 s, the step log's holds: see IdentifyOptions::hac_lag_s).
  // The Newey–West sandwich I⁻¹ S I⁻¹ accounts for it: S sums each log's per-sample scores
  // g_t = J̃_tᵀ r_t of the profiled Jacobian J̃ = J_θ − J_n D⁺ Bᵀ (so S → s² I for white noise)
  // with their lagged products under Bartlett weights 1 − l/(L+1) up to lag L. Written out here:
  // Ceres' Covariance has no HAC option. The larger of the two variances is reported.
  Eigen::MatrixXd cov_hac = Eigen::MatrixXd::Zero(nfree, nfree);
  {
    const Eigen::MatrixXd P = Dp * B.transpose();
    const Eigen::MatrixXd Jt = Jd.leftCols(nfree) - Jd.rightCols(ncols - nfree) * P;
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(nfree, nfree);
    const int lags = static_cast<int>(std::lround(options.hac_lag_s / su.dt));
    std::size_t row = 0;
    for (std::size_t l = 0; l < logs.size(); ++l) {
      const std::size_t n = logs[l].size();
      const int per = logs[l].has_force() ? 2 : 1;
      Eigen::MatrixXd g = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), nfree);  // one score per sample
      for (std::size_t k = 0; k < n; ++k) {
        for (int c = 0; c < per; ++c, ++row)
          g.row(static_cast<Eigen::Index>(k)) += resid[row] * Jt.row(static_cast<Eigen::Index>(row));
      }
      row += kZ;  // the continuity rows (zero: no next segment)
      S += g.transpose() * g;
      for (int lag = 1; lag <= lags && static_cast<std::size_t>(lag) < n; ++lag) {
        const double w = 1.0 - static_cast<double>(lag) / (lags + 1);
        const Eigen::Index m = static_cast<Eigen::Index>(n) - lag;
        const Eigen::MatrixXd c = g.bottomRows(m).transpose() * g.topRows(m);
        S += w * (c + c.transpose());
      }
    }
    assert(row == resid.size());
    cov_hac = cov_theta * S * cov_theta;
  }
  res.report += "identifiability + covariance: " +
                FormatNumber(std::round(std::chrono::duration<double>(std::chrono::steady_clock::now() - t_unc).count() * 1000) / 1000) +
                " s\n";
  // ---- Results ---------------------------------------------------------------------------------
  res.params = ParamsFromTheta(su, theta.data());
  for (int j = 0; j < kTheta; ++j) {
    ParameterEstimate e;
    e.name = FittableFingerParams()[j];
    e.prior = su.nominal[j];
    e.value = FingerParamValue(res.params, e.name);
    e.fitted = fitted[j];
    const auto it = std::find(free_idx.begin(), free_idx.end(), j);
    const long ti = it - free_idx.begin();
    e.std = fitted[j]
                ? std::sqrt(std::max({0.0, res.s2 * cov_theta(ti, ti), cov_hac(ti, ti)})) * su.nominal[j]
                : 0.0;
    res.estimates.push_back(e);
  }
  res.sigma_x_m = sig_x;
  res.sigma_f_N = sig_f;
  residual_stats(&sims);
  std::vector<double> px, pxs, pf, pfs;
  auto make_fit = [](const GripperLog& log, const Channels& ch, bool contact, double wall_mm) {
    LogFit lf;
    lf.name = log.name;
    lf.contact = contact;
    lf.wall_m = contact ? wall_mm * 1e-3 : std::numeric_limits<double>::infinity();
    lf.t_s = log.t_s;
    lf.u_V = log.u_V;
    lf.x_m = log.x_m;
    lf.x_sim_m = ch.x;
    lf.x_percent = FitPercent(log.x_m, ch.x);
    if (log.has_force()) {
      lf.f_N = log.f_N;
      lf.f_sim_N = ch.f;
      lf.f_percent = FitPercent(log.f_N, ch.f);
    }
    return lf;
  };
  for (std::size_t l = 0; l < logs.size(); ++l) {
    res.fitting.push_back(make_fit(logs[l], sims[l], data[l].contact, walls[l]));
    px.insert(px.end(), logs[l].x_m.begin(), logs[l].x_m.end());
    pxs.insert(pxs.end(), sims[l].x.begin(), sims[l].x.end());
    if (logs[l].has_force()) {
      pf.insert(pf.end(), logs[l].f_N.begin(), logs[l].f_N.end());
      pfs.insert(pfs.end(), sims[l].f.begin(), sims[l].f.end());
    }
    res.samples += logs[l].size();
  }
  res.x_percent = FitPercent(px, pxs);
  res.f_percent = pf.empty() ? std::numeric_limits<double>::quiet_NaN() : FitPercent(pf, pfs);

  // ---- Validation: free simulation; only the initial state and the obstacle are estimated ------
  if (!validation.empty()) {
    std::vector<LogData> vdata(validation.size());
    std::vector<std::array<double, kZ>> vz(validation.size());
    std::vector<double> vwall(validation.size(), 1e6);
    ceres::Problem pb;
    add_theta(pb, true);
    pb.AddParameterBlock(no_next_segment.data(), kZ);
    pb.SetParameterBlockConstant(no_next_segment.data());
    for (std::size_t l = 0; l < validation.size(); ++l) {
      vdata[l].log = &validation[l];
      vdata[l].rw_x.assign(validation[l].size(), 1.0);
      vdata[l].rw_f.assign(validation[l].size(), 1.0);
      std::size_t first = 0;
      vdata[l].contact = DetectContact(validation[l], sig_f, &first);
      if (vdata[l].contact) vwall[l] = GuessWallMm(validation[l], first, res.params);
      vz[l] = GuessZ(validation[l], 0, res.params);
      auto* f = new SegmentResidual{&su, &vdata[l], 0, validation[l].size(), false, 1.0 / sig_x, 1.0 / sig_f};
      pb.AddResidualBlock(MakeCost(f, false), nullptr, theta.data(), vz[l].data(), no_next_segment.data(), &vwall[l]);
      if (!vdata[l].contact) pb.SetParameterBlockConstant(&vwall[l]);
    }
    ceres::Solver::Options so3 = so;
    so3.linear_solver_type = ceres::DENSE_QR;
    so3.max_num_iterations = 30;
    ceres::Solver::Summary sum;
    ceres::Solve(so3, &pb, &sum);
    res.report += "validation: " + sum.BriefReport() + "\n";
    std::vector<double> vx, vxs, vf, vfs;
    for (std::size_t l = 0; l < validation.size(); ++l) {
      const Channels ch = Simulate(su, theta.data(), vdata[l], vz[l].data(), vwall[l]);
      res.validation.push_back(make_fit(validation[l], ch, vdata[l].contact, vwall[l]));
      vx.insert(vx.end(), validation[l].x_m.begin(), validation[l].x_m.end());
      vxs.insert(vxs.end(), ch.x.begin(), ch.x.end());
      if (validation[l].has_force()) {
        vf.insert(vf.end(), validation[l].f_N.begin(), validation[l].f_N.end());
        vfs.insert(vfs.end(), ch.f.begin(), ch.f.end());
      }
    }
    res.validation_x_percent = FitPercent(vx, vxs);
    if (!vf.empty()) res.validation_f_percent = FitPercent(vf, vfs);
  }
  return res;
}

IdentifyResult RunIdentify(const IdentifyRun& run) {
  if (run.logs.empty()) throw InputError("identify", "no log given");
  if (run.out.empty()) throw InputError("identify", "--out is required");
  CheckOutputFile(run.out, "--out");  // before the fit, not after it
  if (!run.plot_dir.empty()) CheckOutputFolder(run.plot_dir, "plot");
  IdentifyOptions opt = run.options;
  FingerModelFile prior_file;
  if (!run.prior_model.empty()) {
    prior_file = LoadFingerModel(run.prior_model);
    opt.prior = prior_file.params;
  }
  // One recording given twice (as two fit logs, or to fit and to validate) counted its samples
  // twice: the std fell by √2, or the validation scored the fit on its own data.
  std::vector<std::filesystem::path> all = run.logs;
  all.insert(all.end(), run.validate.begin(), run.validate.end());
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (std::filesystem::equivalent(all[i], all[j], ec))
        throw InputError(all[i].string(), 0, i < run.logs.size() ? "logs" : "--validate",
                         "is the log " + all[j].string() + " again; give each recording once");
    }
  std::vector<GripperLog> logs, val;
  for (const auto& p : run.logs) logs.push_back(ReadGripperLog(p));
  for (const auto& p : run.validate) val.push_back(ReadGripperLog(p));
  IdentifyResult res = IdentifyFinger(logs, opt, val);
  FingerModelFile m = res.ToModelFile();
  // append() rather than `s += a + b`: GCC 12 emits a false -Wrestrict on the latter.
  auto join = [](const std::vector<std::filesystem::path>& paths) {
    std::string s;
    for (const auto& p : paths) {
      if (!s.empty()) s.push_back(' ');
      s.append(p.string());
    }
    return s;
  };
  m.provenance["logs"] = join(run.logs);
  if (!run.validate.empty()) m.provenance["validation"] = join(run.validate);
  if (!run.prior_model.empty()) m.provenance["prior"] = run.prior_model.string();
  m.provenance["method"] = "multiple-shooting + single-shooting simulation error, RK4 x" +
                           std::to_string(opt.substeps) + ", loss " + opt.loss;
  WriteFingerModel(run.out, m);
  if (!run.plot_dir.empty()) {
    RemoveEarlierPlots(run.plot_dir);
    auto write = [&](const LogFit& lf, const std::string& suffix) {
      CsvWriter w(kPlotColumns);
      for (std::size_t k = 0; k < lf.t_s.size(); ++k) {
        w.Row().Add(lf.t_s[k]).Add(lf.u_V[k]).Add(lf.x_m[k] * 1e3).Add(lf.x_sim_m[k] * 1e3);
        if (lf.f_N.empty())
          w.Empty().Empty();
        else
          w.Add(lf.f_N[k]).Add(lf.f_sim_N[k]);
      }
      w.WriteAtomic(run.plot_dir / (std::filesystem::path(lf.name).stem().string() + suffix + ".csv"));
    };
    for (const auto& lf : res.fitting) write(lf, "_fit");
    for (const auto& lf : res.validation) write(lf, "_validation");
  }
  return res;
}

}  // namespace graspkit::models
