#include "zmpkit/analysis/logged_links.h"

#include <cmath>
#include <optional>
#include <span>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "zmpkit/core/assert.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/model/kinematics.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// How many names a note spells out before it says how many more there are.
constexpr std::size_t kNamesShown = 5;

// The base pose and joint positions of one sample, read as ComputeTrialMotion reads them (the same
// channels, the same preference of roll-pitch-yaw over a quaternion, the same fixed-base rule), so
// that the kinematics here agree with the analysis's to rounding.
class LoggedConfiguration {
 public:
  LoggedConfiguration(const Trial& trial, const RobotModel& model)
      : model_(model), q_(static_cast<std::size_t>(model.nq()), 0.0) {
    q_channel_ = trial.Find(Role::kJointPositions);
    // ComputeTrialMotion succeeded on this trial, so neither can fail here: a sink that forgets.
    CountingSink unused;
    std::optional<std::vector<int>> components = MapJointComponents(model, q_channel_, unused, {});
    ZMPKIT_DEMAND_MSG(components.has_value(), "the trial's motion was computed, so its joints map");
    q_component_ = std::move(*components);
    fixed_ = trial.settings().fixed_base || !model.floating_base();
    if (fixed_) {
      X_WB_ = DefaultBasePose(model);
    } else {
      std::optional<BaseChannels> base = FindBaseChannels(trial, model, unused, {});
      ZMPKIT_DEMAND_MSG(base.has_value(), "the trial's motion was computed, so its base channels exist");
      base_ = *base;
    }
  }

  // Forward kinematics of sample k into `data`. @pre the motion is known at k.
  void Kinematics(std::size_t k, KinematicsData& data) {
    for (std::size_t i = 0; i < q_.size(); ++i) {
      q_[i] = q_channel_->series.value(static_cast<std::size_t>(q_component_[i]), k);
    }
    if (!fixed_) {
      for (int i = 0; i < 3; ++i) X_WB_.p(i) = base_.position->series.value(static_cast<std::size_t>(i), k);
      if (base_.rpy != nullptr) {
        X_WB_.R = RpyToRotation(base_.rpy->series.value(0, k), base_.rpy->series.value(1, k),
                                base_.rpy->series.value(2, k));
      } else {
        // Through roll-pitch-yaw, as the motion goes: a quaternion logged a little off unit length
        // then gives the same rotation here as there.
        const Eigen::VectorXd w = base_.quaternion->series.sample(k);
        X_WB_.R = RpyToRotation(RotationToRpy(QuaternionWxyzToRotation(w(0), w(1), w(2), w(3))));
      }
    }
    CalcForwardKinematics(model_, X_WB_, q_, data);
  }

 private:
  const RobotModel& model_;
  const Channel* q_channel_{nullptr};
  std::vector<int> q_component_;
  bool fixed_{false};
  BaseChannels base_;
  RigidTransform X_WB_;
  std::vector<double> q_;
};

// "a, b, c, d, e and 3 more": a note names a handful, not a model's every link.
std::string SomeNames(const std::vector<std::string>& names) {
  if (names.size() <= kNamesShown) return fmt::format("{}", fmt::join(names, ", "));
  return fmt::format("{} and {} more", fmt::join(names.begin(), names.begin() + kNamesShown, ", "),
                     names.size() - kNamesShown);
}

// The logged position of channel `channel` at sample k, NaN when any coordinate is masked.
Eigen::Vector3d LoggedPoint(const Channel& channel, std::size_t k) {
  const Eigen::Vector3d p(channel.series.value(0, k), channel.series.value(1, k), channel.series.value(2, k));
  return p.allFinite() ? p : Eigen::Vector3d::Constant(kNaN);
}

