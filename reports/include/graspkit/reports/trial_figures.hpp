#pragma once
// Per-trial figures of a force study, from the raw recordings (the summary figures come from
// trials.csv, study_report.hpp):
//   forces_<trial>    index, thumb and load-cell sum with t0 (first contact), t2 (second contact)
//                     and t_u (lift-off) marked (thesis Fig. 5.8/5.9), one per pattern example
//   dfdt_patterns     dF/dt of the first finger from its contact, one example per pattern
//                     (Fig. 5.11)
//   markers_<trial>   object marker trajectories (x–y, mm) coloured by phase: before contact,
//   marker_disp_<trial>  first contact t1..t2, grip t2..t_u, lift (Fig. 5.4), one trial per first
//                     finger; positions on the object, and displacements from rest
#include <filesystem>
#include <string>
#include <vector>

#include "graspkit/analysis/results.hpp"
#include "graspkit/analysis/study.hpp"
#include "graspkit/reports/study_report.hpp"

namespace graspkit::reports {

/// Fig. 5.4 for one trial with a video (or markers.csv + leds.csv): tracks it again with the
/// default options and writes figures/markers_<trial> (positions on the object) and
/// figures/marker_disp_<trial> (each marker's displacement from rest), PNG + SVG. Empty when the
/// study has no object markers or the trial has no contact in its LEDs. Throws InputError for
/// bad input.
std::vector<ReportFigure> WriteMarkerTrajectoryFigures(const analysis::StudySpec& spec, const analysis::TrialSpec& trial,
                                                       const analysis::TrialResult& result,
                                                       const std::filesystem::path& results_dir);

/// Writes under results_dir/figures; returns them for the page (sections "Object displacement"
/// and "Contact force").
/// Trials whose recordings cannot be read are skipped (their status already says why).
std::vector<ReportFigure> WriteTrialFigures(const analysis::StudyResult& result, const std::filesystem::path& results_dir);

}  // namespace graspkit::reports

namespace graspkit::reports {
/// The figures of WriteTrialFigures plus the study report (summary figures, tables, index.html),
/// with the study, shard and trial counts as the page's inputs. What `grasp analyze`, `grasp
/// merge` and `grasp demo` call after writing the tables.
ReportSummary WriteAnalysisReport(const analysis::StudyResult& result, const std::filesystem::path& results_dir,
                                  const std::string& title = "");
/// `--no-report` into an earlier results folder: its index.html and figures go, so the page of
/// another run (its failures, its study) does not stay beside these tables.
void RemoveReport(const std::filesystem::path& results_dir);
/// `grasp report RESULTS_DIR`: with run.yaml (a `grasp analyze`/`merge` folder), the results are
/// read back (analysis::MergeShards) and WriteAnalysisReport runs, so the per-trial figures come
/// back too while the study folder run.yaml names still exists; without it, WriteStudyReport.
ReportSummary WriteReportFromResults(const std::filesystem::path& results_dir, const std::string& title = "");
}  // namespace graspkit::reports
