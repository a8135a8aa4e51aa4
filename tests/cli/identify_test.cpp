// Golden tests of `grasp identify` on the shipped gripper logs and on bad inputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_grasp.hpp"

namespace fs = std::filesystem;

namespace {
std::string RunIdentifyCli(const std::string& args, int* rc) { return graspkit::test::RunGrasp("identify " + args, rc); }
const std::string kData = std::string(GRASPKIT_SOURCE_DIR) + "/datasets/gripper/";
fs::path Tmp() {
  const fs::path d = fs::temp_directory_path() / ("cli_identify_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
// One recording given twice counted its samples twice (std smaller by √2), or validated the fit
// on its own data; a log without f_N printed "f nan %" and wrote `f_percent: .nan`.
TEST(GraspIdentify, ALogGivenTwiceIsRefusedAndNoForceMeansNoForceFit) {
  const fs::path d = Tmp();
  int rc = -1;
  std::string out =
      RunIdentifyCli(kData + "chirp.csv " + kData + "chirp.csv --out " + (d / "m.yaml").string(), &rc);
  EXPECT_EQ(rc, 3) << out;
  EXPECT_NE(out.find("chirp.csv: logs: is the log " + kData + "chirp.csv again; give each recording once"),
            std::string::npos)
      << out;
  out = RunIdentifyCli(kData + "chirp.csv --validate " + kData + "chirp.csv --out " + (d / "m.yaml").string(),
                       &rc);
  EXPECT_EQ(rc, 3) << out;
  EXPECT_NE(out.find("chirp.csv: --validate: is the log "), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "m.yaml"));
  // Positions only: the x fit, no force fit.
  {
    std::ifstream in(kData + "chirp.csv");
    std::ofstream o(d / "x_only.csv");
    for (std::string line; std::getline(in, line);) o << line.substr(0, line.rfind(',')) << "\n";
  }
  out = RunIdentifyCli((d / "x_only.csv").string() + " --out " + (d / "m.yaml").string(), &rc);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("fit: x 99."), std::string::npos) << out;
  EXPECT_NE(out.find(" %, f - over 2500 samples"), std::string::npos) << out;
  std::ifstream m(d / "m.yaml");
  const std::string model((std::istreambuf_iterator<char>(m)), {});
  EXPECT_EQ(model.find("f_percent"), std::string::npos) << model;
  EXPECT_EQ(model.find(".nan"), std::string::npos) << model;
  fs::remove_all(d);
}

}  // namespace

TEST(GraspIdentify, FitsShippedLogsWritesModelAndPlots) {
  const fs::path d = Tmp();
  int rc = -1;
  const std::string out = RunIdentifyCli(kData + "chirp.csv " + kData + "approach.csv --validate " + kData +
                                  "validate.csv --out " + (d / "m.yaml").string() + " --plot " + (d / "plots").string(),
                              &rc);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("k_t_Nm_per_A"), std::string::npos) << out;
  EXPECT_NE(out.find("validation: x"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(d / "m.yaml"));
  for (const char* f : {"approach_fit.csv", "approach_fit_x.png", "approach_fit_f.svg", "validate_validation_x.png"})
    EXPECT_TRUE(fs::exists(d / "plots" / f)) << f;
  // Into the same --plot folder with one log: the earlier logs' curves go, other files stay.
  std::ofstream(d / "plots" / "notes_fit.csv") << "my own table\n";
  std::ofstream(d / "plots" / "notes_fit_x.png") << "not identify's\n";
  const std::string again = RunIdentifyCli(
      kData + "chirp.csv --out " + (d / "m.yaml").string() + " --plot " + (d / "plots").string(), &rc);
  EXPECT_EQ(rc, 0) << again;
  for (const char* f :
       {"chirp_fit.csv", "chirp_fit_x.png", "chirp_fit_f.svg", "notes_fit.csv", "notes_fit_x.png"})
    EXPECT_TRUE(fs::exists(d / "plots" / f)) << f;
  for (const char* f : {"approach_fit.csv", "approach_fit_x.png", "approach_fit_f.svg",
                        "validate_validation.csv", "validate_validation_x.png", "validate_validation_f.svg"})
    EXPECT_FALSE(fs::exists(d / "plots" / f)) << f;
  fs::remove_all(d);
}

TEST(GraspIdentify, BadLogIsInputErrorNamingLine) {
  const fs::path d = Tmp();
  std::ofstream(d / "short.csv") << "t_s,u_V,x_mm\n0,1,0\n0.001,1,0\n0.002,1,0\n";
  int rc = -1;
  const std::string out = RunIdentifyCli((d / "short.csv").string() + " --out " + (d / "m.yaml").string(), &rc);
  EXPECT_EQ(rc, 3) << out;
  EXPECT_NE(out.find("short.csv:4: rows: only 3 samples"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "m.yaml"));
  fs::remove_all(d);
}

// A --fit name outside FittableFingerParams() is a usage error naming the list (it was exit 3 from
// the library), and so is an empty list ("--fit ," fitted the defaults without a word).
TEST(GraspIdentify, UnknownParameterIsRefused) {
  int rc = -1;
  const std::string out = RunIdentifyCli(kData + "steps.csv --fit lead_m --out /nonexistent/m.yaml", &rc);
  EXPECT_EQ(rc, 2) << out;
  EXPECT_EQ(out.rfind("grasp: --fit: lead_m not in {R_ohm,L_H,k_t_Nm_per_A,", 0), 0u) << out;
  const std::string empty = RunIdentifyCli(kData + "steps.csv --fit , --out /nonexistent/m.yaml", &rc);
  EXPECT_EQ(rc, 2) << empty;
  EXPECT_EQ(empty.rfind("grasp: --fit: ", 0), 0u) << empty;
}
