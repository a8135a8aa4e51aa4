// Study generator: model → sensors (forces at 200 Hz, overhead video) → files per FORMATS.md.
#include "graspkit/datasets/study_generator.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "graspkit/analysis/study.hpp"
#include "graspkit/analysis/video_io.hpp"
#include "graspkit/datasets/frame_renderer.hpp"
#include "graspkit/datasets/overhead_camera.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/human_grasp.hpp"
#include "graspkit/models/progress.hpp"
#include "graspkit/models/seeded_rng.hpp"
#include "graspkit/models/yaml_io.hpp"

namespace graspkit::datasets {
namespace fs = std::filesystem;
using models::SeededRng;
using models::Vec3;

namespace {

constexpr double kForceRateHz = 200.0;  // thesis §5.3.1: 5 ms sampling interval
const char* const kLedNames[3] = {"object_table", "index_object", "thumb_object"};
const char* const kFingerMarkers[7] = {"index_mcp", "index_pip", "index_dip", "index_tip", "thumb_mcp", "thumb_ip", "thumb_tip"};

double Round(double v, double digits) {
  const double s = std::pow(10.0, digits);
  return std::round(v * s) / s;
}
std::string Num(double v, double digits = 6) { return FormatNumber(Round(v, digits)); }

void EmitNum(YAML::Emitter& e, double v, double digits = 6) {
  if (std::isfinite(v))
    e << YAML::Value << Num(v, digits);
  else
    e << YAML::Value << YAML::Null;
}

struct Cell {
  std::vector<std::pair<std::string, std::string>> condition;  // for trial.yaml
  models::GraspSpeed speed = models::GraspSpeed::kNatural;
  double mass_g = 230;
  std::string designated = "none";
  bool vision = false;
};

std::vector<Cell> Cells(const std::string& experiment) {
  std::vector<Cell> cells;
  if (experiment == "displacement") {
    for (auto sp : {models::GraspSpeed::kFast, models::GraspSpeed::kSlow})
      for (double m : {30.0, 120.0, 210.0, 300.0}) {
        Cell c;
        c.speed = sp;
        c.mass_g = m;
        c.condition = {{"speed", models::ToString(sp)}, {"mass_g", Num(m)}};
        cells.push_back(c);
      }
  } else if (experiment == "contact_force") {
    for (const char* d : {"none", "index", "none", "thumb"}) {
      Cell c;
      c.designated = d;
      c.condition = {{"designated", d}};
      cells.push_back(c);
    }
  } else {
    for (bool v : {false, true}) {
      Cell c;
      c.vision = v;
      c.mass_g = 15;
      c.condition = {{"vision", v ? "true" : "false"}};
      cells.push_back(c);
    }
  }
  return cells;
}

struct Design {
  std::string experiment;
  models::GraspObjectParams object;  // grasp experiments
  double width_mm = 55, height_mm = 100, study_mass_g = 230;
  bool forces = false;
  bool finger_markers = false;
  int subjects = 5, trials = 4;
};

Design MakeDesign(const StudyGeneratorOptions& o) {
  Design d;
  d.experiment = o.experiment;
  auto cells = Cells(o.experiment);
  if (o.experiment == "displacement") {
    // The empty can of §5.2.1 (30 g; calibrated weights make 120/210/300 g).
    d.object.radius_m = 0.033;
    d.object.height_m = 0.115;
    d.object.grip_height_m = 0.07;
    d.object.load_cell_radius_m = 0.028;
    d.width_mm = 66, d.height_mm = 115, d.study_mass_g = 30;
    d.subjects = 3;
  } else if (o.experiment == "contact_force") {
    d.forces = true;
    d.subjects = 5;
  } else {
    d.width_mm = 55, d.height_mm = 12, d.study_mass_g = 15;
    d.finger_markers = true;
    d.subjects = 5;
  }
  d.trials = static_cast<int>(cells.size());
  if (o.subjects > 0) d.subjects = o.subjects;
  if (o.trials > 0) d.trials = o.trials;
  return d;
}

/// Object fiducials on the top face, object frame [m]; distinct x so naming left to right is
/// stable (FORMATS: o1..oN from left to right in the first frame, ties top first).
const std::array<Eigen::Vector2d, 5>& MarkerLayout(const std::string& experiment) {
  static const std::array<Eigen::Vector2d, 5> can = {Eigen::Vector2d(-0.020, 0.007), Eigen::Vector2d(-0.008, -0.019),
                                                      Eigen::Vector2d(0.001, 0.006), Eigen::Vector2d(0.010, 0.020),
                                                      Eigen::Vector2d(0.021, -0.008)};
  static const std::array<Eigen::Vector2d, 5> block = {Eigen::Vector2d(-0.017, 0.006), Eigen::Vector2d(-0.007, -0.016),
                                                        Eigen::Vector2d(0.001, 0.005), Eigen::Vector2d(0.009, 0.017),
                                                        Eigen::Vector2d(0.018, -0.007)};
  return experiment == "displacement" ? can : block;
}
constexpr double kMarkerRadius_m = 0.003;
constexpr double kFingerMarkerRadius_m = 0.0025;

struct LedSpotPx {
  double x, y, r;
};
std::array<LedSpotPx, 3> LedSpots(int width) {
  const double s = width / 640.0;
  std::array<LedSpotPx, 3> spots{};
  for (int i = 0; i < 3; ++i) spots[i] = {Round((24 + 40 * i) * s, 1), Round(20 * s, 1), std::max(4.0, Round(7 * s, 0))};
  return spots;
}

// Grey levels of the scene.
constexpr float kTable = 95, kObjectSide = 150, kObjectTop = 215, kMarker = 35, kSkin = 168, kLedOff = 45, kLedOn = 245;

/// One frame's scene description for the grasp experiments, plus marker truth.
struct MarkerTruth {
  std::string name;
  Eigen::Vector2d px;
  bool visible = true;
};

struct Piece {
  Eigen::Vector2d a, b;
  double r_px;
  bool over;  // above the object's top face
};

struct TrialFiles {
  std::uintmax_t bytes = 0;
  std::size_t frames = 0;
};

class VideoOut {
 public:
  VideoOut(const fs::path& final_path, const std::string& codec, double fps, int w, int h) : final_(final_path) {
    part_ = final_path.parent_path() / ("video.part" + final_path.extension().string());
    // FFmpeg backend (analysis/video_io.hpp): its MJPEG output decodes everywhere and is byte-deterministic.
    writer_ = analysis::CreateVideo(part_.string(), codec == "ffv1" ? "FFV1" : "MJPG", fps, cv::Size(w, h));
    if (!writer_)
      throw std::runtime_error("cannot open video writer for " + part_.string() + " (OpenCV without FFmpeg?)");
  }
  void Write(const cv::Mat& grey) {
    cv::cvtColor(grey, bgr_, cv::COLOR_GRAY2BGR);
    writer_->Write(bgr_);
  }
  void Close() {
    writer_->Close();
    fs::rename(part_, final_);
  }

