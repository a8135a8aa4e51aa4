#pragma once
#include <string>

namespace graspkit {

/// "0.1.0"
std::string Version();
/// Short git hash of the source tree the binary was configured from ("unknown" outside git).
std::string GitHash();
/// One line per linked library with its version, for `grasp --version` and report provenance.
std::string LibraryVersions();

}  // namespace graspkit
