#include "graspkit/models/identify.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <random>

#include "graspkit/models/file_io.hpp"
#include "graspkit/models/finger_sim.hpp"
#include "graspkit/models/yaml_io.hpp"

using namespace graspkit;
using namespace graspkit::models;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {
const fs::path kShipped = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "gripper";

GripperLog Shipped(const std::string& name) { return ReadGripperLog(kShipped / (name + ".csv")); }

// An in-memory log simulated with the default parameters: 0.5 µm encoder counts, 0.01 N gauge noise.
GripperLog Simulated(const std::vector<double>& u, std::uint64_t seed) {
  FingerParams p;
  const FingerTrajectory tr = SimulateFinger(p, u, 1e-3, {0, 0, 0, 0, 0}, kNoWall, 20);
  GripperLog log;
  log.name = "simulated";
  log.dt_s = 1e-3;
  std::mt19937_64 g(seed);
  for (std::size_t k = 0; k < u.size(); ++k) {
    log.t_s.push_back(static_cast<double>(k) * 1e-3);
    log.u_V.push_back(u[k]);
    log.x_m.push_back(std::round(tr.x_m[k] / 5e-7) * 5e-7);
    const double n = (static_cast<double>(g() >> 11) * 0x1.0p-53 - 0.5) * std::sqrt(12.0) * 0.01;
    log.f_N.push_back(tr.f_N[k] + n);
  }
  return log;
}
}  // namespace

// The shipped logs (datasets/gripper, seed 1): every fitted parameter within 2 % of the truth
// and within 3 of its own standard deviations; validation by free simulation ≥ 95 % / 90 %.
TEST(Identify, ShippedLogsRecoverTruthWithHonestStd) {
  std::vector<GripperLog> logs;
  for (const char* n : {"chirp", "prbs", "steps", "approach"}) logs.push_back(Shipped(n));
  IdentifyOptions opt;
  opt.num_threads = 2;
  const IdentifyResult r = IdentifyFinger(logs, opt, {Shipped("validate")});
  const YAML::Node truth = LoadYamlFile(kShipped / "truth.yaml");
  std::vector<std::string> fitted;
  for (const auto& e : r.estimates) {
    if (!e.fitted) continue;
    fitted.push_back(e.name);
    const double t = truth["parameters"][e.name].as<double>();
    EXPECT_NEAR(e.value, t, 0.02 * std::abs(t)) << e.name;
    EXPECT_GT(e.std, 0) << e.name;
    EXPECT_LE(std::abs(e.value - t), 3 * e.std) << e.name << " value " << e.value << " truth " << t << " std " << e.std;
  }
  EXPECT_EQ(fitted, DefaultFittedParams(true));
  EXPECT_GE(r.validation_x_percent, 95.0);
  EXPECT_GE(r.validation_f_percent, 90.0);
  EXPECT_GE(r.x_percent, 95.0);
  EXPECT_NEAR(r.s2, 1.0, 0.1);  // the residual weights match the sensor noise
  // The obstacle of the approach log is found where the generator put it (to 20 µm).
  EXPECT_NEAR(r.fitting[3].wall_m * 1e3, truth["logs"]["approach"]["wall_mm"].as<double>(), 0.02);
  EXPECT_TRUE(r.fitting[3].contact);
  EXPECT_FALSE(r.fitting[0].contact);
}

TEST(Identify, ConstantVoltageIsRefusedNamingParameters) {
  const GripperLog log = Simulated(std::vector<double>(1500, 1.0), 1);
  try {
    IdentifyFinger({log}, IdentifyOptions{});
    FAIL() << "expected IdentifiabilityError";
  } catch (const IdentifiabilityError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not identifiable"));
    EXPECT_THAT(e.what(), HasSubstr("u_V is constant"));
    EXPECT_FALSE(e.parameters().empty());
    for (const auto& p : e.parameters()) EXPECT_THAT(std::string(e.what()), HasSubstr(p));
    // One steady speed confounds the torque constant with Coulomb friction.
    EXPECT_THAT(e.parameters(), ::testing::Contains("F_c_N"));
  }
}

// Without a current measurement or a pressing log, R belongs to the scaling family
// (R, L)·λ, (J, c, F_c)/λ: asking for it is refused and names it.
TEST(Identify, ResistanceWithoutContactIsRefused) {
  std::vector<GripperLog> logs = {Shipped("chirp"), Shipped("prbs")};
  IdentifyOptions opt;
  opt.num_threads = 2;
  opt.fit = {"R_ohm", "L_H", "k_t_Nm_per_A", "J_kgm2", "F_c_N"};
  try {
    IdentifyFinger(logs, opt);
    FAIL() << "expected IdentifiabilityError";
  } catch (const IdentifiabilityError& e) {
    EXPECT_THAT(e.parameters(), ::testing::Contains("R_ohm"));
    EXPECT_THAT(e.what(), HasSubstr("fix R"));
  }
}

TEST(Identify, FitPercentClosedForm) {
  EXPECT_DOUBLE_EQ(FitPercent({1, 2, 3}, {1, 2, 3}), 100.0);
  EXPECT_DOUBLE_EQ(FitPercent({1, 2, 3}, {2, 2, 2}), 0.0);  // the mean as a model
}

TEST(Identify, BadOptionsAreRefused) {
  IdentifyOptions o;
  std::string why;
  o.fit = {"lead_m"};
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_THAT(why, HasSubstr("lead_m"));
  o = {};
  o.loss = "l1";
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_THROW(IdentifyFinger({Shipped("steps")}, o), InputError);
}

TEST(Identify, RobustLossSurvivesOutliers) {
  GripperLog log = Shipped("chirp");
  for (std::size_t k = 100; k < log.size(); k += 97) log.x_m[k] += 0.5e-3;  // encoder glitches
  IdentifyOptions opt;
  opt.num_threads = 2;
  opt.loss = "cauchy";
  const IdentifyResult r = IdentifyFinger({log, Shipped("approach")}, opt);
  const YAML::Node truth = LoadYamlFile(kShipped / "truth.yaml");
  for (const auto& e : r.estimates)
    if (e.fitted) {
      EXPECT_NEAR(e.value, truth["parameters"][e.name].as<double>(), 0.02 * e.value) << e.name;
    }
}

TEST(Identify, RunWritesModelAndPlotData) {
  const fs::path dir = fs::temp_directory_path() / ("identify_run_" + std::to_string(::getpid()));
  IdentifyRun run;
  run.logs = {kShipped / "chirp.csv", kShipped / "approach.csv"};
  run.validate = {kShipped / "validate.csv"};
  run.out = dir / "finger_model.yaml";
  run.plot_dir = dir / "plots";
  run.options.num_threads = 2;
  const IdentifyResult r = RunIdentify(run);
  const FingerModelFile m = LoadFingerModel(run.out);
  EXPECT_EQ(m.params.k_t_Nm_per_A, r.params.k_t_Nm_per_A);
  EXPECT_GT(m.std.at("k_t_Nm_per_A"), 0);
  EXPECT_THAT(m.fixed, ::testing::Contains("R_ohm"));
  EXPECT_GE(m.fit.at("validation_f_percent"), 90.0);
  const std::string csv = ReadFile(run.plot_dir / "approach_fit.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t_s,u_V,x_mm,x_sim_mm,f_N,f_sim_N");
  EXPECT_TRUE(fs::exists(run.plot_dir / "validate_validation.csv"));
  fs::remove_all(dir);
}