 private:
  fs::path final_, part_;
  std::unique_ptr<analysis::VideoWriter> writer_;
  cv::Mat bgr_;
};

void WriteTrialYaml(const fs::path& dir, const std::string& subject, const Cell& cell) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "grasp-trial/1";
  e << YAML::Key << "subject" << YAML::Value << subject;
  e << YAML::Key << "condition" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [k, v] : cell.condition) {
    e << YAML::Key << k;
    if (v == "true" || v == "false")
      e << YAML::Value << (v == "true");
    else
      e << YAML::Value << v;
  }
  e << YAML::EndMap << YAML::EndMap;
  WriteYamlAtomic(dir / "trial.yaml", e);
}

/// Sensor chain of one force channel: white noise, offset + random-walk drift, 50 Hz hum.
struct ChannelNoise {
  double white_N, offset_N, drift_N_per_sqrt_s, hum_N, hum_phase;
  double drift = 0;
};

struct RawScale {
  double scale_N_per_V, offset_V;
};

std::array<RawScale, 5> RawScales(std::uint64_t seed) {
  SeededRng rng(models::MixSeed(seed, 0xad0u));
  const double base[5] = {2.0, 2.2, 4.0, 4.0, 4.0};
  std::array<RawScale, 5> r{};
  for (int c = 0; c < 5; ++c) r[c] = {Round(base[c] * rng.Uniform(0.95, 1.05), 4), Round(rng.Uniform(-0.02, 0.02), 4)};
  return r;
}

std::string ChannelName(int c, bool raw) {
  static const char* n[5] = {"index", "thumb", "load1", "load2", "load3"};
  return std::string(n[c]) + (raw ? "_V" : "_N");
}

TrialFiles WriteForces(const fs::path& dir, const models::GraspSimulation& sim, const StudyGeneratorOptions& o,
                       SeededRng& rng) {
  TrialFiles tf;
  const std::size_t n = static_cast<std::size_t>(std::floor(sim.plan.duration_s * kForceRateHz + 1e-9)) + 1;
  std::vector<std::string> header_true = {"t_s"}, header = {"t_s"};
  for (int c = 0; c < 5; ++c) header_true.push_back(ChannelName(c, false)), header.push_back(ChannelName(c, o.raw_volts));
  CsvWriter truth(header_true), meas(header);
  const double ns = o.noise_scale;
  std::array<ChannelNoise, 5> ch{};
  for (int c = 0; c < 5; ++c) {
    const bool gauge = c < 2;
    ch[c] = {ns * (gauge ? 0.003 : 0.008), ns * rng.Normal(0, gauge ? 0.01 : 0.02), ns * (gauge ? 0.002 : 0.004),
             ns * (gauge ? 0.0015 : 0.004), rng.Uniform(0, 2 * 3.14159265358979323846)};
  }
  const auto raw = RawScales(o.seed);
  const double dt = 1.0 / kForceRateHz;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / kForceRateHz;
    const auto& s = sim.At(t);
    const double f[5] = {s.force_N[0], s.force_N[1], s.load_N[0], s.load_N[1], s.load_N[2]};
    truth.Row().Add(Num(t, 6));
    meas.Row().Add(Num(t, 6));
    for (int c = 0; c < 5; ++c) {
      truth.Add(Num(f[c], 6));
      auto& q = ch[c];
      q.drift += q.drift_N_per_sqrt_s * std::sqrt(dt) * rng.Normal();
      const double v = f[c] + q.offset_N + q.drift + q.white_N * rng.Normal() +
                       q.hum_N * std::sin(2 * 3.14159265358979323846 * 50.0 * t + q.hum_phase);
      if (o.raw_volts) {
        // Amplifier output, digitised by a 16-bit ADC over ±10 V.
        const double volts = v / raw[c].scale_N_per_V + raw[c].offset_V;
        const double lsb = 20.0 / 65536.0;
        meas.Add(Num(std::round(volts / lsb) * lsb, 7));
      } else {
        meas.Add(Num(v, 5));
      }
    }
  }
  meas.WriteAtomic(dir / "forces.csv");
  truth.WriteAtomic(dir / "truth_forces.csv");
  return tf;
}

struct FrameTruth {
  std::vector<MarkerTruth> markers;
  std::array<bool, 3> leds{};
};

