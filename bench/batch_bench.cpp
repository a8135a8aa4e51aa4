// Batch cost of `grasp analyze` (issue #11): a 500-trial generated contact_force study (5 subjects
// × 100 trials, forces at 200 Hz + 320 × 240 MJPG overhead video at 30 fps, as the shipped sample)
// analysed with --jobs 1 and --jobs 2 in one process, doing exactly what cmd_analyze.cpp does:
//   analysis::AnalyzeStudy → analysis::WriteStudyTables → reports::WriteAnalysisReport.
// Prints the wall time of each stage, the jobs-1 / jobs-2 ratio and the report's share of the
// total, and, for the report, how much of it the per-trial figures take.
// One run each (a run is tens of seconds); the study is generated once and kept in the temp
// folder for later runs (delete it to regenerate). Usage: batch_bench [trials_per_subject=100]
// [video=1].
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "graspkit/analysis/analyze.hpp"
#include "graspkit/datasets/study_generator.hpp"
#include "graspkit/reports/study_report.hpp"
#include "graspkit/reports/trial_figures.hpp"

namespace fs = std::filesystem;
using namespace graspkit;

namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  in >> l;
  return l;
}

struct Run {
  double analyze = 0, tables = 0, report = 0;
  std::size_t figures = 0, failed = 0, trials = 0;
  double total() const { return analyze + tables + report; }
};

Run AnalyzeOnce(const fs::path& study, const fs::path& out, int jobs, analysis::StudyResult* result) {
  fs::remove_all(out);
  analysis::AnalyzeOptions o;
  o.jobs = jobs;
  o.progress = 0;
  Run r;
  auto t0 = std::chrono::steady_clock::now();
  const analysis::StudyResult res = analysis::AnalyzeStudy(study, o);
  r.analyze = Seconds(t0);
  t0 = std::chrono::steady_clock::now();
  analysis::WriteStudyTables(res, out);
  r.tables = Seconds(t0);
  t0 = std::chrono::steady_clock::now();
  const reports::ReportSummary s = reports::WriteAnalysisReport(res, out);
  r.report = Seconds(t0);
  r.figures = s.figures;
  r.failed = res.failed();
  r.trials = res.trials.size();
  *result = res;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const int per_subject = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
  const bool video = argc > 2 ? std::atoi(argv[2]) != 0 : true;
  const fs::path study = fs::temp_directory_path() /
                         ("graspkit_batch_bench_" + std::to_string(5 * per_subject) + (video ? "_video" : "_novideo"));
  if (!fs::exists(study / "study.yaml")) {
    datasets::StudyGeneratorOptions g;
    g.experiment = "contact_force";
    g.subjects = 5;
    g.trials = per_subject;
    g.seed = 1;
    g.video = video;
    g.width_px = 320;
    g.height_px = 240;
    g.out = study;
    g.progress = 0;
    const auto r = datasets::GenerateStudy(g);
    std::printf("generated %zu trials (%zu frames, %.0f MB) into %s in %.1f s\n", r.trial_ids.size(), r.frames, r.bytes / 1e6,
                study.c_str(), r.seconds);
  }
  std::printf("study %s: contact_force, forces 200 Hz%s; load average %.2f at start\n", study.c_str(),
              video ? " + 320x240 MJPG video 30 fps" : ", no video", LoadAverage());
  const fs::path out = fs::temp_directory_path() / "graspkit_batch_bench_out";
  Run runs[2];
  analysis::StudyResult res;
  for (int j = 1; j <= 2; ++j) {
    const Run r = runs[j - 1] = AnalyzeOnce(study, out, j, &res);
    std::printf("--jobs %d: %zu trials (%zu failed)  analyse %7.2f s  tables %5.2f s  report %5.2f s (%zu figures)  total "
                "%7.2f s  report/total %.1f %%  (load %.2f)\n",
                j, r.trials, r.failed, r.analyze, r.tables, r.report, r.figures, r.total(), 100.0 * r.report / r.total(),
                LoadAverage());
  }
  // The report's parts, on the jobs-2 result folder: per-trial figures (they re-read the
  // recordings of the examples) vs summary figures + page.
  {
    auto t0 = std::chrono::steady_clock::now();
    reports::ReportExtras extras;
    extras.figures = reports::WriteTrialFigures(res, out);
    const double t_trial = Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    reports::WriteStudyReport(out, extras);
    const double t_summary = Seconds(t0);
    std::printf("report parts: per-trial figures %.2f s (%zu), summary figures + tables + index.html %.2f s\n", t_trial,
                extras.figures.size(), t_summary);
  }
  std::printf("ratio total jobs1/jobs2 = %.2f (analyse only %.2f); report share %.1f %% (jobs 1), %.1f %% (jobs 2)\n",
              runs[0].total() / runs[1].total(), runs[0].analyze / runs[1].analyze,
              100.0 * runs[0].report / runs[0].total(), 100.0 * runs[1].report / runs[1].total());
  fs::remove_all(out);
  return 0;
}
