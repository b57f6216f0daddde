// The figure set of a sample trial: what each figure shows, that its CSV holds exactly the numbers
// drawn, the time window, and the trials that cannot give some (no foot sensors) or any figures.
#include "zmpkit/render/figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/analysis/polygon.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string> kAllFigures = {"fig3_reference_zmp", "fig4_pseudo_zmp", "fig6_actual_zmp",
                                              "fig7_reference_vs_actual", "top_view", "stability_margin",
                                              "foot_forces", "zmp_error"};
const std::set<std::string> kSensorFigures = {"fig6_actual_zmp", "fig7_reference_vs_actual", "stability_margin",
                                              "foot_forces", "zmp_error"};

Trial ImportSample(const std::string& name) {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(testing::Samples("trials/" + name), {}, sink);
  if (!imported) throw std::runtime_error("cannot import " + name);
  return std::move(imported->trial);
}

ZmpAnalysis AnalyzeOrDie(const Trial& trial) {
  CollectingSink sink;
  std::optional<ZmpAnalysis> analysis = Analyze(trial, AnalysisOptions{}, sink, trial.name());
  if (!analysis) throw std::runtime_error("cannot analyse " + trial.name());
  return std::move(*analysis);
}

// walk4-stabilized, analysed once for the whole suite.
const ZmpAnalysis& Walk() {
  static const ZmpAnalysis analysis = AnalyzeOrDie(ImportSample("walk4-stabilized"));
  return analysis;
}

const FigureWithData& Find(const FigureSet& set, const std::string& name) {
  for (const FigureWithData& f : set.figures) {
    if (f.figure.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

const std::vector<double>& Column(const FigureWithData& f, const std::string& header) {
  for (std::size_t c = 0; c < f.csv_header.size(); ++c) {
    if (f.csv_header[c] == header) return f.csv_columns[c];
  }
  throw std::runtime_error(f.figure.name + " has no column " + header);
}

bool HasColumn(const FigureWithData& f, const std::string& header) {
  return std::find(f.csv_header.begin(), f.csv_header.end(), header) != f.csv_header.end();
}

// Equal element by element, NaN matching NaN.
bool SameValues(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) != std::isnan(b[i])) return false;
    if (!std::isnan(a[i]) && a[i] != b[i]) return false;
  }
  return true;
}

std::vector<double> Row(const SeriesRows& p, Eigen::Index row, std::size_t first = 0, std::size_t end = 0) {
  if (end == 0) end = static_cast<std::size_t>(p.cols());
  std::vector<double> out;
  for (std::size_t k = first; k < end; ++k) out.push_back(p(row, static_cast<Eigen::Index>(k)));
  return out;
}

const LineSeries* FindLine(const Panel& panel, const std::string& label) {
  for (const LineSeries& line : panel.lines) {
    if (line.label == label) return &line;
  }
  return nullptr;
}

bool AnyContains(const std::vector<std::string>& lines, const std::string& text) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

// 1 at the samples inside a band labelled `label` (band edges lie halfway between samples).
std::vector<double> BandCoverage(const Panel& panel, const std::string& label, std::span<const double> t) {
  std::vector<double> covered(t.size(), 0.0);
  for (const Band& band : panel.bands) {
    if (band.label != label) continue;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] >= band.x0 && t[k] <= band.x1) covered[k] = 1.0;
    }
  }
  return covered;
}

double Quantile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double h = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(h);
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

// --- every figure ------------------------------------------------------------------------------

TEST(FigureSetTest, BuildsEveryFigureWithUnitsLegendAndNotes) {
  const FigureSet set = BuildFigureSet(Walk(), {});
  EXPECT_TRUE(set.skipped.empty()) << set.skipped.front();
  ASSERT_EQ(set.figures.size(), kAllFigures.size());
  for (std::size_t i = 0; i < kAllFigures.size(); ++i) {
    const Figure& f = set.figures[i].figure;
    SCOPED_TRACE(f.name);
    EXPECT_EQ(f.name, kAllFigures[i]);
    EXPECT_FALSE(f.title.empty());
    ASSERT_FALSE(f.panels.empty());
    bool has_legend_entry = false;
    for (const Panel& panel : f.panels) {
      EXPECT_FALSE(panel.lines.empty());
      if (f.name == "top_view") {
        EXPECT_EQ(panel.x_label, "x [m]");
        EXPECT_EQ(panel.y_label, "y [m]");
      } else {
        EXPECT_EQ(panel.x_label, "time [s]");
        const bool unit = panel.y_label.find("[m]") != std::string::npos || panel.y_label.find("[N]") != std::string::npos;
        EXPECT_TRUE(unit) << panel.y_label;
      }
      for (const LineSeries& line : panel.lines) has_legend_entry = has_legend_entry || !line.label.empty();
    }
    EXPECT_TRUE(has_legend_entry);
    EXPECT_TRUE(f.panels.front().legend);
    EXPECT_TRUE(AnyContains(f.notes, "walk4-stabilized"));
    EXPECT_DOUBLE_EQ(f.width_mm, 84.0);
    if (f.name != "top_view") {
      EXPECT_DOUBLE_EQ(f.height_mm, f.panels.size() == 1 ? 63.0 : 84.0 * 1.1);
    }
    // The settings that shaped the data, by figure.
    if (kSensorFigures.count(f.name) != 0 || f.name == "top_view") {
      EXPECT_TRUE(AnyContains(f.notes, "contact: on 30 N, off 15 N, min 0.03 s / 0.03 s"));
    }
    if (f.name != "fig6_actual_zmp" && f.name != "foot_forces") {
      EXPECT_TRUE(AnyContains(f.notes, "Butterworth 2nd order 25 Hz zero-phase; Savitzky-Golay order 3, 0.03 s (5 samples)"));
    }
  }
  EXPECT_TRUE(AnyContains(Find(set, "fig4_pseudo_zmp").figure.notes, "h_ref 0.54 m (mean CoM height"));
  EXPECT_TRUE(AnyContains(Find(set, "foot_forces").figure.notes, "foot wrenches: as logged"));
}

