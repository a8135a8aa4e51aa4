#include "graspkit/models/yaml_io.hpp"

#include <algorithm>
#include <cctype>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit {
namespace {

// Pre-scan: flow brackets and indentation give an upper bound on nesting depth; `*name` outside
// quotes and comments counts aliases. Conservative by design: it may refuse an odd-but-valid
// document, never accept a hostile one.
void CheckStructure(const std::string& text, const std::string& name, const YamlLimits& limits) {
  std::size_t aliases = 0, flow_depth = 0, max_flow = 0, line = 1;
  std::size_t max_indent_levels = 0;
  bool in_single = false, in_double = false, in_comment = false, line_start = true;
  std::size_t indent = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      in_comment = false;
      in_single = false;  // a quoted scalar spanning lines is rare in our files; reset is safe
      line_start = true;
      indent = 0;
      continue;
    }
    if (line_start) {
      if (c == ' ' || c == '-') {
        ++indent;
        continue;
      }
      line_start = false;
      max_indent_levels = std::max(max_indent_levels, indent / 2);
    }
    if (in_comment) continue;
    if (in_double) {
      if (c == '\\') ++i;
      else if (c == '"') in_double = false;
      continue;
    }
    if (in_single) {
      if (c == '\'') in_single = false;
      continue;
    }
    switch (c) {
      case '#': in_comment = true; break;
      case '"': in_double = true; break;
      case '\'': in_single = true; break;
      case '[': case '{':
        max_flow = std::max(max_flow, ++flow_depth);
        break;
      case ']': case '}':
        if (flow_depth) --flow_depth;
        break;
      case '*':
        if (i + 1 < text.size() && (std::isalnum(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '_')) ++aliases;
        break;
      default: break;
    }
    if (max_flow + max_indent_levels > limits.max_depth)
      throw InputError(name, line, "", "YAML nesting deeper than " + std::to_string(limits.max_depth) + " levels is refused");
  }
  if (aliases > limits.max_aliases)
    throw InputError(name, 0, "", "YAML document has " + std::to_string(aliases) + " aliases, over the limit of " +
                                      std::to_string(limits.max_aliases) + " (alias bombs are refused)");
}

}  // namespace

YAML::Node LoadYamlString(const std::string& text, const std::string& name, const YamlLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError(name, "YAML file is " + std::to_string(text.size()) + " bytes, over the limit of " +
                               std::to_string(limits.max_bytes));
  CheckStructure(text, name, limits);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, static_cast<std::size_t>(e.mark.line + 1), "", "invalid YAML: " + e.msg,
                     static_cast<std::size_t>(e.mark.column + 1));
  }
}

YAML::Node LoadYamlFile(const std::filesystem::path& path, const YamlLimits& limits) {
  return LoadYamlString(ReadFile(path, limits.max_bytes), path.string(), limits);
}

void WriteYamlAtomic(const std::filesystem::path& path, const YAML::Emitter& out) {
  std::string s = out.c_str();
  if (s.empty() || s.back() != '\n') s += '\n';
  WriteFileAtomic(path, s);
}

namespace {
std::size_t LineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? static_cast<std::size_t>(n.Mark().line + 1) : 0; }
template <class T>
const char* TypeName() {
  if constexpr (std::is_same_v<T, double>) return "a number";
  else if constexpr (std::is_same_v<T, int>) return "an integer";
  else if constexpr (std::is_same_v<T, bool>) return "true or false";
  else return "a string";
}
}  // namespace

template <class T>
T Get(const YAML::Node& node, const std::string& key, const std::string& file) {
  if (!node || !node.IsMap()) throw InputError(file, node ? LineOf(node) : 0, key, "expected a mapping containing '" + key + "'");
  const YAML::Node v = node[key];
  if (!v) throw InputError(file, LineOf(node), key, "missing; expected " + std::string(TypeName<T>()));
  try {
    return v.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(file, LineOf(v), key, "expected " + std::string(TypeName<T>()));
  }
}

template <class T>
T GetOr(const YAML::Node& node, const std::string& key, const std::string& file, T fallback) {
  if (!node || !node.IsMap() || !node[key]) return fallback;
  return Get<T>(node, key, file);
}

template double Get<double>(const YAML::Node&, const std::string&, const std::string&);
template int Get<int>(const YAML::Node&, const std::string&, const std::string&);
template bool Get<bool>(const YAML::Node&, const std::string&, const std::string&);
template std::string Get<std::string>(const YAML::Node&, const std::string&, const std::string&);
template double GetOr<double>(const YAML::Node&, const std::string&, const std::string&, double);
template int GetOr<int>(const YAML::Node&, const std::string&, const std::string&, int);
template bool GetOr<bool>(const YAML::Node&, const std::string&, const std::string&, bool);
template std::string GetOr<std::string>(const YAML::Node&, const std::string&, const std::string&, std::string);

}  // namespace graspkit
