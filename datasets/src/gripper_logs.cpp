#include "graspkit/datasets/gripper_logs.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/finger.hpp"
#include "graspkit/models/finger_model_io.hpp"
#include "graspkit/models/finger_sim.hpp"
#include "graspkit/models/names.hpp"
#include "graspkit/models/yaml_io.hpp"

namespace graspkit::datasets {
namespace {

using models::FingerParams;
using models::kFingerStateSize;

// Bit-reproducible randomness: mt19937_64 is specified exactly by the standard; the
// distributions are our own (std::normal_distribution is not portable).
struct Rng {
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double Uniform() { return (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53; }
  double Uniform(double a, double b) { return a + (b - a) * Uniform(); }
  double Normal() {  // Box–Muller
    const double u1 = Uniform(), u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  std::mt19937_64 g;
};

// Sensors and actuator of the logged finger.
constexpr double kRate_Hz = 1000.0;
constexpr double kDacStep_V = 1e-3;         // voltage command resolution (logged as applied)
constexpr double kEncoderStep_mm = 5e-4;    // 2000 counts/rev on a 1 mm lead
constexpr double kGaugeNoise_N = 0.01;      // amplified strain-gauge noise, 1σ
constexpr double kAdcStep_N = 40.0 / 16384; // 14-bit ADC over ±20 N
constexpr double kContactThreshold_N = 0.16;  // thesis §6.2.3: contact detection threshold
constexpr int kTruthSubsteps = 40;          // RK4 at 25 µs: the "true" plant, far finer than the fit's

// The truth: the defaults of FingerParams with the parameters an identification estimates by
// default (models::DefaultFittedParams) moved by up to ±20 %, so a fit that returns its start
// values fails visibly; the rest are the "datasheet" defaults. F_s = F_c (no Stribeck).
FingerParams TruthParams(Rng& rng) {
  FingerParams p;
  p.L_H *= rng.Uniform(0.8, 1.2);
  p.k_t_Nm_per_A *= rng.Uniform(0.85, 1.15);
  p.J_kgm2 *= rng.Uniform(0.8, 1.2);
  p.F_c_N *= rng.Uniform(0.8, 1.2);
  p.F_s_N = p.F_c_N;
  p.k_f_N_per_m *= rng.Uniform(0.8, 1.2);
  p.pad = models::PadByName("rubber");
  return p;
}

// Formats with fixed decimals and parses the text back, so the simulation uses exactly what the
// log says (the applied voltage is the logged one).
std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) s = s[0] == '-' ? s.substr(1) : s;
  return s;
}
double Parse(const std::string& s) {
  double v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

enum class Input { kChirp, kPrbs, kSteps, kApproach, kMixed };

struct LogSpec {
  std::string name;
  Input input;
  double duration_s;
  double wall_mm;  // obstacle face; +inf = free motion
};

// One log: the plant at 1 kHz with the controller deciding u from the measured (noisy) force,
// as a real rig would.
struct Generated {
  std::string csv;
  std::size_t contacts = 0;
};

Generated Run(const LogSpec& spec, const FingerParams& truth, Rng& rng, double noise) {
  const double dt = 1.0 / kRate_Hz;
  const std::size_t n = static_cast<std::size_t>(std::lround(spec.duration_s * kRate_Hz));
  const auto rp = models::FingerRhsParams<double>::FromParams(truth);
  const auto rq = models::FingerRhsConstants<double>::From(rp);
  models::FingerContact<double> contact;
  contact.enabled = std::isfinite(spec.wall_mm);
  contact.k = truth.pad.k_N_per_m_n;
  contact.n = truth.pad.n;
  contact.alpha = truth.pad.alpha_s_per_m;
  contact.wall = contact.enabled ? spec.wall_mm * 1e-3 : 0.0;
  std::array<double, kFingerStateSize> s{};  // at rest at x = 0

  // Input programs.
  const double chirp_a = 1.5, f0 = 0.5, f1 = 30.0;
  double prbs_level = 0, prbs_until = 0;
  const std::array<double, 8> steps = {1.0, 0.0, -1.5, 0.5, -0.5, 2.0, -2.0, 0.25};
  // Pressing: hold voltages. The stall force would be (2π k_t / lead) u / R ≈ 55 N/V, but the
  // back-EMF damping K²/R ≈ 7e3 N·s/m against the beam + pad stiffness (a few kN/m) makes the
  // force creep towards it over seconds; these levels load the finger to 1–3 N within 0.25 s each.
  const std::array<double, 5> press = {0.1, 0.225, 0.15, 0.275, 0.06};
  enum Phase { kApproach1, kPress1, kRetract, kApproach2, kPress2, kFree } phase =
      spec.input == Input::kMixed ? kFree : kApproach1;
  double phase_t0 = 0;
  std::size_t press_idx = 0;
  Generated out;
  out.csv = "t_s,u_V,x_mm,f_N\n";
  out.csv.reserve(n * 30);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    // Sensors.
    const double x_mm = s[models::kX] * 1e3;
    const double f = models::CalcGaugeForce(rp, s.data());
    std::string xs, fs;
    if (noise > 0) {
      xs = Fixed(std::round(x_mm / kEncoderStep_mm) * kEncoderStep_mm, 4);
      fs = Fixed(std::round((f + noise * kGaugeNoise_N * rng.Normal()) / kAdcStep_N) * kAdcStep_N, 5);
    } else {
      xs = Fixed(x_mm, 9);
      fs = Fixed(f, 9);
    }
    const double f_meas = Parse(fs);
    // Controller.
    double u = 0;
    switch (spec.input) {
      case Input::kChirp: {
        const double T = spec.duration_s, beta = std::log(f1 / f0);
        u = chirp_a * std::sin(2 * M_PI * f0 * T / beta * (std::exp(t / T * beta) - 1.0));
        break;
      }
      case Input::kPrbs:
        if (t >= prbs_until) {
          const double mag = rng.Uniform(0.3, 2.0);
          const double sign = x_mm > 3.0 ? -1.0 : x_mm < -3.0 ? 1.0 : (rng.Uniform() < 0.5 ? -1.0 : 1.0);
          prbs_level = sign * mag;
          prbs_until = t + rng.Uniform(0.03, 0.15);
        }
        u = prbs_level;
        break;
      case Input::kSteps:
        u = steps[static_cast<std::size_t>(t / 0.25) % steps.size()];
        break;
      case Input::kApproach:
      case Input::kMixed:
        if (phase == kFree) {
          if (t >= prbs_until) {
            const double mag = rng.Uniform(0.3, 2.0);
            const double sign = x_mm > 2.0 ? -1.0 : x_mm < -2.0 ? 1.0 : (rng.Uniform() < 0.5 ? -1.0 : 1.0);
            prbs_level = sign * mag;
            prbs_until = t + rng.Uniform(0.03, 0.15);
          }
          u = prbs_level;
          if (t >= 0.4 * spec.duration_s) phase = kApproach2;
        }
        if ((phase == kApproach1 || phase == kApproach2) && f_meas > kContactThreshold_N) {
          ++out.contacts;
          phase = phase == kApproach1 ? kPress1 : kPress2;
          phase_t0 = t;
          press_idx = phase == kPress1 ? 0 : 2;
        }
        if (phase == kPress1 && t - phase_t0 >= 0.25) {
          phase_t0 = t;
          if (++press_idx >= press.size()) phase = kRetract;
        }
        if (phase == kPress2 && t - phase_t0 >= 0.25) {
          phase_t0 = t;
          press_idx = (press_idx + 1) % press.size();
        }
        if (phase == kRetract && t - phase_t0 >= 0.25) phase = kApproach2;
        if (phase == kApproach1) u = 0.8;
        if (phase == kApproach2) u = spec.input == Input::kMixed ? 0.6 : 0.5;
        if (phase == kPress1 || phase == kPress2) u = press[press_idx];
        if (phase == kRetract) u = -1.0;
        break;
    }
    const std::string us = Fixed(std::round(u / kDacStep_V) * kDacStep_V, 3);
    out.csv += Fixed(t, 3) + "," + us + "," + xs + "," + fs + "\n";
    models::AdvanceFinger(rq, contact, Parse(us), dt, kTruthSubsteps, s.data());
  }
  return out;
}

}  // namespace

namespace {
// As with a study (GenerateStudy): --out is new, empty, or an earlier run's, known by its
// truth.yaml (written last) or, for a run cut short before it, by holding nothing but the logs.
// The logs were written into any folder, among whatever else it held.
void CheckGripperFolder(const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(out, ec) || fs::is_empty(out, ec)) return;
  const fs::path truth = out / "truth.yaml";
  if (fs::is_regular_file(truth, ec) &&
      ReadFile(truth).find("format: grasp-gripper-truth/1") != std::string::npos)
    return;
  if (!HoldsOnlyFiles(out, {"chirp.csv", "prbs.csv", "steps.csv", "approach.csv", "validate.csv"}))
    throw InputError(
        out.string(), 0, "--out",
        "folder exists, is not empty and holds no earlier gripper logs (truth.yaml); refusing to write "
        "into it (give a new or empty one)");
}
}  // namespace

