// What an index.html references, for the report tests.
#pragma once

#include <string>
#include <vector>

namespace graspkit::test {

/// Every src="..." and href="..." of the page, in order (a plain scan: GCC 12's std::regex
/// trips -Wmaybe-uninitialized in the sanitizer build).
inline std::vector<std::string> PageRefs(const std::string& html) {
  std::vector<std::string> refs;
  for (const std::string key : {"src=\"", "href=\""})
    for (std::size_t p = html.find(key); p != std::string::npos; p = html.find(key, p + 1)) {
      const std::size_t b = p + key.size(), e = html.find('"', b);
      if (e == std::string::npos) break;
      refs.push_back(html.substr(b, e - b));
    }
  return refs;
}

}  // namespace graspkit::test
