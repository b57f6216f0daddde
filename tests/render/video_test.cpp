// The video: its frame schedule (closed form), what ffprobe reads back from a written MP4 (frame
// count, duration, codec, size), a decoded frame against the scene drawn at that frame's instant,
// and the command line's errors.
#include "zmpkit/render/video.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"
#include "support/trial_variants.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::render {
namespace {

TEST(ScheduleFramesTest, FrameKShowsT0PlusKTimesSpeedOverFps) {
  VideoOptions options;  // 30 fps, speed 1
  std::string error;
  const std::optional<FrameSchedule> s = ScheduleFrames(0.5, 2.5, options, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->count, 61);  // 0.5, 0.5 + 1/30, ..., 2.5: the end is reached despite rounding
  EXPECT_DOUBLE_EQ(s->t0, 0.5);
  EXPECT_DOUBLE_EQ(s->step, 1.0 / 30.0);
  EXPECT_NEAR(s->TimeOf(60), 2.5, 1e-12);
  EXPECT_NEAR(s->duration_s, 61.0 / 30.0, 1e-12);

  options.speed = 0.25;  // four times slower: four times the frames
  options.fps_num = 30000;
  options.fps_den = 1001;
  const std::optional<FrameSchedule> slow = ScheduleFrames(0.0, 1.0, options, error);
  ASSERT_TRUE(slow) << error;
  EXPECT_DOUBLE_EQ(slow->step, 0.25 * 1001.0 / 30000.0);
  EXPECT_EQ(slow->count, static_cast<std::int64_t>(std::floor(1.0 / slow->step)) + 1);

  options = {};
  options.t_begin = 1.0;
  options.t_end = 1.2;
  const std::optional<FrameSchedule> window = ScheduleFrames(0.0, 5.0, options, error);
  ASSERT_TRUE(window) << error;
  EXPECT_EQ(window->count, 7);
  EXPECT_DOUBLE_EQ(window->t0, 1.0);
}

TEST(ScheduleFramesTest, RejectsEmptyOrOutsideSpansAndBadOptions) {
  VideoOptions options;
  std::string error;
  options.t_begin = 4.0;
  options.t_end = 6.0;
  EXPECT_FALSE(ScheduleFrames(0.0, 5.0, options, error));
  EXPECT_NE(error.find("within the trial"), std::string::npos) << error;
  options = {};
  options.speed = 0.0;
  EXPECT_FALSE(ScheduleFrames(0.0, 5.0, options, error));
  EXPECT_NE(error.find("speed"), std::string::npos) << error;
  options = {};
  options.width = 321;
  EXPECT_NE(CheckVideoOptions(options).find("even"), std::string::npos);
  options = {};
  options.preset = "warp";
  EXPECT_NE(CheckVideoOptions(options).find("presets"), std::string::npos);
  options = {};
  options.crf = 52;
  EXPECT_NE(CheckVideoOptions(options).find("crf"), std::string::npos);
}

TEST(VideoLayoutTest, NamesRoundTrip) {
  for (VideoLayout layout : {VideoLayout::kRobot, VideoLayout::kTopView, VideoLayout::kPlots, VideoLayout::kComposite}) {
    EXPECT_EQ(VideoLayoutFromString(ToString(layout)), layout);
  }
  EXPECT_FALSE(VideoLayoutFromString("sideways"));
}

// What a shell command printed on stdout.
std::string Capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  pclose(pipe);
  return out;
}

// ffprobe's key=value lines of the first video stream and the container.
std::map<std::string, std::string> Probe(const std::filesystem::path& file) {
  const std::string out = Capture(fmt::format(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,pix_fmt,nb_read_frames,r_frame_rate:format=duration -of default=nw=1 '{}'",
      file.string()));
  std::map<std::string, std::string> values;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) values[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return values;
}

struct Sample {
  Trial trial;
  ZmpAnalysis analysis;
};

const Sample& Walk() {
  static const Sample sample = [] {
    CollectingSink sink;
    std::optional<ImportedTrial> imported = ImportTrial(testing::Samples("trials/walk4-stabilized"), {}, sink);
    if (!imported) throw std::runtime_error("cannot import walk4-stabilized");
    std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, "walk4-stabilized");
    if (!analysis) throw std::runtime_error("cannot analyse walk4-stabilized");
    return Sample{std::move(imported->trial), std::move(*analysis)};
  }();
  return sample;
}

