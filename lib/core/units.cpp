#include "zmpkit/core/units.h"

#include <array>
#include <string>

namespace zmpkit {

namespace {
struct UnitEntry {
  std::string_view spelling;
  UnitInfo info;
};

constexpr double kDeg = kPi / 180.0;

constexpr std::array kUnits{
    UnitEntry{"", {Dimension::kDimensionless, 1.0}},
    UnitEntry{"1", {Dimension::kDimensionless, 1.0}},
    UnitEntry{"s", {Dimension::kTime, 1.0}},
    UnitEntry{"ms", {Dimension::kTime, 1e-3}},
    UnitEntry{"us", {Dimension::kTime, 1e-6}},
    UnitEntry{"ns", {Dimension::kTime, 1e-9}},
    UnitEntry{"m", {Dimension::kLength, 1.0}},
    UnitEntry{"cm", {Dimension::kLength, 1e-2}},
    UnitEntry{"mm", {Dimension::kLength, 1e-3}},
    UnitEntry{"rad", {Dimension::kAngle, 1.0}},
    UnitEntry{"deg", {Dimension::kAngle, kDeg}},
    UnitEntry{"kg", {Dimension::kMass, 1.0}},
    UnitEntry{"g", {Dimension::kMass, 1e-3}},
    UnitEntry{"N", {Dimension::kForce, 1.0}},
    UnitEntry{"kN", {Dimension::kForce, 1e3}},
    UnitEntry{"N.m", {Dimension::kTorque, 1.0}},
    UnitEntry{"Nm", {Dimension::kTorque, 1.0}},
    UnitEntry{"N*m", {Dimension::kTorque, 1.0}},
    UnitEntry{"N.mm", {Dimension::kTorque, 1e-3}},
    UnitEntry{"Nmm", {Dimension::kTorque, 1e-3}},
    UnitEntry{"N*mm", {Dimension::kTorque, 1e-3}},
    UnitEntry{"m/s", {Dimension::kVelocity, 1.0}},
    UnitEntry{"mm/s", {Dimension::kVelocity, 1e-3}},
    UnitEntry{"rad/s", {Dimension::kAngularVelocity, 1.0}},
    UnitEntry{"deg/s", {Dimension::kAngularVelocity, kDeg}},
    UnitEntry{"m/s2", {Dimension::kAcceleration, 1.0}},
    UnitEntry{"m/s^2", {Dimension::kAcceleration, 1.0}},
    UnitEntry{"mm/s2", {Dimension::kAcceleration, 1e-3}},
    UnitEntry{"mm/s^2", {Dimension::kAcceleration, 1e-3}},
    UnitEntry{"g0", {Dimension::kAcceleration, kStandardGravity}},
    UnitEntry{"rad/s2", {Dimension::kAngularAcceleration, 1.0}},
    UnitEntry{"rad/s^2", {Dimension::kAngularAcceleration, 1.0}},
    UnitEntry{"deg/s2", {Dimension::kAngularAcceleration, kDeg}},
    UnitEntry{"deg/s^2", {Dimension::kAngularAcceleration, kDeg}},
};
}  // namespace

std::optional<UnitInfo> LookUpUnit(std::string_view spelling) {
  // "N·m" is written with a middle dot (U+00B7, two bytes in UTF-8) by people; read it as "N.m".
  std::string normalized;
  normalized.reserve(spelling.size());
  for (std::size_t i = 0; i < spelling.size(); ++i) {
    if (spelling[i] == '\xC2' && i + 1 < spelling.size() && spelling[i + 1] == '\xB7') {
      normalized.push_back('.');
      ++i;
    } else {
      normalized.push_back(spelling[i]);
    }
  }
  for (const UnitEntry& entry : kUnits) {
    if (entry.spelling == normalized) return entry.info;
  }
  return std::nullopt;
}

}  // namespace zmpkit
