// The viewer (issue #7): seeking to a random sample of walk4-stabilized and redrawing the whole
// 1280x720 viewer frame (the composite with the robot in 3D, the f_z plot, the numbers, the slider)
// plus the copy XPutImage makes of it. Target on the 2-core machine: <= 30 ms a redraw, so a key
// press feels immediate. Reports the mean (Google Benchmark's time) and the slowest redraw seen
// (max_ms) and the 95th percentile (p95_ms). Results: bench/RESULTS.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <vector>

#include "walk_sample.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/viewer/frame_composer.h"
#include "zmpkit/viewer/navigation.h"

namespace {

using namespace zmpkit;
using namespace zmpkit::viewer;

using bench::Walk;  // walk_sample.h

void SeekAndRedraw(benchmark::State& state) {
  const bench::WalkSample& walk = Walk();
  const Navigation navigation(walk.analysis);
  ComposerOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  CollectingSink sink;
  std::unique_ptr<FrameComposer> composer =
      FrameComposer::Create(walk.trial, walk.analysis, navigation, options, sink, "walk");
  if (!composer) {
    state.SkipWithError("cannot make the viewer's frame");
    return;
  }
  // What XPutImage reads: the frame, row by row, into the request buffer.
  std::vector<std::uint8_t> sent(static_cast<std::size_t>(composer->stride()) * options.height);
  std::mt19937 random(7);
  std::uniform_int_distribution<std::size_t> any(0, navigation.size() - 1);
  ViewerState viewer;
  std::string error;
  // One frame first: the 3-D context's shaders and cairo's glyph caches are made on first use, once
  // per viewer, before the window shows anything.
  if (!composer->Compose(viewer, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  std::vector<double> times_ms;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    Seek(viewer, navigation, any(random));
    if (!composer->Compose(viewer, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    std::memcpy(sent.data(), composer->pixels(), sent.size());
    benchmark::DoNotOptimize(sent.data());
    times_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times_ms.begin(), times_ms.end());
  state.counters["p95_ms"] = times_ms[times_ms.size() * 95 / 100];
  state.counters["max_ms"] = times_ms.back();
}

BENCHMARK(SeekAndRedraw)->Args({1280, 720})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->Iterations(100);

}  // namespace

BENCHMARK_MAIN();