// Eq.4 at each sample from point masses whose coordinates are rows 3j .. 3j + 2 of `p` and `a`
// (row-major, a sample per column), with the reference ZMPs' rule for undefined samples.
ZmpSeries Eq4OfPointMasses(const std::vector<double>& masses, const SeriesRows& p, const SeriesRows& a,
                           const ReferenceZmpOptions& options, double min_vertical) {
  const Eigen::Index n = p.cols();
  const std::size_t count = masses.size();
  std::vector<Eigen::Vector3d> p_WI(count), a_WI(count);
  ZmpSeries out;
  out.p.resize(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    double vertical = 0.0;
    for (std::size_t j = 0; j < count; ++j) {
      const auto row = static_cast<Eigen::Index>(3 * j);
      p_WI[j] = {p(row, k), p(row + 1, k), p(row + 2, k)};
      a_WI[j] = {a(row, k), a(row + 1, k), a(row + 2, k)};
      vertical += masses[j] * (a_WI[j].z() + options.gravity);
    }
    // The reference ZMPs' rule (ComputeReferenceZmps): undefined below the minimum vertical force.
    Eigen::Vector2d zmp = Eigen::Vector2d::Constant(kNaN);
    if (std::isfinite(vertical) && vertical >= min_vertical) {
      zmp = MultiBodyZmp(masses, p_WI, a_WI, Eigen::Vector3d::Zero(), options.plane_z, options.gravity);
    }
    if (!zmp.allFinite()) {
      zmp.setConstant(kNaN);
      ++out.undefined;
    }
    out.p.col(k) = zmp;
  }
  return out;
}

}  // namespace

