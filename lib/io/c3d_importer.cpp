// c3d: a C3D motion-capture file (lib/io/c3d/ decodes it) as a Trial. What goes where
// (docs/formats.md, "C3D"):
//   - each force plate N: foot_force:plateN and foot_moment:plateN, the wrench on the subject in
//     the lab frame (frame "W": moment about the lab origin; the plate's calibrated reading, the ground
//     reaction as BTK and ezc3d take it), other:plateN_cop (the CoP, masked
//     below ImportOptions::plate_cop_min_force_n) and other:plateN_free_moment;
//   - every analog channel: other:analog:<label>, scaled, in the file's units (ANALOG:UNITS);
//   - every point: other:marker:<label> [m]; a point named CentreOfMass/CenterOfMass/CoM:
//     com_position;
//   - EVENT (foot strike, foot off, ...): notes in the report.
// The analog rate is the point rate x samples per frame; the analog samples are the master time
// base when the file has any (the force plates are what a ZMP needs), the points resampled onto
// them linearly (recorded as resamplings, samples past the last frame masked). A Y-up lab
// (POINT:Y_SCREEN = +Y, or plates lying in the x-z plane) is turned to Z-up, with a note.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "io/builtin.h"
#include "io/c3d/c3d_file.h"
#include "io/c3d/force_plates.h"
#include "io/finish.h"

