// metrics.csv and metrics.json: every trial's row, for people's own scripts. Undefined values are
// "nan" in the CSV (as the analysis' CSVs write them) and null in the JSON.

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "zmpkit/reports/report.h"

namespace zmpkit::reports {
namespace {

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string CsvNumber(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string("nan"); }

nlohmann::json JsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string FailedGates(const TrialEntry& e) {
  std::string failed;
  for (const GateResult& g : e.gates) {
    if (!g.passed) failed += (failed.empty() ? "" : ";") + g.gate;
  }
  return failed;
}

std::string GateStatus(const TrialEntry& e) {
  if (!e.result.ok) return "not_evaluated";
  if (e.gates.empty()) return "none";
  return e.gates_passed ? "passed" : "failed";
}

}  // namespace

std::string MetricsCsv(const std::vector<TrialEntry>& entries) {
  std::string csv =
      "id,name,path,status,error,duration [s],steps,rms_x [m],rms_y [m],max_x [m],max_y [m],min_margin [m],"
      "outside_time [s],near_zero_force_time [s],mass_ratio [1],mass_ok,gates,failed_gates\n";
  for (const TrialEntry& e : entries) {
    const TrialResult& r = e.result;
    const TrialMetrics& m = r.metrics;
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", CsvField(r.id), CsvField(r.name),
                       CsvField(r.path), r.ok ? "ok" : "failed", CsvField(r.error), CsvNumber(m.duration_s),
                       CsvNumber(m.steps), CsvNumber(m.rms_x_m), CsvNumber(m.rms_y_m), CsvNumber(m.max_x_m),
                       CsvNumber(m.max_y_m), CsvNumber(m.min_margin_m), CsvNumber(m.outside_time_s),
                       CsvNumber(m.near_zero_force_time_s), CsvNumber(m.mass_ratio),
                       r.ok ? (m.mass_ok ? "true" : "false") : "nan", GateStatus(e), CsvField(FailedGates(e)));
  }
  return csv;
}

std::string MetricsJsonText(const Batch& batch, const std::vector<TrialEntry>& entries, const ReportSummary& summary) {
  nlohmann::json trials = nlohmann::json::array();
  for (const TrialEntry& e : entries) {
    const TrialResult& r = e.result;
    const TrialMetrics& m = r.metrics;
    nlohmann::json gates = nlohmann::json::array();
    for (const GateResult& g : e.gates) {
      gates.push_back({{"gate", g.gate}, {"limit", JsonNumber(g.limit)}, {"value", JsonNumber(g.value)}, {"passed", g.passed}});
    }
    trials.push_back({{"id", r.id},
                      {"name", r.name},
                      {"path", r.path},
                      {"ok", r.ok},
                      {"error", r.error},
                      {"duration_s", JsonNumber(m.duration_s)},
                      {"steps", JsonNumber(m.steps)},
                      {"rms_x_m", JsonNumber(m.rms_x_m)},
                      {"rms_y_m", JsonNumber(m.rms_y_m)},
                      {"max_x_m", JsonNumber(m.max_x_m)},
                      {"max_y_m", JsonNumber(m.max_y_m)},
                      {"min_margin_m", JsonNumber(m.min_margin_m)},
                      {"outside_time_s", JsonNumber(m.outside_time_s)},
                      {"near_zero_force_time_s", JsonNumber(m.near_zero_force_time_s)},
                      {"mass_ratio", JsonNumber(m.mass_ratio)},
                      {"mass_ok", r.ok ? nlohmann::json(m.mass_ok) : nlohmann::json(nullptr)},
                      {"gates_status", GateStatus(e)},
                      {"gates", gates},
                      {"page", "trials/" + r.id + "/index.html"}});
  }
  nlohmann::json doc = {{"format", "zmpkit_report_metrics 1"},
                        {"batch", batch.source},
                        {"trials_total", summary.trials},
                        {"trials_failed", summary.failed},
                        {"trials_missing", summary.missing},
                        {"trials_gate_failed", summary.gate_failed},
                        {"trials", trials}};
  return doc.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace zmpkit::reports
