// `zmpkit report TRIAL... | --batch batch.yaml --out DIR [-j N] [--shard i/N] [--merge [--from DIR...]]`:
// many trials to a static HTML report (reports/, zmpkit_reports). This file only parses the
// options, prints progress with an ETA on stderr and maps the outcome to the exit codes.

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/reports/batch.h"
#include "zmpkit/reports/report.h"
#include "zmpkit/reports/run_batch.h"
#include "zmpkit/reports/shard.h"

namespace zmpkit::cli {
namespace {

namespace fs = std::filesystem;

struct ReportCommand {
  std::vector<std::string> trials;
  std::string batch, out, shard;
  unsigned jobs{0};
  bool merge{false}, force{false}, quiet{false};
  std::vector<std::string> from;
};

std::string Seconds(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 90.0) return fmt::format("{:.1f} s", s);
  return fmt::format("{}:{:02} min", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
}

int ExitCodeOf(std::size_t failed, std::size_t gate_failed) {
  if (failed > 0 && gate_failed > 0) return kTrialsAndGateFailed;
  if (failed > 0) return kBadInput;
  if (gate_failed > 0) return kQualityGateFailed;
  return kSuccess;
}

int RunReport(const ReportCommand& c) {
  if (c.trials.empty() == c.batch.empty()) {
    fmt::print(stderr, "zmpkit report: error: name the trials (TRIAL...) or a batch file (--batch), not both or neither\n");
    return kUsage;
  }
  if (!c.from.empty() && !c.merge) {
    fmt::print(stderr, "zmpkit report: error: --from goes with --merge\n");
    return kUsage;
  }
  if (c.merge && !c.shard.empty()) {
    fmt::print(stderr, "zmpkit report: error: --merge assembles every shard; it takes no --shard\n");
    return kUsage;
  }
  std::optional<reports::ShardSpec> shard;
  if (!c.shard.empty()) {
    std::string problem;
    shard = reports::ParseShard(c.shard, problem);
    if (!shard) {
      fmt::print(stderr, "zmpkit report: error: {}\n", problem);
      return kUsage;
    }
  }
  CollectingSink sink;
  std::optional<reports::Batch> batch;
  if (!c.batch.empty()) {
    batch = reports::ReadBatchFile(c.batch, sink);
  } else {
    batch = reports::BatchOfPaths(c.trials);
  }
  if (batch && !reports::AssignTrialIds(*batch, sink)) batch.reset();
  PrintDiagnostics(sink);
  if (!batch) return c.batch.empty() ? kUsage : kBadInput;

  const fs::path out = c.out;
  std::error_code error;
  fs::create_directories(out, error);
  if (error) {
    fmt::print(stderr, "{}: error: cannot make the report's folder: {}\n", c.out, error.message());
    return kOutputFailed;
  }

  if (!c.merge) {
    std::vector<std::size_t> positions;
    if (shard) {
      positions = reports::ShardPositions(batch->trials.size(), *shard);
    } else {
      for (std::size_t k = 0; k < batch->trials.size(); ++k) positions.push_back(k);
    }
    reports::JobSettings settings;
    settings.analysis = batch->analysis;
    settings.page = batch->page;
    settings.version = ZMPKIT_VERSION;
    settings.force = c.force;
    const unsigned threads = c.jobs > 0 ? c.jobs : std::max(1u, std::thread::hardware_concurrency());
    if (!c.quiet) {
      fmt::print(stderr, "zmpkit report: {} trials{} on {} threads\n", positions.size(),
                 shard ? fmt::format(" (shard {}/{} of {})", shard->index, shard->count, batch->trials.size()) : "",
                 threads);
    }
    std::size_t failed = 0;
    const auto progress = [&](const reports::Progress& p) {
      const reports::TrialResult& r = p.outcome->result;
      if (!r.ok) ++failed;
      if (c.quiet) return;
      fmt::print(stderr, "[{}/{}] {} {}  ({} elapsed, ETA {})\n", p.done, p.total, r.name,
                 !r.ok ? "FAILED" : (p.outcome->reused ? "unchanged" : "ok"), Seconds(p.elapsed_s), Seconds(p.eta_s));
      if (!r.ok) fmt::print(stderr, "    {}\n", r.error);
    };
    const std::vector<reports::JobOutcome> outcomes =
        reports::RunJobs(*batch, positions, settings, out, threads, progress);
    bool saved = true;
    for (const reports::JobOutcome& outcome : outcomes) {
      if (outcome.saved) continue;
      saved = false;
      for (const std::string& line : outcome.result.diagnostics) fmt::print(stderr, "{}\n", line);
    }
    if (!saved) return kOutputFailed;
    if (shard) {
      fmt::print("{}: shard {}/{}: {} trials, {} failed; assemble the report with --merge\n", c.out, shard->index,
                 shard->count, outcomes.size(), failed);
      return failed > 0 ? kBadInput : kSuccess;
    }
  }
  std::vector<fs::path> from(c.from.begin(), c.from.end());
  const std::optional<reports::ReportSummary> summary = reports::AssembleReport(*batch, out, from, sink);
  PrintDiagnostics(sink);
  if (!summary) return kOutputFailed;
  fmt::print("{}: {} trials, {} failed{}, {} failed a quality gate\n", (out / "index.html").string(), summary->trials,
             summary->failed, summary->missing > 0 ? fmt::format(" ({} without a result)", summary->missing) : "",
             summary->gate_failed);
  return ExitCodeOf(summary->failed, summary->gate_failed);
}

}  // namespace

void RegisterReportVerb(CLI::App& app, VerbRunner& runner) {
  auto c = std::make_shared<ReportCommand>();
  CLI::App* cmd = app.add_subcommand("report", "Many trials to an HTML report with metrics, in parallel (and shards)");
  cmd->add_option("TRIAL", c->trials, "Trials (folders, manifests or logs); or use --batch");
  cmd->add_option("--batch", c->batch, "A batch file: trials, analysis settings, quality gates (user guide)");
  cmd->add_option("--out", c->out, "The report's folder (index.html, trials/, cross.html, metrics.csv/json)")->required();
  cmd->add_option("-j,--jobs", c->jobs, "Trials processed at once (default: all cores)")->check(CLI::Range(1u, 1024u));
  cmd->add_option("--shard", c->shard, "Process only shard i of N (0-based: i/N), for job arrays; then --merge");
  cmd->add_flag("--merge", c->merge, "Only assemble the report from the trials' saved results (after shards)");
  cmd->add_option("--from", c->from, "With --merge: the shards' report folders (default: --out itself)");
  cmd->add_flag("--force", c->force, "Recompute every trial, even those whose inputs and settings did not change");
  cmd->add_flag("-q,--quiet", c->quiet, "No progress lines");
  cmd->callback([c, &runner] { runner = [c] { return RunReport(*c); }; });
}

}  // namespace zmpkit::cli
