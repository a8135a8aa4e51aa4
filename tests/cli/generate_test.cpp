// `grasp generate` stopped by a signal: nothing half-written. A stopped run left a partial study
// (16 of 100 trials, with nothing to tell it from a whole one) or a `<out>.generating.<pid>`
// folder beside the study it was replacing; and a SIGKILLed run's such folder is swept later.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "run_grasp.hpp"

namespace {

namespace fs = std::filesystem;
using graspkit::test::RunGrasp;
using graspkit::test::Slurp;

// Starts `grasp generate ARGS` in `cwd`, sends `sig` after `after_ms` and returns the wait status.
int GenerateAndSignal(const fs::path& cwd, const std::vector<std::string>& args, int sig, int after_ms) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(99);
    std::vector<char*> argv;
    std::string exe = GRASPKIT_GRASP_EXE, gen = "generate";
    argv.push_back(exe.data());
    argv.push_back(gen.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (int s : {SIGTERM, SIGINT, SIGHUP}) ::signal(s, SIG_DFL);  // ctest may run us with SIGINT ignored
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(exe.c_str(), argv.data());
    ::_exit(98);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));
  ::kill(child, sig);
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

// Either the run finished first (exit 0, a whole study: every trial has its truth.yaml) or it
// ended by the signal and left nothing (a new folder) / the old study untouched (a replacement).
TEST(GenerateCli, AStoppedRunLeavesNoPartialStudy) {
  const fs::path dir = fs::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_generate_stop";
  fs::remove_all(dir);
  fs::create_directories(dir);
  int stopped = 0;
  for (int after_ms : {150, 300, 600}) {
    SCOPED_TRACE(after_ms);
    fs::remove_all(dir / "new");
    const int st = GenerateAndSignal(
        dir,
        {"--experiment", "contact_force", "--trials", "40", "--threads", "2", "--no-video", "--out", "new"},
        after_ms == 300 ? SIGINT : SIGTERM, after_ms);
    if (WIFSIGNALED(st)) {
      ++stopped;
      EXPECT_FALSE(fs::exists(dir / "new")) << "a stopped run left a partial study";
    } else {
      ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
      int trials = 0;
      for (const auto& e : fs::directory_iterator(dir / "new"))
        if (e.is_directory()) trials += fs::exists(e.path() / "truth.yaml") ? 1 : -1000;
      EXPECT_EQ(trials, 200);  // 5 subjects × 40
    }
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find(".generating."), std::string::npos) << e.path();
  }
  // Replacing a study: a stop leaves the old one byte for byte.
  int rc = -1;
  ASSERT_EQ(
      (RunGrasp("generate --experiment contact_force --no-video --seed 3 --out old", &rc, dir.string()), rc),
      0);
  const std::string before = Slurp(dir / "old" / "S1-01" / "forces.csv");
  const int st = GenerateAndSignal(dir,
                                   {"--experiment", "contact_force", "--trials", "40", "--threads", "2",
                                    "--no-video", "--seed", "4", "--out", "old"},
                                   SIGTERM, 300);
  if (WIFSIGNALED(st)) {
    ++stopped;
    EXPECT_EQ(Slurp(dir / "old" / "S1-01" / "forces.csv"), before);
  }
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".generating."), std::string::npos) << e.path();
  std::printf("stopped %d of 4 generate runs mid-way\n", stopped);
  EXPECT_GE(stopped, 1) << "no run was stopped mid-way: the test did not test the stop";
  fs::remove_all(dir);
}

// What a SIGKILL leaves (no handler runs): `<out>.generating.<pid>` of a process that is gone is
// removed by the next run into <out>; one of a live process is not (it may still be writing).
TEST(GenerateCli, ADeadRunsGeneratingFolderIsSwept) {
  const fs::path dir = fs::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_generate_sweep";
  fs::remove_all(dir);
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  fs::create_directories(dir / ("cf.generating." + std::to_string(gone)) / "S1-01");
  fs::create_directories(dir / ("cf.generating." + std::to_string(::getpid())) / "S1-01");
  fs::create_directories(dir / "cf.generating.notapid");
  int rc = -1;
  const std::string said =
      RunGrasp("generate --experiment contact_force --no-video --trials 1 --out cf", &rc, dir.string());
  ASSERT_EQ(rc, 0) << said;
  EXPECT_FALSE(fs::exists(dir / ("cf.generating." + std::to_string(gone))));
  EXPECT_TRUE(fs::exists(dir / ("cf.generating." + std::to_string(::getpid()))));
  EXPECT_TRUE(fs::exists(dir / "cf.generating.notapid"));
  EXPECT_TRUE(fs::exists(dir / "cf" / "S1-01" / "truth.yaml"));
  fs::remove_all(dir);
}

}  // namespace
