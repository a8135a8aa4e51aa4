#include "graspkit/control/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "graspkit/control/tune.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit::control {
namespace {

std::filesystem::path TempFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_scenario_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

void ExpectSame(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.width_mm, b.width_mm);
  EXPECT_EQ(a.mass_g, b.mass_g);
  EXPECT_EQ(a.height_mm, b.height_mm);
  EXPECT_EQ(a.contact_height_mm, b.contact_height_mm);
  EXPECT_EQ(a.offset_mm, b.offset_mm);
  EXPECT_EQ(a.mu_static, b.mu_static);
  EXPECT_EQ(a.mu_kinetic, b.mu_kinetic);
  EXPECT_EQ(a.d1_mm, b.d1_mm);
  EXPECT_EQ(a.d2_mm, b.d2_mm);
  EXPECT_EQ(a.pad1, b.pad1);
  EXPECT_EQ(a.pad2, b.pad2);
  EXPECT_EQ(a.k_t_scale, b.k_t_scale);
  EXPECT_EQ(a.R_scale, b.R_scale);
  EXPECT_EQ(a.friction_scale, b.friction_scale);
  EXPECT_EQ(a.gauge_lowpass_hz, b.gauge_lowpass_hz);
  EXPECT_EQ(a.gauge_noise_N, b.gauge_noise_N);
  EXPECT_EQ(a.vision_rate_hz, b.vision_rate_hz);
  EXPECT_EQ(a.vision_latency_s, b.vision_latency_s);
  EXPECT_EQ(a.vision_noise_mm, b.vision_noise_mm);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.duration_s, b.duration_s);
}

TEST(Scenario, ShippedFileEqualsBuiltInDefaults) {
  ExpectSame(LoadScenario(GRASPKIT_SOURCE_DIR "/control/defaults/scenario.yaml"), Scenario{});
  // The thesis's §6.3.3 set-up.
  const Scenario s;
  EXPECT_EQ(s.d1_mm, 30.0);
  EXPECT_EQ(s.d2_mm, 10.0);
  EXPECT_EQ(s.width_mm, 50.0);
}

TEST(Scenario, WriteReadRoundTripsExactly) {
  Scenario s;
  s.name = "odd";
  s.mass_g = 12.3456789;
  s.offset_mm = -3.1;
  s.pad2 = "gel";
  s.k_t_scale = 0.7;
  s.seed = 0xfeedfacecafeULL;
  const auto p = std::filesystem::temp_directory_path() / "graspkit_scenario_test" / "rt.yaml";
  std::filesystem::create_directories(p.parent_path());
  WriteScenario(p, s);
  ExpectSame(LoadScenario(p), s);
}

// An out-of-range value is reported at its own line with the value as written; a finger put
// inside the object by the offset is blamed on object.offset_mm, not on the gap it left default.
TEST(Scenario, OutOfRangeNamesTheValuesLine) {
  auto error_of = [](const std::string& name, const std::string& text) -> std::string {
    try {
      LoadScenario(TempFile(name, text));
    } catch (const InputError& e) {
      return std::string(e.what()).substr(e.file().size());
    }
    return "(accepted)";
  };
  EXPECT_EQ(
      error_of("inf.yaml", "format: grasp-scenario/1\nname: odd\nobject:\n  width_mm: 40\n  mass_g: .inf\n"),
      ":5: object.mass_g: must be finite and > 0, got .inf");
  // The name is printed and tabled: one printable line.
  EXPECT_EQ(error_of("nl.yaml", "format: grasp-scenario/1\nname: \"a\\nb\"\n"),
            ":2: name: control character (code 10) in the name; expected one printable line");
  EXPECT_EQ(error_of("off.yaml", "format: grasp-scenario/1\n# comment\nobject: {offset_mm: 12}\n"),
            ":3: object.offset_mm: finger 2 starts touching or inside the object (d2_mm - offset_mm = -2 mm, "
            "must be > 0)");
  EXPECT_EQ(error_of("gap.yaml", "format: grasp-scenario/1\nstart:\n  d2_mm: 0\n"),
            ":3: start.d2_mm: finger 2 starts touching or inside the object (d2_mm - offset_mm = 0 mm, must "
            "be > 0)");
  // mu_kinetic is set, mu_static stays 0.5: the kinetic value is the one out of range. A check that
  // relates two values quotes both, once.
  EXPECT_EQ(error_of("mu.yaml", "format: grasp-scenario/1\ntable:\n  mu_kinetic: 0.6\n"),
            ":3: table.mu_kinetic: must be in [0, mu_static = 0.5], got 0.6");
  // A check on a value the file leaves default points at its section, and quotes the default.
  EXPECT_EQ(error_of("ch.yaml", "format: grasp-scenario/1\nobject:\n  height_mm: 20\n  mass_g: 5\n"),
            ":2: object.contact_height_mm: must be within [0, height_mm = 20], got 30");
  Scenario s;
  s.vision_noise_mm = -1;
  std::string why, field;
  EXPECT_FALSE(s.IsValid(&why, &field));
  EXPECT_EQ(field, "sensors.vision_noise_mm");
  EXPECT_EQ(why, "sensors.vision_noise_mm: must be finite and >= 0");
}

