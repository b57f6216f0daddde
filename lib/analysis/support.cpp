#include "analysis/support.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "analysis/polygon_lanes.h"
#include "analysis/vector_clones.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The series whose margin to the support polygon the analysis reports.
const char* const kMarginSeries[] = {"zmp_actual", "zmp_eq4", "zmp_full", "zmp_eq5", "zmp_eq6", "planned_zmp"};
// The balance points' margins (balance.h), after the CoM's so the earlier columns keep their places.
const char* const kBalanceMarginSeries[] = {"dcm", "xcom", "cmp", "cmp_actual"};
// The series flagged where they leave the support polygon.
const char* const kFlaggedSeries[] = {"zmp_actual", "zmp_actual_unmasked", "zmp_eq4_raw", "zmp_eq4", "zmp_full"};

// The margins of several series (2 x n each: x, y) to the support polygon of every sample, each
// series' margin NaN where the polygon is empty or its point unknown: four series per pass over a
// polygon's edges (SignedDistanceLanes).
ZMPKIT_VECTOR_CLONES void MarginsOf(const PolygonSeries& support, std::span<const SeriesRows* const> series,
                                    std::span<double* const> margins) {
  const Double4 nan = {kNaN, kNaN, kNaN, kNaN};
  for (std::size_t k = 0; k < support.size(); ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    if (k % 8 == 0) {  // a cache line of each row every 8 samples
      for (const SeriesRows* rows : series) PrefetchAhead(&(*rows)(0, K)), PrefetchAhead(&(*rows)(1, K));
      for (double* margin : margins) PrefetchAhead(margin + k);
    }
    for (std::size_t first = 0; first < series.size(); first += 4) {
      const std::size_t count = std::min<std::size_t>(4, series.size() - first);
      Double4 x = nan, y = nan, distance;
      for (std::size_t l = 0; l < count; ++l) {
        x[l] = (*series[first + l])(0, K);
        y[l] = (*series[first + l])(1, K);
      }
      SignedDistanceLanes(support[k], x, y, distance);
      for (std::size_t l = 0; l < count; ++l) margins[first + l][k] = distance[l];
    }
  }
}

// Two points' signed distances to a foot's sole at every sample (the exact and the Eq.8 CoP), in
// one pass over each sole's edges; NaN where a point is unknown or the sole empty.
ZMPKIT_VECTOR_CLONES void SoleMarginsOf(const PolygonSeries& sole, const SeriesRows& first,
                                        const SeriesRows& second, std::span<double> first_margin,
                                        std::span<double> second_margin) {
  for (std::size_t k = 0; k < sole.size(); ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    if (k % 8 == 0) {  // a cache line of each row every 8 samples
      for (const SeriesRows* rows : {&first, &second}) PrefetchAhead(&(*rows)(0, K)), PrefetchAhead(&(*rows)(1, K));
      PrefetchAhead(first_margin.data() + k);
      PrefetchAhead(second_margin.data() + k);
    }
    const Double4 x = {first(0, K), second(0, K), kNaN, kNaN}, y = {first(1, K), second(1, K), kNaN, kNaN};
    Double4 distance;
    SignedDistanceLanes(sole[k], x, y, distance);
    first_margin[k] = distance[0];
    second_margin[k] = distance[1];
  }
}

}  // namespace

PolygonSeries SolePolygonsInWorld(const RobotModel& model, const FootGeometry& foot, const FootMotion& motion) {
  const auto n = static_cast<std::size_t>(motion.p_WS.cols());
  PolygonSeries polygons;
  if (foot.sole_index < 0) {
    polygons.AppendEmpty(n);
    return polygons;
  }
  const Sole& sole = model.soles[static_cast<std::size_t>(foot.sole_index)];
  const Sensor& sensor = model.sensors[static_cast<std::size_t>(foot.sensor_index)];
  ZMPKIT_DEMAND_MSG(sole.link == sensor.link, "a foot's sole is on its sensor's link");
  // Each vertex in the sensor frame, X_SL X_LF (v_F, 0): in world it is then p_WS + R_WS c.
  const RigidTransform X_SF = sensor.X_LS.inverse() * sole.X_LF;
  std::vector<Eigen::Vector3d> corners_S;
  for (const Eigen::Vector2d& v_F : sole.polygon_F) corners_S.push_back(X_SF * Eigen::Vector3d(v_F.x(), v_F.y(), 0.0));
  polygons.Reserve(n, n * corners_S.size());
  Polygon2 polygon;
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    if (!motion.p_WS.col(K).allFinite()) {
      polygons.AppendEmpty(1);
      continue;
    }
    // Only the x and y rows of R_WS reach the ground projection.
    double R[6];
    for (int i = 0; i < 6; ++i) R[i] = motion.R_WS(i, K);
    polygon.clear();
    for (const Eigen::Vector3d& c : corners_S) {
      polygon.emplace_back(motion.p_WS(0, K) + R[0] * c.x() + R[1] * c.y() + R[2] * c.z(),
                           motion.p_WS(1, K) + R[3] * c.x() + R[4] * c.y() + R[5] * c.z());
    }
    // A sole seen from below (a foot turned over) would be clockwise; the hull restores CCW order.
    if (Area(polygon) < 0.0) ConvexHull(polygon, polygon);
    polygons.Append(polygon);
  }
  return polygons;
}

