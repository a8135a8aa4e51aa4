// An --out that cannot be written is refused by every command that writes, at once (before any
// work: the same check used to come after the analysis, the simulations or the tuning, or once
// per trial in `track`, as "grasp: error: filesystem error: cannot create directories: Not a
// directory [afile]"), with one line naming the path, the option and the obstacle; nothing is
// written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "run_grasp.hpp"

namespace {

using graspkit::test::RunGrasp;

TEST(OutCli, AnOutThatCannotBeWrittenIsRefusedBeforeAnyWork) {
  const auto dir = std::filesystem::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_out_blocked";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "afile") << "not a folder\n"; }
  const std::string data = std::string(GRASPKIT_SOURCE_DIR) + "/datasets";
  const std::string study = "'" + data + "/contact_force'";
  const std::string chirp = "'" + data + "/gripper/chirp.csv'";
  const std::string video = "'" + data + "/contact_force/S1-01/video.avi'";
  for (const auto& [args, line] : std::vector<std::pair<std::string, std::string>>{
           {"analyze " + study + " --out afile", "grasp: afile: --out: exists and is not a folder"},
           // An empty --out (it was "grasp: error: filesystem error: cannot make absolute path").
           {"analyze " + study + " --out ''", "grasp: options: --out: an output folder is required"},
           {"analyze " + study + " --out afile/results",
            "grasp: afile/results: --out: afile is a file, not a folder"},
           {"track " + study + " --out afile", "grasp: afile: --out: exists and is not a folder"},
           // The input itself: the study (it wrote trial folders among the recordings), the video.
           {"track " + study + " --out " + study,
            "grasp: " + data + "/contact_force: --out: is inside the study folder " + data +
                "/contact_force; outputs never go into an input folder"},
           {"track " + video + " --study " + study + " --out " + video,
            "grasp: " + data + "/contact_force/S1-01/video.avi: --out: exists and is not a folder"},
           {"merge . --out afile/m", "grasp: afile/m: --out: afile is a file, not a folder"},
           {"simulate --out afile", "grasp: afile: --out: exists and is not a folder"},
           {"simulate --out afile/sim", "grasp: afile/sim: --out: afile is a file, not a folder"},
           {"tune --out afile/gains.yaml", "grasp: afile/gains.yaml: --out: afile is a file, not a folder"},
           {"tune --out .", "grasp: .: --out: is a folder; expected a file name"},
           {"identify " + chirp + " --out afile/m.yaml",
            "grasp: afile/m.yaml: --out: afile is a file, not a folder"},
           {"identify " + chirp + " --out m.yaml --plot afile",
            "grasp: afile: --plot: exists and is not a folder"},
           {"position --task center2 --out afile", "grasp: afile: --out: exists and is not a folder"},
           {"generate --experiment contact_force --out afile",
            "grasp: afile: --out: exists and is not a folder"},
           {"generate --experiment gripper --out afile/g",
            "grasp: afile/g: --out: afile is a file, not a folder"},
           {"demo --out afile/demo", "grasp: afile/demo: --out: afile is a file, not a folder"},
       }) {
    int rc = -1;
    const std::string said = RunGrasp(args, &rc, dir.string());
    EXPECT_EQ(rc, 3) << args << ": " << said;
    EXPECT_EQ(said, line + "\n") << args;
    // No work was done: nothing else was printed (above) and nothing was written (below).
    int entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) entries += e.path().filename() != "afile";
    EXPECT_EQ(entries, 0) << args << " wrote into " << dir;
  }
  std::filesystem::remove_all(dir);
}

