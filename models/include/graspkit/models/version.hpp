#pragma once
#include <string>

namespace graspkit {

/// "0.1.0"
std::string Version();
/// Short git hash of the source tree the binary was built from, "-dirty" with uncommitted
/// changes ("unknown" outside git).
std::string GitHash();
/// "graspkit 0.1.0 (git 0123456789ab)": what the provenance of every result names.
std::string ToolkitId();
/// The current time, UTC, ISO 8601 to the second ("2026-12-21T20:41:07Z"): gains.yaml's
/// provenance.created (FORMATS.md).
std::string UtcTimestamp();
/// One line per linked library with its version, for `grasp --version` and report provenance.
std::string LibraryVersions();

}  // namespace graspkit
