#pragma once
// A variant of walk4-stabilized with masked intervals, made inside a test (no copy of data in the
// tree): the left foot's force blanked on samples [150, 160) and a knee angle on [300, 305), so the
// analysis has f_z and motion masked there, besides its own near-zero-force and jump flags.

#include <string>

namespace zmpkit::testing {

inline constexpr std::size_t kMaskedForceBegin = 150, kMaskedForceEnd = 160;
inline constexpr std::size_t kMaskedMotionBegin = 300, kMaskedMotionEnd = 305;

/// Writes the variant's CSV and manifest into `dir`; returns the manifest's path.
std::string MaskedWalkTrial(const std::string& dir);

}  // namespace zmpkit::testing
