// `zmpkit video TRIAL --out walk.mp4`: the trial as an H.264 MP4 (lib/render/video.h): the robot in
// 3D, the top view, the time plots with a cursor, or all three. Progress with an ETA goes to stderr
// when stderr is a terminal.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis_options.h"
#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/render/video.h"

namespace zmpkit::cli {
namespace {

struct VideoCommand {
  AnalysisCommandLine analysis;
  std::string out;
  std::string layout{"composite"};
  std::string size{"1280x720"};
  std::string fps{"30"};
  render::VideoOptions options;
  std::vector<double> window;
  bool no_follow{false};
  bool quiet{false};
};

// "1280x720" into the options; false when it is not two positive integers.
bool ParseSize(const std::string& text, render::VideoOptions& options) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X')) return false;
  options.width = width;
  options.height = height;
  return width > 0 && height > 0;
}

// "30", "29.97" or "30000/1001" into a fraction; false when it is not a positive rate.
bool ParseFps(const std::string& text, render::VideoOptions& options) {
  int num = 0, den = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &num, &slash, &den, &extra) == 3 && slash == '/') {
    options.fps_num = num;
    options.fps_den = den;
    return num > 0 && den > 0;
  }
  double rate = 0.0;
  if (std::sscanf(text.c_str(), "%lf%c", &rate, &extra) != 1 || !(rate > 0.0) || rate > 1000.0) return false;
  // Whole rates exactly; others to a thousandth of a frame per second (29.97 -> 29970/1000).
  if (std::abs(rate - std::round(rate)) < 1e-9) {
    options.fps_num = static_cast<int>(std::round(rate));
    options.fps_den = 1;
  } else {
    options.fps_num = static_cast<int>(std::round(rate * 1000.0));
    options.fps_den = 1000;
  }
  return true;
}

// One line, rewritten in place: "frame 120/900  13 %  250 frames/s  ETA 3.1 s".
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled), start_(Clock::now()), last_(start_) {}
  void Update(std::int64_t done, std::int64_t total) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
    fmt::print(stderr, "\rframe {}/{}  {:3.0f} %  {:.0f} frames/s  ETA {:.1f} s   ", done, total,
               100.0 * static_cast<double>(done) / static_cast<double>(total), rate, eta);
    if (done == total) fmt::print(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  Clock::time_point start_, last_;
};

