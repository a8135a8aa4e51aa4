#pragma once
// `grasp position`: one task (from each requested start) or one of the thesis's experiments
// rerun, with per-run traces and a summary table written to an output folder.
//
// Files written to `out`:
//   summary.csv     one row per run: label,task,method,cost,target,space,start,status,success,
//                   position_error_mm,angle_error_deg,centroid_error_px,robot_moves,
//                   optimizer_moves,servo_moves,iterations,restarts,start_cost,final_cost,
//                   limit_violations,handoff_move,object_dx_mm,object_dy_mm,object_dz_mm
//   runs/<label>.csv one row per robot move: move,kind,cost,position_error_mm,angle_error_deg,q1_rad..q6_rad
//   <experiment>.csv (with --experiment) experiment,row,column,metric,thesis,ours,note — our
//                   number beside the thesis's (thesis empty where it gives none).
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "graspkit/world/servo/tasks.hpp"

namespace graspkit::world {

/// The thesis experiments a PositionJob reruns: table3.1, table4.1, table4.2, table4.3, goals24.
const NameList& PositionExperimentNames();
/// The methods a PositionJob runs: control::StrategyNames(), then NLopt (the Nelder–Mead
/// baseline) and IBVS (ViSP, knows the model).
const NameList& PositionMethodNames();
/// The spaces the simplex searches: joints, camera.
const NameList& PositionSpaceNames();

struct PositionJob {
  std::string task;        ///< one of TaskNames() (when no experiment)
  std::string experiment;  ///< "" or one of PositionExperimentNames()
  /// "" = the gains file's method, else B (PositioningSettings' default: the strategy that meets
  /// the Table 4.3 target); else one of PositionMethodNames().
  std::string method;
  std::string cost;        ///< "" = the task's default; else one of control::CostKindSpellings()
  std::string target;      ///< "" = the task's default; else one of TargetNames()
  std::string space;       ///< "" (task default) or one of PositionSpaceNames()
  std::vector<int> starts; ///< Table 4.3 starts 1..4 / goals 1..24 (1-based); empty = all
  std::string gains;       ///< gains.yaml to read the positioning section from ("" = none)
  std::filesystem::path out;
  int runs = 0;            ///< repetitions for table4.1/table4.2 (0 = thesis: 11 / 5)
  bool quick = false;      ///< fewer runs (tests)
  int max_moves = 0;       ///< override the budget (0 = task/experiment default)
  std::uint64_t seed = 1;
};

struct RunRow {
  std::string label;
  TaskOptions task;
  PositioningSettings settings;
  PositioningResult result;
  std::string error;  ///< a run that could not be set up (the batch goes on)
};

struct ExperimentRow {
  std::string row, column, metric;
  double thesis = std::numeric_limits<double>::quiet_NaN();
  double ours = std::numeric_limits<double>::quiet_NaN();
  std::string note;
};

struct PositionJobResult {
  std::vector<RunRow> runs;
  std::vector<ExperimentRow> table;
  int failed = 0;  ///< runs that did not succeed (or could not run)
  std::vector<std::filesystem::path> files;
};

/// One run's moves, one row each (`move,kind,cost,position_error_mm,angle_error_deg,q1_rad..q6_rad`;
/// moves numbered from 1): `position`'s runs/<label>.csv and `demo`'s positioning/moves.csv.
void WriteMoveTrace(const std::filesystem::path& path, const PositioningResult& p);

/// Validates the job (InputError on a bad name), runs it (in parallel over runs, each run
/// deterministic), writes the files above.
PositionJobResult RunPositionJob(const PositionJob& job);

}  // namespace graspkit::world
