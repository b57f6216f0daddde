#include "analysis/kinematics_lanes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "analysis/vector_clones.h"
#include "zmpkit/core/assert.h"
#include "zmpkit/model/kinematics.h"

namespace zmpkit {
namespace {

using lanes_detail::Model;
using lanes_detail::Step;

constexpr std::size_t kL = KinematicsLanes::kLanes;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A link's rows in the work area (LinkRow, below).
constexpr std::size_t kLinkRows = 33;

#define ZMPKIT_LANES_INLINE inline __attribute__((always_inline))

void CopyMatrix(const Eigen::Matrix3d& from, double* to) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) to[3 * r + c] = from(r, c);
}
void CopyVector(const Eigen::Vector3d& from, double* to) {
  for (int r = 0; r < 3; ++r) to[r] = from(r);
}

lanes_detail::Attached Attach(int link, const RigidTransform& X_LA) {
  lanes_detail::Attached a{link, {}, {}};
  CopyMatrix(X_LA.R, a.R);
  CopyVector(X_LA.p, a.p);
  return a;
}

// Helpers on Double4 lanes take and give them through references (vector_clones.h: a vector's ABI
// differs between the clones) and are always inlined into the clone that calls them.
// Through a vector type of the doubles' alignment rather than std::memcpy: GCC merges a run of
// memcpys into one block copy to an array on the stack, and the vectors then live there.
using UnalignedDouble4 = double __attribute__((vector_size(32), aligned(8)));
ZMPKIT_LANES_INLINE void Load(Double4& v, const double* p) { v = *reinterpret_cast<const UnalignedDouble4*>(p); }
ZMPKIT_LANES_INLINE void Store(double* p, const Double4& v) { *reinterpret_cast<UnalignedDouble4*>(p) = v; }
ZMPKIT_LANES_INLINE void Broadcast(Double4& v, double x) { v = Double4{x, x, x, x}; }

// out = A B, A lanes, B constant (3x3 row-major each).
ZMPKIT_LANES_INLINE void TimesConstant(const Double4* A, const double* B, Double4* out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = A[3 * r] * B[c] + A[3 * r + 1] * B[3 + c] + A[3 * r + 2] * B[6 + c];
}
// out = p + A v, A lanes, v constant.
ZMPKIT_LANES_INLINE void PlusTimesConstant(const Double4* p, const Double4* A, const double* v, Double4* out) {
  for (int r = 0; r < 3; ++r) out[r] = p[r] + (A[3 * r] * v[0] + A[3 * r + 1] * v[1] + A[3 * r + 2] * v[2]);
}

// R ← R · Rot(θ) about the link frame's third axis besides A and B: columns A and B blend. The
// columns are template arguments so that R's lanes stay in registers (an index known only at run
// time would put them on the stack).
template <int A, int B>
ZMPKIT_LANES_INLINE void BlendColumns(Double4* R, const Double4& c, const Double4& s) {
  for (int r = 0; r < 3; ++r) {
    const Double4 col_a = R[3 * r + A], col_b = R[3 * r + B];
    R[3 * r + A] = c * col_a + s * col_b;
    R[3 * r + B] = c * col_b - s * col_a;
  }
}

// R ← R · Rot(axis_kind, θ) for an axis along a link-frame axis.
ZMPKIT_LANES_INLINE void RotateAboutLinkAxis(Double4* R, signed char kind, const Double4& c, const Double4& sin_angle) {
  const Double4 s = kind > 0 ? sin_angle : -sin_angle;
  switch (kind > 0 ? kind : -kind) {
    case 1: BlendColumns<1, 2>(R, c, s); break;  // about x: y and z turn
    case 2: BlendColumns<2, 0>(R, c, s); break;  // about y: z and x turn
    default: BlendColumns<0, 1>(R, c, s); break;  // about z: x and y turn
  }
}