TEST(FigureSetTest, DoubleColumnFiguresAre174MmWide) {
  FigureSetOptions options;
  options.column = FigureSetOptions::Column::kDouble;
  for (const FigureWithData& f : BuildFigureSet(Walk(), options).figures) {
    EXPECT_DOUBLE_EQ(f.figure.width_mm, 174.0) << f.figure.name;
    if (f.figure.name != "top_view") {
      EXPECT_DOUBLE_EQ(f.figure.height_mm, f.figure.panels.size() == 1 ? 0.75 * 174.0 : 1.1 * 174.0);
    }
  }
}

// Grey print keeps series apart only if no two of a panel share both dash and width.
TEST(FigureSetTest, SeriesOfAPanelDifferInDashOrWidth) {
  for (const FigureWithData& f : BuildFigureSet(Walk(), {}).figures) {
    for (const Panel& panel : f.figure.panels) {
      std::map<std::pair<std::vector<double>, double>, std::string> seen;
      for (const LineSeries& line : panel.lines) {
        if (line.label.empty()) continue;
        const auto key = std::make_pair(line.style.dash_pt, line.style.width_pt);
        const auto [it, inserted] = seen.emplace(key, line.label);
        EXPECT_TRUE(inserted || it->second == line.label)
            << f.figure.name << ": " << line.label << " looks like " << it->second;
      }
    }
  }
}

// --- the CSV is the data drawn -----------------------------------------------------------------

TEST(FigureSetTest, TimeFigureCsvColumnsAreThePlottedData) {
  const FigureSet set = BuildFigureSet(Walk(), {});
  for (const FigureWithData& f : set.figures) {
    if (f.figure.name == "top_view") continue;
    SCOPED_TRACE(f.figure.name);
    ASSERT_EQ(f.csv_header.size(), f.csv_columns.size());
    ASSERT_EQ(f.csv_header.front(), "t [s]");
    const std::vector<double>& t = f.csv_columns.front();
    EXPECT_TRUE(SameValues(t, Walk().t));
    for (const std::vector<double>& column : f.csv_columns) EXPECT_EQ(column.size(), t.size());
    // Every series drawn is a column, and every column is something drawn.
    std::vector<bool> matched(f.csv_columns.size(), false);
    matched[0] = true;
    for (const Panel& panel : f.figure.panels) {
      for (const LineSeries& line : panel.lines) {
        if (line.x.size() == 2) {  // a level or a guide across the window
          EXPECT_DOUBLE_EQ(line.x[0], t.front());
          EXPECT_DOUBLE_EQ(line.x[1], t.back());
          EXPECT_EQ(line.y[0], line.y[1]);
          if (line.label.empty()) continue;  // the zero line: a guide, not data
          const std::vector<double> constant(t.size(), line.y[0]);
          bool found = false;
          for (std::size_t c = 1; c < f.csv_columns.size(); ++c) {
            if (SameValues(f.csv_columns[c], constant)) matched[c] = found = true;
          }
          EXPECT_TRUE(found) << line.label;
          continue;
        }
        EXPECT_TRUE(SameValues(line.x, t)) << line.label;
        bool found = false;
        for (std::size_t c = 1; c < f.csv_columns.size(); ++c) {
          if (SameValues(f.csv_columns[c], line.y)) matched[c] = found = true;
        }
        EXPECT_TRUE(found) << line.label;
      }
      std::set<std::string> band_labels;
      for (const Band& band : panel.bands) band_labels.insert(band.label);
      for (const std::string& label : band_labels) {
        const std::vector<double> covered = BandCoverage(panel, label, t);
        bool found = false;
        for (std::size_t c = 1; c < f.csv_columns.size(); ++c) {
          if (f.csv_header[c].ends_with("[1 = in band]") && SameValues(f.csv_columns[c], covered)) matched[c] = found = true;
        }
        EXPECT_TRUE(found) << label;
      }
    }
    for (std::size_t c = 0; c < matched.size(); ++c) EXPECT_TRUE(matched[c]) << f.csv_header[c] << " is drawn nowhere";
  }
}

TEST(FigureSetTest, CsvTextHoldsTheColumnsToNineDigits) {
  const FigureSet set = BuildFigureSet(Walk(), {});
  for (const FigureWithData& f : set.figures) {
    SCOPED_TRACE(f.figure.name);
    std::istringstream text(FigureCsv(f));
    std::string line;
    ASSERT_TRUE(std::getline(text, line));
    std::string header;
    for (std::size_t c = 0; c < f.csv_header.size(); ++c) header += (c ? "," : "") + f.csv_header[c];
    EXPECT_EQ(line, header);
    std::size_t row = 0;
    while (std::getline(text, line)) {
      std::istringstream cells(line);
      std::string cell;
      std::size_t c = 0;
      while (std::getline(cells, cell, ',')) {
        ASSERT_LT(c, f.csv_columns.size());
        const double expected = f.csv_columns[c][row];
        if (std::isnan(expected)) {
          EXPECT_EQ(cell, "nan");
        } else {
          EXPECT_NEAR(std::stod(cell), expected, 1e-8 * std::max(1.0, std::abs(expected))) << f.csv_header[c];
        }
        ++c;
      }
      EXPECT_EQ(c, f.csv_columns.size());
      ++row;
    }
    EXPECT_EQ(row, f.csv_columns.front().size());
  }
}

