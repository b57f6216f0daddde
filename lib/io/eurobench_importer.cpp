// eurobench: the Eurobench humanoid benchmark's trial folder (eurobench/eb_hum_bench, docs/formats.md
// "Eurobench humanoid layout"): `pos.csv` (time, the base's tx ty tz rz ry rx, then the joints by
// name), `vel.csv`, `acc.csv`, `trq.csv` (the same columns, optional), `ftl.csv`, `ftr.csv` (time,
// force_x..z, torque_x..z of each foot), an optional `gaitEvents.yaml`, and the robot's
// `robot.yaml` with its model. Detected from the folder's content: pos.csv, ftl.csv and ftr.csv
// with their headers.
//
// The mapping, each guess a note in the import report:
//  - the robot: `--model` (a robot.yaml, or a model file with its robot.yaml beside it), else
//    robot.yaml in the trial's folder, its parent, or one sibling folder of the trial (the shared
//    data keep it in `../model/`); the model file is robotmodel beside robot.yaml, else under
//    modelpath from robot.yaml's folder.
//  - pos.csv's stamps are the time base (resampled onto a uniform grid when irregular, as every
//    importer's); vel/acc/trq and the ft files are put onto it by their own stamps.
//  - joints by name; a column `<x>_joint` the model lacks is the model's joint `<x>_link` when it
//    has one (RBDL Lua models name joints after their frames; eb_hum_bench maps them the same way).
//  - the base: tx ty tz = p_WB, rz ry rx = R_WB = Rz·Ry·Rx (roll rx, pitch ry, yaw rz). vel.csv's
//    base columns are d/dt of those: the linear velocity in world, and Euler-angle rates turned
//    into ω_WB in world (euler_rates.h). acc.csv's likewise, unless they are zero in every row
//    (as in the REEM-C trials: not logged), then they are kept as `other` and said so.
//  - the feet: a force/torque sensor "ftl"/"ftr" on the foot_l/foot_r link at sole_pos, its
//    wrench with world-aligned axes about that point (frame world_at_sensor), as eb_hum_bench's
//    cop.py reads it; a sole from sole_shape_l/_r; sides from foot_l/foot_r.
//  - gaitEvents.yaml: planned contact per foot (planned_contact:ftl, planned_contact:ftr).

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>

#include "io/builtin.h"
#include "io/eurobench/euler_rates.h"
#include "io/eurobench/gait_events.h"
#include "io/eurobench/robot_config.h"
#include "io/finish.h"
#include "io/table_stream.h"
#include "zmpkit/analysis/polygon.h"
#include "zmpkit/model/loader.h"

namespace zmpkit::io {

namespace {

namespace fs = std::filesystem;
using eurobench::RobotConfig;

constexpr const char* kRobotYaml = "robot.yaml";
const std::vector<std::string> kFtColumns{"force_x", "force_y", "force_z", "torque_x", "torque_y", "torque_z"};
const std::array<std::string, 6> kDefaultBase{"base_link_tx", "base_link_ty", "base_link_tz",
                                              "base_link_rz", "base_link_ry", "base_link_rx"};
constexpr const char* kZyxRate = "\x01zyx_rate";  // private channels, converted after assembly
constexpr const char* kZyxAcc = "\x01zyx_acc";

std::string FirstLine(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line)) return {};
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

std::vector<std::string> HeaderCells(const std::string& line) {
  std::vector<std::string> cells;
  for (std::string_view cell : SplitLine(line, ';')) {
    while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) cell.remove_prefix(1);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t')) cell.remove_suffix(1);
    cells.emplace_back(cell);
  }
  return cells;
}

bool IsFtHeader(const std::string& line) {
  const std::vector<std::string> cells = HeaderCells(line);
  if (cells.size() != 7 || cells[0] != "time") return false;
  return std::equal(kFtColumns.begin(), kFtColumns.end(), cells.begin() + 1);
}

