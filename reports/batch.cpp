// Batch files: yaml-cpp for the parsing, its marks for the line numbers of every error.

#include "zmpkit/reports/batch.h"

#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "zmpkit/reports/html.h"

namespace zmpkit::reports {
namespace {

namespace fs = std::filesystem;

struct Reader {
  std::string file;
  DiagnosticSink& sink;
  bool ok{true};

  void Error(const YAML::Node& node, const std::string& message) {
    const YAML::Mark mark = node.Mark();
    sink.Error(file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0, message);
    ok = false;
  }

  bool Number(const YAML::Node& node, const std::string& key, double& value) {
    try {
      value = node.as<double>();
      if (std::isfinite(value)) return true;
    } catch (const YAML::Exception&) {
    }
    Error(node, fmt::format("{}: expected a finite number, got '{}'", key, node.IsScalar() ? node.Scalar() : "a list or map"));
    return false;
  }

  bool Bool(const YAML::Node& node, const std::string& key, bool& value) {
    try {
      value = node.as<bool>();
      return true;
    } catch (const YAML::Exception&) {
    }
    Error(node, fmt::format("{}: expected true or false", key));
    return false;
  }

  bool Text(const YAML::Node& node, const std::string& key, std::string& value) {
    if (node.IsScalar()) {
      value = node.Scalar();
      return true;
    }
    Error(node, fmt::format("{}: expected a string", key));
    return false;
  }

  bool Map(const YAML::Node& node, const std::string& key) {
    if (node.IsMap()) return true;
    Error(node, fmt::format("{}: expected a map of settings", key));
    return false;
  }
};

void ReadTrials(Reader& r, const YAML::Node& list, const fs::path& base, Batch& batch) {
  if (!list.IsSequence()) {
    r.Error(list, "trials: expected a list of trial paths or of {path, name} maps");
    return;
  }
  for (const YAML::Node& entry : list) {
    BatchTrial trial;
    if (entry.IsScalar()) {
      trial.path = entry.Scalar();
    } else if (entry.IsMap()) {
      for (const auto& kv : entry) {
        const std::string key = kv.first.Scalar();
        if (key == "path") r.Text(kv.second, "trials: path", trial.path);
        else if (key == "name") r.Text(kv.second, "trials: name", trial.label);
        else r.Error(kv.first, fmt::format("trials: unknown key '{}'; expected path or name", key));
      }
    } else {
      r.Error(entry, "trials: each entry is a path or a {path, name} map");
      continue;
    }
    if (trial.path.empty()) {
      r.Error(entry, "trials: an entry without a path");
      continue;
    }
    if (fs::path(trial.path).is_relative()) trial.path = (base / trial.path).lexically_normal().string();
    batch.trials.push_back(std::move(trial));
  }
}

void ReadAnalysis(Reader& r, const YAML::Node& map, AnalysisOptions& o) {
  if (!r.Map(map, "analysis")) return;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    const std::string where = "analysis: " + key;
    if (key == "lowpass_hz") r.Number(v, where, o.derivatives.lowpass.cutoff_hz);
    else if (key == "lowpass") r.Bool(v, where, o.derivatives.lowpass.enabled);
    else if (key == "sg_window_s") r.Number(v, where, o.derivatives.savitzky_golay.window_s);
    else if (key == "savitzky_golay") r.Bool(v, where, o.derivatives.savitzky_golay.enabled);
    else if (key == "contact_on_N") r.Number(v, where, o.contact.on_threshold_N);
    else if (key == "contact_off_N") r.Number(v, where, o.contact.off_threshold_N);
    else if (key == "min_contact_s") r.Number(v, where, o.contact.min_on_s);
    else if (key == "min_gap_s") r.Number(v, where, o.contact.min_off_s);
    else if (key == "max_zmp_speed_mps") r.Number(v, where, o.spikes.max_speed_mps);
    else if (key == "outside_sole_m") r.Number(v, where, o.spikes.max_outside_sole_m);
    else if (key == "mass_compensation") r.Bool(v, where, o.compensate_mass_below_sensor);
    else if (key == "h_ref_m") r.Number(v, where, o.h_ref_m);
    else {
      r.Error(kv.first, fmt::format("analysis: unknown setting '{}'; expected lowpass_hz, lowpass, sg_window_s, "
                                    "savitzky_golay, contact_on_N, contact_off_N, min_contact_s, min_gap_s, "
                                    "max_zmp_speed_mps, outside_sole_m, mass_compensation or h_ref_m", key));
    }
  }
}

void ReadGates(Reader& r, const YAML::Node& map, QualityGates& g) {
  if (!r.Map(map, "gates")) return;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    const std::string where = "gates: " + key;
    if (key == "max_rms_error_m") r.Number(kv.second, where, g.max_rms_error_m);
    else if (key == "max_error_m") r.Number(kv.second, where, g.max_error_m);
    else if (key == "min_margin_m") r.Number(kv.second, where, g.min_margin_m);
    else if (key == "max_outside_time_s") r.Number(kv.second, where, g.max_outside_time_s);
    else if (key == "max_near_zero_force_time_s") r.Number(kv.second, where, g.max_near_zero_force_time_s);
    else if (key == "mass_check") r.Bool(kv.second, where, g.mass_check);
    else {
      r.Error(kv.first, fmt::format("gates: unknown gate '{}'; expected max_rms_error_m, max_error_m, min_margin_m, "
                                    "max_outside_time_s, max_near_zero_force_time_s or mass_check", key));
    }
  }
}

