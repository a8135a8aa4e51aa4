// Whole-video analysis on generated videos with truth: MJPG and FFV1 files written here, a study
// folder around them, AnalyzeTrialVideo / TrackStudy / `grasp track`, and the bad inputs.
#include "graspkit/analysis/video_trial.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "graspkit/analysis/study_io.hpp"
#include "graspkit/analysis/video_io.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "synth_frames.hpp"

namespace graspkit::analysis {
namespace {
namespace fs = std::filesystem;
using graspkit::testing::Disc;
using graspkit::testing::DrawDisc;
using graspkit::testing::NoiseSource;
using graspkit::testing::Quantise;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("graspkit_video_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void WriteText(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << s;
}

const char* kStudyYaml = R"(format: grasp-study/1
name: video-test
experiment: displacement
object: {mass_g: 30, width_mm: 55, height_mm: 100, markers: [o1, o2, o3, o4, o5]}
camera:
  fps: 30
  scale: {mm_per_px: 0.45}
  leds:
    object_table: {x: 24, y: 20, r: 7}
    index_object: {x: 64, y: 20, r: 7}
    thumb_object: {x: 104, y: 20, r: 7}
  markers:
    object: [o1, o2, o3, o4, o5]
)";

// The displacement scene: object at rest, index touches at frame 20, thumb at 26, lift-off at 45.
// The object is pushed (2, 1) px during the first-contact phase and (1.5, −0.5) px more in the
// lift-up phase. o5 is hidden in frames 24..26 (a 3-frame gap over the second contact).
constexpr int kIndexOn = 20, kThumbOn = 26, kLift = 45, kFrames = 60;
cv::Point2d ObjectShift(int k) {
  cv::Point2d s(0, 0);
  if (k > kIndexOn) s += cv::Point2d(2.0, 1.0) * std::min(1.0, double(k - kIndexOn) / (kThumbOn - kIndexOn));
  if (k > kThumbOn) s += cv::Point2d(1.5, -0.5) * std::min(1.0, double(k - kThumbOn) / (kLift - kThumbOn));
  return s;
}

void WriteDisplacementVideo(const fs::path& p, const std::string& fourcc, double sigma, int frames = kFrames) {
  cv::VideoWriter w(p.string(), cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), 30,
                    cv::Size(640, 480), true);
  ASSERT_TRUE(w.isOpened());
  NoiseSource rng(99);
  static const double ox[5] = {-60, 0, 0, 30, 60}, oy[5] = {0, -40, 40, 0, 10};
  for (int k = 0; k < frames; ++k) {
    cv::Mat f(480, 640, CV_32F, cv::Scalar(50));
    const cv::Point2d s = ObjectShift(k);
    DrawDisc(f, {320 + s.x, 240 + s.y, 90, 80});
    for (int m = 0; m < 5; ++m) DrawDisc(f, {320.3 + ox[m] + s.x, 240.6 + oy[m] + s.y, 5, 215});
    if (k >= 24 && k <= 26) cv::rectangle(f, cv::Rect(int(380 + s.x) - 12, int(250 + s.y) - 12, 28, 28), cv::Scalar(95), cv::FILLED);
    DrawDisc(f, {64, 20, 7, k >= kIndexOn ? 250.0 : 70.0});
    DrawDisc(f, {104, 20, 7, k >= kThumbOn ? 250.0 : 70.0});
    DrawDisc(f, {24, 20, 7, k < kLift ? 250.0 : 70.0});
    w.write(Quantise(f, sigma, rng, true));
  }
}

fs::path MakeStudy(const std::string& name, const std::string& fourcc, const std::string& ext,
                   const std::string& yaml = kStudyYaml) {
  const fs::path d = TempDir(name);
  WriteText(d / "study.yaml", yaml);
  WriteText(d / "t01" / "trial.yaml", "format: grasp-trial/1\nsubject: S1\ncondition: {speed: fast, mass_g: 30}\n");
  WriteDisplacementVideo(d / "t01" / ("video" + ext), fourcc, 2.0);
  return d;
}

void CheckDisplacementTrial(const VideoTrialResult& r) {
  EXPECT_EQ(r.frames, kFrames);
  EXPECT_EQ(r.first_finger_video, "index");
  ASSERT_TRUE(r.frame_contact_index && r.frame_contact_thumb && r.frame_liftoff);
  EXPECT_EQ(*r.frame_contact_index, kIndexOn);
  EXPECT_EQ(*r.frame_contact_thumb, kThumbOn);
  EXPECT_EQ(*r.frame_liftoff, kLift);
  EXPECT_FALSE(r.contact_before_video);
  EXPECT_NEAR(*r.t_contact_thumb_video_s, kThumbOn / 30.0, 1e-3);
  const double first = std::hypot(2.0, 1.0) * 0.45, lift = std::hypot(1.5, -0.5) * 0.45,
               total = std::hypot(3.5, 0.5) * 0.45;
  auto tol = [](double v) { return std::max(0.1, 0.05 * v); };
  EXPECT_NEAR(*r.disp_first_mm, first, tol(first));
  EXPECT_NEAR(*r.disp_lift_mm, lift, tol(lift));
  EXPECT_NEAR(*r.disp_total_mm, total, tol(total));
  EXPECT_EQ(r.missing_samples, 3);  // o5 in frames 24..26, never invented
  EXPECT_EQ(r.interpolated_samples, 3);
  EXPECT_TRUE(r.gaps_used);  // o5's position at the second contact was interpolated
  for (std::size_t i = 0; i < r.track.markers.frame.size(); ++i) {
    if (r.track.markers.marker[i] == "o5") {
      EXPECT_TRUE(r.track.markers.frame[i] < 24 || r.track.markers.frame[i] > 26);
    }
  }
}

