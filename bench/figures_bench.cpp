// The figure set of one trial, built and rendered in memory to every format `zmpkit figures` writes:
// BuildFigureSet, then RenderToBytes of each figure as PNG at the CLI's default 300 dpi, PDF and SVG,
// and for the sample trial Fig.1 (the robot in 3-D) the same way.
// Target (issue #6): the whole set in <= 0.5 s. The analysis is made once, outside the timing; files
// are not written (RenderToBytes), so the disk does not count. Run:
//   build/release/bench/figures_bench --benchmark_counters_tabular=true
// Cases: samples/trials/walk4-stabilized (the committed sample, 5.9 s at 100 Hz), and a 60 s, 1 kHz
// walking-like trial of the 29-DOF SampleRobot (bench/walking_trial.h) from ../shared/data beside the
// checkout (skipped without it), whose vector files the counters also report: long series are
// decimated for drawing, so they must stay at most a few hundred kB.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <benchmark/benchmark.h>

#include "walking_trial.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/loader.h"
#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/figures.h"
#include "zmpkit/render/robot_figure.h"

namespace {

using zmpkit::render::ImageFormat;

constexpr double kCliDefaultDpi = 300.0;  // cli/figures.cpp's --dpi default

std::optional<zmpkit::ZmpAnalysis> AnalyzeTrial(const zmpkit::Trial& trial) {
  zmpkit::CollectingSink sink;
  return zmpkit::Analyze(trial, zmpkit::AnalysisOptions{}, sink, trial.name());
}

// Fig.1 as `zmpkit figures` makes it: the robot rendered once at 300 dpi (the PNG's default and the
// vector formats' image resolution), then drawn in every format. Returns the bytes written, or 0.
std::size_t RenderFig1(const zmpkit::Trial& trial, const zmpkit::ZmpAnalysis& analysis,
                       const zmpkit::render::RenderOptions& options) {
  zmpkit::CollectingSink sink;
  const std::optional<zmpkit::render::RobotSceneBuilder> builder =
      zmpkit::render::RobotSceneBuilder::Create(trial, analysis, sink, trial.name());
  if (!builder) return 0;
  std::string reason;
  const std::optional<zmpkit::render::FigureWithData> figure = zmpkit::render::BuildRobotModelFigure(
      *builder, analysis, {}, options, zmpkit::render::RobotFigureImageDpi(ImageFormat::kPng, options), reason);
  if (!figure) return 0;
  std::size_t bytes = 0;
  for (const ImageFormat format : {ImageFormat::kPng, ImageFormat::kPdf, ImageFormat::kSvg}) {
    const std::string file = zmpkit::render::RenderToBytes(figure->figure, format, options);
    if (file.empty()) return 0;
    bytes += file.size();
  }
  return bytes;
}

void RenderSet(benchmark::State& state, const zmpkit::ZmpAnalysis& analysis, const zmpkit::Trial* trial) {
  zmpkit::render::RenderOptions options;
  options.dpi = kCliDefaultDpi;
  std::size_t figures = 0, png = 0, pdf = 0, svg = 0, largest_vector = 0;
  // Where the time goes, summed over the iterations: building the set, and rendering each format.
  using Clock = std::chrono::steady_clock;
  double build_s = 0.0, format_s[3] = {0.0, 0.0, 0.0}, fig1_s = 0.0;
  std::size_t fig1_bytes = 0;
  const auto seconds_since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    const zmpkit::render::FigureSet set = zmpkit::render::BuildFigureSet(analysis, {});
    build_s += seconds_since(start);
    figures = set.figures.size();
    png = pdf = svg = largest_vector = 0;
    for (const zmpkit::render::FigureWithData& figure : set.figures) {
      for (const ImageFormat format : {ImageFormat::kPng, ImageFormat::kPdf, ImageFormat::kSvg}) {
        const Clock::time_point render_start = Clock::now();
        const std::string bytes = zmpkit::render::RenderToBytes(figure.figure, format, options);
        format_s[static_cast<int>(format)] += seconds_since(render_start);
        if (bytes.empty()) {
          state.SkipWithError(("cannot render " + figure.figure.name).c_str());
          return;
        }
        (format == ImageFormat::kPng ? png : format == ImageFormat::kPdf ? pdf : svg) += bytes.size();
        if (format != ImageFormat::kPng) largest_vector = std::max(largest_vector, bytes.size());
        benchmark::DoNotOptimize(bytes.data());
      }
    }
    if (trial != nullptr) {
      const Clock::time_point fig1_start = Clock::now();
      fig1_bytes = RenderFig1(*trial, analysis, options);
      fig1_s += seconds_since(fig1_start);
      if (fig1_bytes == 0) {
        state.SkipWithError("cannot render fig1_robot_model");
        return;
      }
      figures = set.figures.size() + 1;
    }
  }
  const double per_iteration_ms = 1e3 / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["build_ms"] = build_s * per_iteration_ms;
  state.counters["png_ms"] = format_s[static_cast<int>(ImageFormat::kPng)] * per_iteration_ms;
  state.counters["pdf_ms"] = format_s[static_cast<int>(ImageFormat::kPdf)] * per_iteration_ms;
  state.counters["svg_ms"] = format_s[static_cast<int>(ImageFormat::kSvg)] * per_iteration_ms;
  if (trial != nullptr) state.counters["fig1_ms"] = fig1_s * per_iteration_ms;
  state.counters["samples"] = static_cast<double>(analysis.t.size());
  state.counters["figures"] = static_cast<double>(figures);
  state.counters["png_kB"] = static_cast<double>(png) / 1e3;
  state.counters["pdf_kB"] = static_cast<double>(pdf) / 1e3;
  state.counters["svg_kB"] = static_cast<double>(svg) / 1e3;
  state.counters["max_vector_kB"] = static_cast<double>(largest_vector) / 1e3;
}

