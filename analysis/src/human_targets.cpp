#include "graspkit/analysis/human_targets.hpp"

#include <cmath>

#include "graspkit/analysis/csv.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::analysis {

double ReadHumanFirstContactForceN(const std::filesystem::path& results_dir, std::string* source) {
  const auto path = results_dir / "first_force.csv";
  if (!std::filesystem::exists(path)) {
    if (source) *source = "no first_force.csv in " + results_dir.string();
    return std::nan("");
  }
  CsvOptions o;
  o.min_rows = 0;
  o.columns = {{"subject", CsvKind::kText}, {"finger", CsvKind::kText}, {"mean_N", CsvKind::kNumber}, {"n", CsvKind::kNumber}};
  const CsvTable t = ReadCsv(path, o);
  double sum = 0, n = 0;
  for (std::size_t r = 0; r < t.rows; ++r) {
    sum += t.numbers[2][r] * t.numbers[3][r];
    n += t.numbers[3][r];
  }
  if (!(n > 0)) {
    if (source) *source = path.string() + " has no trials";
    return std::nan("");
  }
  if (source) *source = "human first-contact mean over " + FormatNumber(n) + " trials (" + path.string() + ")";
  return sum / n;
}

double HumanFirstContactForceN(const StudyResult& result) {
  double sum = 0, n = 0;
  for (const auto& s : PoolFirstForce(result)) {
    sum += s.mean_N * s.n;
    n += s.n;
  }
  return n > 0 ? sum / n : std::nan("");
}

}  // namespace graspkit::analysis
