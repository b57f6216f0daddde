#include "zmpkit/io/import_report.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace zmpkit {

std::size_t FileReport::dropped_total() const {
  std::size_t n = 0;
  for (const auto& [why, count] : rows_dropped) n += count;
  return n;
}

std::string DescribeReport(const ImportReport& report) {
  std::string out = fmt::format("trial {} (format {})\n", report.trial_path, report.format);
  for (const FileReport& file : report.files) {
    out += fmt::format("file {} [{}]\n", file.path, file.format);
    out += fmt::format("  lines {}, rows read {}, kept {}, dropped {}\n", file.lines, file.rows_read, file.rows_kept,
                       file.dropped_total());
    for (const auto& [why, count] : file.rows_dropped) out += fmt::format("    dropped {}: {}\n", why, count);
    out += fmt::format("  columns {}, values masked {}\n", file.columns, file.values_masked);
    out += fmt::format("  time {} s to {} s, rate {:.6g} Hz, gaps {}\n", file.t_first, file.t_last, file.rate_hz,
                       file.gaps.size());
    for (const TimeGap& gap : file.gaps) out += fmt::format("    gap {} s to {} s (line {})\n", gap.t_before, gap.t_after, gap.line);
    for (const std::string& channel : file.channels) out += fmt::format("  channel {}\n", channel);
  }
  for (const Resampling& r : report.resamplings) {
    out += fmt::format("resampled {} from {}: {}, {} samples masked\n", r.channel, r.from, r.method, r.masked);
  }
  for (const std::string& unknown : report.unknown) out += fmt::format("not mapped: {}\n", unknown);
  for (const std::string& note : report.notes) out += fmt::format("note: {}\n", note);
  if (!report.missing_joints.empty()) {
    out += fmt::format("model joints not in the log ({}): {}\n", report.missing_joints.size(), fmt::join(report.missing_joints, ", "));
  }
  if (!report.held_joints.empty()) out += fmt::format("held (not logged): {}\n", fmt::join(report.held_joints, ", "));
  if (!report.unmatched_joints.empty()) {
    out += fmt::format("logged joints the model does not have ({}): {}\n", report.unmatched_joints.size(),
                       fmt::join(report.unmatched_joints, ", "));
  }
  return out;
}

}  // namespace zmpkit
