// Golden CLI test of `grasp simulate`: the real binary with its shipped defaults and on a bad
// scenario.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "run_grasp.hpp"
#include "usage_errors.hpp"

namespace {

int RunGrasp(const std::string& args) {
  const std::string cmd = std::string(GRASPKIT_GRASP_EXE) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using graspkit::test::Slurp;

TEST(SimulateCli, ShippedDefaultsRunAndWriteTheOutputs) {
  const auto out = std::filesystem::temp_directory_path() / "graspkit_cli_simulate";
  std::filesystem::remove_all(out);
  ASSERT_EQ(RunGrasp("simulate --no-figures --out " + out.string()), 0);
  const std::string metrics = Slurp(out / "metrics.csv");
  EXPECT_EQ(metrics.rfind("scenario,status,message,t_reached_s,first_finger,t_contact1_s", 0), 0u);
  EXPECT_NE(metrics.find("\ndefault,ok,"), std::string::npos) << metrics;
  const std::string ts = Slurp(out / "timeseries.csv");
  EXPECT_EQ(ts.rfind("t_s,mode,x1_mm,x2_mm,tip1_mm,tip2_mm,v1_mm_s,v2_mm_s,d1_mm,d2_mm,f1_N,f2_N", 0), 0u);
  EXPECT_NE(ts.find(",grip,"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out / "events.csv"));
  // The shipped files give the same run as the built-in defaults.
  const auto out2 = out / "files";
  const std::string dir = GRASPKIT_SOURCE_DIR "/control/defaults/";
  ASSERT_EQ(RunGrasp("simulate --no-figures --gains " + dir + "gains.yaml --scenario " + dir + "scenario.yaml --out " +
                out2.string()),
            0);
  EXPECT_EQ(Slurp(out2 / "timeseries.csv"), ts);
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
  return f;
}

// --integrator picks the time stepper; the metrics name it, and the figures of merit agree.
TEST(SimulateCli, IntegratorOptionSelectsTheStepperAndAgrees) {
  const auto out = std::filesystem::temp_directory_path() / "graspkit_cli_simulate_integrators";
  std::filesystem::remove_all(out);
  std::vector<std::vector<std::string>> rows;
  for (const char* name : {"bdf", "adams", "erk", "rk4"}) {
    ASSERT_EQ(RunGrasp(std::string("simulate --no-figures --integrator ") + name + " --out " +
                       (out / name).string()),
              0)
        << name;
    std::stringstream m(Slurp(out / name / "metrics.csv"));
    std::string header, row;
    std::getline(m, header);
    std::getline(m, row);
    const auto h = SplitCsvLine(header);
    rows.push_back(SplitCsvLine(row));
    ASSERT_EQ(rows.back().size(), h.size()) << name;
    EXPECT_EQ(h.back(), "integrator");
    EXPECT_EQ(rows.back().back(), name);
    EXPECT_EQ(h[5], "t_contact1_s");
  }
  // Contact instants: the tolerance-controlled ones at rtol 1e-6 and RK4 at 0.2 ms agree to 1 µs.
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_NEAR(std::stod(rows[k][5]), std::stod(rows[0][5]), 1e-6) << rows[k].back();
    EXPECT_NEAR(std::stod(rows[k][6]), std::stod(rows[0][6]), 1e-6) << rows[k].back();
  }
  EXPECT_EQ(RunGrasp("simulate --no-figures --integrator euler --out " + (out / "euler").string()), 2);
  EXPECT_FALSE(std::filesystem::exists(out / "euler" / "metrics.csv"));
}

// A tolerance or step the chosen integrator does not use is said on stderr (it ran silently);
// the run is the same as without it, and exits 0 (a scripted sweep over integrators may pass both).
TEST(SimulateCli, AnOptionTheIntegratorDoesNotUseIsSaid) {
  const auto out = std::filesystem::temp_directory_path() / "graspkit_cli_simulate_unused";
  std::filesystem::remove_all(out);
  int rc = -1;
  const std::string rk4 = graspkit::test::RunGrasp(
      "simulate --no-figures --integrator rk4 --rtol 1e-8 --out '" + (out / "rk4").string() + "'", &rc);
  EXPECT_EQ(rc, 0) << rk4;
  EXPECT_EQ(rk4.rfind("grasp: note: --rtol is not used by rk4 (a fixed step, --rk4-step)\n", 0), 0u) << rk4;
  const std::string bdf = graspkit::test::RunGrasp(
      "simulate --no-figures --rk4-step 1e-4 --out '" + (out / "bdf").string() + "'", &rc);
  EXPECT_EQ(rc, 0) << bdf;
  EXPECT_EQ(bdf.rfind("grasp: note: --rk4-step is not used by bdf (its steps follow --rtol)\n", 0), 0u)
      << bdf;
  const std::string plain = graspkit::test::RunGrasp(
      "simulate --no-figures --rtol 1e-6 --out '" + (out / "plain").string() + "'", &rc);
  EXPECT_EQ(rc, 0) << plain;
  EXPECT_EQ(plain.find("note:"), std::string::npos) << plain;
  // The unused value changed nothing: the same events and time series as the run without it.
  EXPECT_EQ(Slurp(out / "bdf" / "events.csv"), Slurp(out / "plain" / "events.csv"));
  EXPECT_EQ(Slurp(out / "bdf" / "timeseries.csv"), Slurp(out / "plain" / "timeseries.csv"));
  std::filesystem::remove_all(out);
}

TEST(SimulateCli, NonsenseScenarioIsAnInputError) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_cli_simulate_bad";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "format: grasp-scenario/1\nobject: {mass_g: -50}\n";
  EXPECT_EQ(RunGrasp("simulate --no-figures --scenario " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string()), 3);
  // One line naming the file, the value's line, its key path and the value; nothing written.
  std::ofstream(dir / "gains.yaml")
      << "format: grasp-gains/1\ncontroller: {period_s: 0.01}\ngrip:\n  target_N: -1.6\n";
  int rc = 0;
  const std::string out =
      graspkit::test::RunGrasp("simulate --no-figures --gains gains.yaml --out out2", &rc, dir.string());
  EXPECT_EQ(rc, 3);
  EXPECT_EQ(out, "grasp: gains.yaml:4: grip.target_N: must be finite and > 0, got -1.6\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out2"));
}

