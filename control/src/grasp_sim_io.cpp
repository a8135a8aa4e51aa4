#include "graspkit/control/grasp_sim_io.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <set>

#include "graspkit/models/file_io.hpp"
#include "graspkit/models/progress.hpp"
#include "yaml_helpers.hpp"

namespace graspkit::control {
namespace {
using detail::LineOf;

bool SafeName(const std::string& n) {
  if (n.empty() || n.size() > 100 || n == "." || n == "..") return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

void AddNum(CsvWriter& w, double v) {
  if (std::isnan(v)) w.Empty();
  else w.Add(v);
}
}  // namespace

std::vector<SweepEntry> LoadSweep(const std::filesystem::path& path, const Scenario& base, const Gains& base_gains) {
  const std::string file = path.string();
  const YAML::Node doc = LoadYamlFile(path);
  const std::string format = Get<std::string>(doc, "format", file);
  if (format != "grasp-scenarios/1")
    throw InputError(file, LineOf(doc["format"]), "format", "expected 'grasp-scenarios/1', got '" + format + "'");
  const YAML::Node list = doc["scenarios"];
  if (!list || !list.IsSequence() || list.size() == 0)
    throw InputError(file, LineOf(doc), "scenarios", "expected a non-empty list of scenario overlays");
  const YAML::Node base_s = ScenarioToYaml(base), base_g = GainsToYaml(base_gains);
  std::vector<SweepEntry> out;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node e = list[k];
    SweepEntry entry;
    entry.name = "scenario" + std::to_string(k + 1);
    if (!e.IsMap()) throw InputError(file, LineOf(e), "scenarios[" + std::to_string(k) + "]", "expected a mapping");
    if (e["name"]) entry.name = e["name"].as<std::string>("");
    if (!SafeName(entry.name))
      throw InputError(file, LineOf(e), "scenarios[" + std::to_string(k) + "].name",
                       "'" + entry.name + "' must be letters, digits, '-', '_' or '.' (it names an output folder)");
    if (!seen.insert(entry.name).second)
      throw InputError(file, LineOf(e), "scenarios[" + std::to_string(k) + "].name", "duplicate name '" + entry.name + "'");
    // Overlaid nodes lose their marks, so a bad value is located in the entry itself.
    const bool has_gains = static_cast<bool>(e["gains"]);
    YAML::Node over = YAML::Clone(e);
    if (has_gains) over.remove("gains");
    auto locate = [&](const InputError& err, const std::string& prefix) {
      const std::string key = prefix + err.field();
      entry.error = InputError(file, LineOfPath(e, key, LineOf(e)), key, err.message());
    };
    try {
      entry.scenario = ScenarioFromYaml(detail::Overlay(base_s, over), file);
      entry.scenario.name = entry.name;
    } catch (const InputError& err) {
      locate(err, "");
    }
    entry.gains = base_gains;
    if (!entry.error && has_gains) {
      try {
        entry.gains = GainsFromYaml(detail::Overlay(base_g, YAML::Clone(e["gains"])), file);
      } catch (const InputError& err) {
        locate(err, "gains.");
      }
    }
    out.push_back(std::move(entry));
  }
  return out;
}

std::vector<SimResult> RunSweep(const GraspModel& model, const std::vector<SweepEntry>& entries,
                                const SimOptions& options, int jobs, bool show_progress) {
  std::vector<SimResult> results(entries.size());
  Progress progress("simulate", entries.size(), show_progress ? -1 : 0);
  auto run_one = [&](std::size_t k) {
    const SweepEntry& e = entries[k];
    if (e.error) {
      results[k].status = SimStatus::kInputError;
      results[k].scenario = e.name;
      results[k].message = e.error->what();
    } else {
      try {
        results[k] = SimulateGrasp(model, e.gains, e.scenario, options);
      } catch (const std::exception& ex) {
        results[k] = SimResult{};
        results[k].status = SimStatus::kInputError;
        results[k].scenario = e.name;
        results[k].message = ex.what();
      }
    }
    progress.Tick();
  };
  const int n = jobs > 0 ? jobs : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(n);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, entries.size(), [&](std::size_t k) { run_one(k); });
  });
  progress.Finish();
  return results;
}

