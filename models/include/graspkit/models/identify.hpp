#pragma once
// Identification of the ball-screw finger (finger.hpp, thesis §6.2.3, Fig. 6.7) from gripper
// logs (u → x, f) with Ceres.
//
// Method: simulation error. Each log is cut into segments (multiple shooting); every segment
// starts from its own state (a parameter block) and is simulated by fixed-step RK4
// (finger_sim.hpp) inside a residual templated on ceres::Jet, so the Jacobian is the exact
// derivative of the discrete simulation. Residuals are the weighted differences of simulated vs
// logged x and f at every sample plus continuity defects between consecutive segments. The
// multiple-shooting optimum then seeds a single-shooting polish over each whole log (the plain
// simulation-error estimator), on which the covariance is computed:
//   cov(θ) = s² (JᵀJ)⁻¹ over the fitted parameters, s² = 2·cost/(N − p)
// (ceres::Covariance, DENSE_SVD). Channels are weighted by 1/σ with σ re-estimated from the
// free-simulation residuals, so s² ≈ 1 when the model is right.
//
// Identifiability. Without a current measurement the electrical and mechanical parameters are
// only determined in combinations: scaling (R, L) by λ and (M, c, F_c) by 1/λ leaves u → x
// unchanged, and k_t with the lead (and J with m_carriage) only ever appear as K = 2π k_t/lead and
// M = J (2π/lead)² + m_carriage. So R (ohmmeter / datasheet), the lead (datasheet, exact
// geometry) and m_carriage (weighed) are fixed, and the fit refuses — IdentifiabilityError naming
// the parameters — when the logs leave some combination of the fitted ones uncertain by more
// than max_relative_std (one voltage level, no contact, ...).
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "graspkit/models/error.hpp"
#include "graspkit/models/finger.hpp"
#include "graspkit/models/finger_model_io.hpp"
#include "graspkit/models/gripper_log.hpp"

