#include "graspkit/world/servo/position_job.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <tbb/parallel_for.h>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/world/servo/visp_ibvs.hpp"

namespace graspkit::world {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RunRow MakeRun(const std::string& label, const TaskOptions& t, const PositioningSettings& s) {
  RunRow r;
  r.label = label;
  r.task = t;
  r.settings = s;
  return r;
}

void Execute(std::vector<RunRow>& runs) {
  tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
    RunRow& r = runs[i];
    try {
      const TaskSetup setup = MakeTask(r.task);
      r.result = RunPositioning(setup, r.settings);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
  });
}

double Mean(const std::vector<double>& v) {
  return v.empty() ? kNaN : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

PositioningSettings BaseSettings(const PositionJob& job) {
  PositioningSettings s = job.gains.empty() ? PositioningSettings{} : LoadPositioningSettings(job.gains);
  // --method over the gains file's method over the default (B, PositioningSettings).
  if (!job.method.empty()) s.method = job.method;
  if (job.max_moves > 0) s.max_moves = job.max_moves;
  s.cost = job.cost;
  return s;
}

TaskOptions BaseTask(const PositionJob& job, Task task) {
  TaskOptions t;
  t.task = task;
  t.target = job.target;
  t.camera_space = job.space.empty() ? task == Task::kGoals24 : job.space == "camera";
  t.seed = job.seed;
  return t;
}

// --- Table 3.1 ----------------------------------------------------------------------------------
void Table31(const PositionJob& job, PositionJobResult& out) {
  struct Cell {
    const char* method;
    Task task;
    const char* row;
    double it, obj;
  };
  const Cell cells[] = {
      {"GN", Task::kCenter2, "Gauss-Newton 2DOF centering", 4, 0.0003},
      {"S", Task::kCenter2, "classical Simplex 2DOF centering", 26, 0.2564},
      {"M", Task::kCenter2, "modified Simplex 2DOF centering", 16, 0.0388},
      {"GN", Task::kCenter6, "Gauss-Newton 6DOF centering", kNaN, kNaN},
      {"S", Task::kCenter6, "classical Simplex 6DOF centering", 72, 0.0832},
      {"M", Task::kCenter6, "modified Simplex 6DOF centering", 37, 0.2411},
      {"GN", Task::kPosition6, "Gauss-Newton 6DOF positioning", kNaN, kNaN},
      {"S", Task::kPosition6, "classical Simplex 6DOF positioning", 119, 2.2928},
      {"M", Task::kPosition6, "modified Simplex 6DOF positioning", 112, 2.3273},
  };
  std::vector<RunRow> runs;
  for (const Cell& c : cells) {
    PositioningSettings s = BaseSettings(job);
    s.method = c.method;
    if (s.max_moves == 0) s.max_moves = job.quick ? 80 : 250;
    runs.push_back(MakeRun(std::string("table3.1_") + TaskName(c.task) + "_" + c.method, BaseTask(job, c.task), s));
  }
  Execute(runs);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Cell& c = cells[i];
    const PositioningResult& r = runs[i].result;
    const bool conv = runs[i].error.empty() && r.controller.summary.converged();
    const std::string nc = std::isnan(c.it) ? "thesis: not converged; " : "";
    out.table.push_back({c.row, c.method, "iterations (robot moves)", c.it, static_cast<double>(r.robot_moves),
                         nc + (conv ? "ours converged" : "ours not converged: " + r.controller.message)});
    out.table.push_back({c.row, c.method, "objective function at the end", c.obj, r.final_cost,
                         "ours in px^2 (eq. 2.23) / px^2 (dots); the thesis's scale is not stated"});
    if (c.task != Task::kPosition6)
      out.table.push_back({c.row, c.method, "centroid error (px)", kNaN, r.centroid_error_px, ""});
    else
      out.table.push_back({c.row, c.method, "pose error (mm)", kNaN, r.position_error_mm, ""});
  }
  for (auto& r : runs) out.runs.push_back(std::move(r));
}

