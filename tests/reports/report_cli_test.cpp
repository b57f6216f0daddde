// `zmpkit report` end to end over a campaign of 50 trials made in the test's temporary folder: the
// four sample trials, 44 cuts of walk4-stabilized (each a different length, so the metrics differ),
// walk4-stabilized under the manifest name `<script>alert(1)</script>`, and one corrupt trial (a
// CSV that is its header alone). Checks the exit codes, the rows and links, the escaping, the
// incremental re-run, the gates, shards merged against one run, and the site in headless Chromium
// (tests/reports/browser_check.py; skipped with a message when Chromium is not installed).

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"
#include "support/trial_variants.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::RunCli;

constexpr const char* kScriptName = "<script>alert(1)</script>";
constexpr std::size_t kCuts = 44;

std::string Read(const fs::path& path) { return testing::ReadWholeFile(path); }
bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
  return n;
}

// walk4-stabilized's manifest in `dir`, reading `csv`, with its name replaced by `name`.
void NamedTrial(const fs::path& dir, const fs::path& csv, const std::string& name) {
  fs::create_directories(dir);
  testing::DeriveWalkTrial(dir.string(), csv, {});
  std::ostringstream out;
  for (const std::string& line : testing::SplitLines(Read(dir / "trial.yaml"))) {
    out << (line.rfind("name: ", 0) == 0 ? "name: '" + name + "'" : line) << "\n";
  }
  std::ofstream(dir / "trial.yaml") << out.str();
}

std::string BatchFile(const fs::path& path, const std::vector<std::string>& trials, const std::string& gates) {
  std::ostringstream out;
  out << "zmpkit_batch: 1\npage:\n  figure_dpi: 40\ntrials:\n";
  for (const std::string& trial : trials) out << "  - '" << trial << "'\n";
  out << gates;
  std::ofstream(path) << out.str();
  return path.string();
}

std::map<std::string, std::string> FilesUnder(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = Read(entry.path());
  }
  return files;
}

class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in a process of its own, maybe at once: each process its own campaign.
    root_ = testing::FreshTempDir("report_cli_" + std::to_string(getpid()));
    for (const char* sample : {"walk4-stabilized", "walk4-open", "sway", "walk8-push"}) {
      trials_.push_back(testing::Samples(std::string("trials/") + sample).string());
    }
    for (std::size_t k = 0; k < kCuts; ++k) {
      const fs::path dir = fs::path(root_) / fmt("cut", k);
      fs::create_directories(dir);
      NamedTrial(dir, testing::CutWalkCsv(dir.string(), 150 + 9 * k), fmt("walk4-cut-", 150 + 9 * k));
      trials_.push_back(dir.string());
    }
    const fs::path script = fs::path(root_) / "script-named";
    NamedTrial(script, testing::WalkTrial() / "trial.csv", kScriptName);
    trials_.push_back(script.string());
    const fs::path corrupt = fs::path(root_) / "corrupt";
    fs::create_directories(corrupt);
    NamedTrial(corrupt, testing::CutWalkCsv(corrupt.string(), 0), "corrupt-header-only");
    corrupt_ = corrupt.string();
    trials_.push_back(corrupt_);
    batch_ = BatchFile(fs::path(root_) / "batch.yaml", trials_, "");
    out_ = root_ + "/report";
    const auto start = std::chrono::steady_clock::now();
    run_ = RunCli("report --batch " + batch_ + " --out " + out_ + " -j 2");
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  static void TearDownTestSuite() {
    std::error_code error;
    fs::remove_all(root_, error);
  }

  static std::string fmt(const std::string& prefix, std::size_t n) { return prefix + std::to_string(n); }

  static inline std::string root_, batch_, out_, corrupt_;
  static inline std::vector<std::string> trials_;
  static inline CliRun run_;
  static inline double seconds_{0};
};

TEST_F(ReportCli, FiftyTrialsOneCorruptExitWithSomeTrialsFailed) {
  ASSERT_EQ(trials_.size(), 50u);
  EXPECT_EQ(run_.exit_code, 3) << run_.err;  // some trials failed, no gates
  EXPECT_TRUE(Contains(run_.err, "[50/50]")) << run_.err;
  EXPECT_TRUE(Contains(run_.err, "ETA")) << run_.err;
  EXPECT_EQ(Count(run_.err, " FAILED "), 1u) << run_.err;
  EXPECT_TRUE(Contains(run_.err, corrupt_)) << "the failure names the trial: " << run_.err;
  EXPECT_TRUE(Contains(run_.out, "50 trials, 1 failed")) << run_.out;
  std::cout << "50 trials at -j2: " << seconds_ << " s\n";
}