TEST(AnalyzeTrialVideo, DisplacementMjpg) {
  const auto d = MakeStudy("disp_mjpg", "MJPG", ".avi");
  const Study st = LoadStudy(d);
  ASSERT_EQ(st.trials.size(), 1u);
  const auto r = AnalyzeTrialVideo(st.spec, st.trials[0]);
  EXPECT_TRUE(r.tracked);
  EXPECT_TRUE(r.container_timestamps);
  CheckDisplacementTrial(r);
  const auto cells = VideoTrialCells(r);
  ASSERT_EQ(cells.size(), 15u);
  EXPECT_EQ(cells[0], (std::pair<std::string, std::string>{"first_finger_video", "index"}));
  EXPECT_EQ(cells[7].second, "");  // no ratio in a displacement study
  EXPECT_EQ(cells[14].second, "1");
  // displacement.csv: one group with n = 1.
  WriteDisplacementCsv(d / "out" / "displacement.csv", st, {r});
  std::ifstream in(d / "out" / "displacement.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.rfind("subject,mass_g,speed,disp_first_mean_mm", 0), 0u);
  EXPECT_EQ(row.rfind("S1,30,fast,", 0), 0u) << row;
  fs::remove_all(d);
}

TEST(AnalyzeTrialVideo, DisplacementFfv1AndVideoForceOffset) {
  const auto d = MakeStudy("disp_ffv1", "FFV1", ".mkv");
  const Study st = LoadStudy(d);
  const auto r = AnalyzeTrialVideo(st.spec, st.trials[0]);
  CheckDisplacementTrial(r);
  // Force onsets 0.4 frame before the lit frames: the clocks agree to within a frame.
  const auto a = AlignVideoToForces(r, (kIndexOn - 0.4) / 30.0, (kThumbOn - 0.4) / 30.0);
  EXPECT_EQ(a.fingers, 2);
  EXPECT_NEAR(*a.offset_s, -0.4 / 30.0, 1e-3);
  EXPECT_NEAR(*a.spread_s, 0.0, 1e-3);
  fs::remove_all(d);
}

TEST(AnalyzeTrialVideo, FingerMotionFromVideo) {
  const fs::path d = TempDir("fingers");
  WriteText(d / "study.yaml", R"(format: grasp-study/1
name: fingers
experiment: finger_motion
object: {mass_g: 15, width_mm: 55, height_mm: 12}
camera:
  fps: 30
  scale: {mm_per_px: 0.3}
  polarity: bright
  markers:
    index: [index_mcp, index_pip, index_dip, index_tip]
    thumb: [thumb_mcp, thumb_ip, thumb_tip]
)");
  WriteText(d / "t01" / "trial.yaml", "format: grasp-trial/1\nsubject: S2\ncondition: {vision: false}\n");
  // A hand squeezing (index flexing 2:1.5:1 over its segments, thumb barely) then releasing.
  auto hand = [](double f_deg, std::array<cv::Point2d, 7>& p) {
    const double f = f_deg * M_PI / 180;
    p[0] = {260, 150};
    const double ai[3] = {-0.5 + f, 0.1 + 1.5 * f, 0.6 + 2 * f}, li[3] = {60, 40, 32};
    for (int j = 0; j < 3; ++j) p[j + 1] = p[j] + cv::Point2d(std::cos(ai[j]), std::sin(ai[j])) * li[j];
    p[4] = {250, 330};
    const double at[2] = {-0.2 - 0.25 * f, -0.8 - 0.4 * f}, lt[2] = {55, 45};
    for (int j = 0; j < 2; ++j) p[j + 5] = p[j + 4] + cv::Point2d(std::cos(at[j]), std::sin(at[j])) * lt[j];
  };
  cv::VideoWriter w((d / "t01" / "video.mkv").string(), cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30,
                    cv::Size(640, 480), true);
  ASSERT_TRUE(w.isOpened());
  NoiseSource rng(5);
  const int n = 50, peak = 25;
  for (int k = 0; k < n; ++k) {
    const double f = 15.0 * (k <= peak ? double(k) / peak : double(n - 1 - k) / (n - 1 - peak));
    std::array<cv::Point2d, 7> p;
    hand(f, p);
    cv::Mat img(480, 640, CV_32F, cv::Scalar(45));
    for (const auto& q : p) DrawDisc(img, {q.x, q.y, 4, 225});
    w.write(Quantise(img, 2.0, rng, true));
  }
  w.release();
  const Study st = LoadStudy(d);
  const auto r = AnalyzeTrialVideo(st.spec, st.trials[0]);
  std::array<cv::Point2d, 7> p0, p1;
  hand(0, p0);
  hand(15, p1);
  const double di = cv::norm(p1[3] - p0[3]), dt = cv::norm(p1[6] - p0[6]);
  ASSERT_TRUE(r.ratio_index);
  EXPECT_NEAR(*r.ratio_index, di / (di + dt), 0.02);
  const double expect[5] = {30, 22.5, 15, 3.75, 6};
  ASSERT_TRUE(r.theta_range_deg);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR((*r.theta_range_deg)[j], expect[j], 1.0) << "theta" << j + 1;
  EXPECT_NEAR(*r.index_travel_mm, di * 0.3, 0.1);
  fs::remove_all(d);
}

TEST(AnalyzeTrialVideo, MissingScaleIsOneClearError) {
  std::string yaml = kStudyYaml;
  yaml.replace(yaml.find("  scale: {mm_per_px: 0.45}\n"), std::string("  scale: {mm_per_px: 0.45}\n").size(), "");
  const auto d = MakeStudy("noscale", "MJPG", ".avi", yaml);
  const Study st = LoadStudy(d);
  try {
    AnalyzeTrialVideo(st.spec, st.trials[0]);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "camera.scale");
  }
  fs::remove_all(d);
}