void BenchSampleTrial(benchmark::State& state, const std::filesystem::path& path) {
  zmpkit::CollectingSink sink;
  std::optional<zmpkit::ImportedTrial> imported = zmpkit::ImportTrial(path, {}, sink);
  std::optional<zmpkit::ZmpAnalysis> analysis = imported ? AnalyzeTrial(imported->trial) : std::nullopt;
  if (!analysis) {
    state.SkipWithError(("cannot import and analyse " + path.string()).c_str());
    return;
  }
  RenderSet(state, *analysis, &imported->trial);
}

void BenchLongTrial(benchmark::State& state, const std::filesystem::path& model_path) {
  zmpkit::CollectingSink sink;
  std::optional<zmpkit::RobotModel> model = zmpkit::LoadRobotModel(model_path, {}, sink);
  if (!model) {
    state.SkipWithError(("cannot load " + model_path.string() + " (a fresh clone has no ../shared)").c_str());
    return;
  }
  const auto shared = std::make_shared<const zmpkit::RobotModel>(std::move(*model));
  const std::optional<zmpkit::Trial> trial = zmpkit::bench::MakeWalkingTrial(shared, 60.0, 1000.0);
  std::optional<zmpkit::ZmpAnalysis> analysis = trial ? AnalyzeTrial(*trial) : std::nullopt;
  if (!analysis) {
    state.SkipWithError("cannot build or analyse the 60 s trial");
    return;
  }
  RenderSet(state, *analysis, nullptr);  // its robot is the shared model's: Fig.1 is timed on the sample
}

}  // namespace

BENCHMARK_CAPTURE(BenchSampleTrial, Walk4Stabilized_AllFormats,
                  std::filesystem::path(ZMPKIT_SAMPLES_DIR) / "trials/walk4-stabilized")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK_CAPTURE(BenchLongTrial, SampleRobot29Dof_60s_1kHz_AllFormats,
                  std::filesystem::path(ZMPKIT_SHARED_DATA_DIR) / "openhrp3-samplerobot/sample1.wrl")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK_MAIN();