// R ← R · Rot(axis, θ) for a general unit axis (Rodrigues: c I + s [a]× + (1 − c) a aᵀ).
ZMPKIT_LANES_INLINE void RotateAboutAxis(Double4* R, const double* axis, const Double4& c, const Double4& s) {
  const Double4 one_minus_c = 1.0 - c;
  Double4 M[9];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) M[3 * r + k] = one_minus_c * (axis[r] * axis[k]);
  for (int r = 0; r < 3; ++r) M[4 * r] += c;
  M[1] -= s * axis[2]; M[3] += s * axis[2];
  M[2] += s * axis[1]; M[6] -= s * axis[1];
  M[5] -= s * axis[0]; M[7] += s * axis[0];
  Double4 out[9];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) out[3 * r + k] = R[3 * r] * M[k] + R[3 * r + 1] * M[3 + k] + R[3 * r + 2] * M[6 + k];
  for (int i = 0; i < 9; ++i) R[i] = out[i];
}

// The link's angular momentum about its CoM, R I Rᵀ ω, added to `total`.
ZMPKIT_LANES_INLINE void AddSpin(const Step& step, const Double4* R, const Double4* w, Double4* total) {
  Double4 w_L[3], h_L[3];
  for (int c = 0; c < 3; ++c) w_L[c] = R[c] * w[0] + R[3 + c] * w[1] + R[6 + c] * w[2];  // Rᵀ ω
  if (step.principal) {
    for (int c = 0; c < 3; ++c) h_L[c] = step.I[4 * c] * w_L[c];
  } else {
    for (int r = 0; r < 3; ++r) h_L[r] = step.I[3 * r] * w_L[0] + step.I[3 * r + 1] * w_L[1] + step.I[3 * r + 2] * w_L[2];
  }
  for (int r = 0; r < 3; ++r) total[r] += R[3 * r] * h_L[0] + R[3 * r + 1] * h_L[1] + R[3 * r + 2] * h_L[2];
}

// A frame attached to a link, from the link's pose in the work area: its p (3 rows) and R (9) to `out`.
ZMPKIT_LANES_INLINE void StoreAttached(const lanes_detail::Attached& a, const double* work, LaneRowsOut out,
                                       std::size_t first_row) {
  const double* link = work + static_cast<std::size_t>(a.link) * kLinkRows * kL;
  Double4 R[9], p[3], R_WA[9], p_WA[3];
  for (int i = 0; i < 9; ++i) Load(R[i], link + i * kL);
  for (int i = 0; i < 3; ++i) Load(p[i], link + (9 + i) * kL);
  PlusTimesConstant(p, R, a.p, p_WA);
  TimesConstant(R, a.R, R_WA);
  for (int i = 0; i < 3; ++i) Store(out.row(first_row + static_cast<std::size_t>(i)), p_WA[i]);
  for (int i = 0; i < 9; ++i) Store(out.row(first_row + 3 + static_cast<std::size_t>(i)), R_WA[i]);
}

// The link's frame from its joint's: X_WL = X_WJ X_JL.
ZMPKIT_LANES_INLINE void ApplyJointToLink(const Step& step, Double4* R, Double4* p) {
  Double4 p_next[3], R_next[9];
  PlusTimesConstant(p, R, step.p_JL, p_next);
  TimesConstant(R, step.R_JL, R_next);
  for (int k = 0; k < 3; ++k) p[k] = p_next[k];
  for (int k = 0; k < 9; ++k) R[k] = R_next[k];
}

// out += a × b.
ZMPKIT_LANES_INLINE void AddCross(const Double4* a, const Double4* b, Double4* out) {
  out[0] += a[1] * b[2] - a[2] * b[1];
  out[1] += a[2] * b[0] - a[0] * b[2];
  out[2] += a[0] * b[1] - a[1] * b[0];
}

