#pragma once
/// An axis range that stays readable on real logs. What a figure is about (the anchors: the soles,
/// the support polygons, the actual ZMP) is always in view. The other series (reference ZMPs, the
/// CoM, margins of series that may diverge) count with the bulk of their values only: their 1st to
/// 99th percentile widened by 50 % (a quarter of that span each side, no further than the values go),
/// and never further than one
/// anchor span beyond the anchors; and only when showing everything would take more than
/// kClipFactor times that range. So a reference ZMP that diverges, or Eq.8's τ/F spikes, run off
/// the panel and are counted there, instead of flattening the walk to a line.
/// Without anchors the percentile range alone is used.

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// The others are clipped only when showing all of them would take more than this many times the
/// readable range: spikes of twice the bulk are worth their room, a divergence is not.
inline constexpr double kClipFactor = 3.0;
/// Share of the range added on each side once it is chosen, as the renderer's own fit does.
inline constexpr double kReadablePad = 0.05;
/// The least span an anchor range counts with [m]: one standing foot's anchors can be a few
/// centimetres wide, and the others must still be allowed that far.
inline constexpr double kMinAnchorSpan = 0.05;

struct ReadableFit {
  double lo{0.0}, hi{0.0};      ///< the range, padded
  std::size_t off_panel{0};     ///< finite values of the other series outside it
  bool anchored{false};         ///< anchors shaped it (else percentiles alone)
};

class ReadableRange {
 public:
  /// Values that must be in view (NaN skipped).
  void Anchor(double value);
  void Anchor(std::span<const double> values);
  /// Values that count with their bulk only (NaN skipped).
  void Other(std::span<const double> values);

  /// nullopt when no value is finite.
  std::optional<ReadableFit> Fit() const;

 private:
  double anchor_lo_{0.0}, anchor_hi_{0.0};
  bool has_anchor_{false};
  std::vector<double> others_;
};

/// Sets `panel`'s y range from `range` plus every line of the panel as "other" values; returns how
/// many values are off the panel (0 when there is nothing finite; the panel then fits itself).
std::size_t FitReadableY(Panel& panel, ReadableRange range);

/// The anchors of a ZMP axis (0: x, 1: y) over samples [first, end): the support polygons' vertices
/// (the soles in contact) and the actual ZMP.
ReadableRange ZmpAxisAnchors(const ZmpAnalysis& analysis, std::size_t first, std::size_t end, int axis);

/// The note a figure carries about its ranges: how they were chosen and what is off each panel
/// (`axes`: a panel's name and its off-panel count).
std::string RangeNote(std::initializer_list<std::pair<const char*, std::size_t>> axes);

/// "x: every value shown" or "x: 12 values off the panel", for a figure's notes.
std::string OffPanelText(const char* axis, std::size_t off);

}  // namespace zmpkit::render
