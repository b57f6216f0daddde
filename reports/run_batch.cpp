#include "zmpkit/reports/run_batch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace zmpkit::reports {

std::vector<JobOutcome> RunJobs(const Batch& batch, const std::vector<std::size_t>& positions, const JobSettings& settings,
                                const std::filesystem::path& report_dir, unsigned threads,
                                const std::function<void(const Progress&)>& on_progress) {
  std::vector<JobOutcome> outcomes(positions.size());
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (std::size_t k = next++; k < positions.size(); k = next++) {
      outcomes[k] = RunTrialJob(batch.trials[positions[k]], settings, report_dir);
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (!on_progress) continue;
      Progress p;
      p.done = done;
      p.total = positions.size();
      p.outcome = &outcomes[k];
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      p.eta_s = p.elapsed_s / static_cast<double>(done) * static_cast<double>(p.total - done);
      on_progress(p);
    }
  };
  const unsigned count = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, positions.size()))));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < count; ++t) pool.emplace_back(worker);
  worker();  // the calling thread is one of the workers
  for (std::thread& thread : pool) thread.join();
  return outcomes;
}

}  // namespace zmpkit::reports