// --- Tables 4.1 / 4.2 ---------------------------------------------------------------------------
struct Stats {
  int success = 0, total = 0;
  std::vector<double> mm, deg, it, size_err, ff;
  int best = -1, worst = -1;
};

Stats Collect(const std::vector<RunRow>& runs, std::size_t begin, std::size_t end, int limit) {
  Stats s;
  for (std::size_t i = begin; i < end; ++i) {
    ++s.total;
    const RunRow& r = runs[i];
    if (!r.error.empty()) continue;
    // §4.2.5: "The operation over 50 iterations were stopped and omitted from the calculation."
    if (!r.result.controller.summary.converged() || r.result.optimizer_moves > limit) continue;
    ++s.success;
    s.mm.push_back(r.result.position_error_mm);
    s.deg.push_back(r.result.angle_error_deg);
    s.it.push_back(r.result.optimizer_moves);
    if (s.best < 0 || r.result.position_error_mm < runs[static_cast<std::size_t>(s.best)].result.position_error_mm) s.best = static_cast<int>(i);
    if (s.worst < 0 || r.result.position_error_mm > runs[static_cast<std::size_t>(s.worst)].result.position_error_mm) s.worst = static_cast<int>(i);
  }
  return s;
}

void Table41(const PositionJob& job, PositionJobResult& out) {
  const char* costs[] = {"illustrative", "ssd", "combined"};
  const char* cols[] = {"Ill", "Ssd", "Cmb"};
  // Thesis Table 4.1: best/worst/average distance (mm), angle (deg), iterations; success.
  const double th[3][9] = {{24.1, 3.4, 26, 159.7, 22.5, 9, 92.2, 13.0, 23.8},
                           {39.0, 5.5, 23, 65.9, 9.3, 31, 51.6, 7.3, 30.6},
                           {28.8, 4.1, 49, 64.5, 9.1, 25, 44.3, 6.3, 31.6}};
  const char* th_success[] = {"5/5", "5/9", "5/11"};
  const int n = job.runs > 0 ? job.runs : (job.quick ? 2 : 11);
  std::vector<RunRow> runs;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < n; ++k) {
      PositioningSettings s = BaseSettings(job);
      s.method = job.method.empty() || job.method == "Mi" ? "M" : job.method;
      s.cost = costs[c];
      if (s.max_moves == 0) s.max_moves = job.quick ? 40 : 120;
      TaskOptions t = BaseTask(job, Task::kApproach5);
      t.target = job.target.empty() ? "cup" : job.target;
      t.index = 0;
      t.near_start = true;
      t.start_jitter_rad = 0.03;
      t.seed = job.seed + static_cast<std::uint64_t>(k);
      runs.push_back(MakeRun("table4.1_" + std::string(cols[c]) + "_run" + std::to_string(k + 1), t, s));
    }
  Execute(runs);
  for (int c = 0; c < 3; ++c) {
    const Stats s = Collect(runs, static_cast<std::size_t>(c * n), static_cast<std::size_t>((c + 1) * n), 50);
    auto val = [&](int idx, auto get) { return idx < 0 ? kNaN : get(runs[static_cast<std::size_t>(idx)].result); };
    const auto mm = [](const PositioningResult& r) { return r.position_error_mm; };
    const auto dg = [](const PositioningResult& r) { return r.angle_error_deg; };
    const auto it = [](const PositioningResult& r) { return static_cast<double>(r.optimizer_moves); };
    const std::string col = cols[c];
    out.table.push_back({"best result", col, "distance error (mm)", th[c][0], val(s.best, mm), ""});
    out.table.push_back({"best result", col, "angle error (degree)", th[c][1], val(s.best, dg), ""});
    out.table.push_back({"best result", col, "number of iterations", th[c][2], val(s.best, it), ""});
    out.table.push_back({"worst result", col, "distance error (mm)", th[c][3], val(s.worst, mm), ""});
    out.table.push_back({"worst result", col, "angle error (degree)", th[c][4], val(s.worst, dg), ""});
    out.table.push_back({"worst result", col, "number of iterations", th[c][5], val(s.worst, it), ""});
    out.table.push_back({"average", col, "distance error (mm)", th[c][6], Mean(s.mm), ""});
    out.table.push_back({"average", col, "angle error (degree)", th[c][7], Mean(s.deg), ""});
    out.table.push_back({"average", col, "number of iterations", th[c][8], Mean(s.it), ""});
    out.table.push_back({"success rate", col, "converged within 50 iterations", kNaN,
                         s.total ? static_cast<double>(s.success) / s.total : kNaN,
                         std::string("thesis ") + th_success[c] + "; ours " + std::to_string(s.success) + "/" + std::to_string(s.total)});
  }
  for (auto& r : runs) out.runs.push_back(std::move(r));
}