// The link rows of the work area (kLinkRows of them, four lanes each) that the passes of Pass
// share; the poses' rows come first (StoreAttached reads them).
enum LinkRow : std::size_t {
  kR = 0,          // R_WL, 9 rows row-major
  kP = 9,          // p_WL
  kCom = 12,       // the link's CoM in world (links with mass)
  kAxis = 15,      // the joint's axis in world (joints that move)
  kJoint = 18,     // the joint frame's origin in world (revolute joints)
  kW = 21,         // ω_WL from the smoothed rates
  kV = 24,         // v_WL from the smoothed rates
  kWRaw = 27,      // ω_WL from the raw rates
  kFromCom = 30,   // the link's CoM from the whole body's, of the last four samples Compute was given
};
static_assert(kLinkRows == kFromCom + 3, "the work area holds every row of a link");

ZMPKIT_LANES_INLINE void LoadRows(Double4* v, const double* link, std::size_t first, int count) {
  for (int k = 0; k < count; ++k) Load(v[k], link + (first + static_cast<std::size_t>(k)) * kL);
}
ZMPKIT_LANES_INLINE void StoreRows(double* link, std::size_t first, const Double4* v, int count) {
  for (int k = 0; k < count; ++k) Store(link + (first + static_cast<std::size_t>(k)) * kL, v[k]);
}
ZMPKIT_LANES_INLINE void StoreRows(LaneRowsOut out, std::size_t first, const Double4* v, int count) {
  for (int k = 0; k < count; ++k) Store(out.row(first + static_cast<std::size_t>(k)), v[k]);
}

