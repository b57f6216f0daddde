#include "sim/sensor_model.h"

#include <cmath>

#include "zmpkit/core/units.h"

namespace zmpkit::sim {

std::uint64_t NormalSource::NextBits() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double NormalSource::Uniform() {
  return (static_cast<double>(NextBits() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double NormalSource::Next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2.0 * std::log(Uniform()));
  const double a = 2.0 * kPi * Uniform();
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

void AddSensorErrors(const ForceSensorNoise& noise, int sensor, NormalSource& rng, Eigen::Vector3d& F_S,
                     Eigen::Vector3d& M_S) {
  for (int i = 0; i < 3; ++i) F_S[i] += noise.force_bias[static_cast<std::size_t>(sensor)][i] + noise.force_sigma * rng.Next();
  for (int i = 0; i < 3; ++i) M_S[i] += noise.moment_bias[static_cast<std::size_t>(sensor)][i] + noise.moment_sigma * rng.Next();
}

double QuantizeAngle(double q, int bits) {
  if (bits <= 0) return q;
  const double resolution = 2.0 * kPi / std::ldexp(1.0, bits);
  return std::round(q / resolution) * resolution;
}

}  // namespace zmpkit::sim