/// The per-thread canvas reset to the (vignetted) table. Without video only the truth is needed:
/// a 2×2 canvas makes the drawing calls free.
FrameCanvas& Canvas(const OverheadCamera& cam, const StudyGeneratorOptions& o) {
  thread_local FrameCanvas canvas;
  thread_local cv::Mat background;
  const int w = o.video ? cam.width_px : 2, h = o.video ? cam.height_px : 2;
  if (background.cols != w || background.rows != h) {
    FrameCanvas bg(w, h, kTable);
    bg.Vignette(0.10);
    bg.image().copyTo(background);
  }
  canvas.Reset(background);
  return canvas;
}

/// Renders one frame of a grasp trial; fills the marker truth.
cv::Mat RenderGraspFrame(const OverheadCamera& cam, const Design& d, const models::GraspSimulation& sim,
                         const models::GraspSample& s, const std::array<int, 5>& marker_order, double back_m,
                         const StudyGeneratorOptions& o, SeededRng& rng, FrameTruth& ft) {
  const auto& obj = sim.object;
  const Vec3 P = s.object_m;
  const double top_z = P.z() + obj.height_m;
  FrameCanvas& cv = Canvas(cam, o);

  // Hand: digits (tip → knuckle), palm and forearm as capsules; split into pieces so the parts
  // above the top face occlude it and those below are hidden by the object.
  const Vec3 a(std::cos(sim.plan.axis_rad), std::sin(sim.plan.axis_rad), 0);
  Vec3 back = sim.plan.hand_start_m - sim.plan.object_start_m;
  back.z() = 0;
  back.normalize();
  const Vec3 mid = 0.5 * (s.tip_m[0] + s.tip_m[1]);
  const double zk = std::max(top_z + 0.02, mid.z() + 0.03);
  std::vector<Piece> pieces;
  auto add_capsule = [&](const Vec3& p0, const Vec3& p1, double r_m) {
    const int np = 6;
    for (int i = 0; i < np; ++i) {
      const Vec3 q0 = p0 + (p1 - p0) * (double(i) / np), q1 = p0 + (p1 - p0) * (double(i + 1) / np);
      const double zm = 0.5 * (q0.z() + q1.z());
      pieces.push_back({cam.Project(q0), cam.Project(q1), r_m * cam.PxPerMetreAt(zm), zm > top_z});
    }
  };
  for (int dg = 0; dg < 2; ++dg) {
    const double sgn = dg == 0 ? 1.0 : -1.0;
    const Vec3 knuckle = Vec3(mid.x(), mid.y(), zk) + back * back_m + sgn * a * 0.014;
    add_capsule(s.tip_m[dg], knuckle, dg == 0 ? 0.008 : 0.0095);
  }
  const Vec3 palm = Vec3(mid.x(), mid.y(), zk + 0.01) + back * (back_m + 0.03);
  add_capsule(palm - a * 0.012, palm + a * 0.012, 0.026);
  add_capsule(palm, palm + back * 0.2 + Vec3(0, 0, 0.05), 0.03);

  for (const auto& pc : pieces)
    if (!pc.over) cv.FillCapsule(pc.a, pc.b, pc.r_px, kSkin);
  // Object: base outline to top face (side wall), top face, fiducials.
  for (int i = 0; i <= 4; ++i) {
    const double z = P.z() + obj.height_m * i / 4.0;
    cv.FillDisc(cam.Project(Vec3(P.x(), P.y(), z)), obj.radius_m * cam.PxPerMetreAt(z), kObjectSide);
  }
  cv.FillDisc(cam.Project(Vec3(P.x(), P.y(), top_z)), obj.radius_m * cam.PxPerMetreAt(top_z) - 0.8, kObjectTop);
  const auto& layout = MarkerLayout(d.experiment);
  const double r_marker_px = kMarkerRadius_m * cam.PxPerMetreAt(top_z);
  ft.markers.clear();
  for (int i = 0; i < 5; ++i) {
    const int m = marker_order[i];
    const Eigen::Vector2d px = cam.Project(Vec3(P.x() + layout[m].x(), P.y() + layout[m].y(), top_z));
    cv.FillDisc(px, r_marker_px, kMarker);
    bool visible = true;
    for (const auto& pc : pieces)
      if (pc.over && DistanceToSegment(px, pc.a, pc.b) < pc.r_px + r_marker_px + 0.5) visible = false;
    ft.markers.push_back({"o" + std::to_string(i + 1), px, visible});
  }
  for (const auto& pc : pieces)
    if (pc.over) cv.FillCapsule(pc.a, pc.b, pc.r_px, kSkin);
  // LEDs: lit while the contact holds at the frame instant.
  ft.leds = {s.on_table, s.contact[0], s.contact[1]};
  const auto spots = LedSpots(cam.width_px);
  for (int i = 0; i < 3; ++i) cv.FillDisc({spots[i].x, spots[i].y}, spots[i].r, ft.leds[i] ? kLedOn : kLedOff);
  return cv.Finish(0.6, 2.0 * o.noise_scale, rng);
}

