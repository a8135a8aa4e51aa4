#include "graspkit/reports/figure.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fs = std::filesystem;
using graspkit::reports::Figure;

namespace {
fs::path TempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("graspkit_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(Figure, WritesPngOfRequestedSizeAndSvg) {
  const fs::path dir = TempDir("figure");
  std::vector<double> t, a, b;
  for (int i = 0; i < 200; ++i) {
    t.push_back(i * 0.01);
    a.push_back(std::sin(t.back() * 6.0));
    b.push_back(0.5 * std::cos(t.back() * 6.0));
  }
  Figure fig("Forces", "time [s]", "force [N]");
  fig.AddLine(t, a, "index").AddLine(t, b, "thumb").AddVLine(0.5, "t0").AddHLine(0.16, "hold").SetSize(640, 400);
  const auto files = fig.Save(dir / "forces");
  ASSERT_EQ(files.size(), 2u);
  const cv::Mat png = cv::imread(files[0].string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 640);
  EXPECT_EQ(png.rows, 400);
  // Not blank: background white, but plenty of drawn (non-white) pixels.
  cv::Mat grey;
  cv::cvtColor(png, grey, png.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey < 200), 2000);
  std::ifstream svg(files[1]);
  std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  for (auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Figure, GroupedBarsRender) {
  const fs::path dir = TempDir("bars");
  Figure fig("Patterns", "subject", "trials");
  fig.SetBars({"S1", "S2", "S3"}, {"I", "II", "III"}, {{3, 4, 5}, {1, 0, 2}, {2, 2, 1}});
  const auto files = fig.Save(dir / "bars");
  const cv::Mat png = cv::imread(files[0].string());
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 900);
  fs::remove_all(dir);
}

// Tick numbers are written in full: PLplot's "(x10^-2)" factor sat above the frame, cut off, and
// identify's ±0.04 N force axis read ±4 N.
TEST(Figure, TickNumbersInFullWithTheirStepsDecimals) {
  EXPECT_DOUBLE_EQ(graspkit::reports::TickStep(0.08), 0.02);
  EXPECT_DOUBLE_EQ(graspkit::reports::TickStep(2.5), 0.5);
  EXPECT_DOUBLE_EQ(graspkit::reports::TickStep(10), 2);
  EXPECT_DOUBLE_EQ(graspkit::reports::TickStep(45000), 10000);
  EXPECT_EQ(graspkit::reports::TickText(0.04, 0.02), "0.04");
  EXPECT_EQ(graspkit::reports::TickText(-0.02, 0.02), "-0.02");
  EXPECT_EQ(graspkit::reports::TickText(-1.4e-17, 0.02), "0.00");
  EXPECT_EQ(graspkit::reports::TickText(1.5, 0.5), "1.5");
  EXPECT_EQ(graspkit::reports::TickText(2, 0.5), "2.0");
  EXPECT_EQ(graspkit::reports::TickText(25000, 5000), "25000");
  EXPECT_EQ(graspkit::reports::TickText(4, 2), "4");
  EXPECT_EQ(graspkit::reports::TickText(3e-5, 1e-5), "0.00003");
}

TEST(Figure, EmptyFigureIsRefused) {
  Figure fig("x", "a", "b");
  EXPECT_THROW(fig.Save(fs::temp_directory_path() / "never"), std::runtime_error);
}