void Table42(const PositionJob& job, PositionJobResult& out) {
  const char* methods[] = {"S", "M", "Si", "Mi"};
  const double th[4][5] = {{144, 23.9, 7.5, 0.47, 2.89}, {108, 33.3, 10.3, 0.82, 5.20}, {98, 9.6, 3.1, 0.37, 2.18}, {86, 4.0, 1.3, 0.23, 1.02}};
  const int n = job.runs > 0 ? job.runs : (job.quick ? 1 : 5);
  std::vector<RunRow> runs;
  for (int m = 0; m < 4; ++m)
    for (int k = 0; k < n; ++k) {
      PositioningSettings s = BaseSettings(job);
      s.method = methods[m];
      s.cost = job.cost.empty() ? "illustrative" : job.cost;  // §4.3.1 uses eq. 4.1
      if (s.max_moves == 0) s.max_moves = job.quick ? 40 : 200;
      TaskOptions t = BaseTask(job, Task::kApproach5);
      t.target = job.target.empty() ? "cup" : job.target;
      t.index = 0;
      t.near_start = true;
      t.start_jitter_rad = n > 1 ? 0.03 : 0.0;
      t.seed = job.seed + static_cast<std::uint64_t>(k);
      runs.push_back(MakeRun("table4.2_" + std::string(methods[m]) + "_run" + std::to_string(k + 1), t, s));
    }
  Execute(runs);
  for (int m = 0; m < 4; ++m) {
    std::vector<double> it, mm, dg, sz, ff;
    for (int k = 0; k < n; ++k) {
      const RunRow& r = runs[static_cast<std::size_t>(m * n + k)];
      if (!r.error.empty()) continue;
      it.push_back(r.result.robot_moves);
      mm.push_back(r.result.position_error_mm);
      dg.push_back(r.result.angle_error_deg);
      // The final image's size error (%) and form factor, from the last move's features.
      sz.push_back(r.result.final_size_error_percent);
      ff.push_back(r.result.final_form_factor);
    }
    const std::string col = methods[m];
    out.table.push_back({"Table 4.2", col, "number of iterations (robot moves)", th[m][0], Mean(it), "ours: all moves incl. centering steps"});
    out.table.push_back({"Table 4.2", col, "distance error (mm)", th[m][1], Mean(mm), ""});
    out.table.push_back({"Table 4.2", col, "angle error (degree)", th[m][2], Mean(dg), ""});
    out.table.push_back({"Table 4.2", col, "image size error (%)", th[m][3], Mean(sz), ""});
    out.table.push_back({"Table 4.2", col, "form factor", th[m][4], Mean(ff), "ours: l_long/l_short of the final image"});
  }
  for (auto& r : runs) out.runs.push_back(std::move(r));
}

