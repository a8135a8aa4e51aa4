#include "graspkit/models/file_io.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cmath>
#include <cstdlib>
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
  // Header cells alike (condition keys from trial.yaml name trials.csv columns).
  CsvWriter h({"trial", "a,b", "q\"x"});
  h.Row().Add("t").Add(1).Add(2);
  EXPECT_EQ(h.str(), "trial,\"a,b\",\"q\"\"x\"\nt,1,2\n");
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

// Output paths are checked before any work, without creating anything, and a path that cannot be
// a folder is an InputError naming the path as given, the field and the obstacle.
namespace {
// The InputError message of a check, or "no error".
template <class F>
std::string Refusal(F check) {
  try {
    check();
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}
}  // namespace

TEST(OutputPaths, AFileInTheWayIsNamedAndNothingIsCreated) {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_outpaths_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteFileAtomic(dir / "afile", "x");
  const std::string d = dir.string();
  // Fine: an existing folder, a new folder, a new folder several levels below an existing one.
  EXPECT_NO_THROW(CheckOutputFolder(dir, "--out"));
  EXPECT_NO_THROW(CheckOutputFolder(dir / "new" / "deeper", "--out"));
  EXPECT_NO_THROW(CheckOutputFile(dir / "new" / "gains.yaml", "--out"));
  EXPECT_FALSE(fs::exists(dir / "new"));  // checking creates nothing
  EXPECT_EQ(Refusal([&] { CheckOutputFolder(dir / "afile", "--out"); }),
            d + "/afile: --out: exists and is not a folder");
  EXPECT_EQ(Refusal([&] { CheckOutputFolder(dir / "afile" / "sub" / "x", "--out"); }),
            d + "/afile/sub/x: --out: " + d + "/afile is a file, not a folder");
  EXPECT_EQ(Refusal([&] { CheckOutputFile(dir, "--out"); }),
            d + ": --out: is a folder; expected a file name");
  EXPECT_EQ(Refusal([&] { CheckOutputFile(dir / "afile" / "g.yaml", "out"); }),
            d + "/afile/g.yaml: out: " + d + "/afile is a file, not a folder");
  EXPECT_EQ(Refusal([&] { CheckOutputFolder("", "out"); }), "options: out: an output folder is required");
  // Creating: the same refusals, and the folder when it can be made.
  EXPECT_EQ(Refusal([&] { CreateOutputFolder(dir / "afile" / "s", "out"); }),
            d + "/afile/s: out: " + d + "/afile is a file, not a folder");
  CreateOutputFolder(dir / "made" / "here", "out");
  EXPECT_TRUE(fs::is_directory(dir / "made" / "here"));
  // A write below a file says which path could not get its folder (it was a std::filesystem error).
  EXPECT_EQ(Refusal([&] { WriteFileAtomic(dir / "afile" / "t.csv", "y"); }),
            d + "/afile/t.csv: cannot create its folder " + d + "/afile: Not a directory");
  EXPECT_TRUE(fs::is_empty(dir / "made" / "here"));
  // The write probe (in the nearest existing folder) leaves nothing behind.
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().rfind(".graspkit-probe", 0), std::string::npos) << e.path();
  fs::remove_all(dir);
}

// A folder where no file can be made is refused before the run, even for root (access(W_OK) said
// yes to root on /proc, and `tune --out /proc/gains.yaml` failed after tuning, naming a temp file).
TEST(OutputPaths, AFolderThatTakesNoFilesIsRefusedUpFront) {
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no procfs";
  EXPECT_EQ(Refusal([] {
              CheckOutputFile("/proc/gains.yaml", "--out");
            }).rfind("/proc/gains.yaml: --out: cannot write into /proc (", 0),
            0u);
  EXPECT_EQ(Refusal([] {
              CheckOutputFolder("/proc/results", "--out");
            }).rfind("/proc/results: --out: cannot write into /proc (", 0),
            0u);
  // The write itself names the file asked for, not its temporary.
  EXPECT_EQ(Refusal([] {
              WriteFileAtomic("/proc/gains.yaml", "x");
            }).rfind("/proc/gains.yaml: cannot be written (creating gains.yaml.tmp.", 0),
            0u);
}

// A cut-off run's folder holds only that run's own files; anything else (another file, a
// sub-folder) makes it someone else's folder. analyze/merge and generate gripper both ask this.
TEST(HoldsOnlyFiles, OnlyRegularFilesOfTheGivenNames) {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_holdsonly_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  EXPECT_FALSE(HoldsOnlyFiles(dir, {"a.csv"}));  // not there
  fs::create_directories(dir);
  EXPECT_TRUE(HoldsOnlyFiles(dir, {"a.csv"}));  // empty
  WriteFileAtomic(dir / "a.csv", "x");
  WriteFileAtomic(dir / "b.csv", "x");
  EXPECT_TRUE(HoldsOnlyFiles(dir, {"a.csv", "b.csv", "c.csv"}));
  EXPECT_FALSE(HoldsOnlyFiles(dir, {"a.csv"}));
  EXPECT_FALSE(HoldsOnlyFiles(dir / "a.csv", {"a.csv"}));  // a file, not a folder
  fs::create_directories(dir / "c.csv");                   // the right name, but a folder
  EXPECT_FALSE(HoldsOnlyFiles(dir, {"a.csv", "b.csv", "c.csv"}));
  fs::remove_all(dir);
}

