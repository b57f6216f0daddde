#pragma once
// The import's time-base options (--resample, --time-jitter-tolerance), shared by every verb that
// reads a trial, so that an irregular log is put on a uniform time base the same way everywhere.

#include <string>

#include <CLI/CLI.hpp>

#include "zmpkit/io/importer.h"

namespace zmpkit::cli {

struct TimeBaseCommandLine {
  double resample_hz{0.0};              ///< 0: only irregular logs, onto their median rate
  double time_jitter_tolerance_s{0.0};  ///< 0: irregular logs are resampled, never shifted
  double plate_cop_min_force_n{ImportOptions{}.plate_cop_min_force_n};  ///< C3D force plates

  void ApplyTo(ImportOptions& options) const {
    options.resample_hz = resample_hz;
    options.time_jitter_tolerance_s = time_jitter_tolerance_s;
    options.plate_cop_min_force_n = plate_cop_min_force_n;
  }
};

/// --resample HZ, --time-jitter-tolerance S and --plate-min-force N.
inline void AddTimeBaseOptions(CLI::App* command, TimeBaseCommandLine& line) {
  command->add_option("--resample", line.resample_hz,
                      "Resample the trial onto a uniform grid at this rate [Hz] (default: only a log whose steps are "
                      "not uniform, onto its median rate)")
      ->check(CLI::PositiveNumber);
  command->add_option("--time-jitter-tolerance", line.time_jitter_tolerance_s,
                      "Shift the stamps of an irregular log onto a uniform grid instead of resampling, when every "
                      "stamp is within this of it [s]")
      ->check(CLI::NonNegativeNumber);
  // Not a time-base option, but one every verb that reads a trial takes, so it lives here too.
  command->add_option("--plate-min-force", line.plate_cop_min_force_n,
                      "C3D force plates: a plate's CoP and free moment are masked where its normal force is below "
                      "this [N] (default 10)")
      ->check(CLI::NonNegativeNumber);
}

/// Imports a trial for a verb (info.cpp); prints diagnostics; nullopt means "exit with kBadInput".
std::optional<ImportedTrial> ImportForCli(const std::string& path, const std::string& format, const std::string& model,
                                          const std::string& missing_joints, const TimeBaseCommandLine& time_base);

}  // namespace zmpkit::cli
