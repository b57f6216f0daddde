#pragma once
// lib/analysis only. The kinematics the analysis needs at every sample, for four samples at once:
// one sample per vector lane (vector_clones.h), so that the AVX2 copy does in one instruction what
// the scalar forward pass (zmpkit/model/kinematics.h) does in four. Per sample it gives
//   - the whole-body CoM;
//   - the links' angular momentum about the whole-body CoM in its two parts, which the multi-body ZMP
//     differentiates (reference_zmp.h): the spin Σ R I Rᵀ ω (each link's angular momentum about its
//     own CoM), for two sets of rates at once (smoothed and raw), and the orbital part (the links as
//     point masses at their CoMs), from the smoothed rates Σ m (p − p_CoM) × (v − v_CoM) and raw,
//     from the positions of a sample and the one before, Σ m r(k − 1) × r(k) / dt, r = p − p_CoM.
//     The raw form's difference is exact for central differences: with the links' positions'
//     second differences p̈ = (p(k+1) − 2 p(k) + p(k−1)) / dt², Σ m r(k) × r̈(k) = (O(k+1) − O(k)) / dt
//     for O(k) = Σ m r(k − 1) × r(k) / dt (the r(k) × r(k) terms vanish), and r̈ is p̈ − p̈_CoM;
//   - each foot's sensor pose (its sole is fixed to the sensor's link: the sole polygon follows).
// The same formulas as CalcForwardKinematics, CalcLinkVelocities and CalcMomentum, in the same order
// up to the association of sums; tests/analysis/kinematics_lanes_test.cpp checks one against the other.

#include <cstddef>
#include <vector>

#include "zmpkit/model/robot_model.h"

namespace zmpkit {

/// Rows of four lanes: lane l of row r is data[r * stride + l] (the rows of a row-major block of
/// samples, starting at the first of the four).
struct LaneRows {
  const double* data;
  std::size_t stride;
  const double* row(std::size_t r) const { return data + r * stride; }
};

/// The same, to write.
struct LaneRowsOut {
  double* data;
  std::size_t stride;
  double* row(std::size_t r) const { return data + r * stride; }
};

namespace lanes_detail {
// What the pass needs of the model, packed (see kinematics_lanes.cpp).
struct Step {
  double R_PJ[9];  // row-major, as every 3x3 here
  double p_PJ[3];
  double axis_J[3];
  double axis_P[3];  // R_PJ axis_J: the axis in the parent frame, which the joint's turn leaves in place
  double R_JL[9];
  double p_JL[3];
  double p_LLcom[3];
  double mass;
  int parent;
  int q_index;
  JointType type;
  signed char axis_kind;  // ±1, ±2, ±3 for a joint along ±x, ±y, ±z; 0 for a general axis
  bool rotated_PJ;
  bool has_X_JL;
  bool principal;  // I_Lcom_L diagonal
  double I[9];     // I_Lcom_L
};
struct Attached {  // a frame fixed on a link: X_LA
  int link;
  double R[9];
  double p[3];
};
struct Foot {
  Attached sensor;
};
struct Model {
  bool free_root;
  double root_R[9];  // a fixed root's pose (its joint's X_PJ)
  double root_p[3];
  double total_mass;
  double dt;  // the sample step
  std::vector<Step> steps;
  std::vector<Foot> feet;
  std::size_t nq;
};
}  // namespace lanes_detail

class KinematicsLanes {
 public:
  static constexpr std::size_t kLanes = 4;

  /// For `model` (every link with mass counts), the poses of the sensors `foot_sensors` (indices into
  /// model.sensors), and samples `dt` apart.
  KinematicsLanes(const RobotModel& model, std::vector<int> foot_sensors, double dt);

  /// Row layout of Compute's output, four doubles per row; the momenta x, y, z [kg·m²/s], `set` 0
  /// from the smoothed rates, 1 raw (the orbital one between the sample and the one before).
  static constexpr std::size_t com_row() { return 0; }  ///< x, y, z of the whole-body CoM
  static constexpr std::size_t spin_row(int set) { return 3 + 3 * static_cast<std::size_t>(set); }
  static constexpr std::size_t orbital_row(int set) { return 9 + 3 * static_cast<std::size_t>(set); }
  /// The whole-body CoM's velocity Σ m v_com / M from the smoothed rates (x, y, z): the CoM's
  /// velocity from logged rates (--derivatives) rather than from differentiating its position.
  static constexpr std::size_t com_velocity_row() { return 15; }
  /// Foot f's sensor position (3 rows) and rotation (9, row-major R00 R01 .. R22).
  static constexpr std::size_t foot_row(std::size_t f) { return 18 + 12 * f; }
  std::size_t output_rows() const { return foot_row(model_.feet.size()); }

  /// The base pose and velocities of four samples, inputs to Compute: rows 0-8 R_WB row-major,
  /// 9-11 p_WB, 12-14 ω_WB and 15-17 v_WB from the smoothed rates, 18-20 ω_WB from the raw ones
  /// (the velocities are ignored for a fixed root).
  static constexpr std::size_t kBaseRows = 21;

  /// Four samples: q, cos q and sin q one coordinate per row; rates 2 nq rows (the smoothed rates of
  /// coordinate i in row i, the raw ones in row nq + i); base kBaseRows rows. Writes output_rows()
  /// rows of four lanes to `out`. A lane with a NaN input gives NaN where that input reaches (and
  /// in the next sample's raw orbital momentum). Successive calls are successive samples: the raw
  /// orbital momentum of the first lane pairs it with the last lane of the call before (NaN for
  /// the first call).
  void Compute(LaneRows q, LaneRows cos_q, LaneRows sin_q, LaneRows rates, LaneRows base, LaneRowsOut out);

 private:
  lanes_detail::Model model_;
  // Per link, four lanes each: its pose, velocities and the CoM of the last call (kinematics_lanes.cpp).
  std::vector<double> work_;
};

}  // namespace zmpkit
