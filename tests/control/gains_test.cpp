#include "graspkit/control/gains.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "graspkit/models/error.hpp"

namespace graspkit::control {
namespace {

std::filesystem::path TempFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_gains_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

void ExpectSame(const Gains& a, const Gains& b) {
  EXPECT_EQ(a.period_s, b.period_s);
  EXPECT_EQ(a.u_max_V, b.u_max_V);
  EXPECT_EQ(a.approach.mode, b.approach.mode);
  EXPECT_EQ(a.approach.pid.kp, b.approach.pid.kp);
  EXPECT_EQ(a.approach.pid.ki, b.approach.pid.ki);
  EXPECT_EQ(a.approach.pid.kd, b.approach.pid.kd);
  EXPECT_EQ(a.approach.alpha_d, b.approach.alpha_d);
  EXPECT_EQ(a.approach.alpha_v, b.approach.alpha_v);
  EXPECT_EQ(a.approach.aim_mm, b.approach.aim_mm);
  EXPECT_EQ(a.approach.voltage_V, b.approach.voltage_V);
  EXPECT_EQ(a.first_contact.threshold_N, b.first_contact.threshold_N);
  EXPECT_EQ(a.first_contact.hold_N, b.first_contact.hold_N);
  EXPECT_EQ(a.first_contact.pid.kp, b.first_contact.pid.kp);
  EXPECT_EQ(a.first_contact.pid.ki, b.first_contact.pid.ki);
  EXPECT_EQ(a.grip.pid.kp, b.grip.pid.kp);
  EXPECT_EQ(a.grip.pid.ki, b.grip.pid.ki);
  EXPECT_EQ(a.grip.beta_d, b.grip.beta_d);
  EXPECT_EQ(a.grip.beta_f, b.grip.beta_f);
  EXPECT_EQ(a.grip.position, b.grip.position);
  EXPECT_EQ(a.grip.target_N, b.grip.target_N);
  EXPECT_EQ(a.grip.tolerance, b.grip.tolerance);
  EXPECT_EQ(a.grip.settle_s, b.grip.settle_s);
  EXPECT_EQ(a.positioning.centering_gain, b.positioning.centering_gain);
  EXPECT_EQ(a.positioning.simplex, b.positioning.simplex);
  EXPECT_EQ(a.positioning.servo, b.positioning.servo);
  EXPECT_EQ(a.positioning.max_moves, b.positioning.max_moves);
  EXPECT_EQ(a.positioning.handoff_tolerance_mm, b.positioning.handoff_tolerance_mm);
}

TEST(Gains, DefaultsAreTheThesisHandSetValues) {
  const Gains g;
  EXPECT_EQ(g.approach.alpha_d, 0.75);
  EXPECT_EQ(g.approach.alpha_v, 0.1);
  EXPECT_EQ(g.first_contact.threshold_N, 0.16);
  EXPECT_EQ(g.first_contact.hold_N, 0.16);
  EXPECT_EQ(g.grip.target_N, 1.6);
  EXPECT_EQ(g.period_s, 0.01);
  std::string why;
  EXPECT_TRUE(g.IsValid(&why)) << why;
}

TEST(Gains, ShippedFileEqualsBuiltInDefaults) {
  const Gains g = LoadGains(GRASPKIT_SOURCE_DIR "/control/defaults/gains.yaml");
  ExpectSame(g, Gains{});
}

TEST(Gains, WriteReadRoundTripsExactly) {
  Gains g;
  g.approach.pid = {123.456, 0.1, 7e-3};
  g.approach.mode = ApproachMode::kConstantVoltage;
  g.grip.beta_d = 0.3;
  g.grip.position = GripPosition::kAbsolute;
  g.provenance = {{"model", "finger_model.yaml"}, {"scenarios", "24"}, {"cost", "1.25"}};
  g.positioning.simplex["method"] = "nelder_mead";
  g.positioning.servo = {{"max_step_rad", "0.2"}, {"restarts", "3"}};
  g.positioning.max_moves = 42;
  const auto p = std::filesystem::temp_directory_path() / "graspkit_gains_test" / "rt.yaml";
  WriteGains(p, g);
  const Gains back = LoadGains(p);
  ExpectSame(back, g);
  EXPECT_EQ(back.provenance, g.provenance);
}

TEST(Gains, PartialFileKeepsDefaultsForMissingKeys) {
  const auto p = TempFile("partial.yaml", "format: grasp-gains/1\napproach: {alpha_d: 0}\n");
  const Gains g = LoadGains(p);
  EXPECT_EQ(g.approach.alpha_d, 0.0);
  EXPECT_EQ(g.approach.alpha_v, 0.1);
  EXPECT_EQ(g.grip.target_N, 1.6);
}

TEST(Gains, BadInputNamesFileLineAndField) {
  try {
    LoadGains(TempFile("bad.yaml", "format: grasp-gains/1\ngrip:\n  kp: fast\n"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "grip.kp");
    EXPECT_EQ(e.line(), 3u);
  }
  // Out-of-range values: the value's own line, its key path and the value as written.
  auto error_of = [](const std::string& name, const std::string& text) -> std::string {
    try {
      LoadGains(TempFile(name, text));
    } catch (const InputError& e) {
      return std::to_string(e.line()) + " " + e.field() + ": " + e.message();
    }
    return "(accepted)";
  };
  EXPECT_EQ(error_of("range.yaml", "format: grasp-gains/1\ngrip:\n  kp: 0.5\n  target_N: -1.6\n"),
            "4 grip.target_N: must be finite and > 0, got -1.6");
  EXPECT_EQ(error_of("pid.yaml", "format: grasp-gains/1\napproach: {mode: sync_pid,\n  ki: -20}\n"),
            "3 approach.ki: must be finite and >= 0, got -20");
  EXPECT_THROW(LoadGains(TempFile("fmt.yaml", "format: grasp-gains/2\n")), InputError);
  EXPECT_THROW(LoadGains(TempFile("neg.yaml", "format: grasp-gains/1\ncontroller: {period_s: -1}\n")), InputError);
  // A 1e-300 s period would tick 3e300 times per grasp (it ran into the 120 s wall-clock cap).
  EXPECT_THROW(LoadGains(TempFile("tiny.yaml", "format: grasp-gains/1\ncontroller: {period_s: 1e-300}\n")),
               InputError);
  EXPECT_NO_THROW(LoadGains(TempFile("fast.yaml", "format: grasp-gains/1\ncontroller: {period_s: 1e-5}\n")));
  EXPECT_THROW(LoadGains(TempFile("mode.yaml", "format: grasp-gains/1\napproach: {mode: warp}\n")), InputError);
  // A misspelt key was read as "not given": the default kp ran without a word.
  EXPECT_EQ(error_of("kpp.yaml", "format: grasp-gains/1\napproach:\n  kp: 300\n  kpp: 400\n"),
            "4 approach.kpp: unknown key (expected one of mode, kp, ki, kd, alpha_d, alpha_v, aim_mm or "
            "voltage_V)");
  EXPECT_EQ(
      error_of("top.yaml", "format: grasp-gains/1\ngirp: {kp: 1}\n"),
      "2 girp: unknown key (expected one of format, provenance, controller, approach, first_contact, grip or "
      "positioning)");
  EXPECT_EQ(error_of("ctl.yaml", "format: grasp-gains/1\ncontroller: {period: 0.02}\n"),
            "2 controller.period: unknown key (expected one of period_s or u_max_V)");
  EXPECT_EQ(
      error_of("pos.yaml", "format: grasp-gains/1\npositioning:\n  max_move: 5\n"),
      "3 positioning.max_move: unknown key (expected one of centering_gain, simplex, servo, max_moves or "
      "handoff_tolerance_mm)");
  // Free-form provenance and the positioning module's own sections are not checked here.
  EXPECT_NO_THROW(LoadGains(TempFile("free.yaml", "format: grasp-gains/1\nprovenance: {anything: 1}\n")));
}

}  // namespace
}  // namespace graspkit::control
