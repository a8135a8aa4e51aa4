// The study generator: files per FORMATS.md, pinhole projection, LED states, determinism, and
// regeneration of the shipped samples in datasets/.
#include "graspkit/datasets/study_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <yaml-cpp/yaml.h>

#include "../cli/usage_errors.hpp"

#include "graspkit/datasets/overhead_camera.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::datasets {
namespace {
namespace fs = std::filesystem;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv ReadCsv(const fs::path& p) {
  Csv c;
  std::istringstream in(ReadFile(p));
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!l.empty() && l.back() == ',') out.push_back("");
    return out;
  };
  std::getline(in, line);
  c.header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) c.rows.push_back(split(line));
  return c;
}

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("graspkit_gen_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

StudyGeneratorOptions Small(const std::string& experiment, const fs::path& out) {
  StudyGeneratorOptions o;
  o.experiment = experiment;
  o.subjects = 1;
  o.trials = 2;
  o.seed = 7;
  o.out = out;
  o.width_px = 320;
  o.height_px = 240;
  o.progress = 0;
  return o;
}

double D(const std::string& s) { return std::stod(s); }

TEST(StudyGenerator, WritesTheFormatsFiles) {
  const fs::path out = TempDir("formats");
  const auto r = GenerateStudy(Small("contact_force", out));
  ASSERT_EQ(r.trial_ids.size(), 2u);
  const YAML::Node study = YAML::LoadFile((out / "study.yaml").string());
  EXPECT_EQ(study["format"].as<std::string>(), "grasp-study/1");
  EXPECT_EQ(study["experiment"].as<std::string>(), "contact_force");
  EXPECT_EQ(study["object"]["mass_g"].as<double>(), 230);
  EXPECT_EQ(study["forces"]["rate_hz"].as<double>(), 200);
  EXPECT_EQ(study["forces"]["columns"]["table"].size(), 3u);
  EXPECT_EQ(study["camera"]["fps"].as<double>(), 30);
  for (const char* led : {"object_table", "index_object", "thumb_object"}) EXPECT_TRUE(study["camera"]["leds"][led]["r"]);
  for (const auto& id : r.trial_ids) {
    const fs::path t = out / id;
    for (const char* f : {"trial.yaml", "forces.csv", "video.avi", "truth.yaml", "truth_markers.csv", "truth_leds.csv", "truth_forces.csv"})
      EXPECT_TRUE(fs::exists(t / f)) << t / f;
    const YAML::Node trial = YAML::LoadFile((t / "trial.yaml").string());
    EXPECT_EQ(trial["format"].as<std::string>(), "grasp-trial/1");
    EXPECT_EQ(trial["subject"].as<std::string>(), "S1");
    const Csv f = ReadCsv(t / "forces.csv");
    EXPECT_EQ(f.header, (std::vector<std::string>{"t_s", "index_N", "thumb_N", "load1_N", "load2_N", "load3_N"}));
    for (std::size_t k = 1; k < f.rows.size(); ++k) ASSERT_NEAR(D(f.rows[k][0]) - D(f.rows[k - 1][0]), 0.005, 1e-12);
    const YAML::Node truth = YAML::LoadFile((t / "truth.yaml").string());
    for (const char* key : {"first_finger", "pattern", "t_contact_index_s", "t_contact_thumb_s", "t_liftoff_s", "first_force_mean_N",
                            "disp_first_mm", "disp_lift_mm", "ratio_index", "theta_range_deg"})
      EXPECT_TRUE(truth[key].IsDefined()) << key;
    const double lag = truth["t_contact_thumb_s"].as<double>() - truth["t_contact_index_s"].as<double>();
    EXPECT_TRUE(std::abs(lag) <= 0.003 || std::abs(lag) >= 0.020);
    EXPECT_EQ(ReadCsv(t / "truth_markers.csv").header,
              (std::vector<std::string>{"frame", "t_s", "marker", "x_px", "y_px", "visible"}));
    EXPECT_EQ(ReadCsv(t / "truth_leds.csv").header, (std::vector<std::string>{"frame", "t_s", "led", "on"}));
  }
  fs::remove_all(out);
}

TEST(StudyGenerator, TrueForcesNeverNegativeAndLoadCellsWeighTheObject) {
  const fs::path out = TempDir("forces");
  auto o = Small("contact_force", out);
  o.video = false;
  const auto r = GenerateStudy(o);
  for (const auto& id : r.trial_ids) {
    const Csv f = ReadCsv(out / id / "truth_forces.csv");
    const YAML::Node truth = YAML::LoadFile((out / id / "truth.yaml").string());
    const double t1 = std::min(truth["t_contact_index_s"].as<double>(), truth["t_contact_thumb_s"].as<double>());
    const double tu = truth["t_liftoff_s"].as<double>();
    for (const auto& row : f.rows) {
      for (int c = 1; c <= 5; ++c) ASSERT_GE(D(row[c]), 0.0);
      const double sum = D(row[3]) + D(row[4]) + D(row[5]), t = D(row[0]);
      if (t < t1) {
        ASSERT_NEAR(sum, 0.230 * 9.80665, 3e-6);
      }
      if (t > tu + 0.01) {
        ASSERT_NEAR(sum, 0.0, 3e-6);
      }
    }
    // The measured channels carry noise, offset and hum, but stay close to the truth.
    const Csv m = ReadCsv(out / id / "forces.csv");
    ASSERT_EQ(m.rows.size(), f.rows.size());
    double se = 0;
    for (std::size_t k = 0; k < m.rows.size(); ++k) se += std::pow(D(m.rows[k][1]) - D(f.rows[k][1]), 2);
    const double rms = std::sqrt(se / m.rows.size());
    EXPECT_GT(rms, 0.001);
    EXPECT_LT(rms, 0.05);
  }
  fs::remove_all(out);
}

TEST(StudyGenerator, RawVoltsCalibrateBackToNewtons) {
  const fs::path out = TempDir("raw");
  auto o = Small("contact_force", out);
  o.video = false;
  o.raw_volts = true;
  o.trials = 1;
  GenerateStudy(o);
  const YAML::Node study = YAML::LoadFile((out / "study.yaml").string());
  const YAML::Node idx = study["forces"]["columns"]["index"];
  ASSERT_EQ(idx["column"].as<std::string>(), "index_V");
  const double scale = idx["scale_N_per_V"].as<double>(), offset = idx["offset_V"].as<double>();
  const Csv m = ReadCsv(out / "S1-01" / "forces.csv"), f = ReadCsv(out / "S1-01" / "truth_forces.csv");
  ASSERT_EQ(m.header[1], "index_V");
  double worst = 0;
  for (std::size_t k = 0; k < m.rows.size(); ++k)
    worst = std::max(worst, std::abs((D(m.rows[k][1]) - offset) * scale - D(f.rows[k][1])));
  EXPECT_LT(worst, 0.08);  // noise + drift + hum + 16-bit quantisation, all small
  fs::remove_all(out);
}

TEST(OverheadCameraTest, PinholeClosedForm) {
  const OverheadCamera cam;
  const Eigen::Vector2d c = cam.Project({0, 0, 0.1});
  EXPECT_DOUBLE_EQ(c.x(), cam.cu_px);
  EXPECT_DOUBLE_EQ(c.y(), cam.cv_px);
  const Eigen::Vector2d p = cam.Project({0.02, 0.01, 0.1});
  EXPECT_NEAR(p.x() - cam.cu_px, 1250.0 * 0.02 / 0.5, 1e-12);
  EXPECT_NEAR(p.y() - cam.cv_px, -1250.0 * 0.01 / 0.5, 1e-12);  // away from the subject = up
  EXPECT_NEAR(cam.MmPerPxAt(0.1), 0.4, 1e-12);
}

TEST(StudyGenerator, MarkersProjectWhereThePinholeSays) {
  const fs::path out = TempDir("pinhole");
  auto o = Small("contact_force", out);
  o.trials = 1;
  o.noise_scale = 0;  // noise-free, lossless frames: the rendered discs can be measured exactly
  o.codec = "ffv1";
  GenerateStudy(o);
  const YAML::Node study = YAML::LoadFile((out / "study.yaml").string());
  const double mm_per_px = study["camera"]["scale"]["mm_per_px"].as<double>();
  const Csv mk = ReadCsv(out / "S1-01" / "truth_markers.csv");
  // Frame 0: pairwise pixel distances × scale = the layout's distances (the markers' plane is
  // parallel to the image, so the pinhole scale is uniform there).
  std::map<std::string, Eigen::Vector2d> f0;
  for (const auto& r : mk.rows)
    if (r[0] == "0") f0[r[2]] = {D(r[3]), D(r[4])};
  ASSERT_EQ(f0.size(), 5u);
  const auto layout = ObjectMarkerLayout("contact_force");
  std::vector<double> d_layout, d_image;
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) d_layout.push_back(std::hypot(layout[i][0] - layout[j][0], layout[i][1] - layout[j][1]) * 1e3);
  std::vector<Eigen::Vector2d> pts;
  for (const auto& [name, p] : f0) pts.push_back(p);
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) d_image.push_back((pts[i] - pts[j]).norm() * mm_per_px);
  std::sort(d_layout.begin(), d_layout.end());
  std::sort(d_image.begin(), d_image.end());
  for (std::size_t k = 0; k < d_layout.size(); ++k) EXPECT_NEAR(d_image[k], d_layout[k], 1e-3);
  // Named left to right.
  for (int i = 1; i < 5; ++i) EXPECT_LT(f0["o" + std::to_string(i)].x(), f0["o" + std::to_string(i + 1)].x());
  // The rendered (anti-aliased, blurred) dark discs have their intensity centroid at the truth.
  cv::VideoCapture cap((out / "S1-01" / "video.mkv").string());
  cv::Mat frame, grey;
  ASSERT_TRUE(cap.read(frame));
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  for (const auto& [name, p] : f0) {
    double sw = 0, sx = 0, sy = 0;
    const int r = 9;
    for (int y = static_cast<int>(p.y()) - r; y <= static_cast<int>(p.y()) + r; ++y)
      for (int x = static_cast<int>(p.x()) - r; x <= static_cast<int>(p.x()) + r; ++x) {
        const double w = std::max(0.0, 215.0 * (1 - 0.1 * 0.2) - grey.at<std::uint8_t>(y, x) - 12.0);  // darkness over the top face
        if (std::hypot(x - p.x(), y - p.y()) > 7) continue;
        sw += w, sx += w * x, sy += w * y;
      }
    EXPECT_NEAR(sx / sw, p.x(), 0.08) << name;
    EXPECT_NEAR(sy / sw, p.y(), 0.08) << name;
  }
  fs::remove_all(out);
}