TEST(FigureCsvTest, QuotesHeadersWritesNanAndPadsShortColumns) {
  FigureWithData f;
  f.csv_header = {"t [s]", "a, b [m]", "say \"hi\""};
  f.csv_columns = {{0.0, 1.0 / 3.0, 2.5}, {-1e-12, kNaN, std::numeric_limits<double>::infinity()}, {123456789012.0}};
  EXPECT_EQ(FigureCsv(f),
            "t [s],\"a, b [m]\",\"say \"\"hi\"\"\"\n"
            "0,-1e-12,1.23456789e+11\n"
            "0.333333333,nan,nan\n"
            "2.5,nan,nan\n");
  EXPECT_EQ(FigureCsv(FigureWithData{}), "\n");
}

// --- what each figure shows --------------------------------------------------------------------

TEST(FigureSetTest, Fig3ShowsRawAndSmoothedEq4AndThePlan) {
  const ZmpAnalysis& a = Walk();
  const FigureSet set = BuildFigureSet(a, {});
  const FigureWithData& f = Find(set, "fig3_reference_zmp");
  ASSERT_EQ(f.figure.panels.size(), 1u);
  const Panel& panel = f.figure.panels[0];
  const LineSeries* raw = FindLine(panel, "zmp_eq4_raw (raw)");
  const LineSeries* smoothed = FindLine(panel, "zmp_eq4 (smoothed)");
  const LineSeries* planned = FindLine(panel, "planned_zmp (the trial's plan)");
  ASSERT_TRUE(raw && smoothed && planned);
  EXPECT_TRUE(SameValues(raw->y, Row(a.reference.eq4_raw.p, 0)));
  EXPECT_TRUE(SameValues(smoothed->y, Row(a.reference.eq4.p, 0)));
  EXPECT_TRUE(SameValues(planned->y, Row(a.planned_zmp.p, 0)));
  EXPECT_TRUE(SameValues(Column(f, "zmp_eq4.x [m]"), Row(a.reference.eq4.p, 0)));
  // Raw thin and light, under the smoothed; the plan dashed.
  EXPECT_LT(raw->style.width_pt, smoothed->style.width_pt);
  EXPECT_GT(raw->style.color.r + raw->style.color.g + raw->style.color.b,
            smoothed->style.color.r + smoothed->style.color.g + smoothed->style.color.b);
  EXPECT_LT(raw - panel.lines.data(), smoothed - panel.lines.data());
  EXPECT_FALSE(planned->style.dash_pt.empty());
  EXPECT_TRUE(smoothed->style.dash_pt.empty());
}

