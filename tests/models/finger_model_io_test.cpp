#include "graspkit/models/finger_model_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

using namespace graspkit;
using namespace graspkit::models;
namespace fs = std::filesystem;

TEST(FingerModelIo, RoundTripIsExact) {
  FingerModelFile m;
  m.params.R_ohm = 2.345678901234;
  m.params.pad = PadByName("gel");
  m.std["R_ohm"] = 0.0123;
  m.fixed = {"lead_m"};
  m.fit["x_percent"] = 98.7;
  const fs::path p = fs::temp_directory_path() / ("fm_" + std::to_string(::getpid()) + ".yaml");
  WriteFingerModel(p, m);
  const FingerModelFile r = LoadFingerModel(p);
  for (const auto& n : FingerParamNames()) EXPECT_EQ(FingerParamValue(r.params, n), FingerParamValue(m.params, n)) << n;
  EXPECT_EQ(r.std.at("R_ohm"), 0.0123);
  EXPECT_EQ(r.params.pad.material, "gel");
  EXPECT_EQ(r.params.pad.k_N_per_m_n, PadByName("gel").k_N_per_m_n);
  EXPECT_EQ(r.fixed, std::vector<std::string>{"lead_m"});
  EXPECT_EQ(r.fit.at("x_percent"), 98.7);
  fs::remove(p);
}

TEST(FingerModelIo, UnknownParameterNamesFileAndLine) {
  const fs::path p = fs::temp_directory_path() / ("fm_bad_" + std::to_string(::getpid()) + ".yaml");
  WriteFileAtomic(p, "format: grasp-finger-model/1\nparameters:\n  R_ohm: {value: 2}\n  Q_x: {value: 1}\n");
  try {
    LoadFingerModel(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4u);
    EXPECT_EQ(e.field(), "parameters.Q_x");
  }
  fs::remove(p);
}

TEST(FingerModelIo, OutOfRangeValueNamesItsLineAndValue) {
  const fs::path p = fs::temp_directory_path() / ("fm_range_" + std::to_string(::getpid()) + ".yaml");
  auto error_of = [&](const std::string& text) -> std::string {
    WriteFileAtomic(p, text);
    try {
      LoadFingerModel(p);
    } catch (const InputError& e) {
      return std::string(e.what()).substr(p.string().size());
    }
    return "(accepted)";
  };
  const std::string head = "format: grasp-finger-model/1\nparameters:\n  R_ohm: 2\n";
  EXPECT_EQ(error_of(head + "  k_f_N_per_m: -5\n"),
            ":4: parameters.k_f_N_per_m: must be finite and > 0, got -5");
  EXPECT_EQ(error_of(head + "  F_c_N:\n    value: -0.1\n    std: 0.01\n"),
            ":5: parameters.F_c_N.value: must be finite and >= 0, got -0.1");
  EXPECT_EQ(error_of(head + "  L_H: .inf\n"), ":4: parameters.L_H: must be finite and > 0, got .inf");
  EXPECT_EQ(error_of(head + "pad: {material: gel, n: 0}\n"), ":4: pad.n: must be finite and > 0, got 0");
  EXPECT_EQ(error_of(head), "(accepted)");
  // A type error names the whole path (it said ":4: value: expected a number").
  EXPECT_EQ(error_of(head + "  k_f_N_per_m: {value: abc}\n"),
            ":4: parameters.k_f_N_per_m.value: expected a number");
  EXPECT_EQ(error_of(head + "  L_H: abc\n"), ":4: parameters.L_H: expected a number");
  // A pad that is no mapping was read as none (the built-in pad kept, in silence).
  EXPECT_EQ(error_of(head + "pad: [1, 2]\n"),
            ":4: pad: expected a mapping {material, k_N_per_m_n, n, alpha_s_per_m}");
  EXPECT_EQ(error_of(head + "pad: {material: steel}\n"),
            ":4: pad.material: unknown pad material 'steel' (expected acrylic, rubber or gel)");
  // fixed / provenance / std: each entry checked where it stands ("bad conversion" in yaml-cpp's
  // words for `fixed: [{a: 1}]`; a nested provenance read as ""; std: .nan accepted).
  EXPECT_EQ(error_of(head + "fixed: [lead_m, {a: 1}]\n"), ":4: fixed[1]: expected a parameter name");
  EXPECT_EQ(error_of(head + "fixed:\n  - lead_m\n  - lead_mm\n"),
            ":6: fixed[1]: unknown parameter 'lead_mm'");
  EXPECT_EQ(error_of(head + "fixed: lead_m\n"), ":4: fixed: expected a list of parameter names");
  EXPECT_EQ(error_of(head + "provenance:\n  tool: {a: 1}\n"), ":5: provenance.tool: expected a text");
  EXPECT_EQ(error_of(head + "  L_H: {value: 1e-3, std: .nan}\n"),
            ":4: parameters.L_H.std: expected a finite number >= 0");
  EXPECT_EQ(error_of(head + "  L_H: {value: 1e-3, std: -1e-5}\n"),
            ":4: parameters.L_H.std: expected a finite number >= 0");
  EXPECT_EQ(error_of(head + "fixed: [lead_m]\nprovenance: {tool: grasp identify, logs: ~}\n  "),
            "(accepted)");
  fs::remove(p);
  // The in-memory check gives the same reason to callers without a file.
  FingerParams bad;
  bad.m_tip_kg = 0;
  std::string why, field;
  EXPECT_FALSE(bad.IsValid(&why, &field));
  EXPECT_EQ(field, "m_tip_kg");
  EXPECT_EQ(why, "m_tip_kg: must be finite and > 0");
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

TEST(FingerModel, FreeSpeedMatchesIntegratedSteadyState) {
  // Integrate the ODE with small explicit steps to steady state and compare with the closed form.
  FingerParams p;
  const auto rp = FingerRhsParams<double>::FromParams(p);
  double s[kFingerStateSize] = {0, 0, 0, 0, 0}, ds[kFingerStateSize];
  const double dt = 2e-6;
  for (int k = 0; k < 150000; ++k) {  // 0.3 s, > 20 mechanical time constants
    CalcFingerDerivatives(rp, s, 3.0, 0.0, ds);
    for (int j = 0; j < kFingerStateSize; ++j) s[j] += dt * ds[j];
  }
  EXPECT_NEAR(s[kV], p.FreeSpeed_m_per_s(3.0), 1e-3 * p.FreeSpeed_m_per_s(3.0));
  EXPECT_NEAR(CalcGaugeForce(rp, s), 0.0, 1e-6);  // no load, no beam force at constant speed
}