TEST(StudyGenerator, LedsMatchContactStatesFrameByFrame) {
  const fs::path out = TempDir("leds");
  const auto r = GenerateStudy(Small("contact_force", out));
  const auto spots = YAML::LoadFile((out / "study.yaml").string())["camera"]["leds"];
  for (const auto& id : r.trial_ids) {
    const YAML::Node truth = YAML::LoadFile((out / id / "truth.yaml").string());
    const double tc[2] = {truth["t_contact_index_s"].as<double>(), truth["t_contact_thumb_s"].as<double>()};
    const double tu = truth["t_liftoff_s"].as<double>();
    const Csv leds = ReadCsv(out / id / "truth_leds.csv");
    std::map<std::pair<int, std::string>, int> on;
    for (const auto& row : leds.rows) {
      const double t = D(row[1]);
      const int state = std::stoi(row[3]);
      on[{std::stoi(row[0]), row[2]}] = state;
      int expected = 0;
      if (row[2] == "object_table") expected = t < tu ? 1 : 0;
      if (row[2] == "index_object") expected = t >= tc[0] ? 1 : 0;
      if (row[2] == "thumb_object") expected = t >= tc[1] ? 1 : 0;
      EXPECT_EQ(state, expected) << id << " " << row[2] << " t=" << t;
    }
    // And the video shows them: bright spot when on, dark when off (MJPG decoded).
    cv::VideoCapture cap((out / id / "video.avi").string());
    cv::Mat frame, grey;
    for (int k = 0; cap.read(frame); ++k) {
      cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
      for (const char* led : {"object_table", "index_object", "thumb_object"}) {
        const int x = spots[led]["x"].as<int>(), y = spots[led]["y"].as<int>();
        const int v = grey.at<std::uint8_t>(y, x);
        const bool lit = on[{k, led}] == 1;
        EXPECT_EQ(v > 145, lit) << id << " frame " << k << " " << led << " value " << v;
      }
    }
  }
  fs::remove_all(out);
}