TEST_F(ReportCli, TheIndexHasARowPerTrialAndEveryLinkResolves) {
  const std::string index = Read(fs::path(out_) / "index.html");
  EXPECT_EQ(Count(index, "<tr") - 1, 50u);  // less the header row
  EXPECT_EQ(Count(index, "<tr class=\"failed\">"), 1u);
  const std::regex link("(?:href|src)=\"([^\"]+)\"");
  std::size_t links = 0;
  for (std::sregex_iterator it(index.begin(), index.end(), link), end; it != end; ++it, ++links) {
    EXPECT_TRUE(fs::exists(fs::path(out_) / (*it)[1].str())) << (*it)[1].str();
  }
  EXPECT_EQ(links, 50u + 3u);  // the trials, cross.html, metrics.csv, metrics.json
  for (const fs::directory_entry& trial : fs::directory_iterator(fs::path(out_) / "trials")) {
    const std::string page = Read(trial.path() / "index.html");
    for (std::sregex_iterator it(page.begin(), page.end(), link), end; it != end; ++it) {
      EXPECT_TRUE(fs::exists(trial.path() / (*it)[1].str())) << trial.path() << ": " << (*it)[1].str();
    }
  }
  EXPECT_TRUE(Contains(Read(fs::path(out_) / "cross.html"), "cross/cross_step_zmp.png"));
}

TEST_F(ReportCli, OutsideNamesAreEscaped) {
  const std::string index = Read(fs::path(out_) / "index.html");
  EXPECT_TRUE(Contains(index, "&lt;script&gt;alert(1)&lt;/script&gt;"));
  EXPECT_FALSE(Contains(index, kScriptName));
  EXPECT_EQ(Count(index, "<script>"), 1u);  // the sorter only
  for (const fs::directory_entry& trial : fs::directory_iterator(fs::path(out_) / "trials")) {
    EXPECT_FALSE(Contains(Read(trial.path() / "index.html"), "<script")) << trial.path();
  }
}

TEST_F(ReportCli, TheCorruptTrialHasItsRowAndAPageWithTheDiagnostics) {
  const std::string index = Read(fs::path(out_) / "index.html");
  const std::size_t row = index.find("<tr class=\"failed\">");
  ASSERT_NE(row, std::string::npos);
  const std::string failed_row = index.substr(row, index.find("</tr>", row) - row);
  EXPECT_TRUE(Contains(failed_row, "failed: ")) << failed_row;
  const std::smatch page = [&] {
    std::smatch m;
    std::regex_search(failed_row, m, std::regex("href=\"(trials/[^\"]+)\""));
    return m;
  }();
  ASSERT_FALSE(page.empty());
  const std::string text = Read(fs::path(out_) / page[1].str());
  EXPECT_TRUE(Contains(text, "id=\"error\""));
  EXPECT_TRUE(Contains(text, "id=\"diagnostics\""));
  EXPECT_TRUE(Contains(text, "error:"));
}

TEST_F(ReportCli, MetricsCsvAndJsonHoldEveryTrial) {
  const std::vector<std::string> csv = testing::SplitLines(Read(fs::path(out_) / "metrics.csv"));
  ASSERT_EQ(csv.size(), 51u);
  EXPECT_EQ(csv[0].substr(0, 25), "id,name,path,status,error");
  const nlohmann::json json = nlohmann::json::parse(Read(fs::path(out_) / "metrics.json"));
  ASSERT_EQ(json.at("trials").size(), 50u);
  EXPECT_EQ(json.at("trials_failed"), 1);
  std::size_t ok = 0;
  for (const nlohmann::json& trial : json.at("trials")) {
    if (!trial.at("ok").get<bool>()) {
      EXPECT_TRUE(trial.at("rms_x_m").is_null());  // undefined is null, never a zero
      continue;
    }
    ++ok;
    EXPECT_GT(trial.at("duration_s").get<double>(), 0.0);
    EXPECT_TRUE(fs::exists(fs::path(out_) / trial.at("page").get<std::string>()));
  }
  EXPECT_EQ(ok, 49u);
  // The shorter cuts have fewer steps: the rows are not copies of one another.
  std::set<double> durations;
  for (const nlohmann::json& trial : json.at("trials")) {
    if (trial.at("ok").get<bool>()) durations.insert(trial.at("duration_s").get<double>());
  }
  EXPECT_GE(durations.size(), 45u);
}

TEST_F(ReportCli, ARerunRecomputesNothingUnchangedAndGatesSetTheExitCode) {
  const std::string copy = root_ + "/rerun";
  fs::copy(out_, copy, fs::copy_options::recursive);
  const std::string index = Read(fs::path(copy) / "index.html");
  const CliRun again = RunCli("report --batch " + batch_ + " --out " + copy + " -j 2");
  EXPECT_EQ(again.exit_code, 3) << again.err;
  EXPECT_EQ(Count(again.err, " unchanged "), 49u) << again.err;
  EXPECT_EQ(Read(fs::path(copy) / "index.html"), index);

  // Gates change no result (nothing recomputed), only the verdict.
  std::vector<std::string> good(trials_.begin(), trials_.end() - 1);  // without the corrupt trial
  const std::string strict = BatchFile(fs::path(root_) / "strict.yaml", good, "gates:\n  max_rms_error_m: 0.0001\n");
  CliRun gated = RunCli("report --batch " + strict + " --out " + copy + " -j 2");
  EXPECT_EQ(gated.exit_code, 1) << gated.err;
  EXPECT_EQ(Count(gated.err, " unchanged "), 49u) << gated.err;
  EXPECT_TRUE(Contains(Read(fs::path(copy) / "index.html"), "failed: max_rms_error_m"));
  const std::string loose = BatchFile(fs::path(root_) / "loose.yaml", good, "gates:\n  max_rms_error_m: 1\n  mass_check: true\n");
  EXPECT_EQ(RunCli("report --batch " + loose + " --out " + copy).exit_code, 0);
  const std::string both = BatchFile(fs::path(root_) / "both.yaml", trials_, "gates:\n  max_rms_error_m: 0.0001\n");
  EXPECT_EQ(RunCli("report --batch " + both + " --out " + copy).exit_code, 6);
}