namespace graspkit::models {

/// The parameters the fit can estimate, in the order of its parameter block. lead_m and
/// m_carriage_kg are always fixed (see above), v_eps_m_per_s is a numerical smoothing, and the
/// Stribeck pair F_s, v_s is taken from the prior (F_s = F_c there means no Stribeck effect):
/// resolving it needs slow velocity reversals a 1 kHz, 0.5 µm log does not see.
const std::vector<std::string>& FittableFingerParams();
/// The robust losses IdentifyOptions::loss accepts: none, huber, cauchy.
const NameList& LossNames();

/// The default set: L, k_t, J, F_c, and k_f when some log presses against an obstacle. R is
/// fixed (the scaling family above). c is fixed too: the back-EMF damping K²/R (≈ 7·10³ N·s/m
/// with the default motor and screw) swamps a viscous c of a few N·s/m, so c moves u → x by
/// well under the encoder's resolution; ask for it explicitly if your motor differs.
std::vector<std::string> DefaultFittedParams(bool any_contact);

struct IdentifyOptions {
  /// Parameters to estimate (names from FittableFingerParams()); empty = DefaultFittedParams().
  std::vector<std::string> fit;
  /// Start values of the fitted parameters and values of all fixed ones (datasheet R, lead...)
  /// and the pad (its material must match the logs' pad). F_s = F_c in the prior means "no
  /// Stribeck": F_s then follows the fitted F_c.
  FingerParams prior;
  /// Multiple-shooting segment length. Shorter = more robust to a poor start, more states.
  double segment_s = 0.2;
  /// RK4 steps per sample (h = dt / substeps); 2 at 1 kHz (h = 0.5 ms, hλ ≈ 0.7 for the armature
  /// and ≈ 0.8 for the tip on a rubber pad) keeps the discretisation error below 1e-5 relative in
  /// the estimates (checked against a 40-substep truth); raise it for stiffer pads (acrylic).
  int substeps = 2;
  /// One of LossNames(): "none" (least squares), "huber" or "cauchy": per-sample robust loss
  /// (ceres::HuberLoss / ceres::CauchyLoss) applied by iteratively reweighted least squares, because a whole
  /// log is one Ceres residual block in the single-shooting stage.
  std::string loss = "none";
  /// Loss scale in noise standard deviations (a residual above ~this many σ is down-weighted).
  double loss_scale = 3.0;
  /// Each fitted parameter is bounded to [prior / bound_factor, prior · bound_factor].
  double bound_factor = 10.0;
  /// Refuse when a combination of fitted parameters has a relative standard deviation above this.
  double max_relative_std = 0.05;
  /// Largest lag, in seconds, of the Newey–West covariance of the estimates (the residuals are
  /// serially correlated). 0.2 s: on the generator's logs the std of every fitted parameter then
  /// covers its error (29 seeds: RMS of (estimate − truth)/std 0.7–1.1; k_t was 2.4 with white
  /// noise assumed, 1.87 at 0.02 s, 1.27 at 0.1 s, 1.11 at 0.2 s, 1.10 at 0.4 s). 0 = lag-0 products
  /// only (a heteroscedasticity-robust sandwich).
  double hac_lag_s = 0.2;
  int max_iterations = 100;
  int num_threads = 1;
  /// Benchmark baseline only: central numeric differences (ceres::NumericDiffCostFunction) through
  /// the same simulation instead of Jets.
  bool numeric_diff = false;
  /// Returns false and says why if an option is out of range or a name is unknown.
  bool Validate(std::string* why) const;
};

struct ParameterEstimate {
  std::string name;
  double value = 0;
  double std = 0;  ///< 0 for fixed parameters
  double prior = 0;
  bool fitted = false;
};

/// Measured vs simulated channels of one log (the free simulation with the fitted parameters).
struct LogFit {
  std::string name;
  bool contact = false;
  double wall_m = std::numeric_limits<double>::infinity();  ///< estimated obstacle face (nuisance)
  double x_percent = 0;
  double f_percent = std::numeric_limits<double>::quiet_NaN();  ///< NaN when the log has no f_N
  std::vector<double> t_s, u_V, x_m, x_sim_m, f_N, f_sim_N;
};

struct IdentifyResult {
  FingerParams params;                    ///< prior with the fitted values substituted
  std::vector<ParameterEstimate> estimates;  ///< every name of FittableFingerParams()
  std::vector<LogFit> fitting, validation;
  double x_percent = 0, f_percent = 0;    ///< pooled over the fitting logs
  double validation_x_percent = std::numeric_limits<double>::quiet_NaN();
  double validation_f_percent = std::numeric_limits<double>::quiet_NaN();
  std::size_t samples = 0;                ///< fitting samples
  double sigma_x_m = 0, sigma_f_N = 0;    ///< residual standard deviations used as weights
  double s2 = 0;                          ///< 2·cost/(N − p) of the final weighted problem
  int iterations = 0;                     ///< Ceres iterations, all stages
  std::string report;                     ///< Ceres BriefReport of each stage

  /// The finger_model.yaml content: values, std, fixed names, fit percentages.
  FingerModelFile ToModelFile() const;
};

/// The logs do not determine some parameters; `parameters()` names them.
class IdentifiabilityError : public InputError {
 public:
  IdentifiabilityError(std::string logs, std::string message, std::vector<std::string> parameters);
  const std::vector<std::string>& parameters() const { return parameters_; }

 private:
  std::vector<std::string> parameters_;
};

/// Fits the finger to the logs; validates (free simulation, only the obstacle position and the
/// initial state re-estimated) on `validation`. Throws InputError for unusable logs or options
/// and IdentifiabilityError when the logs lack excitation.
IdentifyResult IdentifyFinger(const std::vector<GripperLog>& logs, const IdentifyOptions& options,
                              const std::vector<GripperLog>& validation = {});

/// 100·(1 − ‖y − ŷ‖/‖y − mean(y)‖).
double FitPercent(const std::vector<double>& y, const std::vector<double>& y_hat);

/// What `grasp identify` does: read the logs (and `prior_model` if set), fit, write
/// `out` (finger_model.yaml) and, if plot_dir is set, `plot_dir/<log>_fit.csv` with columns
/// t_s,u_V,x_mm,x_sim_mm,f_N,f_sim_N (measured vs simulated; empty f cells without f_N).
struct IdentifyRun {
  std::vector<std::filesystem::path> logs;
  std::vector<std::filesystem::path> validate;
  std::filesystem::path out;
  std::filesystem::path plot_dir;     ///< empty = no plot data
  std::filesystem::path prior_model;  ///< empty = FingerParams defaults (or options.prior)
  IdentifyOptions options;
};
IdentifyResult RunIdentify(const IdentifyRun& run);

}  // namespace graspkit::models