/// §4.3.2's 24-goal test (Fig. 4.13/4.14) in both variable spaces: the thesis's Mi (SSD against
/// rotated references), the strategy that meets the Table 4.3 target (B, here on the moments
/// cost) and NLopt's Nelder–Mead on the same moments cost, with the same 150-move budget (the
/// thesis's 50 iterations); --method adds another. Success as the thesis's figures suggest:
/// within 10 mm and 2 deg (optical-axis angle; the roll is free); also counted: within the issue's
/// 2 mm and 0.5 deg.
void Goals24(const PositionJob& job, PositionJobResult& out) {
  std::vector<std::string> methods = {"Mi", "B", "NLopt"};
  if (!job.method.empty() && std::find(methods.begin(), methods.end(), job.method) == methods.end()) methods.push_back(job.method);
  std::vector<RunRow> runs;
  for (int space = 0; space < 2; ++space)
    for (const std::string& m : methods)
      for (int g = 0; g < 24; ++g) {
        if (job.quick && g % 6 != 0) continue;
        PositioningSettings s = BaseSettings(job);
        s.method = m;
        TaskOptions t = BaseTask(job, Task::kGoals24);
        t.camera_space = space == 0;
        t.index = g;
        runs.push_back(MakeRun(std::string("goals24_") + (space == 0 ? "camera" : "joints") + "_" + m + "_goal" + std::to_string(g + 1), t, s));
      }
  Execute(runs);
  for (int space = 0; space < 2; ++space)
    for (const std::string& m : methods) {
      int ok = 0, fine = 0, total = 0;
      std::vector<double> mm, dg, moves;
      for (const RunRow& r : runs) {
        if (r.task.camera_space != (space == 0) || r.settings.method != m) continue;
        ++total;
        if (!r.error.empty()) continue;
        if (r.result.success) ++ok;
        if (r.result.position_error_mm <= 2.0 && r.result.angle_error_deg <= 0.5) ++fine;
        mm.push_back(r.result.position_error_mm);
        dg.push_back(r.result.angle_error_deg);
        moves.push_back(r.result.robot_moves);
      }
      const std::string col = std::string(space == 0 ? "Cartesian space (Fig. 4.13)" : "joint space (Fig. 4.14)") + " " + m;
      const std::string of = "of " + std::to_string(total);
      out.table.push_back({"24 goals", col, "goals reached (<= 10 mm, <= 2 deg)", kNaN, static_cast<double>(ok),
                           of + "; the thesis gives figures, no count; issue target >= 23 of 24"});
      out.table.push_back({"24 goals", col, "goals reached (<= 2 mm, <= 0.5 deg)", kNaN, static_cast<double>(fine), of});
      out.table.push_back({"24 goals", col, "mean robot moves", kNaN, Mean(moves), "budget 150 (the thesis: 50 iterations)"});
      out.table.push_back({"24 goals", col, "mean position error (mm)", kNaN, Mean(mm), ""});
      out.table.push_back({"24 goals", col, "mean axis angle error (degree)", kNaN, Mean(dg), ""});
    }
  for (auto& r : runs) out.runs.push_back(std::move(r));
}

// --- Table 4.3 starts: the target ----------------------------------------------------
/// First move after which the camera is within (mm, deg) of the goal; -1 when never.
int FirstWithin(const PositioningResult& r, double mm, double deg) {
  for (std::size_t k = 0; k < r.position_error_trace_mm.size() && k < r.angle_error_trace_deg.size(); ++k)
    if (r.position_error_trace_mm[k] <= mm && r.angle_error_trace_deg[k] <= deg) return static_cast<int>(k) + 1;
  return -1;
}

