#pragma once
// One grasp to simulate (`scenario.yaml`, format grasp-scenario/1): the object, where the fingers
// start, their pads, how the second motor differs from the first, the sensors, and how long.
//
//   format: grasp-scenario/1
//   name: thesis-fig-6.8
//   object: {width_mm: 50, mass_g: 50, height_mm: 100, contact_height_mm: 30, offset_mm: 0}
//   table: {mu_static: 0.5, mu_kinetic: 0.4}
//   start: {d1_mm: 30, d2_mm: 10}
//   pads: {finger1: rubber, finger2: rubber}        # acrylic | rubber | gel | model
//   motor_mismatch: {k_t_scale: 1, R_scale: 1, friction_scale: 1}   # finger 2 relative to its model
//   sensors: {gauge_lowpass_hz: 10, gauge_noise_N: 0.003, vision_rate_hz: 25,
//             vision_latency_s: 0.04, vision_noise_mm: 0.1}
//   seed: 1
//   duration_s: 3
//
// Geometry (thesis Fig. 6.5): one closing axis; finger 1 closes in +x from the left, finger 2 in
// −x from the right; d1, d2 are the initial gaps between each fingertip pad and the object face
// (thesis §6.3.3: 30 mm and 10 mm, object 50 mm). offset_mm moves the object toward finger 2
// (d1 + offset, d2 − offset), the residual error the positioning phase leaves.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "graspkit/models/names.hpp"

namespace YAML {
class Node;
}

namespace graspkit::control {

struct Scenario {
  std::string name = "default";
  // Object: the thesis's 50 g aluminium can (§6.2.3), 50 mm wide (§6.3.3).
  double width_mm = 50.0;
  double mass_g = 50.0;
  double height_mm = 100.0;          ///< for the tipping check
  double contact_height_mm = 30.0;   ///< height of the pads above the table (lever of the tipping moment)
  double offset_mm = 0.0;
  // Table: Coulomb friction of a can on a table (μ_s ≥ μ_k).
  double mu_static = 0.5;
  double mu_kinetic = 0.4;
  double d1_mm = 30.0;
  double d2_mm = 10.0;
  /// Pad material per finger: acrylic | rubber | gel, or "model" to keep the finger model's pad.
  std::string pad1 = "rubber";
  std::string pad2 = "rubber";
  // Finger 2's motor relative to its model (thesis §6.1: "two fingers do not always have actuators
  // with the same performance").
  double k_t_scale = 1.0;
  double R_scale = 1.0;
  double friction_scale = 1.0;
  // Sensors (§6.2.3, §6.3.4).
  double gauge_lowpass_hz = 10.0;   ///< analog low-pass before the ADC
  double gauge_noise_N = 0.003;     ///< white noise SD on each sampled force
  double vision_rate_hz = 25.0;     ///< camera frame rate (1/25 s in §6.3.4)
  double vision_latency_s = 0.04;   ///< capture-to-controller delay (one frame)
  double vision_noise_mm = 0.1;     ///< SD of each measured distance
  std::uint64_t seed = 1;
  double duration_s = 3.0;

  double d1_effective_mm() const { return d1_mm + offset_mm; }
  double d2_effective_mm() const { return d2_mm - offset_mm; }
  /// False with the reason for nonsense: non-positive mass/width, fingers touching or inside the
  /// object, μ_k > μ_s, negative noise, unknown pad, duration outside (0, 600] s... The reason
  /// starts with the offending field's key path in the scenario file ("object.mass_g: must
  /// be ..."), which `field` receives alone.
  bool IsValid(std::string* why, std::string* field = nullptr) const;
  bool operator==(const Scenario&) const = default;
};

/// The pads a scenario may put on a finger: models::PadNames() (acrylic, rubber, gel), then model
/// (the finger model's own pad).
const NameList& ScenarioPadNames();
/// Whether `pad` is one of ScenarioPadNames().
bool IsPadName(const std::string& pad);
/// ScenarioPadNames() for messages: "acrylic, rubber, gel or model".
std::string PadNameList();

Scenario LoadScenario(const std::filesystem::path& path);
Scenario ScenarioFromYaml(const YAML::Node& doc, const std::string& file, const Scenario& base = Scenario{});
YAML::Node ScenarioToYaml(const Scenario& s);
void WriteScenario(const std::filesystem::path& path, const Scenario& s);

}  // namespace graspkit::control
