#include "graspkit/analysis/study_io.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>

#include "graspkit/analysis/csv.hpp"
#include "graspkit/analysis/force_events.hpp"
#include "graspkit/analysis/video_io.hpp"
#include "graspkit/analysis/video_trial.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/yaml_io.hpp"

namespace graspkit::analysis {
namespace fs = std::filesystem;

const NameList& StudyExperimentNames() {
  static const NameList names = {"displacement", "contact_force", "finger_motion"};
  return names;
}

namespace {
// The largest force (N, or V before calibration) a forces.csv cell may hold: beyond any gauge or
// amplifier; a corrupt 1e308 passed as finite and became an inf first-contact SD.
constexpr double kMaxAbsForce = 1e6;
// The most frames a trial may hold, a video's limit (TrackOptions::max_frames): the analysis holds
// every frame number up to the last (frame 1e8 in a markers.csv passed and ran it out of memory).
constexpr std::int64_t kMaxFrames = TrackOptions{}.max_frames;
}  // namespace

const NameList& PolarityNames() {
  static const NameList names = {"bright", "dark", "auto"};
  return names;
}

namespace {

// Collects problems (ValidateStudy) or throws the first one (LoadStudy).
class Problems {
 public:
  explicit Problems(bool throw_first) : throw_first_(throw_first) {}
  void Add(const InputError& e) {
    if (throw_first_) throw e;
    list_.push_back(e.what());
  }
  // Runs f; an InputError it throws is recorded and false returned.
  template <class F>
  bool Try(F&& f) {
    try {
      f();
      return true;
    } catch (const InputError& e) {
      Add(e);
      return false;
    }
  }
  std::vector<std::string>& list() { return list_; }

 private:
  bool throw_first_;
  std::vector<std::string> list_;
};

std::size_t Line(const YAML::Node& n) {
  return n && n.Mark().line >= 0 ? static_cast<std::size_t>(n.Mark().line + 1) : 0;
}

// Typed YAML access with full dotted field names (`forces.columns.index`) in messages.
class Yaml {
 public:
  explicit Yaml(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& field, const std::string& what) const {
    throw InputError(file_, Line(at), field, what);
  }
  void RequireMap(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) Fail(n, field, "expected a mapping (key: value lines)");
  }
  YAML::Node Required(const YAML::Node& parent, const std::string& key, const std::string& field,
                      const std::string& what) const {
    const YAML::Node v = parent[key];
    if (!v || v.IsNull()) Fail(parent, field, "missing; expected " + what);
    return v;
  }
  double Number(const YAML::Node& v, const std::string& field) const {
    if (!v.IsScalar()) Fail(v, field, "expected a number");
    const std::string& s = v.Scalar();
    double x = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(x))
      Fail(v, field, "expected a finite number, got '" + s + "'");
    return x;
  }
  double Positive(const YAML::Node& v, const std::string& field) const {
    const double x = Number(v, field);
    if (!(x > 0)) Fail(v, field, "expected a number > 0, got " + v.Scalar());
    return x;
  }
  double NonNegative(const YAML::Node& v, const std::string& field) const {
    const double x = Number(v, field);
    if (x < 0) Fail(v, field, "expected a number >= 0, got " + v.Scalar());
    return x;
  }
  int Integer(const YAML::Node& v, const std::string& field, int lo, int hi) const {
    if (!v.IsScalar()) Fail(v, field, "expected an integer");
    const std::string& s = v.Scalar();
    int x = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || x < lo || x > hi)
      Fail(v, field, "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + s + "'");
    return x;
  }
  std::string String(const YAML::Node& v, const std::string& field) const {
    if (!v.IsScalar()) Fail(v, field, "expected a text value");
    if (v.Scalar().empty()) Fail(v, field, "expected a non-empty text value");
    return Printable(v, field);
  }
  // A name that reaches a table, a message or a page: no control characters (a subject with a line
  // break made a trials.csv that `report` and `merge` refused, and a message of two lines).
  std::string Printable(const YAML::Node& v, const std::string& field) const {
    for (unsigned char c : v.Scalar())
      if (c < 0x20 || c == 0x7f)
        Fail(v, field,
             "control character (code " + std::to_string(c) + ") in the text; expected one printable line");
    return v.Scalar();
  }
  std::string OneOf(const YAML::Node& v, const std::string& field, const std::vector<std::string>& allowed) const {
    const std::string s = String(v, field);
    if (std::find(allowed.begin(), allowed.end(), s) != allowed.end()) return s;
    Fail(v, field, "expected one of " + JoinNames(allowed, " | ") + ", got '" + s + "'");
  }
  std::vector<std::string> Names(const YAML::Node& v, const std::string& field) const {
    if (!v.IsSequence()) Fail(v, field, "expected a list of names, e.g. [o1, o2]");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string name = String(v[i], field + "[" + std::to_string(i) + "]");
      if (std::find(out.begin(), out.end(), name) != out.end())
        Fail(v[i], field, "name '" + name + "' appears twice");
      out.push_back(name);
    }
    return out;
  }

 private:
  std::string file_;
};