/// The 5-DOF approach from each Table 4.3 start on the four-dot target and on the thesis's own
/// object, the 12 cm screw (§4.5; --target picks one), with our strategies, NLopt's Nelder–Mead
/// on the same cost and budget, and ViSP's calibrated IBVS (four-dot target only: it needs point
/// features with known depths), against the target (<= 2 mm and <= 0.5 deg within 40
/// robot moves) and the thesis's best (Mi: 86 iterations, 4.0 mm, 1.3 deg).
void Table43(const PositionJob& job, PositionJobResult& out) {
  // Every strategy of the comparison (plus --method when it is another one).
  std::vector<std::string> methods = {"B", "MB", "Mi", "GN", "NLopt", "IBVS"};
  if (!job.method.empty() && std::find(methods.begin(), methods.end(), job.method) == methods.end()) methods.push_back(job.method);
  const std::vector<std::string> targets = job.target.empty() ? std::vector<std::string>{"four_dots", "screw"}
                                                              : std::vector<std::string>{job.target};
  std::vector<RunRow> runs;
  for (const std::string& target : targets)
    for (const std::string& m : methods)
      for (int i = 0; i < 4; ++i) {
        if (job.quick && i % 2 == 1) continue;
        if (m == "IBVS" && target != "four_dots") continue;
        PositioningSettings s = BaseSettings(job);
        s.method = m;
        if (s.max_moves == 0) s.max_moves = 150;
        TaskOptions t = BaseTask(job, Task::kApproach5);
        t.target = target;
        t.index = i;
        runs.push_back(MakeRun("table4.3_" + (targets.size() > 1 ? target + "_" : "") + m + "_start" + std::to_string(i + 1), t, s));
      }
  Execute(runs);
  for (const RunRow& r : runs) {
    const std::string row = "start " + std::to_string(r.task.index + 1);
    const std::string col = r.settings.method + " (" + (r.task.target.empty() ? "default" : r.task.target) + ")";
    if (!r.error.empty()) {
      out.table.push_back({row, col, "error", kNaN, kNaN, r.error});
      continue;
    }
    const PositioningResult& p = r.result;
    const int first = FirstWithin(p, 2.0, 0.5);
    const std::size_t at40 = std::min<std::size_t>(40, p.position_error_trace_mm.size());
    out.table.push_back({row, col, "robot moves to <= 2 mm and <= 0.5 deg", 86, first < 0 ? kNaN : first,
                         first < 0 ? "never reached" : (first <= 40 ? "target met" : "reached after 40 moves")});
    out.table.push_back({row, col, "position error after 40 moves (mm)", 4.0,
                         at40 > 0 ? p.position_error_trace_mm[at40 - 1] : p.position_error_mm, "thesis: Mi after 86 iterations"});
    out.table.push_back({row, col, "angle error after 40 moves (degree)", 1.3,
                         at40 > 0 ? p.angle_error_trace_deg[at40 - 1] : p.angle_error_deg, ""});
    out.table.push_back({row, col, "final position error (mm)", kNaN, p.position_error_mm, std::to_string(p.robot_moves) + " moves"});
    out.table.push_back({row, col, "final angle error (degree)", kNaN, p.angle_error_deg, ""});
  }
  // Per strategy and target: from how many starts the target is met.
  std::vector<std::string> cols;
  for (const RunRow& r : runs) {
    const std::string col = r.settings.method + " (" + r.task.target + ")";
    if (std::find(cols.begin(), cols.end(), col) != cols.end()) continue;
    cols.push_back(col);
    int met = 0, total = 0;
    for (const RunRow& o : runs) {
      if (o.settings.method + " (" + o.task.target + ")" != col) continue;
      ++total;
      const int first = o.error.empty() ? FirstWithin(o.result, 2.0, 0.5) : -1;
      if (first > 0 && first <= 40) ++met;
    }
    out.table.push_back({"all starts", col, "starts meeting <= 2 mm and <= 0.5 deg within 40 moves", kNaN, static_cast<double>(met),
                         "of " + std::to_string(total)});
  }
  for (auto& r : runs) out.runs.push_back(std::move(r));
}