cv::Mat RenderFingerFrame(const OverheadCamera& cam, const models::FingerMotionSimulation& sim,
                          const models::FingerMotionSample& s, const StudyGeneratorOptions& o, SeededRng& rng,
                          FrameTruth& ft) {
  const auto& p = sim.plan;
  FrameCanvas& cv = Canvas(cam, o);
  const double z = p.finger_plane_height_m;
  const auto& m = s.markers_m;
  // The cylinder between the pads (seen from above: a 12 mm wide bar along the pinch axis).
  const Vec3 axis = (m[3] - m[6]).normalized();
  const Vec3 perp(-axis.y(), axis.x(), 0);
  const double zc = z - 0.012;
  std::vector<Eigen::Vector2d> bar;
  for (const Vec3& q : {Vec3(m[6] + perp * 0.006), Vec3(m[3] + perp * 0.006), Vec3(m[3] - perp * 0.006), Vec3(m[6] - perp * 0.006)})
    bar.push_back(cam.Project(Vec3(q.x(), q.y(), zc)));
  cv.FillConvexPolygon(bar, kObjectTop);
  // Hand: palm behind the bases, forearm, finger segments.
  const Vec3 wrist_dir = -Vec3(std::cos(p.yaw_rad + 1.5708), std::sin(p.yaw_rad + 1.5708), 0);
  const Vec3 palm = 0.5 * (m[0] + m[4]) + wrist_dir * 0.03 + Vec3(0, 0, 0.01);
  const double ppm = cam.PxPerMetreAt(z);
  cv.FillCapsule(cam.Project(palm), cam.Project(palm + wrist_dir * 0.2), 0.032 * ppm, kSkin);
  cv.FillCapsule(cam.Project(m[0]), cam.Project(m[4]), 0.02 * ppm, kSkin);
  for (int j = 0; j < 3; ++j) cv.FillCapsule(cam.Project(m[j]), cam.Project(m[j + 1]), 0.0085 * ppm, kSkin);
  for (int j = 4; j < 6; ++j) cv.FillCapsule(cam.Project(m[j]), cam.Project(m[j + 1]), 0.0095 * ppm, kSkin);
  ft.markers.clear();
  for (int j = 0; j < 7; ++j) {
    const Eigen::Vector2d px = cam.Project(m[j]);
    cv.FillDisc(px, kFingerMarkerRadius_m * ppm, kMarker);
    ft.markers.push_back({kFingerMarkers[j], px, true});
  }
  ft.leds = {false, true, true};  // held in the air between the pads for the whole trial
  const auto spots = LedSpots(cam.width_px);
  for (int i = 0; i < 3; ++i) cv.FillDisc({spots[i].x, spots[i].y}, spots[i].r, ft.leds[i] ? kLedOn : kLedOff);
  return cv.Finish(0.6, 2.0 * o.noise_scale, rng);
}

struct VideoTruth {
  std::array<int, 3> first_on{-1, -1, -1};   // first frame each LED is lit
  int first_off_table = -1;                  // first frame the object_table LED is off
  std::map<std::string, std::vector<std::pair<int, int>>> hidden;  // marker → frame ranges
  int frames = 0;
};

void EmitFirstFinger(YAML::Emitter& e, int f_index, int f_thumb) {
  if (f_index < 0 || f_thumb < 0) {
    e << YAML::Value << YAML::Null;
    return;
  }
  e << YAML::Value << (f_index == f_thumb ? "both" : f_index < f_thumb ? "index" : "thumb");
}

/// Renders all frames (writes video if asked) and the per-frame truth CSVs.
template <class RenderFn>
VideoTruth WriteVideoAndTruth(const fs::path& dir, double duration_s, const StudyGeneratorOptions& o, const OverheadCamera& cam,
                              RenderFn render) {
  VideoTruth vt;
  const int frames = static_cast<int>(std::floor(duration_s * o.fps + 1e-9)) + 1;
  vt.frames = frames;
  std::unique_ptr<VideoOut> video;
  if (o.video)
    video = std::make_unique<VideoOut>(dir / (o.codec == "ffv1" ? "video.mkv" : "video.avi"), o.codec, o.fps, cam.width_px,
                                       cam.height_px);
  CsvWriter mk({"frame", "t_s", "marker", "x_px", "y_px", "visible"});
  CsvWriter leds({"frame", "t_s", "led", "on"});
  std::map<std::string, int> hidden_since;
  FrameTruth ft;
  for (int k = 0; k < frames; ++k) {
    const double t = k / o.fps;
    cv::Mat img = render(t, ft);
    if (video) video->Write(img);
    const std::string ts = Num(t, 6);
    for (const auto& m : ft.markers) {
      mk.Row().Add(k).Add(ts).Add(m.name).Add(Num(m.px.x(), 4)).Add(Num(m.px.y(), 4)).Add(m.visible ? 1 : 0);
      auto it = hidden_since.find(m.name);
      if (!m.visible && it == hidden_since.end()) hidden_since[m.name] = k;
      if (m.visible && it != hidden_since.end()) {
        vt.hidden[m.name].push_back({it->second, k - 1});
        hidden_since.erase(it);
      }
    }
    for (int i = 0; i < 3; ++i) {
      leds.Row().Add(k).Add(ts).Add(kLedNames[i]).Add(ft.leds[i] ? 1 : 0);
      if (ft.leds[i] && vt.first_on[i] < 0) vt.first_on[i] = k;
    }
    if (!ft.leds[0] && vt.first_off_table < 0) vt.first_off_table = k;
  }
  for (const auto& [name, since] : hidden_since) vt.hidden[name].push_back({since, frames - 1});
  if (video) video->Close();
  mk.WriteAtomic(dir / "truth_markers.csv");
  leds.WriteAtomic(dir / "truth_leds.csv");
  return vt;
}

void EmitHidden(YAML::Emitter& e, const VideoTruth& vt) {
  e << YAML::Key << "hidden_markers" << YAML::Value << YAML::BeginSeq;
  for (const auto& [name, ranges] : vt.hidden)
    for (const auto& [a, b] : ranges)
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "marker" << YAML::Value << name << YAML::Key << "first_frame"
        << YAML::Value << a << YAML::Key << "last_frame" << YAML::Value << b << YAML::EndMap;
  e << YAML::EndSeq;
}

