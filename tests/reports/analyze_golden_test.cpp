// Golden tests of the real `grasp` binary on the shipped samples (issue #11, #9): every file
// listed is produced, PNGs decode at the expected size, SVGs are XML documents, every file the
// page references exists, the page's tables carry the CSV cells, and merging shards equals the
// unsharded run byte for byte.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "graspkit/reports/html.hpp"

#include "../cli/run_grasp.hpp"
#include "../cli/usage_errors.hpp"
#include "page_refs.hpp"

namespace fs = std::filesystem;
using graspkit::reports::HtmlEscape;
using graspkit::reports::ReadCsvText;

namespace {

int RunGrasp(const std::string& args) {
  const std::string cmd = std::string(GRASPKIT_GRASP_EXE) + " " + args + " > /dev/null 2>&1";
  return WEXITSTATUS(std::system(cmd.c_str()));
}

using graspkit::test::Slurp;

fs::path Temp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("graspkit_golden_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

using graspkit::test::PageRefs;

// Checks the page and every figure it references; returns the number of PNGs.
int CheckPage(const fs::path& dir) {
  const std::string html = Slurp(dir / "index.html");
  EXPECT_NE(html.find("<!DOCTYPE html>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  int pngs = 0;
  for (const std::string& r : PageRefs(html)) {
    const fs::path p = dir / r;
    EXPECT_TRUE(fs::exists(p)) << p;
    if (p.extension() == ".png") {
      const cv::Mat img = cv::imread(p.string());
      EXPECT_FALSE(img.empty()) << p;
      EXPECT_GE(img.cols, 640) << p;
      EXPECT_GE(img.rows, 400) << p;
      ++pngs;
    } else if (p.extension() == ".svg") {
      const std::string svg = Slurp(p);
      EXPECT_NE(svg.find("<svg"), std::string::npos) << p;
      EXPECT_NE(svg.rfind("</svg>"), std::string::npos) << p;
    }
  }
  return pngs;
}

void CheckTablesInPage(const fs::path& dir) {
  const std::string html = Slurp(dir / "index.html");
  for (const char* name : {"trials.csv", "first_finger_counts.csv", "patterns.csv", "first_force.csv", "displacement.csv"}) {
    if (!fs::exists(dir / name)) continue;
    const auto t = ReadCsvText(dir / name);
    for (const auto& h : t.header) EXPECT_NE(html.find("<th>" + HtmlEscape(h) + "</th>"), std::string::npos) << name << " " << h;
    for (const auto& row : t.rows)
      for (const auto& cell : row) EXPECT_NE(html.find("<td>" + HtmlEscape(cell) + "</td>"), std::string::npos) << name << " " << cell;
  }
}

}  // namespace

TEST(GraspAnalyzeGolden, EveryShippedSampleGivesItsFilesFiguresAndPage) {
  const fs::path data = fs::path(GRASPKIT_SOURCE_DIR) / "datasets";
  struct Case {
    const char* study;
    std::vector<const char*> files;
    int min_pngs;
    std::vector<const char*> marker_trials;  ///< Fig. 5.4 examples (first index-, thumb-, both-first trial)
  };
  const std::vector<Case> cases = {
      {"contact_force",
       {"trials.csv", "first_finger_counts.csv", "patterns.csv", "first_force.csv", "displacement.csv",
        "run.yaml", "figures/first_force.png", "figures/dfdt_patterns.png", "figures/first_finger.png",
        "figures/displacement_phase_finger.png", "figures/forces_closeup_S1-01.png",
        "figures/forces_closeup_S1-01.svg"},
       17,
       {"S1-01", "S1-03", "S1-04"}},
      {"displacement",
       {"trials.csv", "displacement.csv", "figures/displacement.png", "figures/displacement_phase.png",
        "figures/displacement_phase_finger.png"},
       10,
       {"S1-01", "S1-02", "S2-07"}},
      {"finger_motion",
       {"trials.csv", "figures/finger_ratio.png", "figures/theta_ranges.png",
        "figures/finger_ratio_vision_false.png", "figures/finger_ratio_vision_true.png",
        "figures/theta_ranges_vision_false.png", "figures/theta_ranges_vision_true.svg"},
       6,
       {}},
  };
  for (const auto& c : cases) {
    const fs::path out = Temp(c.study);
    ASSERT_EQ(RunGrasp("analyze " + (data / c.study).string() + " --out " + out.string()), 0) << c.study;
    for (const char* f : c.files) EXPECT_TRUE(fs::exists(out / f)) << c.study << ": " << f;
    EXPECT_GE(CheckPage(out), c.min_pngs) << c.study;
    // Fig. 5.4: both views of each example, PNG (at the figure's 900 × 680) and SVG, on the page.
    const std::string html = Slurp(out / "index.html");
    for (const char* trial : c.marker_trials)
      for (const std::string stem : {"markers_", "marker_disp_"}) {
        const std::string png = "figures/" + stem + trial + ".png", svg = "figures/" + stem + trial + ".svg";
        EXPECT_NE(html.find("src=\"" + png + "\""), std::string::npos) << c.study << ": " << png;
        EXPECT_NE(html.find("href=\"" + svg + "\""), std::string::npos) << c.study << ": " << svg;
        const cv::Mat img = cv::imread((out / png).string());
        ASSERT_FALSE(img.empty()) << c.study << ": " << png;
        EXPECT_EQ(img.cols, 900) << png;
        EXPECT_EQ(img.rows, 680) << png;
      }
    if (!c.marker_trials.empty()) {
      EXPECT_NE(html.find("cf. thesis Fig. 5.4"), std::string::npos) << c.study;
    }
    if (std::string(c.study) == "finger_motion") {  // held from the start: no first contact to count
      EXPECT_FALSE(fs::exists(out / "figures/first_finger.png"));
      // The vision conditions apart, as the thesis draws them: without (Fig. 5.17, 5.20), with (5.18, 5.21).
      for (const char* cf : {"without vision (cf. thesis Fig. 5.17)", "with vision (cf. thesis Fig. 5.18)",
                             "without vision, signed (trials.csv theta*_range_deg; cf. thesis Fig. 5.20)",
                             "with vision, signed (trials.csv theta*_range_deg; cf. thesis Fig. 5.21)"})
        EXPECT_NE(html.find(cf), std::string::npos) << cf;
    }
    if (std::string(c.study) == "contact_force") {  // Fig. 5.9 close-up, one per pattern example
      EXPECT_NE(html.find("src=\"figures/forces_closeup_S1-01.png\""), std::string::npos);
      EXPECT_NE(html.find("cf. thesis Fig. 5.9/5.10"), std::string::npos);
      // Fig. 5.10 shows first_force.csv's statistic (pooled over time and trials), not another one.
      EXPECT_NE(html.find("over time and trials as in first_force.csv (cf. thesis Fig. 5.10)"),
                std::string::npos);
    }
    CheckTablesInPage(out);
    // Nothing half-written: no temporary files left.
    for (const auto& e : fs::recursive_directory_iterator(out))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
    // The study's folder is never written into.
    for (const auto& e : fs::directory_iterator(data / c.study)) EXPECT_NE(e.path().filename(), "index.html");
    fs::remove_all(out);
  }
}

// A results folder analysed again holds the new results only: the analysis of a displacement
// study, then of a finger-motion study, into one --out kept the first one's displacement.csv
// (Table 5.2 of the other study) and its figures. A non-empty folder that holds no earlier
// results (run.yaml) is refused before any work, and nothing is written into it.
TEST(GraspAnalyzeGolden, AnalysingAgainIntoAResultsFolderLeavesNothingOfTheEarlierRun) {
  const fs::path data = fs::path(GRASPKIT_SOURCE_DIR) / "datasets";
  const fs::path out = Temp("again");
  ASSERT_EQ(RunGrasp("analyze " + (data / "displacement").string() + " --out " + out.string()), 0);
  ASSERT_TRUE(fs::exists(out / "displacement.csv"));
  ASSERT_TRUE(fs::exists(out / "figures" / "displacement.png"));
  ASSERT_EQ(RunGrasp("analyze " + (data / "finger_motion").string() + " --out " + out.string()), 0);
  // No object markers: the table FORMATS.md names is there, with its header only.
  EXPECT_EQ(Slurp(out / "displacement.csv"),
            "subject,mass_g,speed,disp_first_mean_mm,disp_first_sd_mm,disp_first_n,disp_lift_mean_mm,disp_"
            "lift_sd_mm,"
            "disp_lift_n,disp_total_mean_mm,disp_total_sd_mm,disp_total_n\n");
  EXPECT_FALSE(fs::exists(out / "figures" / "displacement.png"));
  const fs::path fresh = Temp("again_fresh");
  ASSERT_EQ(RunGrasp("analyze " + (data / "finger_motion").string() + " --out " + fresh.string()), 0);
  auto names = [](const fs::path& d) {
    std::vector<std::string> v;
    for (const auto& e : fs::recursive_directory_iterator(d)) v.push_back(fs::relative(e.path(), d).string());
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(names(out), names(fresh));  // the same files as an analysis into a new folder
  const fs::path foreign = Temp("foreign");
  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "mine\n";
  int rc = -1;
  const std::string said = graspkit::test::RunGrasp(
      "analyze " + (data / "finger_motion").string() + " --out " + foreign.string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_EQ(said,
            "grasp: " + foreign.string() +
                ": --out: folder exists, is not empty and holds no earlier results (run.yaml); refusing to "
                "write into it (give a new or empty one)\n");
  EXPECT_EQ(names(foreign), (std::vector<std::string>{"notes.txt"}));
  // A run cut off before its run.yaml (written last) left only tables: that folder is this tool's.
  const fs::path cut = Temp("cut_short");
  fs::create_directories(cut);
  fs::copy_file(fresh / "trials.csv", cut / "trials.csv");
  fs::copy_file(fresh / "patterns.csv", cut / "patterns.csv");
  EXPECT_EQ(RunGrasp("analyze " + (data / "finger_motion").string() + " --no-report --out " + cut.string()),
            0);
  EXPECT_TRUE(fs::exists(cut / "run.yaml"));
  for (const auto& d : {out, fresh, foreign, cut}) fs::remove_all(d);
}

// run.yaml names the study by its absolute path: `grasp report` from another folder drew 7 of the
// 20 figures (the per-trial ones need the recordings, and a relative path did not resolve there),
// silently. A study that is gone is said on stderr. And --no-report into an earlier results
// folder removes that run's page and figures (they stayed beside the new tables).
TEST(GraspAnalyzeGolden, ReportFromAnotherFolderFindsTheStudyAndNoReportLeavesNoOldPage) {
  const fs::path data = fs::path(GRASPKIT_SOURCE_DIR) / "datasets";
  const fs::path out = Temp("elsewhere"), copy = Temp("elsewhere_study");
  fs::create_directories(copy);
  fs::copy(data / "contact_force", copy / "contact_force", fs::copy_options::recursive);
  int rc = -1;
  graspkit::test::RunGrasp("analyze contact_force --out " + out.string(), &rc, copy.string());
  ASSERT_EQ(rc, 0);
  EXPECT_NE(Slurp(out / "run.yaml").find("study: " + (copy / "contact_force").string() + "\n"),
            std::string::npos)
      << Slurp(out / "run.yaml");
  auto pngs = [](const fs::path& d) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(d / "figures")) n += e.path().extension() == ".png";
    return n;
  };
  const int figures = pngs(out);
  EXPECT_GT(figures, 10);
  std::string said =
      graspkit::test::RunGrasp("report " + out.string(), &rc, fs::temp_directory_path().string());
  EXPECT_EQ(rc, 0) << said;
  EXPECT_EQ(pngs(out), figures);
  EXPECT_TRUE(fs::exists(out / "figures" / "forces_S1-01.png"));
  // The study moved away: the page is still written, and stderr says what it leaves out.
  fs::rename(copy / "contact_force", copy / "moved");
  said = graspkit::test::RunGrasp("report " + out.string(), &rc);
  EXPECT_EQ(rc, 0) << said;
  EXPECT_NE(said.find("grasp: note: " + (out / "run.yaml").string() + ": study: '" +
                      (copy / "contact_force").string() + "' is not there"),
            std::string::npos)
      << said;
  EXPECT_FALSE(fs::exists(out / "figures" / "forces_S1-01.png"));
  // --no-report into it: the earlier page and figures go with the earlier tables.
  ASSERT_EQ(RunGrasp("analyze " + (copy / "moved").string() + " --no-report --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out / "index.html"));
  EXPECT_FALSE(fs::exists(out / "figures"));
  EXPECT_TRUE(fs::exists(out / "trials.csv"));
  for (const auto& d : {out, copy}) fs::remove_all(d);
}

// `grasp analyze STUDY/study.yaml` is `grasp analyze STUDY` (it was "not a study folder"): the
// same tables and run.yaml, and an --out inside that study is still refused.
TEST(GraspAnalyzeGolden, AStudyMayBeNamedByItsStudyYaml) {
  const fs::path study = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "contact_force";
  const fs::path a = Temp("by_yaml"), b = Temp("by_folder");
  ASSERT_EQ(RunGrasp("analyze " + (study / "study.yaml").string() + " --no-report --out " + a.string()), 0);
  ASSERT_EQ(RunGrasp("analyze " + study.string() + " --no-report --out " + b.string()), 0);
  for (const char* f : {"trials.csv", "first_force.csv", "run.yaml"})
    EXPECT_EQ(Slurp(a / f), Slurp(b / f)) << f;
  int rc = -1;
  const std::string said = graspkit::test::RunGrasp(
      "analyze " + (study / "study.yaml").string() + " --out " + (study / "results").string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_NE(said.find("--out: is inside the study folder " + study.string()), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(study / "results"));
  for (const auto& d : {a, b}) fs::remove_all(d);
}

TEST(GraspMergeGolden, TwoShardsEqualTheUnshardedRunByteForByte) {
  const fs::path study = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "contact_force";
  const fs::path all = Temp("all"), s0 = Temp("s0"), s1 = Temp("s1"), merged = Temp("merged");
  ASSERT_EQ(RunGrasp("analyze " + study.string() + " --no-report --out " + all.string()), 0);
  ASSERT_EQ(RunGrasp("analyze " + study.string() + " --no-report --shard 0/2 --out " + s0.string()), 0);
  ASSERT_EQ(RunGrasp("analyze " + study.string() + " --no-report --shard 1/2 --out " + s1.string()), 0);
  EXPECT_LT(ReadCsvText(s0 / "trials.csv").rows.size(), ReadCsvText(all / "trials.csv").rows.size());
  ASSERT_EQ(RunGrasp("merge " + s0.string() + " " + s1.string() + " --out " + merged.string()), 0);
  for (const char* f : {"trials.csv", "first_finger_counts.csv", "patterns.csv", "first_force.csv", "displacement.csv"})
    EXPECT_EQ(Slurp(all / f), Slurp(merged / f)) << f;
  EXPECT_TRUE(fs::exists(merged / "index.html"));
  EXPECT_TRUE(fs::exists(merged / "figures" / "markers_S1-01.png"));  // per-trial figures from the study's recordings
  // `grasp report` on a --no-report folder: run.yaml names the study, so the per-trial figures
  // (forces, Fig. 5.4) are drawn too, not only the summary ones.
  ASSERT_EQ(RunGrasp("report " + all.string()), 0);
  for (const char* f : {"index.html", "figures/forces_S1-01.png", "figures/markers_S1-01.png", "figures/first_force.png"})
    EXPECT_TRUE(fs::exists(all / f)) << f;
  EXPECT_NE(Slurp(all / "index.html").find("figures/marker_disp_S1-01.png"), std::string::npos);
  // The same shard twice is refused (exit 3), and a bad shard spec is a usage error (exit 2).
  EXPECT_EQ(RunGrasp("merge " + s0.string() + " " + s0.string() + " --out " + Temp("dup").string()), 3);
  // A set that is not the whole run is refused: merging shard 0/2 alone wrote half the study as
  // "shard: 0/1", and 0/2 with 1/3 failed on a duplicate trial instead of the split.
  {
    int rc = -1;
    const fs::path part = Temp("part"), s13 = Temp("s13");
    std::string said = graspkit::test::RunGrasp("merge " + s0.string() + " --out " + part.string(), &rc);
    EXPECT_EQ(rc, 3) << said;
    EXPECT_EQ(said, "grasp: grasp merge: shard: shard 1/2 missing: give all 2 shards of the run\n");
    EXPECT_FALSE(fs::exists(part));
    // Many missing: the first eight by name, then a count (a 1000-way split would be a page).
    const fs::path s012 = Temp("s012");
    ASSERT_EQ(RunGrasp("analyze " + study.string() + " --no-report --shard 0/12 --out " + s012.string()), 0);
    said = graspkit::test::RunGrasp("merge " + s012.string() + " --out " + part.string(), &rc);
    EXPECT_EQ(rc, 3) << said;
    EXPECT_EQ(said,
              "grasp: grasp merge: shard: shards 1/12, 2/12, 3/12, 4/12, 5/12, 6/12, 7/12, 8/12 and 3 more "
              "missing: "
              "give all 12 shards of the run\n");
    fs::remove_all(s012);
    ASSERT_EQ(RunGrasp("analyze " + study.string() + " --no-report --shard 1/3 --out " + s13.string()), 0);
    said = graspkit::test::RunGrasp("merge " + s0.string() + " " + s13.string() + " --out " + part.string(),
                                    &rc);
    EXPECT_EQ(rc, 3) << said;
    EXPECT_EQ(said, "grasp: " + (s13 / "run.yaml").string() + ": shard: shard 1/3 is one of 3, " +
                        (s0 / "run.yaml").string() + "'s one of 2 (shards of different splits)\n");
    EXPECT_FALSE(fs::exists(part));
    // `grasp report` on one shard's folder is still a report of that shard.
    ASSERT_EQ(RunGrasp("report " + s13.string()), 0);
    EXPECT_TRUE(fs::exists(s13 / "index.html"));
    fs::remove_all(s13);
  }
  // run.yaml names the build that analysed the trials; the merged results keep it, the page shows
  // it, and shards from two builds are not merged (exit 3, naming the shard's file and the field).
  const std::string run0 = Slurp(s0 / "run.yaml");
  EXPECT_NE(run0.find("toolkit: graspkit 0.1.0 (git "), std::string::npos) << run0;
  const std::string run_merged = Slurp(merged / "run.yaml");
  EXPECT_EQ(run_merged.substr(run_merged.find("toolkit:")), run0.substr(run0.find("toolkit:")));
  EXPECT_NE(Slurp(merged / "index.html").find("analysed by"), std::string::npos);
  {
    std::string other = Slurp(s1 / "run.yaml");
    const auto at = other.find("toolkit:");
    ASSERT_NE(at, std::string::npos);
    other = other.substr(0, at) + "toolkit: graspkit 0.0.9 (git 000000000000)\n";
    std::ofstream(s1 / "run.yaml") << other;
    const fs::path mixed = Temp("mixed");
    int rc = -1;
    const std::string msg = graspkit::test::RunGrasp(
        "merge " + s0.string() + " " + s1.string() + " --out " + mixed.string(), &rc);
    EXPECT_EQ(rc, 3) << msg;
    EXPECT_NE(msg.find((s1 / "run.yaml").string() + ": toolkit: shard analysed by 'graspkit 0.0.9"),
              std::string::npos)
        << msg;
    EXPECT_FALSE(fs::exists(mixed / "trials.csv"));
    // Nor shards of another experiment, or of a results format this build does not know (both
    // were merged: the experiment of the first shard was kept, the format never read).
    for (const auto& [from, to, line] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"experiment: contact_force", "experiment: displacement",
              ": experiment: shard of a displacement analysis, the first shard of a contact_force one\n"},
             {"format: grasp-results/1", "format: grasp-results/9",
              ":1: format: expected grasp-results/1, got "
              "'grasp-results/9'\n"},
             // Shards grouped differently (the first shard's grouping was used in silence).
             {"group_by: []", "group_by: [speed]",
              ":6: group_by: shard grouped by [speed], the first shard by []\n"}}) {
      std::string text = run0;
      ASSERT_NE(text.find(from), std::string::npos) << text;
      text.replace(text.find(from), from.size(), to);
      std::ofstream(s1 / "run.yaml") << text;
      const std::string said = graspkit::test::RunGrasp(
          "merge " + s0.string() + " " + s1.string() + " --out " + mixed.string(), &rc);
      EXPECT_EQ(rc, 3) << said;
      EXPECT_EQ(said.rfind("grasp: " + (s1 / "run.yaml").string() + ":", 0), 0u) << said;
      EXPECT_NE(said.find(line), std::string::npos) << said;
      EXPECT_FALSE(fs::exists(mixed / "trials.csv"));
    }
    // An experiment no analysis writes is refused where the results are read (it was accepted).
    std::string text = run0;
    text.replace(text.find("experiment: contact_force"), 25, "experiment: foo");
    std::ofstream(s1 / "run.yaml") << text;
    const std::string said = graspkit::test::RunGrasp("report " + s1.string(), &rc);
    EXPECT_EQ(rc, 3) << said;
    EXPECT_EQ(said, "grasp: " + (s1 / "run.yaml").string() +
                        ":4: experiment: expected displacement, contact_force or finger_motion, got 'foo'\n");
  }
  EXPECT_EQ(RunGrasp("analyze " + study.string() + " --shard x --out " + Temp("bad2").string()), 2);
  for (const auto& d : {all, s0, s1, merged, Temp("mixed")}) fs::remove_all(d);
}

// An option value outside its range is a usage error (exit 2) naming the option, before anything
// is written; `--lowpass-hz -5` and `--lowpass-order -2` used to be ignored (taken as "not given").
// Options that contradict each other are input errors (exit 3) naming both options and their values.
TEST(GraspAnalyzeGolden, OptionValuesOutOfRangeAreUsageErrorsNamingTheOption) {
  const fs::path study = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "contact_force";
  const fs::path out = Temp("badopt");
  graspkit::test::ExpectUsageErrors(
      "analyze " + study.string() + " --no-report",
      {
          {"--lowpass-hz -5", "--lowpass-hz: Value -5 is not above 0"},
          {"--lowpass-order -2", "--lowpass-order: Value -2 not in range 1 to 8"},
          {"--lowpass-order 9",
           "--lowpass-order: Value 9 not in range 1 to 8"},  // study.yaml's 1..8 (was 12)
          {"--onset-k 0", "--onset-k: Value 0 is not above 0"},
          {"--pattern-settle-fraction 1", "--pattern-settle-fraction: Value 1 not in [0, 1)"},
          {"--jobs -1", "--jobs: Value -1 is below 0"},
          // A shard outside 0 <= I < N was exit 3 from the analysis; "1/2/3" and "0/1e9" ran as
          // shards 1/2 and 0/1 (the whole study).
          {"--shard 2/2", "--shard: expected I/N with 0 <= I < N (e.g. 0/4), got '2/2'"},
          {"--shard 1/2/3", "--shard: expected I/N with 0 <= I < N (e.g. 0/4), got '1/2/3'"},
          {"--shard 0/1e9", "--shard: expected I/N with 0 <= I < N (e.g. 0/4), got '0/1e9'"},
      },
      "--out " + out.string());
  int rc = -1;
  std::string said = graspkit::test::RunGrasp(
      "analyze " + study.string() + " --no-report --onset-k 4 --band-k 5 --out " + out.string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_EQ(
      said,
      "grasp: --band-k: 5 is not below --onset-k 4 (the back-tracking band lies inside the threshold)\n");
  EXPECT_FALSE(fs::exists(out));
  said = graspkit::test::RunGrasp(
      "track " + (fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "finger_motion").string() +
          " --gate-px 0 --out " + out.string(),
      &rc);
  EXPECT_EQ(rc, 2) << said;
  EXPECT_EQ(said, "grasp: --gate-px: Value 0 is not above 0 (grasp track --help lists the options)\n");
  said = graspkit::test::RunGrasp(
      "track " + (fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "finger_motion").string() +
          " --min-radius-px 20 --out " + out.string(),
      &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_EQ(said, "grasp: --min-radius-px: 20 is not below --max-radius-px 15\n");
  EXPECT_FALSE(fs::exists(out));
}

// A markers.csv from another tracker that misnames a marker: the trial fails with the one-line
// error (file, field, the names it has), the batch still writes its tables, exit 1.
TEST(GraspAnalyzeGolden, MisnamedMarkerFailsTheTrialWithOneLine) {
  const fs::path study =
      fs::path(GRASPKIT_SOURCE_DIR) / "tests" / "data" / "bad" / "studies" / "markers_unknown_name";
  const fs::path out = Temp("misnamed");
  int rc = -1;
  const std::string msg =
      graspkit::test::RunGrasp("analyze " + study.string() + " --no-report --out " + out.string(), &rc);
  EXPECT_EQ(rc, 1) << msg;
  const std::string line =
      (study / "t01" / "markers.csv").string() +
      ": marker: 'thumb_tip' (study.yaml camera.markers.thumb) has no row; the file names: "
      "index_dip, index_mcp, index_pip, index_tip, thumb_ip, thumb_mcp, thumbtip";
  EXPECT_NE(msg.find("trial t01: " + line), std::string::npos) << msg;
  EXPECT_NE(msg.find("0 ok, 1 failed"), std::string::npos) << msg;
  EXPECT_NE(Slurp(out / "trials.csv").find(line), std::string::npos);
  fs::remove_all(out);
}

// Issue #9: `grasp demo` with no data arguments runs the chain on the shipped data and its page
// opens (every reference resolves).
TEST(GraspDemoGolden, RunsTheChainAndWritesOnePage) {
  const fs::path out = Temp("demo");
#ifdef GRASPKIT_SANITIZED
  ASSERT_EQ(RunGrasp("demo --budget 21 --scenarios 2 --out " + out.string()), 0);
#else
  ASSERT_EQ(RunGrasp("demo --out " + out.string()), 0);
#endif
  for (const char* f :
       {"index.html", "analysis/index.html", "finger_model.yaml", "gains.yaml", "grasp/metrics.csv",
        "grasp/events.csv", "grasp/timeseries.csv", "positioning/moves.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_GE(CheckPage(out), 5);
  // The figure's moves as a table, numbered from 1 as `position` numbers them (the figure ran 0..N−1).
  const std::string moves = Slurp(out / "positioning" / "moves.csv");
  EXPECT_EQ(moves.rfind("move,kind,cost,position_error_mm,angle_error_deg,", 0), 0u) << moves.substr(0, 200);
  EXPECT_EQ(moves.substr(moves.find('\n') + 1, 2), "1,") << moves.substr(0, 200);
  const std::string html = Slurp(out / "index.html");
  for (const char* stage : {"1. Human grasping analysis", "2. Finger identification", "3. Gain tuning",
                            "4. Positioning by simplex visual servoing", "5. Grasp simulation"})
    EXPECT_NE(html.find(stage), std::string::npos) << stage;
  fs::remove_all(out);
}

namespace {
// A demo that stops at a stage writes the page of the stages before it and where and why it
// stopped (it left analysis/ and no index.html — or an earlier demo's index.html beside it).
TEST(GraspDemoGolden, AStageThatFailsLeavesAPageSayingWhere) {
  const fs::path data = Temp("demo_bad_data"), out = Temp("demo_bad");
  fs::create_directories(data);
  fs::copy(fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "contact_force", data / "contact_force",
           fs::copy_options::recursive);
  fs::copy(fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "gripper", data / "gripper",
           fs::copy_options::recursive);
  std::ofstream(data / "gripper" / "prbs.csv", std::ios::trunc) << "t_s,u_V,x_mm,f_N\n0,1,0,0\n";
  fs::create_directories(out);
  std::ofstream(out / "index.html")
      << "<title>graspkit demo: human data to a tuned, positioned grasp</title>\n"
         "an earlier demo's page\n";
  // An earlier demo's outputs of the failing stage and after it (they stood beside the new page).
  std::ofstream(out / "finger_model.yaml") << "an earlier model\n";
  std::ofstream(out / "gains.yaml") << "earlier gains\n";
  fs::create_directories(out / "grasp");
  std::ofstream(out / "grasp" / "metrics.csv") << "earlier\n";
  int rc = -1;
  const std::string said =
      graspkit::test::RunGrasp("demo --data " + data.string() + " --out " + out.string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  const std::string error =
      (data / "gripper" / "prbs.csv").string() + ":2: rows: only 1 samples; identification needs at least 50";
  EXPECT_NE(said.find(error), std::string::npos) << said;
  const std::string html = Slurp(out / "index.html");
  EXPECT_NE(html.find("1. Human grasping analysis"), std::string::npos);
  EXPECT_NE(html.find("Stopped at stage 2 (identification)"), std::string::npos) << html;
  EXPECT_NE(html.find(HtmlEscape(error)), std::string::npos);
  EXPECT_EQ(html.find("2. Finger identification"), std::string::npos);
  EXPECT_EQ(html.find("an earlier demo"), std::string::npos);
  for (const char* later : {"finger_model.yaml", "identify", "gains.yaml", "positioning", "grasp"})
    EXPECT_FALSE(fs::exists(out / later)) << later;
  EXPECT_TRUE(fs::exists(out / "analysis" / "trials.csv"));  // stage 1's, of this run
  for (const auto& d : {data, out}) fs::remove_all(d);
}

// A human trial that fails is reported as `analyze` reports it — on stderr, exit 1 — while the
// demo goes on without it (it ended 0 with nothing on stderr, the "39/40" on stdout alone).
TEST(GraspDemoGolden, AFailedHumanTrialIsReportedAndTheDemoGoesOn) {
  const fs::path data = Temp("demo_bad_trial_data"), out = Temp("demo_bad_trial");
  fs::create_directories(data);
  for (const char* d : {"contact_force", "gripper"})
    fs::copy(fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / d, data / d, fs::copy_options::recursive);
  std::ofstream(data / "contact_force" / "S2-03" / "forces.csv", std::ios::trunc) << "t_s,index_N\n0,1\n";
  int rc = -1;
  const std::string said =
      graspkit::test::RunGrasp("demo --data " + data.string() + " --out " + out.string(), &rc);
  EXPECT_EQ(rc, 1) << said;
  EXPECT_NE(
      said.find("grasp: trial S2-03: " + (data / "contact_force" / "S2-03" / "forces.csv").string() + ":1: "),
      std::string::npos)
      << said;
  EXPECT_NE(said.find("human analysis: 39/40 trials ok"), std::string::npos) << said;
  EXPECT_NE(said.find("demo finished"), std::string::npos) << said;
  EXPECT_TRUE(fs::exists(out / "grasp" / "metrics.csv"));
  for (const auto& d : {data, out}) fs::remove_all(d);
}

// The demo removes an earlier demo's outputs by name, folders whole (so a run stopped by a signal
// leaves none of them beside its own): an --out folder holding anything else is refused before any
// stage, and nothing in it is touched.
TEST(GraspDemoGolden, AFolderHoldingOtherFilesIsRefusedUntouched) {
  const fs::path out = Temp("demo_foreign");
  fs::create_directories(out / "analysis");
  std::ofstream(out / "analysis" / "mine.txt") << "a user's own analysis\n";
  std::ofstream(out / "thesis.tex") << "\\documentclass{book}\n";
  int rc = -1;
  std::string said = graspkit::test::RunGrasp("demo --out " + out.string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_NE(said.find(out.string() + ": --out: holds 'thesis.tex', which a demo does not write"),
            std::string::npos)
      << said;
  EXPECT_EQ(Slurp(out / "analysis" / "mine.txt"), "a user's own analysis\n");
  EXPECT_FALSE(fs::exists(out / "index.html"));
  // Only demo names, but no demo page: a user's own analysis/ and gains.yaml, refused untouched.
  fs::remove(out / "thesis.tex");
  std::ofstream(out / "gains.yaml") << "my gains\n";
  said = graspkit::test::RunGrasp("demo --out " + out.string(), &rc);
  EXPECT_EQ(rc, 3) << said;
  EXPECT_NE(said.find(out.string() + ": --out: holds no demo page"), std::string::npos) << said;
  EXPECT_EQ(Slurp(out / "analysis" / "mine.txt"), "a user's own analysis\n");
  EXPECT_EQ(Slurp(out / "gains.yaml"), "my gains\n");
  fs::remove_all(out);
}

// An earlier demo's folder is taken with what a SIGKILL may leave in it (a temporary of its own
// files), which goes; the page says the run is under way until the demo finishes.
TEST(GraspDemoGolden, AnEarlierDemosFolderIsTakenWithItsLeftovers) {
  const fs::path out = Temp("demo_leftovers");
  fs::create_directories(out / "grasp");
  std::ofstream(out / "index.html")
      << "<title>graspkit demo: human data to a tuned, positioned grasp</title>\n";
  std::ofstream(out / "gains.yaml.tmp.4242") << "half";
  std::ofstream(out / ".graspkit-probe.4242") << "";
  std::ofstream(out / "grasp" / "old.csv") << "an earlier run's\n";
#ifdef GRASPKIT_SANITIZED
  ASSERT_EQ(RunGrasp("demo --budget 21 --scenarios 2 --out " + out.string()), 0);
#else
  ASSERT_EQ(RunGrasp("demo --out " + out.string()), 0);
#endif
  EXPECT_FALSE(fs::exists(out / "gains.yaml.tmp.4242"));
  EXPECT_FALSE(fs::exists(out / ".graspkit-probe.4242"));
  EXPECT_FALSE(fs::exists(out / "grasp" / "old.csv"));
  EXPECT_TRUE(fs::exists(out / "gains.yaml"));
  EXPECT_NE(Slurp(out / "index.html").find("5. Grasp simulation"), std::string::npos);
  fs::remove_all(out);
}
}  // namespace