TEST_F(ReportCli, ShardsMergedEqualOneRunByteForByte) {
  // Six trials (the failing one among them), three shards each in its own folder, then --merge.
  const std::vector<std::string> six = {trials_[0], trials_[2], trials_[4], trials_[10], trials_[48], trials_[49]};
  const std::string batch = BatchFile(fs::path(root_) / "six.yaml", six, "gates:\n  min_margin_m: 0\n");
  const std::string single = root_ + "/six-single";
  const int single_code = RunCli("report --batch " + batch + " --out " + single + " -j 2").exit_code;
  EXPECT_EQ(single_code, 3);
  std::string from;
  for (int i = 0; i < 3; ++i) {
    const std::string dir = root_ + "/six-shard" + std::to_string(i);
    const CliRun shard = RunCli("report --batch " + batch + " --out " + dir + " --shard " + std::to_string(i) + "/3 -j 1");
    EXPECT_TRUE(shard.exit_code == 0 || shard.exit_code == 3) << shard.err;
    EXPECT_TRUE(Contains(shard.out, "assemble the report with --merge")) << shard.out;
    EXPECT_FALSE(fs::exists(fs::path(dir) / "index.html"));  // a shard writes results, not the site
    from += " --from " + dir;
  }
  const std::string merged = root_ + "/six-merged";
  const CliRun merge = RunCli("report --batch " + batch + " --out " + merged + " --merge" + from);
  EXPECT_EQ(merge.exit_code, single_code) << merge.err;
  const std::map<std::string, std::string> a = FilesUnder(single), b = FilesUnder(merged);
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [file, bytes] : a) {
    ASSERT_TRUE(b.count(file)) << file;
    EXPECT_TRUE(b.at(file) == bytes) << file << " differs";
  }
}

TEST_F(ReportCli, UsageAndBatchFileErrorsHaveTheirExitCodes) {
  EXPECT_EQ(RunCli("report --out " + root_ + "/x").exit_code, 2);  // no trials
  EXPECT_EQ(RunCli("report " + trials_[0] + " --batch " + batch_ + " --out " + root_ + "/x").exit_code, 2);
  const CliRun shard = RunCli("report " + trials_[0] + " --out " + root_ + "/x --shard 3/3");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_TRUE(Contains(shard.err, "--shard")) << shard.err;
  EXPECT_EQ(RunCli("report " + trials_[0] + " " + trials_[0] + " --out " + root_ + "/x").exit_code, 2);
  EXPECT_EQ(RunCli("report " + trials_[0] + " --out " + root_ + "/x --from " + root_).exit_code, 2);  // no --merge
  EXPECT_EQ(RunCli("report " + trials_[0] + " --out " + root_ + "/x -j 0").exit_code, 2);
  std::ofstream(root_ + "/bad.yaml") << "zmpkit_batch: 1\ntrials: [a]\ngates:\n  max_error: 1\n";
  const CliRun bad = RunCli("report --batch " + root_ + "/bad.yaml --out " + root_ + "/x");
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_TRUE(Contains(bad.err, root_ + "/bad.yaml:4:3: error: gates: unknown gate 'max_error'")) << bad.err;
}

TEST_F(ReportCli, TheSiteWorksInHeadlessChromium) {
  if (std::system("command -v chromium >/dev/null 2>&1 && command -v chromedriver >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "chromium and chromedriver are not installed (Debian packages chromium, chromium-driver; "
                    "scripts/setup.sh installs them)";
  }
  const std::string shots = ZMPKIT_REPORT_SCREENSHOT_DIR;
  const std::string log = root_ + "/browser.log";
  const int status = std::system(("python3 " ZMPKIT_BROWSER_CHECK " " + out_ + " " + shots + " > " + log + " 2>&1").c_str());
  const std::string output = Read(log);
  std::cout << output;
  ASSERT_TRUE(WIFEXITED(status)) << output;
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << output;  // the script says what is missing
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;
  EXPECT_TRUE(Contains(output, "index: 50 rows")) << output;
  EXPECT_TRUE(Contains(output, "checked 50 trial pages")) << output;
  EXPECT_TRUE(Contains(output, "script-named trial page shows its name as text")) << output;
  EXPECT_TRUE(fs::exists(fs::path(shots) / "index.png"));
}

}  // namespace
}  // namespace zmpkit
