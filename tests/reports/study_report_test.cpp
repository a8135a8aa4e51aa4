#include "graspkit/reports/study_report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/reports/html.hpp"

#include "page_refs.hpp"

namespace fs = std::filesystem;
using namespace graspkit;
using namespace graspkit::reports;

namespace {
using graspkit::test::PageRefs;

// A results folder as `grasp analyze` writes it (FORMATS.md columns), with known aggregates.
fs::path MakeResults() {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CsvWriter w({"trial", "subject", "speed", "mass_g", "status", "first_finger", "pattern", "first_force_mean_N",
               "disp_first_mm", "disp_lift_mm", "disp_total_mm", "ratio_index", "theta1_range_deg",
               "theta2_range_deg", "theta3_range_deg", "theta4_range_deg", "theta5_range_deg"});
  int k = 0;
  for (const char* s : {"S1", "S2"})
    for (const char* speed : {"slow", "fast"})
      for (const char* mass : {"30", "230"})
        for (int rep = 0; rep < 3; ++rep, ++k) {
          const bool idx = rep != 2;
          std::string id = "t";  // not "t" + to_string(k): GCC 12's -Wrestrict false positive (PR 105329)
          id += std::to_string(k);
          w.Row().Add(id).Add(s).Add(speed).Add(mass).Add("ok")
              .Add(idx ? "index" : "thumb").Add(idx ? "I" : "III").Add(0.1 + 0.01 * rep)
              .Add(0.5 + rep).Add(1.0).Add(1.5 + rep).Add(0.8).Add(10.0).Add(20.0).Add(5.0).Add(8.0).Add(12.0);
        }
  w.Row().Add("bad").Add("S2").Add("fast").Add("30").Add("forces.csv:7: index_N: expected a number").Add("").Add("")
      .Empty().Empty().Empty().Empty().Empty().Empty().Empty().Empty().Empty().Empty();
  w.WriteAtomic(dir / "trials.csv");
  CsvWriter f({"subject", "finger", "mean_N", "sd_N", "n"});
  f.Row().Add("S1").Add("index").Add(0.105).Add(0.007).Add(8);
  f.WriteAtomic(dir / "first_force.csv");
  return dir;
}
}  // namespace

