// `grasp analyze` options: out-of-range values are usage errors naming the option, and the onset
// fit's exponents reach the analysis.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_grasp.hpp"
#include "usage_errors.hpp"

namespace {

using graspkit::test::RunGrasp;
using graspkit::test::Slurp;
namespace fs = std::filesystem;

std::string ShippedStudy() {
  std::string s = "'";
  s.append(GRASPKIT_SOURCE_DIR).append("/datasets/contact_force'");
  return s;
}

TEST(AnalyzeCli, OptionValuesOutOfRangeAreUsageErrorsNamingTheOption) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_analyze_options";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string study = ShippedStudy();
  std::string before = "analyze ";
  before.append(study).append(" --no-video --no-report");
  graspkit::test::ExpectUsageErrors(
      before,
      {
          {"--onset-k 0", "--onset-k: Value 0 is not above 0"},
          {"--onset-powers 0.2", "--onset-powers: Value 0.2 not in [0.5, 4]"},
          {"--onset-powers 0.75,x", "--onset-powers: Value x is not a number"},
          {"--onset-powers nan", "--onset-powers: Value nan is not a finite number"},
          {"--onset-powers 1,1.5,2,3,4", "--onset-powers: At Most 4 required but received 5"},
      },
      "--out out", dir.string());
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

// Column `name` of trials.csv, row by row (no quoted cells in these columns).
std::vector<std::string> Column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::istringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::size_t col = header.size();
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) col = i;
  std::vector<std::string> values;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::string cell;
    for (std::size_t i = 0; i <= col && std::getline(r, cell, ','); ++i) {
    }
    values.push_back(cell);
  }
  return values;
}

// The shipped contacts pick exponent 0.75 or 1.5 (never 2: the same onsets with it), so giving
// the defaults changes nothing and giving 3 alone moves every onset.
TEST(AnalyzeCli, OnsetPowersReachTheOnsetFit) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_analyze_powers";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string study = ShippedStudy();
  int rc = -1;
  for (const auto& [args, out] :
       std::vector<std::pair<std::string, std::string>>{{"", "plain"},
                                                        {"--onset-powers 0.75,1.5", "given"},
                                                        {"--onset-powers 0.75,1.5,2", "two"},
                                                        {"--onset-powers 3", "three"}}) {
    std::string cmd = "analyze ";
    cmd.append(study).append(" --no-video --no-report --jobs 2 ").append(args).append(" --out ").append(out);
    const std::string said = RunGrasp(cmd, &rc, dir.string());
    ASSERT_EQ(rc, 0) << args << ": " << said;
  }
  const auto plain = Column(Slurp(dir / "plain" / "trials.csv"), "t_contact_index_s");
  ASSERT_EQ(plain.size(), 40u);
  EXPECT_EQ(Column(Slurp(dir / "given" / "trials.csv"), "t_contact_index_s"), plain);
  EXPECT_EQ(Column(Slurp(dir / "two" / "trials.csv"), "t_contact_index_s"), plain);
  const auto three = Column(Slurp(dir / "three" / "trials.csv"), "t_contact_index_s");
  ASSERT_EQ(three.size(), 40u);
  int moved = 0;
  for (std::size_t i = 0; i < 40; ++i) moved += std::abs(std::stod(three[i]) - std::stod(plain[i])) > 1e-4;
  EXPECT_GE(moved, 30) << "--onset-powers 3 moved only " << moved << " of 40 index onsets";
  std::filesystem::remove_all(dir);
}

// Copies trials of a shipped study (with its study.yaml) into `to`.
void CopyTrials(const std::string& study, const std::vector<std::string>& trials, const fs::path& to) {
  const fs::path from = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / study;
  fs::create_directories(to);
  fs::copy_file(from / "study.yaml", to / "study.yaml");
  for (const auto& t : trials) fs::copy(from / t, to / t, fs::copy_options::recursive);
}

