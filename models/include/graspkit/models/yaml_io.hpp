#pragma once
// Guarded YAML loading for files users hand us. yaml-cpp parses recursively and expands nothing
// itself, but walking an alias-heavy document (a "billion laughs") or a deeply nested one can
// exhaust time or stack; such documents are refused before parsing.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "graspkit/models/error.hpp"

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

/// 1-based line of the key at the dotted path `path` under `root` ("object.mass_g"), or of its
/// deepest ancestor's key when the file leaves it at its default (the document's first line when
/// no section of it is present); `fallback` when no line is known (nodes built in memory have none).
std::size_t LineOfPath(const YAML::Node& root, const std::string& path, std::size_t fallback = 0);

/// Throws, naming the key and its line, if `section` (absent is fine) has a key not in `known`: a
/// misspelt `mas_g:` or `kpp:` was read as "not given" and the default used without a word.
/// The field is "section_name.key" (the key alone for an empty section_name).
void RejectUnknownKeys(const YAML::Node& section, const std::string& section_name,
                       const std::vector<std::string>& known, const std::string& file);

/// The error for a value that parsed but fails a range check: file, the line from LineOfPath, the
/// path as the field. A message starting "must" gets the value as written appended, so
/// `{mass_g: -5}` reads "f.yaml:6: object.mass_g: must be finite and > 0, got -5".
InputError RangeError(const std::string& file, const YAML::Node& root, const std::string& path,
                      const std::string& message, std::size_t fallback_line = 0);

/// A range check's reason "object.mass_g: must be ..." without its leading "field: " (`field` is
/// what the check reported); a reason not starting with it is returned whole.
std::string ReasonWithoutField(const std::string& why, const std::string& field);

}  // namespace graspkit