TEST(StudyReport, WritesFiguresPageAndMatchingTables) {
  const fs::path dir = MakeResults();
  const ReportSummary s = WriteStudyReport(dir, {"Test study", {{"study", "/data/x"}}, {}});
  EXPECT_EQ(s.failed_trials, 1u);
  EXPECT_EQ(s.tables, 2u);
  // first_finger, first_force, patterns_index, patterns_thumb, displacement, displacement_phase,
  // displacement_phase_finger, finger_ratio, theta_ranges.
  EXPECT_EQ(s.figures, 9u);
  std::ifstream in(dir / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  // Every referenced file exists; PNGs decode at the default size; SVGs are XML documents.
  std::size_t refs = 0;
  for (const std::string& r : PageRefs(html)) {
    ++refs;
    const fs::path p = dir / r;
    ASSERT_TRUE(fs::exists(p)) << p;
    if (p.extension() == ".png") {
      const cv::Mat img = cv::imread(p.string());
      ASSERT_FALSE(img.empty()) << p;
      EXPECT_EQ(img.cols, 900);
      EXPECT_EQ(img.rows, 560);
    } else {
      std::ifstream sv(p);
      const std::string t((std::istreambuf_iterator<char>(sv)), {});
      EXPECT_NE(t.find("<svg"), std::string::npos) << p;
      EXPECT_NE(t.rfind("</svg>"), std::string::npos) << p;
    }
  }
  EXPECT_EQ(refs, 18u);
  // The page's tables carry the CSV cells.
  const TextTable trials = ReadCsvText(dir / "trials.csv");
  for (const auto& row : trials.rows)
    for (const auto& cell : row) EXPECT_NE(html.find("<td>" + HtmlEscape(cell) + "</td>"), std::string::npos) << cell;
  EXPECT_NE(html.find("forces.csv:7: index_N: expected a number"), std::string::npos);
  EXPECT_NE(html.find("<td>0.105</td>"), std::string::npos);
  fs::remove_all(dir);
}

// finger_motion results with the thesis's vision condition: the pooled figures plus one ratio and
// one angle figure per condition (Fig. 5.17/5.18, 5.20/5.21); a condition without an ok trial
// draws nothing.
TEST(StudyReport, FingerMotionFiguresPerVisionCondition) {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_report_vision_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CsvWriter w({"trial", "subject", "vision", "status", "ratio_index", "theta1_range_deg", "theta2_range_deg",
               "theta3_range_deg", "theta4_range_deg", "theta5_range_deg"});
  for (const char* s : {"S1", "S2"})
    for (const char* v : {"false", "true"})
      w.Row()
          .Add(std::string(s) + v)
          .Add(s)
          .Add(v)
          .Add("ok")
          .Add(0.8)
          .Add(-5.0)
          .Add(2.0)
          .Add(9.0)
          .Add(4.0)
          .Add(-3.0);
  w.WriteAtomic(dir / "trials.csv");
  ReportSummary s = WriteStudyReport(dir);
  EXPECT_EQ(s.figures, 6u);
  for (const char* f : {"finger_ratio_vision_false.png", "finger_ratio_vision_true.png",
                        "theta_ranges_vision_false.png", "theta_ranges_vision_true.png"})
    EXPECT_TRUE(fs::exists(dir / "figures" / f)) << f;
  // Only the vision=false trials ok: the 'true' figures are not drawn.
  CsvWriter u({"trial", "subject", "vision", "status", "ratio_index"});
  u.Row().Add("a").Add("S1").Add("false").Add("ok").Add(0.7);
  u.Row().Add("b").Add("S1").Add("true").Add("video: unreadable").Add("");
  fs::remove_all(dir);
  u.WriteAtomic(dir / "trials.csv");
  s = WriteStudyReport(dir);
  EXPECT_EQ(s.figures, 2u);  // finger_ratio, finger_ratio_vision_false
  EXPECT_TRUE(fs::exists(dir / "figures" / "finger_ratio_vision_false.png"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "finger_ratio_vision_true.png"));
  fs::remove_all(dir);
}

TEST(StudyReport, RefusesFolderWithoutTrials) {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_report_empty_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_THROW(WriteStudyReport(dir), InputError);
  fs::remove_all(dir);
}

// first_force_samples is the pooling weight of first_force.csv and Fig. 5.10: a count (-12 and
// 1.5 were taken).
TEST(StudyReport, RefusesAFirstForceSampleCountThatIsNoCount) {
  for (const auto& [bad, said] : std::vector<std::pair<std::string, std::string>>{
           {"-12", ":2: first_force_samples: expected a whole number of samples >= 0, got -12"},
           {"1.5", ":2: first_force_samples: expected a whole number of samples >= 0, got 1.5"}}) {
    const fs::path dir = MakeResults();
    const std::string text = ReadFile(dir / "trials.csv");
    std::string out;
    std::size_t line = 0;
    for (std::size_t a = 0; a < text.size();) {
      const std::size_t b = text.find('\n', a);
      out.append(text, a, b - a)
          .append(line == 0   ? ",first_force_samples"
                  : line == 1 ? "," + bad
                              : ",3")
          .append("\n");
      a = b + 1;
      ++line;
    }
    WriteFileAtomic(dir / "trials.csv", out);
    try {
      WriteStudyReport(dir);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), (dir / "trials.csv").string() + said);
    }
    fs::remove_all(dir);
  }
}

// Results from another tool are checked as analysis::ReadTrialsCsv checks ours: a label outside
// its classes drew figures of a 'pinky' finger and a pattern 'IV', and `nan` reached the page;
// each is refused at its line, before any figure.
TEST(StudyReport, RefusesLabelsAndNumbersTheFiguresCannotCount) {
  for (const auto& [from, to, said] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {",index,I,", ",pinky,I,",
            ":2: first_finger: expected index | thumb | both or an empty cell, got 'pinky'"},
           {",index,I,", ",index,IV,", ":2: pattern: expected I | II | III or an empty cell, got 'IV'"},
           {",0.1,0.5,", ",nan,0.5,",
            ":2: first_force_mean_N: expected a finite number or an empty cell, got 'nan'"}}) {
    const fs::path dir = MakeResults();
    std::string text = ReadFile(dir / "trials.csv");
    ASSERT_NE(text.find(from), std::string::npos) << text.substr(0, 300);
    text.replace(text.find(from), from.size(), to);
    WriteFileAtomic(dir / "trials.csv", text);
    try {
      WriteStudyReport(dir);
      ADD_FAILURE() << to << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), (dir / "trials.csv").string() + said);
    }
    EXPECT_FALSE(fs::exists(dir / "figures"));
    fs::remove_all(dir);
  }
}
