// A trial's job and the report assembled from the jobs' results: a sample trial analysed with its
// figures and result.json; not recomputed when nothing changed, recomputed when an input byte or a
// setting did; a corrupt trial keeping its row and page with the diagnostics; and shards merged
// giving the very bytes of one run.

#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"
#include "support/trial_variants.h"
#include "zmpkit/reports/report.h"
#include "zmpkit/reports/run_batch.h"
#include "zmpkit/reports/shard.h"
#include "zmpkit/reports/trial_job.h"

namespace zmpkit::reports {
namespace {

namespace fs = std::filesystem;

// A copy of walk4-stabilized's CSV with a manifest reading it, so a test may change its bytes.
std::string OwnWalkTrial(const std::string& dir) {
  fs::create_directories(dir);
  const fs::path csv = fs::path(dir) / "trial.csv";
  fs::copy_file(testing::WalkTrial() / "trial.csv", csv, fs::copy_options::overwrite_existing);
  testing::DeriveWalkTrial(dir, csv, {});
  return dir;
}

// A trial whose CSV is its header alone: the import fails.
std::string CorruptTrial(const std::string& dir) {
  fs::create_directories(dir);
  testing::DeriveWalkTrial(dir, testing::CutWalkCsv(dir, 0), {});
  return dir;
}

JobSettings CheapSettings() {
  JobSettings settings;
  settings.page.figure_dpi = 40.0;
  settings.version = "test";
  return settings;
}

std::map<std::string, std::string> FilesUnder(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), root).string()] = testing::ReadWholeFile(entry.path());
    }
  }
  return files;
}

TEST(ReportsTrialJob, AnalysesASampleTrialAndReusesItUntilAnInputOrSettingChanges) {
  const std::string root = testing::FreshTempDir("reports_job");
  Batch batch = BatchOfPaths({OwnWalkTrial(root + "/walk")});
  CollectingSink sink;
  ASSERT_TRUE(AssignTrialIds(batch, sink));
  const BatchTrial& trial = batch.trials[0];
  const fs::path out = root + "/report";
  JobSettings settings = CheapSettings();

  JobOutcome first = RunTrialJob(trial, settings, out);
  ASSERT_TRUE(first.result.ok) << first.result.error;
  EXPECT_FALSE(first.reused);
  EXPECT_EQ(first.result.name, "walk4-stabilized");  // the manifest's name
  EXPECT_EQ(first.result.metrics.steps, 4.0);        // the paper's 4-step walk
  EXPECT_GT(first.result.metrics.rms_x_m, 0.0);
  EXPECT_LT(first.result.metrics.rms_x_m, 0.05);
  EXPECT_TRUE(first.result.metrics.mass_ok);
  EXPECT_GE(first.result.step_curves.steps, 1u);
  EXPECT_GE(first.result.figures.size(), 5u);
  for (const std::string& figure : first.result.figures) EXPECT_TRUE(fs::exists(TrialFolder(out, trial.id) / figure));
  // The inputs: the manifest, the CSV and the robot model, each hashed.
  bool has_csv = false, has_model = false;
  for (const InputFile& input : first.result.inputs) {
    has_csv = has_csv || fs::path(input.path).filename() == "trial.csv";
    has_model = has_model || fs::path(input.path).filename() == "zmpbot.wrl";
    EXPECT_EQ(input.hash.size(), 16u) << input.path;
  }
  EXPECT_TRUE(has_csv);
  EXPECT_TRUE(has_model);

  const JobOutcome second = RunTrialJob(trial, settings, out);
  EXPECT_TRUE(second.reused);
  EXPECT_EQ(ResultToJson(second.result), ResultToJson(first.result));

  settings.analysis.contact.on_threshold_N += 1.0;  // a setting changed
  EXPECT_FALSE(RunTrialJob(trial, settings, out).reused);
  EXPECT_TRUE(RunTrialJob(trial, settings, out).reused);
  settings.version = "test2";  // zmpkit's version changed
  EXPECT_FALSE(RunTrialJob(trial, settings, out).reused);
  BatchTrial renamed = trial;
  renamed.label = "renamed in the batch";
  const JobOutcome relabelled = RunTrialJob(renamed, settings, out);
  EXPECT_FALSE(relabelled.reused);
  EXPECT_EQ(relabelled.result.name, "renamed in the batch");
  const JobOutcome unlabelled = RunTrialJob(trial, settings, out);
  EXPECT_FALSE(unlabelled.reused);
  EXPECT_EQ(unlabelled.result.name, "walk4-stabilized");

  {  // one byte of the CSV changed (a digit of the last row's time stamp)
    std::fstream csv(root + "/walk/trial.csv", std::ios::in | std::ios::out | std::ios::binary);
    csv.seekp(-3, std::ios::end);
    csv.put('7');
  }
  EXPECT_FALSE(RunTrialJob(trial, settings, out).reused);
  std::ofstream(root + "/walk/notes.txt") << "a new file in the trial's folder";
  EXPECT_FALSE(RunTrialJob(trial, settings, out).reused);
  settings.force = true;
  EXPECT_FALSE(RunTrialJob(trial, settings, out).reused);
}

