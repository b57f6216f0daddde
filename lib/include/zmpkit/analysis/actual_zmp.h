#pragma once
/// @file
/// The actual ZMP: what the feet felt, from their force/torque sensors. Per foot the paper's Eq.8
/// (x = τ/F in the sensor frame, placed in world through the sensor's pose) and the exact centre of
/// pressure on the ZMP plane (with the sensor's height and the horizontal forces); the net ZMP of
/// both feet sums the per-foot numerators and vertical forces in world before dividing
/// (hrpsys Stabilizer::calcZMP, reference/formats.md §1.3).

#include <cstdint>
#include <span>
#include <vector>

#include "zmpkit/analysis/motion.h"
#include "zmpkit/analysis/reference_zmp.h"

namespace zmpkit {

/// The exact CoP of one wrench on the plane z = z_plane, all in world: the point where the
/// wrench's moment has no horizontal part. F_W and M_W act on the robot at p_WS (M_W about p_WS).
///   x = p_x + (−M_y − (p_z − z_plane) F_x) / F_z,  y = p_y + (M_x − (p_z − z_plane) F_y) / F_z.
Eigen::Vector2d ExactCop(const Eigen::Vector3d& p_WS, const Eigen::Vector3d& F_W, const Eigen::Vector3d& M_W,
                         double z_plane);

/// Eq.8 in the sensor frame, x = −τ_y / F_z, y = τ_x / F_z: the CoP as if the sole were at the
/// sensor's origin (the error against ExactCop is d·F_x/F_z for a sensor d above the sole).
Eigen::Vector2d Eq8Cop(const Eigen::Vector3d& F_S, const Eigen::Vector3d& M_S);

/// The wrench the floor gives the foot, from the sensor's: the static weight of the mass below
/// the sensor (m at p_ScomBelow_S) added back, as hrpsys' RemoveForceSensorLinkOffset does:
/// F = F_S − R_SWᵀ·m·g⃗, M = M_S − p_ScomBelow_S × (R_SWᵀ·m·g⃗), with g⃗ = (0, 0, −g) in world.
void CompensateMassBelowSensor(const Eigen::Matrix3d& R_WS, double mass, const Eigen::Vector3d& p_ScomBelow_S,
                               double gravity, Eigen::Vector3d& F_S, Eigen::Vector3d& M_S);

struct ActualZmpOptions {
  double gravity{9.80665};
  double plane_z{0.0};
  bool compensate_mass_below_sensor{true};
};

struct FootCop {
  SeriesRows F_W;            ///< 3 x n force on the foot in world [N] (compensated when asked)
  SeriesRows M_W;            ///< 3 x n moment about the sensor origin in world [N·m]
  ZmpSeries eq8_unmasked;    ///< Eq.8 at every sample, spikes and all (the paper's Fig.6)
  ZmpSeries exact_unmasked;  ///< the exact CoP at every sample with a wrench
  ZmpSeries eq8;             ///< masked where the foot is not in contact
  ZmpSeries exact;           ///< masked where the foot is not in contact
};

/// One foot's CoP series; the masked forms start unmasked until MaskFootCop.
FootCop ComputeFootCop(const Channel& force, const Channel& moment, const FootGeometry& foot,
                       const FootMotion& foot_motion, const ActualZmpOptions& options);
/// Re-applies a contact mask to a foot's masked series (after contact detection).
void MaskFootCop(FootCop& cop, std::span<const std::uint8_t> in_contact);

struct NetZmp {
  ZmpSeries exact;           ///< feet in contact, summed numerators over summed F_z; NaN in flight
  ZmpSeries eq8;             ///< the same with the per-foot Eq.8 points (F_z-weighted)
  ZmpSeries exact_unmasked;  ///< every foot, whatever its force, while ΣF_z > 0
  std::vector<double> fz_total;  ///< ΣF_z of the feet in contact [N]
};

/// `in_contact[f]` per foot (same order as `cops`). A foot in contact whose wrench is unknown
/// makes the sample unknown.
NetZmp ComputeNetZmp(std::span<const FootCop> cops, std::span<const FootMotion> motion,
                     std::span<const std::vector<std::uint8_t>> in_contact, double plane_z);

}  // namespace zmpkit
