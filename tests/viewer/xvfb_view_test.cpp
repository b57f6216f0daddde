// `zmpkit view` used as a person would, under Xvfb: keys typed with xdotool move the cursor (the
// window's title says where it is), a click on the slider seeks, the next-flag key visits every
// flagged interval of a trial with masked intervals and spikes in turn, and a screenshot of the
// window taken by xwd (not by the app) is the same picture as the headless frame at that sample.
// Skips when Xvfb, xdotool, xwd (x11-apps) or ffmpeg are not installed.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"
#include "support/trial_variants.h"
#include "viewer/masked_walk.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/render/image.h"
#include "zmpkit/viewer/frame_composer.h"
#include "zmpkit/viewer/navigation.h"

namespace zmpkit::viewer {
namespace {

using namespace std::chrono_literals;

struct Shell {
  int code{-1};
  std::string out;
};

Shell Sh(const std::string& command) {
  Shell run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

bool Have(const char* tool) { return Sh(fmt::format("command -v {} >/dev/null 2>&1", tool)).code == 0; }

class XvfbViewerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* tool : {"Xvfb", "xdotool", "xwd", "ffmpeg"}) {
      if (!Have(tool)) GTEST_SKIP() << tool << " is not installed (apt-get install xvfb xdotool x11-apps ffmpeg)";
    }
    dir_ = testing::FreshTempDir("xvfb_view");
    // A free display number: one without a lock file, whose server answers.
    for (int n = 140 + getpid() % 40; n < 240 && display_.empty(); ++n) {
      if (std::filesystem::exists(fmt::format("/tmp/.X{}-lock", n))) continue;
      const Shell started =
          Sh(fmt::format("Xvfb :{} -screen 0 1400x800x24 -nolisten tcp >{}/xvfb.log 2>&1 & echo $!", n, dir_));
      xvfb_pid_ = std::atoi(started.out.c_str());
      for (int wait = 0; wait < 100; ++wait) {
        if (Sh(fmt::format("DISPLAY=:{} xdotool getmouselocation >/dev/null 2>&1", n)).code == 0) {
          display_ = fmt::format(":{}", n);
          break;
        }
        std::this_thread::sleep_for(50ms);
      }
      if (display_.empty() && xvfb_pid_ > 0) Sh(fmt::format("kill {} 2>/dev/null", xvfb_pid_));
    }
    ASSERT_FALSE(display_.empty()) << "no Xvfb display could be started";
  }

  void TearDown() override {
    if (viewer_pid_ > 0) Sh(fmt::format("kill -TERM -- -{} 2>/dev/null", viewer_pid_));  // its own process group
    if (xvfb_pid_ > 0 && !display_.empty()) Sh(fmt::format("kill {} 2>/dev/null", xvfb_pid_));
  }

  Shell X(const std::string& command) { return Sh(fmt::format("DISPLAY={} {}", display_, command)); }

  // Starts `zmpkit view ARGS` on the display in a process group of its own; its exit code goes to rc.
  void StartViewer(const std::string& args) {
    const Shell started = Sh(fmt::format("DISPLAY={} setsid sh -c '{} view {} >{}/view.log 2>&1; echo $? >{}/rc' "
                                         ">/dev/null 2>&1 & echo $!",
                                         display_, testing::CliPath().string(), args, dir_, dir_));
    viewer_pid_ = std::atoi(started.out.c_str());
    const Shell found = X("timeout 120 xdotool search --sync --name '^zmpkit view'");
    ASSERT_EQ(found.code, 0) << "no viewer window appeared; log:\n" << testing::ReadWholeFile(dir_ + "/view.log");
    window_ = found.out.substr(0, found.out.find('\n'));
  }

  std::string Title() { return X("xdotool getwindowname " + window_).out; }

  // Waits until the window's title says it shows sample k (the title is set after the frame's
  // pixels reached the server).
  void WaitForSample(std::size_t k) {
    const std::string want = fmt::format("  sample {}  ", k);
    std::string title;
    for (int wait = 0; wait < 1200; ++wait) {
      title = Title();
      if (title.find(want) != std::string::npos) return;
      std::this_thread::sleep_for(25ms);
    }
    FAIL() << "the window never showed sample " << k << "; its title: " << title;
  }