std::uintmax_t FolderBytes(const fs::path& dir) {
  std::uintmax_t b = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) b += e.file_size();
  return b;
}

void GenerateGraspTrialFiles(const fs::path& dir, const Design& d, const Cell& cell, const models::SubjectProfile& subj,
                             int trial_index, const StudyGeneratorOptions& o, const OverheadCamera& cam) {
  const std::uint64_t base = models::MixSeed(o.seed, 0x7u + static_cast<std::uint64_t>(std::stoi(subj.id.substr(1))),
                                             static_cast<std::uint64_t>(trial_index));
  SeededRng model_rng(models::MixSeed(base, 1)), sensor_rng(models::MixSeed(base, 2)), video_rng(models::MixSeed(base, 3));
  models::GraspObjectParams obj = d.object;
  obj.mass_kg = cell.mass_g * 1e-3;
  models::GraspCondition cond;
  cond.speed = cell.speed;
  cond.designated = cell.designated;
  const models::GraspSimulation sim = models::GenerateGraspTrial(subj, cond, obj, model_rng);
  const auto& tr = sim.truth;

  WriteTrialYaml(dir, subj.id, cell);
  if (d.forces) WriteForces(dir, sim, o, sensor_rng);

  // Name the fiducials o1..o5 left to right in the first frame (ties: top first).
  const auto& layout = MarkerLayout(d.experiment);
  std::array<int, 5> order{0, 1, 2, 3, 4};
  {
    const Vec3 P0 = sim.samples.front().object_m;
    std::array<Eigen::Vector2d, 5> px;
    for (int i = 0; i < 5; ++i) px[i] = cam.Project(Vec3(P0.x() + layout[i].x(), P0.y() + layout[i].y(), P0.z() + obj.height_m));
    std::stable_sort(order.begin(), order.end(), [&](int a0, int b0) {
      return px[a0].x() != px[b0].x() ? px[a0].x() < px[b0].x() : px[a0].y() < px[b0].y();
    });
  }
  const double back_m = video_rng.Uniform(0.02, 0.04);
  const VideoTruth vt = WriteVideoAndTruth(dir, sim.plan.duration_s, o, cam, [&](double t, FrameTruth& ft) {
    return RenderGraspFrame(cam, d, sim, sim.At(t), order, back_m, o, video_rng, ft);
  });

  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "grasp-truth/1";
  e << YAML::Key << "experiment" << YAML::Value << d.experiment;
  e << YAML::Key << "subject" << YAML::Value << subj.id;
  e << YAML::Key << "first_finger" << YAML::Value << models::ToString(tr.first_finger);
  e << YAML::Key << "first_finger_video";
  EmitFirstFinger(e, vt.first_on[1], vt.first_on[2]);
  e << YAML::Key << "pattern" << YAML::Value << models::ToString(sim.plan.pattern);
  e << YAML::Key << "t_contact_index_s";
  EmitNum(e, tr.t_contact_s[0]);
  e << YAML::Key << "t_contact_thumb_s";
  EmitNum(e, tr.t_contact_s[1]);
  e << YAML::Key << "contact_lag_s";
  EmitNum(e, tr.t_contact_s[1] - tr.t_contact_s[0]);
  e << YAML::Key << "t_liftoff_s";
  EmitNum(e, tr.t_liftoff_s);
  e << YAML::Key << "first_force_mean_N";
  EmitNum(e, tr.first_force_mean_N);
  e << YAML::Key << "first_force_sd_N";
  EmitNum(e, tr.first_force_sd_N);
  e << YAML::Key << "first_force_slope_N_per_s";
  EmitNum(e, tr.first_force_slope_N_per_s, 4);
  e << YAML::Key << "disp_first_mm";
  EmitNum(e, tr.disp_first_mm, 4);
  e << YAML::Key << "disp_lift_mm";
  EmitNum(e, tr.disp_lift_mm, 4);
  e << YAML::Key << "disp_total_mm";
  EmitNum(e, tr.disp_total_mm, 4);
  e << YAML::Key << "ratio_index" << YAML::Value << YAML::Null;
  e << YAML::Key << "theta_range_deg" << YAML::Value << YAML::Null;
  e << YAML::Key << "max_height_mm";
  EmitNum(e, tr.max_height_mm, 3);
  e << YAML::Key << "peak_force_N" << YAML::Value << YAML::Flow << YAML::BeginSeq << Num(tr.peak_force_N[0], 4)
    << Num(tr.peak_force_N[1], 4) << YAML::EndSeq;
  e << YAML::Key << "grip_force_N";
  EmitNum(e, sim.plan.grip_force_N, 4);
  e << YAML::Key << "mass_g";
  EmitNum(e, cell.mass_g);
  e << YAML::Key << "speed" << YAML::Value << models::ToString(cell.speed);
  e << YAML::Key << "designated" << YAML::Value << cell.designated;
  e << YAML::Key << "frames" << YAML::Value << vt.frames;
  e << YAML::Key << "frame_contact_index" << YAML::Value << vt.first_on[1];
  e << YAML::Key << "frame_contact_thumb" << YAML::Value << vt.first_on[2];
  e << YAML::Key << "frame_liftoff" << YAML::Value << vt.first_off_table;
  EmitHidden(e, vt);
  e << YAML::Key << "marker_plane_mm_per_px";
  EmitNum(e, cam.MmPerPxAt(obj.height_m), 6);
  e << YAML::Key << "files" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "markers" << YAML::Value
    << "truth_markers.csv" << YAML::Key << "leds" << YAML::Value << "truth_leds.csv";
  if (d.forces) e << YAML::Key << "forces" << YAML::Value << "truth_forces.csv";
  e << YAML::EndMap << YAML::EndMap;
  WriteYamlAtomic(dir / "truth.yaml", e);
}