TEST(FigureSetTest, Fig6ShowsTheSpikesButKeepsItsRangeReadable) {
  const ZmpAnalysis& a = Walk();
  const FigureSet set = BuildFigureSet(a, {});
  const FigureWithData& f = Find(set, "fig6_actual_zmp");
  ASSERT_EQ(f.figure.panels.size(), 2u);
  for (Eigen::Index axis = 0; axis < 2; ++axis) {
    const Panel& panel = f.figure.panels[static_cast<std::size_t>(axis)];
    SCOPED_TRACE(panel.title);
    std::vector<double> drawn;
    double largest_foot_value = 0.0;
    for (const FootAnalysis& foot : a.feet) {
      const std::string name = "cop_eq8_unmasked:" + foot.geometry.sensor;
      const LineSeries* line = FindLine(panel, foot.geometry.sensor + " Eq.8 CoP");
      ASSERT_NE(line, nullptr);
      EXPECT_TRUE(SameValues(line->y, Row(foot.cop.eq8_unmasked.p, axis)));  // every sample, unmasked
      EXPECT_TRUE(SameValues(Column(f, name + (axis == 0 ? ".x [m]" : ".y [m]")), line->y));
      for (double v : line->y) {
        if (!std::isfinite(v)) continue;
        drawn.push_back(v);
        largest_foot_value = std::max(largest_foot_value, std::abs(v));
      }
    }
    const LineSeries* actual = FindLine(panel, "zmp_actual (exact)");
    ASSERT_NE(actual, nullptr);
    for (double v : actual->y) {
      if (std::isfinite(v)) drawn.push_back(v);
    }
    // The range (readable_range.h): the anchors (the support polygons and zmp_actual) in view, the
    // rest by the 1st-99th percentile widened by half its span, never more than one anchor span
    // beyond the anchors; 5 % padding each side.
    double anchor_lo = INFINITY, anchor_hi = -INFINITY;
    for (std::size_t k = 0; k < a.support_W.size(); ++k) {
      for (const Eigen::Vector2d& v : a.support_W[k]) {
        anchor_lo = std::min(anchor_lo, v[axis]);
        anchor_hi = std::max(anchor_hi, v[axis]);
      }
    }
    for (double v : actual->y) {
      if (!std::isfinite(v)) continue;
      anchor_lo = std::min(anchor_lo, v);
      anchor_hi = std::max(anchor_hi, v);
    }
    const double reach = std::max(anchor_hi - anchor_lo, 0.05);
    const double p1 = Quantile(drawn, 0.01), p99 = Quantile(drawn, 0.99);
    const double least = *std::min_element(drawn.begin(), drawn.end());
    const double most = *std::max_element(drawn.begin(), drawn.end());
    const double bulk_lo = std::max(p1 - 0.25 * (p99 - p1), least), bulk_hi = std::min(p99 + 0.25 * (p99 - p1), most);
    const double lo = std::min(anchor_lo, std::clamp(bulk_lo, anchor_lo - reach, anchor_hi + reach));
    const double hi = std::max(anchor_hi, std::clamp(bulk_hi, anchor_lo - reach, anchor_hi + reach));
    EXPECT_NEAR(panel.y_min, lo - 0.05 * (hi - lo), 1e-12);
    EXPECT_NEAR(panel.y_max, hi + 0.05 * (hi - lo), 1e-12);
    EXPECT_TRUE(panel.y_range_may_grow);  // the layout may still make room for the legend
    // The spikes run off it; the net actual ZMP never does.
    EXPECT_GT(largest_foot_value, std::max(std::abs(panel.y_min), std::abs(panel.y_max)));
    for (double v : actual->y) {
      if (std::isfinite(v)) {
        EXPECT_TRUE(v >= panel.y_min && v <= panel.y_max) << v;
      }
    }
    const auto off = std::count_if(drawn.begin(), drawn.end(), [&](double v) { return v < panel.y_min || v > panel.y_max; });
    EXPECT_LT(off, static_cast<std::ptrdiff_t>(drawn.size() / 20));
    EXPECT_TRUE(AnyContains(f.figure.notes, fmt::format("{}: {} values off the panel", axis == 0 ? "x" : "y", off)));
  }
  // x: the right foot's Eq.8 CoP reaches metres (F_z → 0) while the panel spans about one.
  const Panel& x = f.figure.panels[0];
  EXPECT_LT(x.y_max - x.y_min, 1.5);
  double largest = 0.0;
  for (double v : Row(a.feet[1].cop.eq8_unmasked.p, 0)) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 3.0);
  // Bands exactly where a foot's force is near zero.
  for (const FootAnalysis& foot : a.feet) {
    std::vector<double> flagged(a.t.size(), 0.0);
    for (const Flag& flag : a.flags) {
      if (flag.cause != FlagCause::kNearZeroForce || flag.series != foot.geometry.sensor) continue;
      for (std::size_t k = flag.samples.begin; k < flag.samples.end; ++k) flagged[k] = 1.0;
    }
    EXPECT_GT(std::count(flagged.begin(), flagged.end(), 1.0), 0);
    EXPECT_TRUE(SameValues(BandCoverage(x, foot.geometry.sensor + " near-zero F_z", a.t), flagged));
    EXPECT_TRUE(SameValues(Column(f, "near_zero_force:" + foot.geometry.sensor + " [1 = in band]"), flagged));
  }
}

// Quiet stance: no spikes in y (both feet stay down), so nothing is clipped and the panel fits.
TEST(FigureSetTest, Fig6FitsAPanelWithoutSpikes) {
  const ZmpAnalysis sway = AnalyzeOrDie(ImportSample("sway"));
  const FigureSet set = BuildFigureSet(sway, {});
  const FigureWithData& f = Find(set, "fig6_actual_zmp");
  const Panel& y = f.figure.panels[1];
  EXPECT_EQ(y.y_min, 0.0);
  EXPECT_EQ(y.y_max, 0.0);
  EXPECT_TRUE(AnyContains(f.figure.notes, "y: fitted, every value shown"));
  EXPECT_TRUE(y.bands.empty());  // no foot ever near zero force
}

TEST(FigureSetTest, Fig7AndTheErrorCompareFullWithActual) {
  const ZmpAnalysis& a = Walk();
  const FigureSet set = BuildFigureSet(a, {});
  const FigureWithData& fig7 = Find(set, "fig7_reference_vs_actual");
  for (Eigen::Index axis = 0; axis < 2; ++axis) {
    const Panel& panel = fig7.figure.panels[static_cast<std::size_t>(axis)];
    ASSERT_NE(FindLine(panel, "zmp_full (Eq.4 + spin)"), nullptr);
    EXPECT_TRUE(SameValues(FindLine(panel, "zmp_full (Eq.4 + spin)")->y, Row(a.reference.full.p, axis)));
    EXPECT_TRUE(SameValues(FindLine(panel, "zmp_eq4 (Eq.4)")->y, Row(a.reference.eq4.p, axis)));
    EXPECT_TRUE(SameValues(FindLine(panel, "zmp_actual (sensors)")->y, Row(a.actual.exact.p, axis)));
  }
  std::vector<double> double_support(a.t.size());
  for (std::size_t k = 0; k < a.t.size(); ++k) double_support[k] = a.phase[k] == Phase::kDouble ? 1.0 : 0.0;
  EXPECT_TRUE(SameValues(Column(fig7, "double_support [1 = in band]"), double_support));

  const FigureWithData& error = Find(set, "zmp_error");
  const std::vector<double>& ex = Column(error, "zmp_full-zmp_actual.x [m]");
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    const double expected = a.reference.full.p(0, static_cast<Eigen::Index>(k)) - a.actual.exact.p(0, static_cast<Eigen::Index>(k));
    if (std::isnan(expected)) {
      EXPECT_TRUE(std::isnan(ex[k]));
    } else {
      EXPECT_DOUBLE_EQ(ex[k], expected);
    }
  }
  // Over the whole trial the notes give the analysis's own comparison.
  const auto it = std::find_if(a.comparisons.begin(), a.comparisons.end(), [](const Comparison& c) {
    return c.a == "zmp_full" && c.b == "zmp_actual" && c.scope == "all";
  });
  ASSERT_NE(it, a.comparisons.end());
  EXPECT_TRUE(AnyContains(error.figure.notes, fmt::format("x RMS {:.1f} mm, max {:.1f} mm, bias {:.1f} mm", 1e3 * it->x.rms,
                                                          1e3 * it->x.max_abs, 1e3 * it->x.bias)))
      << error.figure.notes[1];
  EXPECT_TRUE(AnyContains(error.figure.notes, fmt::format("y RMS {:.1f} mm, max {:.1f} mm, bias {:.1f} mm", 1e3 * it->y.rms,
                                                          1e3 * it->y.max_abs, 1e3 * it->y.bias)));
}

