#pragma once
/// @file
/// What one trial's job found, everything the report's pages and tables are written from. Each job
/// saves it as `trials/<id>/result.json`; the report is assembled only from these files, so a run
/// on one machine and shards merged give the same report by construction.

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace zmpkit::reports {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The index's numbers for one trial; NaN where undefined (no feet, no steps, no support).
struct TrialMetrics {
  double duration_s{kNaN};
  double steps{kNaN};         ///< the analysis' steps (swings from lift-off to touchdown)
  double rms_x_m{kNaN}, rms_y_m{kNaN};  ///< zmp_full − zmp_actual over the whole trial
  double max_x_m{kNaN}, max_y_m{kNaN};
  double min_margin_m{kNaN};  ///< least signed margin of zmp_actual in its support polygon
  double outside_time_s{kNaN};  ///< time zmp_actual lies outside the support polygon
  double near_zero_force_time_s{kNaN};  ///< time a foot's CoP is masked for near-zero force, summed over feet
  double mass_ratio{kNaN};    ///< vertical_force_balance: ΣF_z / (m (g + z̈)); 1 when the mass is right
  bool mass_ok{false};
};

struct ComparisonRow {
  std::string a, b;
  double rms_x_m{kNaN}, rms_y_m{kNaN}, rms_planar_m{kNaN}, max_x_m{kNaN}, max_y_m{kNaN}, bias_x_m{kNaN},
      bias_y_m{kNaN};
  double samples{0};
};

struct SanityRow {
  std::string name;
  bool passed{false};
  double value{kNaN};
  std::string detail;
};

struct EventRow {
  std::string foot;  ///< the sensor's name
  std::string kind;  ///< "touchdown" or "liftoff"
  double t_s{kNaN};
};

/// A masked or flagged interval (analysis flags): [t_begin, t_end] of its samples.
struct IntervalRow {
  std::string series, cause;
  double t_begin_s{kNaN}, t_end_s{kNaN}, worst{kNaN};
};

/// The four step-normalized curves (StepCurveName gives their names).
inline constexpr std::size_t kStepCurves = 4;
/// Points of a step-normalized curve: 0, 1, ..., 100 % of the step.
inline constexpr std::size_t kStepPoints = 101;

/// Sums over a trial's steps of each curve at each point, so trials combine into a mean and SD.
struct StepCurveSums {
  std::array<std::vector<double>, kStepCurves> sum, sum_sq;  ///< kStepPoints each
  std::array<std::vector<double>, kStepCurves> count;        ///< steps with a finite value there
  std::size_t steps{0};
};

/// "actual_x", "actual_lateral", "reference_x", "reference_lateral".
const char* StepCurveName(std::size_t curve);

/// One input file and its hash (for the incremental re-run).
struct InputFile {
  std::string path;
  std::string hash;
};

struct TrialResult {
  std::string id;     ///< the trial's folder in the report
  std::string path;   ///< as the batch names it
  std::string name;   ///< to show: the batch's label, else the trial's own name, else the path
  bool ok{false};     ///< imported and analysed
  std::string error;  ///< what stopped it, when not ok
  std::vector<std::string> diagnostics;  ///< every diagnostic of import, analysis and figures, formatted
  std::string import_report;             ///< DescribeReport of the import (empty when it failed)
  double samples{0}, rate_hz{kNaN};
  TrialMetrics metrics;
  std::vector<ComparisonRow> comparisons;  ///< scope "all"
  std::vector<SanityRow> sanity;
  std::vector<EventRow> events;
  std::vector<IntervalRow> intervals;
  std::vector<std::string> figures;  ///< PNG files in the trial's folder, in the figure set's order
  StepCurveSums step_curves;
  std::string settings_hash;  ///< of the settings, zmpkit's version and the batch's label for the trial
  std::vector<InputFile> inputs;  ///< the files the result came from, with their hashes
};

/// The result as JSON (NaN as null). Deterministic: the same result gives the same bytes.
std::string ResultToJson(const TrialResult& result);
/// Parses ResultToJson's output; nullopt with `error` set for anything else.
std::optional<TrialResult> ResultFromJson(const std::string& text, std::string& error);
/// ResultFromJson of the file at `path` (a trial's result.json); nullopt with `error` when it cannot be
/// read or parsed.
std::optional<TrialResult> ReadResultFile(const std::filesystem::path& path, std::string& error);

}  // namespace zmpkit::reports
