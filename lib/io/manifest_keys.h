#pragma once
// The keys a trial manifest allows at each level, and the nearest valid key to a misspelt one
// ("rpy_units" → "rpy_unit"): an unknown key is an error, never ignored (docs/formats.md).

#include <span>
#include <string>
#include <string_view>

namespace zmpkit::io {

// One list per level of the manifest. A key added to the reader goes into its list here.
inline constexpr std::string_view kRootKeys[] = {"zmpkit_trial", "name",  "format", "path",  "robot",
                                                 "settings",     "ports", "sensors", "soles", "files",
                                                 "fixed_joints", "datasets"};
inline constexpr std::string_view kRobotKeys[] = {"model"};
inline constexpr std::string_view kSettingsKeys[] = {"gravity",    "zmp_plane_height", "fixed_base",
                                                     "gap_factor", "resample_hz",      "time_jitter_tolerance"};
inline constexpr std::string_view kSensorKeys[] = {"name", "link", "translation", "rotation", "rpy", "rpy_unit", "side"};
inline constexpr std::string_view kSoleKeys[] = {"name",     "link",    "translation", "rotation",
                                                 "rpy",      "rpy_unit", "polygon",     "side"};
inline constexpr std::string_view kFileKeys[] = {"path",   "delimiter", "header",   "skip_lines", "comment",
                                                 "master", "time",      "stamp_ns", "channels"};
inline constexpr std::string_view kTimeKeys[] = {"column", "unit"};
inline constexpr std::string_view kStampKeys[] = {"column"};
inline constexpr std::string_view kChannelKeys[] = {"role",   "qualifier",     "frame",   "unit",      "source",
                                                    "interpolation", "columns", "components"};
inline constexpr std::string_view kColumnSelectionKeys[] = {"match", "regex", "range"};

/// Optimal-string-alignment distance (Levenshtein with adjacent transpositions), case-sensitive.
std::size_t EditDistance(std::string_view a, std::string_view b);

/// The valid key nearest to `key`, or empty when none is near enough to be the one meant
/// (distance at most 2, and less than half the key's length).
std::string NearestKey(std::string_view key, std::span<const std::string_view> valid);

}  // namespace zmpkit::io
