#include "zmpkit/analysis/analysis_output.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace zmpkit {
namespace {

using nlohmann::json;

// JSON has no NaN: undefined numbers are null.
json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json StatsJson(const ErrorStats& s) {
  return {{"samples", s.samples}, {"rms", Number(s.rms)}, {"max_abs", Number(s.max_abs)},
          {"bias", Number(s.bias)}, {"std", Number(s.std)}, {"max_abs_time_s", Number(s.max_abs_time_s)}};
}

json LagJson(const LagEstimate& lag) {
  return {{"lag_s", Number(lag.lag_s)}, {"correlation", Number(lag.correlation)}, {"samples", lag.samples}};
}

json FilterJson(const ButterworthOptions& b) {
  return {{"enabled", b.enabled}, {"type", "butterworth low-pass, forward-backward (zero phase)"},
          {"order", b.order}, {"cutoff_hz", b.cutoff_hz}};
}

// The cut-offs --lowpass-hz auto chose, per group (null where it found none: `problem` says why).
json CutoffChoicesJson(const ZmpAnalysis& a) {
  json choices = json::array();
  for (const CutoffChoice& c : a.cutoff_choices) {
    const ResidualAnalysis& r = c.result;
    choices.push_back({{"group", c.group},
                       {"method", "Winter's residual analysis"},
                       {"signals", r.signals},
                       {"found", r.found},
                       {"cutoff_hz", r.found ? json(r.cutoff_hz) : json(nullptr)},
                       {"noise_rms", r.found ? json(r.noise_rms) : json(nullptr)},
                       {"tail_hz", {r.tail_low_hz, r.tail_high_hz}},
                       {"used_hz", c.used_hz},
                       {"problem", r.problem}});
  }
  return choices;
}

// Where each velocity came from (--derivatives) and how the logged ones compare.
json DerivativesJson(const ZmpAnalysis& a) {
  json quantities = json::array();
  for (const DerivativeChoice& c : a.motion.derivative_choices) {
    quantities.push_back({{"quantity", c.quantity},
                          {"source", c.source},
                          {"logged", c.logged},
                          {"masked_samples", c.masked_samples},
                          {"rms_difference", Number(c.rms_difference)},
                          {"rms_differentiated", Number(c.rms_differentiated)},
                          {"lag_s", Number(c.lag_s)}});
  }
  return {{"mode", ToString(a.options.derivatives.source)},
          {"com_acceleration", a.motion.com_velocity_logged ? "derivative of the CoM velocity from the logged rates"
                                                            : "second derivative of the CoM position"},
          {"quantities", quantities},
          {"notes", a.motion.derivative_notes}};
}

// What shaped the capture point, the XCoM and the CMP (docs/analysis.md, "Balance").
json BalanceSettingsJson(const ZmpAnalysis& a) {
  const BalanceSeries& b = a.balance;
  return {{"dcm_height", std::isnan(b.dcm_height_m) ? json("auto") : json(b.dcm_height_m)},
          {"dcm_height_source", b.dcm_height_source},
          {"dcm_omega", std::isnan(b.dcm_height_m) ? "sqrt(g / (z_c - z_p)) per sample, from the smoothed CoM (raw: the "
                                                     "logged CoM)"
                                                   : "sqrt(g / dcm_height), constant"},
          {"dcm_source", "smoothed CoM and its Savitzky-Golay velocity (as zmp_eq5); dcm_raw: central differences"},
          {"dcm_time_to_boundary", "time for dcm moving at its velocity dcm_vel to reach the support polygon's "
                                   "boundary; 0 outside, inf when still"},
          {"xcom_length_m", Number(b.xcom_length_m)},
          {"xcom_length_source", b.xcom_length_source},
          {"xcom_omega0_per_s", Number(b.xcom_omega0)},
          {"cmp", "zmp_full + (Ldot_y, -Ldot_x) / (M (z_c'' + g)), L the whole angular momentum about the CoM"},
          {"cmp_actual", "the line through the smoothed CoM along the feet's summed measured force, on the ZMP plane"}};
}

json SettingsJson(const ZmpAnalysis& a) {
  const AnalysisOptions& o = a.options;
  json feet = json::array();
  for (const FootAnalysis& foot : a.feet) {
    feet.push_back({{"sensor", foot.geometry.sensor}, {"sole", foot.geometry.sole}, {"left", foot.geometry.left},
                    {"side", foot.geometry.side}, {"side_source", foot.geometry.side_source},
                    {"mass_below_sensor_kg", foot.geometry.mass_below_sensor_kg},
                    {"moment_source", foot.geometry.moment_source}});
  }
  return {
      {"gravity_mps2", a.gravity},
      {"zmp_plane_z_m", a.plane_z},
      {"dt_s", a.dt},
      {"total_mass_kg", a.motion.total_mass},
      {"base", a.motion.base_source},
      {"motion_lowpass", FilterJson(o.derivatives.lowpass)},
      {"savitzky_golay",
       {{"enabled", o.derivatives.savitzky_golay.enabled},
        {"order", o.derivatives.savitzky_golay.order},
        {"window_s", o.derivatives.savitzky_golay.window_s},
        {"window_samples", a.savitzky_golay_window_samples},
        {"off_means", "central finite differences"}}},
      {"raw_series", "finite differences of the unsmoothed motion"},
      {"wrench_lowpass", FilterJson(o.wrench_lowpass)},
      {"base_lowpass", o.derivatives.base_lowpass ? FilterJson(*o.derivatives.base_lowpass) : json("as motion_lowpass")},
      {"rate_notes", a.setting_notes},
      {"lowpass_auto", CutoffChoicesJson(a)},
      {"derivatives", DerivativesJson(a)},
      {"contact",
       {{"method", "Schmitt trigger on the vertical force in world"},
        {"on_threshold_N", o.contact.on_threshold_N},
        {"off_threshold_N", o.contact.off_threshold_N},
        {"min_on_s", o.contact.min_on_s},
        {"min_off_s", o.contact.min_off_s}}},
      {"spikes", {{"max_speed_mps", o.spikes.max_speed_mps}, {"max_outside_sole_m", o.spikes.max_outside_sole_m}}},
      {"balance", BalanceSettingsJson(a)},
      {"h_ref_m", Number(a.reference.h_ref_m)},
      {"h_ref_source", a.reference.h_ref_source},
      {"min_vertical_force_ratio", o.min_vertical_force_ratio},
      {"compensate_mass_below_sensor", o.compensate_mass_below_sensor},
      {"max_lag_s", o.max_lag_s},
      {"feet", feet},
  };
}

json CountsJson(const ZmpAnalysis& a) {
  json series = json::object();
  for (const NamedZmp& named : a.ZmpSeriesIndex()) series[named.name] = named.series->undefined;
  json feet = json::object();
  for (const FootAnalysis& foot : a.feet) {
    feet[foot.geometry.sensor] = {{"unknown_force_samples", foot.contact.unknown_samples},
                                  {"dropped_short_contacts", foot.contact.dropped_short_contacts},
                                  {"bridged_short_gaps", foot.contact.bridged_short_gaps},
                                  {"out_of_contact_samples",
                                   a.t.size() - CoveredSamples(foot.contact.contacts)}};
  }
  return {{"samples", a.t.size()}, {"motion_invalid_samples", a.motion.invalid_samples},
          {"undefined_samples_per_series", series}, {"feet", feet}};
}

json ComparisonsJson(const ZmpAnalysis& a) {
  json out = json::array();
  for (const Comparison& c : a.comparisons) {
    json entry = {{"a", c.a}, {"b", c.b}, {"scope", c.scope}, {"x", StatsJson(c.x)}, {"y", StatsJson(c.y)},
                  {"planar", StatsJson(c.planar)}};
    if (c.scope == "all") entry["lag"] = {{"x", LagJson(c.lag_x)}, {"y", LagJson(c.lag_y)}};
    out.push_back(entry);
  }
  return out;
}

json PhasesJson(const ZmpAnalysis& a) {
  json time = json::object();
  for (Phase phase : {Phase::kFlight, Phase::kSingleLeft, Phase::kSingleRight, Phase::kDouble}) {
    std::size_t samples = 0;
    for (Phase p : a.phase) samples += p == phase ? 1 : 0;
    time[std::string(ToString(phase))] = static_cast<double>(samples) * a.dt;
  }
  json steps = json::array();
  for (const Step& s : a.steps) {
    steps.push_back({{"foot", a.feet.at(s.foot).geometry.sensor}, {"liftoff_s", s.liftoff_s}, {"touchdown_s", s.touchdown_s}});
  }
  return {{"time_s", time}, {"intervals", a.phases.size()}, {"steps", steps}};
}

json FlagsJson(const ZmpAnalysis& a) {
  json out = json::object();
  for (const Flag& f : a.flags) {
    const std::string key = std::string(ToString(f.cause)) + ":" + f.series;
    json& entry = out[key];
    if (entry.is_null()) entry = {{"intervals", 0}, {"samples", 0}, {"worst", f.worst}};
    entry["intervals"] = entry["intervals"].get<std::size_t>() + 1;
    entry["samples"] = entry["samples"].get<std::size_t>() + f.samples.size();
    const double worst = entry["worst"].get<double>();
    entry["worst"] = f.cause == FlagCause::kNearZeroForce ? std::min(worst, f.worst) : std::max(worst, f.worst);
  }
  return out;
}

json MarginsJson(const ZmpAnalysis& a) {
  json out = json::object();
  for (const auto& [name, margin] : a.margins) {
    double least = std::numeric_limits<double>::infinity();
    std::size_t outside = 0, defined = 0;
    for (double m : margin) {
      if (!std::isfinite(m)) continue;
      ++defined;
      least = std::min(least, m);
      outside += m < 0.0 ? 1 : 0;
    }
    out[name] = {{"samples", defined}, {"min_margin_m", Number(defined ? least : NAN)},
                 {"outside_samples", outside}, {"outside_time_s", static_cast<double>(outside) * a.dt}};
  }
  return out;
}

// The balance points' least margins per phase, the capture point's time to the boundary, and the
// per-step capture-point margin and margin of stability.
json BalanceJson(const ZmpAnalysis& a) {
  const BalanceSeries& b = a.balance;
  json margins = json::object();
  for (const BalanceMarginSummary& s : b.margin_summaries) {
    margins[s.series][s.scope] = {{"samples", s.samples}, {"min_margin_m", Number(s.min_margin_m)},
                                  {"min_margin_time_s", Number(s.min_margin_time_s)},
                                  {"mean_margin_m", Number(s.mean_margin_m)}};
  }
  double least_time = std::numeric_limits<double>::infinity(), least_time_at = NAN;
  std::size_t timed = 0;
  for (std::size_t k = 0; k < b.dcm_time_to_boundary.size(); ++k) {
    const double ttb = b.dcm_time_to_boundary[k];
    if (std::isnan(ttb)) continue;
    ++timed;
    if (ttb > 0.0 && ttb < least_time) {
      least_time = ttb;
      least_time_at = a.t[k];
    }
  }
  json steps = json::array();
  for (const BalanceStepSummary& s : b.steps) {
    steps.push_back({{"step", s.step}, {"foot", a.feet.at(s.foot).geometry.sensor}, {"liftoff_s", s.liftoff_s},
                     {"touchdown_s", s.touchdown_s}, {"min_dcm_margin_m", Number(s.min_dcm_margin_m)},
                     {"min_margin_of_stability_m", Number(s.min_xcom_margin_m)},
                     {"dcm_margin_at_touchdown_m", Number(s.dcm_margin_at_touchdown_m)},
                     {"margin_of_stability_at_touchdown_m", Number(s.xcom_margin_at_touchdown_m)}});
  }
  return {{"margins", margins},
          {"dcm_time_to_boundary",
           {{"samples", timed}, {"min_inside_s", Number(least_time)}, {"min_inside_time_s", Number(least_time_at)}}},
          {"steps", steps}};
}

json SweepJson(const ZmpAnalysis& a) {
  json out = json::object();
  for (std::size_t f = 0; f < a.sweep.size(); ++f) {
    json rows = json::array();
    for (const ThresholdSweepRow& r : a.sweep[f]) {
      rows.push_back({{"threshold_N", r.threshold_N}, {"masked_samples", r.masked_samples},
                      {"masked_time_s", r.masked_time_s}, {"max_cop_speed_mps", r.max_cop_speed_mps},
                      {"outside_sole_samples", r.outside_sole_samples}});
    }
    out[a.feet[f].geometry.sensor] = rows;
  }
  return out;
}

json SanityJson(const ZmpAnalysis& a) {
  json out = json::array();
  for (const SanityCheck& s : a.sanity) {
    out.push_back({{"name", s.name}, {"passed", s.passed}, {"value", Number(s.value)}, {"detail", s.detail}});
  }
  return out;
}

// The logged link origins against the kinematics, and whether Eq.4 came from them too.
json LoggedLinksJson(const ZmpAnalysis& a) {
  const LoggedLinks& logged = a.logged_links;
  json checks = json::array();
  for (const LoggedLinkCheck& c : logged.checks) {
    checks.push_back({{"link", c.link}, {"compared_samples", c.compared}, {"skipped_samples", c.skipped},
                      {"rms_m", Number(c.rms_m)}, {"max_m", Number(c.max_m)}, {"max_time_s", Number(c.max_time_s)}});
  }
  return {{"checks", checks},
          {"max_rms_m", a.options.max_logged_link_rms_m},
          {"skipped_channels", logged.skipped_channels},
          {"unlogged_massive_links", logged.unlogged_massive_links},
          {"eq4_from_logged_positions", logged.has_eq4},
          {"com_orientation", "logged origin + R_WL c_L, R_WL from the model's kinematics"}};
}

// Formats a number for CSV: shortest round trip would be long; 9 significant digits keep
// positions to well under a micrometre. Undefined values are written "nan".
std::string Cell(double value) { return std::isfinite(value) ? fmt::format("{:.9g}", value) : "nan"; }

bool OpenForWriting(const std::filesystem::path& file, std::ofstream& out, DiagnosticSink& sink) {
  out.open(file, std::ios::binary | std::ios::trunc);
  if (!out) {
    sink.Error(file.string(), 0, 0, "cannot open the file for writing");
    return false;
  }
  return true;
}

bool Finish(std::ofstream& out, const std::filesystem::path& file, DiagnosticSink& sink) {
  out.flush();
  if (!out) {
    sink.Error(file.string(), 0, 0, "writing failed (disk full?)");
    return false;
  }
  return true;
}

bool WriteSeriesCsv(const ZmpAnalysis& a, const std::filesystem::path& file, DiagnosticSink& sink) {
  std::ofstream out;
  if (!OpenForWriting(file, out, sink)) return false;
  const std::vector<NamedZmp> index = a.ZmpSeriesIndex();
  std::string header = "t [s]";
  for (const NamedZmp& named : index) header += fmt::format(",{0}.x [m],{0}.y [m]", named.name);
  header += ",com.x [m],com.y [m],com.z [m],com_acc.x [m/s^2],com_acc.y [m/s^2],com_acc.z [m/s^2]";
  for (const FootAnalysis& foot : a.feet) header += fmt::format(",fz:{0} [N],contact:{0} [1]", foot.geometry.sensor);
  header += ",phase";
  for (const auto& [name, margin] : a.margins) header += fmt::format(",margin:{} [m]", name);
  // The balance columns the points and margins above do not hold (balance.h), last.
  header += ",com_vel.x [m/s],com_vel.y [m/s],com_vel.z [m/s],dcm_omega [1/s],dcm_vel.x [m/s],dcm_vel.y [m/s],"
            "dcm_time_to_boundary [s]";
  out << header << '\n';
  std::string line;
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    line = fmt::format("{:.9g}", a.t[k]);
    for (const NamedZmp& named : index) {
      line += ',';
      line += Cell(named.series->p(0, K));
      line += ',';
      line += Cell(named.series->p(1, K));
    }
    for (int i = 0; i < 3; ++i) line += "," + Cell(a.reference.com(i, K));
    for (int i = 0; i < 3; ++i) line += "," + Cell(a.reference.com_acc(i, K));
    for (const FootAnalysis& foot : a.feet) line += fmt::format(",{},{}", Cell(foot.fz[k]), foot.contact.in_contact[k]);
    line += fmt::format(",{}", ToString(a.phase[k]));
    for (const auto& [name, margin] : a.margins) line += "," + Cell(margin[k]);
    const BalanceSeries& b = a.balance;
    for (int i = 0; i < 3; ++i) line += "," + Cell(a.reference.com_vel(i, K));
    line += "," + Cell(b.dcm_omega[k]);
    for (int i = 0; i < 2; ++i) line += "," + Cell(b.dcm_vel(i, K));
    // Still inside (a capture point that does not move) is never reaching the edge: "inf", not nan.
    const double ttb = b.dcm_time_to_boundary[k];
    line += std::isinf(ttb) ? std::string(",inf") : "," + Cell(ttb);
    out << line << '\n';
  }
  return Finish(out, file, sink);
}

