// The report's building blocks with closed-form answers: HTML escaping, safe folder names, the
// FNV-1a hash against its published test vectors, shard partitions, quality gates, batch files
// (with the line of each error), the result's JSON round trip and the step curves' mean ± SD.

#include <cmath>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "zmpkit/reports/batch.h"
#include "zmpkit/reports/content_hash.h"
#include "zmpkit/reports/cross_figures.h"
#include "zmpkit/reports/gates.h"
#include "zmpkit/reports/html.h"
#include "zmpkit/reports/shard.h"
#include "zmpkit/reports/trial_result.h"

namespace zmpkit::reports {
namespace {

TEST(ReportsEscapeHtml, ReplacesEveryMarkupCharacter) {
  EXPECT_EQ(EscapeHtml("<script>alert(1)</script>"), "&lt;script&gt;alert(1)&lt;/script&gt;");
  EXPECT_EQ(EscapeHtml("a & b \"c\" 'd'"), "a &amp; b &quot;c&quot; &#39;d&#39;");
  EXPECT_EQ(EscapeHtml("plain text, 1.5 mm"), "plain text, 1.5 mm");
  EXPECT_EQ(EscapeHtml("&amp;"), "&amp;amp;");  // escaping twice shows the first escape as text
}

TEST(ReportsSafeFileStem, KeepsOnlySafeCharactersAndTellsNamesApart) {
  const std::string stem = SafeFileStem("../../etc/passwd");
  EXPECT_EQ(stem.find('/'), std::string::npos);
  EXPECT_EQ(stem.find('.'), std::string::npos);
  EXPECT_EQ(stem.substr(0, 9), "etcpasswd");
  EXPECT_NE(SafeFileStem("a/b"), SafeFileStem("a_b"));
  EXPECT_NE(SafeFileStem("ab"), SafeFileStem("a/b"));
  EXPECT_EQ(SafeFileStem("trials/walk4"), SafeFileStem("trials/walk4"));
  EXPECT_EQ(SafeFileStem("<>").size(), 8u);  // nothing kept: the hash alone
  EXPECT_LE(SafeFileStem(std::string(200, 'x')).size(), 40u + 1 + 8);
}

TEST(ReportsContentHash, MatchesFnv1a64TestVectors) {
  const auto hex = [](std::string_view text) {
    ContentHash hash;
    hash.Add(text);
    return hash.Hex();
  };
  EXPECT_EQ(hex(""), "cbf29ce484222325");
  EXPECT_EQ(hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(hex("foobar"), "85944171f73967e8");
}

TEST(ReportsContentHash, FieldsAreDelimited) {
  ContentHash ab_c, a_bc;
  ab_c.AddField("ab");
  ab_c.AddField("c");
  a_bc.AddField("a");
  a_bc.AddField("bc");
  EXPECT_NE(ab_c.Hex(), a_bc.Hex());
}

TEST(ReportsContentHash, HashesFilesAsTheirBytes) {
  const std::string dir = testing::FreshTempDir("reports_hash");
  std::ofstream(dir + "/f.txt", std::ios::binary) << "foobar";
  EXPECT_EQ(HashFile(dir + "/f.txt").value_or(""), "85944171f73967e8");
  EXPECT_FALSE(HashFile(dir + "/missing.txt").has_value());
}

TEST(ReportsShard, ParsesIOfN) {
  std::string error;
  const std::optional<ShardSpec> shard = ParseShard("2/5", error);
  ASSERT_TRUE(shard.has_value()) << error;
  EXPECT_EQ(shard->index, 2u);
  EXPECT_EQ(shard->count, 5u);
  for (const char* bad : {"5/5", "1/0", "-1/3", "1", "a/b", "1/3x", "/3", "1/"}) {
    error.clear();
    EXPECT_FALSE(ParseShard(bad, error).has_value()) << bad;
    EXPECT_NE(error.find("--shard"), std::string::npos) << bad;
  }
}

TEST(ReportsShard, ShardsPartitionTheBatch) {
  for (std::size_t n : {1u, 2u, 3u, 7u}) {
    for (std::size_t trials : {0u, 1u, 5u, 50u}) {
      std::multiset<std::size_t> all;
      for (std::size_t i = 0; i < n; ++i) {
        const std::vector<std::size_t> positions = ShardPositions(trials, {i, n});
        for (std::size_t k = 0; k < positions.size(); ++k) {
          EXPECT_EQ(positions[k] % n, i);
          if (k > 0) {
            EXPECT_GT(positions[k], positions[k - 1]);
          }
        }
        all.insert(positions.begin(), positions.end());
      }
      ASSERT_EQ(all.size(), trials);  // each trial exactly once over the shards
      std::size_t expected = 0;
      for (std::size_t position : all) EXPECT_EQ(position, expected++);
    }
  }
}

TrialResult Analysed(double rms_x, double rms_y, double min_margin) {
  TrialResult r;
  r.ok = true;
  r.metrics.rms_x_m = rms_x;
  r.metrics.rms_y_m = rms_y;
  r.metrics.max_x_m = 2 * rms_x;
  r.metrics.max_y_m = 2 * rms_y;
  r.metrics.min_margin_m = min_margin;
  r.metrics.outside_time_s = 0.0;
  r.metrics.near_zero_force_time_s = 0.25;
  r.metrics.mass_ratio = 1.01;
  r.metrics.mass_ok = true;
  return r;
}

TEST(ReportsGates, PassAndFailAtTheirLimits) {
  QualityGates gates;
  gates.max_rms_error_m = 0.010;
  gates.min_margin_m = 0.005;
  gates.max_near_zero_force_time_s = 0.2;
  std::vector<GateResult> rows = EvaluateGates(gates, Analysed(0.010, 0.004, 0.005));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].gate, "max_rms_error_m");
  EXPECT_TRUE(rows[0].passed);                   // at the limit passes
  EXPECT_DOUBLE_EQ(rows[0].value, 0.010);        // the worse of x and y
  EXPECT_TRUE(rows[1].passed);                   // margin at the limit passes
  EXPECT_EQ(rows[2].gate, "max_near_zero_force_time_s");
  EXPECT_FALSE(rows[2].passed);                  // 0.25 s > 0.2 s
  rows = EvaluateGates(gates, Analysed(0.004, 0.0101, 0.0049));
  EXPECT_FALSE(rows[0].passed);
  EXPECT_FALSE(rows[1].passed);
}

TEST(ReportsGates, AnUndefinedMetricFailsAndAFailedTrialIsNotEvaluated) {
  QualityGates gates;
  gates.max_rms_error_m = 1.0;
  gates.mass_check = true;
  TrialResult r = Analysed(kNaN, 0.001, 0.01);
  r.metrics.mass_ok = false;
  const std::vector<GateResult> rows = EvaluateGates(gates, r);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].passed);
  EXPECT_FALSE(rows[1].passed);
  TrialResult failed;
  failed.ok = false;
  EXPECT_TRUE(EvaluateGates(gates, failed).empty());
  EXPECT_TRUE(EvaluateGates(QualityGates{}, Analysed(1, 1, -1)).empty());  // no gates, nothing checked
}