NamedDistances ComputeSupport(ZmpAnalysis& a) {
  const std::size_t n = a.t.size();
  a.support_W = PolygonSeries();
  // A hull has at most the corners of the soles in contact: room for all of them.
  std::size_t sole_vertices = 0;
  for (const FootAnalysis& foot : a.feet) sole_vertices += foot.sole_W.vertex_count();
  a.support_W.Reserve(n, sole_vertices);
  std::vector<Eigen::Vector2d> corners;
  Polygon2 hull;
  for (std::size_t k = 0; k < n; ++k) {
    corners.clear();
    for (const FootAnalysis& foot : a.feet) {
      if (!foot.contact.in_contact[k]) continue;
      const PolygonView sole = foot.sole_W[k];
      corners.insert(corners.end(), sole.begin(), sole.end());
    }
    if (corners.empty()) {
      a.support_W.AppendEmpty(1);
      continue;
    }
    ConvexHull(corners, hull);
    a.support_W.Append(hull);
  }
  NamedDistances flagged_only;
  if (a.feet.empty()) return flagged_only;
  const std::size_t first_margin = a.margins.size();
  std::vector<const SeriesRows*> series;
  for (const char* name : kMarginSeries) {
    if (const ZmpSeries* zmp = a.FindZmp(name)) {
      a.margins.emplace_back(name, std::vector<double>(n));
      series.push_back(&zmp->p);
    }
  }
  a.margins.emplace_back("com", std::vector<double>(n));
  series.push_back(&a.reference.com);  // rows x, y, z: the first two are its ground projection
  for (const char* name : kBalanceMarginSeries) {
    if (const ZmpSeries* point = a.FindZmp(name)) {
      a.margins.emplace_back(name, std::vector<double>(n));
      series.push_back(&point->p);
    }
  }
  // The flagged series without a margin series, measured in the same walks (four series a walk).
  for (const char* name : kFlaggedSeries) {
    const ZmpSeries* zmp = a.FindZmp(name);
    const bool has_margin =
        std::any_of(a.margins.begin(), a.margins.end(), [&](const auto& m) { return m.first == name; });
    if (zmp == nullptr || has_margin) continue;
    flagged_only.emplace_back(name, std::vector<double>(n));
    series.push_back(&zmp->p);
  }
  std::vector<double*> out;
  for (std::size_t m = first_margin; m < a.margins.size(); ++m) out.push_back(a.margins[m].second.data());
  for (auto& [name, d] : flagged_only) out.push_back(d.data());
  MarginsOf(a.support_W, series, out);
  return flagged_only;
}

void FlagSpikes(ZmpAnalysis& a, const NamedDistances& distances) {
  const SpikeOptions& spikes = a.options.spikes;
  auto append = [&](std::vector<Flag> more) {
    a.flags.insert(a.flags.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  };
  a.sweep.clear();
  for (FootAnalysis& foot : a.feet) {
    const std::string& s = foot.geometry.sensor;
    append(FlagNearZeroForce(s, foot.fz, foot.contact.in_contact));
    append(FlagJumps("cop_eq8_unmasked:" + s, foot.cop.eq8_unmasked.p, a.dt, spikes.max_speed_mps));
    append(FlagJumps("cop_exact:" + s, foot.cop.exact.p, a.dt, spikes.max_speed_mps));
    // The exact CoP's distance to the sole flags it outside; the unmasked Eq.8 CoP's goes into the
    // force-threshold sweep.
    const std::size_t n = foot.sole_W.size();
    std::vector<double> eq8_margin(n);
    foot.cop_exact_sole_margin.resize(n);
    SoleMarginsOf(foot.sole_W, foot.cop.exact.p, foot.cop.eq8_unmasked.p, foot.cop_exact_sole_margin, eq8_margin);
    append(FlagOutsideDistance("cop_exact:" + s, FlagCause::kOutsideSole, foot.cop_exact_sole_margin,
                               spikes.max_outside_sole_m));
    a.sweep.push_back(SweepForceThresholdOfDistances(foot.fz, foot.cop.eq8_unmasked.p, eq8_margin,
                                                     a.options.sweep_thresholds_N, a.dt, spikes.max_outside_sole_m));
  }
  // The series flagged against the support polygon: their margin series, or their distances from
  // ComputeSupport.
  for (const char* name : kFlaggedSeries) {
    const ZmpSeries* series = a.FindZmp(name);
    if (series == nullptr) continue;
    append(FlagJumps(name, series->p, a.dt, spikes.max_speed_mps));
    if (a.feet.empty()) continue;
    for (const NamedDistances* list : {static_cast<const NamedDistances*>(&a.margins), &distances}) {
      const auto d = std::find_if(list->begin(), list->end(), [&](const auto& m) { return m.first == name; });
      if (d != list->end()) append(FlagOutsideDistance(name, FlagCause::kOutsideSupport, d->second, 0.0));
    }
  }
}

}  // namespace zmpkit
