#include "sim/trial_output.h"

#include <cstdint>
#include <functional>

#include <fmt/format.h>

namespace zmpkit::sim {

namespace {

using Extract = std::function<double(const LogSample&, std::size_t component)>;

Channel MakeChannel(const SimResult& result, Role role, std::string qualifier, std::string frame,
                    std::vector<std::string> components, const Extract& extract) {
  const std::size_t n = result.log.size();
  Eigen::MatrixXd values(static_cast<Eigen::Index>(components.size()), static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t c = 0; c < components.size(); ++c) {
      values(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(k)) = extract(result.log[k], c);
    }
  }
  Channel channel;
  channel.key = {role, std::move(qualifier)};
  channel.frame = std::move(frame);
  channel.source = "zmpkit simulate (MuJoCo)";
  channel.series = Series::FromValues(std::move(components), std::move(values));
  return channel;
}

const std::vector<std::string> kXyz = {"x", "y", "z"};

}  // namespace

std::optional<Trial> MakeTrial(const SimResult& result, const std::string& name,
                               std::shared_ptr<const RobotModel> model, DiagnosticSink& sink) {
  TrialBuilder builder(name);
  TimeBase time;
  for (const LogSample& s : result.log) {
    time.t.push_back(s.t);
    time.stamp_ns.push_back(static_cast<std::int64_t>(std::llround(s.t * 1e9)));
  }
  builder.SetTime(std::move(time));
  const auto add = [&](Role role, std::string qualifier, std::string frame, std::vector<std::string> components,
                       const Extract& extract) {
    builder.AddChannel(MakeChannel(result, role, std::move(qualifier), std::move(frame), std::move(components), extract));
  };
  add(Role::kJointPositions, "", "", result.joint_names, [](const LogSample& s, std::size_t c) { return s.q_meas[c]; });
  add(Role::kJointTorques, "", "", result.joint_names, [](const LogSample& s, std::size_t c) { return s.tau[c]; });
  add(Role::kBasePosition, "", "W", kXyz, [](const LogSample& s, std::size_t c) { return s.p_WB[static_cast<int>(c)]; });
  add(Role::kBaseRpy, "", "W", {"roll", "pitch", "yaw"},
      [](const LogSample& s, std::size_t c) { return s.rpy_WB[static_cast<int>(c)]; });
  const char* const sensor[kSides] = {"lfsensor", "rfsensor"};
  for (std::size_t f = 0; f < kSides; ++f) {
    add(Role::kFootForce, sensor[f], sensor[f], kXyz,
        [f](const LogSample& s, std::size_t c) { return s.F_S[f][static_cast<int>(c)]; });
    add(Role::kFootMoment, sensor[f], sensor[f], kXyz,
        [f](const LogSample& s, std::size_t c) { return s.M_S[f][static_cast<int>(c)]; });
  }
  add(Role::kPlannedZmp, "", "W", kXyz, [](const LogSample& s, std::size_t c) { return s.zmp_planned[static_cast<int>(c)]; });
  add(Role::kPlannedCom, "", "W", kXyz, [](const LogSample& s, std::size_t c) { return s.com_planned[static_cast<int>(c)]; });
  for (std::size_t f = 0; f < kSides; ++f) {
    add(Role::kPlannedContact, sensor[f], "", {"contact"},
        [f](const LogSample& s, std::size_t) { return s.contact_planned[f] ? 1.0 : 0.0; });
  }
  // Per-foot CoP qualified by the sole's name where the model has one (else the foot link's).
  const char* const foot_link[kSides] = {"LLEG_ANKLE_R", "RLEG_ANKLE_R"};
  for (std::size_t f = 0; f < kSides; ++f) {
    std::string sole_name = foot_link[f];
    if (model) {
      if (const Sole* sole = model->FindSoleOnLink(model->FindLink(foot_link[f])); sole && !sole->name.empty()) {
        sole_name = sole->name;
      }
    }
    add(Role::kTrueCop, sole_name, "W", kXyz, [f](const LogSample& s, std::size_t c) { return s.cop_true[f][static_cast<int>(c)]; });
  }
  add(Role::kTrueCop, "", "W", kXyz, [](const LogSample& s, std::size_t c) { return s.cop_true_both[static_cast<int>(c)]; });
  add(Role::kTrueCom, "", "W", kXyz, [](const LogSample& s, std::size_t c) { return s.com_true[static_cast<int>(c)]; });
  for (std::size_t f = 0; f < kSides; ++f) {
    add(Role::kLinkPosition, foot_link[f], "W", kXyz,
        [f](const LogSample& s, std::size_t c) { return s.p_WAnkle[f][static_cast<int>(c)]; });
  }
  add(Role::kOther, "q_command", "", result.joint_names, [](const LogSample& s, std::size_t c) { return s.q_cmd[c]; });
  add(Role::kOther, "base_position_ref", "W", kXyz,
      [](const LogSample& s, std::size_t c) { return s.p_WB_ref[static_cast<int>(c)]; });
  add(Role::kOther, "pattern_zmp", "W", kXyz, [](const LogSample& s, std::size_t c) { return s.zmp_pattern[static_cast<int>(c)]; });
  add(Role::kOther, "sensor_zmp", "W", kXyz, [](const LogSample& s, std::size_t c) { return s.zmp_sensor[static_cast<int>(c)]; });
  add(Role::kOther, "stabilizer_offset", "W", {"x", "y"},
      [](const LogSample& s, std::size_t c) { return s.stabilizer_offset[static_cast<int>(c)]; });
  add(Role::kOther, "true_normal_force", "W", {"lfsensor", "rfsensor"},
      [](const LogSample& s, std::size_t c) { return s.fz_true[c]; });
  if (model) builder.SetModel(std::move(model));
  TrialSettings settings;
  settings.gravity = result.gravity;
  builder.SetSettings(settings);
  return builder.Build(sink, name);
}

}  // namespace zmpkit::sim