ChannelSpec ParseChannel(const Yaml& y, const YAML::Node& n, const std::string& field) {
  ChannelSpec c;
  if (n.IsScalar()) {
    c.column = y.String(n, field);
  } else if (n.IsMap()) {
    c.column = y.String(y.Required(n, "column", field + ".column", "the forces.csv column of the raw channel"),
                        field + ".column");
    c.raw_volts = true;
    c.scale_N_per_V = y.Number(y.Required(n, "scale_N_per_V", field + ".scale_N_per_V", "the calibration in N/V"),
                               field + ".scale_N_per_V");
    // 1e308 N/V overflowed to inf and was blamed on the recording ("channel saturated … inf N").
    if (c.scale_N_per_V == 0 || !(std::abs(c.scale_N_per_V) <= 1e6))
      y.Fail(n["scale_N_per_V"], field + ".scale_N_per_V",
             "expected a non-zero scale of at most 1e6 N/V in size, got " + FormatNumber(c.scale_N_per_V));
    if (n["offset_V"]) c.offset_V = y.Number(n["offset_V"], field + ".offset_V");
    if (!(std::abs(c.offset_V) <= 1e6))
      y.Fail(n["offset_V"], field + ".offset_V",
             "expected at most 1e6 V in size, got " + FormatNumber(c.offset_V));
  } else {
    y.Fail(n, field, "expected a column name or {column: NAME, scale_N_per_V: S, offset_V: O}");
  }
  return c;
}

ForcesSpec ParseForces(const Yaml& y, const YAML::Node& n, Problems& pr) {
  ForcesSpec f;
  y.RequireMap(n, "forces");
  pr.Try([&] { f.rate_hz = y.Positive(y.Required(n, "rate_hz", "forces.rate_hz", "the sample rate in Hz"), "forces.rate_hz"); });
  pr.Try([&] {
    const YAML::Node cols = y.Required(n, "columns", "forces.columns", "{time, index, thumb[, table]}");
    y.RequireMap(cols, "forces.columns");
    if (cols["time"]) f.time_column = y.String(cols["time"], "forces.columns.time");
    pr.Try([&] { f.index = ParseChannel(y, y.Required(cols, "index", "forces.columns.index", "the index finger's column"), "forces.columns.index"); });
    pr.Try([&] { f.thumb = ParseChannel(y, y.Required(cols, "thumb", "forces.columns.thumb", "the thumb's column"), "forces.columns.thumb"); });
    if (const YAML::Node t = cols["table"]; t && !t.IsNull()) {
      if (t.IsSequence()) {
        for (std::size_t i = 0; i < t.size(); ++i)
          pr.Try([&] { f.table.push_back(ParseChannel(y, t[i], "forces.columns.table[" + std::to_string(i) + "]")); });
      } else {
        f.table.push_back(ParseChannel(y, t, "forces.columns.table"));
      }
    }
    for (const ChannelSpec* c : {&f.index, &f.thumb})
      if (c->column == f.time_column)
        y.Fail(cols, "forces.columns", "the time column '" + f.time_column + "' cannot also be a force channel");
    // index and thumb may share one pinch channel; a load cell is its own column (one listed
    // twice was summed twice, and a finger's column as a load cell made its force the object's).
    const YAML::Node table = cols["table"];
    for (std::size_t i = 0; i < f.table.size(); ++i) {
      const std::string& col = f.table[i].column;
      const YAML::Node at = table.IsSequence() && i < table.size() ? table[i] : table;
      const std::string field =
          table.IsSequence() ? "forces.columns.table[" + std::to_string(i) + "]" : "forces.columns.table";
      if (col == f.time_column || col == f.index.column || col == f.thumb.column)
        y.Fail(at, field,
               "'" + col + "' is already the " +
                   (col == f.time_column    ? "time"
                    : col == f.index.column ? "index"
                                            : "thumb") +
                   " column; a load cell needs a column of its own");
      for (std::size_t j = 0; j < i; ++j)
        if (f.table[j].column == col)
          y.Fail(at, field, "'" + col + "' is listed twice (also table[" + std::to_string(j) + "])");
    }
  });
  pr.Try([&] { if (n["lowpass_hz"]) f.lowpass_hz = y.Positive(n["lowpass_hz"], "forces.lowpass_hz"); });
  pr.Try([&] {
    if (n["lowpass_order"])
      f.lowpass_order = y.Integer(n["lowpass_order"], "forces.lowpass_order", 1, kMaxLowpassOrder);
  });
  pr.Try([&] {
    if (f.lowpass_hz >= f.rate_hz / 2)
      y.Fail(n["lowpass_hz"] ? n["lowpass_hz"] : n, "forces.lowpass_hz",
             "expected a cut-off below the Nyquist frequency rate_hz/2 = " + FormatNumber(f.rate_hz / 2) + " Hz");
  });
  return f;
}