// Passes over the links, each with fewer vectors alive at once than one pass doing all of it
// would hold (16 AVX2 registers): the poses (and the whole-body CoM), the velocities, then each of
// the momenta. Each pass reads what the one before left in the work area.
ZMPKIT_VECTOR_CLONES void Pass(const Model& model, double* work, LaneRows q, LaneRows cos_q, LaneRows sin_q,
                               LaneRows rates, LaneRows base, std::size_t nq, LaneRowsOut out) {
  const auto row_of = [work](std::size_t link) { return work + link * kLinkRows * kL; };
  Double4 mass_moment[3] = {};  // Σ m p_com
  for (std::size_t i = 0; i < model.steps.size(); ++i) {
    const Step& step = model.steps[i];
    double* link = row_of(i);
    Double4 R[9], p[3];
    if (i == 0) {
      if (model.free_root) {
        for (int k = 0; k < 9; ++k) Load(R[k], base.row(static_cast<std::size_t>(k)));
        for (int k = 0; k < 3; ++k) Load(p[k], base.row(static_cast<std::size_t>(9 + k)));
      } else {
        for (int k = 0; k < 9; ++k) Broadcast(R[k], model.root_R[k]);
        for (int k = 0; k < 3; ++k) Broadcast(p[k], model.root_p[k]);
      }
    } else {
      const double* parent = row_of(static_cast<std::size_t>(step.parent));
      Double4 R_WP[9], p_WP[3];
      LoadRows(R_WP, parent, kR, 9);
      LoadRows(p_WP, parent, kP, 3);
      PlusTimesConstant(p_WP, R_WP, step.p_PJ, p);
      if (step.rotated_PJ) {
        TimesConstant(R_WP, step.R_PJ, R);
      } else {
        for (int k = 0; k < 9; ++k) R[k] = R_WP[k];
      }
      if (step.type == JointType::kRevolute || step.type == JointType::kPrismatic) {
        // The axis in world, R_WP axis_P: the joint's own motion leaves it in place.
        Double4 axis_W[3];
        for (int r = 0; r < 3; ++r) {
          axis_W[r] = R_WP[3 * r] * step.axis_P[0] + R_WP[3 * r + 1] * step.axis_P[1] + R_WP[3 * r + 2] * step.axis_P[2];
        }
        StoreRows(link, kAxis, axis_W, 3);
      }
      if (step.type == JointType::kRevolute) {
        StoreRows(link, kJoint, p, 3);
        const auto index = static_cast<std::size_t>(step.q_index);
        Double4 c, s;
        Load(c, cos_q.row(index));
        Load(s, sin_q.row(index));
        if (step.axis_kind != 0) {
          RotateAboutLinkAxis(R, step.axis_kind, c, s);
        } else {
          RotateAboutAxis(R, step.axis_J, c, s);
        }
      } else if (step.type == JointType::kPrismatic) {
        Double4 qi;
        Load(qi, q.row(static_cast<std::size_t>(step.q_index)));
        for (int r = 0; r < 3; ++r) {
          p[r] += R[3 * r] * (step.axis_J[0] * qi) + R[3 * r + 1] * (step.axis_J[1] * qi) + R[3 * r + 2] * (step.axis_J[2] * qi);
        }
      }
    }
    // As CalcForwardKinematics: the offset applies to the root too.
    if (step.has_X_JL) ApplyJointToLink(step, R, p);
    StoreRows(link, kR, R, 9);
    StoreRows(link, kP, p, 3);
    if (step.mass == 0.0) continue;
    Double4 p_com[3];
    PlusTimesConstant(p, R, step.p_LLcom, p_com);
    for (int k = 0; k < 3; ++k) mass_moment[k] += step.mass * p_com[k];
    StoreRows(link, kCom, p_com, 3);
  }
  Double4 com[3];
  for (int k = 0; k < 3; ++k) {
    if (model.total_mass > 0) {
      com[k] = mass_moment[k] / model.total_mass;
    } else {
      Broadcast(com[k], kNaN);
    }
  }
  StoreRows(out, KinematicsLanes::com_row(), com, 3);

  // The velocities, as CalcLinkVelocities: v = v_P + ω_P × (p − p_P), plus the joint's own motion, a
  // turn (ω += axis_W q̇, v += axis_W q̇ × (p − p_J)) or a slide (v += axis_W q̇). The base's velocities
  // are its link's; a fixed root does not move. From the smoothed rates ω and v; from the raw ones
  // ω alone (the raw orbital momentum below comes from the positions).
  for (std::size_t i = 0; i < model.steps.size(); ++i) {
    const Step& step = model.steps[i];
    double* link = row_of(i);
    Double4 w[3] = {}, v[3] = {}, w_raw[3] = {};
    if (i == 0) {
      if (model.free_root) {
        for (int k = 0; k < 3; ++k) Load(w[k], base.row(static_cast<std::size_t>(12 + k)));
        for (int k = 0; k < 3; ++k) Load(v[k], base.row(static_cast<std::size_t>(15 + k)));
        for (int k = 0; k < 3; ++k) Load(w_raw[k], base.row(static_cast<std::size_t>(18 + k)));
      } else {
        for (int k = 0; k < 3; ++k) Broadcast(w[k], 0.0), Broadcast(v[k], 0.0), Broadcast(w_raw[k], 0.0);
      }
    } else {
      const double* parent = row_of(static_cast<std::size_t>(step.parent));
      Double4 p[3], lever[3];
      LoadRows(w, parent, kW, 3);
      LoadRows(v, parent, kV, 3);
      LoadRows(w_raw, parent, kWRaw, 3);
      LoadRows(p, link, kP, 3);
      LoadRows(lever, parent, kP, 3);
      for (int k = 0; k < 3; ++k) lever[k] = p[k] - lever[k];
      AddCross(w, lever, v);
      if (step.type == JointType::kRevolute || step.type == JointType::kPrismatic) {
        Double4 axis_W[3], rate, rate_raw;
        const auto index = static_cast<std::size_t>(step.q_index);
        LoadRows(axis_W, link, kAxis, 3);
        Load(rate, rates.row(index));
        Load(rate_raw, rates.row(nq + index));
        if (step.type == JointType::kRevolute) {
          Double4 from_joint[3], turn[3];
          LoadRows(from_joint, link, kJoint, 3);
          for (int k = 0; k < 3; ++k) {
            from_joint[k] = p[k] - from_joint[k];
            turn[k] = axis_W[k] * rate;
            w[k] += turn[k];
            w_raw[k] += axis_W[k] * rate_raw;
          }
          AddCross(turn, from_joint, v);
        } else {
          for (int k = 0; k < 3; ++k) v[k] += axis_W[k] * rate;
        }
      }
    }
    StoreRows(link, kW, w, 3);
    StoreRows(link, kV, v, 3);
    StoreRows(link, kWRaw, w_raw, 3);
  }

  // From the smoothed rates: Σ m v_com and the orbital momentum about the base, Σ m (p_com − p_B) ×
  // v_com, moved to the CoM below.
  Double4 p_B[3], linear[3] = {}, orbital[3] = {};
  LoadRows(p_B, row_of(0), kP, 3);
  for (std::size_t i = 0; i < model.steps.size(); ++i) {
    const Step& step = model.steps[i];
    if (step.mass == 0.0) continue;
    const double* link = row_of(i);
    Double4 w[3], momentum[3], lever[3], p[3];
    LoadRows(w, link, kW, 3);
    LoadRows(momentum, link, kV, 3);
    LoadRows(lever, link, kCom, 3);
    LoadRows(p, link, kP, 3);
    for (int k = 0; k < 3; ++k) p[k] = lever[k] - p[k];
    AddCross(w, p, momentum);  // v_com = v + ω × (p_com − p)
    for (int k = 0; k < 3; ++k) {
      momentum[k] *= step.mass;
      linear[k] += momentum[k];
      lever[k] -= p_B[k];
    }
    AddCross(lever, momentum, orbital);
  }
  // About the CoM: Σ m (p − p_B) × v − (p_CoM − p_B) × Σ m v.
  Double4 com_from_base[3], shift[3] = {};
  for (int k = 0; k < 3; ++k) com_from_base[k] = com[k] - p_B[k];
  AddCross(com_from_base, linear, shift);
  for (int k = 0; k < 3; ++k) orbital[k] -= shift[k];
  StoreRows(out, KinematicsLanes::orbital_row(0), orbital, 3);
  Double4 com_velocity[3];
  for (int k = 0; k < 3; ++k) {
    if (model.total_mass > 0) {
      com_velocity[k] = linear[k] / model.total_mass;
    } else {
      Broadcast(com_velocity[k], kNaN);
    }
  }
  StoreRows(out, KinematicsLanes::com_velocity_row(), com_velocity, 3);

  // The spin, from each set of rates.
  for (int set = 0; set < 2; ++set) {
    Double4 spin[3] = {};
    for (std::size_t i = 0; i < model.steps.size(); ++i) {
      const Step& step = model.steps[i];
      if (step.mass == 0.0) continue;
      const double* link = row_of(i);
      Double4 R[9], w[3];
      LoadRows(R, link, kR, 9);
      LoadRows(w, link, set == 0 ? kW : kWRaw, 3);
      AddSpin(step, R, w, spin);
    }
    StoreRows(out, KinematicsLanes::spin_row(set), spin, 3);
  }

  // The raw orbital momentum between each sample and the one before, Σ m r(k − 1) × r(k) / dt with
  // r = p_com − p_CoM (the one before the first lane is the last lane of the last call): its
  // difference is Eq.4's orbital term from central differences of the links' positions, exactly
  // (kinematics_lanes.h).
  Double4 between[3] = {};
  const double per_step = 1.0 / model.dt;
  for (std::size_t i = 0; i < model.steps.size(); ++i) {
    const Step& step = model.steps[i];
    if (step.mass == 0.0) continue;
    double* link = row_of(i);
    Double4 r[3], last[3], before[3];
    LoadRows(r, link, kCom, 3);
    LoadRows(last, link, kFromCom, 3);
    for (int k = 0; k < 3; ++k) {
      r[k] -= com[k];
      // Lane 3 of `last` and lanes 0-2 of r: each lane's sample before (element by element, which
      // GCC and Clang both turn into shuffles; their shuffle builtins differ).
      const double scale = step.mass * per_step;
      before[k] = Double4{last[k][3] * scale, r[k][0] * scale, r[k][1] * scale, r[k][2] * scale};
    }
    AddCross(before, r, between);
    StoreRows(link, kFromCom, r, 3);
  }
  StoreRows(out, KinematicsLanes::orbital_row(1), between, 3);

  for (std::size_t f = 0; f < model.feet.size(); ++f) {
    StoreAttached(model.feet[f].sensor, work, out, KinematicsLanes::foot_row(f));
  }
}

}  // namespace