int RunVideo(VideoCommand c) {
  const std::optional<render::VideoLayout> layout = render::VideoLayoutFromString(c.layout);
  if (!layout) {
    fmt::print(stderr, "zmpkit video: error: --layout: '{}' is not a layout; expected robot, top, plots or composite\n",
               c.layout);
    return kUsage;
  }
  c.options.layout = *layout;
  if (!ParseSize(c.size, c.options)) {
    fmt::print(stderr, "zmpkit video: error: --size: '{}' is not WIDTHxHEIGHT (1280x720)\n", c.size);
    return kUsage;
  }
  if (!ParseFps(c.fps, c.options)) {
    fmt::print(stderr, "zmpkit video: error: --fps: '{}' is not a frame rate (30, 29.97 or 30000/1001)\n", c.fps);
    return kUsage;
  }
  if (!c.window.empty()) {
    if (c.window.size() != 2 || !(c.window[0] < c.window[1])) {
      fmt::print(stderr, "zmpkit video: error: --window takes two times T0 T1 with T0 < T1\n");
      return kUsage;
    }
    c.options.t_begin = c.window[0];
    c.options.t_end = c.window[1];
  }
  c.options.follow = !c.no_follow;
  if (const std::string problem = render::CheckVideoOptions(c.options); !problem.empty()) {
    fmt::print(stderr, "zmpkit video: error: {}\n", problem);
    return kUsage;
  }

  int exit_code = kSuccess;
  std::optional<AnalyzedTrial> analyzed = ImportAndAnalyzeTrial(c.analysis, "video", exit_code);
  if (!analyzed) return exit_code;
  const ZmpAnalysis& analysis = analyzed->analysis;
  const Trial& trial = analyzed->imported.trial;

  CollectingSink sink;
  std::string problem;
  if (analysis.t.size() < 2) {
    fmt::print(stderr, "{}: error: the trial has {} sample(s); a video needs at least 2\n", c.analysis.path,
               analysis.t.size());
    return kBadInput;
  }
  const std::optional<render::FrameSchedule> schedule =
      render::ScheduleFrames(analysis.t.front(), analysis.t.back(), c.options, problem);
  if (!schedule) {
    fmt::print(stderr, "{}: error: {}\n", c.analysis.path, problem);
    return kBadInput;
  }
  std::unique_ptr<render::VideoFrameRenderer> renderer =
      render::VideoFrameRenderer::Create(trial, analysis, c.options, sink, c.analysis.path);
  if (!renderer) {
    PrintDiagnostics(sink);
    return kBadInput;
  }
  ProgressLine progress(!c.quiet && isatty(STDERR_FILENO) != 0);
  const std::optional<render::VideoReport> report = render::WriteVideo(
      *renderer, *schedule, c.options, c.out, sink,
      [&progress](std::int64_t done, std::int64_t total) { progress.Update(done, total); });
  PrintDiagnostics(sink);
  if (!report) return kOutputFailed;
  fmt::print("{}: {} frames, {:.3f} s at {}/{} fps, {}x{} H.264 ({} layout); trial {:.3f} to {:.3f} s at speed {:g}; "
             "drawing {:.2f} s, encoding {:.2f} s\n",
             c.out, report->frames, report->duration_s, c.options.fps_num, c.options.fps_den, c.options.width,
             c.options.height, c.layout, schedule->t0, schedule->TimeOf(schedule->count - 1), c.options.speed,
             report->draw_s, report->encode_s);
  return kSuccess;
}

}  // namespace

void RegisterVideoVerb(CLI::App& app, VerbRunner& runner) {
  auto c = std::make_shared<VideoCommand>();
  CLI::App* cmd = app.add_subcommand("video", "Write the trial as an H.264 MP4: robot, top view, plots or composite");
  AddAnalysisOptions(cmd, c->analysis);
  cmd->add_option("--out", c->out, "The MP4 file to write")->required();
  cmd->add_option("--layout", c->layout, "robot, top, plots or composite")->capture_default_str();
  cmd->add_option("--size", c->size, "Frame size WIDTHxHEIGHT (even sides)")->capture_default_str();
  cmd->add_option("--fps", c->fps, "Frames per second: 30, 29.97 or 30000/1001")->capture_default_str();
  cmd->add_option("--speed", c->options.speed, "Trial seconds per video second (0.25 = four times slower)")
      ->capture_default_str();
  cmd->add_option("--window", c->window, "Only the time span T0 T1 [s]")->expected(2);
  cmd->add_option("--history", c->options.history_s, "The top view's fading traces [s]")->capture_default_str();
  cmd->add_option("--plot-span", c->options.plot_span_s, "The time plots' window [s]")->capture_default_str();
  cmd->add_option("--camera", c->options.camera, "3-D camera preset: front, side, three-quarter, top")
      ->capture_default_str();
  cmd->add_flag("--no-follow", c->no_follow, "Keep the 3-D camera still instead of following the CoM");
  cmd->add_option("--preset", c->options.preset, "libx264 preset: ultrafast ... veryslow")->capture_default_str();
  cmd->add_option("--crf", c->options.crf, "libx264 constant rate factor (0 lossless, 51 worst)")
      ->capture_default_str();
  cmd->add_option("--threads", c->options.threads, "Encoder threads (0 = libx264's choice)")->capture_default_str();
  cmd->add_flag("--quiet", c->quiet, "No progress line on stderr");
  cmd->callback([c, &runner] { runner = [c] { return RunVideo(*c); }; });
}

}  // namespace zmpkit::cli