// markers.csv / leds.csv from another tracker: a name study.yaml lists with no row is an error
// naming the file and the field; names study.yaml does not list are ignored and noted.
TEST(CheckTrackNames, MissingNamesAreErrorsExtraNamesAreNoted) {
  TrackTargets t;
  t.object = {"o1", "o2"};
  t.leds = {{"index_object", {}}, {"thumb_object", {}}};
  MarkerTable m;
  m.marker = {"o1", "o2", "wrist", "o1", "o2", "elbow"};
  LedTable l;
  l.led = {"index_object", "thumb_object"};
  const auto notes = CheckTrackNames(t, &m, "s/t1/markers.csv", &l, "s/t1/leds.csv");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "markers.csv: not in study.yaml, ignored: elbow, wrist");
  // The InputError's field and message, or {"", "(accepted)"}.
  const auto failure = [&]() -> std::pair<std::string, std::string> {
    try {
      CheckTrackNames(t, &m, "s/t1/markers.csv", &l, "s/t1/leds.csv");
    } catch (const InputError& e) {
      return {e.field(), e.what()};
    }
    return {"", "(accepted)"};
  };
  m.marker = {"o1", "o3"};
  auto [field, what] = failure();
  EXPECT_EQ(field, "marker");
  EXPECT_EQ(what,
            "s/t1/markers.csv: marker: 'o2' (study.yaml object markers) has no row; the file names: o1, o3");
  m.marker = {"o1", "o2"};
  l.led = {"index_object"};
  std::tie(field, what) = failure();
  EXPECT_EQ(field, "led");
  EXPECT_NE(what.find("s/t1/leds.csv: led: 'thumb_object' (study.yaml camera.leds) has no row"),
            std::string::npos)
      << what;
  EXPECT_TRUE(CheckTrackNames(t, &m, "s/t1/markers.csv", nullptr, "").empty());  // no leds.csv: not checked
  // Every missing name in the one line (the first only was named).
  m.marker = {"o3"};
  std::tie(field, what) = failure();
  EXPECT_EQ(
      what,
      "s/t1/markers.csv: marker: 'o1' (study.yaml object markers), 'o2' (study.yaml object markers) have "
      "no row; the file names: o3");
}

TEST(TrackVideo, BadFilesGiveOneLineErrors) {
  const fs::path d = TempDir("bad");
  TrackTargets t;
  t.object = {"o1", "o2", "o3", "o4", "o5"};
  t.leds = {{"index_object", {64, 20, 7}}};
  // Not a video at all.
  WriteText(d / "text.avi", "this is not a video\n");
  EXPECT_THROW(TrackVideo(d / "text.avi", t), InputError);
  // Missing file.
  EXPECT_THROW(TrackVideo(d / "none.avi", t), InputError);
  // Zero frames: a container with a header and nothing in it.
  {
    cv::VideoWriter w((d / "empty.avi").string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, cv::Size(640, 480), true);
  }
  EXPECT_THROW(TrackVideo(d / "empty.avi", t), InputError);
  // Truncated: the first 60 % of a good file.
  WriteDisplacementVideo(d / "good.avi", "MJPG", 2.0, 30);
  {
    std::ifstream in(d / "good.avi", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(d / "cut.avi", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 6 / 10));
  }
  EXPECT_NO_THROW(TrackVideo(d / "good.avi", t));
  try {
    TrackVideo(d / "cut.avi", t);
    ADD_FAILURE() << "a truncated video must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.avi"), std::string::npos);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  fs::remove_all(d);
}

