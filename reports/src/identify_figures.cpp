#include "graspkit/reports/identify_figures.hpp"

#include <cstdio>

#include "graspkit/reports/figure.hpp"

namespace graspkit::reports {
namespace {

void Plot(const models::LogFit& lf, const std::filesystem::path& dir, const std::string& suffix,
          std::vector<std::filesystem::path>* out) {
  const std::string stem = std::filesystem::path(lf.name).stem().string() + suffix;
  std::vector<double> x, xs;
  for (std::size_t k = 0; k < lf.x_m.size(); ++k) {
    x.push_back(lf.x_m[k] * 1e3);
    xs.push_back(lf.x_sim_m[k] * 1e3);
  }
  char title[160];
  std::snprintf(title, sizeof title, "%s: position, fit %.2f %%", stem.c_str(), lf.x_percent);
  Figure fx(title, "time [s]", "carriage position x [mm]");
  fx.AddLine(lf.t_s, x, "measured").AddLine(lf.t_s, xs, "simulated", -1, LineStyle::kDashed);
  out->push_back(fx.Save(dir / (stem + "_x")).front());
  if (!lf.f_N.empty()) {
    std::snprintf(title, sizeof title, "%s: gauge force, fit %.2f %%", stem.c_str(), lf.f_percent);
    Figure ff(title, "time [s]", "finger force f [N]");
    ff.AddLine(lf.t_s, lf.f_N, "measured").AddLine(lf.t_s, lf.f_sim_N, "simulated", -1, LineStyle::kDashed);
    out->push_back(ff.Save(dir / (stem + "_f")).front());
  }
}

}  // namespace

std::vector<std::filesystem::path> WriteIdentifyFigures(const models::IdentifyResult& r, const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const auto& lf : r.fitting) Plot(lf, dir, "_fit", &out);
  for (const auto& lf : r.validation) Plot(lf, dir, "_validation", &out);
  return out;
}

}  // namespace graspkit::reports