TEST(FigureSetTest, StabilityMarginDrawsTheAnalysisMarginsOverThePhases) {
  const ZmpAnalysis& a = Walk();
  const FigureSet set = BuildFigureSet(a, {});
  const FigureWithData& f = Find(set, "stability_margin");
  for (const char* name : {"zmp_actual", "zmp_full", "com"}) {
    const auto it = std::find_if(a.margins.begin(), a.margins.end(), [&](const auto& m) { return m.first == name; });
    ASSERT_NE(it, a.margins.end());
    EXPECT_TRUE(SameValues(Column(f, fmt::format("margin:{} [m]", name)), it->second)) << name;
  }
  const Panel& panel = f.figure.panels[0];
  const LineSeries& zero = panel.lines.front();
  EXPECT_TRUE(zero.label.empty());
  EXPECT_EQ(zero.y, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(std::count_if(panel.bands.begin(), panel.bands.end(), [](const Band& b) { return b.label == "double support"; }),
            std::count_if(a.phases.begin(), a.phases.end(), [](const PhaseInterval& p) { return p.phase == Phase::kDouble; }));
}

TEST(FigureSetTest, FootForcesShowForceContactAndThresholds) {
  const ZmpAnalysis& a = Walk();
  const FigureSet set = BuildFigureSet(a, {});
  const FigureWithData& f = Find(set, "foot_forces");
  ASSERT_EQ(f.figure.panels.size(), a.feet.size());
  for (std::size_t foot = 0; foot < a.feet.size(); ++foot) {
    const Panel& panel = f.figure.panels[foot];
    const std::string& sensor = a.feet[foot].geometry.sensor;
    EXPECT_NE(panel.title.find(sensor), std::string::npos);
    EXPECT_EQ(panel.y_label, "F_z [N]");
    const LineSeries* fz = FindLine(panel, "F_z " + sensor);
    ASSERT_NE(fz, nullptr);
    EXPECT_TRUE(SameValues(fz->y, a.feet[foot].fz));
    const LineSeries* on = FindLine(panel, "on 30 N");
    const LineSeries* off = FindLine(panel, "off 15 N");
    ASSERT_TRUE(on && off);
    EXPECT_EQ(on->y, (std::vector<double>{30.0, 30.0}));
    EXPECT_EQ(off->y, (std::vector<double>{15.0, 15.0}));
    EXPECT_FALSE(on->style.dash_pt.empty());
    EXPECT_NE(on->style.dash_pt, off->style.dash_pt);
    std::vector<double> contact(a.feet[foot].contact.in_contact.begin(), a.feet[foot].contact.in_contact.end());
    EXPECT_TRUE(SameValues(BandCoverage(panel, "contact", a.t), contact));
    EXPECT_TRUE(SameValues(Column(f, "contact:" + sensor + " [1 = in band]"), contact));
    EXPECT_GT(std::count(contact.begin(), contact.end(), 0.0), 0);  // it walks: the foot lifts
    EXPECT_FALSE(BandCoverage(panel, "near-zero F_z", a.t) == std::vector<double>(a.t.size(), 0.0));
  }
  EXPECT_TRUE(SameValues(Column(f, "contact_on_threshold [N]"), std::vector<double>(a.t.size(), 30.0)));
}

// --- the top view -----------------------------------------------------------------------------

struct TopViewPolygon {
  int kind;
  double foot;
  double t;
  Polygon2 vertices;
};

// Block 2 of the top view's CSV, read back.
std::vector<TopViewPolygon> ReadPolygons(const FigureWithData& f) {
  std::vector<TopViewPolygon> polygons;
  const std::vector<double>& id = Column(f, "polygon [#]");
  for (std::size_t r = 0; r < id.size() && !std::isnan(id[r]); ++r) {
    if (static_cast<std::size_t>(id[r]) == polygons.size()) {
      polygons.push_back({static_cast<int>(Column(f, "polygon_kind [0 footprint / 1 support]")[r]),
                          Column(f, "polygon_foot [#]")[r], Column(f, "polygon_t [s]")[r], {}});
    }
    polygons.back().vertices.emplace_back(Column(f, "polygon.x [m]")[r], Column(f, "polygon.y [m]")[r]);
  }
  return polygons;
}

TEST(TopViewTest, IsEqualAspectWithFootprintsOfTheSoleWhereTheContactsWere) {
  const ZmpAnalysis& a = Walk();
  const FigureSet set = BuildFigureSet(a, {});
  const FigureWithData& f = Find(set, "top_view");
  ASSERT_EQ(f.figure.panels.size(), 1u);
  const Panel& panel = f.figure.panels[0];
  EXPECT_TRUE(panel.equal_aspect);
  const std::vector<TopViewPolygon> polygons = ReadPolygons(f);
  ASSERT_EQ(polygons.size(), panel.polygons.size());
  std::size_t contacts = 0;
  for (const FootAnalysis& foot : a.feet) contacts += foot.contact.contacts.size();
  std::size_t footprints = 0;
  std::vector<std::size_t> next_contact(a.feet.size(), 0);
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const TopViewPolygon& p = polygons[i];
    ASSERT_EQ(p.vertices.size(), panel.polygons[i].vertices.size());
    for (std::size_t v = 0; v < p.vertices.size(); ++v) {
      EXPECT_EQ(p.vertices[v].x(), panel.polygons[i].vertices[v][0]);
      EXPECT_EQ(p.vertices[v].y(), panel.polygons[i].vertices[v][1]);
    }
    if (p.kind != 0) continue;
    ++footprints;
    SCOPED_TRACE(fmt::format("footprint {} of foot {}", i, p.foot));
    // zmpbot's sole: 0.22 m by 0.12 m.
    ASSERT_EQ(p.vertices.size(), 4u);
    std::vector<double> sides;
    for (std::size_t v = 0; v < 4; ++v) sides.push_back((p.vertices[(v + 1) % 4] - p.vertices[v]).norm());
    std::sort(sides.begin(), sides.end());
    EXPECT_NEAR(sides[0], 0.12, 1e-3);
    EXPECT_NEAR(sides[1], 0.12, 1e-3);
    EXPECT_NEAR(sides[2], 0.22, 1e-3);
    EXPECT_NEAR(sides[3], 0.22, 1e-3);
    EXPECT_NEAR(std::abs(Area(p.vertices)), 0.22 * 0.12, 5e-4);
    // Where the contact was: the foot was down at the instant shown, and the mean of its exact CoP
    // over that contact lies on the footprint.
    const auto foot = static_cast<std::size_t>(p.foot);
    ASSERT_LT(foot, a.feet.size());
    const SampleInterval contact = a.feet[foot].contact.contacts.at(next_contact[foot]++);
    const auto k = static_cast<std::size_t>(std::lround(p.t / a.dt));
    EXPECT_DOUBLE_EQ(a.t[k], p.t);
    EXPECT_EQ(k, contact.begin + (contact.end - 1 - contact.begin) / 2);  // its middle sample
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    int count = 0;
    for (std::size_t s = contact.begin; s < contact.end; ++s) {
      const Eigen::Vector2d cop = a.feet[foot].cop.exact.p.col(static_cast<Eigen::Index>(s));
      if (!cop.allFinite()) continue;
      mean += cop;
      ++count;
    }
    ASSERT_GT(count, 0);
    EXPECT_GT(SignedDistance(p.vertices, mean / count), 0.0);
  }
  EXPECT_EQ(footprints, contacts);
  // Support polygons: the hull at the middle of each double support, larger than one foot.
  std::size_t supports = 0;
  for (const TopViewPolygon& p : polygons) {
    if (p.kind != 1) continue;
    ++supports;
    EXPECT_TRUE(std::isnan(p.foot));
    const auto k = static_cast<std::size_t>(std::lround(p.t / a.dt));
    EXPECT_EQ(a.phase[k], Phase::kDouble);
    EXPECT_GT(std::abs(Area(p.vertices)), 0.22 * 0.12 * 1.5);
  }
  EXPECT_EQ(supports, static_cast<std::size_t>(std::count_if(a.phases.begin(), a.phases.end(), [](const PhaseInterval& p) {
              return p.phase == Phase::kDouble;
            })));
  // Touchdowns on the footprint the foot then stood on.
  std::size_t touchdowns = 0;
  for (const FootAnalysis& foot : a.feet) {
    touchdowns += static_cast<std::size_t>(std::count_if(foot.events.begin(), foot.events.end(), [](const ContactEvent& e) {
      return e.kind == ContactEventKind::kTouchdown;
    }));
  }
  ASSERT_EQ(panel.markers.size(), touchdowns);
  EXPECT_GT(touchdowns, 0u);
  const std::vector<double>& tx = Column(f, "touchdown.x [m]");
  const std::vector<double>& ty = Column(f, "touchdown.y [m]");
  const std::vector<double>& tfoot = Column(f, "touchdown.foot [#]");
  for (std::size_t m = 0; m < touchdowns; ++m) {
    EXPECT_EQ(panel.markers[m].x, tx[m]);
    EXPECT_EQ(panel.markers[m].y, ty[m]);
    bool on_a_footprint = false;
    for (const TopViewPolygon& p : polygons) {
      if (p.kind == 0 && p.foot == tfoot[m]) on_a_footprint = on_a_footprint || Contains(p.vertices, {tx[m], ty[m]});
    }
    EXPECT_TRUE(on_a_footprint) << m;
  }
  EXPECT_TRUE(std::isnan(tx[touchdowns]));  // padding below the block
}

