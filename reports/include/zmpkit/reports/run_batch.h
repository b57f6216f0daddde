#pragma once
/// @file
/// The trials' jobs run on a pool of threads, each worker taking the next trial until none is
/// left. Progress goes to a callback (the command line prints it); nothing here prints.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "zmpkit/reports/batch.h"
#include "zmpkit/reports/trial_job.h"

namespace zmpkit::reports {

struct Progress {
  std::size_t done{0}, total{0};
  const JobOutcome* outcome{nullptr};  ///< the job just finished
  double elapsed_s{0.0};
  double eta_s{0.0};  ///< elapsed / done × remaining (NaN before the first job ends)
};

/// Runs the jobs of `batch.trials[positions[k]]` on `threads` threads (at least 1) and returns their
/// outcomes in `positions`' order. `on_progress` is called once per finished job, one call at a time.
std::vector<JobOutcome> RunJobs(const Batch& batch, const std::vector<std::size_t>& positions, const JobSettings& settings,
                                const std::filesystem::path& report_dir, unsigned threads,
                                const std::function<void(const Progress&)>& on_progress);

}  // namespace zmpkit::reports
