// Video goes through libgraspkit_video.so, loaded on the first video (analysis/video_io.hpp):
// opencv_videoio's ~240 shared libraries took 0.20 of the 0.22 s each `grasp` start cost, also for
// the commands that never read a video. These tests hold the three parts of that: grasp does not
// link opencv_videoio, a command without video runs with no plugin at all, and a command that
// needs video says which plugin it could not load (one line) rather than failing obscurely.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "run_grasp.hpp"

namespace {

using graspkit::test::RunGrasp;

// Sets an environment variable for the scope (the grasp child inherits it).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) { setenv(name, value.c_str(), 1); }
  ~ScopedEnv() { unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

TEST(VideoPlugin, GraspDoesNotLinkOpencvVideoio) {
  const std::string cmd = std::string("readelf -d '") + GRASPKIT_GRASP_EXE + "'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) out += buf;
  ASSERT_EQ(pclose(p), 0) << cmd;
  EXPECT_NE(out.find("libopencv_core"), std::string::npos) << out;  // the listing is the real one
  EXPECT_EQ(out.find("libopencv_videoio"), std::string::npos) << out;
  EXPECT_EQ(out.find("libopencv_imgcodecs"), std::string::npos) << out;
}

TEST(VideoPlugin, ACommandWithoutVideoNeedsNoPlugin) {
  const ScopedEnv env("GRASPKIT_VIDEO_PLUGIN", "/nonexistent/libgraspkit_video.so");
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_video_plugin_sim";
  std::filesystem::remove_all(dir);
  int rc = -1;
  const std::string said = RunGrasp("simulate --no-figures --out '" + dir.string() + "'", &rc);
  EXPECT_EQ(rc, 0) << said;
  EXPECT_TRUE(std::filesystem::exists(dir / "metrics.csv")) << said;
  std::filesystem::remove_all(dir);
}

TEST(VideoPlugin, AMissingPluginIsNamedOnceAndTheGivenPathIsUsed) {
  const std::string study = std::string(GRASPKIT_SOURCE_DIR) + "/datasets/displacement";
  {
    const ScopedEnv env("GRASPKIT_VIDEO_PLUGIN", "/nonexistent/libgraspkit_video.so");
    int rc = -1;
    const std::string said = RunGrasp("validate '" + study + "'", &rc);
    EXPECT_NE(rc, 0) << said;
    EXPECT_EQ(
        said,
        "grasp: error: video support: cannot load the video plugin libgraspkit_video.so "
        "(/nonexistent/libgraspkit_video.so: not found); rebuild (bash scripts/graspkit.sh build) or set "
        "GRASPKIT_VIDEO_PLUGIN to its path\n");
  }
  {  // a batch says it once, before any trial (analyze failed each of its 24 trials alike, exit 1)
    const ScopedEnv env("GRASPKIT_VIDEO_PLUGIN", "/nonexistent/libgraspkit_video.so");
    const std::string out = std::string(GRASPKIT_BINARY_DIR) + "/test_out/video_plugin_missing";
    for (const std::string cmd : {"analyze", "track"}) {
      int rc = -1;
      const std::string said = RunGrasp(cmd + " '" + study + "' --out '" + out + "'", &rc);
      EXPECT_EQ(rc, 3) << cmd << ": " << said;
      EXPECT_EQ(said.rfind("grasp: error: video support: cannot load the video plugin", 0), 0u)
          << cmd << ": " << said;
      EXPECT_EQ(said.find('\n'), said.size() - 1) << cmd << ": " << said;
    }
    std::filesystem::remove_all(out);
  }
  {  // not a shared library: the loader's own words
    const ScopedEnv env("GRASPKIT_VIDEO_PLUGIN", std::string(GRASPKIT_SOURCE_DIR) + "/README.md");
    int rc = -1;
    const std::string said = RunGrasp("validate '" + study + "'", &rc);
    EXPECT_NE(rc, 0) << said;
    EXPECT_NE(said.find("README.md: invalid ELF header"), std::string::npos) << said;
  }
  {  // the plugin the build wrote, named explicitly
    const ScopedEnv env("GRASPKIT_VIDEO_PLUGIN", std::string(GRASPKIT_BINARY_DIR) + "/libgraspkit_video.so");
    int rc = -1;
    const std::string said = RunGrasp("validate '" + study + "'", &rc);
    EXPECT_EQ(rc, 0) << said;
    EXPECT_NE(said.find(": ok: "), std::string::npos) << said;
  }
}

}  // namespace