bool WriteEventsCsv(const ZmpAnalysis& a, const std::filesystem::path& file, DiagnosticSink& sink) {
  std::ofstream out;
  if (!OpenForWriting(file, out, sink)) return false;
  out << "time [s],sample,foot,event\n";
  std::vector<ContactEvent> events;
  for (const FootAnalysis& foot : a.feet) events.insert(events.end(), foot.events.begin(), foot.events.end());
  std::sort(events.begin(), events.end(), [](const ContactEvent& x, const ContactEvent& y) { return x.time_s < y.time_s; });
  for (const ContactEvent& e : events) {
    out << fmt::format("{:.9g},{},{},{}\n", e.time_s, e.sample, a.feet[e.foot].geometry.sensor,
                       e.kind == ContactEventKind::kTouchdown ? "touchdown" : "liftoff");
  }
  return Finish(out, file, sink);
}

bool WriteIntervalsCsv(const ZmpAnalysis& a, const std::filesystem::path& file, DiagnosticSink& sink) {
  std::ofstream out;
  if (!OpenForWriting(file, out, sink)) return false;
  out << "kind,cause,series,begin [s],end [s],first_sample,samples,worst\n";
  // An interval's end time is the time of its last sample plus one step: intervals tile the time axis.
  auto end_time = [&a](const SampleInterval& s) { return a.t[s.end - 1] + a.dt; };
  for (const PhaseInterval& p : a.phases) {
    out << fmt::format("phase,{},,{:.9g},{:.9g},{},{},\n", ToString(p.phase), a.t[p.samples.begin], end_time(p.samples),
                       p.samples.begin, p.samples.size());
  }
  for (const FootAnalysis& foot : a.feet) {
    for (const SampleInterval& c : foot.contact.contacts) {
      out << fmt::format("contact,,{},{:.9g},{:.9g},{},{},\n", foot.geometry.sensor, a.t[c.begin], end_time(c), c.begin,
                         c.size());
    }
  }
  for (const Flag& f : a.flags) {
    out << fmt::format("flag,{},{},{:.9g},{:.9g},{},{},{:.6g}\n", ToString(f.cause), f.series, a.t[f.samples.begin],
                       end_time(f.samples), f.samples.begin, f.samples.size(), f.worst);
  }
  return Finish(out, file, sink);
}

