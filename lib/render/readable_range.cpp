// Readable axis ranges (readable_range.h): anchors always in view, the other series by their bulk.
#include "render/readable_range.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace zmpkit::render {
namespace {

// The p-quantile (0..1) of sorted values, interpolated between order statistics.
double Quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

void ReadableRange::Anchor(double value) {
  if (!std::isfinite(value)) return;
  anchor_lo_ = has_anchor_ ? std::min(anchor_lo_, value) : value;
  anchor_hi_ = has_anchor_ ? std::max(anchor_hi_, value) : value;
  has_anchor_ = true;
}

void ReadableRange::Anchor(std::span<const double> values) {
  for (double v : values) Anchor(v);
}

void ReadableRange::Other(std::span<const double> values) {
  for (double v : values) {
    if (std::isfinite(v)) others_.push_back(v);
  }
}

std::optional<ReadableFit> ReadableRange::Fit() const {
  if (!has_anchor_ && others_.empty()) return std::nullopt;
  ReadableFit fit;
  fit.anchored = has_anchor_;
  double lo = has_anchor_ ? anchor_lo_ : 0.0, hi = has_anchor_ ? anchor_hi_ : 0.0;
  if (!others_.empty()) {
    std::vector<double> sorted = others_;
    std::sort(sorted.begin(), sorted.end());
    const double p1 = Quantile(sorted, 0.01), p99 = Quantile(sorted, 0.99);
    // Widened, but never beyond the values themselves: no empty room past the last value.
    double bulk_lo = std::max(p1 - 0.25 * (p99 - p1), sorted.front());
    double bulk_hi = std::min(p99 + 0.25 * (p99 - p1), sorted.back());
    if (has_anchor_) {
      // The others reach at most one anchor span beyond the anchors, however far they diverge.
      const double reach = std::max(anchor_hi_ - anchor_lo_, kMinAnchorSpan);
      bulk_lo = std::clamp(bulk_lo, anchor_lo_ - reach, anchor_hi_ + reach);
      bulk_hi = std::clamp(bulk_hi, anchor_lo_ - reach, anchor_hi_ + reach);
      lo = std::min(lo, bulk_lo);
      hi = std::max(hi, bulk_hi);
    } else {
      lo = bulk_lo;
      hi = bulk_hi;
    }
  }
  // Spikes that stretch the panel less than kClipFactor times are worth their room: everything is
  // shown. Only a series that would squash the rest (a divergence, τ/F) is clipped.
  if (!others_.empty()) {
    const double all_lo = std::min(has_anchor_ ? anchor_lo_ : others_.front(), *std::min_element(others_.begin(), others_.end()));
    const double all_hi = std::max(has_anchor_ ? anchor_hi_ : others_.front(), *std::max_element(others_.begin(), others_.end()));
    if (all_hi - all_lo <= kClipFactor * (hi - lo)) {
      lo = all_lo;
      hi = all_hi;
    }
  }
  const double span = hi - lo;
  const double pad = span > 0.0 ? kReadablePad * span : 0.5 * kMinAnchorSpan;
  fit.lo = lo - pad;
  fit.hi = hi + pad;
  fit.off_panel = static_cast<std::size_t>(
      std::count_if(others_.begin(), others_.end(), [&](double v) { return v < fit.lo || v > fit.hi; }));
  return fit;
}

std::size_t FitReadableY(Panel& panel, ReadableRange range) {
  for (const LineSeries& line : panel.lines) range.Other(line.y);
  const std::optional<ReadableFit> fit = range.Fit();
  // Every value in view: the renderer's own fit, which also makes room for the legend.
  if (!fit || fit->off_panel == 0) return 0;
  panel.y_min = fit->lo;
  panel.y_max = fit->hi;
  panel.y_range_may_grow = true;
  return fit->off_panel;
}

ReadableRange ZmpAxisAnchors(const ZmpAnalysis& analysis, std::size_t first, std::size_t end, int axis) {
  ReadableRange range;
  const std::size_t n = analysis.t.size();
  end = std::min(end, n);
  if (analysis.support_W.size() == n) {
    for (std::size_t k = first; k < end; ++k) {
      for (const Eigen::Vector2d& v : analysis.support_W[k]) range.Anchor(v[axis]);
    }
  }
  if (!analysis.feet.empty() && analysis.actual.exact.p.cols() == static_cast<Eigen::Index>(n)) {
    for (std::size_t k = first; k < end; ++k) range.Anchor(analysis.actual.exact.p(axis, static_cast<Eigen::Index>(k)));
  }
  return range;
}

std::string RangeNote(std::initializer_list<std::pair<const char*, std::size_t>> axes) {
  std::string note = "y ranges: support polygons and zmp_actual always in view; the other values by their bulk "
                     "(1st-99th percentile widened by 50 %, at most one anchor span beyond)";
  for (const auto& [axis, off] : axes) note += "; " + OffPanelText(axis, off);
  return note;
}

std::string OffPanelText(const char* axis, std::size_t off) {
  return off == 0 ? fmt::format("{}: fitted, every value shown", axis) : fmt::format("{}: {} values off the panel", axis, off);
}

}  // namespace zmpkit::render