// A video cut short passed `grasp validate` (one frame decoded) and failed `grasp analyze`;
// validate now decodes every frame under track's rule (ReadEveryFrame). And FFmpeg's own log line ("[mjpeg @
// 0x…] overread 8") no longer comes before grasp's one line.
TEST(GraspTrack, ATruncatedVideoIsOneLineInValidateAndTrack) {
  // A shipped trial (53 frames) cut at 60 %: there FFmpeg logs "overread 8" as it stops.
  const fs::path d = TempDir("cut"), shipped = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "displacement";
  fs::copy_file(shipped / "study.yaml", d / "study.yaml");
  fs::copy(shipped / "S1-01", d / "t01");
  EXPECT_TRUE(ValidateStudy(d).empty());
  {
    std::ifstream in(d / "t01" / "video.avi", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    std::ofstream(d / "t01" / "video.avi", std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 6 / 10));
  }
  const auto problems = ValidateStudy(d);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], (d / "t01" / "video.avi").string() +
                             ": frames: truncated or damaged: 33 of the 53 frames the container declares "
                             "could be decoded");
  const fs::path out = d.parent_path() / (d.filename().string() + "_out"), log = out.string() + ".err";
  // Both streams: the trial's line and the summary, nothing else (OPENCV_FFMPEG_LOGLEVEL=16 in the
  // environment brings FFmpeg's line back, which is how this was seen to fail without the fix).
  const std::string cmd = std::string(GRASPKIT_GRASP_EXE) + " track " + d.string() + " --out " +
                          out.string() + " > " + log.string() + " 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 1);
  std::ifstream err(log);
  const std::string said((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_EQ(said.rfind("grasp: trial t01: " + (d / "t01" / "video.avi").string() + ":", 0), 0u) << said;
  EXPECT_NE(said.find("truncated"), std::string::npos) << said;
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 2) << said;
  fs::remove_all(d);
  fs::remove_all(out);
  fs::remove(log);
}

// One decoder rule for validate and track. Validate sought the last declared frame and track
// decoded all, allowing one frame short: 2000 bytes of garbage in an AVI made the demuxer
// skip one chunk, track read 52 of 53 frames "ok" with every later frame one index (33 ms) early,
// and validate said the opposite of track elsewhere (decoding stopped at frame 39 of 53 while the
// seek to the last frame worked). Both now decode every frame and give the same line.
TEST(GraspTrack, ValidateAndTrackAgreeOnADamagedVideo) {
  const fs::path shipped = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "displacement";
  struct Case {
    std::size_t offset;
    std::string line;  // the problem after the file name; empty: the video is read whole
  };
  // The offsets are in the shipped S1-01/video.avi (165,114 bytes, 53 MJPEG frames of ~3.1 kB).
  const std::vector<Case> cases = {
      {16000, ": frames: truncated or damaged: 52 of the 53 frames the container declares could be decoded"},
      {120000, ": frames: truncated or damaged: 39 of the 53 frames the container declares could be decoded"},
      {24000, ""},  // inside JPEG data only: the frames decode, damaged, and are counted
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.offset);
    const fs::path d = TempDir("damaged");
    fs::copy_file(shipped / "study.yaml", d / "study.yaml");
    fs::copy(shipped / "S1-01", d / "t01");
    const fs::path video = d / "t01" / "video.avi";
    {
      std::fstream f(video, std::ios::binary | std::ios::in | std::ios::out);
      f.seekp(static_cast<std::streamoff>(c.offset));
      const std::string garbage(2000, '\xAB');
      f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
    }
    const auto problems = ValidateStudy(d);
    std::string tracked;
    try {
      TrackVideo(video, LoadStudy(d).spec);
    } catch (const InputError& e) {
      tracked = e.what();
    }
    if (c.line.empty()) {
      EXPECT_TRUE(problems.empty()) << problems[0];
      EXPECT_EQ(tracked, "");
    } else {
      ASSERT_EQ(problems.size(), 1u);
      EXPECT_EQ(problems[0], video.string() + c.line);
      EXPECT_EQ(tracked, problems[0]);
      // The container is told by its first bytes, not its name: the same AVI named video.mkv
      // took MKV's one-frame allowance and was tracked "ok".
      fs::rename(video, d / "t01" / "video.mkv");
      const auto renamed = ValidateStudy(d);
      ASSERT_EQ(renamed.size(), 1u);
      EXPECT_EQ(renamed[0], (d / "t01" / "video.mkv").string() + c.line);
    }
    fs::remove_all(d);
  }
}