// A valid but absurd scenario (a 1e-200 g object) makes CVODE fail at the first contact: the
// message must blame the scenario, which the shipped gains and model cannot run either, not the
// gains; exit 1 and metrics.csv holds the same message.
TEST(SimulateCli, AFailureIsBlamedOnTheScenarioWhenTheShippedGainsFailOnItToo) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_cli_simulate_feather";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "feather.yaml")
      << "format: grasp-scenario/1\nname: feather\nobject: {mass_g: 1e-200}\n";
  int rc = -1;
  const std::string out =
      graspkit::test::RunGrasp("simulate --no-figures --scenario " + (dir / "feather.yaml").string() +
                                   " --out " + (dir / "out").string(),
                               &rc);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("feather: solver_failed: CVODE CV_CONV_FAILURE"), std::string::npos) << out;
  EXPECT_NE(out.find("at t = 0.7198"), std::string::npos) << out;  // the first contact (0.719808 s)
  // The failure is one line on stderr, said by grasp (it was on stdout among the results).
  const std::string err =
      graspkit::test::RunGrasp("simulate --no-figures --scenario " + (dir / "feather.yaml").string() +
                                   " --out " + (dir / "out").string(),
                               &rc, "", /*stderr_only=*/true);
  EXPECT_EQ(err.rfind("grasp: run feather: solver_failed: CVODE CV_CONV_FAILURE", 0), 0u) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err;
  EXPECT_NE(
      out.find(" s (of 3 s); these are the shipped default gains and finger model, which run "
               "the default scenario: this scenario is out of the simulator's reach, check it for an extreme "
               "value"),
      std::string::npos)
      << out;
  EXPECT_EQ(out.find("gains are probably unstable"), std::string::npos) << out;
  EXPECT_NE(Slurp(dir / "out" / "metrics.csv").find("this scenario is out of the simulator's reach"),
            std::string::npos);
}

// A run cut short before both fingers touch says so instead of printing an empty lag; the
// default grasp's first contact is finger 2's at 0.7198 s, finger 1's at 0.7620 s.
TEST(SimulateCli, ASweepSummarySaysWhichFingersTouched) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_cli_simulate_short";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.yaml")
      << "format: grasp-scenarios/1\nscenarios:\n  - {name: none, duration_s: 0.5}\n"
         "  - {name: one, duration_s: 0.74}\n  - {name: both, duration_s: 1}\n";
  int rc = -1;
  std::string out =
      graspkit::test::RunGrasp("simulate --no-figures --sweep s.yaml --out out", &rc, dir.string());
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("none: ok  no contact  object 0 mm  grip not reached"), std::string::npos) << out;
  EXPECT_NE(out.find("one: ok  finger 2 touched at 0.72 s, finger 1 did not touch  object 0 mm"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("both: ok  lag 42.22 ms  dv 4.13 mm/s"), std::string::npos) << out;
}

