// FORCE_PLATFORM parameters to plates, and each plate's samples to a wrench, CoP and free moment
// on the subject in the lab frame.

#include "io/c3d/force_plates.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace zmpkit::io::c3d {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Analog units as C3D writers spell them: N (or "nt"), N·mm, N·m, lengths.
std::optional<double> AnalogUnitToSi(const std::string& unit) {
  std::string u = Lower(unit);
  std::string compact;
  for (char c : u) {
    if (c != '.' && c != '*' && c != ' ' && c != '-') compact += c;
  }
  if (compact == "n" || compact == "nt" || compact == "newton" || compact == "newtons") return 1.0;
  if (compact == "nmm" || compact == "ntmm") return 1e-3;
  if (compact == "nm" || compact == "ntm") return 1.0;
  if (compact == "mm") return 1e-3;
  if (compact == "cm") return 1e-2;
  if (compact == "m") return 1.0;
  return std::nullopt;
}

// What each channel of a plate type measures, for its default unit: 'f' force (N), 'm' moment
// (N·mm), 'l' length (mm).
const char* ChannelKinds(int type) {
  switch (type) {
    case 1: return "fffllm";
    case 3: return "ffffffff";
    default: return "fffmmm";
  }
}

}  // namespace

Eigen::Matrix3d PlateRotation(const Eigen::Matrix<double, 3, 4>& c) {
  const Eigen::Vector3d x = (c.col(0) - c.col(1)).normalized();
  const Eigen::Vector3d z = x.cross(c.col(0) - c.col(3)).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R << x, y, z;
  return R;
}

