// zmpkit.analyze and zmpkit.Analysis: the library's Analyze (analysis/analysis.h) with the CLI's
// settings as keyword arguments (resolved by analysis_switches.h, checked by CheckAnalysisOptions),
// every series as a view of the analysis' buffers, the metrics as metrics.json's dict.

#include <algorithm>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "zmpkit/analysis/analysis_output.h"
#include "zmpkit/analysis/analysis_switches.h"

namespace zmpkit::python {
namespace {

// The series with the names series.csv's columns give them (the part before ".x [m]" or " [N]").
py::array Zmp(const std::shared_ptr<const ZmpAnalysis>& a, const SeriesRows& p) {
  // Row-major 2 x n (or 3 x n): sample k's x at k, its y at n + k.
  return View(a, p.data(), {p.cols(), p.rows()}, {1, p.cols()});
}

py::array Samples(const std::shared_ptr<const ZmpAnalysis>& a, const std::vector<double>& v) {
  return View(a, v.data(), {static_cast<py::ssize_t>(v.size())}, {1});
}

std::vector<std::string> SeriesNames(const ZmpAnalysis& a) {
  std::vector<std::string> names;
  for (const NamedZmp& named : a.ZmpSeriesIndex()) names.push_back(named.name);
  names.insert(names.end(), {"com", "com_acc"});
  for (const FootAnalysis& foot : a.feet) {
    names.push_back("fz:" + foot.geometry.sensor);
    names.push_back("contact:" + foot.geometry.sensor);
  }
  for (const auto& entry : a.margins) names.push_back("margin:" + entry.first);
  // The balance columns series.csv writes after the margins (balance.h).
  names.insert(names.end(), {"com_vel", "dcm_omega", "dcm_vel", "dcm_time_to_boundary"});
  return names;
}

py::dict Series(const std::shared_ptr<const ZmpAnalysis>& a) {
  py::dict out;
  for (const NamedZmp& named : a->ZmpSeriesIndex()) out[py::str(named.name)] = Zmp(a, named.series->p);
  out["com"] = Zmp(a, a->reference.com);
  out["com_acc"] = Zmp(a, a->reference.com_acc);
  for (const FootAnalysis& foot : a->feet) {
    out[py::str("fz:" + foot.geometry.sensor)] = Samples(a, foot.fz);
    out[py::str("contact:" + foot.geometry.sensor)] = BoolView(a, foot.contact.in_contact.data(), foot.contact.in_contact.size());
  }
  for (const auto& [name, margin] : a->margins) out[py::str("margin:" + name)] = Samples(a, margin);
  out["com_vel"] = Zmp(a, a->reference.com_vel);
  out["dcm_omega"] = Samples(a, a->balance.dcm_omega);
  out["dcm_vel"] = Zmp(a, a->balance.dcm_vel);
  out["dcm_time_to_boundary"] = Samples(a, a->balance.dcm_time_to_boundary);  // inf: inside and still
  return out;
}

// A fresh dict at each call (the caller may change it); the library's JSON text is made once.
py::object Metrics(AnalysisHandle& h) {
  if (h.metrics_json.empty()) h.metrics_json = MetricsJson(*h.analysis);
  return py::module_::import("json").attr("loads")(h.metrics_json);
}

// One entry of metrics.json, fetched while its dict is alive (an accessor into a temporary would dangle).
py::object Entry(AnalysisHandle& h, const char* key) {
  const py::object metrics = Metrics(h);
  return metrics[key];
}

// Every foot's events sorted by time with the comparison events.csv's writer uses, so the order is the same.
py::list Events(const ZmpAnalysis& a) {
  std::vector<ContactEvent> events;
  for (const FootAnalysis& foot : a.feet) events.insert(events.end(), foot.events.begin(), foot.events.end());
  std::sort(events.begin(), events.end(), [](const ContactEvent& x, const ContactEvent& y) { return x.time_s < y.time_s; });
  py::list out;
  for (const ContactEvent& e : events) {
    out.append(py::dict(py::arg("time_s") = e.time_s, py::arg("sample") = e.sample,
                        py::arg("foot") = a.feet[e.foot].geometry.sensor,
                        py::arg("event") = e.kind == ContactEventKind::kTouchdown ? "touchdown" : "liftoff"));
  }
  return out;
}

// An interval as intervals.csv has it: its end time is its last sample's plus one step.
py::dict Interval(const ZmpAnalysis& a, const SampleInterval& s) {
  return py::dict(py::arg("begin_s") = a.t[s.begin], py::arg("end_s") = a.t[s.end - 1] + a.dt,
                  py::arg("first_sample") = s.begin, py::arg("samples") = s.size());
}

py::list Phases(const ZmpAnalysis& a) {
  py::list out;
  for (const PhaseInterval& p : a.phases) {
    py::dict d = Interval(a, p.samples);
    d["phase"] = std::string(ToString(p.phase));
    out.append(d);
  }
  return out;
}

py::list Contacts(const ZmpAnalysis& a) {
  py::list out;
  for (const FootAnalysis& foot : a.feet) {
    for (const SampleInterval& c : foot.contact.contacts) {
      py::dict d = Interval(a, c);
      d["foot"] = foot.geometry.sensor;
      out.append(d);
    }
  }
  return out;
}

py::list Flags(const ZmpAnalysis& a) {
  py::list out;
  for (const Flag& f : a.flags) {
    py::dict d = Interval(a, f.samples);
    d["cause"] = std::string(ToString(f.cause));
    d["series"] = f.series;
    d["worst"] = f.worst;
    out.append(d);
  }
  return out;
}

py::list Steps(const ZmpAnalysis& a) {
  py::list out;
  for (const Step& s : a.steps) {
    out.append(py::dict(py::arg("foot") = a.feet.at(s.foot).geometry.sensor, py::arg("liftoff_s") = s.liftoff_s,
                        py::arg("touchdown_s") = s.touchdown_s, py::arg("swing_first_sample") = s.swing.begin,
                        py::arg("swing_end_sample") = s.swing.end,
                        py::arg("stance_first_sample") = s.stance_before.begin,
                        py::arg("stance_end_sample") = s.stance_before.end));
  }
  return out;
}

// The CLI's analysis flags (cli/analysis_options.cpp) as keywords; None keeps the library's default.
struct Keywords {
  std::optional<double> lowpass_hz, base_lowpass_hz, sg_window, wrench_lowpass_hz, contact_on, contact_off,
      min_contact, min_gap, max_zmp_speed, outside_sole, h_ref, plane_z, max_lag, max_logged_link_rms,
      dcm_height, xcom_length;
  std::optional<int> lowpass_order, sg_order;
  bool no_lowpass{false}, no_base_lowpass{false}, no_savitzky_golay{false}, no_mass_compensation{false};
  bool lowpass_auto{false}, base_lowpass_auto{false};  // lowpass_hz="auto", base_lowpass_hz="auto"
  std::optional<std::string> derivatives;               // "auto", "logged", "differentiate"
  std::optional<std::vector<double>> sweep;
};

// A cut-off keyword: None, a number of hertz, or "auto" (the CLI's --lowpass-hz auto).
std::optional<double> CutoffKeyword(const py::object& value, const char* name, bool& is_auto) {
  if (value.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(value)) {
    if (value.cast<std::string>() == "auto") {
      is_auto = true;
      return std::nullopt;
    }
    throw py::value_error(std::string(name) + ": a cut-off in Hz, 'auto' or None");
  }
  return value.cast<double>();
}

AnalysisOptions Resolve(const Keywords& k) {
  AnalysisOptions o;
  AnalysisSwitches s;
  if (k.lowpass_hz) {
    o.derivatives.lowpass.cutoff_hz = *k.lowpass_hz;
    s.lowpass_given = true;
  }
  if (k.lowpass_order) o.derivatives.lowpass.order = *k.lowpass_order;
  s.lowpass_auto = k.lowpass_auto;
  s.base_lowpass_auto = k.base_lowpass_auto;
  if (k.derivatives) {
    if (*k.derivatives == "auto") o.derivatives.source = DerivativeSource::kAuto;
    else if (*k.derivatives == "logged") o.derivatives.source = DerivativeSource::kLogged;
    else if (*k.derivatives == "differentiate") o.derivatives.source = DerivativeSource::kDifferentiate;
    else throw py::value_error("derivatives: '" + *k.derivatives + "' is none of 'auto', 'logged', 'differentiate'");
  }
  if (k.sg_window) o.derivatives.savitzky_golay.window_s = *k.sg_window;
  if (k.sg_order) o.derivatives.savitzky_golay.order = *k.sg_order;
  if (k.contact_on) o.contact.on_threshold_N = *k.contact_on;
  if (k.contact_off) o.contact.off_threshold_N = *k.contact_off;
  if (k.min_contact) o.contact.min_on_s = *k.min_contact;
  if (k.min_gap) o.contact.min_off_s = *k.min_gap;
  if (k.max_zmp_speed) o.spikes.max_speed_mps = *k.max_zmp_speed;
  if (k.outside_sole) o.spikes.max_outside_sole_m = *k.outside_sole;
  if (k.h_ref) o.h_ref_m = *k.h_ref;
  if (k.plane_z) o.plane_z_m = *k.plane_z;
  if (k.max_lag) o.max_lag_s = *k.max_lag;
  if (k.max_logged_link_rms) o.max_logged_link_rms_m = *k.max_logged_link_rms;
  if (k.dcm_height) o.balance.dcm_height_m = *k.dcm_height;  // None: auto, as the CLI's default
  if (k.xcom_length) o.balance.xcom_length_m = *k.xcom_length;
  if (k.sweep) o.sweep_thresholds_N = *k.sweep;
  // The CLI reads 0 as "not given" for these two; here a cut-off is a rate or None.
  if (k.base_lowpass_hz && !(*k.base_lowpass_hz > 0.0)) throw py::value_error("base_lowpass_hz: must be > 0 [Hz] (None: the motion's)");
  if (k.wrench_lowpass_hz && !(*k.wrench_lowpass_hz > 0.0)) throw py::value_error("wrench_lowpass_hz: must be > 0 [Hz] (None: off)");
  s.base_lowpass_hz = k.base_lowpass_hz.value_or(0.0);
  s.wrench_lowpass_hz = k.wrench_lowpass_hz.value_or(0.0);
  s.no_lowpass = k.no_lowpass;
  s.no_base_lowpass = k.no_base_lowpass;
  s.no_savitzky_golay = k.no_savitzky_golay;
  s.no_mass_compensation = k.no_mass_compensation;
  return ResolveAnalysisOptions(o, s);
}

AnalysisHandle AnalyzeTrial(const TrialHandle& trial, const Keywords& keywords) {
  const AnalysisOptions options = Resolve(keywords);
  const TimeBase& time = trial.imported->trial.time();
  // As the CLI: a setting wrong for this trial's rate is a usage error (ValueError), not bad input.
  if (time.size() >= 2) {
    const std::string problem = CheckAnalysisOptions(options, time.duration() / static_cast<double>(time.size() - 1));
    if (!problem.empty()) throw py::value_error(problem);
  }
  CollectingSink sink;
  std::optional<ZmpAnalysis> analysis;
  {
    py::gil_scoped_release unlocked;
    analysis = Analyze(trial.imported->trial, options, sink, trial.path);
  }
  if (!analysis) RaiseWithDiagnostics("cannot analyse the trial " + trial.path, sink.diagnostics());
  EmitWarnings(sink.diagnostics());
  return AnalysisHandle{std::make_shared<const ZmpAnalysis>(std::move(*analysis)), sink.diagnostics(), std::string(),
                        trial.imported, trial.path};
}

std::string AnalyzeDoc() {
  const AnalysisOptions d;
  const auto num = [](double v) { return py::repr(py::float_(v)).cast<std::string>(); };
  std::string sweep;
  for (double v : d.sweep_thresholds_N) sweep += (sweep.empty() ? "" : ", ") + num(v);
  return "Analyses a trial (`zmpkit analyze`): both ZMPs, contact, phases, support margins, flags and "
         "comparisons. Every keyword is the CLI option of the same name (--lowpass-hz is lowpass_hz); None keeps "
         "the CLI's default:\n"
         "  lowpass_hz: motion smoothing cut-off [Hz] (" + num(d.derivatives.lowpass.cutoff_hz) +
         ", held to half of Nyquist unless given), or 'auto': Winter's residual analysis of the joint angles\n"
         "  lowpass_order: Butterworth order (" + std::to_string(d.derivatives.lowpass.order) + ", run twice)\n"
         "  no_lowpass: no motion smoothing\n"
         "  base_lowpass_hz: the base pose's own cut-off [Hz] or 'auto' (the motion's); no_base_lowpass: none\n"
         "  derivatives: 'auto' (logged velocities where the trial has them), 'logged' or 'differentiate' (auto)\n"
         "  sg_window: Savitzky-Golay window [s] (" + num(d.derivatives.savitzky_golay.window_s) + ")\n"
         "  sg_order: Savitzky-Golay order (" + std::to_string(d.derivatives.savitzky_golay.order) + ")\n"
         "  no_savitzky_golay: central finite differences instead\n"
         "  wrench_lowpass_hz: smooth the foot wrenches at this cut-off [Hz] (off)\n"
         "  contact_on / contact_off: contact thresholds on F_z [N] (" + num(d.contact.on_threshold_N) + " / " +
         num(d.contact.off_threshold_N) + ")\n"
         "  min_contact / min_gap: shortest contact / gap kept [s] (" + num(d.contact.min_on_s) + " / " +
         num(d.contact.min_off_s) + ")\n"
         "  max_zmp_speed: a ZMP faster than this jumps [m/s] (" + num(d.spikes.max_speed_mps) + ")\n"
         "  outside_sole: a CoP this far outside its sole is flagged [m] (" + num(d.spikes.max_outside_sole_m) + ")\n"
         "  h_ref: Eq.6's CoM height [m] (the mean CoM height); plane_z: the ZMP plane's height [m] (the trial's)\n"
         "  no_mass_compensation: do not add back the mass below the foot sensors\n"
         "  sweep: force thresholds of the sensitivity sweep [N] ([" + sweep + "])\n"
         "  max_lag: cross-correlation lag range [s] (" + num(d.max_lag_s) + ")\n"
         "  max_logged_link_rms: the logged-link check's largest RMS [m] (" + num(d.max_logged_link_rms_m) + ")\n"
         "  dcm_height: the capture point's h in ω = √(g/h) [m] (None: auto, the instantaneous CoM height above "
         "the ZMP plane)\n"
         "  xcom_length: Hof's pendulum length l of the XCoM [m] (None: the mean CoM height)\n"
         "Raises ValueError for a setting the library refuses (the CLI's exit 2) and ZmpkitError with every "
         "diagnostic when the trial cannot be analysed; warnings go to Python's warnings. The GIL is released "
         "while it runs, so analyses in threads run at once.";
}

}  // namespace

void RegisterAnalysis(py::module_& m) {
  py::class_<AnalysisHandle>(m, "Analysis",
                             "The analysis of one trial. Series are read-only float64 views of the analysis' own "
                             "buffers (no copy) that keep it alive; records (events, phases, ...) and dicts are "
                             "made at each access.")
      .def_property_readonly("trial_name", [](const AnalysisHandle& h) { return h.analysis->trial_name; }, "The trial's name")
      .def_property_readonly("dt", [](const AnalysisHandle& h) { return h.analysis->dt; }, "The sample step [s]")
      .def("__len__", [](const AnalysisHandle& h) { return h.analysis->t.size(); })
      .def_property_readonly("t", [](const AnalysisHandle& h) { return Samples(h.analysis, h.analysis->t); },
                             "(n,) time [s], a view")
      .def_property_readonly("series", [](const AnalysisHandle& h) { return Series(h.analysis); },
                             "Every series of series.csv by its name there: ZMPs and CoPs (n, 2) [m] "
                             "(\"zmp_full\", \"cop_exact:lfsensor\", ...), \"com\" and \"com_acc\" (n, 3) [m, "
                             "m/s^2], \"fz:SENSOR\" (n,) [N], \"contact:SENSOR\" (n,) bool, \"margin:SERIES\" (n,) "
                             "[m], \"com_vel\" (n, 3) [m/s], \"dcm_omega\" (n,) [1/s], \"dcm_vel\" (n, 2) [m/s], "
                             "\"dcm_time_to_boundary\" (n,) [s, inf: inside and still]; NaN where undefined. Views with strides (the library stores x's then y's): "
                             "np.ascontiguousarray copies.")
      .def_property_readonly("series_names", [](const AnalysisHandle& h) { return SeriesNames(*h.analysis); },
                             "The series' names in series.csv's column order")
      .def_property_readonly(
          "phase",
          [](const AnalysisHandle& h) {
            std::vector<std::string> out;
            for (Phase p : h.analysis->phase) out.emplace_back(ToString(p));
            return out;
          },
          "The phase per sample (\"flight\", \"single_left\", \"single_right\", \"double\"): a list, copied")
      .def_property_readonly("metrics", [](AnalysisHandle& h) { return Metrics(h); },
                             "metrics.json as a dict: the library's JSON writer's text (made once) parsed into a new dict at each access")
      .def_property_readonly("settings", [](AnalysisHandle& h) { return Entry(h, "settings"); },
                             "metrics[\"settings\"]: every setting that shaped the numbers")
      .def_property_readonly("comparisons", [](AnalysisHandle& h) { return Entry(h, "comparisons"); },
                             "metrics[\"comparisons\"]: RMS, max, bias, lag of series pairs, overall and per phase")
      .def_property_readonly("checks", [](AnalysisHandle& h) { return Entry(h, "sanity"); },
                             "metrics[\"sanity\"]: the sanity checks, each name, passed, value, detail")
      .def_property_readonly("counts", [](AnalysisHandle& h) { return Entry(h, "counts"); },
                             "metrics[\"counts\"]: undefined samples per series, per foot")
      .def_property_readonly("events", [](const AnalysisHandle& h) { return Events(*h.analysis); },
                             "Touchdowns and lift-offs in time order (events.csv): time_s, sample, foot, event")
      .def_property_readonly("phases", [](const AnalysisHandle& h) { return Phases(*h.analysis); },
                             "Phase intervals (intervals.csv): phase, begin_s, end_s, first_sample, samples")
      .def_property_readonly("contacts", [](const AnalysisHandle& h) { return Contacts(*h.analysis); },
                             "Contact intervals per foot (intervals.csv)")
      .def_property_readonly("flags", [](const AnalysisHandle& h) { return Flags(*h.analysis); },
                             "Flagged intervals (intervals.csv): cause, series, worst, ...")
      .def_property_readonly("steps", [](const AnalysisHandle& h) { return Steps(*h.analysis); },
                             "Steps: the swinging foot, lift-off and touchdown times, swing and stance samples [first, end)")
      .def_property_readonly("diagnostics", [](const AnalysisHandle& h) { return h.diagnostics; },
                             "Every note and warning the analysis reported")
      .def(
          "write",
          [](const AnalysisHandle& h, const std::filesystem::path& out) {
            CollectingSink sink;
            bool written = false;
            {
              py::gil_scoped_release unlocked;
              written = WriteAnalysis(*h.analysis, out, sink);
            }
            if (!written) RaiseWithDiagnostics("cannot write the analysis to " + out.string(), sink.diagnostics());
          },
          py::arg("out"),
          "Writes series.csv, events.csv, intervals.csv, sweep.csv and metrics.json into the folder `out` (as "
          "`zmpkit analyze --out`)")
      .def("__repr__", [](const AnalysisHandle& h) {
        return "<zmpkit.Analysis " + h.analysis->trial_name + ": " + std::to_string(h.analysis->t.size()) + " samples>";
      });

  static const std::string doc = AnalyzeDoc();
  m.def(
      "analyze",
      [](const TrialHandle& trial, const py::object& lowpass_hz, std::optional<int> lowpass_order, bool no_lowpass,
         const py::object& base_lowpass_hz, bool no_base_lowpass, std::optional<double> sg_window,
         std::optional<int> sg_order, bool no_savitzky_golay, std::optional<double> wrench_lowpass_hz,
         std::optional<double> contact_on, std::optional<double> contact_off, std::optional<double> min_contact,
         std::optional<double> min_gap, std::optional<double> max_zmp_speed, std::optional<double> outside_sole,
         std::optional<double> h_ref, std::optional<double> plane_z, bool no_mass_compensation,
         std::optional<std::vector<double>> sweep, std::optional<double> max_lag,
         std::optional<double> max_logged_link_rms, std::optional<double> dcm_height,
         std::optional<double> xcom_length, std::optional<std::string> derivatives) {
        Keywords k;
        k.lowpass_hz = CutoffKeyword(lowpass_hz, "lowpass_hz", k.lowpass_auto);
        k.derivatives = std::move(derivatives);
        k.lowpass_order = lowpass_order;
        k.no_lowpass = no_lowpass;
        k.base_lowpass_hz = CutoffKeyword(base_lowpass_hz, "base_lowpass_hz", k.base_lowpass_auto);
        k.no_base_lowpass = no_base_lowpass;
        k.sg_window = sg_window;
        k.sg_order = sg_order;
        k.no_savitzky_golay = no_savitzky_golay;
        k.wrench_lowpass_hz = wrench_lowpass_hz;
        k.contact_on = contact_on;
        k.contact_off = contact_off;
        k.min_contact = min_contact;
        k.min_gap = min_gap;
        k.max_zmp_speed = max_zmp_speed;
        k.outside_sole = outside_sole;
        k.h_ref = h_ref;
        k.plane_z = plane_z;
        k.no_mass_compensation = no_mass_compensation;
        k.sweep = std::move(sweep);
        k.max_lag = max_lag;
        k.max_logged_link_rms = max_logged_link_rms;
        k.dcm_height = dcm_height;
        k.xcom_length = xcom_length;
        return AnalyzeTrial(trial, k);
      },
      py::arg("trial"), py::kw_only(), py::arg("lowpass_hz") = py::none(), py::arg("lowpass_order") = py::none(),
      py::arg("no_lowpass") = false, py::arg("base_lowpass_hz") = py::none(), py::arg("no_base_lowpass") = false,
      py::arg("sg_window") = py::none(), py::arg("sg_order") = py::none(), py::arg("no_savitzky_golay") = false,
      py::arg("wrench_lowpass_hz") = py::none(), py::arg("contact_on") = py::none(),
      py::arg("contact_off") = py::none(), py::arg("min_contact") = py::none(), py::arg("min_gap") = py::none(),
      py::arg("max_zmp_speed") = py::none(), py::arg("outside_sole") = py::none(), py::arg("h_ref") = py::none(),
      py::arg("plane_z") = py::none(), py::arg("no_mass_compensation") = false, py::arg("sweep") = py::none(),
      py::arg("max_lag") = py::none(), py::arg("max_logged_link_rms") = py::none(), py::arg("dcm_height") = py::none(),
      py::arg("xcom_length") = py::none(), py::arg("derivatives") = py::none(), doc.c_str());
}

}  // namespace zmpkit::python