KinematicsLanes::KinematicsLanes(const RobotModel& model, std::vector<int> foot_sensors, double dt) {
  ZMPKIT_DEMAND(std::isfinite(dt) && dt > 0.0);
  model_.dt = dt;
  model_.free_root = !model.links.empty() && model.links[0].joint.type == JointType::kFree;
  const RigidTransform root = model.links.empty() ? RigidTransform{} : model.links[0].joint.X_PJ;
  CopyMatrix(root.R, model_.root_R);
  CopyVector(root.p, model_.root_p);
  // The scalar pass's classification of each joint axis (axis-aligned or general), used as it is.
  const KinematicsData scalar = MakeKinematicsData(model);
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    const Joint& joint = link.joint;
    Step step{};
    CopyMatrix(joint.X_PJ.R, step.R_PJ);
    CopyVector(joint.X_PJ.p, step.p_PJ);
    CopyVector(joint.axis_J, step.axis_J);
    CopyVector(joint.X_PJ.R * joint.axis_J, step.axis_P);
    CopyMatrix(joint.X_JL.R, step.R_JL);
    CopyVector(joint.X_JL.p, step.p_JL);
    CopyVector(link.p_LLcom, step.p_LLcom);
    CopyMatrix(link.I_Lcom_L, step.I);
    step.mass = link.mass;
    step.parent = link.parent;
    step.q_index = joint.q_index;
    step.type = joint.type;
    step.axis_kind = scalar.steps[i].axis_kind;
    step.rotated_PJ = !joint.X_PJ.R.isIdentity(0.0);
    step.has_X_JL = !joint.X_JL.R.isIdentity(0.0) || !joint.X_JL.p.isZero(0.0);
    const Eigen::Matrix3d& I = link.I_Lcom_L;
    step.principal = I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 0) == 0.0 && I(1, 2) == 0.0 && I(2, 0) == 0.0 && I(2, 1) == 0.0;
    // A joint that turns must have its coordinate; one without (a locked joint) moves nothing.
    if ((step.type == JointType::kRevolute || step.type == JointType::kPrismatic) && step.q_index < 0) {
      step.type = JointType::kFixed;
    }
    ZMPKIT_DEMAND(i == 0 || (step.parent >= 0 && static_cast<std::size_t>(step.parent) < i));
    model_.steps.push_back(step);
  }
  model_.total_mass = model.TotalMass();
  model_.nq = static_cast<std::size_t>(model.nq());
  for (const int index : foot_sensors) {
    ZMPKIT_DEMAND(index >= 0 && static_cast<std::size_t>(index) < model.sensors.size());
    const Sensor& sensor = model.sensors[static_cast<std::size_t>(index)];
    model_.feet.push_back({Attach(sensor.link, sensor.X_LS)});
  }
  work_.assign(model.links.size() * kLinkRows * kLanes, 0.0);
  // No sample before the first: its raw orbital momentum is NaN.
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    double* from_com = work_.data() + (i * kLinkRows + kFromCom) * kLanes;
    std::fill(from_com, from_com + 3 * kLanes, kNaN);
  }
}

void KinematicsLanes::Compute(LaneRows q, LaneRows cos_q, LaneRows sin_q, LaneRows rates, LaneRows base,
                              LaneRowsOut out) {
  Pass(model_, work_.data(), q, cos_q, sin_q, rates, base, model_.nq, out);
}

}  // namespace zmpkit
