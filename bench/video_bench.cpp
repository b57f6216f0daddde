// The video (issue #6): frames of walk4-stabilized drawn and encoded to a 1280x720 H.264 MP4, per
// layout, as frames per second. Targets on the 2-core machine: >= 200 frames/s for the top view
// alone, >= 60 frames/s for the composite with the robot in 3D. The draw-only cases split a
// frame's cost between drawing and encoding. Results: bench/RESULTS.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "walk_sample.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/render/video.h"

namespace {

using namespace zmpkit;
using namespace zmpkit::render;

using bench::Walk;  // walk_sample.h

VideoOptions Options(VideoLayout layout, const std::string& preset) {
  VideoOptions options;
  options.layout = layout;
  options.preset = preset;
  return options;
}

struct Prepared {
  std::unique_ptr<VideoFrameRenderer> renderer;
  std::optional<FrameSchedule> schedule;
};

// The walk's frame renderer and the schedule of all its frames.
Prepared Prepare(const VideoOptions& options, CollectingSink& sink, std::string& error) {
  const bench::WalkSample& walk = Walk();
  Prepared prepared{VideoFrameRenderer::Create(walk.trial, walk.analysis, options, sink, "walk"), std::nullopt};
  prepared.schedule = ScheduleFrames(walk.analysis.t.front(), walk.analysis.t.back(), options, error);
  return prepared;
}

// Every frame of the walk (5.8 s at 30 fps: 176 frames) drawn and written.
void WriteWalkVideo(benchmark::State& state, VideoLayout layout, const std::string& preset) {
  const VideoOptions options = Options(layout, preset);
  CollectingSink sink;
  std::string error;
  auto [renderer, schedule] = Prepare(options, sink, error);
  if (!renderer || !schedule) {
    state.SkipWithError("cannot set up the video");
    return;
  }
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "zmpkit_video_bench.mp4";
  double draw_s = 0.0, encode_s = 0.0;
  for (auto _ : state) {
    const std::optional<VideoReport> report = WriteVideo(*renderer, *schedule, options, out, sink);
    if (!report) {
      state.SkipWithError("cannot write the video");
      return;
    }
    draw_s += report->draw_s;
    encode_s += report->encode_s;
  }
  const double frames = static_cast<double>(schedule->count) * static_cast<double>(state.iterations());
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["draw_ms_per_frame"] = 1e3 * draw_s / frames;
  state.counters["encode_thread_ms_per_frame"] = 1e3 * encode_s / frames;
  std::filesystem::remove(out);
}

// Drawing alone, the same frames.
void DrawWalkFrames(benchmark::State& state, VideoLayout layout) {
  const VideoOptions options = Options(layout, "ultrafast");
  CollectingSink sink;
  std::string error;
  auto [renderer, schedule] = Prepare(options, sink, error);
  if (!renderer || !schedule) {
    state.SkipWithError("cannot set up the video");
    return;
  }
  for (auto _ : state) {
    for (std::int64_t k = 0; k < schedule->count; ++k) {
      if (!renderer->Draw(schedule->TimeOf(k), error)) state.SkipWithError(error.c_str());
      benchmark::DoNotOptimize(renderer->pixels());
    }
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(schedule->count) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(WriteWalkVideo, top_ultrafast, VideoLayout::kTopView, "ultrafast")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(WriteWalkVideo, top_superfast, VideoLayout::kTopView, "superfast")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(WriteWalkVideo, top_veryfast, VideoLayout::kTopView, "veryfast")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(WriteWalkVideo, plots_ultrafast, VideoLayout::kPlots, "ultrafast")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(WriteWalkVideo, composite_ultrafast, VideoLayout::kComposite, "ultrafast")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(WriteWalkVideo, composite_superfast, VideoLayout::kComposite, "superfast")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(WriteWalkVideo, composite_veryfast, VideoLayout::kComposite, "veryfast")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(DrawWalkFrames, top, VideoLayout::kTopView)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(DrawWalkFrames, plots, VideoLayout::kPlots)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(DrawWalkFrames, composite, VideoLayout::kComposite)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