std::vector<ForcePlate> ReadForcePlates(const C3dFile& file, double length_to_m, const Eigen::Matrix3d& R_lab,
                                        std::vector<std::string>& notes, std::vector<std::string>& warnings) {
  std::vector<ForcePlate> plates;
  const Parameter* used = file.Find("FORCE_PLATFORM", "USED");
  // Every number converted to an integer is range-checked first (a float NaN or 1e30 cast is undefined).
  if (!used || used->numbers.empty() || !(used->numbers[0] >= 1)) return plates;
  if (!(used->numbers[0] <= 255)) {
    throw ParseError(used->offset, fmt::format("FORCE_PLATFORM:USED is {}; expected at most 255 plates", used->numbers[0]));
  }
  const auto n = static_cast<std::size_t>(used->numbers[0]);
  const auto numbers = [&](const char* name) {
    const Parameter* p = file.Find("FORCE_PLATFORM", name);
    return p ? p->numbers : std::vector<double>{};
  };
  const std::vector<double> types = numbers("TYPE"), corners = numbers("CORNERS"), origins = numbers("ORIGIN");
  const std::vector<double> cal = numbers("CAL_MATRIX");
  const Parameter* channel_param = file.Find("FORCE_PLATFORM", "CHANNEL");
  const std::vector<double> channel = channel_param ? channel_param->numbers : std::vector<double>{};
  // CHANNEL is (6 or 8) x USED; its first dimension says how many each plate has room for.
  const std::size_t per_plate = channel_param && !channel_param->dims.empty() ? static_cast<std::size_t>(channel_param->dims[0]) : 6;
  if (types.size() < n || corners.size() < 12 * n || origins.size() < 3 * n || per_plate == 0 || channel.size() < per_plate * n) {
    throw ParseError(used->offset, fmt::format("FORCE_PLATFORM:USED is {}, but TYPE has {} values (expected {}), CORNERS "
                                               "{} ({}), ORIGIN {} ({}) and CHANNEL {} ({})",
                                               n, types.size(), n, corners.size(), 12 * n, origins.size(), 3 * n,
                                               channel.size(), per_plate * n));
  }
  const std::size_t channels = static_cast<std::size_t>(file.analog.rows());
  for (std::size_t i = 0; i < n; ++i) {
    ForcePlate plate;
    plate.number = static_cast<int>(i + 1);
    plate.type = types[i] >= 1 && types[i] <= 4 ? static_cast<int>(types[i]) : 0;
    if (plate.type < 1 || plate.type > 4) {
      warnings.push_back(fmt::format("force plate {} is of TYPE {}; zmpkit reads TYPE 1 to 4: left out", plate.number, types[i]));
      continue;
    }
    const std::size_t count = plate.type == 3 ? 8 : 6;
    if (per_plate < count) {
      warnings.push_back(fmt::format("force plate {} (TYPE {}) needs {} channels, FORCE_PLATFORM:CHANNEL has room for {}: "
                                     "left out",
                                     plate.number, plate.type, count, per_plate));
      continue;
    }
    bool ok = true;
    for (std::size_t k = 0; k < count; ++k) {
      const double c = channel[i * per_plate + k];
      if (!(c >= 1 && c <= static_cast<double>(channels))) {
        warnings.push_back(fmt::format("force plate {}: CHANNEL {} is analog channel {}, but the file has {} analog "
                                       "channels: plate left out",
                                       plate.number, k + 1, c, channels));
        ok = false;
        break;
      }
      plate.channels.push_back(static_cast<std::size_t>(c) - 1);
    }
    if (!ok) continue;
    for (std::size_t c = 0; c < 4; ++c) {
      const Eigen::Vector3d p(corners[12 * i + 3 * c], corners[12 * i + 3 * c + 1], corners[12 * i + 3 * c + 2]);
      plate.corners_W.col(static_cast<Eigen::Index>(c)) = R_lab * (p * length_to_m);
    }
    const Eigen::Vector3d x = plate.corners_W.col(0) - plate.corners_W.col(1), y = plate.corners_W.col(0) - plate.corners_W.col(3);
    if (!(x.cross(y).norm() > 1e-12) || !plate.corners_W.allFinite()) {
      warnings.push_back(fmt::format("force plate {}: its CORNERS do not span a plane: left out", plate.number));
      continue;
    }
    plate.origin_P = Eigen::Vector3d(origins[3 * i], origins[3 * i + 1], origins[3 * i + 2]) * length_to_m;
    if (plate.type != 3 && plate.origin_P.z() > 0) {
      plate.origin_P = -plate.origin_P;
      notes.push_back(fmt::format("force plate {}: ORIGIN has z > 0 (the old AMTI convention); its sign turned, as "
                                  "ezc3d and BTK do, so that the surface lies above the transducer",
                                  plate.number));
    }
    const char* kinds = ChannelKinds(plate.type);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t row = plate.channels[k];
      const std::string unit = row < file.analog_units.size() ? file.analog_units[row] : "";
      const std::optional<double> si = AnalogUnitToSi(unit);
      if (plate.type == 4) {
        plate.to_si.push_back(1.0);  // inputs of the CAL_MATRIX, in whatever unit they were recorded
      } else if (si) {
        plate.to_si.push_back(*si);
      } else {
        const double fallback = kinds[k] == 'f' ? 1.0 : 1e-3;
        plate.to_si.push_back(fallback);
        warnings.push_back(fmt::format("force plate {}: channel {} ({}) has unit '{}', which zmpkit does not know; taken "
                                       "as {}",
                                       plate.number, row + 1, file.analog_labels[row], unit,
                                       kinds[k] == 'f' ? "N" : kinds[k] == 'm' ? "N·mm" : "mm"));
      }
    }
    if (plate.type == 4) {
      if (cal.size() < 36 * (i + 1)) {
        warnings.push_back(fmt::format("force plate {} is TYPE 4 but FORCE_PLATFORM:CAL_MATRIX has {} values (36 per "
                                       "plate expected): left out",
                                       plate.number, cal.size()));
        continue;
      }
      // Stored first dimension fastest: element (row r, column c) at r + 6c.
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) plate.cal_matrix(r, c) = cal[36 * i + static_cast<std::size_t>(r + 6 * c)];
      }
      // The matrix gives forces in N and moments in N·(point length unit), as the samples write it.
      plate.cal_moment_to_si = length_to_m;
      notes.push_back(fmt::format("force plate {} (TYPE 4): CAL_MATRIX outputs taken as N and N·{}", plate.number,
                                  file.point_units.empty() ? "mm" : file.point_units));
    }
    plates.push_back(std::move(plate));
  }
  return plates;
}

