// End-to-end tests of `zmpkit figures` as a user runs it: the whole set written, and bad input (an
// output that cannot be written, a trial without foot sensors, trials too short to draw) giving a
// clear message and its documented exit code (docs/user-guide.md), never a crash.
//
// The odd trials are derived from samples/trials/walk4-stabilized in the test's own temporary
// folder: its manifest with the paths made absolute, less the foot wrench channels, or pointing at
// a copy of its CSV cut to the header (no samples) or to one sample.

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/trial_variants.h"
#include "support/test_paths.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::RunCli;

const std::vector<std::string> kAllFigures = {"fig3_reference_zmp", "fig4_pseudo_zmp", "fig6_actual_zmp",
                                              "fig7_reference_vs_actual", "top_view", "stability_margin",
                                              "foot_forces", "zmp_error"};
const std::vector<std::string> kSensorFigures = {"fig6_actual_zmp", "fig7_reference_vs_actual", "stability_margin",
                                                 "foot_forces", "zmp_error"};
const std::vector<std::string> kSensorFreeFigures = {"fig3_reference_zmp", "fig4_pseudo_zmp", "top_view"};

std::string TempDir(const std::string& name) { return testing::FreshTempDir("figures_cli_" + name); }

fs::path Walk() { return testing::Samples("trials/walk4-stabilized"); }

std::string Read(const fs::path& path) { return testing::ReadWholeFile(path); }
std::vector<std::string> Lines(const std::string& text) { return testing::SplitLines(text); }

std::string DeriveTrial(const std::string& dir, const fs::path& csv, const std::vector<std::string>& drop_roles) {
  return testing::DeriveWalkTrial(dir, csv, drop_roles);
}
fs::path CutCsv(const std::string& dir, std::size_t samples) { return testing::CutWalkCsv(dir, samples); }

bool NoCrash(const CliRun& run) { return run.exit_code >= 0 && run.exit_code != 70; }

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(FiguresCli, WritesTheWholeSetInEveryFormatWithItsCsv) {
  const std::string out = TempDir("walk") + "/figs";
  const CliRun run = RunCli("figures " + Walk().string() + " --out " + out + " --dpi 60");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err.find("skipped"), std::string::npos) << run.err;
  for (const std::string& name : kAllFigures) {
    for (const char* extension : {".png", ".pdf", ".svg", ".csv"}) {
      const fs::path file = fs::path(out) / (name + extension);
      EXPECT_TRUE(fs::exists(file) && fs::file_size(file) > 0) << file;
    }
    EXPECT_TRUE(Contains(run.out, (fs::path(out) / name).string())) << run.out;
  }
}

TEST(FiguresCli, AFileWhereTheOutputFolderShouldBeIsAnOutputError) {
  const std::string dir = TempDir("file_in_the_way");
  const std::string file = dir + "/file";
  std::ofstream(file) << "x";
  for (const std::string& out : {file, file + "/sub"}) {
    const CliRun run = RunCli("figures " + Walk().string() + " --out " + out);
    ASSERT_TRUE(NoCrash(run)) << run.err;
    EXPECT_EQ(run.exit_code, 4) << run.err;
    EXPECT_TRUE(Contains(run.err, out + ": error: cannot make the output folder")) << run.err;
  }
  EXPECT_EQ(Read(file), "x");  // left as it was
}

TEST(FiguresCli, AFolderWhereAFigureShouldBeStopsWithAnOutputError) {
  // Root may write anywhere; a folder in a file's place stops anyone.
  const std::string out = TempDir("folder_in_the_way");
  const fs::path blocked = fs::path(out) / "fig4_pseudo_zmp.pdf";
  fs::create_directories(blocked);
  const CliRun run = RunCli("figures " + Walk().string() + " --out " + out);
  ASSERT_TRUE(NoCrash(run)) << run.err;
  EXPECT_EQ(run.exit_code, 4) << run.err;
  EXPECT_TRUE(Contains(run.err, blocked.string() + ": error: cannot write pdf figure")) << run.err;
  // One error, not one per file: it stops at the first file it cannot write. The rest is notes (the
  // sample trial's logged link positions, checked, and the massive links it does not log).
  std::size_t errors = 0;
  for (const std::string& line : Lines(run.err)) {
    if (Contains(line, ": error: ")) {
      ++errors;
    } else {
      EXPECT_TRUE(Contains(line, ": note: ")) << line;
    }
  }
  EXPECT_EQ(errors, 2u) << run.err;
  EXPECT_TRUE(Contains(run.err, "zmpkit figures: error: stopped at " + blocked.string())) << run.err;
  EXPECT_FALSE(fs::exists(fs::path(out) / "top_view.png"));  // nothing after it
  EXPECT_TRUE(fs::exists(fs::path(out) / "fig3_reference_zmp.png"));  // what came before stays
}

