// Builds a one-link model by hand and computes its CoM: uses headers, types and functions of an
// installed zmpkit. Exits 0 only when the answer is right.
#include <cmath>
#include <cstdio>

#include <zmpkit/model/kinematics.h>

int main() {
  zmpkit::RobotModel model;
  zmpkit::Link link;
  link.name = "body";
  link.joint.type = zmpkit::JointType::kFree;
  link.mass = 2.0;
  link.p_LLcom = {0.0, 0.0, 0.1};
  model.links.push_back(link);
  zmpkit::KinematicsData data = zmpkit::MakeKinematicsData(model);
  zmpkit::CalcForwardKinematics(model, zmpkit::RigidTransform::FromTranslation({1.0, 2.0, 0.5}), {}, data);
  const bool ok = std::abs(data.p_WCom.z() - 0.6) < 1e-12 && std::abs(data.p_WCom.x() - 1.0) < 1e-12;
  std::printf("consumer: CoM (%g, %g, %g) %s\n", data.p_WCom.x(), data.p_WCom.y(), data.p_WCom.z(), ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
