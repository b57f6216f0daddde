// Thinning long series for drawing: per-column extremes for time series, spacing and then
// simplification within a quarter pixel for traces.

#include "render/decimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace zmpkit::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool Contains(const std::vector<std::size_t>& kept, std::size_t i) {
  return std::find(kept.begin(), kept.end(), i) != kept.end();
}

// 60 000 noisy samples over 0..width px, with one spike up and one down.
struct NoisySeries {
  std::vector<double> x, y;
  std::size_t spike_up{31'234}, spike_down{47'001};
  explicit NoisySeries(double width, std::size_t n = 60'000) {
    std::mt19937 rng(42);
    std::normal_distribution<double> noise(0.0, 3.0);
    for (std::size_t i = 0; i < n; ++i) {
      x.push_back(width * static_cast<double>(i) / static_cast<double>(n));
      y.push_back(200.0 + 50.0 * std::sin(static_cast<double>(i) * 1e-4) + noise(rng));
    }
    y[spike_up] = 1000.0;    // one sample, far above everything
    y[spike_down] = -800.0;  // and one far below
  }
};

TEST(IsNonDecreasingTest, SkipsNaN) {
  EXPECT_TRUE(IsNonDecreasing(std::vector<double>{}));
  EXPECT_TRUE(IsNonDecreasing(std::vector<double>{1.0, 1.0, kNaN, 2.0}));
  EXPECT_FALSE(IsNonDecreasing(std::vector<double>{1.0, kNaN, 0.5}));
}

TEST(SelectSamplesTest, ShortSeriesAreDrawnWhole) {
  const std::vector<double> x{0, 1, 2, 3, 4, 5};
  const std::vector<double> y{5, 4, 3, 2, 1, 0};
  const std::vector<std::size_t> kept = SelectSamplesToDraw(x, y, 3.0);  // 6 <= 2 x 3
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
}

TEST(SelectSamplesTest, NaNRunBreaksTheLineOnce) {
  const std::vector<double> x{0, 1, 2, 3, 4, 5, 6};
  const std::vector<double> y{kNaN, 1, kNaN, kNaN, 4, 5, kNaN};
  // Leading NaN dropped (nothing to break), the run 2-3 kept as one break at 2, the trailing one kept.
  EXPECT_EQ(SelectSamplesToDraw(x, y, 100.0), (std::vector<std::size_t>{1, 2, 4, 5, 6}));
  EXPECT_TRUE(SelectSamplesToDraw(std::vector<double>{}, std::vector<double>{}, 10.0).empty());
  EXPECT_EQ(SelectSamplesToDraw(std::vector<double>{1.0}, std::vector<double>{2.0}, 10.0),
            std::vector<std::size_t>{0});
}

TEST(KeepColumnExtremesTest, SixtyThousandPointsKeepAtMostFourPerColumn) {
  const double width = 500.0;
  const NoisySeries series(width);
  const std::vector<std::size_t> kept = SelectSamplesToDraw(series.x, series.y, width);
  ASSERT_FALSE(kept.empty());
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_EQ(std::adjacent_find(kept.begin(), kept.end()), kept.end());  // no repeats
  std::map<int, int> per_column;
  for (const std::size_t i : kept) ++per_column[static_cast<int>(std::floor(series.x[i]))];
  for (const auto& [column, count] : per_column) EXPECT_LE(count, 4) << "column " << column;
  EXPECT_EQ(per_column.size(), 500u);
  EXPECT_LE(kept.size(), 4u * 500u);
  EXPECT_GT(kept.size(), 3u * 500u);  // noisy data: first, min, max, last are mostly distinct

  // The global extremes, both one-sample spikes, and the ends are kept.
  const auto [lowest, highest] = std::minmax_element(series.y.begin(), series.y.end());
  EXPECT_TRUE(Contains(kept, static_cast<std::size_t>(lowest - series.y.begin())));
  EXPECT_TRUE(Contains(kept, static_cast<std::size_t>(highest - series.y.begin())));
  EXPECT_TRUE(Contains(kept, series.spike_up));
  EXPECT_TRUE(Contains(kept, series.spike_down));
  EXPECT_TRUE(Contains(kept, 0u));
  EXPECT_TRUE(Contains(kept, series.x.size() - 1));
}