LoggedLinks AnalyzeLoggedLinks(const Trial& trial, const TrialMotion& motion, const Differentiator& differentiator,
                               const ReferenceZmpOptions& options, DiagnosticSink& sink, const std::string& path) {
  LoggedLinks out;
  // Nothing logged, nothing to do: no kinematics are run (the benchmark's trial takes this way).
  std::vector<const Channel*> channels;
  for (const Channel& channel : trial.channels()) {
    if (channel.key.role == Role::kLinkPosition) channels.push_back(&channel);
  }
  if (channels.empty()) return out;
  ZMPKIT_DEMAND_MSG(trial.model() != nullptr, "the trial's motion was computed, so it has a model");
  const RobotModel& model = *trial.model();
  const std::size_t n = trial.size();

  // Which link each channel logs; channels of links the model lacks are named and skipped.
  std::vector<int> link_of_check;
  std::vector<const Channel*> check_channel;
  std::vector<const Channel*> channel_of_link(model.links.size(), nullptr);
  for (const Channel* channel : channels) {
    const std::string& name = channel->key.qualifier;
    const int link = model.FindLink(name);
    if (link < 0 || channel->series.components() < 3) {
      sink.Warning(path, 0, 0,
                   link < 0 ? fmt::format("the channel link_position:{} ({}) names the link '{}', which the model '{}' "
                                          "does not have: it is skipped",
                                          name, channel->source, name, model.name)
                            : fmt::format("the channel link_position:{} ({}) has {} components, expected x, y, z: it is "
                                          "skipped",
                                          name, channel->source, channel->series.components()));
      out.skipped_channels.push_back(name);
      continue;
    }
    link_of_check.push_back(link);
    check_channel.push_back(channel);
    channel_of_link[static_cast<std::size_t>(link)] = channel;
    out.checks.push_back({name, 0, 0, kNaN, kNaN, kNaN});
  }

  // Eq.4 from the logged origins needs every massive link's; the massive links in model order.
  std::vector<int> massive;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    if (!(model.links[i].mass > 0.0)) continue;
    massive.push_back(static_cast<int>(i));
    if (channel_of_link[i] == nullptr) out.unlogged_massive_links.push_back(model.links[i].name);
  }
  const bool eq4 = out.unlogged_massive_links.empty() && !massive.empty();

  // One pass of the kinematics over the samples where the motion is known: the distances of the
  // logged origins from the kinematics', and the CoMs from the logged origins (rows 3j .. 3j + 2 for
  // massive link j).
  SeriesRows com;
  if (eq4) com.setConstant(static_cast<Eigen::Index>(3 * massive.size()), static_cast<Eigen::Index>(n), kNaN);
  std::vector<double> sum_squares(out.checks.size(), 0.0);
  if (!out.checks.empty()) {
    LoggedConfiguration configuration(trial, model);
    KinematicsData data = MakeKinematicsData(model);
    for (std::size_t k = 0; k < n; ++k) {
      if (!motion.valid[k]) {
        for (LoggedLinkCheck& check : out.checks) ++check.skipped;
        continue;
      }
      configuration.Kinematics(k, data);
      for (std::size_t c = 0; c < out.checks.size(); ++c) {
        LoggedLinkCheck& check = out.checks[c];
        const Eigen::Vector3d logged = LoggedPoint(*check_channel[c], k);
        if (!logged.allFinite()) {
          ++check.skipped;
          continue;
        }
        const double distance = (logged - data.X_WL[static_cast<std::size_t>(link_of_check[c])].p).norm();
        ++check.compared;
        sum_squares[c] += distance * distance;
        if (!(distance <= check.max_m)) {  // the first, or a larger one (max_m starts NaN)
          check.max_m = distance;
          check.max_time_s = trial.time().t[k];
        }
      }
      for (std::size_t j = 0; eq4 && j < massive.size(); ++j) {
        const auto link = static_cast<std::size_t>(massive[j]);
        const Eigen::Vector3d p_WLcom = LoggedPoint(*channel_of_link[link], k) + data.X_WL[link].R * model.links[link].p_LLcom;
        com.col(static_cast<Eigen::Index>(k)).segment<3>(static_cast<Eigen::Index>(3 * j)) = p_WLcom;
      }
    }
    for (std::size_t c = 0; c < out.checks.size(); ++c) {
      LoggedLinkCheck& check = out.checks[c];
      if (check.compared > 0) check.rms_m = std::sqrt(sum_squares[c] / static_cast<double>(check.compared));
    }
  }

  if (eq4) {
    // As the kinematics' path treats the whole-body CoM (ComputeReferenceZmps): smoothed then
    // differentiated twice, and raw by central second differences; NaN samples split the runs.
    std::vector<double> masses;
    for (int link : massive) masses.push_back(model.links[static_cast<std::size_t>(link)].mass);
    SeriesRows smoothed(com.rows(), com.cols()), acc(com.rows(), com.cols()), acc_raw(com.rows(), com.cols());
    const std::vector<std::span<const double>> raw = RowsToRead(com);
    differentiator.SmoothRows(raw, RowsToWrite(smoothed));
    const std::vector<std::span<const double>> smooth = RowsToRead(smoothed);
    const std::vector<std::span<double>> acc_rows = RowsToWrite(acc), acc_raw_rows = RowsToWrite(acc_raw);
    for (std::size_t r = 0; r < raw.size(); ++r) {
      differentiator.DifferentiateSmoothed(smooth[r], 2, acc_rows[r]);
      differentiator.RawDerivative(raw[r], 2, acc_raw_rows[r]);
    }
    const double min_vertical = options.min_vertical_force_ratio * motion.total_mass * options.gravity;
    out.eq4 = Eq4OfPointMasses(masses, smoothed, acc, options, min_vertical);
    out.eq4_raw = Eq4OfPointMasses(masses, com, acc_raw, options, min_vertical);
    out.has_eq4 = true;
  }

  std::vector<std::string> checked;
  for (const LoggedLinkCheck& check : out.checks) checked.push_back(check.link);
  const std::string what =
      checked.empty() ? std::string("the trial's link_position channels name no link of the model")
                      : fmt::format("the trial logs the position{} of {} link{} ({}), checked against the model's "
                                    "kinematics (logged_links in metrics.json)",
                                    checked.size() == 1 ? "" : "s", checked.size(), checked.size() == 1 ? "" : "s",
                                    SomeNames(checked));
  if (out.has_eq4) {
    sink.Note(path, 0, 0, fmt::format("{}; every massive link is logged, so Eq.4 is also computed from the logged "
                                      "origins (zmp_eq4_logged, zmp_eq4_logged_raw), each link's CoM offset turned "
                                      "by the kinematics' orientation",
                                      what));
  } else if (massive.empty()) {
    sink.Note(path, 0, 0, fmt::format("{}; the model has no link with mass, so there is no Eq.4 to compute from them",
                                      what));
  } else {
    sink.Note(path, 0, 0, fmt::format("{}; {} of the model's {} massive links {} no logged position ({}), so Eq.4 "
                                      "comes from the kinematics alone",
                                      what, out.unlogged_massive_links.size(), massive.size(),
                                      out.unlogged_massive_links.size() == 1 ? "has" : "have",
                                      SomeNames(out.unlogged_massive_links)));
  }
  return out;
}

}  // namespace zmpkit