CameraSpec ParseCamera(const Yaml& y, const YAML::Node& n, Problems& pr) {
  CameraSpec c;
  y.RequireMap(n, "camera");
  pr.Try([&] { c.fps = y.Positive(y.Required(n, "fps", "camera.fps", "frames per second"), "camera.fps"); });
  pr.Try([&] {
    const YAML::Node s = n["scale"];
    if (!s || s.IsNull()) return;
    y.RequireMap(s, "camera.scale");
    if (s["mm_per_px"] && s["marker_spacing_mm"])
      y.Fail(s, "camera.scale", "give either mm_per_px or marker_spacing_mm with between, not both");
    if (s["mm_per_px"]) {
      c.mm_per_px = y.Positive(s["mm_per_px"], "camera.scale.mm_per_px");
    } else if (s["marker_spacing_mm"]) {
      c.marker_spacing_mm = y.Positive(s["marker_spacing_mm"], "camera.scale.marker_spacing_mm");
      const auto names = y.Names(y.Required(s, "between", "camera.scale.between", "two marker names, e.g. [o1, o3]"),
                                 "camera.scale.between");
      if (names.size() != 2) y.Fail(s["between"], "camera.scale.between", "expected exactly two marker names");
      c.spacing_between = {names[0], names[1]};
    } else {
      y.Fail(s, "camera.scale", "expected {mm_per_px: S} or {marker_spacing_mm: D, between: [a, b]}");
    }
  });
  pr.Try([&] {
    const YAML::Node leds = n["leds"];
    if (!leds || leds.IsNull()) return;
    y.RequireMap(leds, "camera.leds");
    for (const auto& kv : leds) {
      const std::string name = kv.first.Scalar();
      const std::string field = "camera.leds." + name;
      pr.Try([&] {
        y.RequireMap(kv.second, field);
        LedSpot s;
        s.x_px = y.Number(y.Required(kv.second, "x", field + ".x", "the spot's x in px"), field + ".x");
        s.y_px = y.Number(y.Required(kv.second, "y", field + ".y", "the spot's y in px"), field + ".y");
        s.r_px = y.Positive(y.Required(kv.second, "r", field + ".r", "the spot's radius in px"), field + ".r");
        c.leds[name] = s;
      });
    }
  });
  pr.Try([&] {
    const YAML::Node m = n["markers"];
    if (!m || m.IsNull()) return;
    y.RequireMap(m, "camera.markers");
    pr.Try([&] { if (m["object"]) c.object_markers = y.Names(m["object"], "camera.markers.object"); });
    pr.Try([&] { if (m["index"]) c.index_markers = y.Names(m["index"], "camera.markers.index"); });
    pr.Try([&] { if (m["thumb"]) c.thumb_markers = y.Names(m["thumb"], "camera.markers.thumb"); });
  });
  pr.Try([&] {
    if (n["polarity"]) c.polarity = y.OneOf(n["polarity"], "camera.polarity", PolarityNames());
  });
  return c;
}

ObjectSpec ParseObject(const Yaml& y, const YAML::Node& n, Problems& pr) {
  ObjectSpec o;
  y.RequireMap(n, "object");
  pr.Try([&] { if (n["mass_g"]) o.mass_g = y.NonNegative(n["mass_g"], "object.mass_g"); });
  pr.Try([&] { if (n["width_mm"]) o.width_mm = y.NonNegative(n["width_mm"], "object.width_mm"); });
  pr.Try([&] { if (n["height_mm"]) o.height_mm = y.NonNegative(n["height_mm"], "object.height_mm"); });
  pr.Try([&] { if (n["markers"]) o.markers = y.Names(n["markers"], "object.markers"); });
  pr.Try([&] {
    const YAML::Node l = n["marker_layout_mm"];
    if (!l || l.IsNull()) return;
    y.RequireMap(l, "object.marker_layout_mm");
    for (const auto& kv : l) {
      const std::string field = "object.marker_layout_mm." + kv.first.Scalar();
      pr.Try([&] {
        if (!kv.second.IsSequence() || kv.second.size() != 2) y.Fail(kv.second, field, "expected [x_mm, y_mm]");
        o.marker_layout_mm[kv.first.Scalar()] = {y.Number(kv.second[0], field + "[0]"), y.Number(kv.second[1], field + "[1]")};
      });
    }
  });
  return o;
}

// What loading study.yaml achieved, so ValidateStudy does not blame data files for a broken spec.
struct StudyLoad {
  StudySpec spec;
  bool yaml_ok = false;            // the document parsed
  bool forces_declared = false;    // a forces: section exists (whether or not it is valid)
  bool forces_valid = false;
};

