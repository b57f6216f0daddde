// The video: a schedule of instants, a frame drawn at each, encoded to H.264 (video.h).
#include "zmpkit/render/video.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "render/encode_pipeline.h"
#include "render/h264_encoder.h"
#include "render/video_canvas.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {
namespace {

constexpr std::array<std::pair<VideoLayout, std::string_view>, 4> kLayoutNames = {{
    {VideoLayout::kRobot, "robot"},
    {VideoLayout::kTopView, "top"},
    {VideoLayout::kPlots, "plots"},
    {VideoLayout::kComposite, "composite"},
}};

H264Settings EncoderSettings(const VideoOptions& options) {
  H264Settings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.fps_num = options.fps_num;
  settings.fps_den = options.fps_den;
  settings.preset = options.preset;
  settings.crf = options.crf;
  settings.threads = options.threads;
  return settings;
}

double Seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

std::string_view ToString(VideoLayout layout) {
  for (const auto& [value, name] : kLayoutNames) {
    if (value == layout) return name;
  }
  return "";
}

std::optional<VideoLayout> VideoLayoutFromString(std::string_view name) {
  for (const auto& [value, layout_name] : kLayoutNames) {
    if (layout_name == name) return value;
  }
  return std::nullopt;
}

std::string CheckVideoOptions(const VideoOptions& options) {
  if (std::string problem = CheckH264Settings(EncoderSettings(options)); !problem.empty()) return problem;
  if (!(options.speed > 0.0) || !std::isfinite(options.speed)) {
    return fmt::format("the speed must be positive, not {}", options.speed);
  }
  if (!(options.history_s >= 0.0) || !std::isfinite(options.history_s)) {
    return fmt::format("the history must be 0 s or more, not {} s", options.history_s);
  }
  if (!(options.plot_span_s > 0.0) || !std::isfinite(options.plot_span_s)) {
    return fmt::format("the plots' span must be positive, not {} s", options.plot_span_s);
  }
  if (!CameraPresetFromString(options.camera)) {
    return fmt::format("'{}' is not a camera preset (front, side, three-quarter, top)", options.camera);
  }
  return {};
}

std::optional<FrameSchedule> ScheduleFrames(double t_first, double t_last, const VideoOptions& options,
                                            std::string& error) {
  if (error = CheckVideoOptions(options); !error.empty()) return std::nullopt;
  const double begin = std::isnan(options.t_begin) ? t_first : options.t_begin;
  const double end = std::isnan(options.t_end) ? t_last : options.t_end;
  if (!(end > begin) || begin < t_first || end > t_last) {
    error = fmt::format("the span [{:g}, {:g}] s must be non-empty and within the trial's {:g} to {:g} s", begin, end,
                        t_first, t_last);
    return std::nullopt;
  }
  FrameSchedule schedule;
  schedule.t0 = begin;
  schedule.step = options.speed * options.fps_den / options.fps_num;
  schedule.count = static_cast<std::int64_t>(std::floor((end - begin) / schedule.step + 1e-9 / schedule.step)) + 1;
  schedule.duration_s = static_cast<double>(schedule.count) * options.fps_den / options.fps_num;
  return schedule;
}

std::unique_ptr<VideoFrameRenderer> VideoFrameRenderer::Create(const Trial& trial, const ZmpAnalysis& analysis,
                                                               const VideoOptions& options, DiagnosticSink& sink,
                                                               const std::string& path) {
  std::string error;
  std::unique_ptr<VideoFrameRenderer> renderer = MakeVideoCanvas(trial, analysis, options, error);
  if (!renderer) sink.Error(path, 0, 0, fmt::format("cannot draw the video: {}", error));
  return renderer;
}

std::optional<VideoReport> WriteVideo(VideoFrameRenderer& renderer, const FrameSchedule& schedule,
                                      const VideoOptions& options, const std::filesystem::path& out,
                                      DiagnosticSink& sink, const VideoProgress& progress) {
  const auto fail = [&](const std::string& what) -> std::optional<VideoReport> {
    sink.Error(out.string(), 0, 0, what);
    std::error_code ignored;
    std::filesystem::remove(out, ignored);  // a partial MP4 has no index and plays nowhere
    return std::nullopt;
  };
  std::string error;
  std::unique_ptr<H264Encoder> encoder = H264Encoder::Open(out, EncoderSettings(options), error);
  if (!encoder) return fail(fmt::format("cannot write the video: {}", error));

  // Drawing (this thread) and encoding (the pipeline's thread, with libx264's own) overlap: on two
  // cores neither waits for the other while the queue has room.
  VideoReport report;
  using Clock = std::chrono::steady_clock;
  const std::size_t frame_bytes = static_cast<std::size_t>(renderer.stride()) * static_cast<std::size_t>(options.height);
  EncodePipeline pipeline(*encoder, renderer.stride(), frame_bytes);
  for (std::int64_t k = 0; k < schedule.count; ++k) {
    const Clock::time_point start = Clock::now();
    if (!renderer.Draw(schedule.TimeOf(k), error)) {
      pipeline.Stop();
      return fail(fmt::format("cannot draw frame {}: {}", k, error));
    }
    report.draw_s += Seconds(Clock::now() - start);
    if (!pipeline.Push(renderer.pixels())) break;  // the encoder failed: its error is below
    if (progress) progress(k + 1, schedule.count);
  }
  const Clock::time_point start = Clock::now();
  if (!pipeline.Finish(error)) return fail(error);
  if (!encoder->Finish(error)) return fail(error);
  report.encode_s = pipeline.encode_s() + Seconds(Clock::now() - start);
  report.frames = encoder->frames();
  report.duration_s = schedule.duration_s;
  return report;
}

}  // namespace zmpkit::render
