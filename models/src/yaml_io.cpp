#include "graspkit/models/yaml_io.hpp"

#include "graspkit/models/names.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <utility>
#include <vector>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/names.hpp"

namespace graspkit {
namespace {

// Pre-scan, before yaml-cpp sees the text. Nesting depth is bounded by the stack of block
// indentation columns (each `- ` sequence entry is a column of its own) plus open flow brackets;
// aliases are counted as `*` followed by an anchor character. Quotes and comments follow YAML's
// token rules (a quote opens a scalar only at the start of a token, `#` only after a space), so
// no text can be hidden from the scan by an unbalanced quote inside a plain scalar. Conservative
// by design: it may refuse an odd-but-valid document, never accept a hostile one.
void CheckStructure(const std::string& text, const std::string& name, const YamlLimits& limits) {
  std::size_t aliases = 0, flow_depth = 0, line = 1;
  std::vector<std::size_t> columns;  // block indentation stack
  bool in_single = false, in_double = false;
  const std::size_t n = text.size();
  auto fail_depth = [&] {
    throw InputError(name, line, "", "YAML nesting deeper than " + std::to_string(limits.max_depth) + " levels is refused");
  };
  std::size_t i = 0;
  while (i < n) {
    // --- start of a line: indentation and `- ` entries (not inside flow or quoted text) ---
    const std::size_t line_begin = i;
    if (!in_double && !in_single && flow_depth == 0) {
      std::size_t j = i;
      while (j < n && text[j] == ' ') ++j;
      const bool blank = j >= n || text[j] == '\n' || text[j] == '\r' || text[j] == '#';
      if (!blank) {
        auto push = [&](std::size_t col) {
          while (!columns.empty() && columns.back() >= col) columns.pop_back();
          columns.push_back(col);
          if (columns.size() > limits.max_depth) fail_depth();
        };
        while (j < n && (text[j] == '-' || text[j] == '?' || text[j] == ':') &&
               (j + 1 >= n || text[j + 1] == ' ' || text[j + 1] == '\n' || text[j + 1] == '\r')) {
          push(j - line_begin);
          ++j;
          while (j < n && text[j] == ' ') ++j;
        }
        if (j < n && text[j] != '\n' && text[j] != '\r') push(j - line_begin);
      }
      i = j;
    }
    // --- the rest of the line ---
    char prev = i > line_begin ? text[i - 1] : ' ';
    for (; i < n && text[i] != '\n'; prev = text[i], ++i) {
      const char c = text[i];
      if (in_double) {
        if (c == '\\') ++i;
        else if (c == '"') in_double = false;
        continue;
      }
      if (in_single) {
        if (c == '\'') in_single = false;
        continue;
      }
      const bool token_start = prev == ' ' || prev == '\t' || i == line_begin ||
                               (flow_depth > 0 && (prev == '[' || prev == '{' || prev == ',' || prev == ':'));
      if (c == '#' && (prev == ' ' || prev == '\t' || i == line_begin)) {
        while (i < n && text[i] != '\n') ++i;
        break;
      }
      if ((c == '"' || c == '\'') && token_start) {
        (c == '"' ? in_double : in_single) = true;
      } else if (c == '[' || c == '{') {
        ++flow_depth;
        if (columns.size() + flow_depth > limits.max_depth) fail_depth();
      } else if (c == ']' || c == '}') {
        if (flow_depth) --flow_depth;
      } else if (c == '*' && i + 1 < n) {
        const char d = text[i + 1];
        if (d != ' ' && d != '\t' && d != '\n' && d != '\r' && d != ',' && d != '[' && d != ']' && d != '{' && d != '}')
          ++aliases;
      }
    }
    if (i < n) ++i;  // the newline
    ++line;
    in_single = false;  // a multi-line single-quoted scalar is rescanned as plain text: only over-counts
  }
  if (aliases > limits.max_aliases)
    throw InputError(name, 0, "", "YAML document has " + std::to_string(aliases) + " aliases, over the limit of " +
                                      std::to_string(limits.max_aliases) + " (alias bombs are refused)");
}

// Duplicate keys, from the parser's events (aliases stay unexpanded, so no alias bomb is walked):
// yaml-cpp keeps both pairs of a repeated key, and `node[key]` finds the first while a loop over
// the map sees the last, so which one counted differed from file to file. YAML forbids them.
class DuplicateKeyCheck final : public YAML::EventHandler {
 public:
  explicit DuplicateKeyCheck(const std::string& name) : name_(name) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override {
    static const std::string null = "~";
    Leaf(m, &null);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { Leaf(m, nullptr); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string& value) override {
    Leaf(m, &value);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Begin(m, nullptr);
    frames_.push_back(Frame{false, true, {}, {}});
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Begin(m, nullptr);
    frames_.push_back(Frame{true, true, {}, {}});
  }
  void OnMapEnd() override { Close(); }

 private:
  struct Frame {
    bool map;
    bool key_next = true;
    std::vector<std::pair<std::string, int>> keys;  // a mapping holds a handful: linear is fine
    std::string key;                                // the key whose value is being read
  };
  // A node starts in the innermost collection: in a mapping, every other node is a key.
  void Begin(const YAML::Mark& m, const std::string* key) {
    if (frames_.empty() || !frames_.back().map || !frames_.back().key_next || key == nullptr) return;
    Frame& f = frames_.back();
    for (const auto& [k, line] : f.keys)
      if (k == *key) {
        std::string path;
        for (const Frame& g : frames_)
          if (g.map && &g != &f) path += g.key + ".";
        throw InputError(name_, static_cast<std::size_t>(m.line + 1), path + *key,
                         "duplicate key (also line " + std::to_string(line) + ")",
                         static_cast<std::size_t>(m.column + 1));
      }
    f.keys.emplace_back(*key, m.line + 1);
    f.key = *key;
  }
  void End() {
    if (!frames_.empty() && frames_.back().map) frames_.back().key_next = !frames_.back().key_next;
  }
  void Leaf(const YAML::Mark& m, const std::string* key) {
    Begin(m, key);
    End();
  }
  void Close() {
    frames_.pop_back();
    End();
  }
  const std::string& name_;
  std::vector<Frame> frames_;
};

}  // namespace

YAML::Node LoadYamlString(const std::string& text, const std::string& name, const YamlLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError(name, "YAML file is " + std::to_string(text.size()) + " bytes, over the limit of " +
                               std::to_string(limits.max_bytes));
  CheckStructure(text, name, limits);
  try {
    YAML::Node doc = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    DuplicateKeyCheck check(name);
    parser.HandleNextDocument(check);
    return doc;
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

namespace {
struct Step {
  YAML::Node node;
  std::size_t line;  ///< the key's line (a block mapping's own mark is its first key's), 0 if unknown
};
// The nodes met walking the dotted `path` down from `root`, root first; it stops at the first
// key absent.
std::vector<Step> Walk(const YAML::Node& root, const std::string& path) {
  std::vector<Step> chain{{root, root && root.Mark().line >= 0 ? LineOf(root) : 0}};
  for (std::size_t start = 0; start <= path.size();) {
    const YAML::Node node = chain.back().node;  // a handle copy: push_back may reallocate
    if (!node || !node.IsMap()) break;
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string key = path.substr(start, dot - start);
    bool found = false;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar() || kv.first.Scalar() != key) continue;
      chain.push_back({kv.second, kv.first.Mark().line >= 0 ? LineOf(kv.first) : 0});
      found = true;
      break;
    }
    if (!found) break;
    start = dot + 1;
  }
  return chain;
}

// The line of the deepest node of the chain that has one.
std::size_t DeepestLine(const std::vector<Step>& chain, std::size_t fallback) {
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    if (it->line > 0) return it->line;
  return fallback;
}
}  // namespace

void RejectUnknownKeys(const YAML::Node& section, const std::string& section_name,
                       const std::vector<std::string>& known, const std::string& file) {
  if (!section || !section.IsMap()) return;
  for (const auto& kv : section) {
    const std::string key = kv.first.as<std::string>("");
    if (!IsOneOf(known, key))
      throw InputError(file,
                       kv.first.Mark().line >= 0 ? static_cast<std::size_t>(kv.first.Mark().line + 1) : 0,
                       section_name.empty() ? key : section_name + "." + key,
                       "unknown key (expected one of " + JoinNames(known, ", ", " or ") + ")");
  }
}

std::size_t LineOfPath(const YAML::Node& root, const std::string& path, std::size_t fallback) {
  return DeepestLine(Walk(root, path), fallback);
}

InputError RangeError(const std::string& file, const YAML::Node& root, const std::string& path,
                      const std::string& message, std::size_t fallback_line) {
  const std::vector<Step> chain = Walk(root, path);
  const auto depth = static_cast<std::size_t>(std::count(path.begin(), path.end(), '.')) + 2;  // root + keys
  std::string m = message;
  // A check that relates two values quotes both itself (the other one may come from a default or a
  // sweep's base scenario): nothing is added then.
  if (chain.size() == depth && chain.back().node.IsScalar() && message.rfind("must", 0) == 0 &&
      message.find(", got ") == std::string::npos) {
    const std::string& v = chain.back().node.Scalar();  // a number can be written with any digits
    m += ", got " + (v.size() <= 40 ? v : v.substr(0, 40) + "...");
  }
  return InputError(file, DeepestLine(chain, fallback_line), path, m);
}

std::string ReasonWithoutField(const std::string& why, const std::string& field) {
  const std::string head = field + ": ";
  if (!field.empty() && why.compare(0, head.size(), head) == 0) return why.substr(head.size());
  return why;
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