TEST(IsSameOrInside, ResolvedPartsAndNothingForAnEmptyPath) {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_inside_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "a" / "b");
  EXPECT_TRUE(IsSameOrInside(dir / "a", dir / "a"));
  EXPECT_TRUE(IsSameOrInside(dir / "a" / "b" / "new.csv", dir / "a"));  // need not exist
  EXPECT_TRUE(IsSameOrInside(dir / "a" / "b" / ".." / "x", dir / "a/"));
  EXPECT_FALSE(IsSameOrInside(dir / "ab", dir / "a"));  // a name prefix is not a folder prefix
  EXPECT_FALSE(IsSameOrInside(dir / "a", dir / "a" / "b"));
  fs::create_directory_symlink(dir / "a" / "b", dir / "link");
  EXPECT_TRUE(IsSameOrInside(dir / "link" / "f", dir / "a"));
  EXPECT_FALSE(IsSameOrInside(dir / "a", ""));  // "" resolved to "" and held every path
  EXPECT_FALSE(IsSameOrInside("", dir));
  fs::create_directory_symlink(dir / "loop2", dir / "loop1");  // a link loop resolves to nothing
  fs::create_directory_symlink(dir / "loop1", dir / "loop2");
  EXPECT_FALSE(IsSameOrInside(dir / "out", dir / "loop1"));
  EXPECT_FALSE(IsSameOrInside(dir / "loop1" / "x", dir / "a"));
  fs::remove_all(dir);
}

// An InputError is one line whatever the input held: control characters from a file are escaped
// (a sweep name "x<LF>y" printed the message on two lines; a NUL byte in a cell cut it short).
// UTF-8 passes as it is.
TEST(InputError, EscapesControlCharactersKeepsUtf8) {
  const std::string nul("a\0b", 3);
  const InputError e("f.csv", 3, "name", "'x\ny' and '" + nul + "', tab\there, σ ± 1");
  EXPECT_EQ(std::string(e.what()), "f.csv:3: name: 'x\\ny' and 'a\\x00b', tab\\there, σ ± 1");
  EXPECT_EQ(e.message(), "'x\ny' and '" + nul + "', tab\there, σ ± 1");  // the parts stay as given
  EXPECT_EQ(std::string(InputError("a\rb.yaml", "bell\x07").what()), "a\\rb.yaml: bell\\x07");
}

// A temporary under a TempFileGuard is removed when a signal stops the process, which then ends
// by that signal (a stopped tune or analyze left gains.yaml.tmp.<pid> or figure temporaries).
TEST(TempFileGuard, ASignalRemovesTheGuardedTemporaryAndEndsTheProcess) {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_tmpguard_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path guarded = dir / "gains.yaml.tmp.1", released = dir / "other.tmp.1", kept = dir / "kept.csv";
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    for (const auto& p : {guarded, released, kept}) WriteFileAtomic(p, "x");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int s : {SIGTERM, SIGINT, SIGHUP}) ::signal(s, SIG_DFL);  // as an interactive run has them
      RemoveTemporariesOnSignal();
      { const TempFileGuard done(released); }  // released: no longer the handler's
      const TempFileGuard g(guarded);
      ::raise(sig);
      ::_exit(0);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status)) << sig;
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), sig);
    }
    EXPECT_FALSE(fs::exists(guarded)) << sig;
    EXPECT_TRUE(fs::exists(released)) << sig;
    EXPECT_TRUE(fs::exists(kept)) << sig;
  }
  fs::remove_all(dir);
}

// Under a DeferredStop a signal only sets the flag: the process goes on (here: writes a file to
// show it did), then Die() ends it by that signal through the earlier handlers (the guarded
// temporary goes). Once the DeferredStop is gone, a signal acts at once again.
TEST(DeferredStop, ASignalIsRecordedAndDieEndsByIt) {
  const fs::path dir = fs::temp_directory_path() / ("graspkit_deferred_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path guarded = dir / "study.tmp.1", noticed = dir / "noticed";
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    fs::remove(noticed);
    WriteFileAtomic(guarded, "x");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int s : {SIGTERM, SIGINT, SIGHUP}) ::signal(s, SIG_DFL);  // as an interactive run has them
      RemoveTemporariesOnSignal();
      const TempFileGuard g(guarded);
      DeferredStop stop;
      if (stop.requested()) ::_exit(3);
      ::raise(sig);
      if (!stop.requested()) ::_exit(4);
      WriteFileAtomic(noticed, "went on");
      stop.Die();
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << sig << " exit " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_TRUE(fs::exists(noticed)) << sig;
    EXPECT_FALSE(fs::exists(guarded)) << sig;
  }
  fs::remove(noticed);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    for (int s : {SIGTERM, SIGINT, SIGHUP}) ::signal(s, SIG_DFL);
    RemoveTemporariesOnSignal();
    { const DeferredStop stop; }
    ::raise(SIGTERM);
    WriteFileAtomic(noticed, "went on");
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_FALSE(fs::exists(noticed));
  // A signal the caller ignores (`nohup`: SIGHUP) stays ignored by both: the run goes on.
  const pid_t ignoring = ::fork();
  ASSERT_GE(ignoring, 0);
  if (ignoring == 0) {
    ::signal(SIGHUP, SIG_IGN);
    RemoveTemporariesOnSignal();
    ::raise(SIGHUP);
    DeferredStop stop;
    ::raise(SIGHUP);
    ::_exit(stop.requested() ? 5 : 0);
  }
  ASSERT_EQ(::waitpid(ignoring, &status, 0), ignoring);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  fs::remove_all(dir);
}
