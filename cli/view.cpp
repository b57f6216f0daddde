// `zmpkit view TRIAL`: walk through one trial sample by sample in a window (viewer/), or write one
// frame headless with `--time T | --sample N --out frame.png` (the same pixels the window shows).

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "analysis_options.h"
#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/viewer/frame_composer.h"
#include "zmpkit/viewer/navigation.h"
#include "zmpkit/viewer/viewer_state.h"
#include "zmpkit/viewer/x11_window.h"

namespace zmpkit::cli {
namespace {

struct ViewCommand {
  AnalysisCommandLine analysis;
  std::optional<double> time;
  std::optional<long long> sample;
  std::string out;
  std::string size{"1280x720"};
  std::string save_dir{"."};
  viewer::ComposerOptions options;
  bool no_follow{false};
};

// "1280x720" into the options; false when it is not two integers.
bool ParseSize(const std::string& text, viewer::ComposerOptions& options) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X')) return false;
  options.width = width;
  options.height = height;
  return true;
}

int RunView(ViewCommand c) {
  if (!ParseSize(c.size, c.options)) {
    fmt::print(stderr, "zmpkit view: error: --size: '{}' is not WIDTHxHEIGHT (1280x720)\n", c.size);
    return kUsage;
  }
  if (const std::string problem = viewer::CheckComposerOptions(c.options); !problem.empty()) {
    fmt::print(stderr, "zmpkit view: error: --size: {}\n", problem);
    return kUsage;
  }
  c.options.follow = !c.no_follow;

  int exit_code = kSuccess;
  std::optional<AnalyzedTrial> analyzed = ImportAndAnalyzeTrial(c.analysis, "view", exit_code);
  if (!analyzed) return exit_code;
  const ZmpAnalysis& analysis = analyzed->analysis;
  if (analysis.t.size() < 2) {
    fmt::print(stderr, "{}: error: the trial has {} sample(s); the viewer needs at least 2\n", c.analysis.path,
               analysis.t.size());
    return kBadInput;
  }
  const viewer::Navigation navigation(analysis);
  const std::size_t last = navigation.size() - 1;

  // Where the cursor starts: --sample, --time (the nearest sample), or the first sample.
  viewer::ViewerState state;
  if (c.sample) {
    if (*c.sample < 0 || static_cast<unsigned long long>(*c.sample) > last) {
      fmt::print(stderr, "zmpkit view: error: --sample {}: the trial's samples are 0 to {}\n", *c.sample, last);
      return kUsage;
    }
    viewer::Seek(state, navigation, static_cast<std::size_t>(*c.sample));
  } else if (c.time) {
    const std::optional<std::size_t> k = navigation.SampleAt(*c.time);
    if (!k) {
      fmt::print(stderr, "zmpkit view: error: --time {}: outside the trial, which runs from {:.4f} to {:.4f} s\n",
                 *c.time, navigation.TimeOf(0), navigation.TimeOf(last));
      return kUsage;
    }
    viewer::Seek(state, navigation, *k);
  }

  CollectingSink sink;
  std::unique_ptr<viewer::FrameComposer> composer = viewer::FrameComposer::Create(
      analyzed->imported.trial, analysis, navigation, c.options, sink, c.analysis.path);
  if (!composer) {
    PrintDiagnostics(sink);
    return kBadInput;
  }

  std::string error;
  if (!c.out.empty()) {
    if (!composer->Compose(state, error)) {
      fmt::print(stderr, "zmpkit view: internal error: drawing the frame failed: {}\n", error);
      return kInternalError;
    }
    if (!render::WritePng(composer->ToImage(), c.out)) {
      fmt::print(stderr, "{}: error: cannot write the PNG\n", c.out);
      return kOutputFailed;
    }
    fmt::print("{}: {}x{} frame of {} at sample {} (t = {:.4f} s)\n", c.out, c.options.width, c.options.height,
               analysis.trial_name, state.sample, navigation.TimeOf(state.sample));
    return kSuccess;
  }

  viewer::WindowOptions window;
  window.trial_name = analysis.trial_name;
  window.save_dir = c.save_dir;
  switch (viewer::RunViewerWindow(*composer, navigation, state, window, error)) {
    case viewer::WindowOutcome::kClosed:
      return kSuccess;
    case viewer::WindowOutcome::kNoDisplay:
      fmt::print(stderr,
                 "zmpkit view: error: {}.\n"
                 "Without a display, write a frame instead: zmpkit view {} --time T --out frame.png "
                 "(or --sample N --out frame.png)\n",
                 error, c.analysis.path);
      return kNoDisplay;
    case viewer::WindowOutcome::kFailed:
      fmt::print(stderr, "zmpkit view: error: the window failed: {}\n", error);
      return kNoDisplay;
  }
  return kInternalError;
}

}  // namespace

void RegisterViewVerb(CLI::App& app, VerbRunner& runner) {
  auto c = std::make_shared<ViewCommand>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Walk through the trial sample by sample in a window, or write one frame as PNG (--out)");
  cmd->footer("\n" + viewer::KeyHelpText() +
              "\nWithout a display: zmpkit view TRIAL --time T --out frame.png (or --sample N) writes the frame the "
              "window would show.\nExit codes: 2 for --time or --sample outside the trial, 5 when no display "
              "can be opened.");
  AddAnalysisOptions(cmd, c->analysis);
  CLI::Option* time = cmd->add_option("--time", c->time, "Start at (or, with --out, draw) the sample nearest T [s]");
  cmd->add_option("--sample", c->sample, "Start at (or, with --out, draw) sample N (0 is the first)")->excludes(time);
  cmd->add_option("--out", c->out, "Write the frame as PNG instead of opening a window (no display needed)");
  cmd->add_option("--size", c->size, "Frame size WIDTHxHEIGHT (even sides, at least 640x360)")->capture_default_str();
  cmd->add_option("--save-dir", c->save_dir, "Where the s key saves frames")->capture_default_str();
  cmd->add_option("--history", c->options.history_s, "The top view's fading traces [s]")->capture_default_str();
  cmd->add_option("--plot-span", c->options.plot_span_s, "The time plots' window [s]")->capture_default_str();
  cmd->add_option("--camera", c->options.camera, "3-D camera preset: front, side, three-quarter, top")
      ->capture_default_str();
  cmd->add_flag("--no-follow", c->no_follow, "Keep the 3-D camera still instead of following the CoM");
  cmd->callback([c, &runner] { runner = [c] { return RunView(*c); }; });
}

}  // namespace zmpkit::cli
