// Delimited-text import throughput (issue #4): a generated 1 kHz, 10 min, 100-column log (time +
// 99 values; 600,000 rows) read through a trial manifest. Reports MB/s of input and, in a separate
// end-to-end run (`--rss [TRIAL_DIR]`), wall and CPU time and the peak RSS against the decoded data. Results: bench/RESULTS.md.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "zmpkit/io/importer.h"

namespace {

constexpr std::size_t kRows = 600'000;  // 1 kHz x 600 s
constexpr std::size_t kValues = 99;     // + the time column = 100 columns

std::filesystem::path Dir() { return std::filesystem::temp_directory_path() / "zmpkit_import_bench"; }

// Values as a logger writes them: 6 decimals, signs, a few magnitudes.
std::uintmax_t Generate() {
  const auto dir = Dir();
  const auto csv = dir / "log.csv";
  std::error_code ec;
  if (std::filesystem::exists(csv, ec)) return std::filesystem::file_size(csv);
  std::filesystem::create_directories(dir);
  std::FILE* out = std::fopen(csv.c_str(), "wb");
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> value(-200.0, 200.0);
  fmt::memory_buffer buffer;
  fmt::format_to(std::back_inserter(buffer), "t");
  for (std::size_t c = 0; c < kValues; ++c) fmt::format_to(std::back_inserter(buffer), ",v{}", c);
  buffer.push_back('\n');
  for (std::size_t r = 0; r < kRows; ++r) {
    fmt::format_to(std::back_inserter(buffer), "{:.3f}", static_cast<double>(r) * 1e-3);
    for (std::size_t c = 0; c < kValues; ++c) fmt::format_to(std::back_inserter(buffer), ",{:.6f}", value(rng));
    buffer.push_back('\n');
    if (buffer.size() > (1u << 20)) {
      std::fwrite(buffer.data(), 1, buffer.size(), out);
      buffer.clear();
    }
  }
  std::fwrite(buffer.data(), 1, buffer.size(), out);
  std::fclose(out);
  // 33 three-component channels: as a lab's manifest groups positions, forces and moments.
  std::ofstream manifest(dir / "trial.yaml");
  manifest << "zmpkit_trial: 1\nfiles:\n  - path: log.csv\n    delimiter: \",\"\n    time: t\n    channels:\n";
  for (std::size_t c = 0; c < kValues; c += 3) {
    manifest << fmt::format("      - {{role: other, qualifier: ch{}, columns: [v{}, v{}, v{}]}}\n", c / 3, c, c + 1, c + 2);
  }
  return std::filesystem::file_size(csv);
}

void BM_ImportDelimited(benchmark::State& state) {
  const std::uintmax_t bytes = Generate();
  for (auto _ : state) {
    zmpkit::CountingSink sink;
    auto imported = zmpkit::ImportTrial(Dir(), {}, sink);
    if (!imported || imported->trial.size() != kRows) state.SkipWithError("import failed");
    benchmark::DoNotOptimize(imported);
  }
  state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
  state.counters["MB/s"] = benchmark::Counter(static_cast<double>(bytes) * 1e-6 * static_cast<double>(state.iterations()),
                                              benchmark::Counter::kIsRate);
}
// Rates (bytes_per_second, MB/s) are per second of CPU time (the import is single-threaded): the
// development machine is shared, so wall time measures the queue for a core as much as the code.
// The Time column still shows wall time.
BENCHMARK(BM_ImportDelimited)->Unit(benchmark::kMillisecond);

double CpuSeconds(const struct rusage& r) {
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

// One timed import in a fresh process: wall and CPU time (user + sys, getrusage: what a loaded,
// shared machine does not distort) and peak RSS against the decoded data. `dir` defaults to the
// generated log; any trial (a smaller log for callgrind) can be given instead.
int RssRun(const std::filesystem::path& dir) {
  const std::uintmax_t generated = dir.empty() ? Generate() : 0;
  const std::filesystem::path trial = dir.empty() ? Dir() : dir;
  std::uintmax_t bytes = generated;
  if (!dir.empty()) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() == ".csv") bytes += entry.file_size();
    }
  }
  struct rusage before {};
  getrusage(RUSAGE_SELF, &before);
  const auto start = std::chrono::steady_clock::now();
  zmpkit::CountingSink sink;
  auto imported = zmpkit::ImportTrial(trial, {}, sink);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!imported) return 1;
  struct rusage after {};
  getrusage(RUSAGE_SELF, &after);
  std::size_t decoded = imported->trial.time().t.size() * sizeof(double) +
                        imported->trial.time().stamp_ns.size() * sizeof(std::int64_t);
  for (const auto& channel : imported->trial.channels()) {
    decoded += channel.series.size() * channel.series.components() * (sizeof(double) + 1);  // value + mask byte
  }
  const double user = static_cast<double>(after.ru_utime.tv_sec - before.ru_utime.tv_sec) +
                      1e-6 * static_cast<double>(after.ru_utime.tv_usec - before.ru_utime.tv_usec);
  const double cpu = CpuSeconds(after) - CpuSeconds(before);
  const double peak = static_cast<double>(after.ru_maxrss) * 1024.0;
  const double base = static_cast<double>(before.ru_maxrss) * 1024.0;
  const double mb = static_cast<double>(bytes) * 1e-6;
  fmt::print("input {:.1f} MB, {} rows, decoded {:.1f} MB\n", mb, imported->trial.size(), static_cast<double>(decoded) * 1e-6);
  fmt::print("wall {:.3f} s = {:.0f} MB/s\n", seconds, mb / seconds);
  fmt::print("cpu {:.3f} s (user {:.3f} s + sys {:.3f} s) = {:.0f} MB/s of CPU\n", cpu, user, cpu - user, mb / cpu);
  fmt::print("peak RSS {:.1f} MB (process before import {:.1f} MB): {:.2f}x decoded ({:.2f}x counting the import only)\n",
             peak * 1e-6, base * 1e-6, peak / static_cast<double>(decoded), (peak - base) / static_cast<double>(decoded));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--rss") return RssRun(argc > 2 ? argv[2] : "");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
