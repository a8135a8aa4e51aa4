// Bad inputs give one clear line each and never crash (issue #4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/force_events.hpp"
#include "graspkit/analysis/study_io.hpp"
#include "graspkit/models/error.hpp"
#include "synthetic_trials.hpp"

namespace graspkit::analysis {
namespace {

using synth::MakeSyntheticTrial;
using synth::SyntheticSpec;

ForceLog Base() { return MakeSyntheticTrial(42).log; }
void NoiseOnly(std::vector<double>& ch, std::uint64_t seed) {
  synth::PortableRng rng(seed);
  for (double& v : ch) v = 0.01 + 0.008 * rng.Normal();
}
std::string ErrorOf(const ForceLog& log, const ForceAnalysisOptions& o = {}) {
  try {
    AnalyzeForces(log, SyntheticSpec(), o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
bool OneLine(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

// --shard and run.yaml's shard: I/N, whole numbers, 0 <= I < N, nothing else (std::stoi read
// "1/2/3" as 1/2 and "0/1e9" as 0/1).
TEST(ParseShard, TakesWholeNumbersWithILessThanNOnly) {
  EXPECT_EQ(ParseShard("0/1"), (std::pair{0, 1}));
  EXPECT_EQ(ParseShard("3/16"), (std::pair{3, 16}));
  for (const char* bad : {"", "/", "1", "1/", "/2", "2/2", "3/2", "-1/2", "0/0", "0/-1", "1/2/3", "0/1e9",
                          " 1/2", "1/2 ", "+1/2", "1.0/2", "a/b", "0/99999999999"})
    EXPECT_FALSE(ParseShard(bad).has_value()) << "'" << bad << "'";
}

TEST(ForceBadInput, NoContactAtAll) {
  auto log = Base();
  NoiseOnly(log.index_N, 1);
  NoiseOnly(log.thumb_N, 2);
  const auto ev = AnalyzeForces(log, SyntheticSpec(), {});
  EXPECT_TRUE(OneLine(ev.failure));
  EXPECT_EQ(ev.failure.rfind("no contact: index_N never rises", 0), 0u) << ev.failure;
  EXPECT_NE(ev.failure.find("thumb_N never rises"), std::string::npos) << ev.failure;
}

TEST(ForceBadInput, OnlyOneFingerTouches) {
  auto log = Base();
  NoiseOnly(log.thumb_N, 3);
  const auto ev = AnalyzeForces(log, SyntheticSpec(), {});
  EXPECT_TRUE(OneLine(ev.failure));
  EXPECT_EQ(ev.failure.rfind("only one finger touches: index_N at ", 0), 0u) << ev.failure;
  EXPECT_EQ(ev.first_finger, "index");
  EXPECT_TRUE(ev.index.contact);
}

TEST(ForceBadInput, ObjectNeverLiftsIsANoteNotAFailure) {
  auto log = Base();
  synth::PortableRng rng(4);
  for (auto& cell : log.table_N)
    for (double& v : cell) v = 0.75 + 0.02 * rng.Normal();
  const auto ev = AnalyzeForces(log, SyntheticSpec(), {});
  EXPECT_TRUE(ev.failure.empty()) << ev.failure;
  EXPECT_FALSE(ev.t_liftoff_s);
  ASSERT_FALSE(ev.notes.empty());
  EXPECT_EQ(ev.notes.back().rfind("object never lifts: the load-cell sum falls to", 0), 0u) << ev.notes.back();
  EXPECT_FALSE(ev.pattern.empty());
}

// Dropped samples pass the rate check (1 / median spacing) but not unseen: a gap is a note with
// its line, and an event in it (or within the filter's spread) fails the trial, since the filter
// and the 20 ms rule count samples. A 50 ms hole over the onset put it 26 ms early, "ok".
ForceLog WithoutSamples(ForceLog log, double from, double to) {
  ForceLog out = log;
  out.t_s.clear();
  out.index_N.clear();
  out.thumb_N.clear();
  for (auto& c : out.table_N) c.clear();
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    if (log.t_s[i] >= from && log.t_s[i] <= to) continue;
    out.t_s.push_back(log.t_s[i]);
    out.index_N.push_back(log.index_N[i]);
    out.thumb_N.push_back(log.thumb_N[i]);
    for (std::size_t c = 0; c < log.table_N.size(); ++c) out.table_N[c].push_back(log.table_N[c][i]);
  }
  return out;
}

TEST(ForceBadInput, DroppedSamplesAreNotedAndAnEventInAGapFailsTheTrial) {
  const auto st = MakeSyntheticTrial(42);
  const double t1 = std::min(st.truth.t_index_s, st.truth.t_thumb_s);
  // Far from every event: analysed as before, with a note naming the line.
  const auto quiet = AnalyzeForces(WithoutSamples(st.log, 0.3, 0.4), SyntheticSpec(), {});
  EXPECT_TRUE(quiet.failure.empty()) << quiet.failure;
  ASSERT_FALSE(quiet.notes.empty());
  EXPECT_EQ(quiet.notes[0],
            "t_s: 21 samples missing at line 62 (0.295 to 0.405 s) of forces.csv: the filter runs across it");
  EXPECT_NEAR(quiet.index.t_s, st.truth.t_index_s, 0.005);
  // Over the first contact: the trial fails in one line naming the gap, the finger and its time.
  const auto hole = AnalyzeForces(WithoutSamples(st.log, t1 - 0.02, t1 + 0.03), SyntheticSpec(), {});
  EXPECT_TRUE(OneLine(hole.failure));
  EXPECT_EQ(hole.failure.rfind("t_s: 10 samples missing at line ", 0), 0u) << hole.failure;
  EXPECT_NE(hole.failure.find(" contact at "), std::string::npos) << hole.failure;
  EXPECT_NE(hole.failure.find("its instant cannot be measured"), std::string::npos) << hole.failure;
  // Over the lift-off: no lift-off time, and the trial says why.
  const auto lift = AnalyzeForces(
      WithoutSamples(st.log, st.truth.t_liftoff_s - 0.02, st.truth.t_liftoff_s + 0.02), SyntheticSpec(), {});
  EXPECT_FALSE(lift.t_liftoff_s);
  EXPECT_NE(lift.failure.find("the lift-off at "), std::string::npos) << lift.failure;
}

TEST(ForceBadInput, SaturatedChannel) {
  auto log = Base();
  for (double& v : log.index_N) v = std::min(v, 0.5);
  const std::string e = ErrorOf(log);
  EXPECT_TRUE(OneLine(e));
  EXPECT_NE(e.find("index_N: channel saturated:"), std::string::npos) << e;
  EXPECT_NE(e.find("stuck at its maximum 0.5 N"), std::string::npos) << e;
}

TEST(ForceBadInput, ChannelOfZeros) {
  auto log = Base();
  std::fill(log.thumb_N.begin(), log.thumb_N.end(), 0.0);
  const std::string e = ErrorOf(log);
  EXPECT_TRUE(OneLine(e));
  EXPECT_NE(e.find("thumb_N: channel is constant at 0 N over all 800 samples"), std::string::npos) << e;
  auto log2 = Base();
  std::fill(log2.table_N[1].begin(), log2.table_N[1].end(), 0.0);
  EXPECT_NE(ErrorOf(log2).find("load2_N: channel is constant"), std::string::npos);
}

TEST(ForceBadInput, CutoffAtOrAboveNyquist) {
  ForceAnalysisOptions o;
  o.lowpass_hz = 100;
  const std::string e = ErrorOf(Base(), o);
  EXPECT_TRUE(OneLine(e));
  EXPECT_NE(e.find("lowpass_hz: cut-off 100 Hz must be above 0 and below the Nyquist frequency 100 Hz"),
            std::string::npos)
      << e;
}

TEST(ForceBadInput, TooShortAndBadOptions) {
  auto log = Base();
  log.t_s.resize(10);
  log.index_N.resize(10);
  log.thumb_N.resize(10);
  EXPECT_NE(ErrorOf(log).find("record has 10 samples"), std::string::npos);
  ForceAnalysisOptions o;
  o.onset_k = -1;
  EXPECT_THROW(o.Validate(), InputError);
  o = {};
  o.band_k = 9;
  EXPECT_THROW(o.Validate(), InputError);
  EXPECT_NO_THROW(ForceAnalysisOptions{}.Validate());
}

// A study with one broken trial: that trial gets its error as status, the others go on; the CLI
// exits 1, and refuses (exit 3) to write inside the study.
TEST(ForceBadInput, BatchGoesOnPastABadTrialAndExitsOne) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(GRASPKIT_BINARY_DIR) / "test-tmp" / "bad-batch";
  fs::remove_all(dir);
  synth::WriteSyntheticStudy(dir / "study", 4, 1.0, 7);
  std::ofstream(dir / "study" / "t0002" / "forces.csv") << "t_s,index_N,thumb_N,load1_N,load2_N,load3_N\n0,1,2,3\n";
  AnalyzeOptions o;
  o.progress = 0;
  const auto r = AnalyzeStudy(dir / "study", o);
  ASSERT_EQ(r.trials.size(), 4u);
  EXPECT_EQ(r.failed(), 1u);
  EXPECT_FALSE(r.trials[2].ok());
  EXPECT_TRUE(OneLine(r.trials[2].status));
  EXPECT_NE(r.trials[2].status.find("forces.csv:2"), std::string::npos) << r.trials[2].status;
  EXPECT_TRUE(r.trials[0].ok() && r.trials[1].ok() && r.trials[3].ok());

  const std::string exe = GRASPKIT_GRASP_EXE;
  const std::string cmd = exe + " analyze " + (dir / "study").string() + " --out " + (dir / "out").string() +
                          " > " + (dir / "log.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  EXPECT_TRUE(fs::exists(dir / "out" / "trials.csv"));
  const std::string inside = exe + " analyze " + (dir / "study").string() + " --out " +
                             (dir / "study" / "results").string() + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(inside.c_str())), 3);
  EXPECT_FALSE(fs::exists(dir / "study" / "results"));
}

// A trial with no data file at all failed `grasp validate` but was "ok" in `grasp analyze`, with
// every column empty; with --no-video a trial without forces.csv was "ok" the same way.
TEST(ForceBadInput, ATrialWithNothingToAnalyseFailsAsValidateSays) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(GRASPKIT_BINARY_DIR) / "test-tmp" / "no-data";
  fs::remove_all(dir);
  synth::WriteSyntheticStudy(dir / "study", 3, 1.0, 7);
  fs::remove(dir / "study" / "t0001" / "forces.csv");
  AnalyzeOptions o;
  o.progress = 0;
  const auto r = AnalyzeStudy(dir / "study", o);
  ASSERT_EQ(r.trials.size(), 3u);
  EXPECT_EQ(r.failed(), 1u);
  EXPECT_EQ(r.trials[1].status,
            (dir / "study" / "t0001" / "trial.yaml").string() +
                ": files: trial has no data: expected forces.csv, video.* or markers.csv in " +
                (dir / "study" / "t0001").string());
  const auto problems = ValidateStudy(dir / "study");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], r.trials[1].status);
  EXPECT_TRUE(r.trials[0].ok() && r.trials[2].ok());
  // Markers but no forces, and --no-video: nothing is analysed, so nothing is "ok".
  std::ofstream(dir / "study" / "t0001" / "markers.csv") << "frame,t_s,marker,x_px,y_px,quality\n";
  o.use_video = false;
  const auto nv = AnalyzeStudy(dir / "study", o);
  ASSERT_EQ(nv.trials.size(), 3u);
  EXPECT_EQ(nv.trials[1].status,
            (dir / "study" / "t0001" / "trial.yaml").string() +
                ": files: no forces.csv, and --no-video leaves its video/markers unread: "
                "nothing to analyse");
  EXPECT_EQ(nv.failed(), 1u);
}

}  // namespace
}  // namespace graspkit::analysis

namespace graspkit::analysis {
namespace {
// A --group-by key no trial has was dropped without a word (the table then grouped by subject
// only); the default "speed" still is, for studies without it.
TEST(ForceBadInput, AGroupByKeyTheStudyLacksIsRefusedWhenGiven) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(GRASPKIT_BINARY_DIR) / "test-tmp" / "group-by";
  fs::remove_all(dir);
  synth::WriteSyntheticStudy(dir / "study", 2, 1.0, 7);
  AnalyzeOptions o;
  o.progress = 0;
  o.group_by = {"speed", "nosuchkey"};
  EXPECT_NO_THROW(AnalyzeStudy(dir / "study", o));  // not given: dropped
  o.group_by_given = true;
  try {
    AnalyzeStudy(dir / "study", o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--group-by: 'nosuchkey' is not a condition key of " +
                                         (dir / "study").string() + " (its trials have speed)");
  }
  o.group_by = {"speed"};
  EXPECT_EQ(AnalyzeStudy(dir / "study", o).group_by, (std::vector<std::string>{"speed"}));
}
}  // namespace
}  // namespace graspkit::analysis