// A folder simulated into again holds the new run's files only: after a sweep with figures, a
// single run with --no-figures kept the sweep's folders and the figures of the sweep beside its
// own CSV files. A sweep entry that now fails keeps no time series of an earlier run.
TEST(SimulateCli, SimulatingAgainIntoAFolderLeavesNothingOfTheEarlierRun) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_cli_simulate_again";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "format: grasp-scenarios/1\nscenarios:\n  - {name: a, duration_s: 0.3}\n"
                                   "  - {name: b, duration_s: 0.3}\n";
  int rc = -1;
  std::string said = graspkit::test::RunGrasp("simulate --sweep s.yaml --out out", &rc, dir.string());
  ASSERT_EQ(rc, 0) << said;
  ASSERT_TRUE(std::filesystem::exists(dir / "out" / "b" / "timeseries.csv"));
  ASSERT_TRUE(std::filesystem::exists(dir / "out" / "forces.png"));
  std::ofstream(dir / "out" / "notes.txt") << "mine\n";  // not ours: it stays
  said = graspkit::test::RunGrasp("simulate --no-figures --out out", &rc, dir.string());
  ASSERT_EQ(rc, 0) << said;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir / "out"))
    files.push_back(std::filesystem::relative(e.path(), dir / "out").string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"events.csv", "metrics.csv", "notes.txt", "timeseries.csv"}));
  // A sweep whose entry b cannot run (a negative mass): b/ holds nothing of the first sweep.
  said = graspkit::test::RunGrasp("simulate --no-figures --sweep s.yaml --out out2", &rc, dir.string());
  ASSERT_EQ(rc, 0) << said;
  std::ofstream(dir / "s.yaml") << "format: grasp-scenarios/1\nscenarios:\n  - {name: a, duration_s: 0.3}\n"
                                   "  - {name: b, duration_s: 0.3, object: {mass_g: -1}}\n";
  said = graspkit::test::RunGrasp("simulate --no-figures --sweep s.yaml --out out2", &rc, dir.string());
  EXPECT_EQ(rc, 1) << said;
  EXPECT_TRUE(std::filesystem::exists(dir / "out2" / "a" / "timeseries.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out2" / "b")) << said;
  std::filesystem::remove_all(dir);
}

// An option value out of its range is a usage error (exit 2, as the README says) naming the option,
// its value and the bounds as written, before anything is read or written; the bounds are the
// library's own (SimOptions::IsValid), which still refuses them with exit 3 for a caller of the API.
TEST(SimulateCli, OptionValuesOutOfRangeAreUsageErrorsNamingTheOption) {
  const auto dir = std::filesystem::temp_directory_path() / "graspkit_cli_simulate_options";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  graspkit::test::ExpectUsageErrors(
      "simulate --no-figures",
      {
          {"--jobs -2", "--jobs: Value -2 is below 0"},
          {"--rtol 0.1", "--rtol: Value 0.1 not in [1e-14, 0.01]"},
          {"--rtol nan", "--rtol: Value nan is not a finite number"},
          {"--rk4-step 0", "--rk4-step: Value 0 not in [1e-07, 0.01]"},
          {"--output-dt 1e-9", "--output-dt: Value 1e-9 is neither 0 nor at least 1e-06"},
          {"--output-dt -0.001", "--output-dt: Value -0.001 is neither 0 nor at least 1e-06"},
          // inf passed ">= 1e-6" and wrote a timeseries.csv of its header alone, like 0.
          {"--output-dt inf", "--output-dt: Value inf is not a finite number"},
          {"--jobs inf", "--jobs: Value inf is not a finite number"},
      },
      "--out out", dir.string());
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // The bounds themselves are accepted, and 0 writes a timeseries.csv of its header alone.
  int rc = -1;
  const std::string out = graspkit::test::RunGrasp(
      "simulate --no-figures --output-dt 0 --rtol 0.01 --out out", &rc, dir.string());
  EXPECT_EQ(rc, 0) << out;
  const std::string series = Slurp(dir / "out" / "timeseries.csv");
  EXPECT_EQ(std::count(series.begin(), series.end(), '\n'), 1) << series.substr(0, 200);
  EXPECT_EQ(series.rfind("t_s,mode,", 0), 0u);
}

}  // namespace
