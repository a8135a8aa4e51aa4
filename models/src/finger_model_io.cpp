#include "graspkit/models/finger_model_io.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/yaml_io.hpp"

namespace graspkit::models {

const std::vector<std::string>& FingerParamNames() {
  static const std::vector<std::string> names = {
      "R_ohm", "L_H", "k_t_Nm_per_A", "J_kgm2", "lead_m", "m_carriage_kg", "c_N_s_per_m",
      "F_c_N", "F_s_N", "v_s_m_per_s", "v_eps_m_per_s", "k_f_N_per_m", "c_f_N_s_per_m", "m_tip_kg"};
  return names;
}

double* FingerParamByName(FingerParams& p, const std::string& n) {
  if (n == "R_ohm") return &p.R_ohm;
  if (n == "L_H") return &p.L_H;
  if (n == "k_t_Nm_per_A") return &p.k_t_Nm_per_A;
  if (n == "J_kgm2") return &p.J_kgm2;
  if (n == "lead_m") return &p.lead_m;
  if (n == "m_carriage_kg") return &p.m_carriage_kg;
  if (n == "c_N_s_per_m") return &p.c_N_s_per_m;
  if (n == "F_c_N") return &p.F_c_N;
  if (n == "F_s_N") return &p.F_s_N;
  if (n == "v_s_m_per_s") return &p.v_s_m_per_s;
  if (n == "v_eps_m_per_s") return &p.v_eps_m_per_s;
  if (n == "k_f_N_per_m") return &p.k_f_N_per_m;
  if (n == "c_f_N_s_per_m") return &p.c_f_N_s_per_m;
  if (n == "m_tip_kg") return &p.m_tip_kg;
  return nullptr;
}

double FingerParamValue(const FingerParams& p, const std::string& n) {
  FingerParams copy = p;
  const double* v = FingerParamByName(copy, n);
  return v ? *v : std::nan("");
}

FingerModelFile LoadFingerModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YAML::Node doc = LoadYamlFile(path);
  const std::string format = Get<std::string>(doc, "format", file);
  if (format != "grasp-finger-model/1")
    throw InputError(file, static_cast<std::size_t>(doc["format"].Mark().line + 1), "format",
                     "expected 'grasp-finger-model/1', got '" + format + "'");
  FingerModelFile m;
  const YAML::Node params = doc["parameters"];
  if (!params || !params.IsMap()) throw InputError(file, 0, "parameters", "missing or not a mapping");
  for (const auto& kv : params) {
    const std::string name = kv.first.as<std::string>();
    double* dst = FingerParamByName(m.params, name);
    const auto line = static_cast<std::size_t>(kv.first.Mark().line + 1);
    if (!dst) throw InputError(file, line, "parameters." + name, "unknown parameter");
    // Get's type error names the bare key ("value: expected a number"): said with its path.
    const auto with_path = [&](auto read, const std::string& field) {
      try {
        return read();
      } catch (const InputError& e) {
        throw InputError(file, e.line(), field, e.message());
      }
    };
    if (kv.second.IsScalar()) {
      *dst = with_path([&] { return Get<double>(params, name, file); }, "parameters." + name);
    } else {
      *dst =
          with_path([&] { return Get<double>(kv.second, "value", file); }, "parameters." + name + ".value");
      const double sd = with_path([&] { return GetOr<double>(kv.second, "std", file, 0.0); },
                                  "parameters." + name + ".std");
      if (!(std::isfinite(sd) && sd >= 0))  // a std of .nan or -1 passed, then printed as an uncertainty
        throw InputError(file, static_cast<std::size_t>(kv.second["std"].Mark().line + 1),
                         "parameters." + name + ".std", "expected a finite number >= 0");
      m.std[name] = sd;
    }
  }
  if (const YAML::Node pad = doc["pad"]) {
    if (!pad.IsMap())  // `pad: [1, 2]` read as no pad at all
      throw InputError(file, static_cast<std::size_t>(pad.Mark().line + 1), "pad",
                       "expected a mapping {material, k_N_per_m_n, n, alpha_s_per_m}");
    m.params.pad.material = GetOr<std::string>(pad, "material", file, m.params.pad.material);
    if (pad["material"] && !pad["k_N_per_m_n"]) {
      try {
        m.params.pad = PadByName(m.params.pad.material);
      } catch (const std::invalid_argument& e) {
        throw InputError(file, static_cast<std::size_t>(pad.Mark().line + 1), "pad.material", e.what());
      }
    }
    m.params.pad.k_N_per_m_n = GetOr<double>(pad, "k_N_per_m_n", file, m.params.pad.k_N_per_m_n);
    m.params.pad.n = GetOr<double>(pad, "n", file, m.params.pad.n);
    m.params.pad.alpha_s_per_m = GetOr<double>(pad, "alpha_s_per_m", file, m.params.pad.alpha_s_per_m);
  }
  if (const YAML::Node fixed = doc["fixed"]) {
    // Names of the parameters identify held at their values ("bad conversion" in yaml-cpp's
    // words, naming no file, for an entry that was not a name).
    const auto line_of = [&](const YAML::Node& n) { return static_cast<std::size_t>(n.Mark().line + 1); };
    if (!fixed.IsSequence())
      throw InputError(file, line_of(fixed), "fixed", "expected a list of parameter names");
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      const YAML::Node f = fixed[i];
      const std::string field = "fixed[" + std::to_string(i) + "]";
      if (!f.IsScalar()) throw InputError(file, line_of(f), field, "expected a parameter name");
      const std::string name = f.Scalar();
      if (!FingerParamByName(m.params, name))
        throw InputError(file, line_of(f), field, "unknown parameter '" + name + "'");
      m.fixed.push_back(name);
    }
  }
  if (const YAML::Node fit = doc["fit"]) {
    for (const auto& kv : fit) m.fit[kv.first.as<std::string>()] = Get<double>(fit, kv.first.as<std::string>(), file);
  }
  if (const YAML::Node prov = doc["provenance"]) {
    if (!prov.IsMap())
      throw InputError(file, static_cast<std::size_t>(prov.Mark().line + 1), "provenance",
                       "expected a mapping of texts");
    for (const auto& kv : prov) {
      const std::string key = kv.first.as<std::string>();
      if (!kv.second.IsScalar() && !kv.second.IsNull())  // a nested map was read as ""
        throw InputError(file, static_cast<std::size_t>(kv.second.Mark().line + 1), "provenance." + key,
                         "expected a text");
      m.provenance[key] = kv.second.as<std::string>("");
    }
  }
  std::string why, field;
  if (!m.params.IsValid(&why, &field)) {
    // Parameters sit under parameters: as a number or {value, std}; the pad under pad:.
    std::string key = field.rfind("pad.", 0) == 0 ? field : "parameters." + field;
    if (params[field] && params[field].IsMap()) key += ".value";
    throw RangeError(file, doc, key, ReasonWithoutField(why, field));
  }
  return m;
}

void WriteFingerModel(const std::filesystem::path& path, const FingerModelFile& m) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "grasp-finger-model/1";
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const auto& name : FingerParamNames()) {
    out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value" << YAML::Value
        << FingerParamValue(m.params, name) << YAML::Key << "std" << YAML::Value
        << (m.std.count(name) ? m.std.at(name) : 0.0) << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "fixed" << YAML::Value << YAML::Flow << m.fixed;
  out << YAML::Key << "pad" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "material" << YAML::Value
      << m.params.pad.material << YAML::Key << "k_N_per_m_n" << YAML::Value << m.params.pad.k_N_per_m_n << YAML::Key
      << "n" << YAML::Value << m.params.pad.n << YAML::Key << "alpha_s_per_m" << YAML::Value
      << m.params.pad.alpha_s_per_m << YAML::EndMap;
  out << YAML::Key << "fit" << YAML::Value << YAML::Flow << m.fit;
  out << YAML::Key << "provenance" << YAML::Value << m.provenance;
  out << YAML::EndMap;
  WriteYamlAtomic(path, out);
}

}  // namespace graspkit::models