std::vector<std::filesystem::path> GenerateGripperLogs(const GripperLogOptions& options) {
  if (options.out.empty()) throw std::invalid_argument("gripper logs: no output folder");
  CheckOutputFolder(options.out, "--out");
  CheckGripperFolder(options.out);
  if (!(options.noise_scale >= 0) || !std::isfinite(options.noise_scale))
    throw std::invalid_argument("gripper logs: noise_scale must be >= 0");
  if (!(options.duration_scale > 0) || options.duration_scale > 100)
    throw std::invalid_argument("gripper logs: duration_scale must be in (0, 100]");
  const double ds = options.duration_scale;
  Rng rng(options.seed);
  const FingerParams truth = TruthParams(rng);
  const std::vector<LogSpec> specs = {
      {"chirp", Input::kChirp, 2.5 * ds, HUGE_VAL},
      {"prbs", Input::kPrbs, 2.5 * ds, HUGE_VAL},
      {"steps", Input::kSteps, 2.0 * ds, HUGE_VAL},
      {"approach", Input::kApproach, 3.0 * ds, rng.Uniform(3.0, 4.0)},
      {"validate", Input::kMixed, 3.0 * ds, rng.Uniform(6.0, 7.0)},
  };
  std::vector<std::filesystem::path> written;
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "grasp-gripper-truth/1";
  y << YAML::Key << "seed" << YAML::Value << options.seed;
  y << YAML::Key << "noise_scale" << YAML::Value << options.noise_scale;
  y << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const auto& name : models::FingerParamNames())
    y << YAML::Key << name << YAML::Value << models::FingerParamValue(truth, name);
  y << YAML::EndMap;
  y << YAML::Key << "pad" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "material" << YAML::Value
    << truth.pad.material << YAML::Key << "k_N_per_m_n" << YAML::Value << truth.pad.k_N_per_m_n << YAML::Key << "n"
    << YAML::Value << truth.pad.n << YAML::Key << "alpha_s_per_m" << YAML::Value << truth.pad.alpha_s_per_m
    << YAML::EndMap;
  y << YAML::Key << "sensors" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "rate_hz" << YAML::Value
    << kRate_Hz << YAML::Key << "dac_step_V" << YAML::Value << kDacStep_V << YAML::Key << "encoder_step_mm"
    << YAML::Value << (options.noise_scale > 0 ? kEncoderStep_mm : 0.0) << YAML::Key << "gauge_noise_N"
    << YAML::Value << options.noise_scale * kGaugeNoise_N << YAML::Key << "adc_step_N" << YAML::Value
    << (options.noise_scale > 0 ? kAdcStep_N : 0.0) << YAML::EndMap;
  y << YAML::Key << "logs" << YAML::Value << YAML::BeginMap;
  for (const auto& spec : specs) {
    const Generated g = Run(spec, truth, rng, options.noise_scale);
    const auto path = options.out / (spec.name + ".csv");
    WriteFileAtomic(path, g.csv);
    written.push_back(path);
    static const char* kInputs[] = {"chirp", "prbs", "steps", "approach-until-contact", "prbs+approach-until-contact"};
    y << YAML::Key << spec.name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "input" << YAML::Value
      << kInputs[static_cast<int>(spec.input)] << YAML::Key << "duration_s" << YAML::Value << spec.duration_s;
    if (std::isfinite(spec.wall_mm))
      y << YAML::Key << "wall_mm" << YAML::Value << spec.wall_mm << YAML::Key << "contacts" << YAML::Value
        << g.contacts;
    y << YAML::EndMap;
  }
  y << YAML::EndMap << YAML::EndMap;
  const auto truth_path = options.out / "truth.yaml";
  WriteYamlAtomic(truth_path, y);
  written.push_back(truth_path);
  return written;
}

}  // namespace graspkit::datasets
