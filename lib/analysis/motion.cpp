#include "zmpkit/analysis/motion.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstring>
#include <string_view>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "analysis/kinematics_lanes.h"
#include "analysis/logged_rates.h"
#include "analysis/sincos.h"
#include "analysis/vector_clones.h"
#include "zmpkit/core/assert.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/model/kinematics.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The base's pose and velocities for `count` samples, into KinematicsLanes' base rows (kBaseRows,
// a column per sample): R = Rz(yaw) Ry(pitch) Rx(roll) from the angles' sines and cosines (rows
// roll, pitch, yaw), p, ω = ẏaw e_z + Rz ṗitch e_y + Rz Ry ṙoll e_x and v = ṗ from the smoothed
// rates, and ω from the raw ones. Straight-line arithmetic per sample, on rows a sample per column.
template <typename Rows>
void BaseRows(const Rows& sin_rpy, const Rows& cos_rpy, const Rows& p, const Rows& rpy_dot, const Rows& rpy_dot_raw,
              const Rows& p_dot, const Rows* omega_W, Eigen::Index count, Rows& base) {
  for (Eigen::Index j = 0; j < count; ++j) {
    const double sr = sin_rpy(0, j), cr = cos_rpy(0, j), sp = sin_rpy(1, j), cp = cos_rpy(1, j);
    const double sy = sin_rpy(2, j), cy = cos_rpy(2, j);
    base(0, j) = cy * cp;
    base(1, j) = cy * sp * sr - sy * cr;
    base(2, j) = cy * sp * cr + sy * sr;
    base(3, j) = sy * cp;
    base(4, j) = sy * sp * sr + cy * cr;
    base(5, j) = sy * sp * cr - cy * sr;
    base(6, j) = -sp;
    base(7, j) = cp * sr;
    base(8, j) = cp * cr;
    for (int r = 0; r < 3; ++r) base(9 + r, j) = p(r, j);
    const Rows* rates[2] = {&rpy_dot, &rpy_dot_raw};
    const Eigen::Index omega_row[2] = {12, 18};
    for (int set = 0; set < 2; ++set) {
      const double roll_dot = (*rates[set])(0, j), pitch_dot = (*rates[set])(1, j), yaw_dot = (*rates[set])(2, j);
      base(omega_row[set], j) = -sy * pitch_dot + cy * cp * roll_dot;
      base(omega_row[set] + 1, j) = cy * pitch_dot + sy * cp * roll_dot;
      base(omega_row[set] + 2, j) = yaw_dot - sp * roll_dot;
    }
    for (int r = 0; r < 3; ++r) base(15 + r, j) = p_dot(r, j);
    // A logged angular velocity (--derivatives) in place of the one from the angles' rates.
    if (omega_W != nullptr) {
      for (int r = 0; r < 3; ++r) base(12 + r, j) = (*omega_W)(r, j);
    }
  }
}

struct BaseSeries {
  bool fixed{false};
  SeriesRows p;    // 3 x n
  SeriesRows rpy;  // 3 x n, unwrapped
  std::string source;
};

std::optional<BaseSeries> ReadBase(const Trial& trial, const RobotModel& model, DiagnosticSink& sink,
                                   const std::string& path) {
  BaseSeries base;
  const bool model_floats = !model.links.empty() && model.links[0].joint.type == JointType::kFree;
  if (trial.settings().fixed_base || !model_floats) {
    base.fixed = true;
    base.source = trial.settings().fixed_base ? "fixed (trial setting)" : "fixed (the model's root is not free)";
    return base;
  }
  const std::size_t n = trial.size();
  const std::optional<BaseChannels> channels = FindBaseChannels(trial, model, sink, path);
  if (!channels) return std::nullopt;
  const Channel* position = channels->position;
  const Channel* rpy = channels->rpy;
  const Channel* quaternion = channels->quaternion;
  base.p.resize(3, static_cast<Eigen::Index>(n));
  base.rpy.resize(3, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    for (int i = 0; i < 3; ++i) base.p(i, static_cast<Eigen::Index>(k)) = position->series.value(static_cast<std::size_t>(i), k);
    if (rpy != nullptr) {
      for (int i = 0; i < 3; ++i) base.rpy(i, static_cast<Eigen::Index>(k)) = rpy->series.value(static_cast<std::size_t>(i), k);
    } else {
      const Eigen::VectorXd w = quaternion->series.sample(k);
      base.rpy.col(static_cast<Eigen::Index>(k)) =
          w.allFinite() ? RotationToRpy(QuaternionWxyzToRotation(w(0), w(1), w(2), w(3))) : Eigen::Vector3d::Constant(kNaN);
    }
  }
  for (int i = 0; i < 3; ++i) UnwrapAngles(std::span<double>(base.rpy.row(i).data(), n));
  base.source = rpy != nullptr ? "base_position + base_rpy" : "base_position + base_quaternion";
  return base;
}