void PlateWrenchAtCentre(const ForcePlate& plate, const double* v, Eigen::Vector3d& F, Eigen::Vector3d& M) {
  double s[8];
  for (std::size_t k = 0; k < plate.channels.size(); ++k) s[k] = v[k] * plate.to_si[k];
  switch (plate.type) {
    case 1: {  // the CoP and the free moment given directly
      F = {s[0], s[1], s[2]};
      const Eigen::Vector3d cop(s[3], s[4], 0.0);
      M = cop.cross(F) + Eigen::Vector3d(0, 0, s[5]);
      return;
    }
    case 3: {  // Kistler: 4 piezo sensors at (±a, ±b) from the centre, the surface az0 above them
      const double a = plate.origin_P.x(), b = plate.origin_P.y(), az0 = plate.origin_P.z();
      F = {s[0] + s[1], s[2] + s[3], s[4] + s[5] + s[6] + s[7]};
      const Eigen::Vector3d M_o(b * (s[4] + s[5] - s[6] - s[7]), a * (-s[4] + s[5] + s[6] - s[7]),
                                b * (-s[0] + s[1]) + a * (s[2] - s[3]));
      M = M_o + F.cross(Eigen::Vector3d(0, 0, az0));
      return;
    }
    case 4: {
      Eigen::Matrix<double, 6, 1> in;
      for (int k = 0; k < 6; ++k) in[k] = s[k];
      const Eigen::Matrix<double, 6, 1> out = plate.cal_matrix * in;
      F = out.head<3>();
      M = out.tail<3>() * plate.cal_moment_to_si + F.cross(plate.origin_P);
      return;
    }
    default:  // TYPE 2
      F = {s[0], s[1], s[2]};
      M = Eigen::Vector3d(s[3], s[4], s[5]) + F.cross(plate.origin_P);
  }
}

PlateSeries ComputePlateSeries(const ForcePlate& plate, const Eigen::MatrixXd& analog, double min_force_n) {
  const Eigen::Index n = analog.cols();
  PlateSeries out;
  out.force_W.resize(3, n);
  out.moment_W.resize(3, n);
  out.cop_W.resize(3, n);
  out.free_moment_W.resize(3, n);
  const Eigen::Matrix3d R = PlateRotation(plate.corners_W);
  const Eigen::Vector3d centre = plate.corners_W.rowwise().mean();
  double v[8];
  for (Eigen::Index k = 0; k < n; ++k) {
    for (std::size_t c = 0; c < plate.channels.size(); ++c) v[c] = analog(static_cast<Eigen::Index>(plate.channels[c]), k);
    Eigen::Vector3d F_P, M_P;
    PlateWrenchAtCentre(plate, v, F_P, M_P);
    const Eigen::Vector3d F_W = R * F_P;
    out.force_W.col(k) = F_W;
    out.moment_W.col(k) = R * M_P + centre.cross(F_W);
    if (std::isfinite(F_W.z()) && std::abs(F_W.z()) > std::abs(out.peak_fz_W)) out.peak_fz_W = F_W.z();
    if (std::abs(F_P.z()) >= min_force_n && std::isfinite(F_P.z())) {
      const Eigen::Vector3d cop_P(-M_P.y() / F_P.z(), M_P.x() / F_P.z(), 0.0);
      const double tz = M_P.z() - (cop_P.x() * F_P.y() - cop_P.y() * F_P.x());
      out.cop_W.col(k) = R * cop_P + centre;
      out.free_moment_W.col(k) = R * Eigen::Vector3d(0, 0, tz);
    } else {
      out.cop_W.col(k).setConstant(kNaN);
      out.free_moment_W.col(k).setConstant(kNaN);
      ++out.cop_masked;
    }
  }
  return out;
}

}  // namespace zmpkit::io::c3d