StudyLoad ParseStudyYaml(const fs::path& file, Problems& pr) {
  StudyLoad out;
  out.spec.folder = file.parent_path();
  out.spec.name = out.spec.folder.filename().string();
  YAML::Node root;
  if (!pr.Try([&] { root = LoadYamlFile(file); })) return out;
  const Yaml y(file.string());
  if (!pr.Try([&] { y.RequireMap(root, "study.yaml"); })) return out;
  out.yaml_ok = true;
  pr.Try([&] {
    const std::string f = y.String(y.Required(root, "format", "format", "grasp-study/1"), "format");
    if (f != "grasp-study/1") y.Fail(root["format"], "format", "expected grasp-study/1, got '" + f + "'");
  });
  pr.Try([&] { if (root["name"]) out.spec.name = y.String(root["name"], "name"); });
  pr.Try([&] {
    out.spec.experiment =
        y.OneOf(y.Required(root, "experiment", "experiment", JoinNames(StudyExperimentNames(), " | ")),
                "experiment", StudyExperimentNames());
  });
  if (const YAML::Node o = root["object"]; o && !o.IsNull())
    pr.Try([&] { out.spec.object = ParseObject(y, o, pr); });
  if (const YAML::Node f = root["forces"]; f && !f.IsNull()) {
    out.forces_declared = true;
    const std::size_t before = pr.list().size();
    ForcesSpec fs_;
    if (pr.Try([&] { fs_ = ParseForces(y, f, pr); }) && pr.list().size() == before) {
      out.spec.forces = fs_;
      out.forces_valid = true;
    }
  }
  if (const YAML::Node c = root["camera"]; c && !c.IsNull()) {
    const std::size_t before = pr.list().size();
    CameraSpec cs;
    if (pr.Try([&] { cs = ParseCamera(y, c, pr); }) && pr.list().size() == before) {
      pr.Try([&] {  // the scale's markers must be object markers when those are listed
        const auto& known = cs.object_markers.empty() ? out.spec.object.markers : cs.object_markers;
        if (cs.marker_spacing_mm && !known.empty())
          for (const auto& name : {cs.spacing_between.first, cs.spacing_between.second})
            if (std::find(known.begin(), known.end(), name) == known.end())
              y.Fail(c["scale"]["between"], "camera.scale.between", "marker '" + name + "' is not one of the object markers");
      });
      out.spec.camera = cs;
    }
  }
  return out;
}

// A data file must stay inside its trial folder even through symlinks.
void CheckInside(const fs::path& dir, const fs::path& file, const std::string& yaml, std::size_t line,
                 const std::string& field) {
  std::error_code ec;
  const fs::path d = fs::weakly_canonical(dir, ec);
  const fs::path f = fs::weakly_canonical(file, ec);
  if (ec) return;
  const auto mismatch = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
  if (mismatch.first != d.end())
    throw InputError(yaml, line, field, "'" + file.filename().string() + "' resolves outside the trial folder (a symlink?); refused");
}

TrialSpec ParseTrial(const fs::path& dir, Problems& pr, bool* names_files = nullptr) {
  TrialSpec t;
  t.folder = dir;
  t.id = dir.filename().string();
  const fs::path file = dir / "trial.yaml";
  const Yaml y(file.string());
  YAML::Node root;
  std::set<std::string> named;  // data kinds trial.yaml names explicitly
  if (pr.Try([&] { root = LoadYamlFile(file); }) && pr.Try([&] { y.RequireMap(root, "trial.yaml"); })) {
    pr.Try([&] {
      const std::string f = y.String(y.Required(root, "format", "format", "grasp-trial/1"), "format");
      if (f != "grasp-trial/1") y.Fail(root["format"], "format", "expected grasp-trial/1, got '" + f + "'");
    });
    pr.Try([&] { if (root["subject"]) t.subject = y.String(root["subject"], "subject"); });
    pr.Try([&] {
      const YAML::Node c = root["condition"];
      if (!c || c.IsNull()) return;
      y.RequireMap(c, "condition");
      for (const auto& kv : c) {
        const std::string key = y.Printable(kv.first, "condition");
        // It names a trials.csv column (a nameless one is refused by `report` and `merge`).
        if (key.find_first_not_of(" \t") == std::string::npos)
          y.Fail(kv.first, "condition", "a condition key must not be empty (it names a trials.csv column)");
        if (!kv.second.IsScalar())
          y.Fail(kv.second, "condition." + key, "expected a single value (text, number or true/false)");
        t.condition.emplace_back(key, y.Printable(kv.second, "condition." + key));
      }
    });
    pr.Try([&] {
      if (!root["video_offset_s"]) return;
      t.video_offset_s = y.Number(root["video_offset_s"], "video_offset_s");
      // Clocks of one session: 1e300 passed and put every video time at -1e300 s.
      if (!(std::abs(t.video_offset_s) <= 86400))
        y.Fail(root["video_offset_s"], "video_offset_s",
               "must be within ±86400 s (a day) of the force clock, got " + FormatNumber(t.video_offset_s));
    });
    pr.Try([&] {
      const YAML::Node files = root["files"];
      if (!files || files.IsNull()) return;
      if (names_files) *names_files = true;
      y.RequireMap(files, "files");
      for (const auto& kv : files) {
        const std::string kind = kv.first.Scalar();
        const std::string field = "files." + kind;
        pr.Try([&] {
          std::optional<fs::path>* slot = kind == "forces"    ? &t.forces_csv
                                          : kind == "video"   ? &t.video
                                          : kind == "markers" ? &t.markers_csv
                                          : kind == "leds"    ? &t.leds_csv
                                                              : nullptr;
          if (!slot) y.Fail(kv.first, field, "unknown data file kind; expected forces | video | markers | leds");
          named.insert(kind);
          const std::string name = y.String(kv.second, field);
          fs::path p;
          try {
            p = ResolveInside(dir, name, file.string(), field);
          } catch (const InputError& e) {
            throw InputError(e.file(), Line(kv.second), e.field(), e.message());
          }
          std::error_code ec;
          if (!fs::is_regular_file(p, ec)) y.Fail(kv.second, field, "'" + name + "' not found in the trial folder");
          CheckInside(dir, p, file.string(), Line(kv.second), field);
          *slot = p;
        });
      }
    });
  }
  // Default names for what trial.yaml does not name.
  std::error_code ec;
  // A data file that is there but cannot be read as one (a folder, a broken link, a link loop) is a
  // problem, not an absent file: the trial was analysed without it, in silence.
  auto unreadable = [&](const fs::path& p) {  // there (maybe as a dangling link) but not a data file
    std::error_code e2;
    if (!fs::exists(fs::symlink_status(p, e2))) return false;
    const fs::file_status st = fs::status(p, e2);  // followed once: regular, folder, or nothing
    if (fs::is_regular_file(st)) return false;
    pr.Add(InputError(p.string(), 0, "",
                      fs::is_directory(st) ? "is a folder, not a data file"
                                           : "cannot be read: a broken link or a link loop"));
    return true;
  };
  auto take_default = [&](const char* kind, const char* name, std::optional<fs::path>& slot) {
    if (named.count(kind)) return;
    const fs::path p = dir / name;
    if (unreadable(p)) return;
    if (fs::is_regular_file(p, ec)) pr.Try([&] { CheckInside(dir, p, file.string(), 0, name); slot = p; });
  };
  take_default("forces", "forces.csv", t.forces_csv);
  take_default("markers", "markers.csv", t.markers_csv);
  take_default("leds", "leds.csv", t.leds_csv);
  if (!named.count("video")) {
    std::vector<fs::path> videos;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().stem() == "video" && e.path().has_extension() && !unreadable(e.path()) &&
          e.is_regular_file(ec))
        videos.push_back(e.path());
    std::sort(videos.begin(), videos.end());
    if (videos.size() == 1) {
      pr.Try([&] { CheckInside(dir, videos[0], file.string(), 0, "video"); t.video = videos[0]; });
    } else if (videos.size() > 1) {
      std::string list;
      for (const auto& v : videos) list += (list.empty() ? "" : ", ") + v.filename().string();
      pr.Add(InputError(file.string(), 0, "files.video", "several video files (" + list + "); name one in trial.yaml files: {video: NAME}"));
    }
  }
  return t;
}

