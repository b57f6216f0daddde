#include "render/figure_notes.h"

#include <cmath>

#include <fmt/format.h>

namespace zmpkit::render {
namespace {

std::string Ordinal(int n) {
  const int tens = n % 100;
  const char* suffix = "th";
  if (tens < 11 || tens > 13) {
    if (n % 10 == 1) suffix = "st";
    if (n % 10 == 2) suffix = "nd";
    if (n % 10 == 3) suffix = "rd";
  }
  return fmt::format("{}{}", n, suffix);
}

std::string Butterworth(const ButterworthOptions& lowpass) {
  return fmt::format("Butterworth {} order {:g} Hz zero-phase", Ordinal(lowpass.order), lowpass.cutoff_hz);
}

}  // namespace

std::string TrialNote(const ZmpAnalysis& a, const TimeWindow& window) {
  const std::string name = a.trial_name.empty() ? "(unnamed)" : a.trial_name;
  const std::string rate = a.dt > 0.0 ? fmt::format(", {:g} Hz", 1.0 / a.dt) : "";
  const double t0 = a.t.front(), t1 = a.t.back();
  const double w0 = a.t[window.first], w1 = a.t[window.end - 1];
  if (window.first == 0 && window.end == a.t.size()) return fmt::format("trial {}: {:g} to {:g} s{}", name, t0, t1, rate);
  return fmt::format("trial {}: {:g} to {:g} s of {:g} to {:g} s{}", name, w0, w1, t0, t1, rate);
}

std::string SmoothingNote(const ZmpAnalysis& a) {
  const DerivativeOptions& d = a.options.derivatives;
  // A cut-off the residual analysis chose says so (--lowpass-hz auto).
  const auto chosen = [&a](bool base) {
    for (const CutoffChoice& c : a.cutoff_choices) {
      if ((c.group == "joints") != base && c.result.found) return std::string(" (auto, residual analysis)");
    }
    return std::string();
  };
  const std::string smoothing = d.lowpass.enabled ? Butterworth(d.lowpass) + chosen(false) : "no low-pass";
  const std::string derivative =
      d.savitzky_golay.enabled
          ? fmt::format("Savitzky-Golay order {}, {:g} s ({} samples)", d.savitzky_golay.order,
                        d.savitzky_golay.window_s, a.savitzky_golay_window_samples)
          : std::string("central finite differences");
  // The base's own smoothing only when it has one: the notes of other trials stay as they were.
  const std::string base = d.base_lowpass ? "; base: " + (d.base_lowpass->enabled ? Butterworth(*d.base_lowpass) + chosen(true)
                                                                                   : std::string("no low-pass"))
                                          : std::string();
  // Logged velocities in place of differentiated ones (--derivatives), only when some are.
  std::string logged;
  for (const DerivativeChoice& c : a.motion.derivative_choices) {
    if (c.logged) logged += (logged.empty() ? "; logged: " : ", ") + c.quantity;
  }
  return fmt::format("motion: {}; {}{}{}", smoothing, derivative, base, logged);
}

std::string RawNote() { return "raw: central finite differences of the logged motion, unsmoothed"; }

std::string ContactNote(const ZmpAnalysis& a) {
  const ContactOptions& c = a.options.contact;
  return fmt::format("contact: on {:g} N, off {:g} N, min {:g} s / {:g} s (contact / gap)", c.on_threshold_N,
                     c.off_threshold_N, c.min_on_s, c.min_off_s);
}

std::string WrenchNote(const ZmpAnalysis& a) {
  const std::string filter = a.options.wrench_lowpass.enabled ? Butterworth(a.options.wrench_lowpass) : "as logged";
  const char* mass = a.options.compensate_mass_below_sensor ? "mass below the sensors added back"
                                                            : "mass below the sensors not compensated";
  return fmt::format("foot wrenches: {}; {}", filter, mass);
}

std::string HrefNote(const ZmpAnalysis& a) {
  const std::string source = a.reference.h_ref_source.empty() ? "" : fmt::format(" ({})", a.reference.h_ref_source);
  return fmt::format("h_ref {:.3g} m{}", a.reference.h_ref_m, source);
}

std::string PlaneNote(const ZmpAnalysis& a) {
  return fmt::format("ZMP plane z = {:g} m, g = {:g} m/s²", a.plane_z, a.gravity);
}

}  // namespace zmpkit::render
