// `zmpkit model info FILE [--json]`: what a robot model file holds, as zmpkit read it.

#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit::cli {

namespace {

struct ModelInfoOptions {
  std::string path;
  bool json{false};
  std::vector<std::string> sole_files;
  std::vector<std::string> foot_links;
};

std::vector<double> ToVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json PoseJson(const RigidTransform& X) {
  return {{"translation", ToVector(X.p)}, {"rpy", ToVector(RotationToRpy(X.R))}};
}

// A limit that is absent is null in JSON (never a plausible number).
nlohmann::json LimitJson(double value) { return std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value); }

std::string LimitText(double value) { return std::isnan(value) ? std::string("-") : fmt::format("{:.6g}", value); }

// Adding 0.0 turns -0 (from atan2 of a zero rotation) into 0, which is what a reader expects to see.
std::string Vec3Text(const Eigen::Vector3d& v) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
}

std::string LinkName(const RobotModel& model, int link) {
  return link >= 0 && static_cast<std::size_t>(link) < model.links.size() ? model.links[static_cast<std::size_t>(link)].name
                                                                           : std::string("?");
}

struct ModelFacts {
  Eigen::Vector3d p_WCom;            // CoM at the zero configuration and the file's base pose
  std::vector<int> links_by_q;       // link index per joint coordinate
};

ModelFacts ComputeFacts(const RobotModel& model) {
  ModelFacts facts;
  KinematicsData data = MakeKinematicsData(model);
  const std::vector<double> q(static_cast<std::size_t>(model.nq()), 0.0);
  CalcForwardKinematics(model, DefaultBasePose(model), q, data);
  facts.p_WCom = data.p_WCom;
  for (int i = 0; i < model.nq(); ++i) facts.links_by_q.push_back(model.LinkOfCoordinate(i));
  return facts;
}

nlohmann::json ModelJson(const RobotModel& model, ModelFormat format, const ModelFacts& facts,
                         const CollectingSink& sink) {
  nlohmann::json joints = nlohmann::json::array();
  for (int q_index = 0; q_index < model.nq(); ++q_index) {
    const Link& link = model.links[static_cast<std::size_t>(facts.links_by_q[static_cast<std::size_t>(q_index)])];
    const Joint& joint = link.joint;
    joints.push_back({{"index", q_index},
                      {"name", joint.name},
                      {"type", ToString(joint.type)},
                      {"child_link", link.name},
                      {"parent_link", LinkName(model, link.parent)},
                      {"axis", ToVector(joint.axis_J)},
                      {"origin", PoseJson(joint.X_PJ)},
                      {"lower", LimitJson(joint.lower)},
                      {"upper", LimitJson(joint.upper)},
                      {"velocity_limit", LimitJson(joint.velocity_limit)},
                      {"effort_limit", LimitJson(joint.effort_limit)}});
  }
  nlohmann::json links = nlohmann::json::array();
  for (const Link& link : model.links) {
    links.push_back({{"name", link.name},
                     {"parent", link.parent >= 0 ? nlohmann::json(LinkName(model, link.parent)) : nlohmann::json(nullptr)},
                     {"joint", link.joint.name},
                     {"joint_type", ToString(link.joint.type)},
                     {"mass", link.mass},
                     {"com", ToVector(link.p_LLcom)}});
  }
  nlohmann::json sensors = nlohmann::json::array();
  for (const Sensor& sensor : model.sensors) {
    sensors.push_back({{"name", sensor.name},
                       {"type", ToString(sensor.type)},
                       {"id", sensor.id},
                       {"link", LinkName(model, sensor.link)},
                       {"pose", PoseJson(sensor.X_LS)},
                       {"wrench_sign", sensor.wrench_sign}});
  }
  nlohmann::json soles = nlohmann::json::array();
  for (const Sole& sole : model.soles) {
    nlohmann::json polygon = nlohmann::json::array();
    for (const Eigen::Vector2d& v : sole.polygon_F) polygon.push_back({v.x(), v.y()});
    soles.push_back({{"name", sole.name},
                     {"link", LinkName(model, sole.link)},
                     {"pose", PoseJson(sole.X_LF)},
                     {"polygon", polygon},
                     {"origin", sole.origin}});
  }
  nlohmann::json warnings = nlohmann::json::array();
  for (const Diagnostic& d : sink.diagnostics()) warnings.push_back(Format(d));
  // What the loader ignored, repaired or guessed: its warnings and notes, each with where it stands,
  // so a script can list them without parsing the diagnostic lines.
  nlohmann::json ignored = nlohmann::json::array();
  for (const Diagnostic& d : sink.diagnostics()) {
    if (d.severity == Severity::kError) continue;
    ignored.push_back({{"severity", d.severity == Severity::kWarning ? "warning" : "note"},
                       {"file", d.path},
                       {"line", d.line},
                       {"column", d.column},
                       {"message", d.message}});
  }
  return {{"name", model.name},
          {"source", model.source_path},
          {"format", ToString(format)},
          {"total_mass", model.TotalMass()},
          {"dof", model.nq()},
          {"floating_base", model.floating_base()},
          {"link_count", model.links.size()},
          {"com_at_zero_configuration", ToVector(facts.p_WCom)},
          {"base_pose", PoseJson(DefaultBasePose(model))},
          {"joints", joints},
          {"links", links},
          {"sensors", sensors},
          {"soles", soles},
          {"diagnostics", warnings},
          {"ignored", ignored},
          {"units", "SI: m, kg, rad; poses are translation [m] and roll-pitch-yaw [rad] in the parent frame"}};
}