// rows(j, k) = columns(component[j], k) for the components' rows and the columns' samples:
// sample-major values one series per row. A block of samples at a time, so that both sides are
// read and written in stretches, the next stretch of each row asked for ahead (PrefetchRange: the
// block copies here walk dozens of rows side by side, more streams than the hardware prefetcher
// follows).
void CopyTransposed(const Eigen::MatrixXd& columns, std::span<const int> component, SeriesRows& rows) {
  constexpr Eigen::Index kBlock = 64;
  const auto count = static_cast<Eigen::Index>(component.size());
  for (Eigen::Index first = 0; first < columns.cols(); first += kBlock) {
    const Eigen::Index end = std::min(first + kBlock, columns.cols());
    for (Eigen::Index j = 0; j < count; ++j) {
      const Eigen::Index c = component[static_cast<std::size_t>(j)];
      PrefetchRange(&rows(j, 0) + end, static_cast<std::size_t>(kBlock));
      for (Eigen::Index k = first; k < end; ++k) rows(j, k) = columns(c, k);
    }
  }
}

// How many samples the kinematics loop prepares at once (their angles' sines and cosines in one
// vectorised pass, their rates and base poses), a multiple of KinematicsLanes::kLanes.
constexpr Eigen::Index kBlockSamples = 64;

// Where each of KinematicsLanes' output rows goes: a row of the motion's row-major outputs (each row
// one series over the trial), so four samples' lanes are four neighbouring values of it and go out
// as one 32-byte copy. Rows in KinematicsLanes' order.
class MotionRows {
 public:
  MotionRows(TrialMotion& motion, const KinematicsLanes& lanes) : row_(lanes.output_rows()) {
    const auto place = [this](std::size_t first, SeriesRows& rows) {
      for (Eigen::Index r = 0; r < rows.rows(); ++r) row_[first + static_cast<std::size_t>(r)] = rows.row(r).data();
    };
    place(lanes.com_row(), motion.p_WCom);
    place(lanes.spin_row(0), motion.spin_W);
    place(lanes.spin_row(1), motion.spin_raw_W);
    place(lanes.orbital_row(0), motion.orbital_W);
    place(lanes.orbital_row(1), motion.orbital_raw_W);
    place(lanes.com_velocity_row(), motion.v_WCom);
    for (std::size_t f = 0; f < motion.foot_motion.size(); ++f) {
      FootMotion& fm = motion.foot_motion[f];
      const std::size_t first = lanes.foot_row(f);
      place(first, fm.p_WS);
      place(first + 3, fm.R_WS);
    }
  }

  // Samples K .. K + count - 1 from the first `count` columns of each row of `block` (one output
  // row per row): a stretch of each output at a time, rather than four samples of every output
  // after each call, which would write to all the rows at once.
  template <typename Block>
  void Store(Eigen::Index K, Eigen::Index count, const Block& block) {
    for (std::size_t r = 0; r < row_.size(); ++r) {
      PrefetchRange(row_[r] + K + count, static_cast<std::size_t>(count));  // the next block's
      std::copy_n(block.row(static_cast<Eigen::Index>(r)).data(), count, row_[r] + K);
    }
  }
  // Sample K is unknown: NaN in every output.
  void SetUnknown(Eigen::Index K) {
    for (double* row : row_) row[K] = kNaN;
  }

 private:
  std::vector<double*> row_;
};

}  // namespace

std::optional<BaseChannels> FindBaseChannels(const Trial& trial, const RobotModel& model, DiagnosticSink& sink,
                                             const std::string& path) {
  BaseChannels channels{trial.Find(Role::kBasePosition), trial.Find(Role::kBaseRpy), nullptr};
  if (channels.rpy == nullptr) channels.quaternion = trial.Find(Role::kBaseQuaternion);
  if (channels.position == nullptr || (channels.rpy == nullptr && channels.quaternion == nullptr)) {
    sink.Error(path, 0, 0,
               fmt::format("the model '{}' has a floating base but the trial has no {}; expected base_position and "
                           "base_rpy or base_quaternion (or the trial setting fixed_base)",
                           model.name, channels.position == nullptr ? "base position" : "base orientation"));
    return std::nullopt;
  }
  return channels;
}