std::vector<fs::path> TrialFolders(const fs::path& folder) {
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    // Any trial.yaml, readable or not: one that is a folder or a broken link is the trial's
    // problem to say (it dropped the trial in silence).
    if (e.is_directory(ec) && fs::exists(fs::symlink_status(e.path() / "trial.yaml", ec)))
      dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

// Every frame decoded under the rule track and analyze apply (ReadEveryFrame), so a video
// validate passes is one they read. Returns the frame size.
cv::Size CheckVideo(const fs::path& p, double fps) {
  return ReadEveryFrame(p, kMaxFrames, fps, [](const cv::Mat&, int) {}).size;
}

std::string StudyYamlOf(const StudySpec& s) { return (s.folder / "study.yaml").string(); }

// What is wrong with a study path that is not a folder: missing, or a file ("not a study folder"
// for both read as if the folder were there and lacked something).
std::string NotAStudyFolder(const fs::path& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec)) return "not a study folder (expected a folder holding study.yaml)";
  if (fs::is_symlink(fs::symlink_status(folder, ec)))
    return "cannot be read: a broken link or a link loop (expected a study folder holding study.yaml)";
  return "folder not found (expected a study folder holding study.yaml)";
}

}  // namespace

std::string LedSpotProblem(const LedSpot& spot, int width, int height) {
  if (spot.r_px > 0 && spot.x_px - spot.r_px >= 0 && spot.y_px - spot.r_px >= 0 &&
      spot.x_px + spot.r_px <= width - 1 && spot.y_px + spot.r_px <= height - 1)
    return "";
  return "spot at (" + FormatNumber(spot.x_px) + ", " + FormatNumber(spot.y_px) +
         ") r=" + FormatNumber(spot.r_px) + " lies outside the " + std::to_string(width) + "x" +
         std::to_string(height) + " frames";
}

std::string StudyValidation::Summary(const fs::path& folder) const {
  return folder.string() + ": ok: " + std::to_string(trials) + " trials (" + std::to_string(force_logs) +
         " force logs, " + std::to_string(marker_files) + " markers.csv, " + std::to_string(led_files) + " leds.csv, " +
         std::to_string(videos) + " videos)";
}

StudySpec ReadStudyYaml(const fs::path& study_yaml) {
  Problems pr(true);
  return ParseStudyYaml(study_yaml, pr).spec;
}

TrialSpec ReadTrial(const fs::path& trial_folder) {
  Problems pr(true);
  return ParseTrial(trial_folder, pr);
}

