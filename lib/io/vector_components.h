#pragma once
// The components of a vector role (base_rpy, base_quaternion, positions, forces, moments) mapped by
// name, so a manifest's columns may come in any order: "rz, ry, rx" is read as yaw, pitch, roll,
// never by position. docs/formats.md, "Components".

#include <optional>
#include <string>
#include <vector>

#include "zmpkit/core/trial.h"

namespace zmpkit::io {

/// The names a role's components take in a Trial, in order ("roll", "pitch", "yaw"); empty for
/// roles whose components are not a fixed vector (joints, other).
std::vector<std::string> CanonicalComponents(Role role);

/// Points (positions, ZMPs, CoPs, CoMs) may come as x, y only.
bool AcceptsXyOnly(Role role);

/// For each canonical component of `role`, which of `names` holds it; nullopt when the names do not
/// map one to one (`problem` says which are missing or repeated). Names are compared without case
/// and without non-letters, whole or by their last part ("base_rpy.roll", "lf_fx"):
/// roll/rx/x/phi, pitch/ry/y/theta, yaw/rz/z/psi; w/qw, x/qx ...; x/fx, x/mx/tx/nx, x/px ....
std::optional<std::vector<std::size_t>> MapComponents(Role role, const std::vector<std::string>& names,
                                                      std::string& problem);

}  // namespace zmpkit::io