std::optional<std::vector<int>> MapJointComponents(const RobotModel& model, const Channel* q_channel,
                                                   DiagnosticSink& sink, const std::string& path) {
  const std::vector<std::string> names = model.CoordinateNames();
  std::vector<int> component(names.size(), -1);
  if (names.empty()) return component;
  if (q_channel == nullptr) {
    sink.Error(path, 0, 0, fmt::format("the trial has no joint positions, and the model '{}' has {} joints to place",
                                       model.name, names.size()));
    return std::nullopt;
  }
  const std::vector<std::string>& logged = q_channel->series.component_names();
  std::vector<std::string> missing;
  for (std::size_t j = 0; j < names.size(); ++j) {
    auto it = std::find(logged.begin(), logged.end(), names[j]);
    if (it != logged.end()) {
      component[j] = static_cast<int>(it - logged.begin());
    } else {
      missing.push_back(names[j]);
    }
  }
  if (!missing.empty()) {
    sink.Error(path, 0, 0, fmt::format("{} of the model's {} joints are not in the joint positions: {}; "
                                       "expected every joint by name (or hold them: --missing-joints zero, or a manifest's fixed_joints:)",
                                       missing.size(), names.size(), fmt::join(missing, ", ")));
    return std::nullopt;
  }
  return component;
}

std::vector<std::span<const double>> RowsToRead(const SeriesRows& rows, Eigen::Index first, Eigen::Index count) {
  ZMPKIT_DEMAND(first >= 0 && count >= 0 && first + count <= rows.rows());
  std::vector<std::span<const double>> spans;
  spans.reserve(static_cast<std::size_t>(count));
  for (Eigen::Index r = first; r < first + count; ++r) {
    spans.emplace_back(rows.row(r).data(), static_cast<std::size_t>(rows.cols()));
  }
  return spans;
}

std::vector<std::span<const double>> RowsToRead(const SeriesRows& rows) { return RowsToRead(rows, 0, rows.rows()); }

std::vector<std::span<double>> RowsToWrite(SeriesRows& rows) {
  std::vector<std::span<double>> spans;
  spans.reserve(static_cast<std::size_t>(rows.rows()));
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    spans.emplace_back(rows.row(r).data(), static_cast<std::size_t>(rows.cols()));
  }
  return spans;
}