// The shipped displacement S1-01 video's 53 frames, encoded anew with `fourcc` at `fps` into `to`
// (the container by its extension). False when FFmpeg cannot read or write them.
bool ReencodeShippedTrial(const fs::path& to, const char* fourcc, double fps) {
  cv::VideoCapture in(GRASPKIT_SOURCE_DIR "/datasets/displacement/S1-01/video.avi", cv::CAP_FFMPEG);
  cv::Mat frame;
  if (!in.read(frame)) return false;
  cv::VideoWriter out(to.string(), cv::CAP_FFMPEG,
                      cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), fps, frame.size(),
                      true);
  if (!out.isOpened()) return false;
  do out.write(frame);
  while (in.read(frame));
  return true;
}

// Cameras and phones write MP4 (H.264 or MPEG-4 part 2), not the generator's MJPEG AVI. The
// shipped S1-01 re-encoded into each reads as the AVI does: same contact frames, displacement
// within 0.05 mm (lossy re-encoding moves marker centroids by hundredths of a pixel).
TEST(GraspTrack, AnMp4ReadsAsTheAvi) {
  const fs::path shipped = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "displacement";
  const Study ref_study = LoadStudy(shipped);
  const auto ref_trial = std::find_if(ref_study.trials.begin(), ref_study.trials.end(),
                                      [](const TrialSpec& t) { return t.id == "S1-01"; });
  ASSERT_NE(ref_trial, ref_study.trials.end());
  const VideoTrialResult ref = AnalyzeTrialVideo(ref_study.spec, *ref_trial);
  ASSERT_TRUE(ref.disp_first_mm && ref.disp_lift_mm && ref.frame_contact_index);
  for (const char* fourcc : {"avc1", "mp4v"}) {
    SCOPED_TRACE(fourcc);
    const fs::path d = TempDir("mp4");
    fs::copy_file(shipped / "study.yaml", d / "study.yaml");
    fs::create_directories(d / "t01");
    fs::copy_file(shipped / "S1-01" / "trial.yaml", d / "t01" / "trial.yaml");
    ASSERT_TRUE(ReencodeShippedTrial(d / "t01" / "video.mp4", fourcc, 30));
    EXPECT_TRUE(ValidateStudy(d).empty());
    const Study st = LoadStudy(d);
    const VideoTrialResult r = AnalyzeTrialVideo(st.spec, st.trials[0]);
    EXPECT_EQ(r.frames, ref.frames);
    EXPECT_EQ(r.frame_contact_index, ref.frame_contact_index);
    EXPECT_EQ(r.frame_contact_thumb, ref.frame_contact_thumb);
    ASSERT_TRUE(r.disp_first_mm && r.disp_lift_mm);
    EXPECT_NEAR(*r.disp_first_mm, *ref.disp_first_mm, 0.05);
    EXPECT_NEAR(*r.disp_lift_mm, *ref.disp_lift_mm, 0.05);
    fs::remove_all(d);
  }
}

// Camera frame numbers from container timestamps, against hand-made timelines (30 fps, rounded
// to 1 ms as MKV stores them).
TEST(CameraFrameNumbers, GapsCountJitterDoesNot) {
  auto timeline = [](const std::vector<int>& numbers, double late_s = 0, int late_frame = -1) {
    std::vector<double> t;
    for (int k : numbers) t.push_back(std::round((k / 30.0 + (k == late_frame ? late_s : 0)) * 1000) / 1000);
    return t;
  };
  std::vector<int> all(53);
  for (int k = 0; k < 53; ++k) all[static_cast<std::size_t>(k)] = k;
  EXPECT_EQ(CameraFrameNumbers(timeline(all)), all);
  // One frame 20 ms (0.6 period) late: the next makes up for it, nothing is skipped.
  EXPECT_EQ(CameraFrameNumbers(timeline(all, 0.020, 7)), all);
  EXPECT_EQ(CameraFrameNumbers(timeline(all, -0.020, 7)), all);
  // Frames 5, 20 and 21 missing: the others keep their numbers.
  std::vector<int> gaps;
  for (int k : all)
    if (k != 5 && k != 20 && k != 21) gaps.push_back(k);
  EXPECT_EQ(CameraFrameNumbers(timeline(gaps)), gaps);
  // A one-hour gap after frame 10: the number after it is 108 011 within 0.1 %.
  std::vector<double> hour = timeline(all);
  for (std::size_t k = 11; k < hour.size(); ++k) hour[k] += 3600;
  const auto far = CameraFrameNumbers(hour);
  ASSERT_EQ(far.size(), 53u);
  EXPECT_NEAR(far[11], 108011, 108.0);
  EXPECT_EQ(far[10], 10);
  // With the nominal rate (camera.fps): a 29.97 fps camera declared as 30 counts no drops over
  // 3000 frames, and steps alternating 25 / 42 ms (mean 33.5) none either.
  std::vector<double> ntsc(3000), alternating(53);
  for (std::size_t k = 0; k < ntsc.size(); ++k) ntsc[k] = std::round(k / 29.97 * 1000) / 1000;
  const auto ntsc_numbers = CameraFrameNumbers(ntsc, 30);
  ASSERT_EQ(ntsc_numbers.size(), 3000u);
  EXPECT_EQ(ntsc_numbers.back(), 2999);
  for (std::size_t k = 1; k < alternating.size(); ++k)
    alternating[k] = alternating[k - 1] + (k % 2 ? 0.025 : 0.042);
  EXPECT_EQ(CameraFrameNumbers(alternating, 30), all);
  // No step near the nominal period: the timestamps cannot tell.
  EXPECT_TRUE(CameraFrameNumbers(timeline(all), 300).empty());
  // Nothing to tell from: under 3 frames, a repeated or a decreasing time.
  EXPECT_TRUE(CameraFrameNumbers({0.0, 0.033}).empty());
  EXPECT_TRUE(CameraFrameNumbers({0.0, 0.033, 0.033, 0.1}).empty());
  EXPECT_TRUE(CameraFrameNumbers({0.0, 0.067, 0.033}).empty());
}

