#pragma once
// Internal: the URDF loader's <sensor> elements. URDF itself has none; what is read is the
// extension iDynTree and urdfdom's sensor parser define, as generated URDFs (iCub's) and JVRC-1
// write it: top-level <sensor name type> with <parent link/> and <origin/>, or for a
// force/torque sensor <parent joint/> and <force_torque><frame/><measure_direction/></force_torque>.
// Sensors inside <gazebo> blocks are Gazebo's and are not read here (the loader notes the blocks).
//
// What each form gives (S is the sensor frame, L the link the sensor is put on):
//  - <parent link="L">: L, X_LS = <origin> (a <force_torque><frame> may still say child = L's
//    frame or parent = L's parent link's frame, as for L's parent joint).
//  - <parent joint="J">: L = J's child link C, and S by <frame>, as iDynTree builds it
//    (ForceTorqueSensorElement): child → X_CS = identity (the joint origin, C's frame); parent →
//    X_CS = X_PC⁻¹ (the parent link's frame, its origin included); sensor → X_CS = <origin>.
//    No <frame>: child (SDF's default), with a note.
//  - <measure_direction>: child_to_parent (the wrench the child applies on the parent: for a foot,
//    what the floor gives the foot through it, zmpkit's convention) → Sensor::wrench_sign = +1;
//    parent_to_child (the wrench the parent applies on the child) → -1, the readings negated by
//    the analysis. None on a joint sensor: child_to_parent (SDF's default), with a note.

#include <tinyxml2.h>

#include "model/urdf/xml_support.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::model_internal {

/// Appends the sensors of the top-level <sensor> elements of `robot` to model.sensors. Errors
/// (a missing name, parent or an unknown link, joint, frame or direction) go to `report` at the
/// element's line; sensors of kinds zmpkit does not model are named in one note.
void AddUrdfSensors(const tinyxml2::XMLElement* robot, RobotModel& model, XmlReport& report);

}  // namespace zmpkit::model_internal