TEST(TopViewTest, TracesFadeInFiveEqualPiecesAndEqualTheirCsvColumns) {
  const ZmpAnalysis& a = Walk();
  const FigureSet set = BuildFigureSet(a, {});
  const FigureWithData& f = Find(set, "top_view");
  const Panel& panel = f.figure.panels[0];
  const std::vector<double>& t = Column(f, "t [s]");
  EXPECT_TRUE(SameValues(t, a.t));
  struct Expected {
    const char* name;
    const char* label;
    std::vector<double> x, y;
  };
  const std::vector<Expected> traces = {
      {"zmp_actual", "zmp_actual", Row(a.actual.exact.p, 0), Row(a.actual.exact.p, 1)},
      {"zmp_full", "zmp_full", Row(a.reference.full.p, 0), Row(a.reference.full.p, 1)},
      {"planned_zmp", "planned_zmp", Row(a.planned_zmp.p, 0), Row(a.planned_zmp.p, 1)},
      {"com", "CoM projection", Row(a.reference.com, 0), Row(a.reference.com, 1)},
  };
  ASSERT_EQ(panel.lines.size(), 5 * traces.size());
  for (std::size_t i = 0; i < traces.size(); ++i) {
    SCOPED_TRACE(traces[i].name);
    EXPECT_TRUE(SameValues(Column(f, std::string(traces[i].name) + ".x [m]"), traces[i].x));
    EXPECT_TRUE(SameValues(Column(f, std::string(traces[i].name) + ".y [m]"), traces[i].y));
    std::vector<double> x, y;
    double alpha = 0.0;
    for (std::size_t s = 0; s < 5; ++s) {
      const LineSeries& piece = panel.lines[5 * i + s];
      EXPECT_EQ(piece.label, s == 4 ? traces[i].label : "");
      EXPECT_GT(piece.style.color.a, alpha);  // newer pieces more opaque
      alpha = piece.style.color.a;
      // Pieces share their end sample, so the trace is unbroken.
      if (s > 0) {
        EXPECT_TRUE(SameValues(std::span(piece.x).first(1), std::span(x).last(1)));
        x.pop_back();
        y.pop_back();
      }
      x.insert(x.end(), piece.x.begin(), piece.x.end());
      y.insert(y.end(), piece.y.begin(), piece.y.end());
      // Equal time: 5.86 s / 5 within a sample.
      EXPECT_NEAR(static_cast<double>(piece.x.size() - 1) * a.dt, (a.t.back() - a.t.front()) / 5.0, a.dt);
    }
    EXPECT_DOUBLE_EQ(alpha, 1.0);
    EXPECT_TRUE(SameValues(x, traces[i].x));
    EXPECT_TRUE(SameValues(y, traces[i].y));
  }
}