// A video whose container rate is not study.yaml's camera.fps: the times follow the container and
// the trial says so (a markers.csv of them would be read by camera.fps).
TEST(GraspTrack, AContainerRateUnlikeCameraFpsIsNoted) {
  const fs::path shipped = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "displacement";
  const fs::path d = TempDir("rate");
  fs::copy_file(shipped / "study.yaml", d / "study.yaml");  // camera.fps 30
  fs::create_directories(d / "t01");
  fs::copy_file(shipped / "S1-01" / "trial.yaml", d / "t01" / "trial.yaml");
  ASSERT_TRUE(ReencodeShippedTrial(d / "t01" / "video.mkv", "MJPG", 20));
  const Study st = LoadStudy(d);
  const VideoTrialResult r = AnalyzeTrialVideo(st.spec, st.trials[0]);
  EXPECT_NEAR(r.fps, 20, 0.05);
  EXPECT_NE(std::find(r.notes.begin(), r.notes.end(),
                      "video.mkv: the container's frame rate 20 fps is more than 10 % from camera.fps 30 in "
                      "study.yaml; times follow the container"),
            r.notes.end())
      << (r.notes.empty() ? "" : r.notes[0]);
  fs::remove_all(d);
}

// In MKV every frame carries its own timestamp: a frame lost in a damaged part of the file (or
// dropped by the camera) shows as a step of two frame periods. The count is an estimate there, so
// one frame short passes; the trial says how many frames the timestamps skip.
TEST(GraspTrack, AFrameLostInAnMkvIsCountedFromItsTimestamps) {
  const fs::path shipped = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "displacement";
  const fs::path d = TempDir("mkv_lost");
  fs::copy_file(shipped / "study.yaml", d / "study.yaml");
  fs::create_directories(d / "t01");
  fs::copy_file(shipped / "S1-01" / "trial.yaml", d / "t01" / "trial.yaml");
  // The shipped AVI's 53 frames, as MJPEG in MKV.
  const fs::path video = d / "t01" / "video.mkv";
  ASSERT_TRUE(ReencodeShippedTrial(video, "MJPG", 30));
  const VideoTrack whole = TrackVideo(video, LoadStudy(d).spec);
  EXPECT_EQ(whole.frames, 53);
  EXPECT_EQ(whole.skipped_frames, 0);
  {
    std::fstream f(video, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(17000);
    const std::string garbage(2000, '\xAB');
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  EXPECT_TRUE(ValidateStudy(d).empty());
  const Study st = LoadStudy(d);
  const VideoTrack lost = TrackVideo(video, st.spec);
  EXPECT_EQ(lost.frames, 53);  // camera frames: 52 decoded and the one missing
  EXPECT_TRUE(lost.container_timestamps);
  EXPECT_EQ(lost.skipped_frames, 1);
  // Frames keep the camera's numbers and times: the last is still frame 52 at 52 / 30 s, every
  // row's t_s is its frame / fps within MKV's 1 ms rounding, and one frame number has no rows.
  EXPECT_EQ(lost.markers.frame.back(), 52);
  EXPECT_NEAR(lost.markers.t_s.back(), whole.markers.t_s.back(), 0.002);
  std::set<int> numbers;
  for (std::size_t i = 0; i < lost.markers.frame.size(); ++i) {
    EXPECT_NEAR(lost.markers.t_s[i], lost.markers.frame[i] / 30.0, 0.001) << i;
    numbers.insert(lost.markers.frame[i]);
  }
  EXPECT_EQ(numbers.size(), 52u);
  for (std::size_t i = 0; i < lost.leds.frame.size(); ++i)
    EXPECT_NEAR(lost.leds.t_s[i], lost.leds.frame[i] / 30.0, 0.001) << i;
  const VideoTrialResult r = AnalyzeTrialVideo(st.spec, st.trials[0]);
  EXPECT_NE(
      std::find(r.notes.begin(), r.notes.end(),
                "video.mkv: the container's timestamps skip 1 frame(s) (dropped by the camera, or lost in a "
                "damaged part of the file); the other frames keep the camera's numbers and times, the "
                "missing ones are gaps"),
      r.notes.end());
  const fs::path out = d.parent_path() / (d.filename().string() + "_tracked");
  const auto tracked = TrackStudy(d, out, {}, false);
  ASSERT_EQ(tracked.size(), 1u);
  EXPECT_EQ(tracked[0].status, "ok");
  EXPECT_EQ(tracked[0].frames, 52);
  EXPECT_EQ(tracked[0].skipped_frames, 1);  // `grasp track` prints "52 frames (1 skipped …)"
  fs::remove_all(out);
  fs::remove_all(d);
}

// An LED spot outside the video's frames is a validate problem at its study.yaml line, once
// (validate said ok, and analyze and track failed every trial with a line-less message).
TEST(ValidateStudy, AnLedSpotOutsideTheFramesIsAProblemAtItsLine) {
  const fs::path d = TempDir("led_outside"),
                 shipped = fs::path(GRASPKIT_SOURCE_DIR) / "datasets" / "contact_force";
  std::string yaml = ReadFile(shipped / "study.yaml");
  const std::string from = "object_table: {x: 12,";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "object_table: {x: 1e300,");
  WriteFileAtomic(d / "study.yaml", yaml);
  fs::copy(shipped / "S1-01", d / "S1-01");
  fs::copy(shipped / "S1-02", d / "S1-02");
  const auto problems = ValidateStudy(d);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            (d / "study.yaml").string() +
                ":18: camera.leds.object_table: spot at (1e+300, 10) r=4 lies outside the 320x240 "
                "frames of " +
                (d / "S1-01" / "video.avi").string());
  fs::remove_all(d);
}

