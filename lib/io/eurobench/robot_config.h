#pragma once
// The Eurobench humanoid benchmark's `robot.yaml` (eurobench/eb_hum_bench, tests/reemc_conf):
// the robot model's file, the base's six columns, the feet and their soles. What eb_hum_bench
// reads from it, and how (environment.py's Robot and FootContact):
//   robotmodel, modelpath  the model file (modelpath is relative to eb_hum_bench's checkout)
//   base_link              the six base columns, translations then z-y-x angles: R = Rz·Ry·Rx
//   foot_l, foot_r         the feet, by the CSV's joint name (leg_left_6_joint: the RBDL body
//                          leg_left_6_link, as eb_hum_bench's body map turns _link into _joint)
//   sole_pos               the point of each foot, in its link frame, at which ftl/ftr's wrench is
//                          given (world-aligned axes: cop.py uses the forces as they are, with
//                          that point's world position)
//   sole_shape_l/_r        the sole's corners, 3-D points in the foot's link frame
//   gravity, mass, leg_length, torso_link
// Every value is checked where it is read; errors name robot.yaml's line.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::io::eurobench {

struct RobotConfig {
  std::filesystem::path path;
  std::string robot_name;
  std::string model_file;       ///< `robotmodel`, as written
  std::string model_path;       ///< `modelpath`, as written (may be empty)
  int model_line{0};
  std::array<std::string, 6> base_columns{};  ///< tx, ty, tz, rz, ry, rx
  bool has_base_columns{false};
  std::string foot_l, foot_r;   ///< joint names as the CSV spells them
  int foot_l_line{0}, foot_r_line{0};
  Eigen::Vector3d sole_pos{Eigen::Vector3d::Zero()};
  std::vector<Eigen::Vector3d> sole_shape_l, sole_shape_r;
  int sole_l_line{0}, sole_r_line{0};
  std::optional<Eigen::Vector3d> gravity;
  int gravity_line{0};
  std::optional<double> mass;
  int mass_line{0};
};

/// Reads robot.yaml; nullopt after errors (each at its line).
std::optional<RobotConfig> ReadRobotConfig(const std::filesystem::path& path, DiagnosticSink& sink);

}  // namespace zmpkit::io::eurobench
