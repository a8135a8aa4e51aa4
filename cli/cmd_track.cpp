// `grasp track VIDEO|STUDY --out DIR`: marker tracking and LED states → markers.csv + leds.csv
// (FORMATS.md). A study writes DIR/<trial>/ per trial with a video; one video (with --study for the
// camera spec) writes DIR/ directly.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/analysis/analyze.hpp"
#include "graspkit/analysis/study_io.hpp"
#include "graspkit/analysis/video_trial.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit::cli {
namespace {
namespace fs = std::filesystem;

// " (1 skipped by the container's timestamps)" when the container's timestamps skip frames (TrackedTrial).
std::string Skipped(const analysis::TrackedTrial& t) {
  if (t.skipped_frames == 0) return "";
  std::string s = " (";
  s.append(std::to_string(t.skipped_frames)).append(" skipped by the container's timestamps)");
  return s;
}

struct TrackCliOptions {
  std::string input, out, study;
  analysis::TrackOptions track;
  bool no_container_time = false;
};

void setup_track(CLI::App& app) {
  auto opt = std::make_shared<TrackCliOptions>();
  auto* sub = app.add_subcommand("track", "Track markers and LED states in overhead videos → markers.csv, leds.csv");
  sub->add_option("INPUT", opt->input, "A video file (with --study), or a study folder or its study.yaml")
      ->required();
  sub->add_option("--out", opt->out, "Output folder")->required();
  sub->add_option("--study", opt->study, "Study folder or study.yaml giving the camera spec (for a single video)");
  sub->add_option("--polarity", opt->track.polarity,
                  Choices(analysis::PolarityNames()) + " (default: study.yaml camera.polarity)")
      ->check(OneOf(analysis::PolarityNames()));
  sub->add_option("--gate-px", opt->track.gate_px, "Largest predicted-to-detected distance, px")
      ->capture_default_str()
      ->check(Above(0));
  sub->add_option("--min-radius-px", opt->track.min_radius_px, "Smallest marker radius, px")
      ->capture_default_str()
      ->check(Above(0));
  sub->add_option("--max-radius-px", opt->track.max_radius_px,
                  "Largest marker radius, px (above --min-radius-px)")
      ->capture_default_str()
      ->check(Above(0));
  sub->add_flag("--frame-times", opt->no_container_time, "Time frames as k / fps even when the container has timestamps");
  sub->callback([opt] {
    opt->track.use_container_timestamps = !opt->no_container_time;
    if (!(opt->track.min_radius_px < opt->track.max_radius_px))  // said as the options, with their values
      throw InputError("--min-radius-px", 0, "",
                       FormatNumber(opt->track.min_radius_px) + " is not below --max-radius-px " +
                           FormatNumber(opt->track.max_radius_px));
    if (const auto e = opt->track.Validate(); !e.empty()) throw InputError("options", 0, "", e);
    const fs::path in = analysis::StudyFolderOf(opt->input), out = opt->out;  // a study.yaml: its study
    std::error_code ec;
    const bool whole_study = fs::is_directory(in, ec);
    CheckOutputFolder(out, "--out");  // once, rather than once per trial (and refuses --out = the video)
    // Into the study (or one of its trials, or the study itself) it wrote 20 trial folders among
    // the recordings.
    if (whole_study) analysis::CheckOutsideStudy(out, in);
    if (!opt->study.empty()) analysis::CheckOutsideStudy(out, opt->study);
    if (!whole_study) CheckOutputApartFromInputs(out, {in}, "--out");  // beside the video: into its trial
    if (whole_study) {
      const auto res = analysis::TrackStudy(in, out, opt->track);
      int bad = 0, unreadable = 0;
      for (const auto& t : res) {
        if (t.status == "ok")
          std::cout << t.trial << ": ok: " << t.frames << " frames" << Skipped(t) << ", " << t.marker_rows
                    << " marker rows\n";
        else {
          std::cerr << "grasp: trial " << t.trial << ": " << t.status << "\n";  // as analyze says it
          ++bad;
          unreadable += t.unreadable ? 1 : 0;
        }
      }
      std::cout << in.string() << ": tracked " << (res.size() - bad) << " of " << (res.size() - unreadable)
                << " videos into " << out.string();
      if (unreadable > 0)
        std::cout << " (" << unreadable << " trial" << (unreadable > 1 ? "s" : "") << " unreadable)";
      std::cout << "\n";
      if (bad) SetExitCode(kExitTrialsFailed);
      return;
    }
    if (opt->study.empty())
      throw InputError(in.string(), 0, "--study", "a single video needs --study STUDY for the camera spec");
    fs::path sy = opt->study;
    if (fs::is_directory(sy, ec)) sy /= "study.yaml";
    const auto spec = analysis::ReadStudyYaml(sy);
    const auto t = analysis::TrackOneVideo(in, spec, out, opt->track);
    std::cout << in.string() << ": ok: " << t.frames << " frames" << Skipped(t) << ", " << t.marker_rows
              << " marker rows → " << (out / "markers.csv").string() << ", " << (out / "leds.csv").string()
              << "\n";
  });
}

}  // namespace
GRASP_COMMAND(track, setup_track);
}  // namespace graspkit::cli