const std::vector<std::string>& TimeseriesHeader() {
  static const std::vector<std::string> h = {
      "t_s",       "mode",      "x1_mm",  "x2_mm",  "tip1_mm", "tip2_mm",     "v1_mm_s",       "v2_mm_s",
      "d1_mm",     "d2_mm",     "f1_N",   "f2_N",   "f1_meas_N", "f2_meas_N", "pad1_N",        "pad2_N",
      "u1_V",      "u2_V",      "object_x_mm", "object_v_mm_s", "object_stick"};
  return h;
}

const std::vector<std::string>& MetricsHeader() {
  static const std::vector<std::string> h = {"scenario",
                                             "status",
                                             "message",
                                             "t_reached_s",
                                             "first_finger",
                                             "t_contact1_s",
                                             "t_contact2_s",
                                             "contact_lag_s",
                                             "v_contact1_mm_s",
                                             "v_contact2_mm_s",
                                             "velocity_diff_mm_s",
                                             "t_detect1_s",
                                             "t_detect2_s",
                                             "impact_peak1_N",
                                             "impact_peak2_N",
                                             "pad_peak1_N",
                                             "pad_peak2_N",
                                             "solo_peak1_N",
                                             "solo_peak2_N",
                                             "hold_mean_N",
                                             "hold_max_dev_N",
                                             "max_object_disp_mm",
                                             "final_object_disp_mm",
                                             "grip_object_disp_mm",
                                             "tipped",
                                             "t_tipped_s",
                                             "t_grip_start_s",
                                             "time_to_grip_s",
                                             "final_force1_N",
                                             "final_force2_N",
                                             "slips",
                                             "steps",
                                             "rhs_evals",
                                             "jac_evals",
                                             "error_test_failures",
                                             "nonlinear_failures",
                                             "root_evals",
                                             "events",
                                             "reinits",
                                             "wall_s",
                                             "integrator"};
  return h;
}

void WriteTimeseriesCsv(const std::filesystem::path& path, const SimResult& r) {
  CsvWriter w(TimeseriesHeader());
  for (const TimeSample& s : r.series) {
    w.Row().Add(s.t).Add(GraspModeName(s.mode));
    w.Add(s.x_mm[0]).Add(s.x_mm[1]).Add(s.tip_mm[0]).Add(s.tip_mm[1]).Add(s.v_mm_s[0]).Add(s.v_mm_s[1]);
    w.Add(s.gap_mm[0]).Add(s.gap_mm[1]).Add(s.gauge_N[0]).Add(s.gauge_N[1]).Add(s.measured_N[0]).Add(s.measured_N[1]);
    w.Add(s.pad_N[0]).Add(s.pad_N[1]).Add(s.u_V[0]).Add(s.u_V[1]).Add(s.object_x_mm).Add(s.object_v_mm_s);
    w.Add(s.sticking ? 1 : 0);
  }
  w.WriteAtomic(path);
}

void WriteEventsCsv(const std::filesystem::path& path, const SimResult& r) {
  CsvWriter w({"t_s", "event"});
  for (const SimEvent& e : r.events) w.Row().Add(e.t_s).Add(e.what);
  w.WriteAtomic(path);
}

void WriteMetricsCsv(const std::filesystem::path& path, const std::vector<SimResult>& results) {
  CsvWriter w(MetricsHeader());
  for (const SimResult& r : results) {
    const SimMetrics& m = r.metrics;
    const SolverStats& s = r.stats;
    w.Row().Add(r.scenario).Add(SimStatusName(r.status)).Add(r.message).Add(r.t_reached_s).Add(m.first_finger);
    for (double v : {m.t_contact1_s, m.t_contact2_s, m.contact_lag_s, m.v_contact1_mm_s, m.v_contact2_mm_s,
                     m.velocity_diff_mm_s, m.t_detect1_s, m.t_detect2_s, m.impact_peak1_N, m.impact_peak2_N,
                     m.pad_peak1_N, m.pad_peak2_N, m.solo_peak1_N, m.solo_peak2_N, m.hold_mean_N, m.hold_max_dev_N, m.max_object_disp_mm,
                     m.final_object_disp_mm, m.grip_object_disp_mm})
      AddNum(w, v);
    w.Add(m.tipped ? 1 : 0);
    for (double v : {m.t_tipped_s, m.t_grip_start_s, m.time_to_grip_s, m.final_force1_N, m.final_force2_N}) AddNum(w, v);
    w.Add(m.slips);
    w.Add(static_cast<long long>(s.steps)).Add(static_cast<long long>(s.rhs_evals)).Add(static_cast<long long>(s.jac_evals));
    w.Add(static_cast<long long>(s.error_test_failures)).Add(static_cast<long long>(s.nonlinear_failures));
    w.Add(static_cast<long long>(s.root_evals)).Add(static_cast<long long>(s.events)).Add(static_cast<long long>(s.reinits));
    w.Add(s.wall_s).Add(IntegratorName(r.integrator));
  }
  w.WriteAtomic(path);
}

