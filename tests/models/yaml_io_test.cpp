// The guarded YAML loader: alias bombs and deep nesting are refused before yaml-cpp parses, and
// the pre-scan cannot be blinded by quotes or comments that YAML itself does not treat as such.
#include "graspkit/models/yaml_io.hpp"

#include <gtest/gtest.h>

#include <string>

#include "graspkit/models/error.hpp"

using namespace graspkit;

namespace {
std::string ErrorOf(const std::string& text, const YamlLimits& limits = {}) {
  try {
    LoadYamlString(text, "t.yaml", limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string Bomb(const std::string& anchor_prefix, const std::string& before = "") {
  // append() rather than operator+ chains: GCC 12 emits a false -Wrestrict on the latter.
  std::string s = before;
  s.append("a: &").append(anchor_prefix).append("0 [x, x, x, x, x, x, x, x, x]\n");
  for (int i = 1; i < 40; ++i) {
    s.append("b").append(std::to_string(i)).append(": &").append(anchor_prefix).append(std::to_string(i)).append(" [");
    for (int k = 0; k < 9; ++k) s.append(k ? ", *" : "*").append(anchor_prefix).append(std::to_string(i - 1));
    s.append("]\n");
  }
  return s;
}
}  // namespace

TEST(YamlGuard, AcceptsOrdinaryDocuments) {
  EXPECT_EQ(ErrorOf("a: 1\nb: {c: [1, 2, {d: e}]}\nlist:\n  - x: 1\n    y: \"q # not a comment\"\n  - 'it''s'\n"), "(accepted)");
  EXPECT_EQ(ErrorOf("a: &x 1\nb: *x\n"), "(accepted)");
  const YAML::Node n = LoadYamlString("a: &x {k: 2}\nb: *x\n", "t.yaml");
  EXPECT_EQ(n["b"]["k"].as<int>(), 2);
}

TEST(YamlGuard, RefusesAliasBombsWhateverTheAnchorNames) {
  EXPECT_NE(ErrorOf(Bomb("a")).find("aliases, over the limit of 256"), std::string::npos);
  EXPECT_NE(ErrorOf(Bomb("a.")).find("aliases, over the limit"), std::string::npos);   // punctuation in names
  EXPECT_NE(ErrorOf(Bomb("-x")).find("aliases, over the limit"), std::string::npos);
  EXPECT_NE(ErrorOf(Bomb("\xC3\xA9")).find("aliases, over the limit"), std::string::npos);  // UTF-8 names
  // A quote inside a plain scalar does not open a string in YAML: it must not hide what follows.
  EXPECT_NE(ErrorOf(Bomb("a", "x: it\"s\n")).find("aliases, over the limit"), std::string::npos);
  EXPECT_NE(ErrorOf(Bomb("a", "x: a#\"\n")).find("aliases, over the limit"), std::string::npos);
}

TEST(YamlGuard, RefusesDeepNestingOfEveryKind) {
  const YamlLimits lim;  // 64 levels
  EXPECT_NE(ErrorOf("a: " + std::string(100, '[') + std::string(100, ']') + "\n").find("t.yaml:1: YAML nesting deeper than 64"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(100, '{') + std::string(100, '}')).find("nesting deeper"), std::string::npos);
  // Block mappings indented by one space per level.
  std::string one;
  for (int i = 0; i < 100; ++i) one += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  EXPECT_NE(ErrorOf(one).find("nesting deeper"), std::string::npos);
  // Sequences nested on one line: `- - - - x`.
  std::string dashes;
  for (int i = 0; i < 100; ++i) dashes += "- ";
  EXPECT_NE(ErrorOf(dashes + "x\n").find("t.yaml:1: YAML nesting deeper"), std::string::npos);
  // Mixed block sequence / mapping nesting.
  std::string mixed;
  for (int i = 0; i < 40; ++i) mixed += std::string(static_cast<std::size_t>(3 * i), ' ') + "- k:\n";
  EXPECT_NE(ErrorOf(mixed).find("nesting deeper"), std::string::npos);
  // 30 levels are fine.
  std::string ok;
  for (int i = 0; i < 30; ++i) ok += std::string(static_cast<std::size_t>(2 * i), ' ') + "k" + std::to_string(i) + ":\n";
  ok += std::string(60, ' ') + "v: 1\n";
  EXPECT_EQ(ErrorOf(ok, lim), "(accepted)");
}

TEST(YamlGuard, SizeLimitAndSyntaxErrorsNameTheFile) {
  YamlLimits small;
  small.max_bytes = 10;
  EXPECT_NE(ErrorOf("a: 123456789012\n", small).find("over the limit of 10"), std::string::npos);
  EXPECT_EQ(ErrorOf("a: [1, 2\n").rfind("t.yaml:", 0), 0u);
}

namespace {

// Range errors point at the value's own line, or at the deepest section present when the file
// leaves the key at its default, and quote a value that "must" be something else.
TEST(YamlRangeError, NamesTheLineOfTheKeyPathAndTheValue) {
  const YAML::Node doc =
      LoadYamlString("format: x\nobject:\n  width_mm: 50\n  mass_g: -5\nflow: {a: {b: 1}}\n", "f.yaml");
  EXPECT_EQ(LineOfPath(doc, "object.mass_g"), 4u);
  EXPECT_EQ(LineOfPath(doc, "object.height_mm"), 2u);  // absent: its section's line
  EXPECT_EQ(LineOfPath(doc, "flow.a.b"), 5u);
  EXPECT_EQ(LineOfPath(doc, "object.mass_g.deeper"), 4u);
  EXPECT_EQ(LineOfPath(doc, "sensors.x"), 1u);  // no section: the document's first line
  EXPECT_EQ(LineOfPath(YAML::Node(), "a.b", 7), 7u);
  EXPECT_EQ(LineOfPath(YAML::Load("{a: 1}"), "a", 9), 1u);
  YAML::Node built;  // nodes built in memory have no marks
  built["a"]["b"] = 1;
  EXPECT_EQ(LineOfPath(built, "a.b", 9), 9u);

  const InputError e = RangeError("f.yaml", doc, "object.mass_g", "must be finite and > 0");
  EXPECT_EQ(std::string(e.what()), "f.yaml:4: object.mass_g: must be finite and > 0, got -5");
  EXPECT_EQ(e.field(), "object.mass_g");
  // A default that fails a cross-check has no value to quote; a sentence is never appended to.
  EXPECT_EQ(std::string(RangeError("f.yaml", doc, "object.height_mm", "must be > 0").what()),
            "f.yaml:2: object.height_mm: must be > 0");
  EXPECT_EQ(std::string(RangeError("f.yaml", doc, "object.mass_g", "finger 1 is inside").what()),
            "f.yaml:4: object.mass_g: finger 1 is inside");
  const YAML::Node longer = LoadYamlString("v: -0." + std::string(100, '0') + "1\n", "f.yaml");
  EXPECT_EQ(std::string(RangeError("f.yaml", longer, "v", "must be > 0").what()),
            "f.yaml:1: v: must be > 0, got -0." + std::string(37, '0') + "...");
  EXPECT_EQ(ReasonWithoutField("object.mass_g: must be > 0", "object.mass_g"), "must be > 0");
  EXPECT_EQ(ReasonWithoutField("something else", "object.mass_g"), "something else");
  EXPECT_EQ(ReasonWithoutField("object.mass_g_x: y", "object.mass_g"), "object.mass_g_x: y");
}

}  // namespace

// A repeated key is refused at its second line with the key's path: yaml-cpp keeps both pairs,
// `node[key]` read the first (gains.yaml: a second `kp: 1e9` was ignored) and a loop over the map
// the last (finger_model.yaml: a second L_H counted), and study.yaml took its first `experiment:`.
TEST(YamlGuard, RefusesDuplicateKeysWithLineAndPath) {
  EXPECT_EQ(ErrorOf("approach:\n  kp: 400\n  kp: 1e9\n"),
            "t.yaml:3:3: approach.kp: duplicate key (also line 2)");
  EXPECT_EQ(ErrorOf("a: 1\nb:\n  - {e: 1, e: 2}\n"), "t.yaml:3:12: b.e: duplicate key (also line 3)");
  EXPECT_EQ(ErrorOf("grip: {k: 1}\nx: 2\ngrip:\n  k: 3\n"), "t.yaml:3:1: grip: duplicate key (also line 1)");
  EXPECT_EQ(ErrorOf("'a': 1\na: 2\n"), "t.yaml:2:1: a: duplicate key (also line 1)");  // the same key
  // The same key in different mappings, list items or an alias's target is no duplicate.
  EXPECT_EQ(ErrorOf("a: {k: 1}\nb: {k: 2}\nl:\n  - k: 1\n  - k: 2\nc: &x {k: 1}\nd: *x\n"), "(accepted)");
  // A mapping as a key (complex key) and null keys are handled too.
  EXPECT_EQ(ErrorOf("? [1, 2]\n: x\n~: 1\n"), "(accepted)");
  EXPECT_EQ(ErrorOf("~: 1\n~: 2\n"), "t.yaml:2:1: ~: duplicate key (also line 1)");
}
