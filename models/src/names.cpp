#include "graspkit/models/names.hpp"

#include <algorithm>

namespace graspkit {

bool IsOneOf(const NameList& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string JoinNames(const NameList& names, std::string_view separator, std::string_view last_separator) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += (i + 1 == names.size() && !last_separator.empty()) ? last_separator : separator;
    out += names[i];
  }
  return out;
}

}  // namespace graspkit
