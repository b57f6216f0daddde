// `zmpkit view` without a window: the headless frame (PNG, size, --time vs --sample), and the
// errors: a sample or time outside the trial, a bad size, no display.
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"
#include "support/trial_variants.h"
#include "zmpkit/render/image.h"

namespace zmpkit {
namespace {

using testing::RunCli;

std::string Walk() { return testing::WalkTrial().string(); }

TEST(ViewCli, HeadlessFrameIsAPngOfTheAskedSizeAndTimeMeansTheNearestSample) {
  const std::string dir = testing::FreshTempDir("view_cli_frame");
  const testing::CliRun by_sample = RunCli("view " + Walk() + " --sample 120 --out " + dir + "/s.png");
  ASSERT_EQ(by_sample.exit_code, 0) << by_sample.err;
  EXPECT_NE(by_sample.out.find("at sample 120 (t = "), std::string::npos) << by_sample.out;
  const std::optional<render::Image> s = render::ReadPng(dir + "/s.png");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->width, 1280);
  EXPECT_EQ(s->height, 720);

  // The sample's time, a little off: the same sample, the same pixels.
  const std::string out = by_sample.out;
  const double t = std::stod(out.substr(out.find("(t = ") + 5));
  const testing::CliRun by_time =
      RunCli("view " + Walk() + " --time " + std::to_string(t + 0.0004) + " --out " + dir + "/t.png");
  ASSERT_EQ(by_time.exit_code, 0) << by_time.err;
  EXPECT_NE(by_time.out.find("at sample 120 "), std::string::npos) << by_time.out;
  EXPECT_EQ(render::Psnr(*s, *render::ReadPng(dir + "/t.png")), std::numeric_limits<double>::infinity());

  const testing::CliRun other = RunCli("view " + Walk() + " --sample 121 --out " + dir + "/o.png");
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_LT(render::Psnr(*s, *render::ReadPng(dir + "/o.png")), 60.0);

  const testing::CliRun small = RunCli("view " + Walk() + " --size 800x450 --out " + dir + "/small.png");
  ASSERT_EQ(small.exit_code, 0) << small.err;
  const std::optional<render::Image> image = render::ReadPng(dir + "/small.png");
  ASSERT_TRUE(image);
  EXPECT_EQ(image->width, 800);
  EXPECT_EQ(image->height, 450);
}

TEST(ViewCli, UnknownSampleOrTimeIsAUsageErrorNamingTheTrialsRange) {
  const std::string dir = testing::FreshTempDir("view_cli_errors");
  const testing::CliRun sample = RunCli("view " + Walk() + " --sample 587 --out " + dir + "/f.png");
  EXPECT_EQ(sample.exit_code, 2);
  EXPECT_NE(sample.err.find("--sample 587: the trial's samples are 0 to 586"), std::string::npos) << sample.err;
  const testing::CliRun negative = RunCli("view " + Walk() + " --sample -1 --out " + dir + "/f.png");
  EXPECT_EQ(negative.exit_code, 2);
  const testing::CliRun time = RunCli("view " + Walk() + " --time 100 --out " + dir + "/f.png");
  EXPECT_EQ(time.exit_code, 2);
  EXPECT_NE(time.err.find("--time 100: outside the trial, which runs from"), std::string::npos) << time.err;
  const testing::CliRun text = RunCli("view " + Walk() + " --time soon --out " + dir + "/f.png");
  EXPECT_EQ(text.exit_code, 2);
  const testing::CliRun both = RunCli("view " + Walk() + " --time 1 --sample 3 --out " + dir + "/f.png");
  EXPECT_EQ(both.exit_code, 2);
  const testing::CliRun size = RunCli("view " + Walk() + " --size 641x360 --out " + dir + "/f.png");
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.err.find("even sides"), std::string::npos) << size.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/f.png"));
  const testing::CliRun unwritable = RunCli("view " + Walk() + " --out " + dir + "/no/such/dir/f.png");
  EXPECT_EQ(unwritable.exit_code, 4);
  const testing::CliRun missing = RunCli("view " + dir + "/no-such-trial --out " + dir + "/f.png");
  EXPECT_EQ(missing.exit_code, 3);
}

// DISPLAY set for the processes this test starts, restored afterwards.
class DisplayFor {
 public:
  explicit DisplayFor(const char* value) {
    if (const char* old = std::getenv("DISPLAY")) saved_ = old;
    if (value) setenv("DISPLAY", value, 1);
    else unsetenv("DISPLAY");
  }
  ~DisplayFor() {
    if (saved_) setenv("DISPLAY", saved_->c_str(), 1);
    else unsetenv("DISPLAY");
  }

 private:
  std::optional<std::string> saved_;
};

TEST(ViewCli, NoDisplayPointsToTheHeadlessMode) {
  {
    const DisplayFor none(nullptr);
    const testing::CliRun run = RunCli("view " + Walk() + " --sample 3");
    EXPECT_EQ(run.exit_code, 5);
    EXPECT_NE(run.err.find("DISPLAY is not set"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("--time T --out frame.png"), std::string::npos) << run.err;
  }
  {
    const DisplayFor bogus(":987654");
    const testing::CliRun run = RunCli("view " + Walk());
    EXPECT_EQ(run.exit_code, 5);
    EXPECT_NE(run.err.find("cannot open the X display ':987654'"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("--out frame.png"), std::string::npos) << run.err;
  }
  // The headless mode needs none.
  const DisplayFor none(nullptr);
  const std::string dir = testing::FreshTempDir("view_cli_headless");
  EXPECT_EQ(RunCli("view " + Walk() + " --out " + dir + "/f.png").exit_code, 0);
}

TEST(ViewCli, HelpListsTheKeysAndTheHeadlessMode) {
  const testing::CliRun help = RunCli("view --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* text : {"one sample forward / back", "ten samples forward / back", "next / previous contact event",
                           "next / previous flagged interval", "play / pause", "play faster / slower",
                           "go to a time", "save the current frame as PNG", "quit", "--out frame.png"}) {
    EXPECT_NE(help.out.find(text), std::string::npos) << text << "\n" << help.out;
  }
}

}  // namespace
}  // namespace zmpkit
