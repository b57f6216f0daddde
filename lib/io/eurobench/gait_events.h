#pragma once
// eb_hum_bench's gaitEvents.yaml: per foot the times [s] of its heel strikes and toe offs,
//   l_heel_strike: [t, ...]   l_toe_off: [...]   r_heel_strike: [...]   r_toe_off: [...]
// (the Eurobench gait events file). A foot is in contact from a heel strike to the next toe off,
// as eb_hum_bench's gaitevents_to_framelist marks the frames: from the first stamp at or after the
// heel strike up to, not including, the first stamp at or after the toe off. A foot whose first
// event is a toe off is in contact before it.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::io::eurobench {

struct FootEvents {
  std::vector<double> heel_strike, toe_off;
};

struct GaitEvents {
  FootEvents left, right;
};

/// Reads gaitEvents.yaml; nullopt after errors at their lines. Unknown keys are warnings.
std::optional<GaitEvents> ReadGaitEvents(const std::filesystem::path& path, DiagnosticSink& sink);

/// The planned contact state (1 in contact, 0 not) of one foot at each stamp of `t`. `notes`
/// gets one line for events outside t's span and for two strikes (or offs) in a row.
std::vector<double> ContactOnStamps(const FootEvents& events, std::span<const double> t, const std::string& foot,
                                    std::vector<std::string>& notes);

}  // namespace zmpkit::io::eurobench