TEST(GraspTrack, StudyToMarkersAndLedsAndBadTrialSkipped) {
  const auto d = MakeStudy("cli", "MJPG", ".avi");
  WriteText(d / "t02" / "trial.yaml", "format: grasp-trial/1\nsubject: S1\ncondition: {speed: slow, mass_g: 30}\n");
  WriteText(d / "t02" / "video.avi", "garbage, not a video");
  const fs::path out = d.parent_path() / (d.filename().string() + "_out");
  fs::remove_all(out);
  const std::string cmd = std::string(GRASPKIT_GRASP_EXE) + " track " + d.string() + " --out " + out.string() + " > " +
                          (out.string() + ".log") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 1);  // one trial failed
  EXPECT_TRUE(fs::exists(out / "t01" / "markers.csv"));
  EXPECT_TRUE(fs::exists(out / "t01" / "leds.csv"));
  EXPECT_FALSE(fs::exists(out / "t02"));
  const auto m = ReadMarkers(out / "t01" / "markers.csv");
  EXPECT_EQ(m.frame.size(), 5u * kFrames - 3u);
  const auto l = ReadLeds(out / "t01" / "leds.csv");
  EXPECT_EQ(l.frame.size(), 3u * kFrames);
  // A single video with --study.
  const std::string one = std::string(GRASPKIT_GRASP_EXE) + " track " + (d / "t01" / "video.avi").string() +
                          " --study " + d.string() + " --out " + (out / "one").string() + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(one.c_str())), 0);
  EXPECT_TRUE(fs::exists(out / "one" / "markers.csv"));
  // Tracked again after t01's video went bad: its earlier tables do not stay as if it had been
  // tracked (the study's trial folder goes; a single video's --out folder stays, emptied).
  WriteText(d / "t01" / "video.avi", "garbage too");
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 1);
  EXPECT_FALSE(fs::exists(out / "t01"));
  EXPECT_EQ(WEXITSTATUS(std::system(one.c_str())), 3);  // the video is bad input
  EXPECT_TRUE(fs::is_directory(out / "one"));
  EXPECT_FALSE(fs::exists(out / "one" / "markers.csv"));
  EXPECT_FALSE(fs::exists(out / "one" / "leds.csv"));
  WriteDisplacementVideo(d / "t01" / "video.avi", "MJPG", 2.0);
  // Into the study or one of its trials: refused before any work, nothing written there.
  for (const std::string& into : {std::string(" track ") + d.string() + " --out " + (d / "sub").string(),
                                  std::string(" track ") + d.string() + " --out " + (d / "t01").string(),
                                  std::string(" track ") + (d / "t01" / "video.avi").string() + " --study " +
                                      d.string() + " --out " + (d / "t01").string()}) {
    EXPECT_EQ(
        WEXITSTATUS(std::system((std::string(GRASPKIT_GRASP_EXE) + into + " > /dev/null 2>&1").c_str())), 3)
        << into;
    EXPECT_FALSE(fs::exists(d / "sub"));
    EXPECT_FALSE(fs::exists(d / "t01" / "t01"));
    EXPECT_FALSE(fs::exists(d / "t01" / "markers.csv"));
  }
  const std::string nostudy = std::string(GRASPKIT_GRASP_EXE) + " track " + (d / "t01" / "video.avi").string() +
                              " --out " + (out / "two").string() + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(nostudy.c_str())), 3);
  fs::remove_all(d);
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

}  // namespace
}  // namespace graspkit::analysis

