// `grasp generate`: writes a sample study with ground truth (datasets/study_generator.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "checks.hpp"
#include "command.hpp"
#include "graspkit/datasets/gripper_logs.hpp"
#include "graspkit/datasets/study_generator.hpp"

namespace graspkit::cli {
namespace {

struct GenerateCli {
  datasets::StudyGeneratorOptions study;
  std::string out;
  bool no_video = false;  // a plain flag: CLI11 renders a negated one ("!--no-video") as "--no-video{false}"
};

void RunGenerate(GenerateCli& opt) {
  CheckOutputFolder(opt.out, "--out");
  if (opt.study.experiment == "gripper") {
    // Gripper logs (t_s,u_V,x_mm,f_N at 1 kHz) from the finger model, with truth.yaml.
    datasets::GripperLogOptions g;
    g.seed = opt.study.seed;
    g.out = opt.out;
    g.noise_scale = opt.study.noise_scale;
    const auto files = datasets::GenerateGripperLogs(g);
    std::printf("%s: %zu gripper files\n", opt.out.c_str(), files.size());
    return;
  }
  opt.study.out = opt.out;
  opt.study.video = !opt.no_video;
  const auto r = datasets::GenerateStudy(opt.study);
  std::printf("%s: %zu trials, %zu video frames, %.1f MB in %.1f s\n", r.folder.string().c_str(), r.trial_ids.size(),
              r.frames, static_cast<double>(r.bytes) / 1e6, r.seconds);
}

void setup_generate(CLI::App& app) {
  auto opt = std::make_shared<GenerateCli>();
  auto* sub = app.add_subcommand("generate", "Generate a sample study (forces, video, ground truth) from the human grasp model");
  // A study (datasets::StudyExperiments()), or the gripper logs of `grasp identify`.
  static const NameList experiments = [] {
    NameList v = datasets::StudyExperiments();
    v.push_back("gripper");
    return v;
  }();
  sub->add_option("--experiment", opt->study.experiment, Choices(experiments))
      ->required()
      ->check(OneOf(experiments));
  sub->add_option("--subjects", opt->study.subjects, "Number of subjects (0 = the thesis design: 3 or 5)")
      ->capture_default_str()
      ->check(CLI::Range(0, 99));
  sub->add_option("--trials", opt->study.trials,
                  "Trials per subject, cycling through the condition cells (0 = one per cell)")
      ->capture_default_str()
      ->check(CLI::Range(0, 999));
  sub->add_option("--seed", opt->study.seed, "Random seed (same seed, same bytes)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--out", opt->out, "Output folder (created; never an existing non-generated folder)")->required();
  // The bounds are StudyGeneratorOptions::IsValid's, refused here as usage errors (exit 2).
  sub->add_option("--fps", opt->study.fps, "Camera frame rate")->capture_default_str()->check(Within(5, 240));
  sub->add_option("--noise-scale", opt->study.noise_scale, "Multiplies every sensor noise level")
      ->capture_default_str()
      ->check(Within(0, 20));
  sub->add_option("--codec", opt->study.codec, "mjpg (video.avi) or ffv1 (video.mkv, lossless)")
      ->capture_default_str()
      ->check(OneOf(datasets::VideoCodecNames()));
  sub->add_flag("--raw-volts", opt->study.raw_volts, "Write forces in amplifier volts (scale/offset in study.yaml)");
  sub->add_option("--width", opt->study.width_px, "Image width [px] (field of view fixed)")
      ->capture_default_str()
      ->check(EvenWithin(160, 1920));
  sub->add_option("--height", opt->study.height_px, "Image height [px]")
      ->capture_default_str()
      ->check(EvenWithin(120, 1440));
  sub->add_flag("--no-video", opt->no_video, "Skip the video files (truth CSVs are still written)");
  sub->add_option("--threads", opt->study.threads, "Parallel trials (0 = all cores)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->callback([opt] { RunGenerate(*opt); });
}

}  // namespace
GRASP_COMMAND(generate, setup_generate);
}  // namespace graspkit::cli