std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir + "/" + name, std::ios::binary) << text;
  return dir + "/" + name;
}

TEST(ReportsBatchFile, ReadsTrialsSettingsGatesAndPage) {
  const std::string dir = testing::FreshTempDir("reports_batch_ok");
  const std::string path = WriteFile(dir, "batch.yaml",
                                     "zmpkit_batch: 1\n"
                                     "trials:\n"
                                     "  - runs/a\n"
                                     "  - {path: /abs/b, name: 'trial <b>'}\n"
                                     "analysis:\n"
                                     "  contact_on_N: 40\n"
                                     "  lowpass: false\n"
                                     "gates:\n"
                                     "  max_rms_error_m: 0.02\n"
                                     "  mass_check: true\n"
                                     "page:\n"
                                     "  figure_dpi: 50\n");
  CollectingSink sink;
  std::optional<Batch> batch = ReadBatchFile(path, sink);
  ASSERT_TRUE(batch.has_value());
  ASSERT_EQ(batch->trials.size(), 2u);
  EXPECT_EQ(batch->trials[0].path, dir + "/runs/a");  // relative to the batch file
  EXPECT_EQ(batch->trials[1].path, "/abs/b");
  EXPECT_EQ(batch->trials[1].label, "trial <b>");
  EXPECT_DOUBLE_EQ(batch->analysis.contact.on_threshold_N, 40.0);
  EXPECT_FALSE(batch->analysis.derivatives.lowpass.enabled);
  EXPECT_DOUBLE_EQ(batch->gates.max_rms_error_m, 0.02);
  EXPECT_TRUE(batch->gates.mass_check);
  EXPECT_TRUE(std::isnan(batch->gates.min_margin_m));
  EXPECT_DOUBLE_EQ(batch->page.figure_dpi, 50.0);
  ASSERT_TRUE(AssignTrialIds(*batch, sink));
  EXPECT_NE(batch->trials[0].id, batch->trials[1].id);
}