// A tuning set with a bad entry is refused at the entry's value, with the set file's line.
TEST(Scenario, ATuningSetNamesTheLineOfABadEntry) {
  try {
    LoadScenarioSet(TempFile("set.yaml",
                             "format: grasp-scenarios/1\nscenarios:\n  - {name: plain}\n"
                             "  - name: heavy\n    object:\n      mass_g: -1\n"),
                    Scenario{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6u);
    EXPECT_EQ(e.field(), "object.mass_g");
    EXPECT_EQ(e.message(), "must be finite and > 0, got -1");
  }
}

TEST(Scenario, NonsenseIsRefusedWithTheField) {
  try {
    LoadScenario(TempFile("neg.yaml", "format: grasp-scenario/1\nobject: {mass_g: -5}\n"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("object.mass_g"), std::string::npos) << e.what();
  }
  try {
    // Object shifted 12 mm toward finger 2 that starts 10 mm away: finger 2 is inside it.
    LoadScenario(TempFile("inside.yaml", "format: grasp-scenario/1\nobject: {offset_mm: 12}\n"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("finger 2 starts touching or inside"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadScenario(TempFile("zero.yaml", "format: grasp-scenario/1\nstart: {d1_mm: 0}\n")), InputError);
  EXPECT_THROW(LoadScenario(TempFile("mu.yaml", "format: grasp-scenario/1\ntable: {mu_static: 0.2, mu_kinetic: 0.5}\n")),
               InputError);
  EXPECT_THROW(LoadScenario(TempFile("pad.yaml", "format: grasp-scenario/1\npads: {finger1: velvet}\n")), InputError);
  EXPECT_THROW(LoadScenario(TempFile("dur.yaml", "format: grasp-scenario/1\nduration_s: 0\n")), InputError);
  try {
    LoadScenario(TempFile("type.yaml", "format: grasp-scenario/1\nstart:\n  d1_mm: far\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "start.d1_mm");
    EXPECT_EQ(e.line(), 3u);
  }
  // A misspelt key was read as "not given": a 'mas_g: 500' object ran with the default 50 g.
  try {
    LoadScenario(TempFile("typo.yaml", "format: grasp-scenario/1\nobject:\n  width_mm: 50\n  mas_g: 500\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4u);
    EXPECT_EQ(e.field(), "object.mas_g");
    EXPECT_EQ(e.message(),
              "unknown key (expected one of width_mm, mass_g, height_mm, contact_height_mm or offset_mm)");
  }
  for (const char* text :
       {"format: grasp-scenario/1\nduration: 2\n", "format: grasp-scenario/1\nsensors: {noise: 0}\n",
        "format: grasp-scenario/1\npads: {finger3: gel}\n", "format: grasp-scenario/1\nstart: {d3_mm: 1}\n",
        "format: grasp-scenario/1\ntable: {mu: 0.1}\n",
        "format: grasp-scenario/1\nmotor_mismatch: {kt_scale: 1}\n"})
    EXPECT_THROW(LoadScenario(TempFile("unknown.yaml", text)), InputError) << text;
}

}  // namespace
}  // namespace graspkit::control
