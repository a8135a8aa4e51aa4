#include "graspkit/reports/grasp_figures.hpp"

#include "graspkit/models/file_io.hpp"

#include <cmath>

#include "graspkit/control/gains.hpp"
#include "graspkit/reports/figure.hpp"

namespace graspkit::reports {
namespace {
using control::SimResult;
using control::TimeSample;

template <class F>
std::vector<double> Column(const SimResult& r, F f) {
  std::vector<double> v;
  v.reserve(r.series.size());
  for (const TimeSample& s : r.series) v.push_back(f(s));
  return v;
}
}  // namespace

std::vector<std::filesystem::path> WriteGraspFigures(const std::filesystem::path& out,
                                                     const std::vector<std::string>& names,
                                                     const std::vector<SimResult>& results,
                                                     const control::Gains& gains) {
  std::vector<std::filesystem::path> files;
  auto save = [&](const Figure& fig, const std::string& stem) {
    if (fig.empty()) return;
    for (auto& p : fig.Save(out / stem)) files.push_back(p);
  };
  const bool single = results.size() == 1;
  Figure pos("Fingertip and object positions (cf. Fig. 6.8a / 6.9a)", "time [s]", "position [mm]");
  Figure vel("Fingertip closing velocities (cf. Fig. 6.8b)", "time [s]", "velocity [mm/s]");
  Figure force("Strain-gauge contact forces (cf. Fig. 6.3 / 6.9b)", "time [s]", "force [N]");
  int color = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const SimResult& r = results[k];
    if (r.series.empty()) continue;
    const auto t = Column(r, [](const TimeSample& s) { return s.t; });
    const std::string tag = single ? "" : names[k] + " ";
    const int c1 = single ? 0 : color, c2 = single ? 1 : color;
    const auto style2 = single ? LineStyle::kSolid : LineStyle::kDashed;
    pos.AddLine(t, Column(r, [](const TimeSample& s) { return s.tip_mm[0]; }), tag + "finger 1", c1);
    pos.AddLine(t, Column(r, [](const TimeSample& s) { return s.tip_mm[1]; }), tag + "finger 2", c2, style2);
    if (single) pos.AddLine(t, Column(r, [](const TimeSample& s) { return s.object_x_mm; }), "object centre", 2);
    vel.AddLine(t, Column(r, [](const TimeSample& s) { return s.v_mm_s[0]; }), tag + "finger 1", c1);
    vel.AddLine(t, Column(r, [](const TimeSample& s) { return s.v_mm_s[1]; }), tag + "finger 2", c2, style2);
    force.AddLine(t, Column(r, [](const TimeSample& s) { return s.gauge_N[0]; }), tag + "finger 1", c1);
    force.AddLine(t, Column(r, [](const TimeSample& s) { return s.gauge_N[1]; }), tag + "finger 2", c2, style2);
    if (single) {
      for (int i = 0; i < 2; ++i) {
        const double tc = i == 0 ? r.metrics.t_contact1_s : r.metrics.t_contact2_s;
        if (!std::isnan(tc)) force.AddVLine(tc, "contact " + std::to_string(i + 1), i);
      }
    }
    color = (color + 1) % PaletteSize();
  }
  force.AddHLine(gains.first_contact.hold_N, "hold", 3).AddHLine(gains.grip.target_N, "grip target", 4);
  save(pos, "positions");
  save(vel, "velocities");
  save(force, "forces");

  Figure obj("Object displacement on the table (cf. Fig. 6.9)", "time [s]", "object x [mm]");
  for (std::size_t k = 0; k < results.size(); ++k)
    if (!results[k].series.empty())
      obj.AddLine(Column(results[k], [](const TimeSample& s) { return s.t; }),
                  Column(results[k], [](const TimeSample& s) { return s.object_x_mm; }), names[k]);
  save(obj, "object");

  if (!single) {
    // Fig. 6.4: impact peaks per scenario and finger.
    std::vector<std::string> cats;
    std::vector<std::vector<double>> vals(2);
    for (std::size_t k = 0; k < results.size(); ++k) {
      if (!results[k].ok()) continue;
      cats.push_back(names[k]);
      const double p1 = results[k].metrics.impact_peak1_N, p2 = results[k].metrics.impact_peak2_N;
      vals[0].push_back(std::isnan(p1) ? 0.0 : p1);
      vals[1].push_back(std::isnan(p2) ? 0.0 : p2);
    }
    if (!cats.empty()) {
      Figure bars("Impact-force peak after first contact (cf. Fig. 6.4)", "scenario", "peak gauge force [N]");
      bars.SetBars(cats, {"finger 1", "finger 2"}, vals);
      save(bars, "impact_peaks");
    }
  }
  return files;
}

control::SimulateRun SimulateWithFigures(const control::SimulateRequest& request, bool figures) {
  control::SimulateRun run = control::RunSimulate(request);
  // An earlier run's figures go too (with --no-figures they stayed beside the new CSV files).
  RemoveOwnFiles(request.out, {"positions", "velocities", "forces", "object", "impact_peaks"},
                 {".png", ".svg"});
  if (figures) {
    const control::Gains gains = request.gains.empty() ? control::Gains{} : control::LoadGains(request.gains);
    for (auto& f : WriteGraspFigures(request.out, run.names, run.results, gains)) run.written.push_back(f);
  }
  return run;
}

}  // namespace graspkit::reports
