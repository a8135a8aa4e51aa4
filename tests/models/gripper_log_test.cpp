#include "graspkit/models/gripper_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graspkit/models/error.hpp"

using namespace graspkit;
using namespace graspkit::models;
using ::testing::HasSubstr;

namespace {
std::string Log(std::size_t n, const std::string& header = "t_s,u_V,x_mm,f_N") {
  std::string s = header + "\n";
  for (std::size_t k = 0; k < n; ++k) s += std::to_string(k * 0.001) + ",1.0," + std::to_string(k * 0.01) + ",0.0\n";
  return s;
}
template <class F>
InputError Catch(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected InputError";
  return InputError("", "");
}
}  // namespace

TEST(GripperLog, ParsesColumnsInAnyOrderAndConvertsMm) {
  std::string s = "x_mm,extra,t_s,u_V\n";
  for (int k = 0; k < 60; ++k) s += std::to_string(k) + ",9," + std::to_string(k * 0.001) + ",0.5\n";
  const GripperLog log = ParseGripperLog(s, "a.csv");
  EXPECT_EQ(log.size(), 60u);
  EXPECT_FALSE(log.has_force());
  EXPECT_DOUBLE_EQ(log.x_m[2], 2e-3);
  EXPECT_NEAR(log.dt_s, 1e-3, 1e-12);
}

TEST(GripperLog, MissingVoltageColumn) {
  const InputError e = Catch([] { ParseGripperLog(Log(60, "t_s,volts,x_mm,f_N"), "a.csv"); });
  EXPECT_EQ(e.field(), "u_V");
  EXPECT_EQ(e.line(), 1u);
  EXPECT_THAT(e.what(), HasSubstr("a.csv:1:1: u_V: missing column"));
}

// A log separated by ';' (a decimal-comma spreadsheet's export) says so, not only "missing column".
TEST(GripperLog, SemicolonSeparatedLogSaysSo) {
  const InputError e = Catch([] { ParseGripperLog("t_s;u_V;x_mm\n0;1,0;0,5\n0,001;1,0;0,5\n", "a.csv"); });
  EXPECT_EQ(e.field(), "t_s");
  EXPECT_EQ(
      std::string(e.what()),
      "a.csv:1:1: t_s: missing column (a gripper log needs t_s,u_V,x_mm[,f_N]) (one cell: the file seems "
      "separated by ';'; graspkit reads comma-separated values with '.' decimals)");
}

TEST(GripperLog, ConstantTimeNamesLine) {
  std::string s = Log(60);
  const std::string bad = "0.001000,1.0,0.5,0.0\n";  // repeats the time of the row above
  const std::size_t third = s.find('\n', s.find('\n', s.find('\n') + 1) + 1) + 1;
  s.insert(third, bad);
  const InputError e = Catch([&] { ParseGripperLog(s, "a.csv"); });
  EXPECT_EQ(e.line(), 4u);
  EXPECT_EQ(e.field(), "t_s");
  EXPECT_THAT(e.what(), HasSubstr("strictly"));
}

TEST(GripperLog, AllTimesEqual) {
  std::string s = "t_s,u_V,x_mm\n";
  for (int k = 0; k < 60; ++k) s += "0.5,1,2\n";
  EXPECT_EQ(Catch([&] { ParseGripperLog(s, "a.csv"); }).line(), 3u);
}

TEST(GripperLog, NanCellNamesLineColumnField) {
  std::string s = Log(60);
  s.replace(s.find("\n0.002000,1.0,") + 1, 14, "0.002000,nan,");
  const InputError e = Catch([&] { ParseGripperLog(s, "a.csv"); });
  EXPECT_EQ(e.line(), 4u);
  EXPECT_EQ(e.column(), 10u);
  EXPECT_EQ(e.field(), "u_V");
  EXPECT_THAT(e.what(), HasSubstr("finite"));
}

TEST(GripperLog, GarbageAndShortRows) {
  std::string s = Log(60);
  s += "0.06,1.0,0.6x,0\n";
  EXPECT_EQ(Catch([&] { ParseGripperLog(s, "a.csv"); }).field(), "x_mm");
  s = Log(60) + "0.06,1.0\n";
  EXPECT_EQ(Catch([&] { ParseGripperLog(s, "a.csv"); }).field(), "row");
}

TEST(GripperLog, ThreeSamplesAreTooFew) {
  const InputError e = Catch([] { ParseGripperLog(Log(3), "a.csv"); });
  EXPECT_THAT(e.what(), HasSubstr("only 3 samples"));
}

TEST(GripperLog, NonUniformSampling) {
  std::string s = "t_s,u_V,x_mm\n";
  for (int k = 0; k < 60; ++k) s += std::to_string(k * 0.001 + (k == 30 ? 0.0004 : 0.0)) + ",1,2\n";
  const InputError e = Catch([&] { ParseGripperLog(s, "a.csv"); });
  EXPECT_THAT(e.what(), HasSubstr("non-uniform"));
}

TEST(GripperLog, EmptyFile) { EXPECT_THROW(ParseGripperLog("", "a.csv"), InputError); }

// A UTF-8 byte-order mark before the header is skipped, as the study CSVs' reader does (it was
// read into the first column's name: "a.csv:1:1: t_s: missing column").
TEST(GripperLog, AcceptsAUtf8ByteOrderMark) {
  const GripperLog log = ParseGripperLog("\xEF\xBB\xBF" + Log(60), "a.csv");
  EXPECT_EQ(log.size(), 60u);
  EXPECT_TRUE(log.has_force());
  EXPECT_DOUBLE_EQ(log.x_m[3], 0.03e-3);
}

// A value no bench gripper reaches is refused at its line and column (u_V = 1e300 made the fit
// fail with Ceres's own text and no line).
TEST(GripperLog, RefusesMagnitudesNoGripperReaches) {
  std::string s = Log(60);
  const std::string row = "0.005000,1.0,";
  ASSERT_NE(s.find(row), std::string::npos);
  s.replace(s.find(row), row.size(), "0.005000,1e300,");
  const InputError e = Catch([&] { ParseGripperLog(s, "a.csv"); });
  EXPECT_EQ(std::string(e.what()), "a.csv:7:10: u_V: |value| above 1000 V: 1e+300");
}

// A repeated column name: the later column was taken (`t_s,u_V,x_mm,x_mm` fitted the force as x).
TEST(GripperLog, RefusesADuplicateColumn) {
  const InputError e = Catch([] { ParseGripperLog(Log(60, "t_s,u_V,x_mm,x_mm"), "a.csv"); });
  EXPECT_EQ(e.line(), 1u);
  EXPECT_EQ(e.field(), "x_mm");
  EXPECT_STREQ(e.what(), "a.csv:1:14: x_mm: duplicate column (also column 3)");
}

// A lone CR (old-Mac line ends) ran two rows together into one line's cells.
TEST(GripperLog, RefusesALoneCarriageReturn) {
  std::string s = Log(60);
  s[s.find('\n', s.find('\n') + 1)] = '\r';  // the end of line 2
  const InputError e = Catch([&] { ParseGripperLog(s, "a.csv"); });
  EXPECT_EQ(e.line(), 2u);
  EXPECT_THAT(e.what(), HasSubstr("carriage return not followed by a line feed"));
}
