#include "sim/hrpsys_log.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>

#include <fmt/format.h>

namespace zmpkit::sim {

namespace {

using RowFn = std::function<void(const LogSample&, std::vector<double>&)>;

bool WritePort(const SimResult& result, const std::filesystem::path& path, const RowFn& row, bool booleans,
               DiagnosticSink& sink) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    sink.Error(path.string(), 0, 0, fmt::format("cannot write: {}", std::strerror(errno)));
    return false;
  }
  fmt::memory_buffer buffer;
  std::vector<double> values;
  for (const LogSample& s : result.log) {
    values.clear();
    row(s, values);
    // DataLogger's printLog: std::fixed, setprecision(6), a space after every field.
    fmt::format_to(std::back_inserter(buffer), "{:.6f} ", s.t);
    // Boolean sequences print as C++ streams print bool: 1 or 0.
    for (double v : values) {
      if (booleans) {
        fmt::format_to(std::back_inserter(buffer), "{} ", v != 0.0 ? 1 : 0);
      } else {
        fmt::format_to(std::back_inserter(buffer), "{:.6f} ", v);
      }
    }
    buffer.push_back('\n');
  }
  bool ok = std::fwrite(buffer.data(), 1, buffer.size(), file) == buffer.size();
  ok = (std::fclose(file) == 0) && ok;
  if (!ok) sink.Error(path.string(), 0, 0, "write failed (disk full?)");
  return ok;
}

void Append(std::vector<double>& out, const Eigen::Vector3d& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }
void Append(std::vector<double>& out, const JointVector& q) { out.insert(out.end(), q.begin(), q.end()); }

}  // namespace

std::vector<std::filesystem::path> WriteHrpsysLog(const SimResult& result, const std::filesystem::path& dir,
                                                   const std::string& base, DiagnosticSink& sink) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    sink.Error(dir.string(), 0, 0, fmt::format("cannot create the folder: {}", ec.message()));
    return {};
  }
  const std::string rh = kRobotInstance;
  const std::vector<std::pair<std::string, RowFn>> ports = {
      {rh + "_q", [](const LogSample& s, std::vector<double>& v) { Append(v, s.q_meas); }},
      {rh + "_tau", [](const LogSample& s, std::vector<double>& v) { Append(v, s.tau); }},
      {rh + "_lfsensor", [](const LogSample& s, std::vector<double>& v) { Append(v, s.F_S[0]); Append(v, s.M_S[0]); }},
      {rh + "_rfsensor", [](const LogSample& s, std::vector<double>& v) { Append(v, s.F_S[1]); Append(v, s.M_S[1]); }},
      {rh + "_WAIST", [](const LogSample& s, std::vector<double>& v) { Append(v, s.p_WB); Append(v, s.rpy_WB); }},
      {"sh_qOut", [](const LogSample& s, std::vector<double>& v) { Append(v, s.q_cmd); }},
      {"sh_basePosOut", [](const LogSample& s, std::vector<double>& v) { Append(v, s.p_WB_ref); }},
      {"sh_baseRpyOut", [](const LogSample& s, std::vector<double>& v) { Append(v, s.rpy_WB_ref); }},
      // The pattern's base has R_WB = I (rpy_WB_ref is zero), so R_WBᵀ (p − p_WB) = p − p_WB.
      {"abc_zmpOut", [](const LogSample& s, std::vector<double>& v) { Append(v, s.zmp_planned - s.p_WB_ref); }},
      {"abc_cogOut", [](const LogSample& s, std::vector<double>& v) { Append(v, s.com_planned); }},
      {"abc_contactStates",
       [](const LogSample& s, std::vector<double>& v) {
         v.push_back(s.contact_planned[1] ? 1.0 : 0.0);
         v.push_back(s.contact_planned[0] ? 1.0 : 0.0);
       }},
  };
  std::vector<std::filesystem::path> written;
  for (const auto& [port, row] : ports) {
    const std::filesystem::path path = dir / (base + "." + port);
    if (!WritePort(result, path, row, port == "abc_contactStates", sink)) return {};
    written.push_back(path);
  }
  return written;
}

}  // namespace zmpkit::sim
