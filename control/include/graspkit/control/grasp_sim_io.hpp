#pragma once
// Files of `grasp simulate`: the sweep list (scenarios.yaml), the outputs (timeseries.csv,
// events.csv, metrics.csv) and the one library call the CLI makes.
//
// scenarios.yaml (format grasp-scenarios/1): each entry overlays the base scenario (and, under
// `gains:`, the base gains) — only the keys it names change:
//   format: grasp-scenarios/1
//   scenarios:
//     - {name: centred}
//     - {name: no-sync, gains: {approach: {alpha_d: 0, alpha_v: 0}}}
//     - {name: gel, pads: {finger1: gel, finger2: gel}}
//
// Outputs under --out DIR (a sweep writes one folder per scenario name for the time series):
//   timeseries.csv  t_s,mode,x1_mm,x2_mm,tip1_mm,tip2_mm,v1_mm_s,v2_mm_s,d1_mm,d2_mm,f1_N,f2_N,
//                   f1_meas_N,f2_meas_N,pad1_N,pad2_N,u1_V,u2_V,object_x_mm,object_v_mm_s,object_stick
//   events.csv      t_s,event
//   metrics.csv     one row per scenario: scenario,status,message, the SimMetrics fields, the
//                   solver statistics (see MetricsHeader()).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "graspkit/control/grasp_sim.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit {
class CsvWriter;
}

namespace graspkit::control {

struct SweepEntry {
  std::string name;
  Scenario scenario;
  Gains gains;
  /// Set when the entry could not be read (the sweep goes on without it): the scenarios.yaml line
  /// and key path of the bad value, e.g. "s.yaml:3: object.mass_g: must be finite and > 0, got -1".
  std::optional<InputError> error;
};

/// Reads scenarios.yaml; each entry overlays `base` / `base_gains`. An entry with bad values is
/// returned with its error set (so the batch goes on); a bad file structure throws InputError.
std::vector<SweepEntry> LoadSweep(const std::filesystem::path& path, const Scenario& base, const Gains& base_gains);

/// Runs every entry (entries with an error are passed through as failed results) on up to
/// `jobs` threads (0 = all cores). Results are in entry order and independent of `jobs`.
std::vector<SimResult> RunSweep(const GraspModel& model, const std::vector<SweepEntry>& entries,
                                const SimOptions& options, int jobs, bool show_progress = true);

const std::vector<std::string>& TimeseriesHeader();
const std::vector<std::string>& MetricsHeader();
void WriteTimeseriesCsv(const std::filesystem::path& path, const SimResult& r);
void WriteEventsCsv(const std::filesystem::path& path, const SimResult& r);
void WriteMetricsCsv(const std::filesystem::path& path, const std::vector<SimResult>& results);

/// What `grasp simulate` was asked: empty paths mean the shipped defaults (which equal Gains{},
/// Scenario{} and the FingerParams defaults; control/defaults/ holds them as files).
struct SimulateRequest {
  std::filesystem::path model;    ///< finger_model.yaml for both fingers
  std::filesystem::path model2;   ///< optional finger_model.yaml for finger 2
  std::filesystem::path gains;
  std::filesystem::path scenario;
  std::filesystem::path sweep;    ///< scenarios.yaml: run a list instead of one scenario
  std::filesystem::path out = "simulate-out";
  int jobs = 0;
  SimOptions options;
};

struct SimulateRun {
  std::vector<std::string> names;  ///< scenario names in order
  std::vector<SimResult> results;
  std::vector<std::filesystem::path> written;
  int failed = 0;                  ///< runs whose status is not ok (or could not be read)
};

/// Loads the inputs, runs one scenario or the sweep, writes the CSV outputs under request.out.
/// Throws InputError for unreadable inputs; simulation failures are counted in `failed`.
SimulateRun RunSimulate(const SimulateRequest& request);

}  // namespace graspkit::control