namespace graspkit::analysis {
namespace {

// A markers-only trial (markers.csv + leds.csv, no video) of the displacement scene above, with
// object markers missing in frames [gap_from, gap_to] and the contact LEDs lit or not.
fs::path MarkersOnlyStudy(const std::string& name, int gap_from, int gap_to, bool contacts) {
  const fs::path d = TempDir(name);
  WriteText(d / "study.yaml", kStudyYaml);
  WriteText(d / "t01" / "trial.yaml", "format: grasp-trial/1\nsubject: S1\n");
  std::string m = "frame,t_s,marker,x_px,y_px,quality\n", l = "frame,t_s,led,on\n";
  static const double ox[5] = {-60, 0, 0, 30, 60}, oy[5] = {0, -40, 40, 0, 10};
  for (int k = 0; k < kFrames; ++k) {
    const std::string t = FormatNumber(k / 30.0);
    const cv::Point2d s = ObjectShift(k);
    if (k < gap_from || k > gap_to)
      for (int i = 0; i < 5; ++i)
        m += std::to_string(k) + "," + t + ",o" + std::to_string(i + 1) + "," +
             FormatNumber(320 + ox[i] + s.x) + "," + FormatNumber(240 + oy[i] + s.y) + ",1\n";
    l += std::to_string(k) + "," + t + ",object_table," + (k < kLift ? "1" : "0") + "\n";
    l += std::to_string(k) + "," + t + ",index_object," + (contacts && k >= kIndexOn ? "1" : "0") + "\n";
    l += std::to_string(k) + "," + t + ",thumb_object," + (contacts && k >= kThumbOn ? "1" : "0") + "\n";
  }
  WriteText(d / "t01" / "markers.csv", m);
  WriteText(d / "t01" / "leds.csv", l);
  return d;
}

// What applies but could not be measured is said in the notes (the displacement columns were left
// empty with no word when the object markers were missing where they are read, or when no
// contact LED ever lit).
TEST(AnalyzeTrialVideo, DisplacementThatCannotBeMeasuredIsSaid) {
  auto notes_of = [](const fs::path& d) {
    const Study st = LoadStudy(d);
    const VideoTrialResult r = AnalyzeTrialVideo(st.spec, st.trials.front());
    EXPECT_EQ(r.status, "ok");
    std::string all;
    for (const auto& n : r.notes) all += n + "\n";
    fs::remove_all(d);
    return std::make_pair(r, all);
  };
  {
    const auto [r, notes] = notes_of(MarkersOnlyStudy("mo_whole", 1000, -1, true));
    EXPECT_TRUE(r.disp_first_mm && r.disp_lift_mm && r.disp_total_mm);
    EXPECT_EQ(notes, "");
  }
  {
    const auto [r, notes] = notes_of(MarkersOnlyStudy("mo_rest", 5, 40, true));  // no rest frames
    EXPECT_FALSE(r.disp_first_mm || r.disp_lift_mm || r.disp_total_mm);
    EXPECT_EQ(notes,
              "object displacement not measured: no object marker (o1, o2, o3, o4 and o5) seen in the 5 "
              "frames before "
              "the first contact (frame 20)\n");
  }
  {
    const auto [r, notes] = notes_of(MarkersOnlyStudy("mo_lift", 30, 59, true));  // gone before lift-off
    EXPECT_TRUE(r.disp_first_mm);
    EXPECT_FALSE(r.disp_lift_mm || r.disp_total_mm);
    EXPECT_EQ(notes,
              "disp_lift_mm and disp_total_mm not measured: no object marker (o1, o2, o3, o4 and o5) seen at "
              "lift-off "
              "(frames 44-45)\n");
  }
  {
    const auto [r, notes] =
        notes_of(MarkersOnlyStudy("mo_second", 24, 29, true));  // around the second contact
    EXPECT_TRUE(r.disp_total_mm);
    EXPECT_FALSE(r.disp_first_mm || r.disp_lift_mm);
    EXPECT_EQ(
        notes,
        "disp_first_mm and disp_lift_mm not measured: no object marker (o1, o2, o3, o4 and o5) seen at the "
        "second contact (frame 26)\n");
  }
  {
    const auto [r, notes] = notes_of(MarkersOnlyStudy("mo_dark", 1000, -1, false));
    EXPECT_FALSE(r.disp_first_mm || r.disp_total_mm);
    EXPECT_EQ(notes,
              "no contact LED (index_object, thumb_object) ever lit: no contact instants from the camera and "
              "no object "
              "displacement\n");
  }
}

}  // namespace
}  // namespace graspkit::analysis
