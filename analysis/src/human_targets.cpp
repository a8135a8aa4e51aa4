#include "graspkit/analysis/human_targets.hpp"

#include <cmath>

#include "graspkit/analysis/csv.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::analysis {

double ReadHumanFirstContactForceN(const std::filesystem::path& results_dir, std::string* source) {
  const auto path = results_dir / "first_force.csv";
  if (!std::filesystem::exists(path)) {
    // Asked for and not there: the thesis's 0.16 N was used with only a line saying so. A study
    // folder is the likely mix-up (its results are elsewhere).
    const bool study = std::filesystem::exists(results_dir / "study.yaml");
    throw InputError(
        results_dir.string(), 0, "--human",
        study ? "is a study folder; give the results folder `grasp analyze` wrote from it (it holds "
                "first_force.csv)"
              : "no first_force.csv here; expected an analysis results folder (`grasp analyze --out`)");
  }
  CsvOptions o;
  o.min_rows = 0;
  o.columns = {{"subject", CsvKind::kText}, {"finger", CsvKind::kText}, {"mean_N", CsvKind::kNumber}, {"n", CsvKind::kNumber}};
  const CsvTable t = ReadCsv(path, o);
  double sum = 0, n = 0;
  for (std::size_t r = 0; r < t.rows; ++r) {
    // The tuned threshold and hold force come from these: a first-contact force is a fraction of a
    // newton (thesis: 0.16 N), so a value outside (0, 20] N is a broken table, not a target (1e300
    // became the threshold; a negative one the thesis's 0.16 N with a note blaming the folder).
    const double mean = t.numbers[2][r], count = t.numbers[3][r];
    if (t.texts[1][r] != "index" && t.texts[1][r] != "thumb")  // as `grasp analyze` writes it
      throw InputError(path.string(), CsvTable::LineOfRow(r), "finger",
                       "expected index or thumb, got '" + t.texts[1][r] + "'");
    if (!(mean > 0 && mean <= 20))
      throw InputError(path.string(), CsvTable::LineOfRow(r), "mean_N",
                       "must be in (0, 20] N for a first-contact force, got " + FormatNumber(mean));
    if (!(count >= 0 && count == std::floor(count) && count < 1e9))
      throw InputError(path.string(), CsvTable::LineOfRow(r), "n",
                       "must be a whole number of trials, got " + FormatNumber(count));
    sum += mean * count;
    n += count;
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