TEST(ReportsBatchFile, ErrorsNameTheFileLineAndWhatWasExpected) {
  const std::string dir = testing::FreshTempDir("reports_batch_bad");
  struct Case {
    std::string text;
    int line;
    std::string says;
  } cases[] = {
      {"zmpkit_batch: 1\ntrials: [a]\ngates:\n  max_rms_err_m: 0.02\n", 4, "unknown gate 'max_rms_err_m'"},
      {"zmpkit_batch: 1\ntrials: [a]\ngates:\n  min_margin_m: wide\n", 4, "expected a finite number"},
      {"zmpkit_batch: 1\ntrials: [a]\nanalysis:\n  contact: 3\n", 4, "unknown setting 'contact'"},
      {"zmpkit_batch: 2\ntrials: [a]\n", 1, "zmpkit_batch: expected 1"},
      {"trials: [a]\n", 1, "missing 'zmpkit_batch: 1'"},
      {"zmpkit_batch: 1\ntrials: [a\n", 3, "not valid YAML"},
      {"zmpkit_batch: 1\ntrials: []\n", 0, "names no trials"},
      {"zmpkit_batch: 1\ntrials:\n  - {name: x}\n", 3, "without a path"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string path = WriteFile(dir, "batch" + std::to_string(k++) + ".yaml", c.text);
    CollectingSink sink;
    EXPECT_FALSE(ReadBatchFile(path, sink).has_value()) << c.text;
    ASSERT_TRUE(sink.has_errors()) << c.text;
    const Diagnostic& d = sink.diagnostics().front();
    EXPECT_EQ(d.path, path);
    if (c.line > 0) {
      EXPECT_EQ(d.line, c.line) << c.text << Format(d);
    }
    EXPECT_NE(d.message.find(c.says), std::string::npos) << Format(d);
  }
  CollectingSink sink;
  EXPECT_FALSE(ReadBatchFile(dir + "/none.yaml", sink).has_value());
  EXPECT_NE(Format(sink.diagnostics().at(0)).find("cannot read the batch file"), std::string::npos);
}

TEST(ReportsBatchFile, ATrialNamedTwiceIsAnError) {
  Batch batch = BatchOfPaths({"a/b", "c", "a/b"});
  CollectingSink sink;
  EXPECT_FALSE(AssignTrialIds(batch, sink));
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.diagnostics()[0].message.find("'a/b' is named twice"), std::string::npos);
}

TEST(ReportsBatchFile, TheSettingsFingerprintSeesEverySetting) {
  const AnalysisOptions base;
  const std::string fingerprint = SettingsFingerprint(base, PageOptions{});
  AnalysisOptions changed = base;
  changed.contact.off_threshold_N += 1e-9;
  EXPECT_NE(SettingsFingerprint(changed, PageOptions{}), fingerprint);
  changed = base;
  changed.sweep_thresholds_N.push_back(200);
  EXPECT_NE(SettingsFingerprint(changed, PageOptions{}), fingerprint);
  PageOptions page;
  page.figure_dpi = 81;
  EXPECT_NE(SettingsFingerprint(base, page), fingerprint);
  EXPECT_EQ(SettingsFingerprint(base, PageOptions{}), fingerprint);
}

