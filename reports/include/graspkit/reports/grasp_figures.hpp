#pragma once
// Figures of `grasp simulate`, like the thesis's Fig. 6.3 (contact forces), 6.4 (impact peaks per
// pad), 6.8 (positions and velocities with/without synchronization) and 6.9 (positions and forces
// with force-only vs position+force grip). control/ does not know about plotting; this layer runs
// the simulation through control::RunSimulate and then draws.
#include <filesystem>
#include <string>
#include <vector>

#include "graspkit/control/grasp_sim_io.hpp"

namespace graspkit::reports {

/// Figures for the results of one run (one scenario) or a sweep, under `out`; returns the files.
std::vector<std::filesystem::path> WriteGraspFigures(const std::filesystem::path& out,
                                                     const std::vector<std::string>& names,
                                                     const std::vector<control::SimResult>& results,
                                                     const control::Gains& gains);

/// `grasp simulate`: control::RunSimulate, then the figures (unless `figures` is false).
control::SimulateRun SimulateWithFigures(const control::SimulateRequest& request, bool figures = true);

}  // namespace graspkit::reports
