#pragma once
/// @file
/// What the robot's sensors report: the 6-axis F/T readings with a constant bias and white
/// Gaussian noise from a seeded generator, and joint encoders that quantize the angle.

#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace zmpkit::sim {

struct ForceSensorNoise {
  double force_sigma{1.0};    ///< white noise, per axis [N]
  double moment_sigma{0.05};  ///< [N·m]
  /// Constant offsets per sensor (left, right), as an unzeroed real sensor has [N], [N·m].
  std::array<Eigen::Vector3d, 2> force_bias{Eigen::Vector3d(0.6, -0.4, 1.0), Eigen::Vector3d(-0.5, 0.3, -0.8)};
  std::array<Eigen::Vector3d, 2> moment_bias{Eigen::Vector3d(0.02, -0.01, 0.005), Eigen::Vector3d(-0.015, 0.02, -0.005)};
};

/// A deterministic normal-deviate source: SplitMix64 bits and the Box–Muller transform, written
/// out so the same seed gives the same bytes with any standard library.
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : state_(seed) {}
  double Next();

 private:
  std::uint64_t NextBits();
  double Uniform();  // in (0, 1)
  std::uint64_t state_;
  double spare_{0.0};
  bool has_spare_{false};
};

/// One sensor's reading: the true wrench plus bias plus noise.
void AddSensorErrors(const ForceSensorNoise& noise, int sensor, NormalSource& rng, Eigen::Vector3d& F_S,
                     Eigen::Vector3d& M_S);

/// An encoder of `bits` bits per joint revolution: the angle rounded to 2π / 2^bits; bits <= 0
/// reports the exact angle.
double QuantizeAngle(double q, int bits);

}  // namespace zmpkit::sim