std::map<std::string, std::string> FolderFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadFile(e.path());
  return files;
}

TEST(StudyGenerator, SameSeedGivesByteIdenticalFiles) {
  const fs::path a = TempDir("det_a"), b = TempDir("det_b"), c = TempDir("det_c");
  for (const char* ex : {"displacement", "contact_force", "finger_motion"}) {
    auto o = Small(ex, a);
    o.trials = std::string(ex) == "contact_force" ? 2 : 1;
    o.threads = 2;
    GenerateStudy(o);
    o.out = b;
    o.threads = 1;  // order of generation must not matter
    GenerateStudy(o);
    const auto fa = FolderFiles(a), fb = FolderFiles(b);
    ASSERT_EQ(fa.size(), fb.size()) << ex;
    for (const auto& [name, bytes] : fa) EXPECT_TRUE(fb.at(name) == bytes) << ex << ": " << name << " differs";
    o.out = c;
    o.seed = 8;
    GenerateStudy(o);
    EXPECT_NE(FolderFiles(c).at("S1-01/truth_markers.csv"), fa.at("S1-01/truth_markers.csv")) << ex;
    fs::remove_all(a), fs::remove_all(b), fs::remove_all(c);
  }
}

TEST(StudyGenerator, RefusesBadOptionsAndForeignFolders) {
  StudyGeneratorOptions o;
  std::string why;
  o.out = "x";
  o.experiment = "gripper";
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_NE(why.find("experiment"), std::string::npos);
  o.experiment = "contact_force";
  o.codec = "h264";
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_THROW(GenerateStudy(o), InputError);
  const fs::path foreign = TempDir("foreign");
  fs::create_directories(foreign);
  WriteFileAtomic(foreign / "notes.txt", "mine");
  auto ok = Small("contact_force", foreign);
  EXPECT_THROW(GenerateStudy(ok), InputError);
  EXPECT_EQ(ReadFile(foreign / "notes.txt"), "mine");
  fs::remove_all(foreign);
}

