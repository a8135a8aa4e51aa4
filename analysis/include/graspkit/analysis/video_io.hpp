#pragma once
// Video files, read and written through OpenCV's FFmpeg backend in a plugin loaded on first use.
//
// Why a plugin: opencv_videoio brings in ~240 shared libraries (FFmpeg, GStreamer, and GDAL, GDCM,
// HEIF through imgcodecs). Loading them took 0.20 of the 0.22 s every `grasp` start cost, also for
// the commands that never touch a video (simulate, tune, identify, position, report, merge,
// version). Only libgraspkit_video.so (analysis/video_plugin/) links opencv_videoio; this header's
// functions dlopen it the first time a video is opened or created. It is found by the
// GRASPKIT_VIDEO_PLUGIN environment variable, else where the build put it, else next to the
// running executable.
//
// FFmpeg only (DEPENDENCIES.md: OpenCV here is built with it): letting OpenCV probe every backend
// (GStreamer, image sequences, FireWire cameras) on a file that is not a video is slow, noisy on
// stderr and leaks inside libusb.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace graspkit::analysis {

/// An opened video (cv::VideoCapture with CAP_FFMPEG). A decoder failure may throw cv::Exception.
class VideoReader {
 public:
  virtual ~VideoReader() = default;
  /// The next frame; false at the end or when it cannot be decoded.
  virtual bool Read(cv::Mat& frame) = 0;
  /// The frame count the container declares (CAP_PROP_FRAME_COUNT; an estimate for MKV/MP4, <= 0
  /// when unknown).
  virtual double DeclaredFrames() const = 0;
  /// The container's timestamp of the frame last read, in seconds (CAP_PROP_POS_MSEC / 1000).
  virtual double Seconds() const = 0;
};

/// A video being written (cv::VideoWriter with CAP_FFMPEG, colour frames).
class VideoWriter {
 public:
  virtual ~VideoWriter() = default;
  virtual void Write(const cv::Mat& bgr) = 0;
  /// Finishes the file (the container's index and trailer).
  virtual void Close() = 0;
};

/// The plugin's entry point (one object for the process; it is never unloaded).
class VideoBackend {
 public:
  virtual ~VideoBackend() = default;
  virtual std::unique_ptr<VideoReader> Open(const std::string& path) = 0;
  virtual std::unique_ptr<VideoWriter> Create(const std::string& path, const std::string& fourcc, double fps,
                                              cv::Size size) = 0;
};

/// Loads the plugin now (once per process): a batch over videos calls it first, so a missing
/// plugin is one line before any trial, not one failure per trial. Throws as OpenVideo does.
void RequireVideoSupport();
/// Opens `path` for reading; nullptr when FFmpeg cannot open it. Throws std::runtime_error naming
/// the plugin when the plugin cannot be loaded.
std::unique_ptr<VideoReader> OpenVideo(const std::string& path);
/// Creates `path` with the 4-character codec `fourcc` ("MJPG", "FFV1"); nullptr when FFmpeg cannot
/// write it. Throws std::runtime_error as OpenVideo does.
std::unique_ptr<VideoWriter> CreateVideo(const std::string& path, const std::string& fourcc, double fps,
                                         cv::Size size);

/// What ReadEveryFrame decoded.
struct DecodedVideo {
  int frames = 0;       ///< frames decoded
  double declared = 0;  ///< the frame count the container declares (<= 0 when unknown)
  cv::Size size;        ///< the last decoded frame's size
  std::vector<double> container_s;  ///< the container's timestamp of each decoded frame
  /// The camera's frame number of each decoded frame, from the container's timestamps
  /// (CameraFrameNumbers); empty for AVI (its timestamps count packets) and when the timestamps
  /// cannot tell (not strictly increasing, fewer than 3 frames).
  std::vector<int> camera_frame;
  /// Frames the timestamps show missing: camera_frame.back() − (frames − 1), else 0.
  int skipped = 0;
};

/// The camera frame number of each frame from its timestamp. The frame period is the mean of the
/// steps within 0.5–1.5 × the nominal period 1 / `fps` (study.yaml's camera.fps; with `fps` <= 0
/// the median step): gaps are left out, and the mean follows the camera's true rate (29.97 fps
/// under a declared 30 counts no drops; ms-rounded MKV steps of 33 and 34 ms give 33.3 ms). Frame
/// k gets round((t_k − t_0) / period), strictly increasing (of two frames that would share a
/// number the nearer keeps it), so a late frame that the next one makes up for skips nothing.
/// Empty when `t_s` is not strictly increasing, has fewer than 3 frames, or no step is near the
/// nominal period.
std::vector<int> CameraFrameNumbers(const std::vector<double>& t_s, double fps = 0);

/// Decodes every frame of `path`, calling `on_frame(frame, index)` for each (their container times
/// are in DecodedVideo::container_s), and applies the one rule that `grasp validate` and `grasp track` /
/// `analyze` share, so that they cannot disagree on a damaged file (validate's seek to the last frame passed
/// files whose decoding stopped half-way, and refused others that track read "ok" with a frame lost). The
/// rule, each a one-line InputError naming the file, the frame and the field `frames`:
/// - the file cannot be opened, or the container declares more than `max_frames` frames;
/// - a frame fails to decode (the decoder throws), is not 8-bit grey or colour, or is past
///   `max_frames`; no frame decodes;
/// - fewer frames decode than the container declares (outside AVI counting the frames the
///   timestamps show missing, which MKV's estimate from the duration counts too). An AVI's count (told by the
///   file's first bytes, not its name) comes from its header and is exact, so one frame short is refused: the
///   demuxer skips a damaged chunk and every later frame comes one index and 1/fps early, as the
///   AVI timestamps count packets. Other containers are allowed one frame short: MKV estimates
///   the count from the duration (MP4's count is exact, but damaged MP4s were not tried, so it
///   keeps the allowance it had). Their timestamps are
///   per frame, so a frame lost there shows as a timestamp gap (VideoTrack::skipped_frames).
/// `fps` (camera.fps, 0 = unknown) is CameraFrameNumbers's nominal rate.
DecodedVideo ReadEveryFrame(const std::filesystem::path& path, std::int64_t max_frames, double fps,
                            const std::function<void(const cv::Mat& frame, int index)>& on_frame);

}  // namespace graspkit::analysis

/// The symbol the plugin exports (the plugin is built with graspkit). Its version goes up when
/// VideoReader / VideoBackend change (v2: Seek and DeclaredSize gone), so a stale plugin found by
/// GRASPKIT_VIDEO_PLUGIN fails to load with a message instead of calling the wrong slots.
extern "C" graspkit::analysis::VideoBackend* graspkit_video_backend_v2();