namespace zmpkit::io {

namespace {

using c3d::C3dFile;

const std::vector<std::string> kXyz{"x", "y", "z"};

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string ScreenAxis(const C3dFile& file, const char* name) {
  const c3d::Parameter* p = file.Find("POINT", name);
  return p && !p->strings.empty() ? Upper(p->strings[0]) : "";
}

// The rotation from the file's lab axes to zmpkit's Z-up ones, and why.
Eigen::Matrix3d LabRotation(const C3dFile& file, std::vector<std::string>& notes) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  std::string up = ScreenAxis(file, "Y_SCREEN");
  std::string why = "POINT:Y_SCREEN";
  if (up != "+Y" && up != "-Y" && up != "+Z" && up != "-Z") {
    up.clear();
    // No screen axes: the plates' surfaces tell which axis is vertical.
    const c3d::Parameter* corners = file.Find("FORCE_PLATFORM", "CORNERS");
    if (corners && corners->numbers.size() >= 12) {
      const auto& v = corners->numbers;
      const Eigen::Vector3d c0(v[0], v[1], v[2]), c1(v[3], v[4], v[5]), c3(v[9], v[10], v[11]);
      const Eigen::Vector3d normal = (c0 - c1).cross(c0 - c3);
      if (std::abs(normal.y()) > std::abs(normal.z()) && std::abs(normal.y()) > std::abs(normal.x())) {
        up = "+Y", why = "the first force plate lies in the x-z plane";
      }
    }
  }
  if (up == "+Y") {
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // +90° about x: y -> z
  } else if (up == "-Y") {
    R << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  } else if (up == "-Z") {
    R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  }
  if (!R.isIdentity()) {
    notes.push_back(fmt::format("lab frame: {} is up ({}); every point, plate and wrench rotated into a Z-up frame "
                                "(x kept)",
                                up, why));
  }
  return R;
}

bool IsComLabel(const std::string& label) {
  const std::string u = Upper(label);
  return u == "COM" || u == "CENTREOFMASS" || u == "CENTEROFMASS" || u == "CENTRE_OF_MASS" || u == "CENTER_OF_MASS";
}

void AddEvents(const C3dFile& file, std::vector<std::string>& notes) {
  const c3d::Parameter* times = file.Find("EVENT", "TIMES");
  if (!times) return;
  const c3d::Parameter* labels = file.Find("EVENT", "LABELS");
  const c3d::Parameter* contexts = file.Find("EVENT", "CONTEXTS");
  const c3d::Parameter* used = file.Find("EVENT", "USED");
  std::size_t n = times->numbers.size() / 2;
  if (used && !used->numbers.empty() && used->numbers[0] >= 0 && used->numbers[0] <= 65535) {
    n = std::min(n, static_cast<std::size_t>(used->numbers[0]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    // TIMES is 2 x USED: minutes, then seconds.
    const double t = 60.0 * times->numbers[2 * i] + times->numbers[2 * i + 1];
    const std::string label = labels && i < labels->strings.size() ? labels->strings[i] : "event";
    const std::string context = contexts && i < contexts->strings.size() ? contexts->strings[i] : "";
    notes.push_back(fmt::format("event: {}{}{} at t = {:.4f} s", context, context.empty() ? "" : " ", label, t));
  }
}

std::vector<double> Stamps(double t0, double step, std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = t0 + static_cast<double>(k) * step;
  return t;
}

FileReport FileReportOf(const std::filesystem::path& path, std::size_t rows, std::size_t columns, const std::vector<double>& t,
                        double rate) {
  FileReport r;
  r.path = path.string();
  r.format = "c3d";
  r.rows_read = r.rows_kept = rows;
  r.columns = columns;
  r.t_first = t.empty() ? 0.0 : t.front();
  r.t_last = t.empty() ? 0.0 : t.back();
  r.rate_hz = rate;
  return r;
}

Series SeriesOf(const Eigen::Matrix3Xd& m) { return Series::FromValues(kXyz, m); }

class C3dImporter final : public Importer {
 public:
  std::string_view name() const override { return "c3d"; }
  std::string_view description() const override {
    return "C3D motion capture (Intel/DEC/SGI, int or float): force plates TYPE 1-4, points, analog, events";
  }
  std::vector<std::string_view> extensions() const override { return {".c3d", ".C3D"}; }
  int Probe(std::span<const std::byte> head) const override {
    if (head.size() < 2 || static_cast<std::uint8_t>(head[1]) != 0x50 || static_cast<std::uint8_t>(head[0]) == 0) return 0;
    const std::size_t at = (static_cast<std::size_t>(head[0]) - 1) * 512 + 3;
    if (at < head.size()) {
      const auto type = static_cast<std::uint8_t>(head[at]);
      return type >= 84 && type <= 86 ? 95 : 0;
    }
    // The parameter section lies beyond the probe's bytes: a header block with NUL bytes (a text
    // file has none) is likely C3D, and a name match decides.
    for (std::size_t i = 2; i < std::min<std::size_t>(head.size(), 512); ++i) {
      if (head[i] == std::byte{0}) return 30;
    }
    return 0;
  }
  int ProbePath(const std::filesystem::path& path) const override {
    const std::string ext = Upper(path.extension().string());
    return ext == ".C3D" ? 40 : 0;
  }

  std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    const std::string where = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      sink.Error(where, 0, 0, "cannot open the file");
      return std::nullopt;
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    C3dFile file;
    try {
      file = c3d::DecodeC3d(bytes);
    } catch (const c3d::ParseError& e) {
      sink.Error(where, 0, 0, fmt::format("byte {}: {}", e.offset(), e.what()));
      return std::nullopt;
    }
    ImportReport report;
    std::vector<std::string> warnings = file.warnings;
    report.notes.push_back(fmt::format("C3D: {} processor, {} data; {} points at {:.6g} Hz, {} analog channels at "
                                       "{:.6g} Hz ({} per frame), {} frames from frame {}",
                                       ToString(file.processor), file.real ? "float" : "16-bit integer",
                                       file.point_labels.size(), file.point_rate_hz, file.analog.rows(),
                                       file.point_rate_hz * static_cast<double>(file.analog_per_point), file.analog_per_point,
                                       file.frames, file.first_frame));
    for (const std::string& note : file.notes) report.notes.push_back(note);
    double length_to_m = 1e-3;
    if (std::optional<double> f = c3d::LengthUnitToMetres(file.point_units)) {
      length_to_m = *f;
    } else {
      warnings.push_back(fmt::format("POINT:UNITS is '{}', not mm, cm or m; points and plate corners taken as mm", file.point_units));
    }
    const Eigen::Matrix3d R_lab = LabRotation(file, report.notes);
    std::vector<c3d::ForcePlate> plates;
    try {
      plates = c3d::ReadForcePlates(file, length_to_m, R_lab, report.notes, warnings);
    } catch (const c3d::ParseError& e) {
      sink.Error(where, 0, 0, fmt::format("byte {}: {}", e.offset(), e.what()));
      return std::nullopt;
    }
    for (const std::string& w : warnings) sink.Warning(where, 0, 0, w);
    if (file.frames == 0 || (file.points.rows() == 0 && file.analog.rows() == 0)) {
      sink.Error(where, 0, 0, fmt::format("no samples: {} frames, {} points, {} analog channels", file.frames,
                                          file.point_labels.size(), file.analog.rows()));
      return std::nullopt;
    }
    const double point_step = 1.0 / file.point_rate_hz;
    const double t0 = (static_cast<double>(file.first_frame) - 1.0) * point_step;  // frame 1 at t = 0

    // Points, on the frame stamps.
    Stream points;
    points.t = Stamps(t0, point_step, file.frames);
    points.report = FileReportOf(path, file.frames, file.point_labels.size(), points.t, file.point_rate_hz);
    points.report.values_masked = 3 * file.invalid_point_samples;
    bool have_com = false;
    std::set<std::string> taken;
    const auto unique = [&](std::string name) {
      std::string candidate = name;
      for (int k = 2; !taken.insert(candidate).second; ++k) candidate = fmt::format("{}#{}", name, k);
      return candidate;
    };
    for (std::size_t i = 0; i < file.point_labels.size(); ++i) {
      Eigen::Matrix3Xd p = R_lab * (file.points.middleRows(static_cast<Eigen::Index>(3 * i), 3) * length_to_m);
      Channel channel;
      const bool com = !have_com && IsComLabel(file.point_labels[i]);
      channel.key = com ? ChannelKey{Role::kComPosition, ""} : ChannelKey{Role::kOther, unique("marker:" + file.point_labels[i])};
      have_com = have_com || com;
      channel.frame = "W";
      channel.source = fmt::format("{}: point {} '{}'", path.filename().string(), i + 1, file.point_labels[i]);
      channel.series = SeriesOf(p);
      points.report.channels.push_back(fmt::format("{} (point {})", ChannelLabel(channel.key), i + 1));
      points.Add(std::move(channel), Interpolation::kLinear);
    }
    if (file.invalid_point_samples) {
      report.notes.push_back(fmt::format("{} point samples marked invalid by their residual word: masked", file.invalid_point_samples));
    }

    // Analog channels and the plates, on the analog stamps.
    Stream analog;
    const double analog_rate = file.point_rate_hz * static_cast<double>(file.analog_per_point);
    const std::size_t analog_samples = static_cast<std::size_t>(file.analog.cols());
    if (file.analog.rows() > 0) {
      analog.t = Stamps(t0, 1.0 / analog_rate, analog_samples);
      analog.report = FileReportOf(path, analog_samples, static_cast<std::size_t>(file.analog.rows()), analog.t, analog_rate);
      const c3d::Parameter* rate = file.Find("ANALOG", "RATE");
      if (rate && !rate->numbers.empty() && std::abs(rate->numbers[0] - analog_rate) > 1e-6 * analog_rate) {
        sink.Warning(where, 0, 0, fmt::format("ANALOG:RATE is {:.6g} Hz, but the data hold {} samples per {:.6g} Hz frame: "
                                              "{:.6g} Hz used",
                                              rate->numbers[0], file.analog_per_point, file.point_rate_hz, analog_rate));
      }
    }
    for (const c3d::ForcePlate& plate : plates) {
      const c3d::PlateSeries s = c3d::ComputePlateSeries(plate, file.analog, options.plate_cop_min_force_n);
      const std::string q = fmt::format("plate{}", plate.number);
      std::string numbers;  // 1-based, as FORCE_PLATFORM:CHANNEL gives them
      for (std::size_t c : plate.channels) numbers += fmt::format("{}{}", numbers.empty() ? "" : ",", c + 1);
      const std::string source = fmt::format("{}: force plate {} (TYPE {}), analog channels {}", path.filename().string(),
                                             plate.number, plate.type, numbers);
      const auto add = [&](Role role, const std::string& qualifier, const Eigen::Matrix3Xd& m) {
        Channel channel{{role, qualifier}, "W", source, SeriesOf(m)};
        analog.report.channels.push_back(ChannelLabel(channel.key));
        analog.Add(std::move(channel), Interpolation::kLinear);
      };
      add(Role::kFootForce, q, s.force_W);
      add(Role::kFootMoment, q, s.moment_W);
      add(Role::kOther, q + "_cop", s.cop_W);
      add(Role::kOther, q + "_free_moment", s.free_moment_W);
      if (s.peak_fz_W < 0) {
        sink.Warning(where, 0, 0, fmt::format("force plate {}: its largest vertical force, {:.1f} N, points down in the lab: "
                                              "the file may hold the force on the plate rather than the ground reaction; "
                                              "kept as recorded",
                                              plate.number, s.peak_fz_W));
      }
      // FORCE_PLATFORM:ZERO names the frames of the plate's baseline. ezc3d does not subtract it and
      // neither does zmpkit; what it would remove is said, so that a user can judge.
      const c3d::Parameter* zero = file.Find("FORCE_PLATFORM", "ZERO");
      if (zero && zero->numbers.size() >= 2 && zero->numbers[0] >= 1 && zero->numbers[1] >= zero->numbers[0] &&
          zero->numbers[1] <= static_cast<double>(file.frames)) {
        const auto first = static_cast<Eigen::Index>((zero->numbers[0] - 1) * static_cast<double>(file.analog_per_point));
        const auto count = static_cast<Eigen::Index>((zero->numbers[1] - zero->numbers[0] + 1) * static_cast<double>(file.analog_per_point));
        const double baseline = s.force_W.row(2).segment(first, count).mean();
        report.notes.push_back(fmt::format("force plate {}: FORCE_PLATFORM:ZERO names frames {}-{} as its baseline; not "
                                           "subtracted (as ezc3d); the vertical force averages {:.3g} N there",
                                           plate.number, zero->numbers[0], zero->numbers[1], baseline));
      }
      report.notes.push_back(fmt::format("force plate {} (TYPE {}): the ground reaction wrench in "
                                         "the lab frame, moment about the lab origin; CoP and free moment masked in {} of "
                                         "{} samples where |Fz| < {:g} N",
                                         plate.number, plate.type, s.cop_masked, analog_samples, options.plate_cop_min_force_n));
    }
    for (Eigen::Index c = 0; c < file.analog.rows(); ++c) {
      const auto row = static_cast<std::size_t>(c);
      Channel channel;
      channel.key = {Role::kOther, unique("analog:" + file.analog_labels[row])};
      channel.source = fmt::format("{}: analog channel {} ({})", path.filename().string(), row + 1, file.analog_units[row]);
      channel.series = Series::FromValues({"value"}, file.analog.row(c));
      analog.report.channels.push_back(fmt::format("{} (analog {}, {})", ChannelLabel(channel.key), row + 1, file.analog_units[row]));
      analog.Add(std::move(channel), Interpolation::kLinear);
    }
    if (!file.analog_labels.empty()) {
      report.notes.push_back("analog channels kept in the file's units after ANALOG:SCALE, OFFSET and GEN_SCALE");
    }
    AddEvents(file, report.notes);

    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;
    std::vector<Stream> streams;
    std::size_t master = 0;
    if (!analog.channels.empty()) streams.push_back(std::move(analog));
    if (!points.channels.empty()) streams.push_back(std::move(points));
    std::optional<Assembled> assembled = AssembleOnMaster(streams, master, options, report, sink);
    if (!assembled) return std::nullopt;
    return FinishTrial(path.stem().string(), std::move(*assembled), std::move(model),
                       options.settings.value_or(TrialSettings{}), std::move(report), where, sink);
  }
};

}  // namespace

std::unique_ptr<Importer> MakeC3dImporter() { return std::make_unique<C3dImporter>(); }

}  // namespace zmpkit::io