std::vector<FootGeometry> FindFeet(const Trial& trial, const RobotModel& model) {
  std::vector<FootGeometry> feet;
  KinematicsData data = MakeKinematicsData(model);
  const std::vector<double> q(static_cast<std::size_t>(model.nq()), 0.0);
  const RigidTransform X_WB = DefaultBasePose(model);
  CalcForwardKinematics(model, X_WB, q, data);
  std::vector<double> y_in_base;
  for (std::size_t s = 0; s < model.sensors.size(); ++s) {
    const Sensor& sensor = model.sensors[s];
    if (sensor.type != Sensor::Type::kForceTorque) continue;
    if (trial.Find(Role::kFootForce, sensor.name) == nullptr || trial.Find(Role::kFootMoment, sensor.name) == nullptr) continue;
    FootGeometry foot;
    foot.sensor = sensor.name;
    foot.sensor_index = static_cast<int>(s);
    foot.moment_source = trial.Find(Role::kFootMoment, sensor.name)->source;
    // A sole frame without a polygon (a model that names l_sole but draws no sole) is no sole here.
    if (const Sole* sole = model.FindSoleOnLink(sensor.link); sole != nullptr && sole->polygon_F.size() >= 3) {
      foot.sole = sole->name;
      foot.sole_index = static_cast<int>(sole - model.soles.data());
    }
    const Link& link = model.links[static_cast<std::size_t>(sensor.link)];
    const Eigen::Vector3d p_SLcom = sensor.X_LS.inverse() * link.p_LLcom;
    if (link.mass > 0.0 && p_SLcom.z() < 0.0) {
      foot.mass_below_sensor_kg = link.mass;
      foot.p_ScomBelow_S = p_SLcom;
    }
    const RigidTransform X_WS = CalcSensorPose(model, data, sensor);
    y_in_base.push_back((X_WB.inverse() * X_WS.p).y());
    feet.push_back(foot);
  }
  // The side of each foot: what the manifest said, else what a name says.
  for (FootGeometry& foot : feet) {
    const Sensor& sensor = model.sensors[static_cast<std::size_t>(foot.sensor_index)];
    const Sole* sole = foot.sole_index >= 0 ? &model.soles[static_cast<std::size_t>(foot.sole_index)] : nullptr;
    const std::string& link = model.links[static_cast<std::size_t>(sensor.link)].name;
    if (!sensor.side.empty()) {
      foot.side = sensor.side, foot.side_source = sensor.side_origin;
    } else if (sole && !sole->side.empty()) {
      foot.side = sole->side, foot.side_source = sole->side_origin;
    } else if (const std::string side = SideFromName(sensor.name); !side.empty()) {
      foot.side = side, foot.side_source = fmt::format("sensor name '{}'", sensor.name);
    } else if (const std::string sole_side = sole ? SideFromName(sole->name) : std::string(); !sole_side.empty()) {
      foot.side = sole_side, foot.side_source = fmt::format("sole name '{}'", sole->name);
    } else if (const std::string link_side = SideFromName(link); !link_side.empty()) {
      foot.side = link_side, foot.side_source = fmt::format("link name '{}'", link);
    }
  }
  std::vector<std::size_t> undecided;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    if (feet[i].side.empty()) undecided.push_back(i);
  }
  if (undecided.size() == 1 && feet.size() == 2) {
    FootGeometry& foot = feet[undecided[0]];
    const FootGeometry& other = feet[1 - undecided[0]];
    foot.side = other.side == "left" ? "right" : "left";
    foot.side_source = fmt::format("the other foot ({}) is {}", other.sensor, other.side);
  } else if (!undecided.empty()) {
    // The last resort: left is the foot furthest to +y in the base frame, at the model's default
    // pose. A robot whose base frame has x backward gets its feet swapped: the analysis warns.
    std::sort(undecided.begin(), undecided.end(), [&](std::size_t a, std::size_t b) { return y_in_base[a] > y_in_base[b]; });
    for (std::size_t i = 0; i < undecided.size(); ++i) {
      FootGeometry& foot = feet[undecided[i]];
      const bool left = undecided.size() == 1 ? y_in_base[undecided[i]] > 0.0 : i == 0;
      foot.side = left ? "left" : "right";
      foot.side_guessed = true;
      foot.side_source = fmt::format("+y heuristic (y = {:.3f} m in the base frame at q = 0)", y_in_base[undecided[i]]);
    }
  }
  for (FootGeometry& foot : feet) foot.left = foot.side == "left";
  std::stable_sort(feet.begin(), feet.end(), [](const FootGeometry& a, const FootGeometry& b) { return a.left && !b.left; });
  return feet;
}

std::string SideFromName(std::string_view name) {
  // Tokens: split at anything not a letter or digit, and at a lower-to-upper case change (LeftFoot).
  std::vector<std::string> tokens(1);
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      if (!tokens.back().empty()) tokens.emplace_back();
      continue;
    }
    if (std::isupper(c) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1])) && !tokens.back().empty()) {
      tokens.emplace_back();
    }
    tokens.back() += static_cast<char>(std::tolower(c));
  }
  if (tokens.back().empty()) tokens.pop_back();
  if (tokens.empty()) return {};
  static constexpr std::string_view kParts[] = {"leg", "foot", "f", "fs", "fsensor", "ft", "fsr", "sole", "ankle"};
  const auto side_of_first = [&](char letter) {
    const std::string& first = tokens.front();
    if (first.size() == 1) return first[0] == letter;
    if (first[0] != letter) return false;
    if (first.starts_with(letter == 'l' ? "left" : "right")) return true;
    return std::find(std::begin(kParts), std::end(kParts), std::string_view(first).substr(1)) != std::end(kParts);
  };
  const bool left = side_of_first('l') || std::find(tokens.begin(), tokens.end(), "left") != tokens.end();
  const bool right = side_of_first('r') || std::find(tokens.begin(), tokens.end(), "right") != tokens.end();
  if (left == right) return {};
  return left ? "left" : "right";
}

