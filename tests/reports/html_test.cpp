#include "graspkit/reports/html.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace fs = std::filesystem;
using namespace graspkit;
using namespace graspkit::reports;

TEST(ReadCsvText, ReadsWhatCsvWriterWrites) {
  const fs::path p = fs::temp_directory_path() / ("csvtext_" + std::to_string(::getpid()) + ".csv");
  CsvWriter w({"trial", "status", "f_N"});
  w.Row().Add("t1").Add("ok").Add(0.125);
  w.Row().Add("t2").Add("forces.csv:3: index_N: \"x\" is not a number").Empty();
  w.WriteAtomic(p);
  const TextTable t = ReadCsvText(p);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.header[2], "f_N");
  EXPECT_EQ(t.rows[0][2], "0.125");
  EXPECT_EQ(t.rows[1][1], "forces.csv:3: index_N: \"x\" is not a number");
  EXPECT_EQ(t.rows[1][2], "");
  EXPECT_EQ(t.Column("status"), 1);
  EXPECT_EQ(t.Column("nope"), -1);
  WriteFileAtomic(p, "a,b\n1,2\n3\n");
  try {
    ReadCsvText(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
  }
  fs::remove(p);
}

TEST(HtmlPage, EscapesAndRecordsReferences) {
  HtmlPage page("Study <x> & y");
  TextTable t{{"a", "b"}, {{"1", "<2>"}}};
  page.Table(t, "T").Figure("figures/f.png", "F");
  const std::string s = page.str();
  EXPECT_NE(s.find("<title>Study &lt;x&gt; &amp; y</title>"), std::string::npos);
  EXPECT_NE(s.find("<td>&lt;2&gt;</td>"), std::string::npos);
  EXPECT_EQ(s.find("<script"), std::string::npos);
  EXPECT_EQ(s.find("http"), std::string::npos);
  ASSERT_EQ(page.references().size(), 2u);
  EXPECT_EQ(page.references()[1], "figures/f.svg");
}