VideoOptions SmallTopView() {
  VideoOptions options;
  options.layout = VideoLayout::kTopView;
  options.width = 320;
  options.height = 180;
  options.fps_num = 10;
  options.t_begin = 1.0;
  options.t_end = 2.0;
  options.crf = 0;  // lossless in YUV: what is left of a difference is the colour conversion
  return options;
}

// The walk's frame renderer and schedule for `options`; either is empty with `error` set.
struct PreparedVideo {
  std::unique_ptr<VideoFrameRenderer> renderer;
  std::optional<FrameSchedule> schedule;
};
PreparedVideo PrepareWalkVideo(const VideoOptions& options, CollectingSink& sink, std::string& error) {
  const Sample& walk = Walk();
  PreparedVideo video{VideoFrameRenderer::Create(walk.trial, walk.analysis, options, sink, "walk"), std::nullopt};
  if (!video.renderer) {
    error = sink.diagnostics().empty() ? "no renderer" : Format(sink.diagnostics().front());
    return video;
  }
  video.schedule = ScheduleFrames(walk.analysis.t.front(), walk.analysis.t.back(), options, error);
  return video;
}

TEST(WriteVideoTest, FfprobeReadsTheScheduledFramesAndDuration) {
  const VideoOptions options = SmallTopView();
  CollectingSink sink;
  std::string error;
  auto [renderer, schedule] = PrepareWalkVideo(options, sink, error);
  ASSERT_NE(renderer, nullptr) << error;
  ASSERT_TRUE(schedule) << error;
  ASSERT_EQ(schedule->count, 11);
  const std::filesystem::path out = std::filesystem::path(testing::FreshTempDir("video_probe")) / "top.mp4";
  std::int64_t last_progress = 0;
  const std::optional<VideoReport> report = WriteVideo(*renderer, *schedule, options, out, sink,
                                                       [&](std::int64_t done, std::int64_t total) {
                                                         EXPECT_EQ(total, 11);
                                                         EXPECT_EQ(done, last_progress + 1);
                                                         last_progress = done;
                                                       });
  ASSERT_TRUE(report) << (sink.diagnostics().empty() ? "" : Format(sink.diagnostics().front()));
  EXPECT_EQ(report->frames, 11);
  EXPECT_EQ(last_progress, 11);

  const std::map<std::string, std::string> probe = Probe(out);
  EXPECT_EQ(probe.at("codec_name"), "h264");
  EXPECT_EQ(probe.at("width"), "320");
  EXPECT_EQ(probe.at("height"), "180");
  EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(probe.at("r_frame_rate"), "10/1");
  EXPECT_EQ(probe.at("nb_read_frames"), "11");
  EXPECT_NEAR(std::stod(probe.at("duration")), 1.1, 1e-3);
}

// Frame k of the file, decoded by ffmpeg (BT.709, limited range, as the stream is tagged).
std::optional<Image> DecodeFrame(const std::filesystem::path& video, int k, const std::filesystem::path& png) {
  const std::string command = fmt::format(
      "ffmpeg -v error -y -i '{}' -vf \"select=eq(n\\,{}),scale=in_color_matrix=bt709:in_range=tv\" "
      "-frames:v 1 -pix_fmt rgb24 '{}'",
      video.string(), k, png.string());
  if (std::system(command.c_str()) != 0) return std::nullopt;
  return ReadPng(png);
}

TEST(WriteVideoTest, AFrameEqualsTheSceneDrawnAtItsInstant) {
  const VideoOptions options = SmallTopView();
  CollectingSink sink;
  std::string error;
  auto [renderer, schedule] = PrepareWalkVideo(options, sink, error);
  ASSERT_NE(renderer, nullptr) << error;
  ASSERT_TRUE(schedule) << error;
  const std::string dir = testing::FreshTempDir("video_frame");
  const std::filesystem::path out = std::filesystem::path(dir) / "top.mp4";
  ASSERT_TRUE(WriteVideo(*renderer, *schedule, options, out, sink));

  const int k = 7;  // trial time 1.7 s
  const std::optional<Image> decoded = DecodeFrame(out, k, std::filesystem::path(dir) / "frame7.png");
  ASSERT_TRUE(decoded);
  ASSERT_TRUE(renderer->Draw(schedule->TimeOf(k), error)) << error;
  const Image at_k = renderer->ToImage();
  ASSERT_TRUE(renderer->Draw(schedule->TimeOf(k) + 0.05, error)) << error;  // half a frame later
  const Image later = renderer->ToImage();
  const double same = Psnr(*decoded, at_k);
  const double off = Psnr(*decoded, later);
  // 4:2:0 chroma and 8-bit YUV cost a few dB on thin coloured lines (41.3 dB measured); a frame of
  // another instant differs where the traces and markers moved (35.2 dB 50 ms later).
  EXPECT_GT(same, 38.0) << "PSNR against the scene at its instant";
  EXPECT_GT(same, off + 3.0) << "the frame should match its own instant better than 50 ms later (" << off << " dB)";
}

