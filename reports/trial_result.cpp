// TrialResult <-> JSON with nlohmann::json. Doubles are written shortest-round-trip, so a result
// read back is the same to the last bit (the merged report equals the single run's byte for byte).

#include "zmpkit/reports/trial_result.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace zmpkit::reports {
namespace {

using nlohmann::json;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double Num(const json& j) { return j.is_number() ? j.get<double>() : kNaN; }

json Numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(Num(x));
  return a;
}
std::vector<double> Numbers(const json& j) {
  std::vector<double> v;
  for (const json& x : j) v.push_back(Num(x));
  return v;
}

json Strings(const std::vector<std::string>& v) { return json(v); }

}  // namespace

const char* StepCurveName(std::size_t curve) {
  static const char* const kNames[kStepCurves] = {"actual_x", "actual_lateral", "reference_x", "reference_lateral"};
  return curve < kStepCurves ? kNames[curve] : "";
}

std::string ResultToJson(const TrialResult& r) {
  json j;
  j["format"] = "zmpkit_trial_result 1";
  j["id"] = r.id;
  j["path"] = r.path;
  j["name"] = r.name;
  j["ok"] = r.ok;
  j["error"] = r.error;
  j["diagnostics"] = Strings(r.diagnostics);
  j["import_report"] = r.import_report;
  j["samples"] = Num(r.samples);
  j["rate_hz"] = Num(r.rate_hz);
  const TrialMetrics& m = r.metrics;
  j["metrics"] = {{"duration_s", Num(m.duration_s)},
                  {"steps", Num(m.steps)},
                  {"rms_x_m", Num(m.rms_x_m)},
                  {"rms_y_m", Num(m.rms_y_m)},
                  {"max_x_m", Num(m.max_x_m)},
                  {"max_y_m", Num(m.max_y_m)},
                  {"min_margin_m", Num(m.min_margin_m)},
                  {"outside_time_s", Num(m.outside_time_s)},
                  {"near_zero_force_time_s", Num(m.near_zero_force_time_s)},
                  {"mass_ratio", Num(m.mass_ratio)},
                  {"mass_ok", m.mass_ok}};
  json comparisons = json::array();
  for (const ComparisonRow& c : r.comparisons) {
    comparisons.push_back({{"a", c.a}, {"b", c.b}, {"rms_x_m", Num(c.rms_x_m)}, {"rms_y_m", Num(c.rms_y_m)},
                           {"rms_planar_m", Num(c.rms_planar_m)}, {"max_x_m", Num(c.max_x_m)},
                           {"max_y_m", Num(c.max_y_m)}, {"bias_x_m", Num(c.bias_x_m)}, {"bias_y_m", Num(c.bias_y_m)},
                           {"samples", Num(c.samples)}});
  }
  j["comparisons"] = comparisons;
  json sanity = json::array();
  for (const SanityRow& s : r.sanity) {
    sanity.push_back({{"name", s.name}, {"passed", s.passed}, {"value", Num(s.value)}, {"detail", s.detail}});
  }
  j["sanity"] = sanity;
  json events = json::array();
  for (const EventRow& e : r.events) events.push_back({{"foot", e.foot}, {"kind", e.kind}, {"t_s", Num(e.t_s)}});
  j["events"] = events;
  json intervals = json::array();
  for (const IntervalRow& i : r.intervals) {
    intervals.push_back({{"series", i.series}, {"cause", i.cause}, {"t_begin_s", Num(i.t_begin_s)},
                         {"t_end_s", Num(i.t_end_s)}, {"worst", Num(i.worst)}});
  }
  j["intervals"] = intervals;
  j["figures"] = Strings(r.figures);
  json curves = json::object();
  curves["steps"] = r.step_curves.steps;
  for (std::size_t c = 0; c < kStepCurves; ++c) {
    curves[StepCurveName(c)] = {{"sum", Numbers(r.step_curves.sum[c])},
                                {"sum_sq", Numbers(r.step_curves.sum_sq[c])},
                                {"count", Numbers(r.step_curves.count[c])}};
  }
  j["step_curves"] = curves;
  j["settings_hash"] = r.settings_hash;
  json inputs = json::array();
  for (const InputFile& f : r.inputs) inputs.push_back({{"path", f.path}, {"hash", f.hash}});
  j["inputs"] = inputs;
  // Keys sorted (nlohmann's object is a std::map), two-space indent: stable bytes.
  return j.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

std::optional<TrialResult> ResultFromJson(const std::string& text, std::string& error) {
  try {
    const json j = json::parse(text);
    if (j.value("format", "") != "zmpkit_trial_result 1") {
      error = "not a zmpkit trial result (format is not 'zmpkit_trial_result 1')";
      return std::nullopt;
    }
    TrialResult r;
    r.id = j.at("id").get<std::string>();
    r.path = j.at("path").get<std::string>();
    r.name = j.at("name").get<std::string>();
    r.ok = j.at("ok").get<bool>();
    r.error = j.at("error").get<std::string>();
    r.diagnostics = j.at("diagnostics").get<std::vector<std::string>>();
    r.import_report = j.at("import_report").get<std::string>();
    r.samples = Num(j.at("samples"));
    r.rate_hz = Num(j.at("rate_hz"));
    const json& m = j.at("metrics");
    r.metrics = {Num(m.at("duration_s")),     Num(m.at("steps")),          Num(m.at("rms_x_m")),
                 Num(m.at("rms_y_m")),        Num(m.at("max_x_m")),        Num(m.at("max_y_m")),
                 Num(m.at("min_margin_m")),   Num(m.at("outside_time_s")), Num(m.at("near_zero_force_time_s")),
                 Num(m.at("mass_ratio")),     m.at("mass_ok").get<bool>()};
    for (const json& c : j.at("comparisons")) {
      r.comparisons.push_back({c.at("a").get<std::string>(), c.at("b").get<std::string>(), Num(c.at("rms_x_m")),
                               Num(c.at("rms_y_m")), Num(c.at("rms_planar_m")), Num(c.at("max_x_m")),
                               Num(c.at("max_y_m")), Num(c.at("bias_x_m")), Num(c.at("bias_y_m")),
                               Num(c.at("samples"))});
    }
    for (const json& s : j.at("sanity")) {
      r.sanity.push_back({s.at("name").get<std::string>(), s.at("passed").get<bool>(), Num(s.at("value")),
                          s.at("detail").get<std::string>()});
    }
    for (const json& e : j.at("events")) {
      r.events.push_back({e.at("foot").get<std::string>(), e.at("kind").get<std::string>(), Num(e.at("t_s"))});
    }
    for (const json& i : j.at("intervals")) {
      r.intervals.push_back({i.at("series").get<std::string>(), i.at("cause").get<std::string>(),
                             Num(i.at("t_begin_s")), Num(i.at("t_end_s")), Num(i.at("worst"))});
    }
    r.figures = j.at("figures").get<std::vector<std::string>>();
    const json& curves = j.at("step_curves");
    r.step_curves.steps = curves.at("steps").get<std::size_t>();
    for (std::size_t c = 0; c < kStepCurves; ++c) {
      const json& curve = curves.at(StepCurveName(c));
      r.step_curves.sum[c] = Numbers(curve.at("sum"));
      r.step_curves.sum_sq[c] = Numbers(curve.at("sum_sq"));
      r.step_curves.count[c] = Numbers(curve.at("count"));
    }
    r.settings_hash = j.at("settings_hash").get<std::string>();
    for (const json& f : j.at("inputs")) r.inputs.push_back({f.at("path").get<std::string>(), f.at("hash").get<std::string>()});
    return r;
  } catch (const json::exception& e) {
    error = std::string("not a valid trial result: ") + e.what();
    return std::nullopt;
  }
}

std::optional<TrialResult> ReadResultFile(const std::filesystem::path& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot be read";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ResultFromJson(text.str(), error);
}

}  // namespace zmpkit::reports