// Regenerating a generated study replaces it whole: a smaller run used to leave the old trial
// folders (other seed, other truths) beside its own, so the study held 20 trials of which 18 were
// stale. Nothing of the swap is left beside it, and a regeneration that is refused leaves the old
// study as it was.
TEST(StudyGenerator, RegeneratingAStudyReplacesItWhole) {
  const fs::path out = TempDir("replace");
  auto o = Small("contact_force", out);
  o.video = false;
  o.subjects = 2;
  GenerateStudy(o);
  auto trials = [&] {
    std::vector<std::string> ids;
    for (const auto& e : fs::directory_iterator(out))
      if (e.is_directory()) ids.push_back(e.path().filename().string());
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  EXPECT_EQ(trials(), (std::vector<std::string>{"S1-01", "S1-02", "S2-01", "S2-02"}));
  o.subjects = 1;
  o.trials = 1;
  o.seed = 9;
  const GenerateStudyResult r = GenerateStudy(o);
  EXPECT_EQ(r.trial_ids, (std::vector<std::string>{"S1-01"}));
  EXPECT_EQ(trials(), (std::vector<std::string>{"S1-01"}));
  // The same bytes as a generation into an empty folder.
  const fs::path fresh = TempDir("replace_fresh");
  o.out = fresh;
  GenerateStudy(o);
  const auto fa = FolderFiles(out), fb = FolderFiles(fresh);
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, bytes] : fb) EXPECT_TRUE(fa.at(name) == bytes) << name;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().rfind(out.filename().string() + ".", 0), std::string::npos)
        << "left beside the study: " << e.path();
  const std::string before = ReadFile(out / "study.yaml");
  o.out = out;
  o.fps = 1;  // refused: the old study stays
  EXPECT_THROW(GenerateStudy(o), InputError);
  EXPECT_EQ(ReadFile(out / "study.yaml"), before);
  EXPECT_EQ(trials(), (std::vector<std::string>{"S1-01"}));
  fs::remove_all(out), fs::remove_all(fresh);
}

