// The 3-D renderer (issue #6): OffscreenRenderer3D::Render of the sample robot mid-walk (floor,
// force arrows, markers) at 640x360, 640x720 and 1280x720, with and without multisampling, and
// RobotSceneBuilder::At. Each iteration draws the next of 100 instants of the walk, so poses and
// arrows change as in a video. Results and how to run: bench/RESULTS.md.
//
//   render3d_bench [benchmark flags] [--png=DIR]
// --png=DIR also writes the frames the bench draws (each preset, mid-step) to DIR, to look at.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/render/image.h"
#include "zmpkit/render/offscreen_renderer.h"
#include "zmpkit/render/scene3d.h"

namespace {

using namespace zmpkit;
using namespace zmpkit::render;

struct Walk {
  Trial trial;
  ZmpAnalysis analysis;
  std::optional<RobotSceneBuilder> builder;
};

const Walk& TheWalk() {
  static const Walk walk = [] {
    CollectingSink sink;
    std::optional<ImportedTrial> imported =
        ImportTrial(std::filesystem::path(ZMPKIT_SAMPLES_DIR) / "trials/walk4-stabilized", {}, sink);
    if (!imported) {
      std::cerr << "cannot import samples/trials/walk4-stabilized\n";
      std::exit(1);
    }
    std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, "walk4-stabilized");
    if (!analysis) std::exit(1);
    Walk w{std::move(imported->trial), std::move(*analysis), std::nullopt};
    w.builder = RobotSceneBuilder::Create(w.trial, w.analysis, sink, "walk4-stabilized");
    if (!w.builder) std::exit(1);
    return w;
  }();
  return walk;
}

// 100 instants spread over the walk, as a video's frames would be.
std::vector<Scene3D> Frames(double aspect, CameraPreset preset = CameraPreset::kThreeQuarter) {
  const RobotSceneBuilder& builder = *TheWalk().builder;
  Scene3DOptions options;
  options.preset = preset;
  options.aspect = aspect;
  std::vector<Scene3D> frames;
  for (int i = 0; i < 100; ++i) {
    frames.push_back(builder.At(builder.StartTime() + (builder.EndTime() - builder.StartTime()) * i / 100.0, options));
  }
  return frames;
}

// What a frame's time goes to (Args: width, height, samples, part): 0 the whole scene, 1 without
// the floor, 2 the floor alone, 3 nothing (clear, resolve and read-back only).
void BM_RenderPart(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  OffscreenOptions options;
  options.samples = static_cast<int>(state.range(2));
  std::string error;
  std::unique_ptr<OffscreenRenderer3D> renderer = OffscreenRenderer3D::Create(width, height, options, &error);
  if (!renderer) {
    state.SkipWithError(error.c_str());
    return;
  }
  std::vector<Scene3D> frames = Frames(static_cast<double>(width) / height);
  for (Scene3D& frame : frames) {
    if (state.range(3) == 1 || state.range(3) == 3) frame.floor.visible = false;
    if (state.range(3) >= 2) frame.objects.clear();
  }
  Image image;
  renderer->Render(frames[0], &image);
  std::size_t i = 0;
  for (auto _ : state) {
    renderer->Render(frames[i++ % frames.size()], &image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_RenderPart)
    ->ArgNames({"w", "h", "samples", "part"})
    ->ArgsProduct({{1280}, {720}, {1, 4}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Args: width, height, samples.
void BM_Render(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  OffscreenOptions options;
  options.samples = static_cast<int>(state.range(2));
  std::string error;
  std::unique_ptr<OffscreenRenderer3D> renderer = OffscreenRenderer3D::Create(width, height, options, &error);
  if (!renderer) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::vector<Scene3D> frames = Frames(static_cast<double>(width) / height);
  Image image;
  renderer->Render(frames[0], &image);  // the mesh uploads are the first frame's, not the loop's
  std::size_t i = 0;
  for (auto _ : state) {
    if (!renderer->Render(frames[i++ % frames.size()], &image)) {
      state.SkipWithError(renderer->last_error().c_str());
      break;
    }
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["samples"] = renderer->samples();
  state.SetLabel(renderer->gl_renderer());
}
BENCHMARK(BM_Render)
    ->ArgNames({"w", "h", "samples"})
    ->Args({640, 360, 4})
    ->Args({640, 720, 4})
    ->Args({1280, 720, 4})
    ->Args({640, 360, 1})
    ->Args({640, 720, 1})
    ->Args({1280, 720, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();  // llvmpipe rasterises on its own threads

void BM_SceneAt(benchmark::State& state) {
  const RobotSceneBuilder& builder = *TheWalk().builder;
  const Scene3DOptions options;
  double t = builder.StartTime();
  const double step = (builder.EndTime() - builder.StartTime()) / 1000.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(builder.At(t, options));
    t = t + step > builder.EndTime() ? builder.StartTime() : t + step;
  }
}
BENCHMARK(BM_SceneAt)->Unit(benchmark::kMicrosecond);

void WritePngs(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::string error;
  auto renderer = OffscreenRenderer3D::Create(1280, 720, &error);
  if (!renderer) {
    std::cerr << error << "\n";
    return;
  }
  for (const CameraPreset preset :
       {CameraPreset::kFront, CameraPreset::kSide, CameraPreset::kThreeQuarter, CameraPreset::kTop}) {
    const std::vector<Scene3D> frames = Frames(1280.0 / 720.0, preset);
    for (const int k : {0, 35, 50}) {
      Image image;
      if (!renderer->Render(frames[static_cast<std::size_t>(k)], &image)) continue;
      const std::filesystem::path file = dir / (std::string(ToString(preset)) + "_" + std::to_string(k) + ".png");
      WritePng(image, file);
      std::cout << file.string() << " t = " << frames[static_cast<std::size_t>(k)].t << " s\n";
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string png_dir;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--png=", 0) == 0) png_dir = arg.substr(6);
    else args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (!png_dir.empty()) {
    WritePngs(png_dir);
    return 0;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
