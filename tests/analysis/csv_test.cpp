// The strict CSV reader: every rejection of the bad-input corpus (tests/data/bad/), the accepted
// dialect (BOM, CRLF, quoted header, trailing blank lines) and exact round-trips.
#include "graspkit/analysis/csv.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "graspkit/analysis/study_io.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

using namespace graspkit;
using namespace graspkit::analysis;

namespace {

const std::string kBad = GRASPKIT_SOURCE_DIR "/tests/data/bad/";

ForcesSpec Forces100Hz() {
  ForcesSpec f;
  f.rate_hz = 100;
  f.index.column = "index_N";
  f.thumb.column = "thumb_N";
  return f;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

struct BadCase {
  const char* file;      // under tests/data/bad/
  const char* expected;  // the message from the file name on: file:line[:col]: field: what
};

// One row per rejection the issue lists (and a few more); read as a forces.csv at 100 Hz,
// or with ReadMarkers / ReadLeds (a 30 fps camera) for files under markers/ and leds/.
const BadCase kCases[] = {
    {"csv/empty.csv", "empty.csv:1:1: empty file; expected a header row naming the columns"},
    {"csv/blank_only.csv", "blank_only.csv:1:1: empty file"},
    {"csv/header_only.csv", "header_only.csv:2: file has 0 data rows; expected at least 2"},
    {"csv/one_row.csv", "one_row.csv:3: file has 1 data row; expected at least 2"},
    {"csv/non_numeric.csv", "non_numeric.csv:4:6: index_N: expected a number, got 'abc'"},
    {"csv/nan.csv", "nan.csv:4:6: index_N: NaN and infinity are not allowed; expected a finite number"},
    {"csv/inf.csv", "inf.csv:4:10: thumb_N: NaN and infinity are not allowed"},
    {"csv/infinity_quoted.csv", "infinity_quoted.csv:4:6: index_N: NaN and infinity are not allowed"},
    {"csv/out_of_range.csv", "out_of_range.csv:4:6: index_N: number out of range: '1e400'"},
    // Finite but beyond any gauge or image (it made an inf SD / displacement further on).
    {"csv/huge_force.csv",
     "huge_force.csv:4:6: index_N: |value| above 1e+06, no recording holds that: '1e308'"},
    {"markers/huge_px.csv", "huge_px.csv:3:13: x_px: |value| above 1e+06, no recording holds that: '1e300'"},
    {"csv/trailing_garbage.csv", "trailing_garbage.csv:4:6: index_N: expected a number, got '1.5x'"},
    {"csv/leading_space.csv", "leading_space.csv:4:6: index_N: expected a number, got ' 1.5'"},
    {"csv/leading_plus.csv", "leading_plus.csv:4:6: index_N: expected a number, got '+1.5'"},
    {"csv/empty_cell.csv", "empty_cell.csv:4:6: index_N: empty cell; expected a number"},
    {"csv/missing_column.csv", "missing_column.csv:1: thumb_N: missing column; the header has: t_s, index_N"},
    // Another separator (a decimal-comma spreadsheet writes ';'): the header reads as one cell.
    {"csv/semicolon_separated.csv",
     "semicolon_separated.csv:1: t_s: missing column; the header has: t_s;index_N;thumb_N (one cell: the "
     "file "
     "seems separated by ';'; graspkit reads comma-separated values with '.' decimals)"},
    {"csv/tab_separated.csv",
     "tab_separated.csv:1: t_s: missing column; the header has: t_s\\tindex_N\\tthumb_N (one cell: the file "
     "seems separated by tabs; graspkit reads comma-separated values with '.' decimals)"},
    {"csv/space_separated.csv",
     "space_separated.csv:1: t_s: missing column; the header has: t_s index_N thumb_N (one cell: the file "
     "seems separated by spaces; graspkit reads comma-separated values with '.' decimals)"},
    {"csv/duplicate_column.csv", "duplicate_column.csv:1:21: index_N: duplicate column (also column 2)"},
    {"csv/duplicate_quoted_column.csv",
     "duplicate_quoted_column.csv:1:23: thumb_N: duplicate column (also column 2)"},
    {"csv/empty_header_name.csv", "empty_header_name.csv:1:5: empty column name in the header (column 2)"},
    {"csv/ragged_short.csv", "ragged_short.csv:4:9: row has 2 cells; the header has 3"},
    {"csv/ragged_long.csv", "ragged_long.csv:4:13: row has more cells than the header's 3"},
    {"csv/time_repeated.csv",
     "time_repeated.csv:4:1: t_s: must be strictly increasing: 0.01 follows 0.01 on line 3"},
    {"csv/time_decreasing.csv",
     "time_decreasing.csv:5:1: t_s: must be strictly increasing: 0.015 follows 0.02 on line 4"},
    {"csv/rate_mismatch.csv", "rate_mismatch.csv:3: t_s: sample rate is 101.999 Hz"},
    {"csv/blank_line_inside.csv", "blank_line_inside.csv:4:1: blank line inside the data"},
    {"csv/lone_cr.csv", "lone_cr.csv:2:6: carriage return not followed by a line feed"},
    {"csv/unterminated_quote.csv", "unterminated_quote.csv:1:21: line break inside a quoted cell"},
    {"csv/quote_in_unquoted.csv", "quote_in_unquoted.csv:1:8: quote inside an unquoted cell"},
    {"csv/newline_in_quotes.csv", "newline_in_quotes.csv:2:9: note: line break inside a quoted cell"},
    {"markers/duplicate_marker.csv",
     "duplicate_marker.csv:4: marker: marker 'o1' appears twice in frame 0 (also line 2)"},
    {"markers/frame_decreasing.csv",
     "frame_decreasing.csv:4:1: frame: must not decrease: 0 follows 1 on line 3"},
    {"markers/frame_not_integer.csv", "frame_not_integer.csv:3:1: frame: expected an integer, got '1.5'"},
    {"markers/frame_negative.csv", "frame_negative.csv:2: frame: expected a frame number from 0"},
    // Frame 1e8 passed, and the analysis, holding every frame up to it, ran out of memory.
    {"markers/frame_huge.csv",
     "frame_huge.csv:3: frame: expected a frame number from 0 to 199999 (a trial holds at most 200000 "
     "frames)"},
    {"markers/frame_time_differs.csv",
     "frame_time_differs.csv:3: t_s: rows of one frame must have the same t_s"},
    {"markers/missing_quality.csv", "missing_quality.csv:1: quality: missing column"},
    // One corrupt frame number sized every marker's series by it (15 GB, no end in sight).
    {"markers/frame_far_from_time.csv",
     "frame_far_from_time.csv:4: frame: frame 100000 is at 3333.33 s by camera.fps 30, but its t_s "
     "is 0.0667 s"},
    {"leds/frame_far_from_time.csv",
     "frame_far_from_time.csv:3: frame: frame 300 is at 10 s by camera.fps 30"},
    {"leds/on_not_binary.csv", "on_not_binary.csv:3: on: expected 0 or 1, got 2"},
    {"leds/on_not_integer.csv", "on_not_integer.csv:2:18: on: expected an integer, got '0.5'"},
};

// One test over the whole table (not one ctest process per file: the suite runs twice in CI).
TEST(Csv, BadCorpusIsRejectedWithFileLineColumnAndField) {
  for (const BadCase& c : kCases) {
    SCOPED_TRACE(c.file);
    const std::string path = kBad + c.file;
    const std::string name(c.file);
    const std::string msg = ErrorOf([&] {
      if (name.rfind("markers/", 0) == 0)
        ReadMarkers(path, 30.0);
      else if (name.rfind("leds/", 0) == 0)
        ReadLeds(path, 30.0);
      else
        ReadForceLog(Forces100Hz(), path);
    });
    EXPECT_NE(msg.find(c.expected), std::string::npos) << "got: " << msg;
    EXPECT_EQ(msg.rfind(path, 0), 0u) << "message must start with the file: " << msg;
  }
}

TEST(Csv, SizeLimitIsEnforcedBeforeParsing) {
  CsvOptions o;
  o.columns = {{"t_s"}};
  o.max_bytes = 100;
  const std::string msg = ErrorOf([&] { ReadCsv(kBad + "csv/too_large.csv", o); });
  EXPECT_NE(msg.find("over the limit of 100 bytes"), std::string::npos) << msg;
  EXPECT_NE(ErrorOf([&] { ParseCsv(std::string(200, 'a'), "mem.csv", o); }).find("over the limit"), std::string::npos);
  // Accepted with the default limit.
  EXPECT_NO_THROW(ReadForceLog(Forces100Hz(), kBad + "csv/too_large.csv"));
}

TEST(Csv, TooManyColumnsAndLongTextAreRefused) {
  CsvOptions o;
  o.columns = {{"name", CsvKind::kText}};
  o.max_columns = 3;
  EXPECT_NE(ErrorOf([&] { ParseCsv("a,b,c,d\n1,2,3,4\n", "m.csv", o); }).find("more than 3 columns"), std::string::npos);
  o.max_columns = 10;
  o.max_text_bytes = 4;
  EXPECT_NE(ErrorOf([&] { ParseCsv("name\nabcdef\n", "m.csv", o); }).find("m.csv:2:1: name: text cell longer than 4"),
            std::string::npos);
}

TEST(Csv, AcceptsBomCrlfQuotedHeaderTrailingBlankLines) {
  CsvOptions o;
  o.columns = {{"t_s", CsvKind::kNumber, CsvOrder::kStrictlyIncreasing}, {"x"}, {"name", CsvKind::kText}};
  const std::string text =
      "\xEF\xBB\xBF\"t_s\",\"x\",\"na\"\"me\",name,skip\r\n"
      "0,1.5,q,\"a,b\",\"s\"\"kip\"\r\n"
      "0.5,-2e-3,q,plain,\r\n"
      "\r\n\r\n";
  const CsvTable t = ParseCsv(text, "w.csv", o);
  ASSERT_EQ(t.rows, 2u);
  EXPECT_EQ(t.header, (std::vector<std::string>{"t_s", "x", "na\"me", "name", "skip"}));
  EXPECT_EQ(t.numbers[0], (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(t.numbers[1], (std::vector<double>{1.5, -2e-3}));
  EXPECT_EQ(t.texts[2], (std::vector<std::string>{"a,b", "plain"}));
  // No final newline, quoted numbers, an exponent without a fraction.
  const CsvTable u = ParseCsv("t_s,x,name\n\"1\",1E3,z", "u.csv", o);
  EXPECT_EQ(u.numbers[1], (std::vector<double>{1000.0}));
  EXPECT_EQ(u.texts[2], (std::vector<std::string>{"z"}));
  // Trailing lines of spaces or tabs are blank lines too (an editor's leftovers), at the end of the
  // file with or without a final line end; inside the data they are refused like a blank line.
  const CsvTable w = ParseCsv("t_s,x,name\n0,1,a\n1,2,b\n  \n\t\r\n \t", "w.csv", o);
  EXPECT_EQ(w.rows, 2u);
  EXPECT_EQ(w.numbers[1], (std::vector<double>{1.0, 2.0}));
  const std::string inside = ErrorOf([&] { ParseCsv("t_s,x,name\n0,1,a\n \t\n1,2,b\n", "i.csv", o); });
  EXPECT_NE(inside.find("i.csv:3:1: blank line inside the data"), std::string::npos) << inside;
  // Spaces before a number are still refused (the reader is strict about cells).
  EXPECT_NE(ErrorOf([&] {
              ParseCsv("t_s,x,name\n0, 1,a\n1,2,b\n", "s.csv", o);
            }).find("expected a number, got ' 1'"),
            std::string::npos);
}

TEST(Csv, OptionalColumnsAndOptionBugs) {
  CsvOptions o;
  o.columns = {{"a"}, {"b", CsvKind::kNumber, CsvOrder::kAny, false}};
  const CsvTable t = ParseCsv("a\n1\n", "o.csv", o);
  EXPECT_TRUE(t.present[0]);
  EXPECT_FALSE(t.present[1]);
  EXPECT_TRUE(t.numbers[1].empty());
  o.columns.push_back({"a"});
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(ParseCsv("a\n1\n", "o.csv", o), std::invalid_argument);
}

TEST(Csv, IntegerColumnsAreExactAndBounded) {
  CsvOptions o;
  o.columns = {{"frame", CsvKind::kInteger}};
  EXPECT_EQ(ParseCsv("frame\n-3\n9007199254740991\n", "i.csv", o).numbers[0][1], 9007199254740991.0);
  EXPECT_NE(ErrorOf([&] { ParseCsv("frame\n9007199254740993\n", "i.csv", o); }).find("integer out of range"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseCsv("frame\n99999999999999999999\n", "i.csv", o); }).find("integer out of range"),
            std::string::npos);
}

TEST(Csv, NumbersRoundTripExactlyThroughCsvWriter) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  CsvWriter w({"t_s", "v"});
  std::vector<double> v;
  for (int i = 0; i < 2000; ++i) {
    double x = u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20);
    if (i == 0) x = 5e-324;  // denormal
    if (i == 1) x = -0.0;
    v.push_back(x);
    w.Row().Add(i * 0.001).Add(x);
  }
  CsvOptions o;
  o.columns = {{"t_s", CsvKind::kNumber, CsvOrder::kStrictlyIncreasing}, {"v"}};
  o.rate_hz = 1000;
  o.rate_column = "t_s";
  const CsvTable t = ParseCsv(w.str(), "rt.csv", o);
  ASSERT_EQ(t.rows, v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(t.numbers[1][i], v[i]) << i;
    EXPECT_EQ(std::signbit(t.numbers[1][i]), std::signbit(v[i])) << i;
  }
}

TEST(Csv, RateWithinOnePercentIsAcceptedAndMedianIgnoresADropout) {
  // 0.9 % off and one dropped sample: accepted.
  std::string text = "t_s,index_N,thumb_N\n";
  for (int i = 0; i < 50; ++i) {
    if (i == 20) continue;
    text += FormatNumber(i / 100.9) + ",1,2\n";
  }
  const auto dir = std::filesystem::temp_directory_path() / ("graspkit_rate_" + std::to_string(::getpid()));
  WriteFileAtomic(dir / "f.csv", text);
  EXPECT_NO_THROW(ReadForceLog(Forces100Hz(), dir / "f.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