  void Keys(const std::string& keys) { ASSERT_EQ(X("xdotool key --delay 20 " + keys).code, 0); }

  // The window's picture, taken by the X server's own dump (xwd), as RGBA.
  render::Image Screenshot(const std::string& name) {
    const std::string xwd = dir_ + "/" + name + ".xwd", png = dir_ + "/" + name + ".png";
    EXPECT_EQ(X(fmt::format("xwd -id {} -silent -out {}", window_, xwd)).code, 0);
    EXPECT_EQ(Sh(fmt::format("ffmpeg -loglevel error -y -i {} {}", xwd, png)).code, 0);
    const std::optional<render::Image> image = render::ReadPng(png);
    return image ? *image : render::Image{};
  }

  render::Image Headless(const std::string& trial, std::size_t k) {
    const std::string png = fmt::format("{}/headless-{}.png", dir_, k);
    const testing::CliRun run = testing::RunCli(fmt::format("view {} --sample {} --out {}", trial, k, png));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    const std::optional<render::Image> image = render::ReadPng(png);
    return image ? *image : render::Image{};
  }

  void ExpectScreenshotIsHeadless(const std::string& trial, std::size_t k) {
    const render::Image shot = Screenshot(fmt::format("shot-{}", k));
    const render::Image headless = Headless(trial, k);
    ASSERT_EQ(shot.width, 1280);
    ASSERT_EQ(shot.height, 720);
    // Identical by construction: the same function drew both, XPutImage copies it as it is.
    EXPECT_EQ(render::Psnr(shot, headless), std::numeric_limits<double>::infinity()) << "at sample " << k;
  }

  std::string dir_, display_, window_;
  int xvfb_pid_{0}, viewer_pid_{0};
};

