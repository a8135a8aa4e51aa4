#include "graspkit/models/file_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <unistd.h>
#include <filesystem>

#include "graspkit/models/error.hpp"

namespace fs = std::filesystem;
using namespace graspkit;

TEST(FormatNumber, RoundTripsExactly) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, -2.5e17, 123456.789}) {
    EXPECT_EQ(std::stod(FormatNumber(v)), v);
  }
  EXPECT_EQ(FormatNumber(0.5), "0.5");
  EXPECT_EQ(FormatNumber(std::nan("")), "");
}

TEST(CsvWriter, QuotesOnlyWhenNeeded) {
  CsvWriter w({"a", "b", "c"});
  w.Row().Add(1).Add("x,y").Add(0.25);
  w.Row().Add("say \"hi\"").Empty().Add(2.0);
  EXPECT_EQ(w.str(), "a,b,c\n1,\"x,y\",0.25\n\"say \"\"hi\"\"\",,2\n");
}

TEST(WriteFileAtomic, LeavesNoTemporaryAndReplaces) {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_fileio_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  WriteFileAtomic(dir / "sub" / "f.txt", "one");
  WriteFileAtomic(dir / "sub" / "f.txt", "two");
  EXPECT_EQ(ReadFile(dir / "sub" / "f.txt"), "two");
  int n = 0;
  for (auto& e : fs::directory_iterator(dir / "sub")) { (void)e; ++n; }
  EXPECT_EQ(n, 1);
  EXPECT_THROW(ReadFile(dir / "sub" / "f.txt", 2), InputError);
  fs::remove_all(dir);
}

TEST(ResolveInside, RefusesEscapes) {
  EXPECT_EQ(ResolveInside("/s/t1", "forces.csv", "trial.yaml", "forces"), fs::path("/s/t1/forces.csv"));
  EXPECT_THROW(ResolveInside("/s/t1", "../t2/forces.csv", "trial.yaml", "forces"), InputError);
  EXPECT_THROW(ResolveInside("/s/t1", "/etc/passwd", "trial.yaml", "forces"), InputError);
  EXPECT_THROW(ResolveInside("/s/t1", "a/../../b", "trial.yaml", "forces"), InputError);
}