void ReadPage(Reader& r, const YAML::Node& map, PageOptions& page) {
  if (!r.Map(map, "page")) return;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (key == "figure_dpi") {
      if (r.Number(kv.second, "page: figure_dpi", page.figure_dpi) && !(page.figure_dpi >= 30 && page.figure_dpi <= 600)) {
        r.Error(kv.second, "page: figure_dpi: expected 30 to 600");
      }
    } else {
      r.Error(kv.first, fmt::format("page: unknown setting '{}'; expected figure_dpi", key));
    }
  }
}

}  // namespace

bool QualityGates::any() const {
  return !std::isnan(max_rms_error_m) || !std::isnan(max_error_m) || !std::isnan(min_margin_m) ||
         !std::isnan(max_outside_time_s) || !std::isnan(max_near_zero_force_time_s) || mass_check;
}

std::optional<Batch> ReadBatchFile(const fs::path& path, DiagnosticSink& sink) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    sink.Error(path.string(), 0, 0, "cannot read the batch file");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    sink.Error(path.string(), e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0,
               "not valid YAML: " + e.msg);
    return std::nullopt;
  }
  Reader r{path.string(), sink};
  if (!root.IsMap()) {
    sink.Error(path.string(), 1, 0, "a batch file is a map with zmpkit_batch: 1 and trials:");
    return std::nullopt;
  }
  Batch batch;
  batch.source = path.string();
  bool versioned = false;
  const fs::path base = path.parent_path();
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key == "zmpkit_batch") {
      versioned = true;
      if (!kv.second.IsScalar() || kv.second.Scalar() != "1") r.Error(kv.second, "zmpkit_batch: expected 1");
    } else if (key == "trials") {
      ReadTrials(r, kv.second, base, batch);
    } else if (key == "analysis") {
      ReadAnalysis(r, kv.second, batch.analysis);
    } else if (key == "gates") {
      ReadGates(r, kv.second, batch.gates);
    } else if (key == "page") {
      ReadPage(r, kv.second, batch.page);
    } else {
      r.Error(kv.first, fmt::format("unknown key '{}'; expected zmpkit_batch, trials, analysis, gates or page", key));
    }
  }
  if (!versioned) {
    sink.Error(path.string(), 1, 0, "missing 'zmpkit_batch: 1' (the batch file format's version)");
    r.ok = false;
  }
  if (r.ok && batch.trials.empty()) {
    sink.Error(path.string(), 0, 0, "the batch names no trials (trials: is missing or empty)");
    r.ok = false;
  }
  if (!r.ok) return std::nullopt;
  return batch;
}

Batch BatchOfPaths(const std::vector<std::string>& paths) {
  Batch batch;
  for (const std::string& path : paths) batch.trials.push_back({path, "", ""});
  return batch;
}

bool AssignTrialIds(Batch& batch, DiagnosticSink& sink) {
  std::map<std::string, std::string> seen;  // id -> path
  bool ok = true;
  for (BatchTrial& trial : batch.trials) {
    trial.id = SafeFileStem(trial.path);
    const auto [it, inserted] = seen.emplace(trial.id, trial.path);
    if (!inserted) {
      sink.Error(batch.source.empty() ? trial.path : batch.source, 0, 0,
                 fmt::format("the trial '{}' is named twice in the batch", trial.path));
      ok = false;
    }
  }
  return ok;
}

std::string SettingsFingerprint(const AnalysisOptions& o, const PageOptions& page) {
  const auto& d = o.derivatives;
  std::string text = fmt::format(
      "sg {} {:.17g} {} lp {} {:.17g} {} wl {} {:.17g} {} contact {:.17g} {:.17g} {:.17g} {:.17g} spikes {:.17g} "
      "{:.17g} h {:.17g} plane {:.17g} fz {:.17g} mass {} lag {:.17g} sweep",
      d.savitzky_golay.enabled, d.savitzky_golay.window_s, d.savitzky_golay.order, d.lowpass.enabled,
      d.lowpass.cutoff_hz, d.lowpass.order, o.wrench_lowpass.enabled, o.wrench_lowpass.cutoff_hz,
      o.wrench_lowpass.order, o.contact.on_threshold_N, o.contact.off_threshold_N, o.contact.min_on_s,
      o.contact.min_off_s, o.spikes.max_speed_mps, o.spikes.max_outside_sole_m, o.h_ref_m, o.plane_z_m,
      o.min_vertical_force_ratio, o.compensate_mass_below_sensor, o.max_lag_s);
  for (double threshold : o.sweep_thresholds_N) text += fmt::format(" {:.17g}", threshold);
  text += fmt::format(" page dpi {:.17g}", page.figure_dpi);
  return text;
}

}  // namespace zmpkit::reports
