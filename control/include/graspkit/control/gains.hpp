#pragma once
// The gains file `gains.yaml` (FORMATS.md, format grasp-gains/1): one document with the
// controller for the approach (eq. 6.7), the first-contact hold (§6.2.1), the grip (eq. 6.8) and
// the positioning module's settings, plus where they came from. Written by `grasp tune`, read by
// `grasp simulate`, `grasp position`, `grasp demo`.
//
//   format: grasp-gains/1
//   provenance: {model: finger_model.yaml, scenarios: 24, cost: ..., created: ...}
//   controller: {period_s: 0.01, u_max_V: 12}
//   approach: {mode: sync_pid, kp: .., ki: .., kd: .., alpha_d: 0.75, alpha_v: 0.1, aim_mm: 2, voltage_V: 1.5}
//   first_contact: {threshold_N: 0.16, hold_N: 0.16, kp: .., ki: .., kd: ..}
//   grip: {kp: .., ki: .., kd: .., beta_d: .., beta_f: 1, target_N: 1.6, position: differential,
//          tolerance: 0.05, settle_s: 0.1}
//   positioning: {centering_gain: .., simplex: {...}, servo: {...}, max_moves: .., handoff_tolerance_mm: 10}
//
// Units: approach kp/ki/kd act on the synchronized error e_s in metres (V/m, V/(m·s), V·s/m);
// alpha_d is dimensionless, alpha_v in seconds (it weighs a velocity error in m/s against a
// distance in m). Force gains act on newtons (V/N ...). beta_f is dimensionless and beta_d is in
// N/m, so e_f of eq. 6.8 is a force.
#include <filesystem>
#include <map>
#include <string>

#include "graspkit/control/pid.hpp"

namespace YAML {
class Node;
}

namespace graspkit::control {

enum class ApproachMode {
  kSyncPid,          ///< PID on e_s of eq. 6.7 from the vision distances (thesis §6.3.1)
  kConstantVoltage,  ///< constant command voltage until contact (thesis §6.2.3 experiment)
};

struct ApproachGains {
  ApproachMode mode = ApproachMode::kSyncPid;
  PidGains pid{400.0, 20.0, 0.0};
  double alpha_d = 0.75;      ///< position synchronization weight (thesis: 0.75)
  double alpha_v = 0.1;       ///< velocity synchronization weight [s] (thesis: 0.1)
  double aim_mm = 2.0;        ///< the set-point lies this far inside the object face, so the
                              ///< fingers arrive with a finite speed instead of creeping in
  double voltage_V = 1.5;     ///< command of the constant-voltage mode
  bool operator==(const ApproachGains&) const = default;
};

struct FirstContactGains {
  double threshold_N = 0.16;  ///< contact detected when the filtered gauge force exceeds it (§6.2.3)
  double hold_N = 0.16;       ///< force the first finger keeps until the second touches (§6.2.1)
  PidGains pid{0.5, 1.0, 0.0};  ///< force PID of the hold [V/N, V/(N·s), V·s/N]
  bool operator==(const FirstContactGains&) const = default;
};

enum class GripPosition {
  kDifferential,  ///< d_i taken relative to the pair's mean displacement (object motion only)
  kAbsolute,      ///< d_i exactly as §6.3.2 defines it (includes the pads' compression)
};

struct GripGains {
  PidGains pid{0.5, 1.0, 0.0};   ///< force/position PID on e_f of eq. 6.8 [V/N, V/(N·s), V·s/N]
  /// How d_i of eq. 6.8 is measured. §6.3.2 defines it as the distance of each fingertip from
  /// where it touched; squeezing the pads moves both tips inward, so with integral action the
  /// literal law ("absolute", tips from the encoders) settles below the target force
  /// (β_d d_i = β_f (f_i − F*)). "differential" (default) measures how far the touched surface
  /// point — the object — has moved, from the camera (§6.3.4 used the object's image centre):
  /// it keeps what the law is for, resisting object motion (Fig. 6.9), and both reach F*.
  GripPosition position = GripPosition::kDifferential;
  double beta_d = 500.0;      ///< position weight of eq. 6.8 [N/m]
  double beta_f = 1.0;        ///< force weight of eq. 6.8 [-]
  double target_N = 1.6;      ///< grip force (§6.2.3: 1.6 N)
  double tolerance = 0.1;     ///< |f − target| ≤ tolerance·target counts as "gripped" (table
                              ///< stiction lets the two forces differ by up to μ_s m g)
  double settle_s = 0.1;      ///< ... held for this long on both fingers ends the grasp ("done")
  bool operator==(const GripGains&) const = default;
};

/// Read by the positioning helper (simplex visual servoing, ch. 3–4); kept generic here.
struct PositioningGains {
  double centering_gain = 0.8;          ///< image-centering loop gain (hybrid "Mi", §4.3.1)
  /// Optimizer settings as scalars (text), as the positioning module reads them
  /// (world::LoadPositioningSettings): method S | M | Si | Mi | GN | H | Hi | B | MB | MiB and the
  /// simplex coefficients (eqs. 3.2–3.9, with γ the expansion and β the contraction). Default B,
  /// the uncalibrated Broyden Gauss–Newton servo: the one strategy that meets ≤ 2 mm / 0.5° within
  /// 40 moves from every Table 4.3 start (README, positioning results).
  std::map<std::string, std::string> simplex = {
      {"method", "B"}, {"reflection", "1"}, {"expansion", "2"}, {"contraction", "0.5"}, {"shrink", "0.5"}};
  /// The Broyden servo's settings (control::ServoOptions by field name) as scalars (text); empty
  /// = its defaults. Carried through `grasp tune` unchanged.
  std::map<std::string, std::string> servo;
  int max_moves = 100;                  ///< arm moves before giving up
  double handoff_tolerance_mm = 10.0;   ///< residual error handed to the grasp (thesis §6.3.1: up to 10 mm)
};

struct Gains {
  std::map<std::string, std::string> provenance = {{"source", "thesis hand-set values (graspkit defaults)"}};
  double period_s = 0.01;  ///< controller period (§6.2.3: 0.01 s)
  double u_max_V = 12.0;   ///< motor command limit (anti-windup acts against it)
  ApproachGains approach;
  FirstContactGains first_contact;
  GripGains grip;
  PositioningGains positioning;

  /// False (with the reason in *why) for non-physical values: period ≤ 0, negative gains,
  /// threshold ≤ 0... The reason starts with the offending field's key path in gains.yaml
  /// ("grip.target_N: must be ..."), which `field` receives alone.
  bool IsValid(std::string* why, std::string* field = nullptr) const;
};

const char* ApproachModeName(ApproachMode m);

/// Reads gains.yaml. Missing sections/keys keep the defaults above; wrong format, unknown mode or
/// invalid values throw InputError naming file, line and field.
Gains LoadGains(const std::filesystem::path& path);
/// Parses an already-loaded document (used by sweeps that overlay partial gains); `file` names
/// the source in messages.
Gains GainsFromYaml(const YAML::Node& doc, const std::string& file, const Gains& base = Gains{});
/// The document as a YAML node (round-trips through GainsFromYaml exactly).
YAML::Node GainsToYaml(const Gains& g);
/// Writes gains.yaml atomically.
void WriteGains(const std::filesystem::path& path, const Gains& g);

}  // namespace graspkit::control
