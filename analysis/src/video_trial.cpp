#include "graspkit/analysis/video_trial.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "graspkit/analysis/video_io.hpp"
#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/names.hpp"
#include "graspkit/models/progress.hpp"

namespace graspkit::analysis {
namespace fs = std::filesystem;

std::string VideoAnalysisOptions::Validate() const {
  if (auto e = track.Validate(); !e.empty()) return e;
  if (max_gap_frames < 0) return "max_gap_frames: must be >= 0";
  if (pre_contact_frames < 1) return "pre_contact_frames: must be >= 1";
  if (simultaneity_frames < 0) return "simultaneity_frames: must be >= 0";
  return {};
}

std::vector<std::string> CheckTrackNames(const TrackTargets& targets, const MarkerTable* markers,
                                         const std::string& markers_file, const LedTable* leds,
                                         const std::string& leds_file) {
  std::vector<std::string> notes;
  const auto check = [&](const std::vector<std::string>& rows,
                         const std::vector<std::pair<std::string, std::string>>& want,
                         const std::string& file, const char* field) {
    const std::set<std::string> have(rows.begin(), rows.end());
    const auto list = [](const auto& names) {  // at most 12 names: the message stays one readable line
      std::string s;
      std::size_t k = 0;
      for (const auto& n : names)
        if (k++ < 12) s += (s.empty() ? "" : ", ") + n;
      if (k > 12) s += ", … (" + std::to_string(k) + " in all)";
      return s.empty() ? std::string("none") : s;
    };
    std::set<std::string> wanted;
    std::vector<std::string> missing;  // all of them: validate named the first only
    for (const auto& [name, where] : want) {
      wanted.insert(name);
      if (!have.count(name)) missing.push_back("'" + name + "' (study.yaml " + where + ")");
    }
    if (!missing.empty())
      throw InputError(file, 0, field,
                       list(missing) + (missing.size() == 1 ? " has" : " have") +
                           " no row; the file names: " + list(have));
    std::vector<std::string> extra;
    for (const auto& n : have)
      if (!wanted.count(n)) extra.push_back(n);
    if (!extra.empty())
      notes.push_back(fs::path(file).filename().string() + ": not in study.yaml, ignored: " + list(extra));
  };
  std::vector<std::pair<std::string, std::string>> want;
  for (const auto& n : targets.object) want.emplace_back(n, "object markers");
  for (const auto& n : targets.index) want.emplace_back(n, "camera.markers.index");
  for (const auto& n : targets.thumb) want.emplace_back(n, "camera.markers.thumb");
  if (markers) check(markers->marker, want, markers_file, "marker");
  if (leds) {
    want.clear();
    for (const auto& [n, spot] : targets.leds) want.emplace_back(n, "camera.leds");
    check(leds->led, want, leds_file, "led");
  }
  return notes;
}

VideoTrialResult AnalyzeTrialVideo(const StudySpec& study, const TrialSpec& trial, const VideoAnalysisOptions& o) {
  const std::string yaml = (study.folder / "study.yaml").string();
  if (auto e = o.Validate(); !e.empty()) throw InputError(yaml, 0, "options", e);
  if (!study.camera) throw InputError(yaml, 0, "camera", "the study has no camera section (needed for video analysis)");
  const CameraSpec& cam = *study.camera;
  VideoTrialResult r;
  r.trial = trial.id;
  r.subject = trial.subject;
  const auto targets = TrackTargets::FromSpecs(cam, study.object, yaml);
  if (trial.video) {
    r.track = TrackVideo(*trial.video, targets, o.track);
    r.tracked = true;
    // The container's rate against study.yaml's: the times follow the container, while a
    // markers.csv of them is read by camera.fps (frame k at k / fps).
    if (r.track.container_timestamps && std::abs(r.track.fps - cam.fps) > 0.1 * cam.fps)
      r.notes.push_back(trial.video->filename().string() + ": the container's frame rate " +
                        FormatNumber(std::round(r.track.fps * 100) / 100) +
                        " fps is more than 10 % from camera.fps " + FormatNumber(cam.fps) +
                        " in study.yaml; times follow the container");
    if (r.track.skipped_frames > 0)
      r.notes.push_back(
          trial.video->filename().string() + ": the container's timestamps skip " +
          std::to_string(r.track.skipped_frames) +
          " frame(s) (dropped by the camera, or lost in a damaged part of the file); the other frames "
          "keep the camera's numbers and times, the missing ones are gaps");
  } else if (trial.markers_csv) {
    r.track.markers = ReadMarkers(*trial.markers_csv, cam.fps);
    if (trial.leds_csv) r.track.leds = ReadLeds(*trial.leds_csv, cam.fps);
    r.notes = CheckTrackNames(targets, &r.track.markers, trial.markers_csv->string(),
                              trial.leds_csv ? &r.track.leds : nullptr,
                              trial.leds_csv ? trial.leds_csv->string() : "");
    int n = 0;
    for (int f : r.track.markers.frame) n = std::max(n, f + 1);
    for (int f : r.track.leds.frame) n = std::max(n, f + 1);
    r.track.frames = n;
    r.track.fps = cam.fps;
  } else {
    throw InputError(trial.folder.string(), 0, "video", "the trial has neither a video nor markers.csv");
  }
  r.frames = r.track.frames;
  r.fps = r.track.fps;
  r.container_timestamps = r.track.container_timestamps;
  const std::string source = trial.video ? trial.video->string() : trial.markers_csv->string();

  MarkerSeries series = ToSeries(r.track.markers, r.track.frames);
  // Missing samples: after a marker's first row, frames without a row.
  for (const auto& [name, v] : series.xy) {
    int first = -1;
    for (int k = 0; k < series.n_frames; ++k) {
      const bool ok = std::isfinite(v[k].x);
      if (ok && first < 0) first = k;
      if (!ok && first >= 0) ++r.missing_samples;
    }
  }
  r.interpolated_samples = FillGaps(series, o.max_gap_frames);
  r.mm_per_px = CalcMmPerPx(cam, series, yaml);

  // The recording starts at the first frame of either table (a leds.csv may start later).
  std::optional<int> first_frame;
  for (const auto* frames : {&r.track.leds.frame, &r.track.markers.frame})
    for (int f : *frames) first_frame = std::min(first_frame.value_or(f), f);
  const LedEvents ev = CalcLedEvents(r.track.leds, o.simultaneity_frames, first_frame);
  r.first_finger_video = ev.first_finger;
  r.frame_contact_index = ev.index_frame;
  r.frame_contact_thumb = ev.thumb_frame;
  r.frame_liftoff = ev.liftoff_frame;
  if (ev.index_s) r.t_contact_index_video_s = *ev.index_s + trial.video_offset_s;
  if (ev.thumb_s) r.t_contact_thumb_video_s = *ev.thumb_s + trial.video_offset_s;
  if (ev.liftoff_s) r.t_liftoff_video_s = *ev.liftoff_s + trial.video_offset_s;

  // A contact LED lit from the first frame: that contact began before the video (the generator's
  // finger_motion trials hold the object throughout). Its instant is unknown: it was reported as
  // a contact at 0 s, and both lit as first finger "both".
  const bool censored = ev.index_before_video || ev.thumb_before_video;
  r.contact_before_video = censored;
  if (ev.index_before_video && ev.thumb_before_video)
    r.notes.push_back(
        "index_object and thumb_object LEDs lit from the video's first frame: both contacts began before the "
        "video; their instants and the first finger are unknown");
  else if (censored)
    r.notes.push_back(
        std::string(ev.index_before_video ? "index_object" : "thumb_object") +
        " LED lit from the video's first frame: that contact began before the video; its instant is "
        "unknown");
  const auto& objects = targets.object;
  if (!objects.empty() && (ev.index_frame || ev.thumb_frame)) {
    const int first = std::min(ev.index_frame.value_or(1 << 30), ev.thumb_frame.value_or(1 << 30));
    std::optional<int> second;
    if (ev.index_frame && ev.thumb_frame) second = std::max(*ev.index_frame, *ev.thumb_frame);
    if (censored) second = first;  // the one contact seen is the second; the first has no frame
    const auto d = CalcObjectDisplacement(series, objects, r.mm_per_px, first, second, ev.liftoff_frame,
                                          o.pre_contact_frames, 0.5);
    if (!censored) {  // no frame before the first contact: no rest position to measure from
      r.disp_first_mm = d.first_mm;
      r.disp_total_mm = d.total_mm;
    }
    r.disp_lift_mm = d.lift_mm;
    r.gaps_used |= d.used_interpolated;
    // What applies but could not be measured is said (the columns were left empty in silence when
    // the object markers were missing where they are read).
    const std::string names = JoinNames(objects, ", ", " and ");
    if (!censored && d.markers_used == 0)
      r.notes.push_back("object displacement not measured: no object marker (" + names + ") seen in the " +
                        std::to_string(o.pre_contact_frames) + " frames before the first contact (frame " +
                        std::to_string(first) + ")");
    else {
      if (!censored && second && !d.first_mm)
        r.notes.push_back(std::string(ev.liftoff_frame ? "disp_first_mm and disp_lift_mm" : "disp_first_mm") +
                          " not measured: no object marker (" + names +
                          ") seen at the second contact (frame " + std::to_string(*second) + ")");
      if (ev.liftoff_frame && !d.lift_mm && !d.total_mm)
        r.notes.push_back("disp_lift_mm and disp_total_mm not measured: no object marker (" + names +
                          ") seen at lift-off (frames " + std::to_string(*ev.liftoff_frame - 1) + "-" +
                          std::to_string(*ev.liftoff_frame) + ")");
    }
  } else if (!objects.empty() && !censored) {
    r.notes.push_back(
        r.track.leds.frame.empty()
            ? "no LED states (no leds.csv beside markers.csv): no contact instants from the camera and no "
              "object displacement"
            : "no contact LED (index_object, thumb_object) ever lit: no contact instants from the camera "
              "and no object displacement");
  }
  if (!targets.index.empty() || !targets.thumb.empty()) {
    if (targets.index.size() != 4 || targets.thumb.size() != 3)
      throw InputError(yaml, 0, "camera.markers",
                       "finger motion needs 4 index markers (mcp, pip, dip, tip) and 3 thumb markers (mcp, ip, tip)");
    const auto f = CalcFingerMotion(series, targets.index, targets.thumb, r.mm_per_px);
    r.ratio_index = f.ratio_index;
    r.index_travel_mm = f.index_travel_mm;
    r.thumb_travel_mm = f.thumb_travel_mm;
    r.theta_range_deg = f.theta_range_deg;
    r.gaps_used |= f.used_interpolated;
  }
  (void)source;
  return r;
}

std::vector<std::pair<std::string, std::string>> VideoTrialCells(const VideoTrialResult& r) {
  auto opt = [](const std::optional<double>& v) { return v ? FormatNumber(*v) : std::string(); };
  std::vector<std::pair<std::string, std::string>> c = {
      {"first_finger_video", r.first_finger_video},
      {"t_contact_index_video_s", opt(r.t_contact_index_video_s)},
      {"t_contact_thumb_video_s", opt(r.t_contact_thumb_video_s)},
      {"t_liftoff_video_s", opt(r.t_liftoff_video_s)},
      {"disp_first_mm", opt(r.disp_first_mm)},
      {"disp_lift_mm", opt(r.disp_lift_mm)},
      {"disp_total_mm", opt(r.disp_total_mm)},
      {"ratio_index", opt(r.ratio_index)}};
  for (int j = 0; j < 5; ++j)
    c.emplace_back("theta" + std::to_string(j + 1) + "_range_deg",
                   r.theta_range_deg ? FormatNumber((*r.theta_range_deg)[j]) : std::string());
  c.emplace_back("video_missing_samples", std::to_string(r.missing_samples));
  c.emplace_back("video_gaps_used", r.gaps_used ? "1" : "0");
  return c;
}

VideoForceAlignment AlignVideoToForces(const VideoTrialResult& v, std::optional<double> ti, std::optional<double> tt) {
  VideoForceAlignment a;
  std::vector<double> d;
  if (ti && v.t_contact_index_video_s) d.push_back(*ti - *v.t_contact_index_video_s);
  if (tt && v.t_contact_thumb_video_s) d.push_back(*tt - *v.t_contact_thumb_video_s);
  a.fingers = static_cast<int>(d.size());
  if (d.empty()) return a;
  double s = 0;
  for (double x : d) s += x;
  a.offset_s = s / d.size();
  if (d.size() == 2) a.spread_s = std::abs(d[0] - d[1]);
  return a;
}

namespace {
// A trial that fails now must not show an earlier run's tables; a study's trial folder left
// empty goes too (`remove_folder`; a single video's --out folder is the user's and stays).
void RemoveTrack(const fs::path& out, bool remove_folder) {
  RemoveOwnFiles(out, {"markers", "leds"}, {".csv"});
  std::error_code ec;
  if (remove_folder && fs::is_directory(out, ec) && fs::is_empty(out, ec)) fs::remove(out, ec);
}

TrackedTrial WriteTrack(const VideoTrack& v, const fs::path& out, const std::string& id) {
  // Both tables are built in memory first, then each written atomically: a failure never leaves
  // a half-written file, and a failed trial leaves none at all (RemoveTrack).
  WriteMarkers(out / "markers.csv", v.markers);
  WriteLeds(out / "leds.csv", v.leds);
  TrackedTrial t;
  t.trial = id;
  t.frames = v.frames - v.skipped_frames;  // decoded
  t.fps = v.fps;
  t.marker_rows = static_cast<int>(v.markers.frame.size());
  t.skipped_frames = v.skipped_frames;
  return t;
}
}  // namespace

TrackedTrial TrackOneVideo(const fs::path& video, const StudySpec& study, const fs::path& out, const TrackOptions& o) {
  try {
    return WriteTrack(TrackVideo(video, study, o), out, video.stem().string());
  } catch (...) {
    RemoveTrack(out, false);
    throw;
  }
}

std::vector<TrackedTrial> TrackStudy(const fs::path& folder, const fs::path& out, const TrackOptions& o, bool progress) {
  const Study study = LoadStudy(folder);
  const std::string yaml = (study.spec.folder / "study.yaml").string();
  if (!study.spec.camera) throw InputError(yaml, 0, "camera", "the study has no camera section: nothing to track");
  std::vector<TrackedTrial> res;
  std::size_t with_video = 0;
  for (const auto& t : study.trials) with_video += t.video ? 1 : 0;
  if (with_video > 0) RequireVideoSupport();  // once, before the batch
  Progress bar("track", with_video, progress ? -1 : 0);
  for (const auto& t : study.trials) {
    if (!t.load_error.empty()) {  // its trial.yaml could not be read: whether it has a video is unknown
      TrackedTrial bad;
      bad.trial = t.id;
      bad.status = t.load_error;
      bad.unreadable = true;
      res.push_back(bad);
      continue;
    }
    if (!t.video) continue;
    try {
      auto r = WriteTrack(TrackVideo(*t.video, study.spec, o), out / t.id, t.id);
      res.push_back(r);
    } catch (const std::exception& e) {
      RemoveTrack(out / t.id, true);
      TrackedTrial bad;
      bad.trial = t.id;
      bad.status = e.what();
      res.push_back(bad);
    }
    bar.Tick();
  }
  bar.Finish();
  return res;
}

void WriteDisplacementCsv(const fs::path& csv, const Study& study, const std::vector<VideoTrialResult>& results) {
  std::map<std::string, const TrialSpec*> by_id;
  for (const auto& t : study.trials) by_id[t.id] = &t;
  struct Acc {
    std::vector<double> f, l, t;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Acc> groups;
  for (const auto& r : results) {
    if (r.status != "ok") continue;
    std::string mass = FormatNumber(study.spec.object.mass_g), speed;
    if (const auto it = by_id.find(r.trial); it != by_id.end())
      for (const auto& [k, v] : it->second->condition) {
        if (k == "mass_g") mass = v;
        if (k == "speed") speed = v;
      }
    auto& a = groups[{r.subject, mass, speed}];
    if (r.disp_first_mm) a.f.push_back(*r.disp_first_mm);
    if (r.disp_lift_mm) a.l.push_back(*r.disp_lift_mm);
    if (r.disp_total_mm) a.t.push_back(*r.disp_total_mm);
  }
  CsvWriter w({"subject", "mass_g", "speed", "disp_first_mean_mm", "disp_first_sd_mm", "disp_first_n", "disp_lift_mean_mm",
               "disp_lift_sd_mm", "disp_lift_n", "disp_total_mean_mm", "disp_total_sd_mm", "disp_total_n"});
  auto stats = [&](const std::vector<double>& v) {
    if (v.empty()) {
      w.Empty().Empty().Add(0);
      return;
    }
    double m = 0;
    for (double x : v) m += x;
    m /= v.size();
    double ss = 0;
    for (double x : v) ss += (x - m) * (x - m);
    w.Add(m);
    if (v.size() > 1)
      w.Add(std::sqrt(ss / (v.size() - 1)));
    else
      w.Empty();
    w.Add(v.size());
  };
  for (const auto& [key, a] : groups) {
    w.Row().Add(std::get<0>(key)).Add(std::get<1>(key)).Add(std::get<2>(key));
    stats(a.f);
    stats(a.l);
    stats(a.t);
  }
  w.WriteAtomic(csv);
}

}  // namespace graspkit::analysis
