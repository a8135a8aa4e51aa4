#pragma once
// Guarded YAML loading for files users hand us. yaml-cpp parses recursively and expands nothing
// itself, but walking an alias-heavy document (a "billion laughs") or a deeply nested one can
// exhaust time or stack; such documents are refused before parsing.
#include <cstddef>
#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

namespace graspkit {

struct YamlLimits {
  std::size_t max_bytes = std::size_t{4} << 20;  ///< a study.yaml is a few kB; 4 MiB is generous
  std::size_t max_depth = 64;                    ///< nesting of mappings/sequences
  std::size_t max_aliases = 256;                 ///< `*alias` references in the document
};

/// Reads and parses a YAML file; throws InputError naming the file (and line for syntax errors).
YAML::Node LoadYamlFile(const std::filesystem::path& path, const YamlLimits& limits = {});
/// Same for text already in memory; `name` is used in messages.
YAML::Node LoadYamlString(const std::string& text, const std::string& name, const YamlLimits& limits = {});

/// Writes a YAML document atomically.
void WriteYamlAtomic(const std::filesystem::path& path, const YAML::Emitter& out);

/// Typed access with errors naming file, line and field: e.g. Get<double>(node, "rate_hz", file).
template <class T>
T Get(const YAML::Node& node, const std::string& key, const std::string& file);
template <class T>
T GetOr(const YAML::Node& node, const std::string& key, const std::string& file, T fallback);

}  // namespace graspkit