// --- the window ------------------------------------------------------------------------------

TEST(FigureSetTest, AWindowLimitsTheTimeAxesAndTheCsvRows) {
  const ZmpAnalysis& a = Walk();
  FigureSetOptions options;
  options.t_begin = 2.0;
  options.t_end = 3.0;
  const FigureSet set = BuildFigureSet(a, options);
  ASSERT_EQ(set.figures.size(), kAllFigures.size());
  const std::size_t first = 200, end = 301;  // 100 Hz from 0 s: 2.00 ... 3.00 s, both ends in
  ASSERT_NEAR(a.t[first], 2.0, 1e-9);
  ASSERT_NEAR(a.t[end - 1], 3.0, 1e-9);
  for (const FigureWithData& f : set.figures) {
    SCOPED_TRACE(f.figure.name);
    EXPECT_TRUE(AnyContains(f.figure.notes, "2 to 3 s of 0 to 5.86 s"));
    EXPECT_TRUE(SameValues(Column(f, "t [s]"), std::vector<double>(a.t.begin() + first, a.t.begin() + end)) ||
                f.figure.name == "top_view");
    if (f.figure.name == "top_view") continue;
    for (const std::vector<double>& column : f.csv_columns) EXPECT_EQ(column.size(), end - first);
    for (const Panel& panel : f.figure.panels) {
      EXPECT_DOUBLE_EQ(panel.x_min, a.t[first]);
      EXPECT_DOUBLE_EQ(panel.x_max, a.t[end - 1]);
      for (const Band& band : panel.bands) {
        EXPECT_GE(band.x0, a.t[first]);
        EXPECT_LE(band.x1, a.t[end - 1]);
      }
    }
  }
  EXPECT_TRUE(SameValues(Column(Find(set, "fig3_reference_zmp"), "zmp_eq4.x [m]"), Row(a.reference.eq4.p, 0, first, end)));
  EXPECT_TRUE(SameValues(Column(Find(set, "foot_forces"), "fz:rfsensor [N]"),
                         std::vector<double>(a.feet[1].fz.begin() + first, a.feet[1].fz.begin() + end)));

  // The top view: traces of the window only, footprints of the contacts that meet it.
  const FigureWithData& top = Find(set, "top_view");
  const std::vector<double>& t = Column(top, "t [s]");
  ASSERT_GE(t.size(), end - first);
  EXPECT_TRUE(SameValues(std::span(t).first(end - first), std::vector<double>(a.t.begin() + first, a.t.begin() + end)));
  EXPECT_TRUE(std::all_of(t.begin() + (end - first), t.end(), [](double v) { return std::isnan(v); }));
  std::size_t meeting = 0;
  for (const FootAnalysis& foot : a.feet) {
    for (const SampleInterval& c : foot.contact.contacts) meeting += c.begin < end && c.end > first ? 1 : 0;
  }
  std::size_t footprints = 0;
  for (const TopViewPolygon& p : ReadPolygons(top)) {
    EXPECT_GE(p.t, 2.0 - 1e-9);
    EXPECT_LE(p.t, 3.0 + 1e-9);
    footprints += p.kind == 0 ? 1 : 0;
  }
  EXPECT_EQ(footprints, meeting);
  EXPECT_LT(meeting, 6u);  // fewer than the whole walk's
  std::size_t points = 0;
  for (const LineSeries& line : top.figure.panels[0].lines) {
    for (double x : line.x) points += std::isnan(x) ? 0 : 1;
  }
  EXPECT_LE(points, 4 * (end - first + 4));  // four traces, pieces share 4 samples
}