fs::path StudyFolderOf(const fs::path& path) {
  std::error_code ec;
  if (path.filename() != "study.yaml" || !fs::is_regular_file(path, ec)) return path;
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

Study LoadStudy(const fs::path& study) {
  const fs::path folder = StudyFolderOf(study);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(folder.string(), NotAStudyFolder(folder));
  Problems pr(true);
  Study s;
  s.spec = ParseStudyYaml(folder / "study.yaml", pr).spec;
  const auto dirs = TrialFolders(folder);
  // As `validate` says it (analyze wrote empty tables and exited 0).
  if (dirs.empty())
    throw InputError(folder.string(), 0, "trials", "no trial folders (sub-folders holding a trial.yaml)");
  for (const auto& d : dirs) {
    try {
      s.trials.push_back(ParseTrial(d, pr));
    } catch (const std::exception& e) {  // one bad trial.yaml does not stop the batch
      TrialSpec bad;
      bad.folder = d;
      bad.id = d.filename().string();
      bad.load_error = e.what();
      s.trials.push_back(std::move(bad));
    }
  }
  return s;
}

StudyValidation ValidateStudyFolder(const fs::path& study_path) {
  const fs::path folder = StudyFolderOf(study_path);
  StudyValidation v;
  Problems pr(false);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    pr.Add(InputError(folder.string(), NotAStudyFolder(folder)));
    v.problems = std::move(pr.list());
    return v;
  }
  const StudyLoad study = ParseStudyYaml(folder / "study.yaml", pr);
  const auto dirs = TrialFolders(folder);
  if (dirs.empty())
    pr.Add(InputError(folder.string(), 0, "trials", "no trial folders (sub-folders holding a trial.yaml)"));
  // Each trial is checked on its own (in parallel: validate decodes every video frame, which is
  // most of its time), its problems kept apart and then listed in trial order, as one pass did.
  struct TrialCheck {
    std::vector<std::string> problems;
    bool force_log = false, marker_file = false, led_file = false;
    std::optional<fs::path> video;  // decoded whole
    cv::Size frame_size;
  };
  std::vector<TrialCheck> checks(dirs.size());
  tbb::parallel_for(std::size_t{0}, dirs.size(), [&](std::size_t i) {
    const fs::path& d = dirs[i];
    TrialCheck& c = checks[i];
    Problems tp(false);
    bool names_files = false;
    const TrialSpec t = ParseTrial(d, tp, &names_files);
    // (when trial.yaml names files, a wrong name was already reported above)
    if (!t.forces_csv && !t.video && !t.markers_csv && !names_files)
      tp.Add(InputError((d / "trial.yaml").string(), 0, "files",
                        "trial has no data: expected forces.csv, video.* or markers.csv in " + d.string()));
    if (t.forces_csv) {
      if (study.forces_valid) {
        c.force_log = tp.Try([&] { CheckRecordLength(ReadForceLog(study.spec, t), *study.spec.forces, {}); });
      } else if (study.yaml_ok && !study.forces_declared) {
        tp.Add(InputError(
            StudyYamlOf(study.spec), 0, "forces",
            "missing; expected a forces: section (rate_hz, columns) to read " + t.forces_csv->string()));
      }
    }
    std::optional<MarkerTable> markers;
    std::optional<LedTable> leds;
    std::optional<double> fps;
    if (study.yaml_ok && study.spec.camera) fps = study.spec.camera->fps;
    if (t.markers_csv) c.marker_file = tp.Try([&] { markers = ReadMarkers(*t.markers_csv, fps); });
    if (t.leds_csv) c.led_file = tp.Try([&] { leds = ReadLeds(*t.leds_csv, fps); });
    // Without a video the analysis reads markers.csv / leds.csv: their names must match study.yaml,
    // each file's apart (a markers.csv problem hid the leds.csv one, and a bad leds.csv this one).
    if ((markers || leds) && !t.video && study.yaml_ok && study.spec.camera) {
      std::optional<TrackTargets> targets;
      tp.Try([&] {
        targets = TrackTargets::FromSpecs(*study.spec.camera, study.spec.object, StudyYamlOf(study.spec));
      });
      if (targets && markers)
        tp.Try([&] { CheckTrackNames(*targets, &*markers, t.markers_csv->string(), nullptr, ""); });
      if (targets && leds)
        tp.Try([&] { CheckTrackNames(*targets, nullptr, "", &*leds, t.leds_csv->string()); });
    }
    if (t.video && tp.Try([&] { c.frame_size = CheckVideo(*t.video, fps.value_or(0)); })) c.video = t.video;
    c.problems = std::move(tp.list());
  });
  std::set<std::string> led_said;  // LED spots found outside a video's frames
  for (TrialCheck& c : checks) {
    ++v.trials;
    for (auto& problem : c.problems) pr.list().push_back(std::move(problem));
    v.force_logs += c.force_log ? 1 : 0;
    v.marker_files += c.marker_file ? 1 : 0;
    v.led_files += c.led_file ? 1 : 0;
    if (!c.video) continue;
    ++v.videos;
    // LED spots against the frames (the tracker's own check): one outside the image passed
    // validate and failed every trial of `analyze` and `track`. Said once per LED.
    if (study.yaml_ok && study.spec.camera)
      for (const auto& [name, spot] : study.spec.camera->leds) {
        if (led_said.count(name)) continue;
        const std::string problem = LedSpotProblem(spot, c.frame_size.width, c.frame_size.height);
        if (problem.empty()) continue;
        led_said.insert(name);
        const std::string yaml = StudyYamlOf(study.spec);
        pr.Add(InputError(yaml, LineOfPath(LoadYamlFile(yaml), "camera.leds." + name), "camera.leds." + name,
                          problem + " of " + c.video->string()));
      }
  }
  v.problems = std::move(pr.list());
  return v;
}

std::vector<std::string> ValidateStudy(const fs::path& folder) { return ValidateStudyFolder(folder).problems; }

