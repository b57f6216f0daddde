// `zmpkit info`'s JSON document and its text of what the trial resolved (import_report.h): one
// making for the CLI and the Python module's Trial.report, so both say the same.

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "zmpkit/analysis/motion.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/io/import_report.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {

namespace {

struct SoleHeight {
  std::string name;
  double z{0.0};  ///< the sole frame's origin in world at q = 0 [m]
};

std::vector<SoleHeight> SoleHeights(const RobotModel& model) {
  KinematicsData data = MakeKinematicsData(model);
  const std::vector<double> q(static_cast<std::size_t>(model.nq()), 0.0);
  CalcForwardKinematics(model, DefaultBasePose(model), q, data);
  std::vector<SoleHeight> heights;
  for (const Sole& sole : model.soles) heights.push_back({sole.name, CalcSolePose(model, data, sole).p.z()});
  return heights;
}

std::string LinkName(const RobotModel& model, int link) {
  return link >= 0 && static_cast<std::size_t>(link) < model.links.size() ? model.links[static_cast<std::size_t>(link)].name
                                                                           : std::string("?");
}

nlohmann::json PoseJson(const RigidTransform& X) {
  const Eigen::Vector3d rpy = RotationToRpy(X.R);
  return {{"p_m", {X.p.x(), X.p.y(), X.p.z()}}, {"rpy_rad", {rpy.x(), rpy.y(), rpy.z()}}};
}

// Text to 4 decimals, without "-0.0000" for a value that rounds to zero.
double Shown(double value) { return std::abs(value) < 5e-5 ? 0.0 : value; }

std::string PoseText(const RigidTransform& X) {
  const Eigen::Vector3d rpy = RotationToRpy(X.R);
  return fmt::format("p [{:.4f}, {:.4f}, {:.4f}] m, rpy [{:.4f}, {:.4f}, {:.4f}] rad", Shown(X.p.x()), Shown(X.p.y()),
                     Shown(X.p.z()), Shown(rpy.x()), Shown(rpy.y()), Shown(rpy.z()));
}

}  // namespace

std::string DescribeResolved(const Trial& trial) {
  if (!trial.model()) return "resolved: no robot model (give one with --model)\n";
  const RobotModel& model = *trial.model();
  std::string out = fmt::format("resolved with the model '{}':\n", model.name);
  const std::vector<FootGeometry> feet = FindFeet(trial, model);
  if (feet.empty()) out += "  feet: none (no force sensor of the model has both foot_force and foot_moment)\n";
  for (const FootGeometry& foot : feet) {
    const Sensor& sensor = model.sensors[static_cast<std::size_t>(foot.sensor_index)];
    const Channel* force = trial.Find(Role::kFootForce, foot.sensor);
    out += fmt::format("  foot {} ({}, from the {}): sensor on link {}, {}; sole {}; wrench frame {}\n", foot.sensor,
                       foot.side, foot.side_source, LinkName(model, sensor.link), PoseText(sensor.X_LS),
                       foot.sole.empty() ? "none" : foot.sole, force && !force->frame.empty() ? force->frame : "sensor");
  }
  const std::vector<SoleHeight> heights = SoleHeights(model);
  for (std::size_t s = 0; s < model.soles.size(); ++s) {
    const Sole& sole = model.soles[s];
    std::vector<std::string> vertices;
    for (const Eigen::Vector2d& v : sole.polygon_F) vertices.push_back(fmt::format("({:.4f}, {:.4f})", v.x(), v.y()));
    out += fmt::format("  sole {} on link {}: {}; polygon [m] {}{}\n", sole.name, LinkName(model, sole.link), PoseText(sole.X_LF),
                       fmt::join(vertices, " "), sole.origin.empty() ? "" : fmt::format(" ({})", sole.origin));
  }
  const double plane = trial.settings().zmp_plane_height;
  out += fmt::format("  ZMP plane z = {:.4f} m", Shown(plane));
  if (!heights.empty()) {
    std::vector<std::string> parts;
    for (const SoleHeight& h : heights) parts.push_back(fmt::format("{} {:.4f} m", h.name, Shown(h.z)));
    out += fmt::format("; soles at q = 0 (default base pose): {}", fmt::join(parts, ", "));
  }
  out += "\n";
  return out;
}

