// zmpkit.load_model and zmpkit.Model: what a model file holds, and its CoM and link poses at a
// configuration (forward kinematics of the library, model/kinematics.h).

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit::python {
namespace {

py::array Vector3(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  for (int i = 0; i < 3; ++i) a.mutable_at(i) = v(i);
  return a;
}

py::array Matrix3(const Eigen::Matrix3d& M) {
  py::array_t<double> a({3, 3});
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a.mutable_at(i, j) = M(i, j);
  }
  return a;
}

py::object LinkName(const RobotModel& model, int link) {
  if (link < 0 || link >= static_cast<int>(model.links.size())) return py::none();
  return py::str(model.links[static_cast<std::size_t>(link)].name);
}

// Forward kinematics at q (None: zeros) and the base pose (None: the model's own, DefaultBasePose).
KinematicsData Kinematics(const RobotModel& model, const std::optional<std::vector<double>>& q, const py::object& base) {
  std::vector<double> joints = q.value_or(std::vector<double>(static_cast<std::size_t>(model.nq()), 0.0));
  if (joints.size() != static_cast<std::size_t>(model.nq())) {
    throw py::value_error("q has " + std::to_string(joints.size()) + " values; the model has " +
                          std::to_string(model.nq()) + " joint coordinates (Model.joint_names gives their order)");
  }
  const RigidTransform X_WB = base.is_none() ? DefaultBasePose(model) : PoseOf(base, "base_pose");
  KinematicsData data = MakeKinematicsData(model);
  CalcForwardKinematics(model, X_WB, joints, data);
  return data;
}

py::list Joints(const RobotModel& model) {
  py::list out;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    const Joint& j = link.joint;
    py::dict d;
    d["name"] = j.name;
    d["type"] = std::string(ToString(j.type));
    d["child_link"] = link.name;
    d["parent_link"] = LinkName(model, link.parent);
    d["q_index"] = j.q_index < 0 ? py::object(py::none()) : py::object(py::int_(j.q_index));
    d["axis"] = Vector3(j.axis_J);
    d["X_PJ"] = PoseMatrix(j.X_PJ);
    d["lower"] = j.lower;
    d["upper"] = j.upper;
    d["velocity_limit"] = j.velocity_limit;
    d["effort_limit"] = j.effort_limit;
    out.append(d);
  }
  return out;
}

py::list Links(const RobotModel& model) {
  py::list out;
  for (const Link& link : model.links) {
    py::dict d;
    d["name"] = link.name;
    d["parent"] = LinkName(model, link.parent);
    d["mass"] = link.mass;
    d["p_LLcom"] = Vector3(link.p_LLcom);
    d["I_Lcom_L"] = Matrix3(link.I_Lcom_L);
    out.append(d);
  }
  return out;
}

py::list Sensors(const RobotModel& model) {
  py::list out;
  for (const Sensor& s : model.sensors) {
    py::dict d;
    d["name"] = s.name;
    d["type"] = std::string(ToString(s.type));
    d["link"] = LinkName(model, s.link);
    d["X_LS"] = PoseMatrix(s.X_LS);
    d["side"] = s.side;
    d["wrench_sign"] = s.wrench_sign;
    out.append(d);
  }
  return out;
}

py::list Soles(const RobotModel& model) {
  py::list out;
  for (const Sole& s : model.soles) {
    py::dict d;
    d["name"] = s.name;
    d["link"] = LinkName(model, s.link);
    d["X_LF"] = PoseMatrix(s.X_LF);
    py::array_t<double> polygon({static_cast<py::ssize_t>(s.polygon_F.size()), py::ssize_t{2}});
    for (std::size_t k = 0; k < s.polygon_F.size(); ++k) {
      polygon.mutable_at(k, 0) = s.polygon_F[k].x();
      polygon.mutable_at(k, 1) = s.polygon_F[k].y();
    }
    d["polygon_F"] = polygon;
    d["origin"] = s.origin;
    d["side"] = s.side;
    out.append(d);
  }
  return out;
}

ModelHandle LoadModel(const std::filesystem::path& path, const std::vector<std::filesystem::path>& sole_files,
                      const std::vector<std::string>& foot_links) {
  ModelLoadOptions options;
  options.sole_files = sole_files;
  options.foot_links = foot_links;
  CollectingSink sink;
  std::optional<RobotModel> model;
  {
    py::gil_scoped_release unlocked;
    model = LoadRobotModel(path, options, sink);
  }
  if (!model) RaiseWithDiagnostics("cannot load the model " + path.string(), sink.diagnostics());
  EmitWarnings(sink.diagnostics());
  return ModelHandle{std::make_shared<const RobotModel>(std::move(*model))};
}

}  // namespace