TEST(ReportsTrialJob, ACorruptTrialGetsItsResultRowAndPageWithTheDiagnostics) {
  const std::string root = testing::FreshTempDir("reports_corrupt");
  Batch batch = BatchOfPaths({CorruptTrial(root + "/corrupt"), root + "/does-not-exist"});
  CollectingSink sink;
  ASSERT_TRUE(AssignTrialIds(batch, sink));
  const fs::path out = root + "/report";
  const std::vector<JobOutcome> outcomes = RunJobs(batch, {0, 1}, CheapSettings(), out, 2, nullptr);
  for (const JobOutcome& outcome : outcomes) {
    EXPECT_FALSE(outcome.result.ok);
    EXPECT_FALSE(outcome.result.error.empty());
    EXPECT_FALSE(outcome.result.diagnostics.empty());
    EXPECT_TRUE(outcome.saved);
  }
  EXPECT_NE(outcomes[0].result.error.find(root + "/corrupt"), std::string::npos) << outcomes[0].result.error;
  const std::optional<ReportSummary> summary = AssembleReport(batch, out, {}, sink);
  ASSERT_TRUE(summary.has_value());
  EXPECT_EQ(summary->trials, 2u);
  EXPECT_EQ(summary->failed, 2u);
  EXPECT_EQ(summary->missing, 0u);
  const std::string index = testing::ReadWholeFile(out / "index.html");
  const std::string page = testing::ReadWholeFile(TrialFolder(out, batch.trials[0].id) / "index.html");
  EXPECT_NE(index.find("<tr class=\"failed\">"), std::string::npos);
  EXPECT_NE(index.find("trials/" + batch.trials[0].id + "/index.html"), std::string::npos);
  EXPECT_NE(page.find("id=\"error\""), std::string::npos);
  EXPECT_NE(page.find("id=\"diagnostics\""), std::string::npos);
  const std::string csv = testing::ReadWholeFile(out / "metrics.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + both trials
}

TEST(ReportsAssembly, ShardsMergedGiveTheSameBytesAsOneRun) {
  const std::string root = testing::FreshTempDir("reports_shards");
  std::vector<std::string> paths;
  for (const char* sample : {"walk4-stabilized", "walk4-open", "sway"}) {
    paths.push_back(testing::Samples(std::string("trials/") + sample).string());
  }
  paths.push_back(CorruptTrial(root + "/corrupt"));
  Batch batch = BatchOfPaths(paths);
  batch.gates.max_rms_error_m = 0.01;
  CollectingSink sink;
  ASSERT_TRUE(AssignTrialIds(batch, sink));
  const JobSettings settings = CheapSettings();
  std::vector<std::size_t> all(paths.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;

  const fs::path single = root + "/single";
  RunJobs(batch, all, settings, single, 2, nullptr);
  const std::optional<ReportSummary> one = AssembleReport(batch, single, {}, sink);
  ASSERT_TRUE(one.has_value());
  EXPECT_EQ(one->failed, 1u);

  std::vector<fs::path> shard_dirs;
  for (std::size_t i = 0; i < 3; ++i) {
    shard_dirs.push_back(root + "/shard" + std::to_string(i));
    RunJobs(batch, ShardPositions(paths.size(), {i, 3}), settings, shard_dirs.back(), 1, nullptr);
  }
  const fs::path merged = root + "/merged";
  const std::optional<ReportSummary> many = AssembleReport(batch, merged, shard_dirs, sink);
  ASSERT_TRUE(many.has_value());
  EXPECT_EQ(many->failed, one->failed);
  EXPECT_EQ(many->gate_failed, one->gate_failed);

  const std::map<std::string, std::string> a = FilesUnder(single), b = FilesUnder(merged);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [file, bytes] : a) {
    ASSERT_TRUE(b.count(file)) << file << " is missing from the merged report";
    EXPECT_TRUE(b.at(file) == bytes) << file << " differs";
  }
  EXPECT_TRUE(a.count("index.html") && a.count("cross.html") && a.count("metrics.csv") && a.count("metrics.json"));

  // A shard that did not run: its trials get rows saying so, never silently dropped.
  const fs::path partial = root + "/partial";
  const std::optional<ReportSummary> some = AssembleReport(batch, partial, {shard_dirs[0]}, sink);
  ASSERT_TRUE(some.has_value());
  EXPECT_EQ(some->trials, paths.size());
  EXPECT_EQ(some->missing, paths.size() - ShardPositions(paths.size(), {0, 3}).size());
  EXPECT_NE(testing::ReadWholeFile(partial / "index.html").find("no run or shard processed this trial"), std::string::npos);
}

}  // namespace
}  // namespace zmpkit::reports
