#pragma once
// The study report: figures (PNG + SVG) and index.html for an analysis results folder
// (`grasp report RESULTS_DIR`, and automatically at the end of `grasp analyze`).
//
// Summary figures are computed from trials.csv, whose columns FORMATS.md fixes, so the report
// also works on results produced by another tool in the same format:
//   Fig. 5.10  first-contact force mean ± SD per subject and first finger
//   Fig. 5.12  pattern occurrence (I/II/III) per subject, by first finger
//   Table 5.1  first-finger counts per subject (× speed when trials have a `speed` condition)
//   Fig. 5.3   displacement by mass and speed;  Fig. 5.5 per phase (first contact / lift-up)
//   Fig. 5.17  index:thumb travel ratio per subject;  Fig. 5.20 θ1..θ5 ranges
// Per-trial trace figures (force trajectories, dF/dt, marker paths) are added by the caller
// through ReportExtras, since they need the raw recordings.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "graspkit/reports/figure.hpp"

namespace graspkit::reports {

struct ReportFigure {
  std::string file;     ///< relative to the results folder, the .png
  std::string caption;
  std::string section;  ///< page section it belongs to
};

struct ReportExtras {
  std::string title;                                          ///< study name
  std::vector<std::pair<std::string, std::string>> inputs;    ///< shown at the top
  std::vector<ReportFigure> figures;                          ///< already written by the caller
};

struct ReportSummary {
  std::vector<std::filesystem::path> files;  ///< everything written (figures + index.html)
  std::size_t figures = 0;  ///< figures the page shows (the caller's extras included)
  std::size_t tables = 0;
  std::size_t failed_trials = 0;
  std::vector<std::string> notes;  ///< what the page leaves out and why (for stderr)
};

/// Writes RESULTS_DIR/figures/*.png|svg and RESULTS_DIR/index.html. Throws InputError if
/// RESULTS_DIR has no trials.csv.
ReportSummary WriteStudyReport(const std::filesystem::path& results_dir, const ReportExtras& extras = {});

}  // namespace graspkit::reports
