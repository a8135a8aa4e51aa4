#pragma once
// The names an option accepts (a task, a cost, an integrator, a pad …), kept in one list beside the
// parser that reads them. The parser's error text, the CLI's choice check (CLI::IsMember) and the
// option's help text are all made from that list, so they cannot drift apart (they did once:
// `position --cost`'s help listed 5 of the 7 costs).
#include <string>
#include <string_view>
#include <vector>

namespace graspkit {

using NameList = std::vector<std::string>;

/// Whether `name` is one of `names` (exact, case-sensitive, as the parsers compare).
bool IsOneOf(const NameList& names, std::string_view name);

/// The name of each of `items`: NamesOf(kTasks, TaskName), NamesOf(pads, [](auto& p) { return p.material; }).
template <class Items, class Name>
NameList NamesOf(const Items& items, Name name) {
  NameList v;
  for (const auto& item : items) v.emplace_back(name(item));
  return v;
}

/// The names joined by `separator`, the last two by `last_separator` when one is given:
/// JoinNames({"a", "b", "c"}) = "a, b, c"; JoinNames(…, " | ") = "a | b | c";
/// JoinNames(…, ", ", " or ") = "a, b or c".
std::string JoinNames(const NameList& names, std::string_view separator = ", ",
                      std::string_view last_separator = {});

}  // namespace graspkit