namespace {

nlohmann::json ResolvedJson(const Trial& trial) {
  if (!trial.model()) return nullptr;
  const RobotModel& model = *trial.model();
  nlohmann::json feet = nlohmann::json::array();
  for (const FootGeometry& foot : FindFeet(trial, model)) {
    const Sensor& sensor = model.sensors[static_cast<std::size_t>(foot.sensor_index)];
    const Channel* force = trial.Find(Role::kFootForce, foot.sensor);
    feet.push_back({{"sensor", foot.sensor},
                    {"side", foot.side},
                    {"side_source", foot.side_source},
                    {"side_guessed", foot.side_guessed},
                    {"link", LinkName(model, sensor.link)},
                    {"X_LS", PoseJson(sensor.X_LS)},
                    {"sole", foot.sole},
                    {"wrench_frame", force && !force->frame.empty() ? force->frame : "sensor"}});
  }
  const std::vector<SoleHeight> heights = SoleHeights(model);
  nlohmann::json soles = nlohmann::json::array();
  for (std::size_t s = 0; s < model.soles.size(); ++s) {
    const Sole& sole = model.soles[s];
    nlohmann::json polygon = nlohmann::json::array();
    for (const Eigen::Vector2d& v : sole.polygon_F) polygon.push_back({v.x(), v.y()});
    soles.push_back({{"name", sole.name},
                     {"link", LinkName(model, sole.link)},
                     {"X_LF", PoseJson(sole.X_LF)},
                     {"polygon_m", polygon},
                     {"origin", sole.origin},
                     {"z_at_q0_m", heights[s].z}});
  }
  return {{"model", model.name},
          {"feet", feet},
          {"soles", soles},
          {"zmp_plane_z_m", trial.settings().zmp_plane_height}};
}

}  // namespace

std::string ImportReportJson(const ImportReport& report, const Trial& trial) {
  nlohmann::json files = nlohmann::json::array();
  for (const FileReport& f : report.files) {
    nlohmann::json gaps = nlohmann::json::array();
    for (const TimeGap& g : f.gaps) gaps.push_back({{"t_before", g.t_before}, {"t_after", g.t_after}, {"line", g.line}});
    files.push_back({{"path", f.path},
                     {"format", f.format},
                     {"lines", f.lines},
                     {"rows_read", f.rows_read},
                     {"rows_kept", f.rows_kept},
                     {"rows_dropped", f.rows_dropped},
                     {"rows_dropped_total", f.dropped_total()},
                     {"values_masked", f.values_masked},
                     {"columns", f.columns},
                     {"t_first", f.t_first},
                     {"t_last", f.t_last},
                     {"rate_hz", f.rate_hz},
                     {"gaps", gaps},
                     {"channels", f.channels}});
  }
  nlohmann::json resamplings = nlohmann::json::array();
  for (const Resampling& r : report.resamplings) {
    resamplings.push_back({{"channel", r.channel}, {"from", r.from}, {"method", r.method}, {"masked", r.masked}});
  }
  const TimeBaseChange& tb = report.time_base;
  const nlohmann::json time_base = {{"method", tb.method},
                                    {"samples_logged", tb.samples_logged},
                                    {"samples", tb.samples},
                                    {"min_step_s", tb.min_step_s},
                                    {"median_step_s", tb.median_step_s},
                                    {"max_step_s", tb.max_step_s},
                                    {"irregular_steps", tb.irregular_steps},
                                    {"rate_hz", tb.rate_hz},
                                    {"max_shift_s", tb.max_shift_s},
                                    {"masked_in_gaps", tb.masked_in_gaps}};
  nlohmann::json channels = nlohmann::json::array();
  for (const Channel& c : trial.channels()) {
    channels.push_back({{"role", ToString(c.key.role)},
                        {"qualifier", c.key.qualifier},
                        {"frame", c.frame},
                        {"source", c.source},
                        {"components", c.series.component_names()},
                        {"masked", c.series.masked_count()}});
  }
  const nlohmann::json document = {{"trial", report.trial_path},
                                   {"name", trial.name()},
                                   {"format", report.format},
                                   {"samples", trial.size()},
                                   {"t_first", trial.size() ? trial.time().t.front() : 0.0},
                                   {"t_last", trial.size() ? trial.time().t.back() : 0.0},
                                   {"model", trial.model() ? trial.model()->name : ""},
                                   {"files", files},
                                   {"resamplings", resamplings},
                                   {"time_base", time_base},
                                   {"channels", channels},
                                   {"unknown", report.unknown},
                                   {"notes", report.notes},
                                   {"joints_checked", report.joints_checked},
                                   {"missing_joints", report.missing_joints},
                                   {"held_joints", report.held_joints},
                                   {"unmatched_joints", report.unmatched_joints},
                                   {"resolved", ResolvedJson(trial)}};
  return document.dump(2);
}

}  // namespace zmpkit