// A trial whose trial.yaml (or a file it names) cannot be read fails alone, with its one-line
// error as its status; the batch goes on and exits 1. Such a trial stopped `analyze` and `track`
// with exit 3 and no tables at all.
TEST(AnalyzeCli, ABadTrialYamlFailsItsTrialNotTheBatch) {
  const auto dir = fs::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_analyze_bad_trial";
  fs::remove_all(dir);
  CopyTrials("contact_force", {"S1-01", "S1-02", "S2-01"}, dir / "cf");
  { std::ofstream(dir / "cf" / "S1-01" / "trial.yaml", std::ios::app) << "subject: S9\n"; }
  fs::remove(dir / "cf" / "S2-01" / "forces.csv");
  fs::create_directory(dir / "cf" / "S2-01" / "forces.csv");
  int rc = -1;
  const std::string said = RunGrasp("analyze cf --no-report --out r", &rc, dir.string());
  EXPECT_EQ(rc, 1) << said;
  EXPECT_NE(said.find("grasp: trial S1-01: cf/S1-01/trial.yaml:4:1: subject: duplicate key (also line 2)\n"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("grasp: trial S2-01: cf/S2-01/forces.csv: is a folder, not a data file\n"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("3 trials of cf: 1 ok, 2 failed"), std::string::npos) << said;
  const std::string trials = Slurp(dir / "r" / "trials.csv");
  EXPECT_NE(trials.find("\nS1-01,,,cf/S1-01/trial.yaml:4:1: subject: duplicate key (also line 2),"),
            std::string::npos)
      << trials;
  EXPECT_NE(trials.find("\nS1-02,S1,index,ok,"), std::string::npos) << trials;

  CopyTrials("displacement", {"S1-01", "S1-02"}, dir / "d");
  { std::ofstream(dir / "d" / "S1-01" / "trial.yaml") << "format: grasp-trial/2\n"; }
  const std::string tracked = RunGrasp("track d --out t", &rc, dir.string());
  EXPECT_EQ(rc, 1) << tracked;
  EXPECT_NE(tracked.find("grasp: trial S1-01: d/S1-01/trial.yaml:1: format: expected grasp-trial/1, got "
                         "'grasp-trial/2'"),
            std::string::npos)
      << tracked;
  EXPECT_NE(tracked.find("tracked 1 of 1 videos into t (1 trial unreadable)"), std::string::npos) << tracked;
  EXPECT_TRUE(fs::exists(dir / "t" / "S1-02" / "markers.csv"));
  EXPECT_FALSE(fs::exists(dir / "t" / "S1-01"));
  fs::remove_all(dir);
}

// Condition keys with a comma or a quote make quoted trials.csv header cells that `report` reads
// back (the header was written unquoted: one column more than in its rows, and the run's own
// report refused its trials.csv with exit 3).
TEST(AnalyzeCli, ConditionKeysWithCommasAndQuotesRoundTrip) {
  const auto dir = fs::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_analyze_keys";
  fs::remove_all(dir);
  CopyTrials("contact_force", {"S1-01", "S1-02"}, dir / "cf");
  for (const char* t : {"S1-01", "S1-02"}) {
    std::string yaml = Slurp(dir / "cf" / t / "trial.yaml");
    const auto at = yaml.find("condition:");
    ASSERT_NE(at, std::string::npos);
    yaml = yaml.substr(0, at) + "condition: {\"a,b\": x, \"q\\\"x\": 2}\n" +
           yaml.substr(yaml.find('\n', at) + 1);
    std::ofstream(dir / "cf" / t / "trial.yaml") << yaml;
  }
  int rc = -1;
  std::string said = RunGrasp("analyze cf --group-by a,b --out r", &rc, dir.string());
  ASSERT_EQ(rc, 0) << said;
  const std::string trials = Slurp(dir / "r" / "trials.csv");
  EXPECT_EQ(trials.rfind("trial,subject,\"a,b\",\"q\"\"x\",status,", 0), 0u) << trials.substr(0, 120);
  EXPECT_EQ(Slurp(dir / "r" / "first_finger_counts.csv").rfind("subject,\"a,b\",", 0), 0u);
  said = RunGrasp("report r", &rc, dir.string());
  EXPECT_EQ(rc, 0) << said;
  fs::remove_all(dir);
}

// Shards of one run carry the whole study's condition columns and grouping: a shard whose trials
// lacked a key recorded `group_by: []`, and `merge` refused it as another run's.
TEST(AnalyzeCli, ShardsOfAStudyWithAnUnevenKeyMerge) {
  const auto dir = fs::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_analyze_uneven_key";
  fs::remove_all(dir);
  CopyTrials("contact_force", {"S1-01", "S1-02", "S1-03", "S1-04"}, dir / "cf");
  {
    std::string yaml = Slurp(dir / "cf" / "S1-01" / "trial.yaml");
    const auto at = yaml.find("condition: {");
    ASSERT_NE(at, std::string::npos) << yaml;
    yaml.insert(at + 12, "speed: slow, ");
    std::ofstream(dir / "cf" / "S1-01" / "trial.yaml") << yaml;
  }
  int rc = -1;
  for (const char* args : {"--out all", "--shard 0/2 --out s0", "--shard 1/2 --out s1"}) {
    std::string cmd = "analyze cf --no-video --no-report ";
    cmd.append(args);
    ASSERT_EQ((RunGrasp(cmd, &rc, dir.string()), rc), 0) << args;
  }
  EXPECT_NE(Slurp(dir / "s1" / "run.yaml").find("group_by: [speed]"), std::string::npos)
      << Slurp(dir / "s1" / "run.yaml");
  const std::string said = RunGrasp("merge s0 s1 --no-report --out merged", &rc, dir.string());
  ASSERT_EQ(rc, 0) << said;
  for (const char* f : {"trials.csv", "first_finger_counts.csv", "patterns.csv", "first_force.csv"})
    EXPECT_EQ(Slurp(dir / "merged" / f), Slurp(dir / "all" / f)) << f;
  fs::remove_all(dir);
}

// run.yaml records the settings the trials were analysed with (`options:`), the report shows
// them, and merge refuses shards analysed with different settings: `--onset-k 4` on one shard was
// merged in silence with the other's default 5.
TEST(AnalyzeCli, RunYamlRecordsTheSettingsAndMergeRefusesShardsMadeDifferently) {
  const auto dir = fs::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_analyze_settings";
  fs::remove_all(dir);
  CopyTrials("contact_force", {"S1-01", "S1-02", "S1-03", "S1-04"}, dir / "cf");
  int rc = -1;
  for (const char* args :
       {"--shard 0/2 --out s0", "--shard 1/2 --onset-k 4 --onset-powers 0.75,1.5,2 --out s1",
        "--shard 1/2 --out s1same"}) {
    std::string cmd = "analyze cf --no-video --no-report ";
    cmd.append(args);
    ASSERT_EQ((RunGrasp(cmd, &rc, dir.string()), rc), 0) << args;
  }
  const std::string s0 = Slurp(dir / "s0" / "run.yaml"), s1 = Slurp(dir / "s1" / "run.yaml");
  for (const char* line :
       {"\noptions:\n", "\n  lowpass_hz: study.yaml\n", "\n  onset_k: 5\n", "\n  onset_powers: 0.75,1.5\n",
        "\n  video: false\n", "\n  min_duration_s: 0.02\n"})
    EXPECT_NE(s0.find(line), std::string::npos) << line << " in\n" << s0;
  for (const char* line : {"\n  onset_k: 4\n", "\n  onset_powers: 0.75,1.5,2\n"})
    EXPECT_NE(s1.find(line), std::string::npos) << line << " in\n" << s1;
  // The refusal names the shard's run.yaml line of the setting that differs.
  const auto at = s1.find("\n  onset_k: 4\n");
  ASSERT_NE(at, std::string::npos);
  const auto line = std::count(s1.begin(), s1.begin() + static_cast<std::ptrdiff_t>(at) + 1, '\n') + 1;
  std::string said = RunGrasp("merge s0 s1 --no-report --out merged", &rc, dir.string());
  EXPECT_EQ(rc, 3);
  std::string want = "grasp: s1/run.yaml:";
  want.append(std::to_string(line))
      .append(": options.onset_k: shard analysed with onset_k '4', the first shard with '5'\n");
  EXPECT_EQ(said, want);
  EXPECT_FALSE(fs::exists(dir / "merged"));
  // Shards analysed alike merge; the merged run.yaml and report carry the settings.
  said = RunGrasp("merge s0 s1same --out merged", &rc, dir.string());
  ASSERT_EQ(rc, 0) << said;
  const std::string merged = Slurp(dir / "merged" / "run.yaml");
  EXPECT_NE(merged.find("\n  onset_k: 5\n"), std::string::npos) << merged;
  const std::string html = Slurp(dir / "merged" / "index.html");
  EXPECT_NE(html.find("Analysis settings"), std::string::npos);
  EXPECT_NE(html.find("onset_powers"), std::string::npos);
  // A shard from an older run.yaml (no options:) is not taken for one analysed alike.
  {
    std::string old = Slurp(dir / "s1same" / "run.yaml");
    old.erase(old.find("options:"));
    std::ofstream(dir / "s1same" / "run.yaml", std::ios::trunc) << old;
  }
  said = RunGrasp("merge s0 s1same --no-report --out merged2", &rc, dir.string());
  EXPECT_EQ(rc, 3);
  EXPECT_NE(said.find("s1same/run.yaml"), std::string::npos) << said;
  EXPECT_NE(
      said.find(
          "options: shard records no analysis options (written by an older graspkit?), the first shard does"),
      std::string::npos)
      << said;
  // A setting that is not one value is refused at its line, not with yaml-cpp's "bad conversion".
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {"options:\n  onset_k: [4, 5]\n", ":10: options.onset_k: expected one value, got a sequence"},
           {"options:\n  ? [a, b]\n  : 1\n", ":10: options: expected a setting name, got a sequence"}}) {
    std::string old = Slurp(dir / "s1same" / "run.yaml");
    std::ofstream(dir / "s1same" / "run.yaml", std::ios::trunc) << old << text;
    said = RunGrasp("merge s0 s1same --no-report --out merged3", &rc, dir.string());
    EXPECT_EQ(rc, 3);
    EXPECT_EQ(said, "grasp: s1same/run.yaml" + expected + "\n");
    std::ofstream(dir / "s1same" / "run.yaml", std::ios::trunc) << old;
  }
  fs::remove_all(dir);
}

}  // namespace
