#include "io/vector_components.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace zmpkit::io {

namespace {

// The spellings of each canonical component of a role, canonical name first.
using Aliases = std::vector<std::vector<std::string>>;

Aliases AliasesOf(Role role) {
  switch (role) {
    case Role::kBaseRpy:
      // The angles about x, y and z: "x, y, z" name them by their axes.
      return {{"roll", "rx", "x", "phi"}, {"pitch", "ry", "y", "theta"}, {"yaw", "rz", "z", "psi"}};
    case Role::kBaseQuaternion:
      return {{"w", "qw"}, {"x", "qx"}, {"y", "qy"}, {"z", "qz"}};
    case Role::kFootForce:
      return {{"x", "fx"}, {"y", "fy"}, {"z", "fz"}};
    case Role::kFootMoment:
      return {{"x", "mx", "tx", "nx"}, {"y", "my", "ty", "ny"}, {"z", "mz", "tz", "nz"}};
    case Role::kBaseLinearVelocity:
      return {{"x", "vx"}, {"y", "vy"}, {"z", "vz"}};
    case Role::kBaseAngularVelocity:
    case Role::kImuAngularVelocity:
      return {{"x", "wx", "omegax", "gx"}, {"y", "wy", "omegay", "gy"}, {"z", "wz", "omegaz", "gz"}};
    case Role::kBaseLinearAcceleration:
    case Role::kImuLinearAcceleration:
      return {{"x", "ax"}, {"y", "ay"}, {"z", "az"}};
    case Role::kBaseAngularAcceleration:
      return {{"x", "alphax", "dwx"}, {"y", "alphay", "dwy"}, {"z", "alphaz", "dwz"}};
    case Role::kPlannedZmp:
    case Role::kTrueCop:
    case Role::kBasePosition:
    case Role::kLinkPosition:
    case Role::kComPosition:
    case Role::kPlannedCom:
    case Role::kTrueCom:
      return {{"x", "px"}, {"y", "py"}, {"z", "pz"}};
    default:
      return {};
  }
}

std::string Squeeze(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// The canonical index `name` spells, or -1: the whole name, else its part after the last
// separator ('.', ':', '_', '/', ' ').
int Which(const Aliases& aliases, const std::string& name) {
  const auto find = [&](const std::string& spelled) {
    for (std::size_t i = 0; i < aliases.size(); ++i) {
      if (std::find(aliases[i].begin(), aliases[i].end(), spelled) != aliases[i].end()) return static_cast<int>(i);
    }
    return -1;
  };
  const int whole = find(Squeeze(name));
  if (whole >= 0) return whole;
  const std::size_t cut = name.find_last_of(".:_/ ");
  return cut == std::string::npos ? -1 : find(Squeeze(std::string_view(name).substr(cut + 1)));
}

}  // namespace

bool AcceptsXyOnly(Role role) {
  switch (role) {
    case Role::kPlannedZmp:
    case Role::kTrueCop:
    case Role::kBasePosition:
    case Role::kLinkPosition:
    case Role::kComPosition:
    case Role::kPlannedCom:
    case Role::kTrueCom:
      return true;
    default:
      return false;
  }
}

std::vector<std::string> CanonicalComponents(Role role) {
  std::vector<std::string> names;
  for (const auto& spellings : AliasesOf(role)) names.push_back(spellings.front());
  return names;
}

std::optional<std::vector<std::size_t>> MapComponents(Role role, const std::vector<std::string>& names,
                                                      std::string& problem) {
  Aliases aliases = AliasesOf(role);
  // A point may be logged as x, y only (a ZMP or CoP on its plane, a ground projection).
  if (AcceptsXyOnly(role) && names.size() == 2) aliases.pop_back();
  const std::size_t n = aliases.size();
  std::vector<std::size_t> holder(n, names.size());
  for (std::size_t c = 0; c < names.size(); ++c) {
    const int which = Which(aliases, names[c]);
    if (which < 0) {
      problem = fmt::format("component \"{}\" of {} is none of {}", names[c], ToString(role), fmt::join(CanonicalComponents(role), ", "));
      return std::nullopt;
    }
    if (holder[static_cast<std::size_t>(which)] != names.size()) {
      problem = fmt::format("components \"{}\" and \"{}\" of {} both name {}", names[holder[static_cast<std::size_t>(which)]],
                            names[c], ToString(role), aliases[static_cast<std::size_t>(which)].front());
      return std::nullopt;
    }
    holder[static_cast<std::size_t>(which)] = c;
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < n; ++i) {
    if (holder[i] == names.size()) missing.push_back(aliases[i].front());
  }
  if (!missing.empty()) {
    problem = fmt::format("{} needs {} components ({}); {} missing", ToString(role), n,
                          fmt::join(CanonicalComponents(role), ", "), fmt::join(missing, ", "));
    return std::nullopt;
  }
  return holder;
}

}  // namespace zmpkit::io