ForceLog ReadForceLog(const ForcesSpec& f, const fs::path& csv) {
  CsvOptions o;
  o.columns.push_back({f.time_column, CsvKind::kNumber, CsvOrder::kStrictlyIncreasing, true});
  std::vector<const ChannelSpec*> channels = {&f.index, &f.thumb};
  for (const auto& c : f.table) channels.push_back(&c);
  std::vector<std::size_t> slot;  // channel -> index into o.columns (a column read once even if mapped twice)
  for (const ChannelSpec* c : channels) {
    std::size_t k = 0;
    while (k < o.columns.size() && o.columns[k].name != c->column) ++k;
    if (k == o.columns.size())
      o.columns.push_back({c->column, CsvKind::kNumber, CsvOrder::kAny, true, kMaxAbsForce});
    slot.push_back(k);
  }
  o.min_rows = 2;
  o.rate_hz = f.rate_hz;
  o.rate_column = f.time_column;
  o.rate_source = "study.yaml forces.rate_hz";
  CsvTable t = ReadCsv(csv, o);

  // Calibrate: a raw channel is N = (V − offset_V) · scale_N_per_V. A column's last user takes
  // it by move, earlier users (index and thumb on one pinch channel) copy it.
  std::vector<std::size_t> last_user(o.columns.size(), channels.size());  // never moves the time column
  for (std::size_t ch = 0; ch < channels.size(); ++ch)
    if (slot[ch] != 0) last_user[slot[ch]] = ch;
  auto newtons = [&](std::size_t ch) {
    const ChannelSpec& c = *channels[ch];
    std::vector<double> v;
    if (last_user[slot[ch]] == ch) v = std::move(t.numbers[slot[ch]]);
    else v = t.numbers[slot[ch]];
    if (c.raw_volts)
      for (std::size_t r = 0; r < v.size(); ++r) {
        v[r] = (v[r] - c.offset_V) * c.scale_N_per_V;
        if (!(std::abs(v[r]) <= kMaxAbsForce))  // the calibration's fault, not the recording's
          throw InputError(csv.string(), CsvTable::LineOfRow(r), c.column,
                           "calibrated to " + FormatNumber(v[r]) + " N (scale_N_per_V " +
                               FormatNumber(c.scale_N_per_V) + ", offset_V " + FormatNumber(c.offset_V) +
                               " in study.yaml); beyond any gauge");
      }
    return v;
  };
  ForceLog log;
  log.file = csv.string();
  log.rate_hz = f.rate_hz;
  log.index_N = newtons(0);
  log.thumb_N = newtons(1);
  for (std::size_t i = 2; i < channels.size(); ++i) log.table_N.push_back(newtons(i));
  log.shared_finger_channel = f.index.column == f.thumb.column;
  log.t_s = std::move(t.numbers[0]);
  return log;
}

ForceLog ReadForceLog(const StudySpec& study, const TrialSpec& trial) {
  if (!study.forces)
    throw InputError(StudyYamlOf(study), 0, "forces", "missing; expected a forces: section (rate_hz, columns) to read forces.csv");
  if (!trial.forces_csv)
    throw InputError((trial.folder / "trial.yaml").string(), 0, "files.forces", "trial " + trial.id + " has no forces.csv");
  return ReadForceLog(*study.forces, *trial.forces_csv);
}

namespace {

// A row's frame against its time (ReadMarkers' contract in study_io.hpp).
void CheckFrameTime(const fs::path& csv, std::size_t row, double frame, double t_s,
                    std::optional<double> fps) {
  if (!fps) return;
  const double at = frame / *fps;
  if (std::abs(at - t_s) <= 1.0 + 0.1 * std::abs(t_s)) return;
  char when[32];
  std::snprintf(when, sizeof when, "%.6g", at);
  throw InputError(csv.string(), CsvTable::LineOfRow(row), "frame",
                   "frame " + std::to_string(static_cast<long long>(frame)) + " is at " + when +
                       " s by camera.fps " + FormatNumber(*fps) + ", but its t_s is " + FormatNumber(t_s) +
                       " s (frame k is at k / fps, counted from 0)");
}

}  // namespace

namespace {
InputError FrameOutOfRange(const fs::path& csv, std::size_t row) {
  return InputError(csv.string(), CsvTable::LineOfRow(row), "frame",
                    "expected a frame number from 0 to " + std::to_string(kMaxFrames - 1) +
                        " (a trial holds at most " + std::to_string(kMaxFrames) + " frames)");
}
}  // namespace