void PrintModelText(const RobotModel& model, ModelFormat format, const ModelFacts& facts) {
  fmt::print("model       {}\n", model.name);
  fmt::print("source      {} ({})\n", model.source_path, ToString(format));
  fmt::print("total mass  {:.6g} kg over {} links\n", model.TotalMass(), model.links.size());
  fmt::print("DOF         {} joint coordinates, {} base\n", model.nq(), model.floating_base() ? "floating" : "fixed");
  fmt::print("CoM         {} m in world at the zero configuration (base at {} m)\n", Vec3Text(facts.p_WCom),
             Vec3Text(DefaultBasePose(model).p));
  fmt::print("\njoints (in q order; axis in the joint frame; limits [rad or m], velocity [rad/s or m/s])\n");
  fmt::print("  {:>3}  {:<20} {:<9} {:<20} {:<26} {:>9} {:>9} {:>9}\n", "q", "name", "type", "child link", "axis",
             "lower", "upper", "velocity");
  for (int q_index = 0; q_index < model.nq(); ++q_index) {
    const Link& link = model.links[static_cast<std::size_t>(facts.links_by_q[static_cast<std::size_t>(q_index)])];
    const Joint& joint = link.joint;
    fmt::print("  {:>3}  {:<20} {:<9} {:<20} {:<26} {:>9} {:>9} {:>9}\n", q_index, joint.name, ToString(joint.type),
               link.name, Vec3Text(joint.axis_J), LimitText(joint.lower), LimitText(joint.upper),
               LimitText(joint.velocity_limit));
  }
  fmt::print("\nsensors ({}; pose in the parent link: translation [m], rpy [rad])\n", model.sensors.size());
  for (const Sensor& sensor : model.sensors) {
    // A sensor reading the opposite wrench (iDynTree's parent_to_child) says so: the analysis negates it.
    fmt::print("  {:<14} {:<14} id {:<3} link {:<20} at {} rpy {}{}\n", sensor.name, ToString(sensor.type), sensor.id,
               LinkName(model, sensor.link), Vec3Text(sensor.X_LS.p), Vec3Text(RotationToRpy(sensor.X_LS.R)),
               sensor.wrench_sign < 0.0 ? " (reads parent_to_child: negated)" : "");
  }
  fmt::print("\nsoles ({}; polygon in the sole frame [m])\n", model.soles.size());
  for (const Sole& sole : model.soles) {
    std::vector<std::string> vertices;
    for (const Eigen::Vector2d& v : sole.polygon_F) vertices.push_back(fmt::format("({:.6g}, {:.6g})", v.x(), v.y()));
    fmt::print("  {:<10} link {:<20} frame at {}\n", sole.name, LinkName(model, sole.link), Vec3Text(sole.X_LF.p));
    fmt::print("             polygon {}\n", fmt::join(vertices, " "));
    fmt::print("             from {}\n", sole.origin);
  }
}

int RunModelInfo(const ModelInfoOptions& options) {
  CollectingSink sink;
  ModelLoadOptions load_options;
  for (const std::string& file : options.sole_files) load_options.sole_files.emplace_back(file);
  load_options.foot_links = options.foot_links;
  const std::optional<ModelFormat> format = DetectModelFormat(options.path, sink);
  std::optional<RobotModel> model;
  if (format) model = LoadRobotModel(options.path, load_options, sink);
  // Diagnostics go to stderr in every mode, so that --json output on stdout stays clean.
  PrintDiagnostics(sink);
  if (!model) return kBadInput;
  const ModelFacts facts = ComputeFacts(*model);
  if (options.json) {
    fmt::print("{}\n", ModelJson(*model, *format, facts, sink).dump(2));
  } else {
    PrintModelText(*model, *format, facts);
  }
  return kSuccess;
}

}  // namespace

void RegisterModelVerbs(CLI::App& app, VerbRunner& runner) {
  CLI::App* model = app.add_subcommand("model", "Inspect robot models (OpenHRP VRML97, URDF, MJCF, SDF, Choreonoid .body, RBDL Lua)");
  model->require_subcommand(1);

  auto options = std::make_shared<ModelInfoOptions>();
  CLI::App* info = model->add_subcommand(
      "info",
      "Describe a robot model: its name, total mass, DOF, joints in order with axis and limits, sensors with "
      "parent link and pose, soles with their polygon, and the CoM at the zero configuration");
  info->add_option("FILE", options->path, "Model file: .wrl (OpenHRP VRML97), .urdf, .xml (MJCF), .sdf/.world (SDF), .body (Choreonoid), .lua (RBDL)")
      ->required();
  info->add_flag("--json", options->json, "Print JSON on stdout instead of text (diagnostics stay on stderr)");
  info->add_option("--sole-file", options->sole_files,
                   "URDF: a sole description (.rsdf); repeat for each foot. Default: *.rsdf beside the URDF");
  info->add_option("--foot-link", options->foot_links,
                   "Derive a sole from this link's lowest box; repeat for each foot. Default: the feet found by name");
  info->callback([options, &runner] { runner = [options] { return RunModelInfo(*options); }; });
}

}  // namespace zmpkit::cli
