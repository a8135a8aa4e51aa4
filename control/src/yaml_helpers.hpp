#pragma once
// Private helpers for the control/ YAML readers and writers (not installed, not API).
#include <yaml-cpp/yaml.h>

#include <string>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/names.hpp"
#include "graspkit/models/yaml_io.hpp"

namespace graspkit::control::detail {

inline std::size_t LineOf(const YAML::Node& n) {
  return n && n.Mark().line >= 0 ? static_cast<std::size_t>(n.Mark().line + 1) : 0;
}

/// A number as the shortest text that reads back exactly (so files stay readable: 0.1, not
/// 0.10000000000000001).
inline YAML::Node Num(double v) { return YAML::Node(FormatNumber(v)); }

/// Reads `section.key` if present, keeping `value` otherwise; errors name "section.key".
template <class T>
void Read(const YAML::Node& section, const std::string& section_name, const std::string& key,
          const std::string& file, T& value) {
  if (!section || !section.IsMap() || !section[key]) return;
  try {
    value = Get<T>(section, key, file);
  } catch (const InputError& e) {
    throw InputError(e.file(), e.line(), section_name.empty() ? key : section_name + "." + key, e.message(),
                     e.column());
  }
}

/// Throws unless `section` is absent or a mapping.
inline void RequireMap(const YAML::Node& section, const std::string& name, const std::string& file) {
  if (section && !section.IsMap()) throw InputError(file, LineOf(section), name, "expected a mapping");
}

using graspkit::RejectUnknownKeys;  // models/yaml_io.hpp (shared with the positioning reader)

/// Deep overlay: keys of `over` replace or (for mappings) merge into a copy of `base`.
inline YAML::Node Overlay(const YAML::Node& base, const YAML::Node& over) {
  if (!over || !over.IsMap() || !base || !base.IsMap()) return over ? YAML::Clone(over) : YAML::Clone(base);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    out[key] = Overlay(out[key], kv.second);
  }
  return out;
}

}  // namespace graspkit::control::detail