void GenerateFingerTrialFiles(const fs::path& dir, const Cell& cell, const models::SubjectProfile& subj, int trial_index,
                              const StudyGeneratorOptions& o, const OverheadCamera& cam) {
  const std::uint64_t base = models::MixSeed(o.seed, 0x7u + static_cast<std::uint64_t>(std::stoi(subj.id.substr(1))),
                                             static_cast<std::uint64_t>(trial_index));
  SeededRng model_rng(models::MixSeed(base, 1)), video_rng(models::MixSeed(base, 3));
  const auto plan = models::SampleFingerMotionPlan(subj, cell.vision, model_rng);
  const auto sim = models::SimulateFingerMotion(plan);
  const auto& tr = sim.truth;
  WriteTrialYaml(dir, subj.id, cell);
  const VideoTruth vt = WriteVideoAndTruth(dir, plan.duration_s(), o, cam, [&](double t, FrameTruth& ft) {
    return RenderFingerFrame(cam, sim, sim.At(t), o, video_rng, ft);
  });
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "grasp-truth/1";
  e << YAML::Key << "experiment" << YAML::Value << "finger_motion";
  e << YAML::Key << "subject" << YAML::Value << subj.id;
  for (const char* k : {"first_finger", "pattern", "t_contact_index_s", "t_contact_thumb_s", "t_liftoff_s", "first_force_mean_N",
                        "disp_first_mm", "disp_lift_mm"})
    e << YAML::Key << k << YAML::Value << YAML::Null;
  e << YAML::Key << "ratio_index";
  EmitNum(e, tr.ratio_index, 6);
  e << YAML::Key << "theta_range_deg" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : tr.theta_range_deg) e << Num(v, 4);
  e << YAML::EndSeq;
  e << YAML::Key << "theta_release_deg" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : tr.theta_release_deg) e << Num(v, 4);
  e << YAML::EndSeq;
  e << YAML::Key << "theta_definition" << YAML::Value << models::kFingerMotionThetaDefinition;
  e << YAML::Key << "index_tip_disp_mm";
  EmitNum(e, tr.index_tip_disp_mm, 4);
  e << YAML::Key << "thumb_tip_disp_mm";
  EmitNum(e, tr.thumb_tip_disp_mm, 4);
  e << YAML::Key << "peak_force_N";
  EmitNum(e, tr.peak_force_N, 4);
  e << YAML::Key << "compression_mm";
  EmitNum(e, tr.compression_mm, 4);
  e << YAML::Key << "t_peak_s";
  EmitNum(e, tr.t_peak_s, 4);
  e << YAML::Key << "frame_peak" << YAML::Value << static_cast<int>(std::lround(tr.t_peak_s * o.fps));
  e << YAML::Key << "vision" << YAML::Value << cell.vision;
  e << YAML::Key << "frames" << YAML::Value << vt.frames;
  EmitHidden(e, vt);
  e << YAML::Key << "marker_plane_mm_per_px";
  EmitNum(e, cam.MmPerPxAt(plan.finger_plane_height_m), 6);
  e << YAML::Key << "files" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "markers" << YAML::Value
    << "truth_markers.csv" << YAML::Key << "leds" << YAML::Value << "truth_leds.csv" << YAML::EndMap;
  e << YAML::EndMap;
  WriteYamlAtomic(dir / "truth.yaml", e);
}