TEST(FigureSetTest, AnEmptyOrMissedWindowSkipsEveryFigure) {
  const std::vector<std::pair<double, double>> windows = {{2.0, 2.0}, {3.0, 2.0}, {7.0, 8.0}, {2.0, 2.005}};
  for (const auto& [begin, end] : windows) {
    SCOPED_TRACE(fmt::format("[{}, {}]", begin, end));
    FigureSetOptions options;
    options.t_begin = begin;
    options.t_end = end;
    const FigureSet set = BuildFigureSet(Walk(), options);
    EXPECT_TRUE(set.figures.empty());
    ASSERT_EQ(set.skipped.size(), kAllFigures.size());
    for (std::size_t i = 0; i < kAllFigures.size(); ++i) {
      EXPECT_TRUE(set.skipped[i].starts_with(kAllFigures[i] + ": the time window")) << set.skipped[i];
    }
  }
  // An open end takes the trial's.
  FigureSetOptions from_five;
  from_five.t_begin = 5.0;
  const FigureSet tail = BuildFigureSet(Walk(), from_five);
  ASSERT_EQ(tail.figures.size(), kAllFigures.size());
  EXPECT_EQ(tail.figures[0].csv_columns[0].size(), 87u);  // 5.00 ... 5.86 s
}

// --- trials that cannot give every figure -------------------------------------------------------

TEST(FigureSetTest, WithoutFootSensorsTheSensorFiguresAreSkippedWithAReason) {
  const Trial walk = ImportSample("walk4-stabilized");
  TrialBuilder builder(walk.name());
  builder.SetTime(walk.time()).SetSettings(walk.settings()).SetModel(walk.model());
  for (const Channel& c : walk.channels()) {
    if (c.key.role != Role::kFootForce && c.key.role != Role::kFootMoment) builder.AddChannel(c);
  }
  CollectingSink sink;
  std::optional<Trial> no_feet = builder.Build(sink);
  ASSERT_TRUE(no_feet.has_value());
  const ZmpAnalysis a = AnalyzeOrDie(*no_feet);
  ASSERT_TRUE(a.feet.empty());

  const FigureSet set = BuildFigureSet(a, {});
  std::set<std::string> skipped;
  for (const std::string& line : set.skipped) {
    const std::string name = line.substr(0, line.find(':'));
    skipped.insert(name);
    EXPECT_EQ(line, name + ": the trial has no foot force sensors");
  }
  EXPECT_EQ(skipped, kSensorFigures);
  std::vector<std::string> built;
  for (const FigureWithData& f : set.figures) built.push_back(f.figure.name);
  EXPECT_EQ(built, (std::vector<std::string>{"fig3_reference_zmp", "fig4_pseudo_zmp", "top_view"}));

  const FigureWithData& top = Find(set, "top_view");
  EXPECT_TRUE(top.figure.panels[0].polygons.empty());
  EXPECT_TRUE(top.figure.panels[0].markers.empty());
  EXPECT_FALSE(HasColumn(top, "zmp_actual.x [m]"));
  EXPECT_TRUE(HasColumn(top, "zmp_full.x [m]"));
  EXPECT_TRUE(HasColumn(top, "com.y [m]"));
  EXPECT_TRUE(AnyContains(top.figure.notes, "no foot sensors"));
  EXPECT_TRUE(std::isnan(Column(top, "polygon [#]")[0]));
}

TEST(FigureSetTest, ATrialOfFewerThanTwoSamplesSkipsEveryFigure) {
  for (std::size_t samples : {0u, 1u}) {
    ZmpAnalysis a;
    a.trial_name = "tiny";
    a.t.assign(samples, 0.5);
    const FigureSet set = BuildFigureSet(a, {});
    EXPECT_TRUE(set.figures.empty());
    ASSERT_EQ(set.skipped.size(), kAllFigures.size());
    for (std::size_t i = 0; i < kAllFigures.size(); ++i) {
      EXPECT_EQ(set.skipped[i], fmt::format("{}: the trial has {} sample{}; a figure needs at least 2", kAllFigures[i],
                                            samples, samples == 1 ? "" : "s"));
    }
  }
}

TEST(FigureSetTest, AFigureWithNothingFiniteToDrawIsSkipped) {
  ZmpAnalysis a = Walk();
  for (ZmpSeries* series : {&a.reference.eq4, &a.reference.eq4_raw, &a.planned_zmp}) series->p.setConstant(kNaN);
  const FigureSet set = BuildFigureSet(a, {});
  EXPECT_EQ(set.skipped, (std::vector<std::string>{"fig3_reference_zmp: no finite value to plot in the time window"}));
  EXPECT_EQ(set.figures.size(), kAllFigures.size() - 1);
}

}  // namespace
}  // namespace zmpkit::render