void WriteAll(const PositionJob& job, PositionJobResult& out) {
  // The folder holds this job's results only: an earlier job's traces and experiment tables go
  // first (a --start 1 job, then a --start 2 job, left runs/…_start1.csv beside the second's
  // summary.csv).
  RemoveFilesWithExtensions(job.out / "runs", {".csv"});
  std::error_code ec;
  for (const auto& name : PositionExperimentNames())
    if (name != job.experiment) std::filesystem::remove(job.out / (name + ".csv"), ec);
  CsvWriter summary({"label", "task", "method", "cost", "target", "space", "start", "status", "success",
                     "position_error_mm", "angle_error_deg", "centroid_error_px", "robot_moves", "optimizer_moves",
                     "servo_moves", "iterations", "restarts", "start_cost", "final_cost", "limit_violations",
                     "handoff_move", "object_dx_mm", "object_dy_mm", "object_dz_mm"});
  for (const RunRow& r : out.runs) {
    summary.Row().Add(r.label).Add(TaskName(r.task.task)).Add(r.settings.method);
    // The cost and target the run used, defaults resolved ("default" when the run could not start).
    const bool ran = r.error.empty();
    summary.Add(ran ? r.result.cost : (r.settings.cost.empty() ? "default" : r.settings.cost))
        .Add(ran ? r.result.target : (r.task.target.empty() ? "default" : r.task.target));
    summary.Add(r.task.camera_space ? "camera" : "joints").Add(r.task.index + 1);
    if (!r.error.empty()) {
      summary.Add(r.error).Add(0);
      for (int k = 0; k < 15; ++k) summary.Empty();
      continue;
    }
    const PositioningResult& p = r.result;
    summary.Add(p.status).Add(p.success ? 1 : 0).Add(p.position_error_mm).Add(p.angle_error_deg).Add(p.centroid_error_px);
    summary.Add(p.robot_moves).Add(p.optimizer_moves).Add(p.servo_moves).Add(p.iterations).Add(p.restarts);
    summary.Add(p.start_cost).Add(p.final_cost).Add(p.limit_violations).Add(p.handoff_move);
    summary.Add(p.object_offset_mm.x()).Add(p.object_offset_mm.y()).Add(p.object_offset_mm.z());
    const auto path = job.out / "runs" / (r.label + ".csv");
    WriteMoveTrace(path, p);
    out.files.push_back(path);
  }
  summary.WriteAtomic(job.out / "summary.csv");
  out.files.push_back(job.out / "summary.csv");
  if (!job.experiment.empty()) {
    CsvWriter t({"experiment", "row", "column", "metric", "thesis", "ours", "note"});
    for (const ExperimentRow& e : out.table) {
      t.Row().Add(job.experiment).Add(e.row).Add(e.column).Add(e.metric);
      if (std::isnan(e.thesis)) t.Empty(); else t.Add(e.thesis);
      if (std::isnan(e.ours)) t.Empty(); else t.Add(e.ours);
      t.Add(e.note);
    }
    const auto path = job.out / (job.experiment + ".csv");
    t.WriteAtomic(path);
    out.files.push_back(path);
  }
}

// The one list of experiments, in the thesis's order.
using ExperimentRun = void (*)(const PositionJob&, PositionJobResult&);
const std::vector<std::pair<std::string, ExperimentRun>>& Experiments() {
  static const std::vector<std::pair<std::string, ExperimentRun>> all = {{"table3.1", Table31},
                                                                         {"table4.1", Table41},
                                                                         {"table4.2", Table42},
                                                                         {"table4.3", Table43},
                                                                         {"goals24", Goals24}};
  return all;
}

}  // namespace

const NameList& PositionExperimentNames() {
  static const NameList names = NamesOf(Experiments(), [](const auto& e) { return e.first; });
  return names;
}

const NameList& PositionMethodNames() {
  static const NameList names = [] {
    NameList v = control::StrategyNames();
    v.push_back("NLopt");
    v.push_back("IBVS");
    return v;
  }();
  return names;
}

const NameList& PositionSpaceNames() {
  static const NameList names = {"joints", "camera"};
  return names;
}

void WriteMoveTrace(const std::filesystem::path& path, const PositioningResult& p) {
  CsvWriter trace({"move", "kind", "cost", "position_error_mm", "angle_error_deg", "q1_rad", "q2_rad",
                   "q3_rad", "q4_rad", "q5_rad", "q6_rad"});
  for (std::size_t k = 0; k < p.moves.size(); ++k) {
    const auto& m = p.moves[k];
    trace.Row().Add(m.move).Add(m.kind).Add(m.cost);
    trace.Add(k < p.position_error_trace_mm.size() ? p.position_error_trace_mm[k] : kNaN);
    trace.Add(k < p.angle_error_trace_deg.size() ? p.angle_error_trace_deg[k] : kNaN);
    for (int j = 0; j < 6; ++j) trace.Add(m.joints[j]);
  }
  trace.WriteAtomic(path);
}

