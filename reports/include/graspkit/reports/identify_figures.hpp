#pragma once
// Measured vs simulated figures of a finger identification (one per channel and log).
#include <filesystem>
#include <vector>

#include "graspkit/models/identify.hpp"

namespace graspkit::reports {

/// Writes `<log>_fit_x`, `<log>_fit_f`, `<log>_validation_x`, ... (PNG + SVG) under dir; returns
/// the PNG paths.
std::vector<std::filesystem::path> WriteIdentifyFigures(const models::IdentifyResult& result,
                                                        const std::filesystem::path& dir);

}  // namespace graspkit::reports
