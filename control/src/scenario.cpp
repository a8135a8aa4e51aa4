#include "graspkit/control/scenario.hpp"

#include <cmath>

#include "graspkit/models/finger.hpp"
#include "yaml_helpers.hpp"

namespace graspkit::control {
namespace {
using detail::LineOf;
using detail::Num;
using detail::Read;
using detail::RejectUnknownKeys;
using detail::RequireMap;

// The reason is "<field>: <what>", so callers without a file still read one line; readers put the
// field's own line in front of it instead (RangeError).
bool Fail(std::string* why, std::string* field, const std::string& path, const std::string& what) {
  if (why) *why = path + ": " + what;
  if (field) *field = path;
  return false;
}
}  // namespace

const NameList& ScenarioPadNames() {
  static const NameList names = [] {
    NameList v = models::PadNames();
    v.push_back("model");
    return v;
  }();
  return names;
}

bool IsPadName(const std::string& p) { return IsOneOf(ScenarioPadNames(), p); }

std::string PadNameList() { return JoinNames(ScenarioPadNames(), ", ", " or "); }

bool Scenario::IsValid(std::string* why, std::string* field) const {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  auto nonneg = [](double v) { return v >= 0.0 && std::isfinite(v); };
  auto fail = [&](const std::string& path, const std::string& what) { return Fail(why, field, path, what); };
  if (!positive(mass_g)) return fail("object.mass_g", "must be finite and > 0");
  if (!positive(width_mm)) return fail("object.width_mm", "must be finite and > 0");
  if (!positive(height_mm)) return fail("object.height_mm", "must be finite and > 0");
  if (!(contact_height_mm >= 0.0 && contact_height_mm <= height_mm))
    return fail("object.contact_height_mm", "must be within [0, height_mm = " + FormatNumber(height_mm) +
                                                "], got " + FormatNumber(contact_height_mm));
  if (!std::isfinite(offset_mm)) return fail("object.offset_mm", "must be finite");
  if (!nonneg(mu_static)) return fail("table.mu_static", "must be finite and >= 0");
  if (!(mu_kinetic >= 0.0 && mu_kinetic <= mu_static))
    return fail("table.mu_kinetic", "must be in [0, mu_static = " + FormatNumber(mu_static) + "], got " +
                                        FormatNumber(mu_kinetic));
  if (!std::isfinite(d1_mm)) return fail("start.d1_mm", "must be finite");
  if (!std::isfinite(d2_mm)) return fail("start.d2_mm", "must be finite");
  // A finger inside (or 500 mm from) the object is blamed on the offset when the gap alone is fine.
  const std::string gap1 =
      d1_mm > 0.0 && d1_mm <= 500.0 && offset_mm != 0.0 ? "object.offset_mm" : "start.d1_mm";
  const std::string gap2 =
      d2_mm > 0.0 && d2_mm <= 500.0 && offset_mm != 0.0 ? "object.offset_mm" : "start.d2_mm";
  if (!(d1_effective_mm() > 0.0))
    return fail(gap1, "finger 1 starts touching or inside the object (d1_mm + offset_mm = " +
                          FormatNumber(d1_effective_mm()) + " mm, must be > 0)");
  if (!(d2_effective_mm() > 0.0))
    return fail(gap2, "finger 2 starts touching or inside the object (d2_mm - offset_mm = " +
                          FormatNumber(d2_effective_mm()) + " mm, must be > 0)");
  if (d1_effective_mm() > 500.0)
    return fail(gap1, "finger 1 starts more than 500 mm from the object: not a grasp");
  if (d2_effective_mm() > 500.0)
    return fail(gap2, "finger 2 starts more than 500 mm from the object: not a grasp");
  if (!IsPadName(pad1)) return fail("pads.finger1", "'" + pad1 + "' unknown (" + PadNameList() + ")");
  if (!IsPadName(pad2)) return fail("pads.finger2", "'" + pad2 + "' unknown (" + PadNameList() + ")");
  if (!positive(k_t_scale)) return fail("motor_mismatch.k_t_scale", "must be finite and > 0");
  if (!positive(R_scale)) return fail("motor_mismatch.R_scale", "must be finite and > 0");
  if (!nonneg(friction_scale)) return fail("motor_mismatch.friction_scale", "must be finite and >= 0");
  if (!positive(gauge_lowpass_hz)) return fail("sensors.gauge_lowpass_hz", "must be finite and > 0");
  if (!nonneg(gauge_noise_N)) return fail("sensors.gauge_noise_N", "must be finite and >= 0");
  if (!positive(vision_rate_hz) || vision_rate_hz > 10000.0)
    return fail("sensors.vision_rate_hz", "must be in (0, 10000]");
  if (!(vision_latency_s >= 0.0 && vision_latency_s < 1.0))
    return fail("sensors.vision_latency_s", "must be in [0, 1)");
  if (!nonneg(vision_noise_mm)) return fail("sensors.vision_noise_mm", "must be finite and >= 0");
  if (!(duration_s > 0.0 && duration_s <= 600.0)) return fail("duration_s", "must be in (0, 600]");
  return true;
}

Scenario ScenarioFromYaml(const YAML::Node& doc, const std::string& file, const Scenario& base) {
  if (!doc || !doc.IsMap()) throw InputError(file, 0, "", "expected a grasp-scenario/1 mapping");
  if (doc["format"]) {  // optional inside sweep entries, checked when present
    const std::string format = Get<std::string>(doc, "format", file);
    if (format != "grasp-scenario/1")
      throw InputError(file, LineOf(doc["format"]), "format", "expected 'grasp-scenario/1', got '" + format + "'");
  }
  Scenario s = base;
  for (const char* k : {"object", "table", "start", "pads", "motor_mismatch", "sensors"}) RequireMap(doc[k], k, file);
  RejectUnknownKeys(doc, "",
                    {"format", "name", "object", "table", "start", "pads", "motor_mismatch", "sensors",
                     "seed", "duration_s"},
                    file);
  RejectUnknownKeys(doc["object"], "object",
                    {"width_mm", "mass_g", "height_mm", "contact_height_mm", "offset_mm"}, file);
  RejectUnknownKeys(doc["table"], "table", {"mu_static", "mu_kinetic"}, file);
  RejectUnknownKeys(doc["start"], "start", {"d1_mm", "d2_mm"}, file);
  RejectUnknownKeys(doc["pads"], "pads", {"finger1", "finger2"}, file);
  RejectUnknownKeys(doc["motor_mismatch"], "motor_mismatch", {"k_t_scale", "R_scale", "friction_scale"},
                    file);
  RejectUnknownKeys(
      doc["sensors"], "sensors",
      {"gauge_lowpass_hz", "gauge_noise_N", "vision_rate_hz", "vision_latency_s", "vision_noise_mm"}, file);
  Read(doc, "", "name", file, s.name);
  // It is printed on stdout and written into metrics.csv: one printable line (a newline in it
  // broke the stdout summary; `--sweep` names are stricter still, they name folders).
  for (unsigned char c : s.name)
    if (c < 0x20 || c == 0x7f)
      throw InputError(
          file, LineOfPath(doc, "name"), "name",
          "control character (code " + std::to_string(c) + ") in the name; expected one printable line");
  const YAML::Node o = doc["object"];
  Read(o, "object", "width_mm", file, s.width_mm);
  Read(o, "object", "mass_g", file, s.mass_g);
  Read(o, "object", "height_mm", file, s.height_mm);
  Read(o, "object", "contact_height_mm", file, s.contact_height_mm);
  Read(o, "object", "offset_mm", file, s.offset_mm);
  const YAML::Node t = doc["table"];
  Read(t, "table", "mu_static", file, s.mu_static);
  Read(t, "table", "mu_kinetic", file, s.mu_kinetic);
  const YAML::Node st = doc["start"];
  Read(st, "start", "d1_mm", file, s.d1_mm);
  Read(st, "start", "d2_mm", file, s.d2_mm);
  const YAML::Node p = doc["pads"];
  Read(p, "pads", "finger1", file, s.pad1);
  Read(p, "pads", "finger2", file, s.pad2);
  const YAML::Node m = doc["motor_mismatch"];
  Read(m, "motor_mismatch", "k_t_scale", file, s.k_t_scale);
  Read(m, "motor_mismatch", "R_scale", file, s.R_scale);
  Read(m, "motor_mismatch", "friction_scale", file, s.friction_scale);
  const YAML::Node se = doc["sensors"];
  Read(se, "sensors", "gauge_lowpass_hz", file, s.gauge_lowpass_hz);
  Read(se, "sensors", "gauge_noise_N", file, s.gauge_noise_N);
  Read(se, "sensors", "vision_rate_hz", file, s.vision_rate_hz);
  Read(se, "sensors", "vision_latency_s", file, s.vision_latency_s);
  Read(se, "sensors", "vision_noise_mm", file, s.vision_noise_mm);
  if (doc["seed"]) {
    try {
      s.seed = doc["seed"].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      throw InputError(file, LineOf(doc["seed"]), "seed", "expected a non-negative integer");
    }
  }
  Read(doc, "", "duration_s", file, s.duration_s);
  std::string why, field;
  if (!s.IsValid(&why, &field)) throw RangeError(file, doc, field, ReasonWithoutField(why, field));
  return s;
}

Scenario LoadScenario(const std::filesystem::path& path) {
  const YAML::Node doc = LoadYamlFile(path);
  if (!doc.IsMap()) throw InputError(path.string(), 0, "", "expected a grasp-scenario/1 mapping");
  if (!doc["format"]) throw InputError(path.string(), 0, "format", "missing; expected 'grasp-scenario/1'");
  return ScenarioFromYaml(doc, path.string());
}

YAML::Node ScenarioToYaml(const Scenario& s) {
  YAML::Node d;
  d["format"] = "grasp-scenario/1";
  d["name"] = s.name;
  d["object"]["width_mm"] = Num(s.width_mm);
  d["object"]["mass_g"] = Num(s.mass_g);
  d["object"]["height_mm"] = Num(s.height_mm);
  d["object"]["contact_height_mm"] = Num(s.contact_height_mm);
  d["object"]["offset_mm"] = Num(s.offset_mm);
  d["table"]["mu_static"] = Num(s.mu_static);
  d["table"]["mu_kinetic"] = Num(s.mu_kinetic);
  d["start"]["d1_mm"] = Num(s.d1_mm);
  d["start"]["d2_mm"] = Num(s.d2_mm);
  d["pads"]["finger1"] = s.pad1;
  d["pads"]["finger2"] = s.pad2;
  d["motor_mismatch"]["k_t_scale"] = Num(s.k_t_scale);
  d["motor_mismatch"]["R_scale"] = Num(s.R_scale);
  d["motor_mismatch"]["friction_scale"] = Num(s.friction_scale);
  d["sensors"]["gauge_lowpass_hz"] = Num(s.gauge_lowpass_hz);
  d["sensors"]["gauge_noise_N"] = Num(s.gauge_noise_N);
  d["sensors"]["vision_rate_hz"] = Num(s.vision_rate_hz);
  d["sensors"]["vision_latency_s"] = Num(s.vision_latency_s);
  d["sensors"]["vision_noise_mm"] = Num(s.vision_noise_mm);
  d["seed"] = s.seed;
  d["duration_s"] = Num(s.duration_s);
  return d;
}

void WriteScenario(const std::filesystem::path& path, const Scenario& s) {
  YAML::Emitter out;
  out << ScenarioToYaml(s);
  WriteYamlAtomic(path, out);
}

}  // namespace graspkit::control
