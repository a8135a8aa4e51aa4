#include "graspkit/reports/demo.hpp"

#include <glog/logging.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/human_targets.hpp"
#include "graspkit/control/grasp_sim_io.hpp"
#include "graspkit/control/tune_run.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/identify.hpp"
#include "graspkit/models/version.hpp"
#include "graspkit/reports/figure.hpp"
#include "graspkit/reports/grasp_figures.hpp"
#include "graspkit/reports/html.hpp"
#include "graspkit/reports/identify_figures.hpp"
#include "graspkit/reports/study_report.hpp"
#include "graspkit/reports/trial_figures.hpp"
#include "graspkit/world/servo/position_job.hpp"
#include "graspkit/world/servo/tasks.hpp"

#ifndef GRASPKIT_DEFAULT_DATA_DIR
#define GRASPKIT_DEFAULT_DATA_DIR "datasets"
#endif

namespace graspkit::reports {
namespace fs = std::filesystem;

namespace {

std::string Fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string Rel(const fs::path& p, const fs::path& base) { return fs::relative(p, base).generic_string(); }

class Timer {
 public:
  double Seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace

namespace {

const char* const kStageNames[] = {"human analysis", "identification", "tuning", "positioning", "grasp"};
const char* const kDemoTitle = "graspkit demo: human data to a tuned, positioned grasp";
// What each stage writes into --out (the folders whole). An earlier demo's go before the first
// stage (RunDemo); a stage that fails has its own partial outputs removed with it.
const std::vector<std::vector<const char*>> kStageOutputs = {
    {"analysis"}, {"finger_model.yaml", "identify"}, {"gains.yaml"}, {"positioning"}, {"grasp"}};

// A name a demo writes into --out: its page, a stage's output, or a temporary of one of them that
// a SIGKILL left (`gains.yaml.tmp.<pid>`, `.graspkit-probe.<pid>`).
bool IsDemoOutputName(const std::string& name) {
  auto digits_after = [&](const std::string& head) {
    return name.size() > head.size() && name.compare(0, head.size(), head) == 0 &&
           std::all_of(name.begin() + static_cast<std::ptrdiff_t>(head.size()), name.end(),
                       [](unsigned char c) { return std::isdigit(c); });
  };
  std::vector<std::string> names = {"index.html"};
  for (const auto& stage : kStageOutputs)
    for (const char* n : stage) names.emplace_back(n);
  for (const auto& n : names)
    if (name == n || digits_after(n + ".tmp.")) return true;
  return digits_after(".graspkit-probe.");
}

// Whether `page` is a demo's index.html (finished, stopped, or still "not finished").
bool IsDemoPage(const fs::path& page) {
  std::error_code ec;
  if (!fs::is_regular_file(page, ec) || fs::file_size(page, ec) > (std::uintmax_t{1} << 24)) return false;
  return ReadFile(page).find(std::string("<title>") + HtmlEscape(kDemoTitle) + "</title>") !=
         std::string::npos;
}

// The five stages, each appending its line to res.stages and its section to the page.
void RunStages(const DemoOptions& o, const fs::path& study, const fs::path& gripper, HtmlPage& page,
               DemoResult& res) {
  // 1. Human analysis.
  Timer t1;
  analysis::AnalyzeOptions ao;
  ao.jobs = o.jobs;
  ao.progress = o.progress ? -1 : 0;
  const analysis::StudyResult human = analysis::AnalyzeStudy(study, ao);
  const fs::path adir = o.out / "analysis";
  analysis::WriteStudyTables(human, adir);
  const ReportSummary rs = WriteAnalysisReport(human, adir);
  for (const auto& t : human.trials)
    if (!t.ok()) res.failed_trials.emplace_back(t.trial, t.status);
  const double hold = analysis::HumanFirstContactForceN(human);
  res.stages.push_back({"human analysis", std::to_string(human.trials.size() - human.failed()) + "/" +
                                              std::to_string(human.trials.size()) + " trials ok; first-contact force " +
                                              Fmt(hold) + " N",
                        t1.Seconds()});
  page.Heading("1. Human grasping analysis (thesis ch. 5)");
  page.Paragraph(res.stages.back().summary + ". Full report: analysis/index.html.");
  page.Raw("<p><a href=\"analysis/index.html\">analysis/index.html</a></p>\n");
  for (const std::string name : {"first_force", "first_finger", "patterns_index"}) {
    const fs::path png = adir / "figures" / (name + ".png");
    if (fs::exists(png)) page.Figure(Rel(png, o.out), "Human study: " + name);
  }
  page.Table(ReadCsvText(adir / "first_force.csv"), "first_force.csv");

  // 2. Identification.
  Timer t2;
  FLAGS_minloglevel = google::GLOG_FATAL;
  models::IdentifyRun ir;
  for (const char* f : {"chirp.csv", "prbs.csv", "steps.csv", "approach.csv"})
    if (fs::exists(gripper / f)) ir.logs.push_back(gripper / f);
  if (fs::exists(gripper / "validate.csv")) ir.validate.push_back(gripper / "validate.csv");
  ir.out = o.out / "finger_model.yaml";
  ir.plot_dir = o.out / "identify";
  ir.options.num_threads = 2;
  const models::IdentifyResult id = models::RunIdentify(ir);
  const auto id_figs = WriteIdentifyFigures(id, ir.plot_dir);
  res.stages.push_back({"identification", "validation fit x " + Fmt(id.validation_x_percent, 4) + " %, f " +
                                              Fmt(id.validation_f_percent, 4) + " %",
                        t2.Seconds()});
  page.Heading("2. Finger identification (thesis §6.2.3, Fig. 6.7)");
  page.Paragraph(res.stages.back().summary + "; model in finger_model.yaml.");
  TextTable est{{"parameter", "value", "std", "fitted"}, {}};
  for (const auto& e : id.estimates) est.rows.push_back({e.name, Fmt(e.value, 6), e.fitted ? Fmt(e.std, 3) : "", e.fitted ? "yes" : "fixed"});
  page.Table(est, "Estimated parameters (SI units)");
  for (const auto& f : id_figs)
    if (f.filename().string().find("validation") != std::string::npos) page.Figure(Rel(f, o.out), "Measured vs simulated: " + f.stem().string());

  // 3. Tuning.
  Timer t3;
  control::TuneRequest tr;
  tr.model = ir.out;
  tr.human = adir;
  tr.human_hold_N = hold;
  tr.human_source = "human analysis of " + study.string();
  tr.out = o.out / "gains.yaml";
  tr.set.count = o.tune_scenarios;
  tr.holdout = o.tune_scenarios;
  tr.options.max_evaluations = o.tune_budget;
  tr.options.jobs = o.jobs;
  tr.options.show_progress = o.progress;
  const control::TuneRun tune = control::RunTune(tr);
  res.stages.push_back({"tuning", "held-out cost " + Fmt(tune.holdout_start.cost) + " (hand-set) -> " +
                                      Fmt(tune.holdout_tuned.cost) + " (tuned), violations " +
                                      std::to_string(tune.holdout_start.violations) + " -> " +
                                      std::to_string(tune.holdout_tuned.violations) + "; hand-off tolerance " +
                                      Fmt(tune.result.envelope_mm) + " mm",
                        t3.Seconds()});
  page.Heading("3. Gain tuning (thesis §6.2–6.3)");
  page.Paragraph(res.stages.back().summary + ". First-contact threshold and hold " + Fmt(tune.hold_N) + " N (" +
                 tune.hold_source + "). Gains in gains.yaml.");
  const auto& g = tune.result.gains;
  page.KeyValues({{"approach kp, ki", Fmt(g.approach.pid.kp) + ", " + Fmt(g.approach.pid.ki)},
                  {"alpha_d, alpha_v", Fmt(g.approach.alpha_d) + ", " + Fmt(g.approach.alpha_v)},
                  {"hold kp, ki", Fmt(g.first_contact.pid.kp) + ", " + Fmt(g.first_contact.pid.ki)},
                  {"grip kp, ki, beta_d", Fmt(g.grip.pid.kp) + ", " + Fmt(g.grip.pid.ki) + ", " + Fmt(g.grip.beta_d)},
                  {"hand-off tolerance", Fmt(g.positioning.handoff_tolerance_mm) + " mm"}});

  // 4. Positioning.
  Timer t4;
  world::PositioningSettings ps = world::LoadPositioningSettings(tr.out.string());
  const int start = std::clamp(o.start, 1, 4);
  // The four-dot target (thesis §2.4.3): from above, the cup barely shows the orbit about it and
  // no strategy gets within the hand-off from the Table 4.3 starts (README, positioning).
  world::TaskOptions to;
  to.task = world::Task::kApproach5;
  to.target = "four_dots";
  to.index = start - 1;
  const world::PositioningResult pos = world::RunPositioning(world::MakeTask(to), ps);
  res.stages.push_back({"positioning", "four-dot target, Table 4.3 start " + std::to_string(start) + ", " + pos.method + ": " +
                                           std::to_string(pos.robot_moves) + " moves, pose error " +
                                           Fmt(pos.position_error_mm) + " mm / " + Fmt(pos.angle_error_deg) + " deg (" +
                                           pos.status + ")",
                        t4.Seconds()});
  page.Heading("4. Positioning by simplex visual servoing (thesis ch. 3–4)");
  page.Paragraph(res.stages.back().summary + ".");
  // The moves as a table (position's runs/<label>.csv layout), and the figure drawn from it with
  // the same move numbers (1..N; the figure counted from 0).
  world::WriteMoveTrace(o.out / "positioning" / "moves.csv", pos);
  if (!pos.position_error_trace_mm.empty()) {
    std::vector<double> k, e;
    for (std::size_t i = 0; i < pos.position_error_trace_mm.size(); ++i) {
      k.push_back(i < pos.moves.size() ? static_cast<double>(pos.moves[i].move) : static_cast<double>(i + 1));
      e.push_back(pos.position_error_trace_mm[i]);
    }
    Figure f("Positioning: pose error per robot move", "robot move", "position error [mm]");
    f.AddLine(k, e, "camera position error").AddHLine(g.positioning.handoff_tolerance_mm, "hand-off tolerance");
    const auto files = f.Save(o.out / "positioning" / "error_per_move");
    page.Figure(Rel(files.front(), o.out),
                "Pose error per robot move (cf. thesis Fig. 4.17/4.18); the moves: positioning/moves.csv");
  }

  // 5. The grasp from the residual offset (along the fingers' closing axis, the flange x axis),
  // limited to the tuned hand-off tolerance: a residual beyond it means the positioning did not
  // hand over, and the grasp is tried at the tolerance's edge instead.
  Timer t5;
  control::Scenario sc;
  sc.name = "demo";
  const double residual = pos.object_offset_mm.x();
  const double tol = g.positioning.handoff_tolerance_mm;
  sc.d1_mm = sc.d2_mm = 0.5 * (sc.d1_mm + sc.d2_mm);
  const double limit = std::min(tol, sc.d1_mm - 1.0);  // a finger must start outside the object
  sc.offset_mm = std::clamp(residual, -limit, limit);
  control::SimOptions so;
  const control::SimResult grasp = control::SimulateGrasp(control::MakeGraspModel(id.ToModelFile()), g, sc, so);
  const fs::path gdir = o.out / "grasp";
  control::WriteTimeseriesCsv(gdir / "timeseries.csv", grasp);
  control::WriteEventsCsv(gdir / "events.csv", grasp);  // as `simulate` writes it
  control::WriteMetricsCsv(gdir / "metrics.csv", {grasp});
  const auto gfigs = WriteGraspFigures(gdir, {"demo"}, {grasp}, g);
  const auto& m = grasp.metrics;
  res.stages.push_back({"grasp", std::string(control::SimStatusName(grasp.status)) + ": object offset " + Fmt(sc.offset_mm) +
                                     " mm (residual " + Fmt(residual) + " mm), contact lag " + Fmt(m.contact_lag_s * 1e3) +
                                     " ms, object moved " + Fmt(m.max_object_disp_mm) + " mm, grip in " +
                                     Fmt(m.time_to_grip_s) + " s" + (m.tipped ? ", TIPPED" : ""),
                        t5.Seconds()});
  page.Heading("5. Grasp simulation from the positioning's residual (thesis §6.3)");
  page.Paragraph(res.stages.back().summary + ".");
  page.Table(ReadCsvText(gdir / "metrics.csv"), "metrics.csv");
  for (const auto& f : gfigs)
    if (f.extension() == ".png") page.Figure(Rel(f, o.out), "Grasp: " + f.stem().string());

  (void)rs;
}

void StagesTable(const DemoResult& res, HtmlPage& page) {
  TextTable stages{{"stage", "result", "seconds"}, {}};
  for (const auto& s : res.stages) stages.rows.push_back({s.name, s.summary, Fmt(s.seconds, 3)});
  page.Heading("Stages");
  page.Table(stages, "Every stage, its result and its wall time");
}

}  // namespace

DemoResult RunDemo(const DemoOptions& o) {
  const Timer total;
  DemoResult res;
  const fs::path data = o.data.empty() ? fs::path(GRASPKIT_DEFAULT_DATA_DIR) : o.data;
  const fs::path study = data / "contact_force", gripper = data / "gripper";
  for (const auto& p : {study / "study.yaml", gripper / "chirp.csv"})
    if (!fs::exists(p))
      throw InputError(p.string(), "shipped sample data not found (give --data DATASETS_DIR)");
  // --out is a demo's folder: new, empty, or an earlier demo's, known by its page (a demo writes
  // it first, see below) and by holding nothing but demo outputs. The demo then removes those by
  // name, folders whole, and so must never take a user's `analysis/` or gains.yaml with them.
  const fs::path page_path = o.out / "index.html";
  {
    std::error_code ec;
    if (fs::is_directory(o.out, ec) && !fs::is_empty(o.out, ec)) {
      for (const auto& e : fs::directory_iterator(o.out, ec)) {
        const std::string name = e.path().filename().string();
        if (!IsDemoOutputName(name))
          throw InputError(
              o.out.string(), 0, "--out",
              "holds '" + name +
                  "', which a demo does not write: give a new or empty folder, or an earlier demo's");
      }
      if (!IsDemoPage(page_path))
        throw InputError(
            o.out.string(), 0, "--out",
            "holds no demo page (index.html written by grasp demo): give a new or empty folder, or "
            "an earlier demo's");
    }
  }
  CreateOutputFolder(o.out, "--out");
  res.page = page_path;
  std::error_code ec;
  // An earlier demo's outputs (and temporaries a SIGKILL left) go first, and the page says the
  // run is under way until it is replaced: a run stopped by a signal leaves no page linking
  // figures it has not redrawn, nor an earlier gains.yaml or grasp/ beside this run's.
  std::vector<fs::path> earlier;
  for (const auto& e : fs::directory_iterator(o.out, ec))
    if (e.path().filename() != "index.html") earlier.push_back(e.path());
  for (const auto& p : earlier) fs::remove_all(p, ec);
  {
    HtmlPage running(kDemoTitle);
    running.Paragraph(
        "This demo run has not finished: it is running, or it was stopped before its page was written.");
    running.Write(page_path);
  }
  HtmlPage page(kDemoTitle);
  page.KeyValues({{"data", data.string()}, {"toolkit", ToolkitId()}});
  try {
    RunStages(o, study, gripper, page, res);
  } catch (const std::exception& e) {
    // A stage that fails leaves the page of the stages before it and says where and why it stopped
    // (it left analysis/ and no index.html, or an earlier run's index.html).
    const std::size_t k = res.stages.size();
    std::string why = e.what();
    std::replace(why.begin(), why.end(), '\n', ' ');
    page.Heading(std::string("Stopped at stage ") + std::to_string(k + 1) + " (" +
                 (k < std::size(kStageNames) ? kStageNames[k] : "the page") + ")");
    page.Paragraph(why);
    StagesTable(res, page);
    page.Write(res.page);
    for (std::size_t later = k; later < kStageOutputs.size(); ++later)
      for (const char* name : kStageOutputs[later]) fs::remove_all(o.out / name, ec);
    throw;
  }
  StagesTable(res, page);
  page.Write(res.page);
  res.seconds = total.Seconds();
  return res;
}

}  // namespace graspkit::reports