bool WriteSweepCsv(const ZmpAnalysis& a, const std::filesystem::path& file, DiagnosticSink& sink) {
  std::ofstream out;
  if (!OpenForWriting(file, out, sink)) return false;
  out << "foot,threshold [N],masked_samples,masked_time [s],max_cop_speed [m/s],outside_sole_samples\n";
  for (std::size_t f = 0; f < a.sweep.size(); ++f) {
    for (const ThresholdSweepRow& r : a.sweep[f]) {
      out << fmt::format("{},{:.6g},{},{:.9g},{:.6g},{}\n", a.feet[f].geometry.sensor, r.threshold_N, r.masked_samples,
                         r.masked_time_s, r.max_cop_speed_mps, r.outside_sole_samples);
    }
  }
  return Finish(out, file, sink);
}

}  // namespace

std::string MetricsJson(const ZmpAnalysis& a) {
  json doc = {{"zmpkit_analysis", 1},
              {"trial", a.trial_name},
              {"samples", a.t.size()},
              {"duration_s", a.t.empty() ? 0.0 : a.t.back() - a.t.front()},
              {"settings", SettingsJson(a)},
              {"counts", CountsJson(a)},
              {"phases", PhasesJson(a)},
              {"flags", FlagsJson(a)},
              {"margins", MarginsJson(a)},
              {"balance", BalanceJson(a)},
              {"comparisons", ComparisonsJson(a)},
              {"sanity", SanityJson(a)},
              {"threshold_sweep", SweepJson(a)}};
  // Only for trials that log link positions: the others' metrics stay as they were.
  if (!a.logged_links.checks.empty() || !a.logged_links.skipped_channels.empty()) {
    doc["logged_links"] = LoggedLinksJson(a);
  }
  return doc.dump(2);
}

