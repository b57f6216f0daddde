#pragma once
/// @file
/// What an import did, file by file: rows read, rows dropped and why, values masked, time span,
/// rate, gaps, channels found, and every resampling onto the trial's time base. Nothing an
/// importer drops is left out of this report (`zmpkit info TRIAL` prints it).

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace zmpkit {

/// A stretch where consecutive stamps are further apart than the file's usual step allows.
struct TimeGap {
  double t_before{0.0};  ///< the last stamp before the gap [s]
  double t_after{0.0};   ///< the first stamp after it [s]
  int line{0};           ///< the line of the stamp after the gap
};

/// The summary of one file (or one hrpsys port file) an importer read.
struct FileReport {
  std::string path;
  std::string format;               ///< the importer that read it: "hrpsys_seqplay", ...
  std::size_t lines{0};             ///< every line of the file, headers and comments included
  std::size_t rows_read{0};         ///< data rows seen (header, blank and comment lines excluded)
  std::size_t rows_kept{0};         ///< rows_read minus every dropped row
  std::map<std::string, std::size_t> rows_dropped;  ///< why -> how many ("duplicate stamp", ...)
  std::size_t values_masked{0};     ///< cells that became NaN+mask (NaN, Inf, empty, not a number)
  std::size_t columns{0};
  double t_first{0.0};              ///< first kept stamp [s]
  double t_last{0.0};               ///< last kept stamp [s]
  double rate_hz{0.0};              ///< 1 / median step; 0 with fewer than two rows
  std::vector<TimeGap> gaps;
  std::vector<std::string> channels;  ///< "joint_positions (29 components, columns 2-30)", ...

  std::size_t dropped_total() const;
};

/// One stream put onto the trial's time base.
struct Resampling {
  std::string channel;     ///< "base_position", "planned_contact:lfsensor", ...
  std::string from;        ///< the file it came from
  std::string method;      ///< "linear", "hold", or "exact" (same stamps, copied)
  std::size_t masked{0};   ///< target samples left masked: outside the source span or in a gap
};

/// What was done to the master time base: nothing (a uniform log), its stamps shifted onto a
/// uniform grid (jitter within the tolerance), or every channel resampled onto a uniform grid.
struct TimeBaseChange {
  std::string method{"as logged"};  ///< "as logged", "shifted", "resampled"
  std::size_t samples_logged{0};
  std::size_t samples{0};           ///< on the trial's time base
  double min_step_s{0.0}, median_step_s{0.0}, max_step_s{0.0};  ///< of the logged stamps
  std::size_t irregular_steps{0};   ///< logged steps off their mean by more than kUniformStepTolerance
  double rate_hz{0.0};              ///< of the trial's time base
  double max_shift_s{0.0};          ///< "shifted": the largest move of a stamp
  std::size_t masked_in_gaps{0};    ///< "resampled": grid samples inside a gap of the master, masked
};

/// Everything an import did.
struct ImportReport {
  std::string trial_path;
  std::string format;
  std::vector<FileReport> files;
  std::vector<Resampling> resamplings;
  std::vector<std::string> unknown;  ///< inputs found but not mapped to a role (hrpsys ports, ...)
  TimeBaseChange time_base;
  std::vector<std::string> notes;    ///< conversions applied ("zmp: base frame -> world", ...)
  /// The trial's joint positions against the model's joints (ResolveJoints), by name:
  bool joints_checked{false};
  std::vector<std::string> missing_joints;    ///< model joints the log lacks
  std::vector<std::string> held_joints;       ///< those held at a value: "HEAD_P = 0"
  std::vector<std::string> unmatched_joints;  ///< logged joint_positions components no model joint has
};

/// A plain-text rendering of the report, one file per block, for `zmpkit info`.
std::string DescribeReport(const ImportReport& report);

class Trial;

/// What the import resolved of the trial's model, as `zmpkit info` prints it: each foot's sensor (link,
/// pose in the link, side and where the side came from, wrench frame), each sole (link, pose,
/// polygon), and the ZMP plane against the soles' height at q = 0 in the model's default base pose.
std::string DescribeResolved(const Trial& trial);

/// `zmpkit info --json`'s document (indented by 2): the report, the trial's channels as imported
/// with their masked counts, and what it resolved (`resolved`, null without a model). The Python
/// module's Trial.report is this document. (import_report_json.cpp)
std::string ImportReportJson(const ImportReport& report, const Trial& trial);

}  // namespace zmpkit
