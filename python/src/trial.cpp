// zmpkit.import_trial, zmpkit.Trial and zmpkit.Channel: a log imported by the library's importers
// (io/importer.h), its time base and channels as views, and the import report as a dict.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"

namespace zmpkit::python {
namespace {

// A channel of a trial, kept alive with its trial.
struct ChannelHandle {
  std::shared_ptr<const ImportedTrial> imported;
  const Channel* channel;
};

// The SI unit of one component of a channel: what the library holds inside (core/units.h). Joint
// coordinates are rad or m by their joint's type where the model names the joint.
std::string UnitOf(const Channel& c, const std::string& component, const RobotModel* model) {
  const auto joint_unit = [&](const char* angular, const char* linear) {
    const int link = model ? model->FindJoint(component) : -1;
    if (link < 0) return std::string(angular) + " or " + linear;
    return std::string(model->links[static_cast<std::size_t>(link)].joint.type == JointType::kPrismatic ? linear : angular);
  };
  switch (c.key.role) {
    case Role::kJointPositions: return joint_unit("rad", "m");
    case Role::kJointVelocities: return joint_unit("rad/s", "m/s");
    case Role::kJointTorques: return joint_unit("N.m", "N");
    case Role::kBaseRpy: return "rad";
    case Role::kBaseQuaternion: return "1";
    case Role::kFootForce: return "N";
    case Role::kFootMoment: return "N.m";
    case Role::kPlannedContact: return "1";
    case Role::kOther: return "";
    default: return "m";  // positions: base, links, CoM, ZMPs, CoPs
  }
}

std::string KeyOf(const Channel& c) {
  std::string key(ToString(c.key.role));
  if (!c.key.qualifier.empty()) key += ":" + c.key.qualifier;
  return key;
}

// zmpkit info --json's document (the library makes it for both), with the text zmpkit info prints.
py::dict ReportDict(const ImportedTrial& imported) {
  py::dict d = py::module_::import("json").attr("loads")(ImportReportJson(imported.report, imported.trial));
  d["text"] = DescribeReport(imported.report);
  return d;
}

TrialHandle ImportTrialFrom(const std::filesystem::path& path, const std::optional<std::string>& format, const py::object& model,
                            const std::string& missing_joints, const std::optional<double>& resample_hz,
                            const std::optional<double>& time_jitter_tolerance_s) {
  ImportOptions options;
  if (format) options.format = *format;
  if (py::isinstance<ModelHandle>(model)) {
    options.loaded_model = model.cast<const ModelHandle&>().model;
  } else if (!model.is_none()) {
    options.model = model.cast<std::filesystem::path>();  // a path (str or os.PathLike)
  }
  // The CLI's checks of --missing-joints, --resample and --time-jitter-tolerance.
  if (missing_joints != "error" && missing_joints != "zero") {
    throw py::value_error("missing_joints: \"" + missing_joints + "\" is not one of \"error\", \"zero\"");
  }
  options.missing_joints = missing_joints == "zero" ? ImportOptions::MissingJoints::kZero : ImportOptions::MissingJoints::kError;
  if (resample_hz) {
    if (!(*resample_hz > 0.0)) throw py::value_error("resample_hz: must be a positive rate [Hz]");
    options.resample_hz = *resample_hz;
  }
  if (time_jitter_tolerance_s) {
    if (!(*time_jitter_tolerance_s >= 0.0)) throw py::value_error("time_jitter_tolerance_s: must be >= 0 [s]");
    options.time_jitter_tolerance_s = *time_jitter_tolerance_s;
  }
  CollectingSink sink;
  std::optional<ImportedTrial> imported;
  {
    py::gil_scoped_release unlocked;
    imported = ImportTrial(path, options, sink);
  }
  if (!imported) RaiseWithDiagnostics("cannot import the trial " + path.string(), sink.diagnostics());
  EmitWarnings(sink.diagnostics());
  return TrialHandle{std::make_shared<const ImportedTrial>(std::move(*imported)), path.string(), sink.diagnostics()};
}

}  // namespace

void RegisterTrial(py::module_& m) {
  py::class_<ChannelHandle>(m, "Channel",
                            "One channel of a trial on its time base: what it is (role, qualifier), its frame, "
                            "where it was read, and its values in SI units.")
      .def_property_readonly("role", [](const ChannelHandle& c) { return std::string(ToString(c.channel->key.role)); },
                             "What it is: \"joint_positions\", \"foot_force\", ... (docs/formats.md)")
      .def_property_readonly("qualifier", [](const ChannelHandle& c) { return c.channel->key.qualifier; },
                             "The sensor, link or original name it concerns, or \"\"")
      .def_property_readonly("frame", [](const ChannelHandle& c) { return c.channel->frame; },
                             "The frame it is expressed in: \"W\", a sensor name, \"B\", ...")
      .def_property_readonly("source", [](const ChannelHandle& c) { return c.channel->source; },
                             "Where it was read: \"walk.csv: columns 5-7\", ...")
      .def_property_readonly("components", [](const ChannelHandle& c) { return c.channel->series.component_names(); },
                             "The components' names, in the order of values' columns")
      .def_property_readonly(
          "units",
          [](const ChannelHandle& c) {
            std::vector<std::string> units;
            for (const std::string& name : c.channel->series.component_names()) {
              units.push_back(UnitOf(*c.channel, name, c.imported->trial.model().get()));
            }
            return units;
          },
          "The SI unit of each component")
      .def_property_readonly(
          "values",
          [](const ChannelHandle& c) {
            const Eigen::MatrixXd& v = c.channel->series.values();  // components x samples, column-major
            return View(c.imported, v.data(), {v.cols(), v.rows()}, {v.rows(), 1});
          },
          "(n, components) float64, NaN where masked: a read-only view of the library's buffer (no copy), "
          "kept alive by the array")
      .def_property_readonly(
          "valid",
          [](const ChannelHandle& c) {
            py::array_t<bool> valid({static_cast<py::ssize_t>(c.channel->series.size()),
                                     static_cast<py::ssize_t>(c.channel->series.components())});
            auto out = valid.mutable_unchecked<2>();
            for (std::size_t k = 0; k < c.channel->series.size(); ++k) {
              for (std::size_t i = 0; i < c.channel->series.components(); ++i) out(k, i) = c.channel->series.valid(i, k);
            }
            return valid;
          },
          "(n, components) bool validity mask (a copy; the library stores it sample-major as bytes)")
      .def("__repr__", [](const ChannelHandle& c) {
        return "<zmpkit.Channel " + KeyOf(*c.channel) + " (" + std::to_string(c.channel->series.components()) +
               " components, frame " + c.channel->frame + ")>";
      });

  py::class_<TrialHandle>(m, "Trial", "An imported trial: time base, channels, robot model, settings and the import report.")
      .def_property_readonly("name", [](const TrialHandle& h) { return h.imported->trial.name(); }, "The trial's name")
      .def_property_readonly("path", [](const TrialHandle& h) { return h.path; }, "The path it was imported from, as given")
      .def_property_readonly(
          "t",
          [](const TrialHandle& h) {
            const std::vector<double>& t = h.imported->trial.time().t;
            return View(h.imported, t.data(), {static_cast<py::ssize_t>(t.size())}, {1});
          },
          "(n,) time [s]: a read-only view (no copy)")
      .def("__len__", [](const TrialHandle& h) { return h.imported->trial.size(); })
      .def_property_readonly(
          "channels",
          [](const TrialHandle& h) {
            py::dict out;
            for (const Channel& c : h.imported->trial.channels()) out[py::str(KeyOf(c))] = ChannelHandle{h.imported, &c};
            return out;
          },
          "Channels by key: the role, and \":qualifier\" when it has one (\"foot_force:lfsensor\")")
      .def_property_readonly(
          "model",
          [](const TrialHandle& h) -> py::object {
            if (!h.imported->trial.model()) return py::none();
            return py::cast(ModelHandle{h.imported->trial.model()});
          },
          "The trial's robot model, or None")
      .def_property_readonly(
          "settings",
          [](const TrialHandle& h) {
            const TrialSettings& s = h.imported->trial.settings();
            return py::dict(py::arg("gravity") = s.gravity, py::arg("zmp_plane_height") = s.zmp_plane_height,
                            py::arg("fixed_base") = s.fixed_base);
          },
          "gravity [m/s^2], zmp_plane_height [m] (z of the ZMP plane in world), fixed_base")
      .def_property_readonly("report", [](const TrialHandle& h) { return ReportDict(*h.imported); },
                             "What the import read, dropped, masked and resampled, per file (`zmpkit info`); "
                             "\"text\" is its printed form")
      .def_property_readonly("diagnostics", [](const TrialHandle& h) { return h.diagnostics; },
                             "Every note and warning the import reported")
      .def("__repr__", [](const TrialHandle& h) {
        return "<zmpkit.Trial " + h.imported->trial.name() + ": " + std::to_string(h.imported->trial.size()) +
               " samples, " + std::to_string(h.imported->trial.channels().size()) + " channels>";
      });

  m.def("import_trial", &ImportTrialFrom, py::arg("path"), py::arg("format") = py::none(), py::arg("model") = py::none(),
        py::kw_only(), py::arg("missing_joints") = "error", py::arg("resample_hz") = py::none(),
        py::arg("time_jitter_tolerance_s") = py::none(),
        "Imports a trial: a folder with trial.yaml, a manifest, or a log file / base name (`zmpkit info`). "
        "format forces an importer; model is a model path or a Model overriding the trial's; missing_joints "
        "\"error\" or \"zero\" (--missing-joints); resample_hz (--resample) and time_jitter_tolerance_s "
        "(--time-jitter-tolerance). Raises ZmpkitError with every diagnostic when it cannot be imported; "
        "warnings go to Python's warnings.");
}

}  // namespace zmpkit::python