std::string SummaryJson(const ZmpAnalysis& a) {
  json headline = json::array();
  for (const Comparison& c : a.comparisons) {
    if (c.scope != "all") continue;
    headline.push_back({{"a", c.a}, {"b", c.b}, {"rms_m", Number(c.planar.rms)}, {"rms_x_m", Number(c.x.rms)},
                        {"rms_y_m", Number(c.y.rms)}, {"samples", c.planar.samples}});
  }
  const json doc = {{"trial", a.trial_name}, {"samples", a.t.size()},   {"settings", SettingsJson(a)},
                    {"counts", CountsJson(a)}, {"phases", PhasesJson(a)}, {"comparisons", headline},
                    {"sanity", SanityJson(a)}};
  return doc.dump(2);
}

bool WriteAnalysis(const ZmpAnalysis& a, const std::filesystem::path& dir, DiagnosticSink& sink) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    sink.Error(dir.string(), 0, 0, fmt::format("cannot make the output folder: {}", error.message()));
    return false;
  }
  bool ok = WriteSeriesCsv(a, dir / "series.csv", sink);
  ok = WriteEventsCsv(a, dir / "events.csv", sink) && ok;
  ok = WriteIntervalsCsv(a, dir / "intervals.csv", sink) && ok;
  ok = WriteSweepCsv(a, dir / "sweep.csv", sink) && ok;
  std::ofstream out;
  const std::filesystem::path metrics = dir / "metrics.json";
  if (!OpenForWriting(metrics, out, sink)) return false;
  out << MetricsJson(a) << '\n';
  return Finish(out, metrics, sink) && ok;
}

}  // namespace zmpkit