TEST(ReportsTrialResultJson, RoundTripsToTheSameBytesWithNaNAsNull) {
  TrialResult r = Analysed(0.1 + 0.2, 1.0 / 3.0, kNaN);
  r.id = "walk-0123abcd";
  r.path = "/data/<walk>.yaml";
  r.name = "<script>alert(1)</script>";
  r.diagnostics = {"a: warning: b", "ünïcode ✓"};
  r.events = {{"lfsensor", "touchdown", 0.125}};
  r.intervals = {{"cop_exact:lfsensor", "near_zero_force", 0.5, 0.75, 3.5}};
  r.comparisons = {{"zmp_full", "zmp_actual", 1e-3, 2e-3, kNaN, 3e-3, 4e-3, -1e-4, 5e-17, 1234}};
  r.sanity = {{"vertical_force_balance", true, 1.0000000000000002, "detail"}};
  r.figures = {"fig3_reference_zmp.png"};
  r.step_curves.steps = 2;
  for (std::size_t c = 0; c < kStepCurves; ++c) {
    r.step_curves.sum[c].assign(kStepPoints, 0.1 * static_cast<double>(c));
    r.step_curves.sum_sq[c].assign(kStepPoints, kNaN);
    r.step_curves.count[c].assign(kStepPoints, 2.0);
  }
  r.inputs = {{"/data/x.csv", "0123456789abcdef"}};
  const std::string json = ResultToJson(r);
  EXPECT_NE(json.find("\"min_margin_m\": null"), std::string::npos);
  std::string error;
  const std::optional<TrialResult> back = ResultFromJson(json, error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(ResultToJson(*back), json);
  EXPECT_EQ(back->metrics.rms_x_m, 0.1 + 0.2);  // to the last bit
  EXPECT_EQ(back->sanity[0].value, 1.0000000000000002);
  EXPECT_TRUE(std::isnan(back->metrics.min_margin_m));
  EXPECT_EQ(back->name, r.name);
  EXPECT_FALSE(ResultFromJson("{\"format\": \"other\"}", error).has_value());
  EXPECT_FALSE(ResultFromJson("{\"format\": \"zmpkit_trial_result 1\"}", error).has_value());
  EXPECT_FALSE(ResultFromJson(json.substr(0, json.size() / 2), error).has_value());  // truncated
  EXPECT_FALSE(error.empty());
}

TEST(ReportsStepCurves, CombineIntoTheMeanAndPopulationSdOfAllSteps) {
  // Trial 1: two steps with values 1 and 3 at every point; trial 2: one step with 5. Mean 3, SD
  // sqrt(((1-3)² + 0 + (5-3)²) / 3) = sqrt(8/3).
  std::vector<TrialEntry> entries(3);
  const auto fill = [](TrialEntry& e, double sum, double sum_sq, double count) {
    e.result.ok = true;
    for (std::size_t c = 0; c < kStepCurves; ++c) {
      e.result.step_curves.sum[c].assign(kStepPoints, sum);
      e.result.step_curves.sum_sq[c].assign(kStepPoints, sum_sq);
      e.result.step_curves.count[c].assign(kStepPoints, count);
    }
  };
  fill(entries[0], 1 + 3, 1 + 9, 2);
  fill(entries[1], 5, 25, 1);
  fill(entries[2], 1000, 1e6, 1);
  entries[2].result.ok = false;  // a failed trial is left out
  const StepCurveStats stats = CombineStepCurves(entries, 1);
  ASSERT_EQ(stats.mean.size(), kStepPoints);
  for (std::size_t k = 0; k < kStepPoints; ++k) {
    EXPECT_DOUBLE_EQ(stats.mean[k], 3.0);
    EXPECT_NEAR(stats.sd[k], std::sqrt(8.0 / 3.0), 1e-12);
    EXPECT_EQ(stats.count[k], 3.0);
  }
  std::vector<TrialEntry> one(1);
  fill(one[0], 2, 4, 1);
  const StepCurveStats single = CombineStepCurves(one, 0);
  EXPECT_DOUBLE_EQ(single.mean[0], 2.0);
  EXPECT_TRUE(std::isnan(single.sd[0]));  // one step has no spread
}

}  // namespace
}  // namespace zmpkit::reports
