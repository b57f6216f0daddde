#pragma once
/// @file
/// A trial as an H.264 MP4 video: the robot in 3D, the top view, the time plots with a moving
/// cursor, or a composite of the three. Every frame is a scene (frame_scenes.h, scene3d.h) drawn
/// at the frame's instant:
///
///   frame k shows trial time t0 + k · speed / fps,
///
/// where t0 is the span's begin; the last frame is the last such time at or before the span's end.
/// Between samples the scene interpolates (frame_scenes.h says how), so a frame shows that instant
/// exactly, not the nearest sample.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/render/image.h"

namespace zmpkit::render {

enum class VideoLayout {
  kRobot,      ///< the robot in 3D, whole frame
  kTopView,    ///< the top view, whole frame
  kPlots,      ///< x and y of the ZMPs against time with a cursor, whole frame
  kComposite,  ///< the robot on the left half; the top view over the plots on the right
};

/// "robot", "top", "plots", "composite".
std::string_view ToString(VideoLayout layout);
std::optional<VideoLayout> VideoLayoutFromString(std::string_view name);

struct VideoOptions {
  VideoLayout layout{VideoLayout::kComposite};
  int width{1280}, height{720};  ///< even sides
  /// Frames per second of the video, as a fraction (30/1, 30000/1001).
  int fps_num{30}, fps_den{1};
  double speed{1.0};             ///< trial seconds per video second (0.25: four times slower)
  /// The span of the trial to show [s]; NaN: from the first (to the last) sample.
  double t_begin{std::numeric_limits<double>::quiet_NaN()};
  double t_end{std::numeric_limits<double>::quiet_NaN()};
  double history_s{2.0};         ///< the top view's fading traces [s]
  double plot_span_s{10.0};      ///< the plots' window (the whole span when shorter) [s]
  std::string camera{"three-quarter"};  ///< the 3-D camera preset (scene3d.h)
  bool follow{true};             ///< the 3-D camera follows the CoM's ground projection
  std::string preset{"ultrafast"};  ///< libx264's speed/size trade-off (ultrafast: 720p at 200+ frames/s)
  int crf{20};                   ///< libx264's constant rate factor (0 = lossless in YUV)
  int threads{0};                ///< encoder threads; 0 = libx264's choice
};

/// Why `options` cannot make a video (sizes, frame rate, speed, encoder settings, unknown camera),
/// or empty. The span is checked against the trial by ScheduleFrames.
std::string CheckVideoOptions(const VideoOptions& options);

/// When each frame is.
struct FrameSchedule {
  double t0{0.0};        ///< the first frame's trial time [s]
  double step{0.0};      ///< trial time between frames: speed · fps_den / fps_num [s]
  std::int64_t count{0};
  double TimeOf(std::int64_t k) const { return t0 + static_cast<double>(k) * step; }
  /// The video's duration: count frames of 1 / fps each [s].
  double duration_s{0.0};
};

/// The frames of the span [t_begin, t_end] (NaN ends: `t_first`, `t_last`), or nullopt with
/// `error` when the span is empty or outside [t_first, t_last]. A time within 1e-9 s of a frame's
/// instant counts as reaching it (a span of 2 s at 30 fps has 61 frames, not 60).
std::optional<FrameSchedule> ScheduleFrames(double t_first, double t_last, const VideoOptions& options,
                                            std::string& error);

/// Draws the frames of one trial. Made once (fonts, the 3-D context and the robot's meshes are set
/// up once), then asked for frame after frame.
class VideoFrameRenderer {
 public:
  /// Errors (options, a layout with the robot for a trial without a model, no OpenGL) go to `sink`
  /// with `path` and give nullptr.
  static std::unique_ptr<VideoFrameRenderer> Create(const Trial& trial, const ZmpAnalysis& analysis,
                                                    const VideoOptions& options, DiagnosticSink& sink,
                                                    const std::string& path);
  virtual ~VideoFrameRenderer() = default;

  /// Draws the frame showing trial time `t`. Its pixels are cairo's ARGB32 words (native-endian
  /// 0xAARRGGBB, opaque), `stride()` bytes a row, valid until the next Draw. False with `error` when
  /// drawing failed.
  virtual bool Draw(double t, std::string& error) = 0;
  virtual const std::uint8_t* pixels() const = 0;
  virtual int stride() const = 0;
  /// The last frame drawn as straight RGBA (for tests, the viewer, a still).
  virtual Image ToImage() const = 0;
  /// The trial time under pixel (x, y) of the last frame drawn, when it lies in the plot area of a
  /// time plot (the viewer seeks there on a click); nullopt elsewhere.
  virtual std::optional<double> TimeAt(double /*x_px*/, double /*y_px*/) const { return std::nullopt; }
};

struct VideoReport {
  std::int64_t frames{0};
  double duration_s{0.0};
  double draw_s{0.0};     ///< wall time spent drawing frames
  double encode_s{0.0};   ///< wall time spent converting and encoding
};

/// Called after each frame with the frames done and the total.
using VideoProgress = std::function<void(std::int64_t done, std::int64_t total)>;

/// Draws the frames of `schedule` with `renderer` and writes them to `out` as an MP4 (encoder
/// settings from `options`). Errors (the file cannot be written, the encoder fails) go to `sink`
/// with `out` and give nullopt; a partly written file is removed.
std::optional<VideoReport> WriteVideo(VideoFrameRenderer& renderer, const FrameSchedule& schedule,
                                      const VideoOptions& options, const std::filesystem::path& out,
                                      DiagnosticSink& sink, const VideoProgress& progress = {});

}  // namespace zmpkit::render