std::optional<double> UniformStep(const TimeBase& time, DiagnosticSink& sink, const std::string& path) {
  if (time.size() < 2) {
    sink.Error(path, 0, 0, fmt::format("the trial has {} sample{}; the analysis needs at least 2", time.size(),
                                       time.size() == 1 ? "" : "s"));
    return std::nullopt;
  }
  const double dt = (time.t.back() - time.t.front()) / static_cast<double>(time.size() - 1);
  for (std::size_t k = 1; k < time.size(); ++k) {
    const double step = time.t[k] - time.t[k - 1];
    if (std::abs(step - dt) > kUniformStepTolerance * dt) {
      sink.Error(path, 0, 0,
                 fmt::format("the time base is not uniform: the step before t = {:.6f} s is {:.6g} s against a mean of "
                             "{:.6g} s; the analysis expects one step within {} % (zmpkit's importers put an irregular "
                             "log onto a uniform grid, or one at --resample HZ: a trial built another way must be "
                             "uniform)",
                             time.t[k], step, dt, 100 * kUniformStepTolerance));
      return std::nullopt;
    }
  }
  return dt;
}

std::optional<TrialMotion> ComputeTrialMotion(const Trial& trial, const Differentiator& differentiator,
                                              DiagnosticSink& sink, const std::string& path,
                                              const Differentiator* base_differentiator,
                                              DerivativeSource source) {
  const Differentiator& base_rates = base_differentiator != nullptr ? *base_differentiator : differentiator;
  if (!trial.model()) {
    sink.Error(path, 0, 0, "the trial names no robot model; the reference ZMP and the feet's poses need one "
                           "(give it with --model)");
    return std::nullopt;
  }
  const RobotModel& model = *trial.model();
  const std::size_t n = trial.size();
  const auto N = static_cast<Eigen::Index>(n);
  const Channel* q_channel = trial.Find(Role::kJointPositions);
  std::optional<std::vector<int>> q_component = MapJointComponents(model, q_channel, sink, path);
  if (!q_component) return std::nullopt;
  std::optional<BaseSeries> base = ReadBase(trial, model, sink, path);
  if (!base) return std::nullopt;

  TrialMotion motion;
  motion.dt = differentiator.dt();
  motion.base_source = base->source;
  motion.feet = FindFeet(trial, model);

  motion.total_mass = model.TotalMass();
  // The outputs first, before any temporary: a process analysing trial after trial then finds room
  // for them in the heap the last analysis freed rather than in fresh pages, which cost a page
  // fault each on first touch. Every column is written below, unknown samples as NaN.
  motion.p_WCom.resize(3, N);
  for (SeriesRows* momentum : {&motion.spin_W, &motion.spin_raw_W, &motion.orbital_W, &motion.orbital_raw_W, &motion.v_WCom}) {
    momentum->resize(3, N);
  }
  motion.valid.assign(n, 0);
  motion.foot_motion.resize(motion.feet.size());
  for (FootMotion& fm : motion.foot_motion) {
    fm.p_WS.resize(3, N);
    fm.R_WS.resize(9, N);
  }

  // Joint positions in model order, and their rates: the smoothed ones in rows 0 .. nq - 1, the raw
  // ones below, each row a series of n samples. The logged positions are one sample per column; the
  // filters want one joint per row: the positions go into the smoothed rows, where the smoothed
  // rates then replace them.
  const auto nq = static_cast<Eigen::Index>(model.nq());
  SeriesRows rates(2 * nq, N);
  if (nq > 0) CopyTransposed(q_channel->series.values(), *q_component, rates);
  std::vector<std::span<double>> smoothed_rates, raw_rates;
  for (Eigen::Index j = 0; j < nq; ++j) {
    smoothed_rates.emplace_back(rates.row(j).data(), n);
    raw_rates.emplace_back(rates.row(nq + j).data(), n);
    differentiator.RawDerivative(smoothed_rates.back(), 1, raw_rates.back());
  }
  const std::vector<std::span<const double>> positions(smoothed_rates.begin(), smoothed_rates.end());
  differentiator.DerivativeRows(positions, 1, smoothed_rates);
  // The base's angular velocity from its angles' rates, and its velocity (smoothed: the raw orbital
  // momentum comes from positions).
  SeriesRows rpy_dot, rpy_dot_raw, p_dot;
  if (!base->fixed) {
    for (SeriesRows* rows : {&rpy_dot, &rpy_dot_raw, &p_dot}) rows->resize(3, N);
    base_rates.DerivativeRows(RowsToRead(base->rpy), 1, RowsToWrite(rpy_dot));
    base_rates.DerivativeRows(RowsToRead(base->p), 1, RowsToWrite(p_dot));
    for (int i = 0; i < 3; ++i) {
      base_rates.RawDerivative({base->rpy.row(i).data(), n}, 1, {rpy_dot_raw.row(i).data(), n});
    }
  }

  // Logged velocities in place of the differentiated ones (--derivatives), each compared with the
  // differentiated one first, so the user sees a lag or a filter in the log.
  LoggedRates logged = ReadLoggedRates(trial, model, source, !base->fixed, sink, path);
  motion.derivative_notes = std::move(logged.notes);
  if (logged.joints.logged) {
    const SeriesRows differentiated = rates.topRows(nq);
    CompareRates(logged.joint, differentiated, motion.dt, logged.joints);
    rates.topRows(nq) = logged.joint;
  }
  SeriesRows omega_W;  // the logged base angular velocity in world, when there is one
  if (!base->fixed) {
    if (logged.base_linear.logged) {
      CompareRates(logged.base_v_W, p_dot, motion.dt, logged.base_linear);
      p_dot = logged.base_v_W;
    }
    if (logged.base_angular.logged) {
      SeriesRows omega_differentiated(3, N);
      omega_W.resize(3, N);
      for (Eigen::Index k = 0; k < N; ++k) {
        const double roll = base->rpy(0, k), pitch = base->rpy(1, k), yaw = base->rpy(2, k);
        const double sp = std::sin(pitch), cp = std::cos(pitch), sy = std::sin(yaw), cy = std::cos(yaw);
        const double rd = rpy_dot(0, k), pd = rpy_dot(1, k), yd = rpy_dot(2, k);
        omega_differentiated.col(k) = Eigen::Vector3d(-sy * pd + cy * cp * rd, cy * pd + sy * cp * rd, yd - sp * rd);
        const Eigen::Vector3d w = logged.base_omega.col(k);
        omega_W.col(k) = logged.omega_in_base ? Eigen::Vector3d(RpyToRotation(roll, pitch, yaw) * w) : w;
      }
      CompareRates(omega_W, omega_differentiated, motion.dt, logged.base_angular);
    }
  }
  if (nq > 0) motion.derivative_choices.push_back(logged.joints);
  if (!base->fixed) {
    motion.derivative_choices.push_back(logged.base_linear);
    motion.derivative_choices.push_back(logged.base_angular);
  }
  motion.com_velocity_logged = logged.joints.logged || logged.base_linear.logged || logged.base_angular.logged;

  // One sample per column (no channel when the model has no joints).
  const Eigen::MatrixXd* const q_logged = nq > 0 ? &q_channel->series.values() : nullptr;
  // A block of samples, one per column, one coordinate per row (each row's four neighbouring samples
  // are one KinematicsLanes lane vector): the joint positions with their cosines and sines (computed
  // for the whole block in one vectorised pass, sincos.h), and the base's pose and velocities.
  using BlockRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  BlockRows q_block = BlockRows::Zero(nq, kBlockSamples), cos_block = q_block, sin_block = q_block;
  BlockRows base_block = BlockRows::Zero(KinematicsLanes::kBaseRows, kBlockSamples);
  BlockRows rpy_block = BlockRows::Zero(3, kBlockSamples), sin_rpy = rpy_block, cos_rpy = rpy_block;
  BlockRows p_block = rpy_block, rpy_dot_block = rpy_block, rpy_dot_raw_block = rpy_block;
  BlockRows p_dot_block = rpy_block, omega_block = rpy_block;
  BlockRows rate_block = BlockRows::Zero(2 * nq, kBlockSamples);
  if (base->fixed) {
    // The root's own pose (its joint's X_PJ, which KinematicsLanes takes for a root that is not
    // free) and no turning: the rows stay as set here.
    const RigidTransform X_WB = DefaultBasePose(model);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) base_block.row(3 * r + c).setConstant(X_WB.R(r, c));
      base_block.row(9 + r).setConstant(X_WB.p(r));
    }
  }
  std::vector<int> foot_sensors;
  for (const FootGeometry& foot : motion.feet) foot_sensors.push_back(foot.sensor_index);
  KinematicsLanes lanes(model, foot_sensors, motion.dt);
  MotionRows outputs(motion, lanes);
  BlockRows out_block = BlockRows::Zero(static_cast<Eigen::Index>(lanes.output_rows()), kBlockSamples);
  std::vector<unsigned char> known(kBlockSamples);
  Eigen::Matrix<double, 1, kBlockSamples> finite_test;
  const auto rows_at = [](const BlockRows& m, Eigen::Index j) {
    return LaneRows{m.size() > 0 ? m.data() + j : nullptr, static_cast<std::size_t>(kBlockSamples)};
  };
  for (Eigen::Index first = 0; first < N; first += kBlockSamples) {
    const Eigen::Index count = std::min(kBlockSamples, N - first);
    for (Eigen::Index i = 0; i < nq; ++i) {
      const Eigen::Index component = (*q_component)[static_cast<std::size_t>(i)];
      for (Eigen::Index j = 0; j < count; ++j) q_block(i, j) = (*q_logged)(component, first + j);
    }
    const auto values = static_cast<std::size_t>(q_block.size());
    SinCos({q_block.data(), values}, {sin_block.data(), values}, {cos_block.data(), values});
    if (!base->fixed) {
      // An unknown base angle gives NaN through every pose of its sample, which is then unknown anyway.
      rpy_block.leftCols(count) = base->rpy.middleCols(first, count);
      const auto angles = static_cast<std::size_t>(rpy_block.size());
      SinCos({rpy_block.data(), angles}, {sin_rpy.data(), angles}, {cos_rpy.data(), angles});
      p_block.leftCols(count) = base->p.middleCols(first, count);
      rpy_dot_block.leftCols(count) = rpy_dot.middleCols(first, count);
      rpy_dot_raw_block.leftCols(count) = rpy_dot_raw.middleCols(first, count);
      p_dot_block.leftCols(count) = p_dot.middleCols(first, count);
      if (omega_W.size() > 0) omega_block.leftCols(count) = omega_W.middleCols(first, count);
      BaseRows(sin_rpy, cos_rpy, p_block, rpy_dot_block, rpy_dot_raw_block, p_dot_block,
               omega_W.size() > 0 ? &omega_block : nullptr, count, base_block);
    }
    // The block's rates side by side: the lanes below then read 2 nq neighbouring rows of the
    // block, which stay in cache, rather than 2 nq rows of the trial, which the prefetcher cannot
    // follow all at once (each a stream of its own).
    for (Eigen::Index r = 0; r < 2 * nq; ++r) {
      // The next block's.
      PrefetchRange(rates.row(r).data() + first + count, static_cast<std::size_t>(kBlockSamples));
      rate_block.row(r).head(count) = rates.row(r).segment(first, count);
    }
    // A sample is known when its coordinates and base pose are all finite: x − x is 0 for a finite
    // x and NaN otherwise, summed down the block's rows a row at a time (which vectorises, where a
    // test down each column would not).
    finite_test.setZero();
    const auto add_rows = [&](const BlockRows& rows) {
      for (Eigen::Index i = 0; i < rows.rows(); ++i) {
        finite_test.head(count) += rows.row(i).head(count) - rows.row(i).head(count);
      }
    };
    add_rows(q_block);
    if (!base->fixed) {
      add_rows(p_block);
      add_rows(rpy_block);
    }
    for (Eigen::Index j = 0; j < count; ++j) known[static_cast<std::size_t>(j)] = finite_test(j) == 0.0;
    for (Eigen::Index j = 0; j < count; j += KinematicsLanes::kLanes) {
      lanes.Compute(rows_at(q_block, j), rows_at(cos_block, j), rows_at(sin_block, j), rows_at(rate_block, j),
                    rows_at(base_block, j), LaneRowsOut{out_block.data() + j, static_cast<std::size_t>(kBlockSamples)});
    }
    outputs.Store(first, count, out_block);
    for (Eigen::Index j = 0; j < count; ++j) {
      if (known[static_cast<std::size_t>(j)]) {
        motion.valid[static_cast<std::size_t>(first + j)] = 1;
        continue;
      }
      ++motion.invalid_samples;
      outputs.SetUnknown(first + j);
    }
  }
  return motion;
}

}  // namespace zmpkit