TEST(KeepColumnExtremesTest, EveryColumnKeepsItsEnvelopeAndEnds) {
  // What the eye sees of a column is its vertical extent and where the line enters and leaves it.
  const double width = 300.0;
  const NoisySeries series(width, 45'000);
  const std::vector<std::size_t> kept = KeepColumnExtremes(series.x, series.y, width);
  std::map<int, std::vector<std::size_t>> all, drawn;
  for (std::size_t i = 0; i < series.x.size(); ++i) all[static_cast<int>(std::floor(series.x[i]))].push_back(i);
  for (const std::size_t i : kept) drawn[static_cast<int>(std::floor(series.x[i]))].push_back(i);
  ASSERT_EQ(all.size(), drawn.size());
  const auto y_of = [&](std::size_t i) { return series.y[i]; };
  for (const auto& [column, samples] : all) {
    const std::vector<std::size_t>& k = drawn[column];
    ASSERT_FALSE(k.empty());
    EXPECT_EQ(k.front(), samples.front());
    EXPECT_EQ(k.back(), samples.back());
    double lo = INFINITY, hi = -INFINITY, kept_lo = INFINITY, kept_hi = -INFINITY;
    for (const std::size_t i : samples) lo = std::min(lo, y_of(i)), hi = std::max(hi, y_of(i));
    for (const std::size_t i : k) kept_lo = std::min(kept_lo, y_of(i)), kept_hi = std::max(kept_hi, y_of(i));
    EXPECT_EQ(lo, kept_lo);
    EXPECT_EQ(hi, kept_hi);
  }
}

TEST(KeepColumnExtremesTest, NaNSplitsAColumnAndKeepsBothSides) {
  std::vector<double> x, y;
  for (int i = 0; i < 100; ++i) {
    x.push_back(0.01 * i);  // all in column 0
    y.push_back(i == 50 ? kNaN : static_cast<double>(i % 7));
  }
  const std::vector<std::size_t> kept = KeepColumnExtremes(x, y, 1.0);
  EXPECT_TRUE(Contains(kept, 49u));  // last before the gap
  EXPECT_TRUE(Contains(kept, 50u));  // the break
  EXPECT_TRUE(Contains(kept, 51u));  // first after it
  EXPECT_EQ(std::count_if(kept.begin(), kept.end(), [&](std::size_t i) { return std::isnan(y[i]); }), 1);
  EXPECT_LE(kept.size(), 9u);  // two pieces of at most 4, and the break
}

TEST(KeepColumnExtremesTest, OffPanelSamplesCollapseToOneColumnEachSide) {
  std::vector<double> x, y;
  for (int i = 0; i < 30'000; ++i) {
    x.push_back(-1000.0 + 0.1 * i);  // -1000 .. 2000 px, panel 0 .. 500
    y.push_back(std::sin(0.37 * i));
  }
  const std::vector<std::size_t> kept = KeepColumnExtremes(x, y, 500.0);
  const auto left = std::count_if(kept.begin(), kept.end(), [&](std::size_t i) { return x[i] < 0.0; });
  const auto right = std::count_if(kept.begin(), kept.end(), [&](std::size_t i) { return x[i] >= 501.0; });
  EXPECT_LE(left, 4);
  EXPECT_LE(right, 4);
  EXPECT_GE(left, 1);  // the sample the line enters the panel from is kept
  EXPECT_TRUE(Contains(kept, 9'999u));   // x = -0.1, last left of the panel
  EXPECT_TRUE(Contains(kept, 10'000u));  // x = 0, first inside
}

TEST(KeepSpacedSamplesTest, TraceKeepsQuarterPixelSpacing) {
  // A circle of radius 100 px sampled 100 000 times: 0.0063 px apart.
  std::vector<double> x, y;
  const int n = 100'000;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    x.push_back(200.0 + 100.0 * std::cos(angle));
    y.push_back(150.0 + 100.0 * std::sin(angle));
  }
  const std::vector<std::size_t> kept = KeepSpacedSamples(x, y, kMinTraceStepPx);
  ASSERT_GE(kept.size(), 2u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), static_cast<std::size_t>(n - 1));
  const double circumference = 2.0 * std::numbers::pi * 100.0;
  const double expected = circumference / kMinTraceStepPx;
  EXPECT_NEAR(static_cast<double>(kept.size()), expected, 0.02 * expected);
  // Kept samples are at least a quarter pixel apart (but the closing last one), and no dropped
  // sample is farther than that from the sample kept before it.
  std::size_t anchor = kept.front();
  std::size_t next = 1;
  for (std::size_t i = 1; i < static_cast<std::size_t>(n); ++i) {
    const double d = std::hypot(x[i] - x[anchor], y[i] - y[anchor]);
    if (next < kept.size() && kept[next] == i) {
      if (i != static_cast<std::size_t>(n - 1)) {
        EXPECT_GE(d, kMinTraceStepPx);
      }
      anchor = i;
      ++next;
    } else {
      EXPECT_LT(d, kMinTraceStepPx);
    }
  }
}

TEST(KeepSpacedSamplesTest, KeepsEachRunsEnds) {
  const std::vector<double> x{0.0, 0.01, 0.02, kNaN, 5.0, 5.01, 5.02, 5.03};
  const std::vector<double> y{0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
  EXPECT_EQ(KeepSpacedSamples(x, y, 0.25), (std::vector<std::size_t>{0, 2, 3, 4, 7}));
}

// ---------------------------------------------------------------------------------------------
// SimplifyRuns: x-y traces drawn with the points their bends need

std::vector<std::size_t> AllIndices(std::size_t n) {
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  return all;
}

double DistanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  const double t = l2 > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

// The largest distance of a sample in (kept[j], kept[j+1]) from the segment between them.
double WorstLeftOut(const std::vector<double>& x, const std::vector<double>& y, const std::vector<std::size_t>& kept) {
  double worst = 0.0;
  for (std::size_t j = 0; j + 1 < kept.size(); ++j) {
    const std::size_t a = kept[j], b = kept[j + 1];
    for (std::size_t i = a + 1; i < b; ++i) {
      worst = std::max(worst, DistanceToSegment(x[i], y[i], x[a], y[a], x[b], y[b]));
    }
  }
  return worst;
}

TEST(SimplifyRunsTest, AStraightRunKeepsItsEndsAndACornerIsKept) {
  std::vector<double> x, y;
  for (int i = 0; i <= 1000; ++i) {  // along x to 100 px, then up to 100 px: an L
    x.push_back(std::min(i, 500) * 0.2);
    y.push_back(std::max(i - 500, 0) * 0.2);
  }
  EXPECT_EQ(SimplifyRuns(x, y, AllIndices(x.size()), 0.25), (std::vector<std::size_t>{0, 500, 1000}));
  EXPECT_TRUE(SimplifyRuns(x, y, std::vector<std::size_t>{}, 0.25).empty());
  EXPECT_EQ(SimplifyRuns(x, y, std::vector<std::size_t>{7}, 0.25), std::vector<std::size_t>{7});
}

TEST(SimplifyRunsTest, EverySampleLeftOutIsWithinTheToleranceAndASpikeIsKept) {
  // A random walk (a noisy ZMP trace) with one sample thrown 40 px off.
  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, 0.3);
  std::vector<double> x{100.0}, y{100.0};
  for (int i = 1; i < 20'000; ++i) {
    x.push_back(x.back() + 0.05 + step(rng));
    y.push_back(y.back() + step(rng));
  }
  y[12'345] += 40.0;
  const std::vector<std::size_t> kept = SimplifyRuns(x, y, AllIndices(x.size()), 0.25);
  EXPECT_LE(WorstLeftOut(x, y, kept), 0.25);
  EXPECT_TRUE(Contains(kept, 12'345));
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), x.size() - 1);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_LT(kept.size(), x.size());
}

TEST(SimplifyRunsTest, BreaksAreKeptAndEachRunIsDoneApart) {
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0, kNaN, 10.0, 11.0, 12.0};
  const std::vector<double> y{0.0, 0.0, 0.0, 0.0, 0.0, 5.0, 5.0, 5.0};
  EXPECT_EQ(SimplifyRuns(x, y, AllIndices(x.size()), 0.25), (std::vector<std::size_t>{0, 3, 4, 5, 7}));
}

TEST(SelectSamplesTest, ATraceIsDrawnWithThePointsItsBendsNeed) {
  // The circle of KeepSpacedSamplesTest: 2513 samples a quarter pixel apart, but a 100 px circle
  // is drawn within 0.25 px by chords of about sqrt(8 r 0.25) = 14 px.
  std::vector<double> x, y;
  const int n = 100'000;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    x.push_back(200.0 + 100.0 * std::cos(angle));
    y.push_back(150.0 + 100.0 * std::sin(angle));
  }
  const std::vector<std::size_t> kept = SelectSamplesToDraw(x, y, 400.0);  // not monotonic
  EXPECT_LT(kept.size(), 100u);
  EXPECT_GT(kept.size(), 30u);
  EXPECT_LE(WorstLeftOut(x, y, kept), kMinTraceStepPx + kTraceTolerancePx);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), static_cast<std::size_t>(n - 1));
}

TEST(ThinLineTest, MapsToPagePointsWithBreaks) {
  LineSeries line;
  line.x = {0.0, 0.5, 1.0, 1.5, 2.0};
  line.y = {0.0, 1.0, kNaN, 1.0, 0.0};
  const DataToPage map{{10.0, 20.0, 100.0, 50.0}, {{0.0, 2.0}, {0.0, 1.0}}};
  const std::vector<Point> points = ThinLine(line, map, 300.0 / 72.0);
  ASSERT_EQ(points.size(), 5u);
  EXPECT_DOUBLE_EQ(points[0].x, 10.0);
  EXPECT_DOUBLE_EQ(points[0].y, 70.0);  // y = 0 at the plot's bottom
  EXPECT_DOUBLE_EQ(points[1].x, 35.0);
  EXPECT_DOUBLE_EQ(points[1].y, 20.0);  // y = 1 at its top
  EXPECT_TRUE(std::isnan(points[2].x));
  EXPECT_DOUBLE_EQ(points[4].x, 110.0);
}

}  // namespace
}  // namespace zmpkit::render