SimulateRun RunSimulate(const SimulateRequest& req) {
  models::FingerModelFile m1, m2;
  if (!req.model.empty()) m1 = models::LoadFingerModel(req.model);
  if (!req.model2.empty()) m2 = models::LoadFingerModel(req.model2);
  const GraspModel model = MakeGraspModel(m1, req.model2.empty() ? nullptr : &m2);
  const Gains gains = req.gains.empty() ? Gains{} : LoadGains(req.gains);
  const Scenario scenario = req.scenario.empty() ? Scenario{} : LoadScenario(req.scenario);
  std::string why;
  if (!req.options.IsValid(&why)) throw InputError("simulate options", why);
  if (req.jobs < 0)
    throw InputError("simulate options", 0, "jobs",
                     "must be >= 0 (0 = all cores), got " + std::to_string(req.jobs));
  std::vector<SweepEntry> entries;
  if (req.sweep.empty()) entries.push_back({scenario.name, scenario, gains, {}});
  else entries = LoadSweep(req.sweep, scenario, gains);

  CheckOutputFolder(req.out, "--out");  // before the simulations, not after them
  {
    std::vector<std::string> names = {"metrics.csv"};
    if (req.sweep.empty()) {
      names.insert(names.end(), {"timeseries.csv", "events.csv"});
    } else {
      for (const auto& e : entries) names.push_back(e.name + "/");
      for (const auto& e : entries) {
        CheckOutputNames(req.out / e.name, {"timeseries.csv", "events.csv"}, "--out");
      }
    }
    CheckOutputNames(req.out, names, "--out");
  }
  SimulateRun run;
  run.results = RunSweep(model, entries, req.options, req.jobs, !req.sweep.empty());
  CreateOutputFolder(req.out, "--out");
  // The folder holds this run's results only: an earlier run's time series go first, at the top
  // and in each sweep entry's folder (a sweep entry that now fails kept its earlier timeseries.csv;
  // a single run after a sweep kept the sweep's folders). Only our files go; a folder left empty too.
  {
    std::error_code ec;
    RemoveOwnFiles(req.out, {"timeseries", "events"}, {".csv"});
    std::vector<std::filesystem::path> dirs;
    for (const auto& e : std::filesystem::directory_iterator(req.out, ec))
      if (e.is_directory()) dirs.push_back(e.path());
    for (const auto& d : dirs) {
      RemoveOwnFiles(d, {"timeseries", "events"}, {".csv"});
      if (std::filesystem::is_empty(d, ec)) std::filesystem::remove(d, ec);
    }
  }
  for (std::size_t k = 0; k < entries.size(); ++k) {
    run.names.push_back(entries[k].name);
    if (!run.results[k].ok()) ++run.failed;
    const std::filesystem::path dir = req.sweep.empty() ? req.out : req.out / entries[k].name;
    if (entries[k].error) continue;
    WriteTimeseriesCsv(dir / "timeseries.csv", run.results[k]);
    WriteEventsCsv(dir / "events.csv", run.results[k]);
    run.written.push_back(dir / "timeseries.csv");
    run.written.push_back(dir / "events.csv");
  }
  WriteMetricsCsv(req.out / "metrics.csv", run.results);
  run.written.push_back(req.out / "metrics.csv");
  return run;
}

}  // namespace graspkit::control