void WriteStudyYaml(const fs::path& out, const Design& d, const StudyGeneratorOptions& o, const OverheadCamera& cam) {
  YAML::Emitter e;
  const std::string name = d.experiment == "contact_force" ? "contact-force" : d.experiment == "finger_motion" ? "finger-motion" : "displacement";
  e << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "grasp-study/1";
  e << YAML::Key << "name" << YAML::Value << name;
  e << YAML::Key << "experiment" << YAML::Value << d.experiment;
  e << YAML::Key << "object" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "mass_g" << YAML::Value << Num(d.study_mass_g) << YAML::Key << "width_mm" << YAML::Value << Num(d.width_mm)
    << YAML::Key << "height_mm" << YAML::Value << Num(d.height_mm);
  e << YAML::Key << "markers" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  if (!d.finger_markers)
    for (int i = 1; i <= 5; ++i) e << ("o" + std::to_string(i));
  e << YAML::EndSeq << YAML::EndMap;
  if (d.forces) {
    e << YAML::Key << "forces" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "rate_hz" << YAML::Value << Num(kForceRateHz);
    e << YAML::Key << "columns" << YAML::Value << YAML::BeginMap << YAML::Key << "time" << YAML::Value << "t_s";
    const auto raw = RawScales(o.seed);
    auto channel = [&](int c) {
      if (!o.raw_volts) {
        e << ChannelName(c, false);
        return;
      }
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "column" << YAML::Value << ChannelName(c, true) << YAML::Key
        << "scale_N_per_V" << YAML::Value << Num(raw[c].scale_N_per_V) << YAML::Key << "offset_V" << YAML::Value
        << Num(raw[c].offset_V) << YAML::EndMap;
    };
    e << YAML::Key << "index" << YAML::Value;
    channel(0);
    e << YAML::Key << "thumb" << YAML::Value;
    channel(1);
    e << YAML::Key << "table" << YAML::Value << (o.raw_volts ? YAML::Block : YAML::Flow) << YAML::BeginSeq;
    for (int c = 2; c < 5; ++c) channel(c);
    e << YAML::EndSeq << YAML::EndMap;
    e << YAML::Key << "lowpass_hz" << YAML::Value << 10 << YAML::EndMap;
  }
  e << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "fps" << YAML::Value << Num(o.fps);
  const double plane_z = d.finger_markers ? 0.06 : d.object.height_m;
  e << YAML::Key << "scale" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mm_per_px" << YAML::Value
    << Num(cam.MmPerPxAt(plane_z), 6) << YAML::EndMap;
  e << YAML::Key << "polarity" << YAML::Value << "dark";
  e << YAML::Key << "leds" << YAML::Value << YAML::BeginMap;
  const auto spots = LedSpots(cam.width_px);
  for (int i = 0; i < 3; ++i)
    e << YAML::Key << kLedNames[i] << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value
      << Num(spots[i].x) << YAML::Key << "y" << YAML::Value << Num(spots[i].y) << YAML::Key << "r" << YAML::Value
      << Num(spots[i].r) << YAML::EndMap;
  e << YAML::EndMap;
  e << YAML::Key << "markers" << YAML::Value << YAML::BeginMap;
  if (d.finger_markers) {
    e << YAML::Key << "object" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    e << YAML::Key << "index" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int j = 0; j < 4; ++j) e << kFingerMarkers[j];
    e << YAML::EndSeq << YAML::Key << "thumb" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int j = 4; j < 7; ++j) e << kFingerMarkers[j];
    e << YAML::EndSeq;
  } else {
    e << YAML::Key << "object" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int i = 1; i <= 5; ++i) e << ("o" + std::to_string(i));
    e << YAML::EndSeq;
  }
  e << YAML::EndMap << YAML::EndMap;
  // How it was made: enough to regenerate it bit for bit.
  e << YAML::Key << "generated_by" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "tool" << YAML::Value << "grasp generate" << YAML::Key << "experiment" << YAML::Value << d.experiment;
  e << YAML::Key << "subjects" << YAML::Value << d.subjects << YAML::Key << "trials" << YAML::Value << d.trials;
  e << YAML::Key << "seed" << YAML::Value << o.seed << YAML::Key << "fps" << YAML::Value << Num(o.fps);
  e << YAML::Key << "noise_scale" << YAML::Value << Num(o.noise_scale) << YAML::Key << "codec" << YAML::Value << o.codec;
  e << YAML::Key << "raw_volts" << YAML::Value << o.raw_volts << YAML::Key << "width_px" << YAML::Value << cam.width_px;
  e << YAML::Key << "height_px" << YAML::Value << cam.height_px << YAML::Key << "focal_px" << YAML::Value << Num(cam.focal_px);
  e << YAML::Key << "camera_height_mm" << YAML::Value << Num(cam.centre_m.z() * 1e3) << YAML::EndMap;
  e << YAML::EndMap;
  WriteYamlAtomic(out / "study.yaml", e);
}

}  // namespace

std::vector<std::array<double, 2>> ObjectMarkerLayout(const std::string& experiment) {
  std::vector<std::array<double, 2>> v;
  for (const auto& p : MarkerLayout(experiment)) v.push_back({p.x(), p.y()});
  return v;
}

const std::vector<std::string>& StudyExperiments() { return analysis::StudyExperimentNames(); }

const NameList& VideoCodecNames() {
  static const NameList names = {"mjpg", "ffv1"};
  return names;
}

bool StudyGeneratorOptions::Validate(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!IsOneOf(StudyExperiments(), experiment))
    return fail("experiment: expected " + JoinNames(StudyExperiments(), ", ", " or ") + ", got '" +
                experiment + "'");
  if (subjects < 0 || subjects > 99) return fail("subjects: expected 1..99 (0 = the thesis design)");
  if (trials < 0 || trials > 999) return fail("trials: expected 1..999 per subject (0 = one per condition cell)");
  if (out.empty()) return fail("--out: an output folder is required");
  if (!(fps >= 5 && fps <= 240)) return fail("fps: expected 5..240");
  if (!(noise_scale >= 0 && noise_scale <= 20)) return fail("noise_scale: expected 0..20");
  if (!IsOneOf(VideoCodecNames(), codec))
    return fail("codec: expected " + JoinNames(VideoCodecNames(), " or ") + ", got '" + codec + "'");
  if (width_px < 160 || width_px > 1920 || height_px < 120 || height_px > 1440 || width_px % 2 || height_px % 2)
    return fail("width/height: expected even sizes within 160x120..1920x1440");
  if (threads < 0) return fail("threads: expected >= 0");
  return true;
}