MarkerTable ReadMarkers(const fs::path& csv, std::optional<double> fps) {
  CsvOptions o;
  o.columns = {{"frame", CsvKind::kInteger, CsvOrder::kNonDecreasing, true},
               {"t_s", CsvKind::kNumber, CsvOrder::kNonDecreasing, true},
               {"marker", CsvKind::kText, CsvOrder::kAny, true},
               // 1e6 px: no camera's image; 1e300 gave an inf displacement.
               {"x_px", CsvKind::kNumber, CsvOrder::kAny, true, 1e6},
               {"y_px", CsvKind::kNumber, CsvOrder::kAny, true, 1e6},
               {"quality", CsvKind::kNumber, CsvOrder::kAny, true}};
  o.min_rows = 0;
  CsvTable t = ReadCsv(csv, o);
  MarkerTable m;
  m.frame.reserve(t.rows);
  std::size_t group = 0;  // first row of the current frame
  for (std::size_t r = 0; r < t.rows; ++r) {
    const double f = t.numbers[0][r];
    if (f < 0 || f >= static_cast<double>(kMaxFrames)) throw FrameOutOfRange(csv, r);
    CheckFrameTime(csv, r, f, t.numbers[1][r], fps);
    if (r > 0 && f != t.numbers[0][r - 1]) group = r;
    else if (r > 0 && t.numbers[1][r] != t.numbers[1][r - 1])
      throw InputError(csv.string(), CsvTable::LineOfRow(r), "t_s", "rows of one frame must have the same t_s");
    for (std::size_t q = group; q < r; ++q)  // a frame holds a handful of markers: quadratic is fine
      if (t.texts[2][q] == t.texts[2][r])
        throw InputError(csv.string(), CsvTable::LineOfRow(r), "marker",
                         "marker '" + t.texts[2][r] + "' appears twice in frame " + FormatNumber(f) + " (also line " +
                             std::to_string(CsvTable::LineOfRow(q)) + ")");
    m.frame.push_back(static_cast<int>(f));
  }
  m.t_s = std::move(t.numbers[1]);
  m.marker = std::move(t.texts[2]);
  m.x_px = std::move(t.numbers[3]);
  m.y_px = std::move(t.numbers[4]);
  m.quality = std::move(t.numbers[5]);
  return m;
}

LedTable ReadLeds(const fs::path& csv, std::optional<double> fps) {
  CsvOptions o;
  o.columns = {{"frame", CsvKind::kInteger, CsvOrder::kNonDecreasing, true},
               {"t_s", CsvKind::kNumber, CsvOrder::kNonDecreasing, true},
               {"led", CsvKind::kText, CsvOrder::kAny, true},
               {"on", CsvKind::kInteger, CsvOrder::kAny, true}};
  o.min_rows = 0;
  CsvTable t = ReadCsv(csv, o);
  LedTable l;
  std::size_t group = 0;
  for (std::size_t r = 0; r < t.rows; ++r) {
    const double f = t.numbers[0][r];
    if (f < 0 || f >= static_cast<double>(kMaxFrames)) throw FrameOutOfRange(csv, r);
    CheckFrameTime(csv, r, f, t.numbers[1][r], fps);
    if (t.numbers[3][r] != 0 && t.numbers[3][r] != 1)
      throw InputError(csv.string(), CsvTable::LineOfRow(r), "on", "expected 0 or 1, got " + FormatNumber(t.numbers[3][r]));
    if (r > 0 && f != t.numbers[0][r - 1]) group = r;
    else if (r > 0 && t.numbers[1][r] != t.numbers[1][r - 1])
      throw InputError(csv.string(), CsvTable::LineOfRow(r), "t_s", "rows of one frame must have the same t_s");
    for (std::size_t q = group; q < r; ++q)
      if (t.texts[2][q] == t.texts[2][r])
        throw InputError(csv.string(), CsvTable::LineOfRow(r), "led",
                         "LED '" + t.texts[2][r] + "' appears twice in frame " + FormatNumber(f));
    l.frame.push_back(static_cast<int>(f));
    l.on.push_back(static_cast<int>(t.numbers[3][r]));
  }
  l.t_s = std::move(t.numbers[1]);
  l.led = std::move(t.texts[2]);
  return l;
}

void WriteMarkers(const fs::path& csv, const MarkerTable& t) {
  const std::size_t n = t.frame.size();
  if (t.t_s.size() != n || t.marker.size() != n || t.x_px.size() != n || t.y_px.size() != n || t.quality.size() != n)
    throw std::invalid_argument("WriteMarkers: columns of different lengths");
  CsvWriter w({"frame", "t_s", "marker", "x_px", "y_px", "quality"});
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t.t_s[i]) || !std::isfinite(t.x_px[i]) || !std::isfinite(t.y_px[i]) || !std::isfinite(t.quality[i]))
      throw std::invalid_argument("WriteMarkers: non-finite value in row " + std::to_string(i) +
                                  " (a missing marker has no row)");
    w.Row().Add(t.frame[i]).Add(t.t_s[i]).Add(t.marker[i]).Add(t.x_px[i]).Add(t.y_px[i]).Add(t.quality[i]);
  }
  w.WriteAtomic(csv);
}

void WriteLeds(const fs::path& csv, const LedTable& t) {
  const std::size_t n = t.frame.size();
  if (t.t_s.size() != n || t.led.size() != n || t.on.size() != n)
    throw std::invalid_argument("WriteLeds: columns of different lengths");
  CsvWriter w({"frame", "t_s", "led", "on"});
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t.t_s[i])) throw std::invalid_argument("WriteLeds: non-finite t_s in row " + std::to_string(i));
    w.Row().Add(t.frame[i]).Add(t.t_s[i]).Add(t.led[i]).Add(t.on[i] ? 1 : 0);
  }
  w.WriteAtomic(csv);
}

}  // namespace graspkit::analysis
