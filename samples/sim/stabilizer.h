#pragma once
/// @file
/// The paper's proposal (its §6): bring the actual ZMP back to the reference "by accelerating
/// the hip position according to the error between the actual and the reference ZMP". The
/// measured ZMP (from the foot F/T sensors, low-pass filtered) minus the reference drives the
/// acceleration of a horizontal base offset Δ, per axis:
///     Δ̈ = −k_a (p_act − p_ref) − k_v Δ̇ − k_s Δ,   |Δ| ≤ Δ_max.
/// Why an acceleration law: with stiff joints the body follows Δ, so the ZMP moves by
/// β (Δ − (h/g) Δ̈) (β ≈ 0.85, the share of the mass Δ carries). A velocity law Δ̇ = −k e has a
/// real unstable root (the −(h/g)Δ̈ term is non-minimum phase); the acceleration law gives
/// (1 − k_a β h/g) Δ̈ + k_v Δ̇ + (k_a β + k_s) Δ = −k_a e₀, stable for k_a β h/g < 1, which
/// settles at Δ = −k_a e₀ / (k_a β + k_s): a ZMP ahead of the reference (a heavier torso front)
/// moves the base back until the ZMP is back on the reference. k_s, small, returns Δ to zero
/// when the feet carry nothing to measure.
///
/// On a walk the hip loop (about 0.7 Hz) cannot follow the landing and load-transfer transients
/// that make most of the ZMP error, so FootStabilizer adds the two fast loops of hrpsys's
/// Stabilizer: ankle damping control (each foot's CoP onto its sole centre) and foot force
/// difference control (the load split between the feet that the reference ZMP asks for).

#include <array>

#include <Eigen/Core>

namespace zmpkit::sim {

struct StabilizerParams {
  double accel_gain{9.0};      ///< k_a [1/s²]: k_a β h/g ≈ 0.4 for zmpbot at h = 0.54 m
  double damping{3.0};         ///< k_v [1/s]
  double spring{0.3};          ///< k_s [1/s²]
  double max_offset{0.05};     ///< Δ_max per axis [m]
  double filter_cutoff{15.0};  ///< low-pass of the measured ZMP [Hz]
  double min_force{50.0};      ///< below this total Fz the ZMP is not measured (in the air) [N]
  /// Ankle damping control (FootStabilizer): the foot yields to the floor's moment about its
  /// sole centre, θ̇ = n_c / D − θ / T_θ, so each loaded foot's CoP moves onto its sole centre
  /// (where the plan puts each foot's share of the reference ZMP). 0 disables it. A softer
  /// ankle (D ≤ 100) lets the body lean faster than the hip feedback catches it: zmpbot falls.
  double ankle_damping{300.0};      ///< D [N·m·s/rad]
  double ankle_time_constant{1.0};  ///< T_θ: the ankle offset's return to the pattern [s]
  double ankle_max{0.1};            ///< |θ| per axis [rad]
  /// Foot force difference control: in double support the legs' length difference moves the
  /// load between the feet until it is split as the reference ZMP requires,
  /// δ̇ = (f_L − (1 − α) F) / D_z − δ / T_z (α: the reference ZMP's position from the left
  /// sole centre to the right). 0 disables it.
  double force_damping{3000.0};     ///< D_z [N·s/m]
  double force_time_constant{0.2};  ///< T_z [s]
  double force_max{0.02};           ///< |δ| [m]
  double foot_min_force{25.0};      ///< a foot below this Fz is unloaded: no ankle control [N]
};

class ZmpStabilizer {
 public:
  explicit ZmpStabilizer(const StabilizerParams& params) : params_(params) {}
  /// One control period: `p_act` the measured ZMP (ignored when !measured), `p_ref` the
  /// reference. Returns the base offset Δ to add to the planned base position.
  Eigen::Vector2d Update(const Eigen::Vector2d& p_act, bool measured, const Eigen::Vector2d& p_ref, double dt);
  const Eigen::Vector2d& offset() const { return offset_; }

 private:
  StabilizerParams params_;
  Eigen::Vector2d filtered_{Eigen::Vector2d::Zero()};
  bool primed_{false};
  Eigen::Vector2d offset_{Eigen::Vector2d::Zero()};
  Eigen::Vector2d rate_{Eigen::Vector2d::Zero()};
};

/// One foot's measured floor reaction, from its F/T sensor, in world.
struct FootWrench {
  double fz{0.0};                                   ///< normal force [N]
  Eigen::Vector2d moment{Eigen::Vector2d::Zero()};  ///< horizontal moment about the sole centre [N·m]
};

/// The corrections of the feet (hrpsys's Stabilizer does the same two things): ankle roll-pitch
/// offsets from the ankle damping control, and the legs' length difference from the foot force
/// difference control. Feedback only: without a measured wrench all offsets relax to zero.
class FootStabilizer {
 public:
  explicit FootStabilizer(const StabilizerParams& params) : params_(params) {}
  /// `contact` the plan's contact state, `alpha` the share of the load the plan puts on the
  /// right foot (in double support), `measured` whether the wrenches are from this run yet.
  void Update(const std::array<FootWrench, 2>& wrench, const std::array<bool, 2>& contact, double alpha,
              bool measured, double dt);
  /// Ankle offsets (pitch about y, roll about x) per foot [rad].
  const std::array<Eigen::Vector2d, 2>& ankle() const { return ankle_; }
  /// The left ankle is raised by δ/2 and the right lowered by δ/2 [m].
  double length_difference() const { return dz_; }

 private:
  StabilizerParams params_;
  std::array<Eigen::Vector2d, 2> ankle_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double dz_{0.0};
};

}  // namespace zmpkit::sim