namespace {
// Writes the study into o.out (created; an existing generated study there is overwritten in
// place, trial by trial).
GenerateStudyResult GenerateInto(const StudyGeneratorOptions& o, std::chrono::steady_clock::time_point t0,
                                 const DeferredStop& stop) {
  CreateOutputFolder(o.out, "--out");
  // Trials run in parallel; OpenCV's own thread pool inside blur/colour conversion only adds
  // waiting on a loaded machine. Restored on exit.
  struct CvThreads {
    int saved = cv::getNumThreads();
    CvThreads() { cv::setNumThreads(1); }
    ~CvThreads() { cv::setNumThreads(saved); }
  } cv_threads;

  const Design d = MakeDesign(o);
  const auto cells = Cells(o.experiment);
  const OverheadCamera cam = OverheadCamera::WithSize(o.width_px, o.height_px);
  WriteStudyYaml(o.out, d, o, cam);

  struct Job {
    std::string id;
    int subject, trial;
  };
  std::vector<Job> jobs;
  const int width = d.trials >= 100 ? 3 : 2;
  for (int s = 1; s <= d.subjects; ++s)
    for (int t = 1; t <= d.trials; ++t) {
      char id[32];
      std::snprintf(id, sizeof id, "S%d-%0*d", s, width, t);
      if (o.only_trials.empty() || std::find(o.only_trials.begin(), o.only_trials.end(), id) != o.only_trials.end())
        jobs.push_back({id, s, t});
    }
  std::vector<models::SubjectProfile> profiles;
  for (int s = 1; s <= d.subjects; ++s) profiles.push_back(models::MakeSubjectProfile(s, o.seed));

  GenerateStudyResult result;
  result.folder = o.out;
  Progress progress("generate " + o.experiment, jobs.size(), o.progress);
  std::vector<std::size_t> frames(jobs.size(), 0);
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
  tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
    if (stop.requested()) return;  // the trials under way finish; no new one starts
    const Job& job = jobs[j];
    const fs::path dir = o.out / job.id;
    fs::create_directories(dir);
    const Cell& cell = cells[static_cast<std::size_t>(job.trial - 1) % cells.size()];
    if (d.finger_markers)
      GenerateFingerTrialFiles(dir, cell, profiles[job.subject - 1], job.trial, o, cam);
    else
      GenerateGraspTrialFiles(dir, d, cell, profiles[job.subject - 1], job.trial, o, cam);
    frames[j] = o.video ? static_cast<std::size_t>(LoadYamlFile(dir / "truth.yaml")["frames"].as<int>()) : 0;
    progress.Tick();
  });
  progress.Finish();
  for (const auto& j : jobs) result.trial_ids.push_back(j.id);
  for (auto f : frames) result.frames += f;
  result.bytes = FolderBytes(o.out);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}
}  // namespace

namespace {

// `<target>.generating.<pid>` folders of runs that ended without cleaning up (SIGKILL, a crash):
// generated content only, never a user's, removed once their process is gone.
void RemoveStaleGeneratingFolders(const fs::path& target) {
  const std::string prefix = target.filename().string() + ".generating.";
  std::error_code ec;
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos ||
        pid_text.size() > 9)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid == ::getpid() || !(::kill(pid, 0) == -1 && errno == ESRCH)) continue;
    std::error_code rm;
    fs::remove_all(it->path(), rm);
  }
}

// Removes what a run wrote into `folder`: the folder if the run created it, else its entries.
void RemoveRunOutput(const fs::path& folder, bool created) {
  std::error_code ec;
  if (created) {
    fs::remove_all(folder, ec);
    return;
  }
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    entries.push_back(it->path());
  for (const auto& e : entries) fs::remove_all(e, ec);
}

}  // namespace

GenerateStudyResult GenerateStudy(const StudyGeneratorOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string why;
  if (!o.Validate(&why)) throw InputError("grasp generate", why);
  CheckOutputFolder(o.out, "--out");
  fs::path target = o.out.lexically_normal();
  if (!target.has_filename()) target = target.parent_path();
  RemoveStaleGeneratingFolders(target);
  // A stop (Ctrl-C, kill) lets the trials under way finish, removes the unfinished study and ends
  // the run by its signal: a stopped run left a partial study (16 of 100 trials, which `validate`
  // and `analyze` took for a whole one) or a `.generating.<pid>` folder beside it.
  DeferredStop stop;
  if (!fs::exists(o.out) || fs::is_empty(o.out)) {
    const bool created = !fs::exists(o.out);
    GenerateStudyResult r;
    try {
      r = GenerateInto(o, t0, stop);
    } catch (...) {  // nothing half-written
      RemoveRunOutput(o.out, created);
      throw;
    }
    if (stop.requested()) {
      RemoveRunOutput(o.out, created);
      stop.Die();
    }
    return r;
  }
  if (!fs::exists(o.out / "study.yaml") ||
      ReadFile(o.out / "study.yaml").find("generated_by:") == std::string::npos)
    throw InputError(
        o.out.string(),
        "--out: folder exists, is not empty and is not a generated study (refusing to write into it)");
  if (!o.only_trials.empty()) {  // a subset goes into the study in place, each trial whole
    GenerateStudyResult r = GenerateInto(o, t0, stop);
    if (stop.requested()) stop.Die();
    return r;
  }
  // Regenerating a whole study replaces it: the new one is written beside it and swapped in at
  // the end, so no trial of the old run is left behind (a smaller run kept the old trial folders
  // next to the new ones, with other truths) and a failure leaves the old study as it was.
  const std::string tag = "." + std::to_string(::getpid());
  StudyGeneratorOptions fresh = o;
  fresh.out = target.parent_path() / (target.filename().string() + ".generating" + tag);
  const fs::path old = target.parent_path() / (target.filename().string() + ".replaced" + tag);
  struct Cleanup {
    fs::path path;
    ~Cleanup() {
      std::error_code ec;
      if (!path.empty()) fs::remove_all(path, ec);
    }
  } cleanup{fresh.out};
  fs::remove_all(fresh.out);
  GenerateStudyResult result = GenerateInto(fresh, t0, stop);
  if (stop.requested()) {  // the old study stays as it was
    std::error_code ec;
    fs::remove_all(fresh.out, ec);
    stop.Die();
  }
  std::error_code ec;
  fs::rename(target, old, ec);
  if (ec) throw InputError(target.string(), 0, "--out", "cannot move the old study aside: " + ec.message());
  fs::rename(fresh.out, target, ec);
  if (ec) {
    std::error_code back;
    fs::rename(old, target, back);
    throw InputError(target.string(), 0, "--out", "cannot move the new study into place: " + ec.message());
  }
  cleanup.path = old;  // the old study goes; the new one is in place
  result.folder = o.out;
  return result;
}

}  // namespace graspkit::datasets