PositionJobResult RunPositionJob(const PositionJob& job) {
  if (job.out.empty()) throw InputError("position", 0, "--out", "an output folder is required");
  if (!job.space.empty() && !IsOneOf(PositionSpaceNames(), job.space))
    throw InputError(
        "position", 0, "space",
        "expected " + JoinNames(PositionSpaceNames(), ", ", " or ") + ", got '" + job.space + "'");
  if (!job.method.empty() && !IsOneOf(PositionMethodNames(), job.method))
    throw InputError(
        "position", 0, "method",
        "unknown method '" + job.method + "' (expected " + JoinNames(PositionMethodNames()) + ")");
  if (!job.cost.empty()) control::ParseCostKind(job.cost);
  if (!job.target.empty()) {
    try {
      ParseTargetKind(job.target);
    } catch (const std::invalid_argument& e) {
      throw InputError("position", 0, "target", e.what());
    }
  }
  // Options that the chosen run would not use are refused rather than ignored: an experiment
  // fixes its starts (Table 4.3's four, or the 24 goals), and only table4.1/table4.2 repeat runs.
  if (!job.experiment.empty() && !job.starts.empty())
    throw InputError("position", 0, "start",
                     "applies to --task runs; experiment " + job.experiment + " runs its own starts");
  if (job.runs > 0 && job.experiment != "table4.1" && job.experiment != "table4.2")
    throw InputError("position", 0, "runs",
                     "repeats the runs of experiment table4.1 or table4.2 only" +
                         (job.experiment.empty() ? std::string(" (a --task runs each start once)")
                                                 : ", not " + job.experiment));
  // A task's own cost (the dots of position6, the centering of center2/center6) on another task
  // would fail every run ("0/1 runs succeeded"); RunPositioningWith says the same per run.
  if (!job.cost.empty() && job.experiment.empty() && !job.task.empty())
    CheckCostFitsTask(job.cost, ParseTask(job.task));
  // ViSP's IBVS needs the four dots' points (it failed every other run, "0/1 runs succeeded").
  if (job.method == "IBVS" && job.experiment.empty() && !job.task.empty()) {
    const Task task = ParseTask(job.task);
    CheckIbvsFits(task, job.target.empty() ? DefaultTarget(task) : ParseTargetKind(job.target),
                  job.target.empty());
  }
  CheckOutputFolder(job.out, "--out");  // before the runs, not after them
  PositionJobResult out;
  if (!job.experiment.empty()) {
    const auto& all = Experiments();
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const auto& e) { return e.first == job.experiment; });
    if (it == all.end())
      throw InputError("position", 0, "experiment",
                       "unknown experiment '" + job.experiment + "' (expected " +
                           JoinNames(PositionExperimentNames()) + ")");
    it->second(job, out);
  } else {
    const Task task = ParseTask(job.task);
    const int count = task == Task::kGoals24 ? 24 : (task == Task::kApproach5 || task == Task::kPosition6 ? 4 : 1);
    std::vector<int> starts = job.starts;
    if (starts.empty())
      for (int i = 1; i <= count; ++i) starts.push_back(i);
    std::vector<RunRow> runs;
    for (int s : starts) {
      const int last = task == Task::kGoals24 ? 24 : 4;
      if (s < 1 || s > last)
        throw InputError("position", 0, "start",
                         "start " + std::to_string(s) + " is not in 1.." + std::to_string(last) +
                             " for task " + TaskName(task) +
                             (task == Task::kGoals24 ? " (its goals)" : " (Table 4.3's starts)"));
      TaskOptions t = BaseTask(job, task);
      t.index = s - 1;
      const PositioningSettings st = BaseSettings(job);
      runs.push_back(MakeRun(TaskName(task) + "_" + st.method + "_start" + std::to_string(s), t, st));
    }
    Execute(runs);
    out.runs = std::move(runs);
  }
  for (const RunRow& r : out.runs)
    if (!r.error.empty() || !r.result.success) ++out.failed;
  WriteAll(job, out);
  return out;
}

}  // namespace graspkit::world