void RegisterModel(py::module_& m) {
  py::class_<ModelHandle>(m, "Model",
                          "A robot model: a kinematic tree of links with masses and inertias, joints, force "
                          "sensors and soles (SI units). Lists of joints, links, sensors and soles are dicts, "
                          "made (copied) at each access.")
      .def_property_readonly("name", [](const ModelHandle& h) { return h.model->name; }, "The robot's name")
      .def_property_readonly("source_path", [](const ModelHandle& h) { return h.model->source_path; },
                             "The file it was loaded from")
      .def_property_readonly("total_mass", [](const ModelHandle& h) { return h.model->TotalMass(); }, "[kg]")
      .def_property_readonly("nq", [](const ModelHandle& h) { return h.model->nq(); },
                             "The number of joint coordinates (revolute and prismatic joints): len(q)")
      .def_property_readonly("floating_base", [](const ModelHandle& h) { return h.model->floating_base(); },
                             "True when the root moves freely (its pose comes from the trial)")
      .def_property_readonly("joint_names", [](const ModelHandle& h) { return h.model->CoordinateNames(); },
                             "The joint names in q order")
      .def_property_readonly("joints", [](const ModelHandle& h) { return Joints(*h.model); },
                             "Every link's joint to its parent (the root's first): name, type, child_link, "
                             "parent_link, q_index (None for fixed and free), axis, X_PJ (4x4), limits (NaN: none)")
      .def_property_readonly("links", [](const ModelHandle& h) { return Links(*h.model); },
                             "Links, parents first: name, parent, mass [kg], p_LLcom (CoM in the link frame) "
                             "[m], I_Lcom_L (inertia about the CoM in the link frame) [kg m^2]")
      .def_property_readonly("sensors", [](const ModelHandle& h) { return Sensors(*h.model); },
                             "Sensors: name, type, link, X_LS (4x4 pose in the link), side, wrench_sign")
      .def_property_readonly("soles", [](const ModelHandle& h) { return Soles(*h.model); },
                             "Soles: name, link, X_LF (4x4 sole frame in the link), polygon_F ((k, 2), CCW, "
                             "in the sole frame) [m], origin (how it was found), side")
      .def(
          "com",
          [](const ModelHandle& h, std::optional<std::vector<double>> q, py::object base_pose) {
            return Vector3(Kinematics(*h.model, q, base_pose).p_WCom);
          },
          py::arg("q") = py::none(), py::arg("base_pose") = py::none(),
          "The whole-body CoM in world [m] at joint positions q (joint_names order; None: zeros) and the base "
          "pose (a 4x4 X_WB; None: the model's own root pose). ValueError when q has the wrong length.")
      .def(
          "link_poses",
          [](const ModelHandle& h, std::optional<std::vector<double>> q, py::object base_pose) {
            const KinematicsData data = Kinematics(*h.model, q, base_pose);
            py::dict out;
            for (std::size_t i = 0; i < h.model->links.size(); ++i) out[py::str(h.model->links[i].name)] = PoseMatrix(data.X_WL[i]);
            return out;
          },
          py::arg("q") = py::none(), py::arg("base_pose") = py::none(),
          "Every link frame in world, X_WL, as a dict of link name -> 4x4 matrix (copies), at q and base_pose as com().")
      .def("__repr__", [](const ModelHandle& h) {
        return "<zmpkit.Model " + h.model->name + ": " + std::to_string(h.model->links.size()) + " links, " +
               std::to_string(h.model->nq()) + " joints, " + std::to_string(h.model->TotalMass()) + " kg>";
      });

  m.def("load_model", &LoadModel, py::arg("path"), py::kw_only(), py::arg("sole_files") = std::vector<std::filesystem::path>{},
        py::arg("foot_links") = std::vector<std::string>{},
        "Loads a robot model (OpenHRP VRML97, URDF, MJCF, SDF, Choreonoid .body, RBDL Lua; format by content). "
        "sole_files: rsdf sole descriptions (URDF/SDF); foot_links: links whose soles are derived. Raises "
        "ZmpkitError with every diagnostic when it cannot be read; warnings go to Python's warnings.");
}

}  // namespace zmpkit::python
