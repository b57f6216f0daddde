#pragma once
// lib/analysis only. The kinematics the analysis needs at every sample, for four samples at once:
// one sample per vector lane (vector_clones.h), so that the AVX2 copy does in one instruction what
// the scalar forward pass (zmpkit/model/kinematics.h) does in four. Per sample it gives
//   - every massive link's CoM in world, and the whole-body CoM;
//   - the links' spin Σ R I Rᵀ ω (each massive link's angular momentum about its own CoM, the term the
//     full multi-body ZMP differentiates), for two sets of joint rates at once (smoothed and raw);
//   - each foot's sensor pose and sole pose.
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

/// What a foot's poses come from: the model's sensor and sole (-1 when the foot has none).
struct LaneFoot {
  int sensor_index;
  int sole_index;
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
  int massive_slot;  // b for massive link b, -1 for a massless link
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
  bool has_sole;
  Attached sole;
};
struct Model {
  bool free_root;
  double root_R[9];  // a fixed root's pose (its joint's X_PJ)
  double root_p[3];
  double total_mass;
  std::vector<Step> steps;
  std::vector<Foot> feet;
  std::size_t massive_links;
  std::size_t nq;
};
}  // namespace lanes_detail

class KinematicsLanes {
 public:
  static constexpr std::size_t kLanes = 4;

  /// For `model`, the CoMs and spin of `massive_links` (in that order; the whole-body CoM counts every
  /// link with mass) and the poses of `feet`.
  KinematicsLanes(const RobotModel& model, std::vector<int> massive_links, std::vector<LaneFoot> feet);

  /// Row layout of Compute's output, four doubles per row.
  std::size_t link_com_row(std::size_t b) const { return 3 * b; }  ///< x, y, z of massive link b
  std::size_t com_row() const { return 3 * model_.massive_links; }  ///< x, y, z of the whole body
  std::size_t spin_row(int set) const { return com_row() + 3 + 3 * static_cast<std::size_t>(set); }
  /// Foot f's sensor position (3 rows), sensor rotation (9, row-major R00 R01 .. R22), sole position
  /// (3) and sole rotation (9): NaN rows for a foot without a sole.
  std::size_t foot_row(std::size_t f) const { return spin_row(2) + 24 * f; }
  std::size_t output_rows() const { return foot_row(model_.feet.size()); }

  /// The base pose and angular velocity of four samples, inputs to Compute: rows 0-8 R_WB row-major,
  /// 9-11 p_WB, 12-14 ω_WB from the smoothed rates, 15-17 from the raw ones (ignored for a fixed root).
  static constexpr std::size_t kBaseRows = 18;

  /// Four samples: q, cos q and sin q one coordinate per row; rates 2 nq rows (the smoothed rates of
  /// coordinate i in row i, the raw ones in row nq + i); base kBaseRows rows. Writes output_rows()
  /// rows of four lanes to `out`. A lane with a NaN input gives NaN where that input reaches.
  void Compute(LaneRows q, LaneRows cos_q, LaneRows sin_q, LaneRows rates, LaneRows base, double* out);

 private:
  lanes_detail::Model model_;
  // Per link, four lanes each: R (9 rows), p (3), spin ω (3 from the smoothed rates, 3 from the raw).
  std::vector<double> work_;
};

}  // namespace zmpkit