TEST_F(XvfbViewerTest, KeysAndClicksMoveTheCursorAndTheWindowShowsTheHeadlessFrame) {
  const std::string trial = testing::MaskedWalkTrial(dir_);
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(trial, {}, sink);
  ASSERT_TRUE(imported);
  const std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, trial);
  ASSERT_TRUE(analysis);
  const Navigation nav(*analysis);

  StartViewer(fmt::format("{} --save-dir {}", trial, dir_));
  WaitForSample(0);
  ASSERT_EQ(X("xdotool windowfocus --sync " + window_).code, 0);

  // One sample, ten, a few more, Shift+Right (ten), Down (ten back).
  Keys("Right");
  WaitForSample(1);
  Keys("Up");
  WaitForSample(11);
  Keys("Right Right Right");
  WaitForSample(14);
  Keys("shift+Right");
  WaitForSample(24);
  Keys("Down");
  WaitForSample(14);
  ExpectScreenshotIsHeadless(trial, 14);

  // The next-flag key lands on each flagged interval's start in turn: the masked f_z and motion
  // intervals and the analysis's spike flags.
  std::size_t at = 14;
  std::vector<std::size_t> visited;
  while (const std::optional<std::size_t> next = nav.NextFlag(at)) {
    Keys("f");
    WaitForSample(*next);
    visited.push_back(*next);
    at = *next;
  }
  ASSERT_GE(visited.size(), 3u);
  EXPECT_NE(std::find(visited.begin(), visited.end(), testing::kMaskedForceBegin), visited.end());
  Keys("f");  // none left: the cursor stays
  std::this_thread::sleep_for(300ms);
  EXPECT_NE(Title().find(fmt::format("  sample {}  ", at)), std::string::npos);

  // Back to the masked f_z interval with Shift+F, and the picture there is the headless one.
  while (at > testing::kMaskedForceBegin) {
    at = *nav.PreviousFlag(at);
    Keys("shift+f");
    WaitForSample(at);
  }
  ExpectScreenshotIsHeadless(trial, testing::kMaskedForceBegin);

  // Next contact event.
  const std::size_t event = *nav.NextEvent(at);
  Keys("e");
  WaitForSample(event);

  // A click on the slider, a quarter along its track.
  const ViewerLayout layout = LayOutViewer(1280, 720);
  const double share = 0.25;
  const int x = layout.track.x + static_cast<int>(share * layout.track.width);
  const int y = layout.slider.y + layout.slider.height / 2;
  const double t0 = analysis->t.front(), t1 = analysis->t.back();
  const std::size_t clicked = *nav.SampleAt(t0 + (x - layout.track.x) / static_cast<double>(layout.track.width) * (t1 - t0));
  ASSERT_EQ(X(fmt::format("xdotool mousemove --window {} {} {} click 1", window_, x, y)).code, 0);
  WaitForSample(clicked);
  ExpectScreenshotIsHeadless(trial, clicked);

  // A click on the f_z plot, at two thirds of its width: the time under that pixel as the
  // composer of the same frame maps it.
  {
    CollectingSink composer_sink;
    std::unique_ptr<FrameComposer> composer =
        FrameComposer::Create(imported->trial, *analysis, nav, {}, composer_sink, trial);
    ASSERT_TRUE(composer);
    ViewerState shown;
    Seek(shown, nav, clicked);
    std::string error;
    ASSERT_TRUE(composer->Compose(shown, error)) << error;
    const int px = layout.forces.x + layout.forces.width * 2 / 3, py = layout.forces.y + layout.forces.height / 2;
    const std::optional<double> t = composer->TimeAt(px, py);
    ASSERT_TRUE(t);
    const std::size_t on_plot = *nav.SampleAt(*t);
    ASSERT_NE(on_plot, clicked);
    ASSERT_EQ(X(fmt::format("xdotool mousemove --window {} {} {} click 1", window_, px, py)).code, 0);
    WaitForSample(on_plot);
  }

  // Go to a time by typing it.
  const std::size_t typed_at = *nav.SampleAt(1.5);
  Keys("g 1 period 5 Return");
  WaitForSample(typed_at);

  // The help overlay covers the composite only, in the window only.
  Keys("h");
  for (int wait = 0; wait < 400 && Title().find("[help]") == std::string::npos; ++wait) std::this_thread::sleep_for(25ms);
  ASSERT_NE(Title().find(fmt::format("  sample {}  ", typed_at)), std::string::npos);
  ASSERT_NE(Title().find("[help]"), std::string::npos);
  const render::Image help = Screenshot("help");
  const render::Image plain = Headless(trial, typed_at);
  EXPECT_LT(render::Psnr(help, plain), 30.0);
  std::size_t differing_outside = 0;
  for (int row = 0; row < help.height; ++row) {
    for (int column = layout.composite.width; column < help.width; ++column) {  // the panel, the slider's right part
      const std::size_t i = (static_cast<std::size_t>(row) * help.width + column) * 4;
      differing_outside += help.rgba[i] != plain.rgba[i] || help.rgba[i + 1] != plain.rgba[i + 1];
    }
  }
  EXPECT_EQ(differing_outside, 0u);
  Keys("h");
  for (int wait = 0; wait < 400 && Title().find("[help]") != std::string::npos; ++wait) std::this_thread::sleep_for(25ms);
  ASSERT_EQ(Title().find("[help]"), std::string::npos);

  // Save the frame: the file is the frame the headless mode writes.
  const std::size_t saved_at = typed_at;
  Keys("s");
  const std::string saved = fmt::format("{}/{}-sample{}.png", dir_, analysis->trial_name, saved_at);
  for (int wait = 0; wait < 200 && !std::filesystem::exists(saved); ++wait) std::this_thread::sleep_for(25ms);
  std::this_thread::sleep_for(200ms);
  const std::optional<render::Image> file = render::ReadPng(saved);
  ASSERT_TRUE(file) << saved;
  EXPECT_EQ(render::Psnr(*file, Headless(trial, saved_at)), std::numeric_limits<double>::infinity());

  // q quits with exit code 0.
  Keys("q");
  for (int wait = 0; wait < 400 && !std::filesystem::exists(dir_ + "/rc"); ++wait) std::this_thread::sleep_for(25ms);
  EXPECT_EQ(testing::ReadWholeFile(dir_ + "/rc"), "0\n") << testing::ReadWholeFile(dir_ + "/view.log");
}

}  // namespace
}  // namespace zmpkit::viewer
