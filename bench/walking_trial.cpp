#include "walking_trial.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace zmpkit::bench {
namespace {

Channel MakeChannel(Role role, std::string qualifier, std::vector<std::string> names, Eigen::MatrixXd values) {
  Channel c;
  c.key = {role, std::move(qualifier)};
  c.series = Series::FromValues(std::move(names), std::move(values));
  return c;
}

}  // namespace

std::optional<Trial> MakeWalkingTrial(const std::shared_ptr<const RobotModel>& model, double seconds, double rate_hz) {
  const auto n = static_cast<Eigen::Index>(seconds * rate_hz);
  const Eigen::Index nq = model->nq();
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  TimeBase time;
  Eigen::MatrixXd q(nq, n), p(3, n), rpy(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    time.t.push_back(t);
    for (Eigen::Index j = 0; j < nq; ++j) q(j, k) = 0.2 * std::sin(2 * std::numbers::pi * (0.5 + 0.05 * j) * t + j);
    p.col(k) = Eigen::Vector3d(0.2 * t, 0.03 * std::sin(std::numbers::pi * t),
                               0.7 + 0.01 * std::sin(2 * std::numbers::pi * t));
    rpy.col(k) = Eigen::Vector3d(0.02 * std::sin(std::numbers::pi * t), 0.01, 0.05 * std::sin(0.5 * t));
  }
  TrialBuilder builder("bench");
  builder.SetTime(std::move(time)).SetModel(model);
  builder.AddChannel(MakeChannel(Role::kJointPositions, "", model->CoordinateNames(), q));
  builder.AddChannel(MakeChannel(Role::kBasePosition, "", {"x", "y", "z"}, p));
  builder.AddChannel(MakeChannel(Role::kBaseRpy, "", {"roll", "pitch", "yaw"}, rpy));
  const double weight = model->TotalMass() * 9.80665;
  int foot = 0;
  for (const Sensor& sensor : model->sensors) {
    if (sensor.type != Sensor::Type::kForceTorque) continue;
    Eigen::MatrixXd force(3, n), moment(3, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double phase = std::fmod(static_cast<double>(k) / rate_hz + 0.5 * foot, 1.0);
      const double load = phase < 0.4 ? 0.0 : weight * std::sin(std::numbers::pi * (phase - 0.4) / 0.6);
      force.col(k) = Eigen::Vector3d(0.05 * load + noise(rng), noise(rng), load + noise(rng));
      moment.col(k) = Eigen::Vector3d(0.01 * load + 0.05 * noise(rng), -0.02 * load + 0.05 * noise(rng),
                                      0.05 * noise(rng));
    }
    builder.AddChannel(MakeChannel(Role::kFootForce, sensor.name, {"x", "y", "z"}, force));
    builder.AddChannel(MakeChannel(Role::kFootMoment, sensor.name, {"x", "y", "z"}, moment));
    ++foot;
  }
  CollectingSink sink;
  return builder.Build(sink);
}

}  // namespace zmpkit::bench