// A folder (or anything but a file) where the command writes one of its files is refused before
// any work, naming it; nothing else is written: `analyze` wrote trials.csv and two more tables
// before failing on a folder named first_force.csv, `simulate` the time series before
// metrics.csv, `report` every figure before index.html.
TEST(OutCli, AFolderWhereAnOutputFileGoesIsRefusedBeforeAnyWork) {
  namespace fs = std::filesystem;
  const auto dir = fs::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_out_in_the_way";
  fs::remove_all(dir);
  std::string study = "'";  // append(): GCC 12 emits a false -Wrestrict on an operator+ chain here
  study.append(GRASPKIT_SOURCE_DIR).append("/datasets/contact_force'");
  for (const auto& [args, blocked, line] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"analyze " + study + " --no-report --out r", "r/first_force.csv",
            "grasp: r/first_force.csv: --out: is a folder, not a file: the command writes its file there; "
            "move it "
            "away"},
           {"analyze " + study + " --out r", "r/index.html",
            "grasp: r/index.html: --out: is a folder, not a file: the command writes its file there; move it "
            "away"},
           {"simulate --no-figures --out r", "r/metrics.csv",
            "grasp: r/metrics.csv: --out: is a folder, not a file: the command writes its file there; move "
            "it "
            "away"},
           {"report r", "r/index.html",
            "grasp: r/index.html: RESULTS_DIR: is a folder, not a file: the command writes its file there; "
            "move it "
            "away"},
       }) {
    fs::remove_all(dir);
    fs::create_directories(dir / blocked);
    { std::ofstream(dir / "r" / "run.yaml") << "format: grasp-results/1\n"; }
    { std::ofstream(dir / "r" / "trials.csv") << "trial,subject,status\n"; }
    int rc = -1;
    const std::string said = RunGrasp(args, &rc, dir.string());
    EXPECT_EQ(rc, 3) << args << ": " << said;
    EXPECT_EQ(said, line + "\n") << args;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir / "r")) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    const std::string own = fs::path(blocked).filename().string();
    std::vector<std::string> want = {"run.yaml", "trials.csv", own};
    std::sort(want.begin(), want.end());
    EXPECT_EQ(names, want) << args;
    EXPECT_EQ(graspkit::test::Slurp(dir / "r" / "trials.csv"), "trial,subject,status\n") << args;
  }
  fs::remove_all(dir);
}

// An --out that is one of the command's inputs, lies inside an input folder or holds an input is
// refused before any work, and the input is left as it was: `identify s.csv --out s.csv` replaced
// the log with a finger model, `tune --model m.yaml --out m.yaml` the model with gains, `merge s0
// s1 --out s0` rewrote a shard, and `track T/video.avi --out T` wrote into that trial.
TEST(OutCli, AnOutThatIsAnInputIsRefusedAndTheInputKept) {
  namespace fs = std::filesystem;
  const auto dir = fs::path(GRASPKIT_BINARY_DIR) / "test_out" / "cli_out_input";
  fs::remove_all(dir);
  fs::create_directories(dir / "s0");
  fs::create_directories(dir / "s1");
  fs::create_directories(dir / "trial");
  const fs::path data = fs::path(GRASPKIT_SOURCE_DIR) / "datasets";
  fs::copy_file(data / "gripper" / "steps.csv", dir / "s.csv");
  fs::copy_file(fs::path(GRASPKIT_SOURCE_DIR) / "control" / "defaults" / "gains.yaml", dir / "g.yaml");
  fs::copy_file(data / "contact_force" / "S1-01" / "video.avi", dir / "trial" / "video.avi");
  { std::ofstream(dir / "s0" / "run.yaml") << "format: grasp-results/1\n"; }
  const std::string study = std::string(GRASPKIT_SOURCE_DIR) + "/datasets/contact_force";
  for (const auto& [args, line, input] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"identify s.csv --out s.csv",
            "grasp: s.csv: --out: is the input s.csv; outputs never overwrite an input", "s.csv"},
           {"identify s.csv --out m.yaml --plot .",
            "grasp: .: --plot: holds the input s.csv; outputs never go into an input's folder", "s.csv"},
           {"tune --model g.yaml --out g.yaml --count 2 --holdout 0 --budget 21",
            "grasp: g.yaml: --out: is the input g.yaml; outputs never overwrite an input", "g.yaml"},
           {"tune --human s0 --out s0/first_force.csv --count 2 --holdout 0 --budget 21",
            "grasp: s0/first_force.csv: --out: is inside the input folder s0; outputs never go into an input",
            "s0/run.yaml"},
           {"merge s0 s1 --out s0", "grasp: s0: --out: is the input s0; outputs never overwrite an input",
            "s0/run.yaml"},
           {"track trial/video.avi --study '" + study + "' --out trial",
            "grasp: trial: --out: holds the input trial/video.avi; outputs never go into an input's folder",
            "trial/video.avi"},
       }) {
    const std::string before = graspkit::test::Slurp(dir / input);
    int rc = -1;
    const std::string said = RunGrasp(args, &rc, dir.string());
    EXPECT_EQ(rc, 3) << args << ": " << said;
    EXPECT_EQ(said, line + "\n") << args;
    EXPECT_EQ(graspkit::test::Slurp(dir / input), before) << args;
    EXPECT_FALSE(fs::exists(dir / "m.yaml")) << args;
  }
  fs::remove_all(dir);
}

}  // namespace
