#include "model/urdf/sensor_elements.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace zmpkit::model_internal {
namespace {

using tinyxml2::XMLElement;

// The element's text without surrounding white space; empty for a null element.
std::string TrimmedText(const XMLElement* element) {
  const char* text = element != nullptr ? element->GetText() : nullptr;
  if (text == nullptr) return {};
  std::string_view view(text);
  const std::size_t first = view.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const std::size_t last = view.find_last_not_of(" \t\r\n");
  return std::string(view.substr(first, last - first + 1));
}

std::optional<Sensor::Type> KindOf(const XMLElement* element, const std::string& name) {
  const std::string type = ToLower(element->Attribute("type") ? element->Attribute("type") : "");
  if (type == "force_torque" || type == "force-torque" || type == "forcetorque") return Sensor::Type::kForceTorque;
  if (type == "gyro" || type == "gyroscope") return Sensor::Type::kGyro;
  if (type == "accelerometer" || type == "acc") return Sensor::Type::kAccelerometer;
  if (!type.empty() || element->FirstChildElement("camera") != nullptr || element->FirstChildElement("ray") != nullptr) {
    return std::nullopt;
  }
  // Untyped (JVRC-1): by name, and a force/torque sensor otherwise.
  const std::string lower = ToLower(name);
  if (lower.find("gyro") != std::string::npos) return Sensor::Type::kGyro;
  if (lower.find("gsensor") != std::string::npos || lower.find("accel") != std::string::npos) {
    return Sensor::Type::kAccelerometer;
  }
  return Sensor::Type::kForceTorque;
}

struct Mounting {
  int link{-1};
  RigidTransform X_LS;
  double wrench_sign{1.0};
};

// The force/torque part: which frame the readings are in and which way they point. `on_joint`
// tells a <parent joint> sensor (whose defaults are SDF's) from a <parent link> one (whose
// defaults are the <origin> and zmpkit's own direction, as JVRC-1 means them).
bool ReadForceTorque(const XMLElement* element, const std::string& name, bool on_joint, const RobotModel& model,
                     Mounting& mounting, XmlReport& report) {
  const Link& link = model.links[static_cast<std::size_t>(mounting.link)];
  const XMLElement* ft = element->FirstChildElement("force_torque");
  const XMLElement* frame_element = ft != nullptr ? ft->FirstChildElement("frame") : nullptr;
  const XMLElement* direction_element = ft != nullptr ? ft->FirstChildElement("measure_direction") : nullptr;
  const XMLElement* origin = element->FirstChildElement("origin");
  std::string frame = TrimmedText(frame_element);
  if (frame.empty()) {
    frame = on_joint ? "child" : "sensor";
    if (on_joint) {
      report.Note(element->GetLineNum(), name,
                  fmt::format("sensor '{}' names no <force_torque><frame>: its readings are taken in the frame of "
                              "joint '{}''s child link '{}' (SDF's default)",
                              name, link.joint.name, link.name));
    }
  }
  if (frame == "child") {
    mounting.X_LS = RigidTransform::Identity();
  } else if (frame == "parent") {
    if (link.parent < 0) {
      report.Error(frame_element, name,
                   fmt::format("sensor '{}': <frame>parent</frame>, but link '{}' is the root and has no parent "
                               "link; expected child or sensor",
                               name, link.name));
      return false;
    }
    mounting.X_LS = link.joint.X_PJ.inverse();
    if (link.joint.type != JointType::kFixed) {
      report.Warning(frame_element, name,
                     fmt::format("sensor '{}': <frame>parent</frame> on the moving joint '{}': the parent link's "
                                 "frame is taken where it is at q = 0 (as iDynTree does)",
                                 name, link.joint.name));
    }
  } else if (frame == "sensor") {
    // mounting.X_LS holds the <origin> already.
  } else {
    report.Error(frame_element, name,
                 fmt::format("sensor '{}': <frame>{}</frame>; expected child, parent or sensor", name, frame));
    return false;
  }
  if (origin != nullptr && frame != "sensor") {
    report.Note(origin->GetLineNum(), name,
                fmt::format("sensor '{}': <origin> ignored: with <frame>{}</frame> the readings are in the {} link's "
                            "frame",
                            name, frame, frame));
  }
  const std::string direction = TrimmedText(direction_element);
  if (direction == "child_to_parent" || (direction.empty() && !on_joint)) {
    mounting.wrench_sign = 1.0;
  } else if (direction == "parent_to_child") {
    mounting.wrench_sign = -1.0;
  } else if (direction.empty()) {
    mounting.wrench_sign = 1.0;
    report.Note(element->GetLineNum(), name,
                fmt::format("sensor '{}' names no <force_torque><measure_direction>: taken as child_to_parent "
                            "(SDF's default; the wrench link '{}' applies on its parent)",
                            name, link.name));
  } else {
    report.Error(direction_element, name,
                 fmt::format("sensor '{}': <measure_direction>{}</measure_direction>; expected child_to_parent or "
                             "parent_to_child",
                             name, direction));
    return false;
  }
  return true;
}

}  // namespace