// The trial folder `path` names: itself, or the folder of one of its files.
fs::path TrialFolder(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path;
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

bool IsLayout(const fs::path& folder) {
  std::error_code ec;
  for (const char* file : {"pos.csv", "ftl.csv", "ftr.csv"}) {
    if (!fs::is_regular_file(folder / file, ec)) return false;
  }
  const std::vector<std::string> pos = HeaderCells(FirstLine(folder / "pos.csv"));
  return pos.size() >= 2 && pos[0] == "time" && IsFtHeader(FirstLine(folder / "ftl.csv")) &&
         IsFtHeader(FirstLine(folder / "ftr.csv"));
}

// The model's joint for a CSV column: the same name, else `<x>_link` for `<x>_joint`.
std::string ModelJointName(const RobotModel* model, const std::string& column, std::size_t& renamed) {
  if (!model || model->FindJoint(column) >= 0) return column;
  if (column.ends_with("_joint")) {
    const std::string link = column.substr(0, column.size() - 6) + "_link";
    if (model->FindJoint(link) >= 0) {
      ++renamed;
      return link;
    }
  }
  return column;
}

class EurobenchImporter final : public Importer {
 public:
  std::string_view name() const override { return "eurobench"; }
  std::string_view description() const override {
    return "a Eurobench humanoid trial folder: pos/vel/acc/trq.csv, ftl/ftr.csv, gaitEvents.yaml, robot.yaml";
  }
  std::vector<std::string_view> extensions() const override { return {}; }
  int Probe(std::span<const std::byte>) const override { return 0; }
  // The folder, or one of the layout's own files in it (another file there is not the trial).
  int ProbePath(const fs::path& path) const override {
    std::error_code ec;
    if (!fs::is_directory(path, ec)) {
      const std::string file = path.filename().string();
      if (file != "pos.csv" && file != "vel.csv" && file != "acc.csv" && file != "trq.csv" && file != "ftl.csv" &&
          file != "ftr.csv" && file != "gaitEvents.yaml") {
        return 0;
      }
    }
    return IsLayout(TrialFolder(path)) ? 90 : 0;
  }

  std::optional<ImportedTrial> Read(const fs::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    const fs::path folder = TrialFolder(path);
    std::error_code ec;
    ImportReport report;
    for (const char* file : {"pos.csv", "ftl.csv", "ftr.csv"}) {
      if (!fs::is_regular_file(folder / file, ec)) {
        sink.Error((folder / file).string(), 0, 0, "missing: a Eurobench trial folder has pos.csv, ftl.csv and ftr.csv");
        return std::nullopt;
      }
    }
    // The robot: robot.yaml and its model.
    std::optional<RobotConfig> config;
    std::shared_ptr<RobotModel> model = FindRobot(folder, options, report, config, sink);
    if (!model || !config) return std::nullopt;

    // pos.csv first: its header says which columns are the base and which the joints.
    const std::array<std::string, 6> base_names = config->has_base_columns ? config->base_columns : kDefaultBase;
    std::vector<Stream> streams;
    std::size_t renamed = 0;
    std::vector<std::string> joints;  // pos.csv's joint columns, in file order
    std::optional<Stream> pos = ReadJointFile(folder / "pos.csv", base_names, *model, true, joints, renamed, options,
                                              report, sink);
    if (!pos) return std::nullopt;
    const std::vector<double> pos_stamps = pos->t;
    streams.push_back(std::move(*pos));
    if (renamed > 0) {
      report.notes.push_back(fmt::format("joints: {} columns named <x>_joint matched to the model's joints <x>_link "
                                         "(the RBDL frames' names, as eb_hum_bench maps them)",
                                         renamed));
    }
    bool ok = true;
    for (const char* file : {"vel.csv", "acc.csv", "trq.csv"}) {
      if (!fs::is_regular_file(folder / file, ec)) {
        report.notes.push_back(fmt::format("{}: not in the trial folder (optional)", file));
        continue;
      }
      std::vector<std::string> file_joints;
      std::size_t unused = 0;
      std::optional<Stream> stream =
          ReadJointFile(folder / file, base_names, *model, false, file_joints, unused, options, report, sink);
      if (!stream) {
        ok = false;
        continue;
      }
      streams.push_back(std::move(*stream));
    }
    for (const char* file : {"ftl.csv", "ftr.csv"}) {
      std::optional<Stream> stream = ReadFtFile(folder / file, options, sink);
      if (!stream) {
        ok = false;
        continue;
      }
      NoteNegativeForce(*stream, file, report);
      if (stream->t != pos_stamps) {
        report.notes.push_back(fmt::format("{}: its own time column (differs from pos.csv's by up to {:.4f} s); put onto "
                                           "the trial's time base by its stamps",
                                           file, MaxStampDifference(stream->t, pos_stamps)));
      }
      streams.push_back(std::move(*stream));
    }
    if (!ok) return std::nullopt;
    if (fs::is_regular_file(folder / "gaitEvents.yaml", ec)) {
      std::optional<eurobench::GaitEvents> events = eurobench::ReadGaitEvents(folder / "gaitEvents.yaml", sink);
      if (!events) return std::nullopt;
      streams.push_back(PlannedContacts(*events, pos_stamps, (folder / "gaitEvents.yaml").string(), report));
    } else {
      report.notes.push_back("gaitEvents.yaml: not in the trial folder; no planned contact phases");
    }

    AddFeet(*config, options.loaded_model != nullptr, *model, report, sink);
    TrialSettings settings = options.settings.value_or(TrialSettings{});
    if (!options.settings && config->gravity) {
      const Eigen::Vector3d& g = *config->gravity;
      if (std::abs(g.x()) > 1e-9 || std::abs(g.y()) > 1e-9 || !(g.z() < 0.0)) {
        sink.Warning(config->path.string(), config->gravity_line, 0,
                     fmt::format("gravity [{}, {}, {}] is not along -z; the analysis takes world z as up and uses |g| = {:.4f}",
                                 g.x(), g.y(), g.z(), g.norm()));
      }
      settings.gravity = g.norm();
      report.notes.push_back(fmt::format("gravity: {} m/s² from {}", settings.gravity, config->path.string()));
    }
    if (config->mass) {
      const double model_mass = model->TotalMass();
      if (std::abs(*config->mass - model_mass) > 0.01 * model_mass) {
        report.notes.push_back(fmt::format("mass: {} gives {} kg, the model's links sum to {:.2f} kg; the analysis uses the "
                                           "model's links (robot.yaml's mass is eb_hum_bench's normalization only)",
                                           config->path.string(), *config->mass, model_mass));
      }
    }

    std::optional<Assembled> assembled_or = AssembleOnMaster(streams, 0, options, report, sink);
    if (!assembled_or) return std::nullopt;
    Assembled& assembled = *assembled_or;
    ConvertBaseRates(assembled, report);
    return FinishTrial(folder.lexically_normal().filename().empty() ? folder.lexically_normal().parent_path().filename().string()
                                                                    : folder.lexically_normal().filename().string(),
                       std::move(assembled), std::shared_ptr<const RobotModel>(std::move(model)), settings,
                       std::move(report), path.string(), sink);
  }

 private:
  // robot.yaml and the model, by --model or the search the file comment describes.
  static std::shared_ptr<RobotModel> FindRobot(const fs::path& folder, const ImportOptions& options, ImportReport& report,
                                               std::optional<RobotConfig>& config, DiagnosticSink& sink) {
    std::error_code ec;
    fs::path yaml;
    fs::path model_file;
    std::string how;
    const auto is_yaml = [](const fs::path& p) { return p.extension() == ".yaml" || p.extension() == ".yml"; };
    if (!options.model.empty() && is_yaml(options.model)) {
      yaml = options.model, how = "given by --model";
    } else {
      if (!options.model.empty()) {
        model_file = options.model;
        if (fs::is_regular_file(options.model.parent_path() / kRobotYaml, ec)) {
          yaml = options.model.parent_path() / kRobotYaml, how = "beside the model given by --model";
        }
      }
      if (yaml.empty()) yaml = SearchRobotYaml(folder, how);
    }
    if (yaml.empty()) {
      sink.Error(folder.string(), 0, 0,
                 fmt::format("no robot.yaml: looked in {}, its parent and the parent's other folders; give it with "
                             "--model PATH/robot.yaml (or the model file with its robot.yaml beside it)",
                             folder.string()));
      return nullptr;
    }
    if (!fs::is_regular_file(yaml, ec)) {
      sink.Error(yaml.string(), 0, 0, "no such file (the robot.yaml given)");
      return nullptr;
    }
    config = eurobench::ReadRobotConfig(yaml, sink);
    if (!config) return nullptr;
    report.notes.push_back(fmt::format("robot: {} ({})", yaml.string(), how));
    if (options.loaded_model) {
      report.notes.push_back("model: the manifest's; robot.yaml's feet and soles are put on it");
      return std::make_shared<RobotModel>(*options.loaded_model);
    }
    if (model_file.empty()) {
      const fs::path dir = yaml.parent_path();
      std::vector<fs::path> tried{dir / config->model_file};
      if (!config->model_path.empty()) tried.push_back(dir / config->model_path / config->model_file);
      for (const fs::path& candidate : tried) {
        if (fs::is_regular_file(candidate, ec)) {
          model_file = candidate;
          break;
        }
      }
      if (model_file.empty()) {
        std::string where;
        for (const fs::path& candidate : tried) where += (where.empty() ? "" : ", ") + candidate.string();
        sink.Error(yaml.string(), config->model_line, 0,
                   fmt::format("robotmodel \"{}\" not found: looked at {}; give the model with --model FILE",
                               config->model_file, where));
        return nullptr;
      }
      report.notes.push_back(fmt::format("model: {} (robotmodel of {}{})", model_file.string(), yaml.filename().string(),
                                         model_file == tried.front() ? ", beside it" : ", under its modelpath"));
    } else {
      report.notes.push_back(fmt::format("model: {} (given by --model)", model_file.string()));
    }
    // robot.yaml supplies both soles: the loader must not warn that the model has none.
    ModelLoadOptions load;
    for (const std::string& foot : {config->foot_l, config->foot_r}) {
      const std::string link = foot.ends_with("_joint") ? foot.substr(0, foot.size() - 6) + "_link" : foot;
      load.supplied_soles.push_back({link, link, true});
      load.supplied_soles.push_back({foot, foot, true});
    }
    std::optional<RobotModel> model = LoadRobotModel(model_file, load, sink);
    if (!model) return nullptr;
    return std::make_shared<RobotModel>(std::move(*model));
  }

  static fs::path SearchRobotYaml(const fs::path& folder, std::string& how) {
    std::error_code ec;
    if (fs::is_regular_file(folder / kRobotYaml, ec)) {
      how = "in the trial's folder";
      return folder / kRobotYaml;
    }
    const fs::path parent = fs::absolute(folder, ec).lexically_normal().parent_path();
    if (fs::is_regular_file(parent / kRobotYaml, ec)) {
      how = "in the trial folder's parent";
      return parent / kRobotYaml;
    }
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(parent, ec)) {
      if (entry.is_directory(ec) && fs::is_regular_file(entry.path() / kRobotYaml, ec)) found.push_back(entry.path() / kRobotYaml);
    }
    if (found.size() == 1) {
      how = "the only one in a folder beside the trial's; --model overrides";
      return found.front();
    }
    return {};
  }

  // pos/vel/acc/trq.csv: time, the six base columns (by name), the joints by name.
  std::optional<Stream> ReadJointFile(const fs::path& file, const std::array<std::string, 6>& base_names,
                                      const RobotModel& model, bool is_pos, std::vector<std::string>& joints,
                                      std::size_t& renamed, const ImportOptions& options, ImportReport& report,
                                      DiagnosticSink& sink) const {
    TableLayout layout;
    layout.delimiter = ';';
    layout.header = true;
    const std::optional<TableShape> shape = ScanTable(file, layout, sink);
    if (!shape) return std::nullopt;
    if (shape->names.empty() || shape->names[0] != "time") {
      sink.Error(file.string(), shape->header_line, 1,
                 fmt::format("the first column is \"{}\"; expected time [s], as every Eurobench file starts",
                             shape->names.empty() ? "" : shape->names[0]));
      return std::nullopt;
    }
    const std::string stem = file.stem().string();
    std::array<std::size_t, 6> base{};
    std::size_t base_found = 0;
    for (std::size_t i = 0; i < 6; ++i) {
      const auto it = std::find(shape->names.begin(), shape->names.end(), base_names[i]);
      base[i] = it == shape->names.end() ? kNoTimeColumn : static_cast<std::size_t>(it - shape->names.begin());
      base_found += it != shape->names.end();
    }
    if (base_found != 0 && base_found != 6) {
      sink.Error(file.string(), shape->header_line, 0,
                 fmt::format("only {} of the six base columns ({}, ...) are in the header; expected all six or none",
                             base_found, base_names[0]));
      return std::nullopt;
    }
    if (is_pos && base_found == 0) {
      sink.Error(file.string(), shape->header_line, 0,
                 fmt::format("no base columns {}..{} in the header (robot.yaml's base_link names them)", base_names[0],
                             base_names[5]));
      return std::nullopt;
    }
    StreamSpec spec;
    spec.format = std::string(name());
    spec.time_column = 0;
    spec.gap_factor = options.gap_factor;
    const auto columns = [&](Role role, std::string qualifier, std::string frame, std::vector<std::string> components,
                             std::vector<std::size_t> cols, Interpolation how) {
      ChannelColumns c;
      c.key = {role, std::move(qualifier)};
      c.frame = std::move(frame);
      c.components = std::move(components);
      c.columns = std::move(cols);
      c.how = how;
      spec.channels.push_back(std::move(c));
    };
    const std::set<std::size_t> base_set(base.begin(), base.end());
    ChannelColumns joint_channel;
    std::set<std::string> seen;
    for (std::size_t c = 1; c < shape->names.size(); ++c) {
      if (!seen.insert(shape->names[c]).second) {
        sink.Error(file.string(), shape->header_line, 0,
                   fmt::format("column \"{}\" appears twice in the header; each joint is one column", shape->names[c]));
        return std::nullopt;
      }
      if (base_set.count(c)) continue;
      joint_channel.columns.push_back(c);
      joint_channel.components.push_back(ModelJointName(&model, shape->names[c], renamed));
      if (is_pos) joints.push_back(shape->names[c]);
    }
    const Role joint_role = stem == "pos"   ? Role::kJointPositions
                            : stem == "vel" ? Role::kJointVelocities
                            : stem == "acc" ? Role::kJointAccelerations
                                            : Role::kJointTorques;
    if (!joint_channel.columns.empty()) {
      joint_channel.key = {joint_role, ""};
      joint_channel.how = Interpolation::kLinear;
      spec.channels.push_back(std::move(joint_channel));
    }
    const std::vector<std::string> zyx{"rz", "ry", "rx"};
    const bool all_zero_base = base_found == 6 && stem == "acc" && BaseColumnsAllZero(file, *shape, base, sink);
    if (base_found == 6) {
      if (stem == "pos") {
        columns(Role::kBasePosition, "", "W", {"x", "y", "z"}, {base[0], base[1], base[2]}, Interpolation::kLinear);
        columns(Role::kBaseRpy, "", "W", {"roll", "pitch", "yaw"}, {base[5], base[4], base[3]}, Interpolation::kAngle);
        report.notes.push_back(fmt::format("base: pos.csv's {}, {}, {} = p_WB; {}, {}, {} = the angles of R_WB = "
                                           "Rz·Ry·Rx (yaw, pitch, roll)",
                                           base_names[0], base_names[1], base_names[2], base_names[3], base_names[4],
                                           base_names[5]));
      } else if (stem == "vel") {
        columns(Role::kBaseLinearVelocity, "", "W", {"x", "y", "z"}, {base[0], base[1], base[2]}, Interpolation::kLinear);
        columns(Role::kOther, kZyxRate, "", zyx, {base[3], base[4], base[5]}, Interpolation::kLinear);
      } else if (stem == "acc" && !all_zero_base) {
        columns(Role::kBaseLinearAcceleration, "", "W", {"x", "y", "z"}, {base[0], base[1], base[2]}, Interpolation::kLinear);
        columns(Role::kOther, kZyxAcc, "", zyx, {base[3], base[4], base[5]}, Interpolation::kLinear);
      } else {
        columns(Role::kOther, stem + "_base", "", {"tx", "ty", "tz", "rz", "ry", "rx"},
                {base[0], base[1], base[2], base[3], base[4], base[5]}, Interpolation::kLinear);
        report.notes.push_back(
            stem == "acc" ? "acc.csv: the six base columns are zero in every row, not a logged acceleration; kept as "
                            "other:acc_base, the analysis differentiates the base's motion"
                          : fmt::format("{}.csv: the six base columns (a virtual base wrench) kept as other:{}_base", stem, stem));
      }
    }
    std::optional<Stream> stream = ReadStream(file, *shape, spec, sink);
    if (!stream) return std::nullopt;
    if (is_pos) NoteConstantColumns(*stream, report);
    return stream;
  }

  // A base column zero in every row: the head of the file is enough to tell it is not (and the
  // whole file is read only when the head is all zero).
  static bool BaseColumnsAllZero(const fs::path& file, const TableShape& shape, const std::array<std::size_t, 6>& base,
                                 DiagnosticSink&) {
    std::ifstream in(file, std::ios::binary);
    std::string line;
    for (int i = 0; i < shape.header_line && std::getline(in, line); ++i) {
    }
    while (std::getline(in, line)) {
      const std::vector<std::string_view> cells = SplitLine(line, ';');
      for (std::size_t c : base) {
        if (c >= cells.size()) continue;
        bool number = false;
        const double v = ParseCell(cells[c], number);
        if (number && v != 0.0) return false;
      }
    }
    return true;
  }

  std::optional<Stream> ReadFtFile(const fs::path& file, const ImportOptions& options, DiagnosticSink& sink) const {
    TableLayout layout;
    layout.delimiter = ';';
    layout.header = true;
    const std::optional<TableShape> shape = ScanTable(file, layout, sink);
    if (!shape) return std::nullopt;
    std::vector<std::size_t> cols;
    for (const char* wanted : {"time", "force_x", "force_y", "force_z", "torque_x", "torque_y", "torque_z"}) {
      const auto it = std::find(shape->names.begin(), shape->names.end(), wanted);
      if (it == shape->names.end()) {
        sink.Error(file.string(), shape->header_line, 0,
                   fmt::format("no column \"{}\" in the header; expected time;force_x;force_y;force_z;torque_x;torque_y;torque_z",
                               wanted));
        return std::nullopt;
      }
      cols.push_back(static_cast<std::size_t>(it - shape->names.begin()));
    }
    const std::string sensor = file.stem().string();  // ftl, ftr
    StreamSpec spec;
    spec.format = std::string(name());
    spec.time_column = cols[0];
    spec.gap_factor = options.gap_factor;
    ChannelColumns force, moment;
    force.key = {Role::kFootForce, sensor};
    moment.key = {Role::kFootMoment, sensor};
    force.frame = moment.frame = "world_at_sensor";
    force.components = moment.components = {"x", "y", "z"};
    force.columns = {cols[1], cols[2], cols[3]};
    moment.columns = {cols[4], cols[5], cols[6]};
    spec.channels.push_back(std::move(force));
    spec.channels.push_back(std::move(moment));
    return ReadStream(file, *shape, spec, sink);
  }

  // The sensor at sole_pos and the sole from its corners, on each foot's link.
  // A manifest's model (`keep_given`) keeps the sensors named ftl/ftr and the soles on the feet it
  // gives: a manifest's `sensors:` and `soles:` override robot.yaml's.
  static void AddFeet(const RobotConfig& config, bool keep_given, RobotModel& model, ImportReport& report,
                      DiagnosticSink& sink) {
    struct Foot {
      const std::string& joint;
      int line;
      const std::vector<Eigen::Vector3d>& corners;
      int corners_line;
      const char* side;
      const char* sensor;
      const char* sole;
    };
    for (const Foot& foot : {Foot{config.foot_l, config.foot_l_line, config.sole_shape_l, config.sole_l_line, "left", "ftl", "sole_l"},
                             Foot{config.foot_r, config.foot_r_line, config.sole_shape_r, config.sole_r_line, "right", "ftr", "sole_r"}}) {
      std::size_t renamed = 0;
      const std::string joint = ModelJointName(&model, foot.joint, renamed);
      int link = model.FindJoint(joint);
      if (link < 0) link = model.FindLink(foot.joint);
      if (link < 0) {
        sink.Error(config.path.string(), foot.line, 0,
                   fmt::format("foot_{} \"{}\" is no joint or link of the model {} (nor is \"{}\")", foot.side[0], foot.joint,
                               model.name, joint));
        continue;
      }
      const std::string& link_name = model.links[static_cast<std::size_t>(link)].name;
      const RigidTransform X_LF = SoleFrame(config.sole_pos, foot.corners);
      if (keep_given && model.FindSensor(foot.sensor) != nullptr) {
        report.notes.push_back(fmt::format("{} foot: sensor {} as the manifest gives it (robot.yaml's sole_pos not used)",
                                           foot.side, foot.sensor));
      } else {
        Sensor sensor;
        sensor.name = foot.sensor;
        sensor.type = Sensor::Type::kForceTorque;
        sensor.link = link;
        sensor.X_LS = RigidTransform{X_LF.R, config.sole_pos};
        sensor.side = foot.side;
        sensor.side_origin = fmt::format("{}:{} foot_{}", config.path.filename().string(), foot.line, foot.side[0]);
        std::erase_if(model.sensors, [&](const Sensor& s) { return s.name == sensor.name; });
        model.sensors.push_back(sensor);
      }
      if (keep_given && model.FindSoleOnLink(link) != nullptr) {
        report.notes.push_back(fmt::format("{} foot: sole {} as the manifest gives it (robot.yaml's sole_shape_{} not used)",
                                           foot.side, model.FindSoleOnLink(link)->name, foot.side[0]));
        continue;
      }
      Sole sole;
      sole.name = foot.sole;
      sole.link = link;
      sole.X_LF = X_LF;
      std::vector<Eigen::Vector2d> points;
      for (const Eigen::Vector3d& corner : foot.corners) points.push_back((X_LF.R.transpose() * (corner - X_LF.p)).head<2>());
      sole.polygon_F = ConvexHull(points);
      sole.origin = fmt::format("{}:{} sole_shape_{}", config.path.filename().string(), foot.corners_line, foot.side[0]);
      sole.side = foot.side;
      sole.side_origin = fmt::format("{}:{} foot_{}", config.path.filename().string(), foot.line, foot.side[0]);
      std::erase_if(model.soles, [&](const Sole& s) { return s.link == link; });
      model.soles.push_back(sole);
      const Eigen::Vector3d z_L = X_LF.R.col(2);
      report.notes.push_back(fmt::format(
          "{} foot: sensor {} on link {} (foot_{} {}) at sole_pos ({}, {}, {}), wrench with world-aligned axes about it "
          "(world_at_sensor); sole {} from sole_shape_{}: {} corners, the plane normal ({:g}, {:g}, {:g}) of the link frame "
          "taken as up (the link's origin is above its sole)",
          foot.side, foot.sensor, link_name, foot.side[0], foot.joint, config.sole_pos.x(), config.sole_pos.y(),
          config.sole_pos.z(), foot.sole, foot.side[0], foot.corners.size(), z_L.x() + 0.0, z_L.y() + 0.0, z_L.z() + 0.0));
    }
  }

  // The sole frame in the link frame: the corners' plane is the link axis along which they do not
  // spread; z points from the sole towards the link's origin; x along the sole's longer extent.
  static RigidTransform SoleFrame(const Eigen::Vector3d& sole_pos, const std::vector<Eigen::Vector3d>& corners) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300), mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& c : corners) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c), mean += c;
    if (!corners.empty()) mean /= static_cast<double>(corners.size());
    const Eigen::Vector3d spread = hi - lo;
    int normal = 0;
    spread.minCoeff(&normal);
    const int a = (normal + 1) % 3, b = (normal + 2) % 3;
    const int along = spread[a] >= spread[b] ? a : b;
    Eigen::Vector3d z = Eigen::Vector3d::Unit(normal);
    if (mean[normal] > 0.0) z = -z;  // the sole lies on the +axis side of the origin: up is -axis
    const Eigen::Vector3d x = Eigen::Vector3d::Unit(along);
    RigidTransform X_LF;
    X_LF.R.col(0) = x;
    X_LF.R.col(1) = z.cross(x);
    X_LF.R.col(2) = z;
    X_LF.p = sole_pos;
    X_LF.p[normal] = mean[normal];
    return X_LF;
  }

  static Stream PlannedContacts(const eurobench::GaitEvents& events, const std::vector<double>& t, const std::string& file,
                                ImportReport& report) {
    Stream stream;
    stream.t = t;
    stream.report.path = file;
    stream.report.format = "eurobench";
    stream.report.rows_read = stream.report.rows_kept = t.size();
    for (const auto& [foot, sensor, side] : {std::tuple{&events.left, "ftl", "left"}, std::tuple{&events.right, "ftr", "right"}}) {
      const std::vector<double> contact = eurobench::ContactOnStamps(*foot, t, side, report.notes);
      Series series({"in_contact"}, t.size());
      for (std::size_t k = 0; k < t.size(); ++k) series.Set(0, k, contact[k]);
      stream.Add(Channel{{Role::kPlannedContact, sensor}, "", file + ": " + side + " heel strikes and toe offs", std::move(series)},
                 Interpolation::kHold);
      stream.report.channels.push_back(fmt::format("planned_contact:{} ({} heel strikes, {} toe offs)", sensor,
                                                   foot->heel_strike.size(), foot->toe_off.size()));
    }
    report.notes.push_back(fmt::format("gait events: {} to planned_contact:ftl and :ftr (in contact from a heel strike "
                                       "to the next toe off, on pos.csv's stamps)",
                                       file));
    return stream;
  }

  static void NoteConstantColumns(const Stream& stream, ImportReport& report) {
    for (const Channel& channel : stream.channels) {
      if (channel.key.role != Role::kJointPositions) continue;
      std::vector<std::string> constant;
      for (std::size_t c = 0; c < channel.series.components(); ++c) {
        bool same = true;
        for (std::size_t k = 1; k < channel.series.size() && same; ++k) same = channel.series.value(c, k) == channel.series.value(c, 0);
        if (same) constant.push_back(channel.series.component_names()[c]);
      }
      if (!constant.empty()) {
        report.notes.push_back(fmt::format("pos.csv: {} of {} joints never move (constant in every row), e.g. {}", constant.size(),
                                           channel.series.components(), constant.front()));
      }
    }
  }

  static void NoteNegativeForce(const Stream& stream, const std::string& file, ImportReport& report) {
    for (const Channel& channel : stream.channels) {
      if (channel.key.role != Role::kFootForce) continue;
      std::size_t negative = 0;
      double least = 0.0;
      for (std::size_t k = 0; k < channel.series.size(); ++k) {
        const double fz = channel.series.value(2, k);
        if (fz < 0.0) ++negative, least = std::min(least, fz);
      }
      if (negative > 0) {
        report.notes.push_back(fmt::format("{}: force_z < 0 in {} of {} rows (least {} N): the unloaded sensor's offset; "
                                           "contact detection reads these rows as no contact",
                                           file, negative, channel.series.size(), least));
      }
    }
  }

  static double MaxStampDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double worst = 0.0;
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    return worst;
  }

  // The Euler-angle rates (and second derivatives) of the base into ω_WB and α_WB in world, with
  // the base angles on the same (trial) time base; NaN where any input is unknown.
  static void ConvertBaseRates(Assembled& assembled, ImportReport& report) {
    const Channel* rpy = nullptr;
    for (const Channel& channel : assembled.channels) {
      if (channel.key.role == Role::kBaseRpy) rpy = &channel;
    }
    const auto find = [&](const char* qualifier) -> Channel* {
      for (Channel& channel : assembled.channels) {
        if (channel.key.role == Role::kOther && channel.key.qualifier == qualifier) return &channel;
      }
      return nullptr;
    };
    Channel* rate = find(kZyxRate);
    Channel* acc = find(kZyxAcc);
    const std::size_t n = assembled.time.size();
    const auto angles = [&](std::size_t k, Eigen::Vector3d& zyx) {
      if (!rpy || !rpy->series.sample_valid(k)) return false;
      zyx = Eigen::Vector3d(rpy->series.value(2, k), rpy->series.value(1, k), rpy->series.value(0, k));
      return true;
    };
    const auto vec = [](const Channel* c, std::size_t k, Eigen::Vector3d& v) {
      if (!c || !c->series.sample_valid(k)) return false;
      v = Eigen::Vector3d(c->series.value(0, k), c->series.value(1, k), c->series.value(2, k));
      return true;
    };
    std::vector<Channel> made;
    if (rate) {
      Series omega({"x", "y", "z"}, n);
      for (std::size_t k = 0; k < n; ++k) {
        Eigen::Vector3d zyx, d;
        if (!angles(k, zyx) || !vec(rate, k, d)) continue;
        const Eigen::Vector3d w = eurobench::AngularVelocityFromZyxRates(zyx, d);
        for (std::size_t c = 0; c < 3; ++c) omega.Set(c, k, w[static_cast<Eigen::Index>(c)]);
      }
      made.push_back(Channel{{Role::kBaseAngularVelocity, ""}, "W", "vel.csv: rz, ry, rx rates to ω_WB in world", std::move(omega)});
      report.notes.push_back("base: vel.csv's rz, ry, rx are Euler-angle rates, not an angular velocity; turned into ω_WB "
                             "in world with the z-y-x rate matrix and pos.csv's angles");
    }
    if (acc) {
      Series alpha({"x", "y", "z"}, n);
      for (std::size_t k = 0; k < n; ++k) {
        Eigen::Vector3d zyx, d, dd;
        if (!angles(k, zyx) || !vec(rate, k, d) || !vec(acc, k, dd)) continue;
        const Eigen::Vector3d a = eurobench::AngularAccelerationFromZyxRates(zyx, d, dd);
        for (std::size_t c = 0; c < 3; ++c) alpha.Set(c, k, a[static_cast<Eigen::Index>(c)]);
      }
      made.push_back(Channel{{Role::kBaseAngularAcceleration, ""}, "W", "acc.csv: rz, ry, rx to α_WB in world", std::move(alpha)});
      report.notes.push_back("base: acc.csv's rz, ry, rx are second derivatives of the Euler angles; turned into α_WB in "
                             "world with vel.csv's rates and pos.csv's angles");
    }
    std::erase_if(assembled.channels, [](const Channel& c) {
      return c.key.role == Role::kOther && (c.key.qualifier == kZyxRate || c.key.qualifier == kZyxAcc);
    });
    for (Channel& channel : made) assembled.channels.push_back(std::move(channel));
  }
};

}  // namespace

std::unique_ptr<Importer> MakeEurobenchImporter() { return std::make_unique<EurobenchImporter>(); }

}  // namespace zmpkit::io
