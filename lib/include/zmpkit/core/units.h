#pragma once
/// @file
/// Units. zmpkit is SI inside (s, m, kg, N, N·m, rad). Other units exist only at the edge (an
/// importer's options, a CSV header) and are converted once, on import, with these factors.

#include <optional>
#include <string_view>

namespace zmpkit {

inline constexpr double kPi = 3.14159265358979323846;
/// Standard gravity [m/s²]; a trial may set its own.
inline constexpr double kStandardGravity = 9.80665;

/// The physical dimension a unit measures, so that "mm" is never accepted for an angle.
enum class Dimension { kDimensionless, kTime, kLength, kAngle, kMass, kForce, kTorque,
                       kVelocity, kAngularVelocity, kAcceleration, kAngularAcceleration };

struct UnitInfo {
  Dimension dimension;
  double to_si;  ///< Multiply a value in this unit by to_si to get SI.
};

/// Looks up a unit by its usual spelling: "s", "ms", "us", "ns", "m", "cm", "mm", "rad", "deg",
/// "kg", "g", "N", "kN", "N.m"/"Nm"/"N*m", "N.mm"/"Nmm", "m/s", "mm/s", "rad/s", "deg/s",
/// "m/s2"/"m/s^2", "mm/s2", "g0" (standard gravity), "rad/s2"/"deg/s2" (and "^2"), "1"/"" (dimensionless). Returns nullopt for a spelling it does not know.
std::optional<UnitInfo> LookUpUnit(std::string_view spelling);

inline constexpr double DegToRad(double degrees) { return degrees * (kPi / 180.0); }
inline constexpr double RadToDeg(double radians) { return radians * (180.0 / kPi); }

}  // namespace zmpkit
