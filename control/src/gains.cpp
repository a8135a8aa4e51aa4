#include "graspkit/control/gains.hpp"

#include <cmath>

#include "yaml_helpers.hpp"

namespace graspkit::control {
namespace {
using detail::LineOf;
using detail::Num;
using detail::Read;
using detail::RejectUnknownKeys;
using detail::RequireMap;

void ReadPid(const YAML::Node& sec, const std::string& name, const std::string& file, PidGains& g) {
  Read(sec, name, "kp", file, g.kp);
  Read(sec, name, "ki", file, g.ki);
  Read(sec, name, "kd", file, g.kd);
}

void WritePid(YAML::Node& sec, const PidGains& g) {
  sec["kp"] = Num(g.kp);
  sec["ki"] = Num(g.ki);
  sec["kd"] = Num(g.kd);
}

// The reason is "<field>: <what>" (as Scenario::IsValid's); readers add the field's line.
bool Fail(std::string* why, std::string* field, const std::string& path, const std::string& what) {
  if (why) *why = path + ": " + what;
  if (field) *field = path;
  return false;
}

bool PidValid(const PidGains& g, const std::string& name, std::string* why, std::string* field) {
  for (auto [v, k] : {std::pair{g.kp, "kp"}, {g.ki, "ki"}, {g.kd, "kd"}})
    if (!(v >= 0.0) || !std::isfinite(v)) return Fail(why, field, name + "." + k, "must be finite and >= 0");
  return true;
}
}  // namespace

const char* ApproachModeName(ApproachMode m) { return m == ApproachMode::kSyncPid ? "sync_pid" : "constant_voltage"; }

bool Gains::IsValid(std::string* why, std::string* field) const {
  auto fail = [&](const std::string& path, const std::string& what) { return Fail(why, field, path, what); };
  // Each tick restarts the integrator; a 10 µs period (100 kHz) already takes ≈ 8e5 steps per 3 s
  // grasp (4 s), and below ~1 µs ticks merge with the 1 ns event resolution: refused.
  if (!(period_s >= 1e-5 && period_s <= 1.0)) return fail("controller.period_s", "must be in [1e-5, 1] s");
  if (!(u_max_V > 0.0) || !std::isfinite(u_max_V))
    return fail("controller.u_max_V", "must be finite and > 0");
  if (!PidValid(approach.pid, "approach", why, field) ||
      !PidValid(first_contact.pid, "first_contact", why, field) || !PidValid(grip.pid, "grip", why, field))
    return false;
  if (!(approach.alpha_d >= 0.0) || !std::isfinite(approach.alpha_d))
    return fail("approach.alpha_d", "must be finite and >= 0 (eq. 6.7: a positive coupling weight)");
  if (!(approach.alpha_v >= 0.0) || !std::isfinite(approach.alpha_v))
    return fail("approach.alpha_v", "must be finite and >= 0 (eq. 6.7: a positive coupling weight)");
  if (!std::isfinite(approach.aim_mm) || approach.aim_mm < 0.0)
    return fail("approach.aim_mm", "must be finite and >= 0");
  if (!std::isfinite(approach.voltage_V)) return fail("approach.voltage_V", "must be finite");
  if (!(first_contact.threshold_N > 0.0) || !std::isfinite(first_contact.threshold_N))
    return fail("first_contact.threshold_N", "must be finite and > 0");
  if (!(first_contact.hold_N > 0.0) || !std::isfinite(first_contact.hold_N))
    return fail("first_contact.hold_N", "must be finite and > 0");
  if (!(grip.target_N > 0.0) || !std::isfinite(grip.target_N))
    return fail("grip.target_N", "must be finite and > 0");
  if (!(grip.beta_d >= 0.0) || !std::isfinite(grip.beta_d))
    return fail("grip.beta_d", "must be finite and >= 0 (eq. 6.8)");
  if (!(grip.beta_f > 0.0) || !std::isfinite(grip.beta_f))
    return fail("grip.beta_f", "must be finite and > 0 (eq. 6.8)");
  if (!(grip.tolerance > 0.0 && grip.tolerance < 1.0)) return fail("grip.tolerance", "must be in (0, 1)");
  if (!(grip.settle_s >= 0.0) || !std::isfinite(grip.settle_s))
    return fail("grip.settle_s", "must be finite and >= 0");
  if (!(positioning.handoff_tolerance_mm > 0.0) || !std::isfinite(positioning.handoff_tolerance_mm))
    return fail("positioning.handoff_tolerance_mm", "must be finite and > 0");
  if (positioning.max_moves <= 0) return fail("positioning.max_moves", "must be > 0");
  return true;
}

Gains GainsFromYaml(const YAML::Node& doc, const std::string& file, const Gains& base) {
  if (!doc || !doc.IsMap()) throw InputError(file, 0, "", "expected a grasp-gains/1 mapping");
  const std::string format = Get<std::string>(doc, "format", file);
  if (format != "grasp-gains/1")
    throw InputError(file, LineOf(doc["format"]), "format", "expected 'grasp-gains/1', got '" + format + "'");
  Gains g = base;
  for (const char* s : {"provenance", "controller", "approach", "first_contact", "grip", "positioning"})
    RequireMap(doc[s], s, file);
  RejectUnknownKeys(
      doc, "", {"format", "provenance", "controller", "approach", "first_contact", "grip", "positioning"},
      file);
  RejectUnknownKeys(doc["controller"], "controller", {"period_s", "u_max_V"}, file);
  RejectUnknownKeys(doc["approach"], "approach",
                    {"mode", "kp", "ki", "kd", "alpha_d", "alpha_v", "aim_mm", "voltage_V"}, file);
  RejectUnknownKeys(doc["first_contact"], "first_contact", {"threshold_N", "hold_N", "kp", "ki", "kd"}, file);
  RejectUnknownKeys(doc["grip"], "grip",
                    {"kp", "ki", "kd", "beta_d", "beta_f", "position", "target_N", "tolerance", "settle_s"},
                    file);
  RejectUnknownKeys(doc["positioning"], "positioning",
                    {"centering_gain", "simplex", "servo", "max_moves", "handoff_tolerance_mm"}, file);
  if (const YAML::Node p = doc["provenance"]) {
    g.provenance.clear();
    for (const auto& kv : p) g.provenance[kv.first.as<std::string>()] = kv.second.IsScalar() ? kv.second.as<std::string>() : "";
  }
  const YAML::Node c = doc["controller"];
  Read(c, "controller", "period_s", file, g.period_s);
  Read(c, "controller", "u_max_V", file, g.u_max_V);

  const YAML::Node a = doc["approach"];
  if (a && a["mode"]) {
    std::string mode;
    Read(a, "approach", "mode", file, mode);
    if (mode == "sync_pid") g.approach.mode = ApproachMode::kSyncPid;
    else if (mode == "constant_voltage") g.approach.mode = ApproachMode::kConstantVoltage;
    else throw InputError(file, LineOf(a["mode"]), "approach.mode", "expected sync_pid or constant_voltage, got '" + mode + "'");
  }
  ReadPid(a, "approach", file, g.approach.pid);
  Read(a, "approach", "alpha_d", file, g.approach.alpha_d);
  Read(a, "approach", "alpha_v", file, g.approach.alpha_v);
  Read(a, "approach", "aim_mm", file, g.approach.aim_mm);
  Read(a, "approach", "voltage_V", file, g.approach.voltage_V);

  const YAML::Node f = doc["first_contact"];
  Read(f, "first_contact", "threshold_N", file, g.first_contact.threshold_N);
  Read(f, "first_contact", "hold_N", file, g.first_contact.hold_N);
  ReadPid(f, "first_contact", file, g.first_contact.pid);

  const YAML::Node r = doc["grip"];
  ReadPid(r, "grip", file, g.grip.pid);
  Read(r, "grip", "beta_d", file, g.grip.beta_d);
  if (r && r["position"]) {
    std::string pos;
    Read(r, "grip", "position", file, pos);
    if (pos == "differential") g.grip.position = GripPosition::kDifferential;
    else if (pos == "absolute") g.grip.position = GripPosition::kAbsolute;
    else throw InputError(file, LineOf(r["position"]), "grip.position", "expected differential or absolute, got '" + pos + "'");
  }
  Read(r, "grip", "beta_f", file, g.grip.beta_f);
  Read(r, "grip", "target_N", file, g.grip.target_N);
  Read(r, "grip", "tolerance", file, g.grip.tolerance);
  Read(r, "grip", "settle_s", file, g.grip.settle_s);

  const YAML::Node p = doc["positioning"];
  Read(p, "positioning", "centering_gain", file, g.positioning.centering_gain);
  Read(p, "positioning", "max_moves", file, g.positioning.max_moves);
  Read(p, "positioning", "handoff_tolerance_mm", file, g.positioning.handoff_tolerance_mm);
  // The positioning module's own settings, kept as text (world::LoadPositioningSettings checks them).
  for (const auto& [name, map] :
       {std::pair{"simplex", &g.positioning.simplex}, std::pair{"servo", &g.positioning.servo}}) {
    if (!p || !p[name]) continue;
    const YAML::Node s = p[name];
    const std::string section = std::string("positioning.") + name;
    if (!s.IsMap()) throw InputError(file, LineOf(s), section, "expected a mapping of scalars");
    for (const auto& kv : s) {
      const std::string key = kv.first.as<std::string>();
      if (!kv.second.IsScalar())
        throw InputError(file, LineOf(kv.second), section + "." + key, "expected a scalar");
      (*map)[key] = kv.second.as<std::string>();
    }
  }
  std::string why, field;
  if (!g.IsValid(&why, &field)) throw RangeError(file, doc, field, ReasonWithoutField(why, field));
  return g;
}

Gains LoadGains(const std::filesystem::path& path) {
  return GainsFromYaml(LoadYamlFile(path), path.string());
}

YAML::Node GainsToYaml(const Gains& g) {
  YAML::Node doc;
  doc["format"] = "grasp-gains/1";
  for (const auto& [k, v] : g.provenance) doc["provenance"][k] = v;
  doc["controller"]["period_s"] = Num(g.period_s);
  doc["controller"]["u_max_V"] = Num(g.u_max_V);
  YAML::Node a = doc["approach"];
  a["mode"] = ApproachModeName(g.approach.mode);
  WritePid(a, g.approach.pid);
  a["alpha_d"] = Num(g.approach.alpha_d);
  a["alpha_v"] = Num(g.approach.alpha_v);
  a["aim_mm"] = Num(g.approach.aim_mm);
  a["voltage_V"] = Num(g.approach.voltage_V);
  YAML::Node f = doc["first_contact"];
  f["threshold_N"] = Num(g.first_contact.threshold_N);
  f["hold_N"] = Num(g.first_contact.hold_N);
  WritePid(f, g.first_contact.pid);
  YAML::Node r = doc["grip"];
  WritePid(r, g.grip.pid);
  r["beta_d"] = Num(g.grip.beta_d);
  r["beta_f"] = Num(g.grip.beta_f);
  r["position"] = g.grip.position == GripPosition::kDifferential ? "differential" : "absolute";
  r["target_N"] = Num(g.grip.target_N);
  r["tolerance"] = Num(g.grip.tolerance);
  r["settle_s"] = Num(g.grip.settle_s);
  YAML::Node p = doc["positioning"];
  p["centering_gain"] = Num(g.positioning.centering_gain);
  for (const auto& [k, v] : g.positioning.simplex) p["simplex"][k] = v;
  for (const auto& [k, v] : g.positioning.servo) p["servo"][k] = v;
  p["max_moves"] = g.positioning.max_moves;
  p["handoff_tolerance_mm"] = Num(g.positioning.handoff_tolerance_mm);
  return doc;
}

void WriteGains(const std::filesystem::path& path, const Gains& g) {
  YAML::Emitter out;
  out << GainsToYaml(g);
  WriteYamlAtomic(path, out);
}

}  // namespace graspkit::control