TEST(WriteVideoTest, AnUnwritablePathIsAnErrorAndLeavesNoFile) {
  const VideoOptions options = SmallTopView();
  CollectingSink sink;
  std::string error;
  auto [renderer, schedule] = PrepareWalkVideo(options, sink, error);
  ASSERT_NE(renderer, nullptr) << error;
  ASSERT_TRUE(schedule) << error;
  const std::filesystem::path out = std::filesystem::path(testing::FreshTempDir("video_unwritable")) / "no" / "a.mp4";
  EXPECT_FALSE(WriteVideo(*renderer, *schedule, options, out, sink));
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_EQ(sink.diagnostics()[0].path, out.string());
  EXPECT_NE(sink.diagnostics()[0].message.find("cannot write the video"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// The command line end to end.
TEST(VideoCliTest, WritesTheVideoAndSaysWhatItWrote) {
  const std::string out = testing::FreshTempDir("video_cli") + "/plots.mp4";
  const testing::CliRun run = testing::RunCli(fmt::format(
      "video {} --out {} --layout plots --size 320x240 --fps 15 --window 0 1 --speed 0.5 --quiet",
      testing::Samples("trials/walk4-stabilized").string(), out));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("31 frames"), std::string::npos) << run.out;  // 1 s at half speed, 15 fps: 2 s of video
  const std::map<std::string, std::string> probe = Probe(out);
  EXPECT_EQ(probe.at("nb_read_frames"), "31");
  EXPECT_NEAR(std::stod(probe.at("duration")), 31.0 / 15.0, 1e-3);
  EXPECT_EQ(run.err.find("libx264"), std::string::npos) << "FFmpeg's log must not reach the user: " << run.err;
}

TEST(VideoCliTest, BadOptionsAreUsageErrorsAndBadSpansAreInputErrors) {
  const std::string trial = testing::Samples("trials/walk4-stabilized").string();
  const std::string dir = testing::FreshTempDir("video_cli_errors");
  testing::CliRun run = testing::RunCli(fmt::format("video {} --out {}/a.mp4 --layout sideways", trial, dir));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("not a layout"), std::string::npos) << run.err;
  run = testing::RunCli(fmt::format("video {} --out {}/a.mp4 --size 321x240", trial, dir));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("even"), std::string::npos) << run.err;
  run = testing::RunCli(fmt::format("video {} --out {}/a.mp4 --fps 0", trial, dir));
  EXPECT_EQ(run.exit_code, 2);
  run = testing::RunCli(fmt::format("video {} --out {}/a.mp4 --layout top --window 50 60", trial, dir));
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_NE(run.err.find("within the trial"), std::string::npos) << run.err;
  run = testing::RunCli(fmt::format("video {} --out {}/missing/a.mp4 --layout top --window 0 0.2", trial, dir));
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_NE(run.err.find("cannot write the video"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.mp4"));
}

TEST(VideoCliTest, ProgressWithAnEtaGoesToATerminalOnly) {
  if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "no `script` (util-linux) to make a terminal";
  const std::string dir = testing::FreshTempDir("video_cli_progress");
  const std::string video =
      fmt::format("{} video {} --out {}/a.mp4 --layout top --size 320x180 --window 0 1", testing::CliPath().string(),
                  testing::WalkTrial().string(), dir);
  // `script` runs the command on a pseudo-terminal and copies what it wrote there (stdout and stderr).
  const std::string on_terminal = Capture(fmt::format("script -qec \"{}\" /dev/null", video));
  EXPECT_NE(on_terminal.find("frame 31/31"), std::string::npos) << on_terminal;
  EXPECT_NE(on_terminal.find("ETA"), std::string::npos) << on_terminal;
  const testing::CliRun piped = testing::RunCli(
      fmt::format("video {} --out {}/b.mp4 --layout top --size 320x180 --window 0 1", testing::WalkTrial().string(), dir));
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err.find("ETA"), std::string::npos) << "stderr is a file here: no progress line\n" << piped.err;
}

TEST(VideoCliTest, ATrialWithoutFootSensorsGetsItsVideoWithoutThem) {
  const std::string dir = testing::FreshTempDir("video_cli_no_sensors");
  const std::string trial = testing::DeriveWalkTrial(dir, testing::WalkTrial() / "trial.csv", {"foot_force", "foot_moment"});
  for (const char* layout : {"top", "plots", "composite"}) {
    const std::string out = fmt::format("{}/{}.mp4", dir, layout);
    const testing::CliRun run = testing::RunCli(
        fmt::format("video {} --out {} --layout {} --size 320x180 --window 1 1.5 --quiet", trial, out, layout));
    ASSERT_EQ(run.exit_code, 0) << layout << ": " << run.err;
    EXPECT_EQ(Probe(out).at("nb_read_frames"), "16") << layout;
  }
}

TEST(VideoCliTest, TrialsOfNoOrOneSampleAreBadInput) {
  for (const std::size_t samples : {std::size_t{0}, std::size_t{1}}) {
    const std::string dir = testing::FreshTempDir(fmt::format("video_cli_{}_samples", samples));
    const std::string trial = testing::DeriveWalkTrial(dir, testing::CutWalkCsv(dir, samples), {});
    const testing::CliRun run = testing::RunCli(fmt::format("video {} --out {}/a.mp4 --quiet", trial, dir));
    EXPECT_EQ(run.exit_code, 3) << samples << ": " << run.err;
    EXPECT_NE(run.err.find("sample"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/a.mp4"));
  }
}

TEST(VideoCliTest, TheRobotLayoutNeedsACameraPresetItKnows) {
  const testing::CliRun run = testing::RunCli(fmt::format("video {} --out {}/a.mp4 --camera sideways",
                                                          testing::WalkTrial().string(),
                                                          testing::FreshTempDir("video_cli_camera")));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("camera preset"), std::string::npos) << run.err;
}

TEST(WriteVideoTest, TheCompositeShowsTheRobotWhereTheSceneSaysAndEqualsItsFrame) {
  VideoOptions options = SmallTopView();
  options.layout = VideoLayout::kComposite;
  options.width = 640;
  options.height = 360;
  CollectingSink sink;
  std::string error;
  auto [renderer, schedule] = PrepareWalkVideo(options, sink, error);
  ASSERT_NE(renderer, nullptr) << error;
  ASSERT_TRUE(schedule) << error;
  const std::string dir = testing::FreshTempDir("video_composite");
  const std::filesystem::path out = std::filesystem::path(dir) / "composite.mp4";
  ASSERT_TRUE(WriteVideo(*renderer, *schedule, options, out, sink));
  EXPECT_EQ(Probe(out).at("nb_read_frames"), "11");
  const int k = 4;
  const std::optional<Image> decoded = DecodeFrame(out, k, std::filesystem::path(dir) / "frame4.png");
  ASSERT_TRUE(decoded);
  ASSERT_TRUE(renderer->Draw(schedule->TimeOf(k), error)) << error;
  const Image at_k = renderer->ToImage();
  EXPECT_GT(Psnr(*decoded, at_k), 35.0);
  // The robot's half is not the background: the 3-D view drew something there.
  std::size_t dark = 0;
  for (int y = at_k.height / 3; y < at_k.height; ++y) {  // below the instant's label
    for (int x = 0; x < at_k.width / 2; ++x) {
      const std::uint8_t* p = &at_k.rgba[4 * (static_cast<std::size_t>(y) * at_k.width + x)];
      if (p[0] < 120 && p[1] < 120 && p[2] < 160) ++dark;
    }
  }
  EXPECT_GT(dark, 1000u) << "the robot (dark blue torso, grey legs, black feet) should cover the left half's middle";
}

}  // namespace
}  // namespace zmpkit::render