TEST(FiguresCli, AReadOnlyOutputFolderIsAnOutputError) {
  const std::string out = TempDir("read_only") + "/figs";
  fs::create_directories(out);
  ASSERT_EQ(::chmod(out.c_str(), 0555), 0);
  const bool root_writes = [&] {
    const std::string probe = out + "/probe";
    const bool written = static_cast<bool>(std::ofstream(probe) << "x");
    fs::remove(probe);
    return written;
  }();
  if (root_writes) {
    ::chmod(out.c_str(), 0755);
    GTEST_SKIP() << "this user (root?) writes into a read-only folder; "
                    "AFolderWhereAFigureShouldBeStopsWithAnOutputError covers the same path";
  }
  const CliRun run = RunCli("figures " + Walk().string() + " --out " + out);
  ::chmod(out.c_str(), 0755);
  ASSERT_TRUE(NoCrash(run)) << run.err;
  EXPECT_EQ(run.exit_code, 4) << run.err;
  EXPECT_TRUE(Contains(run.err, out + "/fig3_reference_zmp.png: error: cannot write png figure: Permission denied"))
      << run.err;
  EXPECT_EQ(Lines(run.err).size(), 2u) << run.err;
}

TEST(FiguresCli, ATrialWithoutFootSensorsDrawsWhatNeedsNoneAndSaysWhatItSkipped) {
  const std::string dir = TempDir("no_sensors");
  const std::string trial = DeriveTrial(dir, Walk() / "trial.csv", {"foot_force", "foot_moment"});
  const std::string out = dir + "/figs";
  const CliRun run = RunCli("figures " + trial + " --out " + out + " --dpi 60 --formats png,svg");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const std::string& name : kSensorFigures) {
    EXPECT_TRUE(Contains(run.err, trial + ": note: skipped " + name + ": the trial has no foot force sensors"))
        << name << "\n" << run.err;
    EXPECT_FALSE(fs::exists(fs::path(out) / (name + ".png"))) << name;
    EXPECT_FALSE(fs::exists(fs::path(out) / (name + ".csv"))) << name;
  }
  for (const std::string& name : kSensorFreeFigures) {
    for (const char* extension : {".png", ".svg", ".csv"}) {
      EXPECT_TRUE(fs::exists(fs::path(out) / (name + extension))) << name << extension;
    }
    EXPECT_FALSE(fs::exists(fs::path(out) / (name + ".pdf"))) << "--formats png,svg";
  }
  // The top view is drawn without what needs the sensors: its CSV has the full ZMP, not the actual.
  const std::string top_view_header = Lines(Read(fs::path(out) / "top_view.csv")).front();
  EXPECT_TRUE(Contains(top_view_header, "zmp_full.x [m]")) << top_view_header;
  EXPECT_FALSE(Contains(top_view_header, "zmp_actual")) << top_view_header;
}

TEST(FiguresCli, ATrialWithoutSamplesIsBadInput) {
  const std::string dir = TempDir("no_samples");
  const std::string trial = DeriveTrial(dir, CutCsv(dir, 0), {});
  const std::string out = dir + "/figs";
  const CliRun run = RunCli("figures " + trial + " --out " + out);
  ASSERT_TRUE(NoCrash(run)) << run.err;
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_TRUE(Contains(run.err, "error:")) << run.err;
  EXPECT_TRUE(Contains(run.err, "sample")) << run.err;  // says what is wrong: no samples
  EXPECT_FALSE(fs::exists(out));
}

TEST(FiguresCli, ATrialOfOneSampleIsBadInput) {
  const std::string dir = TempDir("one_sample");
  const std::string trial = DeriveTrial(dir, CutCsv(dir, 1), {});
  const std::string out = dir + "/figs";
  const CliRun run = RunCli("figures " + trial + " --out " + out);
  ASSERT_TRUE(NoCrash(run)) << run.err;
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_TRUE(Contains(run.err, "error:")) << run.err;
  EXPECT_TRUE(Contains(run.err, "sample")) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(FiguresCli, AWindowWithNothingToDrawIsAUsageError) {
  const std::string out = TempDir("empty_window") + "/figs";
  const CliRun run = RunCli("figures " + Walk().string() + " --out " + out + " --window 100 200");
  ASSERT_TRUE(NoCrash(run)) << run.err;
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(Contains(run.err, "zmpkit figures: error: nothing to draw")) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace zmpkit