// The shipped samples (datasets/<name>/) regenerate bit for bit from the command recorded in
// their study.yaml (generated_by). Two trials per study are regenerated (first and last; every
// trial has its own random streams, so a subset is identical to the full run); set
// GRASPKIT_FULL_REGEN=1 to regenerate every trial. Videos are compared byte for byte (FFmpeg's
// MJPEG encoder is deterministic on one machine) or, if the bytes differ (another libjpeg
// build), by their decoded frames within ±2 grey levels.
TEST(ShippedSamples, RegenerateIdentically) {
  const fs::path root = fs::path(GRASPKIT_SOURCE_DIR) / "datasets";
  int studies = 0;
  for (const char* name : {"displacement", "contact_force", "finger_motion"}) {
    const fs::path dir = root / name;
    if (!fs::exists(dir / "study.yaml")) {
      ADD_FAILURE() << "missing shipped sample " << dir;
      continue;
    }
    ++studies;
    const YAML::Node g = YAML::LoadFile((dir / "study.yaml").string())["generated_by"];
    StudyGeneratorOptions o;
    o.experiment = g["experiment"].as<std::string>();
    o.subjects = g["subjects"].as<int>();
    o.trials = g["trials"].as<int>();
    o.seed = g["seed"].as<std::uint64_t>();
    o.fps = g["fps"].as<double>();
    o.noise_scale = g["noise_scale"].as<double>();
    o.codec = g["codec"].as<std::string>();
    o.raw_volts = g["raw_volts"].as<bool>();
    o.width_px = g["width_px"].as<int>();
    o.height_px = g["height_px"].as<int>();
    o.progress = 0;
    std::vector<std::string> ids;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_directory()) ids.push_back(e.path().filename().string());
    std::sort(ids.begin(), ids.end());
    ASSERT_FALSE(ids.empty());
    if (!std::getenv("GRASPKIT_FULL_REGEN")) o.only_trials = {ids.front(), ids.back()};
    o.out = TempDir(std::string("regen_") + name);
    GenerateStudy(o);
    EXPECT_EQ(ReadFile(o.out / "study.yaml"), ReadFile(dir / "study.yaml")) << name;
    const std::vector<std::string> check = o.only_trials.empty() ? ids : o.only_trials;
    for (const auto& id : check) {
      for (const auto& e : fs::directory_iterator(dir / id)) {
        const std::string f = e.path().filename().string();
        const fs::path mine = o.out / id / f;
        ASSERT_TRUE(fs::exists(mine)) << name << "/" << id << "/" << f;
        const std::string a = ReadFile(e.path()), b = ReadFile(mine);
        if (a == b) continue;
        if (f.rfind("video.", 0) != 0) {
          ADD_FAILURE() << name << "/" << id << "/" << f << " differs from the regenerated file";
          continue;
        }
        cv::VideoCapture ca(e.path().string()), cb(mine.string());
        cv::Mat fa, fb;
        int k = 0;
        while (ca.read(fa)) {
          ASSERT_TRUE(cb.read(fb)) << "frame count differs in " << id;
          cv::Mat diff;
          cv::absdiff(fa, fb, diff);
          double mx = 0;
          cv::minMaxLoc(diff.reshape(1), nullptr, &mx);
          EXPECT_LE(mx, 2.0) << name << "/" << id << " frame " << k;
          ++k;
        }
        EXPECT_FALSE(cb.read(fb)) << "frame count differs in " << id;
      }
    }
    fs::remove_all(o.out);
  }
  EXPECT_EQ(studies, 3);
}

TEST(ShippedSamples, UnderThirtyMegabytes) {
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(GRASPKIT_SOURCE_DIR) / "datasets"))
    if (e.is_regular_file()) bytes += e.file_size();
  EXPECT_LT(bytes, 30u * 1000 * 1000);
}

TEST(GenerateCli, GripperLogsEqualTheShippedOnesAndStudyRuns) {
  const fs::path out = TempDir("cli");
  const std::string exe = GRASPKIT_GRASP_EXE;
  const fs::path grip = out / "gripper";
  const int rc_gripper =
      std::system((exe + " generate --experiment gripper --seed 1 --out " + grip.string() + " > /dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(rc_gripper), 0);
  for (const char* f : {"chirp.csv", "prbs.csv", "steps.csv", "approach.csv", "validate.csv", "truth.yaml"}) {
    std::ifstream a(grip / f, std::ios::binary), b(fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "gripper" / f, std::ios::binary);
    const std::string x((std::istreambuf_iterator<char>(a)), {}), y((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, y) << f << " differs from the shipped datasets/gripper/" << f;
  }
  const int rc = std::system((exe + " generate --experiment finger_motion --subjects 1 --trials 1 --no-video --out " +
                              (out / "study").string() + " > /dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 0);
  EXPECT_TRUE(fs::exists(out / "study" / "S1-01" / "truth.yaml"));
  EXPECT_TRUE(fs::exists(out / "study" / "S1-01" / "truth_markers.csv"));
  EXPECT_FALSE(fs::exists(out / "study" / "S1-01" / "video.avi"));
  const int rc_bad = std::system((exe + " generate --experiment nope --out " + out.string() + " 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(rc_bad), 2);
  // Values outside StudyGeneratorOptions' ranges are usage errors naming the option and bounds
  // (they were exit 3 "grasp generate: width/height: expected even sizes …", and CLI11's Range
  // printed "5.000000 to 240.000000"); nothing is written.
  const fs::path bad = out / "bad";
  graspkit::test::ExpectUsageErrors(
      "generate --experiment displacement --subjects 1 --trials 1",
      {
          {"--fps 2", "--fps: Value 2 not in [5, 240]"},
          {"--fps nan", "--fps: Value nan is not a finite number"},
          {"--noise-scale 21", "--noise-scale: Value 21 not in [0, 20]"},
          {"--width -5", "--width: Value -5 is not an even number in [160, 1920]"},
          {"--width 321", "--width: Value 321 is not an even number in [160, 1920]"},
          {"--height 2000", "--height: Value 2000 is not an even number in [120, 1440]"},
      },
      "--out " + bad.string());
  EXPECT_FALSE(fs::exists(bad));
  fs::remove_all(out);
}

}  // namespace
}  // namespace graspkit::datasets
