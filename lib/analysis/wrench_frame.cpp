#include "zmpkit/analysis/wrench_frame.h"

#include <fmt/format.h>

namespace zmpkit {

std::optional<WrenchFrame> ParseWrenchFrame(std::string_view frame, std::string_view sensor, std::string& problem) {
  if (frame.empty() || frame == "sensor" || frame == sensor) return WrenchFrame{};
  if (frame == "world_at_sensor") return WrenchFrame{WrenchFrame::Kind::kWorldAtSensor, {}};
  if (frame == "W" || frame == "world") return WrenchFrame{WrenchFrame::Kind::kWorld, {}};
  if (frame.starts_with("link:") && frame.size() > 5) return WrenchFrame{WrenchFrame::Kind::kLink, std::string(frame.substr(5))};
  problem = fmt::format("wrench frame \"{}\" of {}, expected sensor (the default: the sensor frame), link:<the sensor's "
                        "link>, world_at_sensor (world axes, moment about the sensor's origin) or W (world axes, "
                        "moment about the world origin)",
                        frame, sensor.empty() ? std::string_view("a foot sensor") : sensor);
  return std::nullopt;
}

std::string Describe(const WrenchFrame& frame) {
  switch (frame.kind) {
    case WrenchFrame::Kind::kSensor: return "sensor frame";
    case WrenchFrame::Kind::kLink: return "link frame " + frame.link;
    case WrenchFrame::Kind::kWorldAtSensor: return "world axes at the sensor";
    case WrenchFrame::Kind::kWorld: return "world (moment about the origin)";
  }
  return {};
}

void ExpressWrenchInSensorFrame(const Channel& force, const Channel& moment, const WrenchFrame& frame,
                                const RigidTransform& X_LS, const FootMotion& motion, Channel& F_S, Channel& M_S) {
  const std::size_t n = force.series.size();
  const auto N = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd f(3, N), m(3, N);
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    Eigen::Vector3d F, M;
    for (std::size_t i = 0; i < 3; ++i) {
      F[static_cast<Eigen::Index>(i)] = force.series.value(i, k);
      M[static_cast<Eigen::Index>(i)] = moment.series.value(i, k);
    }
    Eigen::Matrix3d R_WS;
    for (int i = 0; i < 9; ++i) R_WS(i / 3, i % 3) = motion.R_WS(i, K);
    const Eigen::Vector3d p_WS = motion.p_WS.col(K);
    switch (frame.kind) {
      case WrenchFrame::Kind::kSensor: break;
      case WrenchFrame::Kind::kLink:  // M about the sensor origin, in link axes: M_L − p_LS × F_L
        M = X_LS.R.transpose() * (M - X_LS.p.cross(F));
        F = X_LS.R.transpose() * F;
        break;
      case WrenchFrame::Kind::kWorldAtSensor:
        F = R_WS.transpose() * F;
        M = R_WS.transpose() * M;
        break;
      case WrenchFrame::Kind::kWorld:  // about the world origin: M_WS = M_WO − p_WS × F_W
        M = R_WS.transpose() * (M - p_WS.cross(F));
        F = R_WS.transpose() * F;
        break;
    }
    f.col(K) = F;
    m.col(K) = M;
  }
  F_S = Channel{force.key, std::string(), force.source, Series::FromValues(force.series.component_names(), std::move(f))};
  M_S = Channel{moment.key, std::string(), moment.source, Series::FromValues(moment.series.component_names(), std::move(m))};
}

}  // namespace zmpkit
