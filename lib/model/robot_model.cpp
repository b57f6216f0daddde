#include "zmpkit/model/robot_model.h"

#include <cmath>

#include <fmt/format.h>

namespace zmpkit {

std::string_view ToString(JointType type) {
  switch (type) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFree: return "free";
  }
  return "fixed";
}

std::string_view ToString(Sensor::Type type) {
  switch (type) {
    case Sensor::Type::kForceTorque: return "force_torque";
    case Sensor::Type::kGyro: return "gyro";
    case Sensor::Type::kAccelerometer: return "accelerometer";
  }
  return "force_torque";
}

int RobotModel::nq() const {
  int n = 0;
  for (const Link& link : links) n += link.joint.q_index >= 0 ? 1 : 0;
  return n;
}

int RobotModel::LinkOfCoordinate(int q_index) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].joint.q_index == q_index) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> RobotModel::CoordinateNames() const {
  std::vector<std::string> names(static_cast<std::size_t>(nq()));
  for (const Link& link : links) {
    if (link.joint.q_index >= 0 && link.joint.q_index < static_cast<int>(names.size())) {
      names[static_cast<std::size_t>(link.joint.q_index)] = link.joint.name;
    }
  }
  return names;
}

double RobotModel::TotalMass() const {
  double mass = 0.0;
  for (const Link& link : links) mass += link.mass;
  return mass;
}

int RobotModel::FindLink(std::string_view link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::FindJoint(std::string_view joint_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].joint.name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

const Sensor* RobotModel::FindSensor(std::string_view sensor_name) const {
  for (const Sensor& sensor : sensors) {
    if (sensor.name == sensor_name) return &sensor;
  }
  return nullptr;
}

const Sole* RobotModel::FindSoleOnLink(int link) const {
  for (const Sole& sole : soles) {
    if (sole.link == link) return &sole;
  }
  return nullptr;
}

std::string CheckModelInvariants(const RobotModel& model) {
  if (model.links.empty()) return "the model has no link";
  const int n = static_cast<int>(model.links.size());
  const int nq = model.nq();
  std::vector<int> q_seen(static_cast<std::size_t>(nq), 0);
  for (int i = 0; i < n; ++i) {
    const Link& link = model.links[static_cast<std::size_t>(i)];
    if (i == 0 && link.parent != -1) return "link 0 has a parent";
    if (i > 0 && (link.parent < 0 || link.parent >= i)) {
      return fmt::format("link '{}' has parent {}, expected a link before it", link.name, link.parent);
    }
    if (i > 0 && link.joint.type == JointType::kFree) {
      return fmt::format("link '{}' has a free joint but is not the root", link.name);
    }
    const bool moves = link.joint.type == JointType::kRevolute || link.joint.type == JointType::kPrismatic;
    if (moves != (link.joint.q_index >= 0)) {
      return fmt::format("joint '{}' is {} with q index {}", link.joint.name, ToString(link.joint.type),
                         link.joint.q_index);
    }
    if (moves) {
      if (link.joint.q_index >= nq) return fmt::format("joint '{}' q index out of range", link.joint.name);
      if (q_seen[static_cast<std::size_t>(link.joint.q_index)]++) {
        return fmt::format("q index {} is used twice", link.joint.q_index);
      }
      if (std::abs(link.joint.axis_J.norm() - 1.0) > 1e-9) {
        return fmt::format("joint '{}' axis is not a unit vector", link.joint.name);
      }
    }
    if (!std::isfinite(link.mass) || link.mass < 0) return fmt::format("link '{}' mass {}", link.name, link.mass);
    if (!link.I_Lcom_L.allFinite() || !link.I_Lcom_L.isApprox(link.I_Lcom_L.transpose(), 1e-9) ||
        !link.p_LLcom.allFinite()) {
      return fmt::format("link '{}' has a non-finite CoM or an unsymmetric inertia", link.name);
    }
  }
  for (const Sensor& sensor : model.sensors) {
    if (sensor.link < 0 || sensor.link >= n) return fmt::format("sensor '{}' is on no link", sensor.name);
  }
  for (const Sole& sole : model.soles) {
    if (sole.link < 0 || sole.link >= n) return fmt::format("sole '{}' is on no link", sole.name);
    // No polygon at all is a sole frame whose polygon is unknown (sole_sources.h); 1 or 2 vertices is a bug.
    if (!sole.polygon_F.empty() && sole.polygon_F.size() < 3) {
      return fmt::format("sole '{}' has 1 or 2 vertices", sole.name);
    }
  }
  return {};
}

}  // namespace zmpkit