void AddUrdfSensors(const XMLElement* robot, RobotModel& model, XmlReport& report) {
  std::vector<std::string> skipped;
  for (const XMLElement* element = robot->FirstChildElement("sensor"); element != nullptr;
       element = element->NextSiblingElement("sensor")) {
    const char* name_attribute = element->Attribute("name");
    std::string name = name_attribute != nullptr ? name_attribute : "";
    const std::optional<Sensor::Type> kind = KindOf(element, name);
    if (!kind) {
      skipped.push_back(name.empty() ? fmt::format("line {}", element->GetLineNum()) : name);
      continue;
    }
    if (name.empty()) {
      report.Error(element, "", "<sensor> has no 'name' attribute; expected the sensor's name");
      continue;
    }
    // JVRC-1's "lfsensor_SENSOR" is the lfsensor of its logs; iDynTree's "l_foot_ft_sensor" keeps
    // its whole name, as its logs do.
    constexpr std::string_view kSuffix = "_SENSOR";
    if (name.size() > kSuffix.size() && name.ends_with(kSuffix)) name.resize(name.size() - kSuffix.size());
    const XMLElement* parent = element->FirstChildElement("parent");
    const char* link_name = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* joint_name = parent != nullptr ? parent->Attribute("joint") : nullptr;
    Mounting mounting;
    const bool on_joint = link_name == nullptr && joint_name != nullptr;
    if (on_joint) {
      // A joint's sensor sits between its parent and child links; zmpkit puts it on the child,
      // the side away from the root (the foot, for a foot's sensor).
      mounting.link = model.FindJoint(joint_name);
      if (mounting.link < 0) {
        report.Error(parent, name,
                     fmt::format("sensor '{}': parent joint '{}' is not a joint of the model; expected the name of "
                                 "a <joint>",
                                 name, joint_name));
        continue;
      }
    } else if (link_name != nullptr) {
      mounting.link = model.FindLink(link_name);
      if (mounting.link < 0) {
        report.Error(parent, name,
                     fmt::format("sensor '{}': parent link '{}' is not a link of the model; expected the name of "
                                 "a <link>",
                                 name, link_name));
        continue;
      }
    } else {
      report.Error(element, name,
                   fmt::format("sensor '{}' has no <parent link=\"...\"/> or <parent joint=\"...\"/>; expected the "
                               "link it is mounted on (or the joint of a force/torque sensor)",
                               name));
      continue;
    }
    const auto X_origin = ReadOrigin(element->FirstChildElement("origin"), name, report);
    if (!X_origin) continue;
    mounting.X_LS = *X_origin;
    if (*kind == Sensor::Type::kForceTorque) {
      if (!ReadForceTorque(element, name, on_joint, model, mounting, report)) continue;
    } else if (on_joint) {
      report.Note(parent->GetLineNum(), name,
                  fmt::format("sensor '{}' is a {} on joint '{}': put on its child link '{}' at its <origin>", name,
                              ToString(*kind), joint_name, model.links[static_cast<std::size_t>(mounting.link)].name));
    }
    if (model.FindSensor(name) != nullptr) {
      report.Error(element, name, fmt::format("sensor '{}' is defined twice; expected unique sensor names", name));
      continue;
    }
    Sensor sensor;
    sensor.name = name;
    sensor.type = *kind;
    sensor.link = mounting.link;
    sensor.X_LS = mounting.X_LS;
    sensor.wrench_sign = mounting.wrench_sign;
    model.sensors.push_back(std::move(sensor));
  }
  if (!skipped.empty()) {
    report.Note(0, "",
                fmt::format("{} <sensor> element{} of kinds zmpkit does not model (cameras, rangers, ...) skipped: {}",
                            skipped.size(), skipped.size() == 1 ? "" : "s", fmt::join(skipped, ", ")));
  }
}

}  // namespace zmpkit::model_internal
