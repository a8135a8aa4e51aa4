// `grasp analyze STUDY --out DIR`: force events per trial (contact instants, first finger,
// first-contact force, pattern I/II/III, lift-off) and the study tables (README "Force analysis").
// Exit 1 if any trial failed (each printed on stderr, and in trials.csv `status`).
#include <CLI/CLI.hpp>
#include <charconv>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/analysis/analyze.hpp"
#include "graspkit/reports/trial_figures.hpp"

namespace graspkit::cli {
namespace {

struct AnalyzeCliOptions {
  std::string study, out;
  analysis::AnalyzeOptions lib;
  double lowpass_hz = 0;
  int lowpass_order = 0;
  std::string shard;
  bool no_report = false;
  bool no_video = false;
};

// "I/N" -> (I, N).
void setup_analyze(CLI::App& app) {
  auto o = std::make_shared<AnalyzeCliOptions>();
  auto& f = o->lib.force;
  auto* sub = app.add_subcommand("analyze", "Analyse a study: force events (contact, first finger, first-contact "
                                            "force, patterns I/II/III, lift-off), video (displacement, finger "
                                            "motion); write the tables, figures and index.html");
  sub->add_option("STUDY", o->study, "Study folder (holding study.yaml), or its study.yaml; never written to")
      ->required();
  sub->add_option("--out", o->out, "Output folder for trials.csv, first_finger_counts.csv, patterns.csv, "
                                   "first_force.csv")->required();
  sub->add_option("--jobs", o->lib.jobs, "Worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option(
         "--shard", o->shard,
         "Analyse only trials i with i % N == I (I/N, 0 <= I < N), for job arrays; join with `grasp merge`")
      ->check(CLI::Validator(
          [](std::string& s) {
            return analysis::ParseShard(s) ? std::string()
                                           : "expected I/N with 0 <= I < N (e.g. 0/4), got '" + s + "'";
          },
          "I/N"));
  sub->add_flag("--no-report", o->no_report, "Write the tables only (no figures, no index.html)");
  sub->add_flag("--no-video", o->no_video, "Ignore videos and markers.csv (force analysis only)");
  auto* group_by =
      sub->add_option("--group-by", o->lib.group_by, "Condition keys for first_finger_counts.csv")
          ->capture_default_str();
  sub->add_option("--lowpass-hz", o->lowpass_hz, "Override study.yaml forces.lowpass_hz")->check(Above(0));
  sub->add_option("--lowpass-order", o->lowpass_order, "Override study.yaml forces.lowpass_order")
      ->check(CLI::Range(1, analysis::kMaxLowpassOrder));
  sub->add_option("--baseline-s", f.baseline_s, "Longest quiet pre-contact window for the baseline")
      ->capture_default_str()
      ->check(Above(0));
  sub->add_option("--onset-k", f.onset_k, "Contact threshold in sigma of the filtered noise")
      ->capture_default_str()
      ->check(Above(0));
  sub->add_option("--band-k", f.band_k, "Noise band for back-tracking, in sigma (below --onset-k)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--onset-powers", f.onset_powers,
                  "Rise exponents p tried in the onset fit x = b + beta (t - tau)^p, best fit wins (1 to 4, "
                  "comma-separated; 0.75,1.5,2 for slow squeezes)")
      ->delimiter(',')
      ->expected(1, 4)
      ->capture_default_str()
      ->check(Within(0.5, 4.0));
  sub->add_option("--min-duration-s", f.min_duration_s, "A contact must stay above threshold this long")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--simultaneity-window-s", f.simultaneity_window_s, "'both' when contacts are this close")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--pattern-ii-max-lag-s", f.pattern_ii_max_lag_s, "Pattern II when t2 - t1 is at most this")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--pattern-settle-fraction", f.pattern_settle_fraction,
                  "Part of t1..t2 skipped before judging dF/dt")
      ->capture_default_str()
      ->check(NumberCheck(
          "NUMBER in [0, 1)", "Fraction", [](double v) { return v >= 0 && v < 1; }, "not in [0, 1)"));
  sub->add_option("--pattern-rise-k", f.pattern_rise_k, "Pattern I rise significance, in standard errors")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--pattern-min-slope-N-per-s", f.pattern_min_slope_N_per_s,
                  "Smallest mean dF/dt over the settled phase for pattern I")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--liftoff-k", f.liftoff_k, "Lift-off level above zero, in sigma of the filtered load sum")
      ->capture_default_str()
      ->check(Above(0));
  sub->callback([o, group_by] {
    o->lib.group_by_given = group_by->count() > 0;
    if (o->lowpass_hz > 0) o->lib.force.lowpass_hz = o->lowpass_hz;
    if (o->lowpass_order > 0) o->lib.force.lowpass_order = o->lowpass_order;
    if (!o->shard.empty()) std::tie(o->lib.shard_index, o->lib.shard_count) = *analysis::ParseShard(o->shard);
    o->lib.use_video = !o->no_video;
    // The one relation between two options, said in the options' names and values (the library's
    // check said "options: band_k: must be >= 0 and below onset_k").
    if (!(o->lib.force.band_k < o->lib.force.onset_k))
      throw InputError("--band-k", 0, "",
                       FormatNumber(o->lib.force.band_k) + " is not below --onset-k " +
                           FormatNumber(o->lib.force.onset_k) +
                           " (the back-tracking band lies inside the threshold)");
    analysis::CheckResultsFolder(o->out, o->study);  // at once, not after the last trial
    const analysis::StudyResult r = analysis::AnalyzeStudy(o->study, o->lib);
    analysis::WriteStudyTables(r, o->out);
    if (o->no_report)
      reports::RemoveReport(o->out);
    else
      reports::WriteAnalysisReport(r, o->out);
    std::map<std::string, int> notes;
    for (const auto& t : r.trials) {
      if (!t.ok()) std::cerr << "grasp: trial " << t.trial << ": " << t.status << "\n";
      for (const auto& n : t.notes) ++notes[n];
    }
    for (const auto& [n, count] : notes) std::cerr << "grasp: note (" << count << " trials): " << n << "\n";
    const std::size_t failed = r.failed();
    std::cout << "analyzed " << r.trials.size() << " trials of " << o->study << ": " << r.trials.size() - failed
              << " ok, " << failed << " failed; tables in " << o->out << "\n";
    if (failed > 0) SetExitCode(kExitTrialsFailed);
  });
}

}  // namespace
GRASP_COMMAND(analyze, setup_analyze);
}  // namespace graspkit::cli
