#include "analysis_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include <fmt/format.h>

#include "zmpkit/analysis/analysis_lookup.h"

namespace zmpkit::cli {
namespace {

constexpr int kLabelWidth = 26;  // "outside support polygon:" and its value column

std::string Line(std::string_view label, const std::string& value) {
  return fmt::format("  {:<{}}{}\n", fmt::format("{}:", label), kLabelWidth, value);
}

// "RMS 1.23 mm, max 4.56 mm (zmp_actual vs true_cop, 3998 samples)": the planar distance's RMS and
// largest value, as metrics.json's comparisons[].planar.rms and .max_abs give them.
std::string Distance(const Comparison& c) {
  if (c.planar.samples == 0) return fmt::format("no sample where both are defined ({} vs {})", c.a, c.b);
  return fmt::format("RMS {:.2f} mm, max {:.2f} mm ({} vs {}, {} samples)", c.planar.rms * 1e3, c.planar.max_abs * 1e3,
                     c.a, c.b, c.planar.samples);
}

double Duration(const ZmpAnalysis& a) { return a.t.empty() ? 0.0 : a.t.back() - a.t.front(); }

double Percent(std::size_t part, std::size_t whole) {
  return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

std::string TruthLine(const ZmpAnalysis& a) {
  if (a.feet.empty()) return "no actual ZMP (the trial has no foot force sensors)";
  if (!a.has_true_cop) return "no ground truth in this trial (a true_cop channel, as simulators log)";
  const Comparison* c = FindOverallComparison(a, "zmp_actual", "true_cop");
  return c ? Distance(*c) : "not compared";
}

std::string ReferenceLine(const ZmpAnalysis& a) {
  if (a.feet.empty()) return "no actual ZMP to compare with (no foot force sensors)";
  const Comparison* c = FindOverallComparison(a, "zmp_full", "zmp_actual");
  return c ? Distance(*c) : "not compared";
}

// The actual ZMP's signed distance to the support polygon (metrics.json: margins.zmp_actual).
std::string SupportLine(const ZmpAnalysis& a) {
  const std::vector<double>* margin = FindMargin(a, "zmp_actual");
  if (margin == nullptr) return "no support polygon (no foot force sensors or soles)";
  std::size_t outside = 0, defined = 0;
  double least = std::numeric_limits<double>::infinity();
  for (double m : *margin) {
    if (!std::isfinite(m)) continue;
    ++defined;
    least = std::min(least, m);
    outside += m < 0.0 ? 1 : 0;
  }
  if (defined == 0) return "the actual ZMP is never defined inside a support phase";
  return fmt::format("{:.3f} s of {:.3f} s; least margin {:.1f} mm (zmp_actual; negative: outside)",
                     static_cast<double>(outside) * a.dt, Duration(a), least * 1e3);
}

// Samples where a ZMP is undefined (metrics.json: counts.undefined_samples_per_series), as time.
std::string MaskedLine(const ZmpAnalysis& a) {
  std::string text;
  for (const char* name : {"zmp_actual", "zmp_full"}) {
    const ZmpSeries* series = a.FindZmp(name);
    if (series == nullptr) continue;
    if (!text.empty()) text += ", ";
    text += fmt::format("{} {:.3f} s ({:.1f} %)", name, static_cast<double>(series->undefined) * a.dt,
                        Percent(series->undefined, a.t.size()));
  }
  return text.empty() ? "nothing to mask" : text + " undefined";
}

std::string ChecksLine(const ZmpAnalysis& a) {
  std::string failed;
  for (const SanityCheck& s : a.sanity) {
    if (s.passed) continue;
    failed += fmt::format("{}{} ({:.4g})", failed.empty() ? "" : ", ", s.name, s.value);
  }
  if (failed.empty()) return fmt::format("none ({} passed)", a.sanity.size());
  return failed;
}

// The cut-offs --lowpass-hz auto chose: "joints 11.2 Hz, base 6.3 Hz (residual analysis)".
std::string SmoothingLine(const ZmpAnalysis& a) {
  std::string text;
  for (const CutoffChoice& c : a.cutoff_choices) {
    if (!text.empty()) text += ", ";
    text += c.result.found ? fmt::format("{} {:.3g} Hz", c.group, c.result.cutoff_hz)
                           : fmt::format("{} none found ({:g} Hz used)", c.group, c.used_hz);
  }
  return text + " (residual analysis)";
}

}  // namespace

std::string SummaryBlock(const ZmpAnalysis& a) {
  std::string text = fmt::format("{}: {} samples at {:g} Hz over {:.3f} s, {} feet\n", a.trial_name, a.t.size(),
                                 1.0 / a.dt, Duration(a), a.feet.size());
  text += Line("actual ZMP vs truth", TruthLine(a));
  text += Line("reference ZMP vs actual", ReferenceLine(a));
  text += Line("outside support polygon", SupportLine(a));
  text += Line("masked", MaskedLine(a));
  text += Line("checks failed", ChecksLine(a));
  // Only when asked for (--lowpass-hz auto): the block of other runs stays as it was.
  if (!a.cutoff_choices.empty()) text += Line("auto cut-offs", SmoothingLine(a));
  return text;
}

std::string ComparisonTable(const ZmpAnalysis& a) {
  std::string text = "every comparison (RMS of the distance in the plane, and per axis):\n";
  for (const Comparison& cmp : a.comparisons) {
    if (cmp.scope != "all" || cmp.planar.samples == 0) continue;
    text += fmt::format("  {:<22} vs {:<16} RMS {:7.2f} mm (x {:6.2f}, y {:6.2f}) over {} samples\n", cmp.a, cmp.b,
                        cmp.planar.rms * 1e3, cmp.x.rms * 1e3, cmp.y.rms * 1e3, cmp.planar.samples);
  }
  for (const SanityCheck& s : a.sanity) {
    text += fmt::format("  check {:<28} {} ({:.4g})\n", s.name, s.passed ? "ok" : "FAILED", s.value);
  }
  return text;
}

}  // namespace zmpkit::cli
