#include "sim/stabilizer.h"

#include <algorithm>
#include <cmath>

#include "zmpkit/core/units.h"

namespace zmpkit::sim {

Eigen::Vector2d ZmpStabilizer::Update(const Eigen::Vector2d& p_act, bool measured, const Eigen::Vector2d& p_ref,
                                      double dt) {
  if (measured) {
    if (!primed_) {
      filtered_ = p_act;
      primed_ = true;
    }
    const double tau = 1.0 / (2.0 * kPi * params_.filter_cutoff);
    filtered_ += (p_act - filtered_) * (dt / (tau + dt));
  }
  // With no measurement (both feet unloaded) the error is taken as zero: only k_v, k_s act.
  const Eigen::Vector2d error = (measured && primed_) ? Eigen::Vector2d(filtered_ - p_ref) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d accel = -params_.accel_gain * error - params_.damping * rate_ - params_.spring * offset_;
  rate_ += dt * accel;  // semi-implicit Euler
  offset_ += dt * rate_;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(offset_[i]) > params_.max_offset) {
      offset_[i] = std::clamp(offset_[i], -params_.max_offset, params_.max_offset);
      rate_[i] = 0.0;
    }
  }
  return offset_;
}

void FootStabilizer::Update(const std::array<FootWrench, 2>& wrench, const std::array<bool, 2>& contact, double alpha,
                            bool measured, double dt) {
  const double relax_ankle = params_.ankle_time_constant > 0 ? dt / params_.ankle_time_constant : 1.0;
  for (std::size_t s = 0; s < 2; ++s) {
    Eigen::Vector2d rate = -relax_ankle / dt * ankle_[s];
    if (measured && contact[s] && wrench[s].fz >= params_.foot_min_force && params_.ankle_damping > 0) {
      // Yield to the floor's moment about the sole centre. A moment about +y (the CoP behind the
      // centre) turns the ankle pitch positive (toes down), which loads the toes and moves the
      // CoP forward; a moment about +x (the CoP left of the centre) turns the ankle roll
      // positive (the foot's left edge up), which moves the CoP right.
      rate += Eigen::Vector2d(wrench[s].moment.y(), wrench[s].moment.x()) / params_.ankle_damping;
    }
    ankle_[s] += dt * rate;
    for (int i = 0; i < 2; ++i) ankle_[s][i] = std::clamp(ankle_[s][i], -params_.ankle_max, params_.ankle_max);
  }
  double rate = params_.force_time_constant > 0 ? -dz_ / params_.force_time_constant : 0.0;
  const double total = wrench[0].fz + wrench[1].fz;
  if (measured && contact[0] && contact[1] && params_.force_damping > 0 && total >= params_.min_force) {
    rate += (wrench[0].fz - (1.0 - alpha) * total) / params_.force_damping;
  }
  dz_ = std::clamp(dz_ + dt * rate, -params_.force_max, params_.force_max);
}

}  // namespace zmpkit::sim
