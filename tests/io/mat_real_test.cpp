// The real iCub logs of ../shared/data/icub-diligent (MATLAB v7.3) through the manifests of
// tests/data/matlab: the import report's numbers, and the walk analysed with default options
// against tests/data/matlab/icub_reference.py's independent numbers (h5py + numpy on the file's own
// stamps: Schmitt-trigger contacts, the net ZMP as the F_z-weighted mean of the logged foot points,
// the least margin to the support hull).
//
// "Within 1 %": positions to 1 % of the sole's length (0.1677 m, the taxel box of the manifest's
// soles) in RMS, and to 1 % of the walk's travel (1 m) at worst; the least margin to 1 % of the
// sole's length; contact instants to 1.5 grid steps (the reference stamps are irregular, zmpkit's
// are the uniform grid they are resampled onto).

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

using testing::TestData;

constexpr double kSoleLength = 0.1121 + 0.0555767;  // [m]
constexpr double kWalkTravel = 1.0;                 // base x goes 0.024 -> 1.018 m

std::string Text(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

std::vector<std::vector<std::string>> ReadCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

double Number(const std::string& s) { return s.empty() ? NAN : std::stod(s); }

TEST(MatRealIcub, WalkingImportReport) {
  ZMPKIT_SHARED_DATA_OR_SKIP(mat, "icub-diligent/walking.mat");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(TestData("matlab/icub_walking.yaml"), ImportOptions{}, sink);
  ASSERT_TRUE(imported) << Text(sink);
  EXPECT_EQ(sink.error_count(), 0u) << Text(sink);
  const ImportReport& r = imported->report;
  ASSERT_EQ(r.files.size(), 1u);  // one time vector: estimatorJointsTime
  EXPECT_EQ(r.files[0].rows_read, 1188u);
  EXPECT_EQ(r.files[0].values_masked, 0u);
  EXPECT_EQ(r.files[0].gaps.size(), 43u);  // steps over 1.5 x the median 10.06 ms
  EXPECT_NEAR(r.files[0].t_last, 11.994, 1e-3);
  // Irregular stamps (0.22 .. 26.8 ms): resampled onto the median step's grid, gaps left masked.
  EXPECT_EQ(r.time_base.method, "resampled");
  EXPECT_EQ(r.time_base.samples_logged, 1188u);
  EXPECT_EQ(r.time_base.samples, 1193u);
  EXPECT_NEAR(r.time_base.rate_hz, 99.4524, 1e-3);
  EXPECT_EQ(r.time_base.masked_in_gaps, 91u);
  EXPECT_NEAR(r.time_base.min_step_s, 0.2151e-3, 1e-7);
  EXPECT_NEAR(r.time_base.max_step_s, 26.82e-3, 1e-5);
  bool unix_shift = false, assumed = false;
  for (const std::string& note : r.notes) {
    unix_shift = unix_shift || note.starts_with("time: Unix stamps, shifted to start at 0 (t0 = 1602256052.65");
    assumed = assumed || note.starts_with("assumed: foot l_sole_fz");
  }
  EXPECT_TRUE(unix_shift);
  EXPECT_TRUE(assumed);
  // Every dataset is mapped or listed.
  EXPECT_EQ(r.unknown, (std::vector<std::string>{"estimatorJointsOrdering", "nr_joints_est", "save_mat"}));
  const Trial& trial = imported->trial;
  const Channel* q = trial.Find(Role::kJointPositions);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->series.components(), 32u);  // 26 logged, the 6 wrist joints held at 0 (fixed_joints:)
  EXPECT_EQ(q->series.component_names().front(), "neck_pitch");
  // The base yaw starts near -pi and wraps 48 times in the file: resampled unwrapped, no step near 2 pi.
  const Channel* rpy = trial.Find(Role::kBaseRpy);
  ASSERT_NE(rpy, nullptr);
  EXPECT_NEAR(rpy->series.value(2, 0), -3.140, 1e-3);
  double worst = 0;
  for (std::size_t k = 1; k < trial.size(); ++k) {
    if (rpy->series.valid(2, k) && rpy->series.valid(2, k - 1)) worst = std::max(worst, std::abs(rpy->series.value(2, k) - rpy->series.value(2, k - 1)));
  }
  EXPECT_LT(worst, 0.1);
  EXPECT_NE(trial.Find(Role::kImuAngularVelocity, "root_link_imu_acc"), nullptr);
  EXPECT_NE(trial.Find(Role::kLinkPosition, "l_sole"), nullptr);
}

TEST(MatRealIcub, ComSinusoidImportReport) {
  ZMPKIT_SHARED_DATA_OR_SKIP(mat, "icub-diligent/com-sinusoid.mat");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(TestData("matlab/icub_com_sinusoid.yaml"), ImportOptions{}, sink);
  ASSERT_TRUE(imported) << Text(sink);
  const ImportReport& r = imported->report;
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.files[0].rows_read, 2004u);
  EXPECT_NEAR(r.files[0].t_last, 20.136, 1e-3);
  EXPECT_EQ(r.time_base.samples_logged, 2004u);
  EXPECT_EQ(r.time_base.samples, 2025u);
  EXPECT_NEAR(r.time_base.max_step_s, 0.1695, 1e-4);
  EXPECT_EQ(r.time_base.masked_in_gaps, 558u);
  // The README counts 38 steps over 50 ms; every one is a gap here (and more over 1.5 x 9.95 ms).
  std::size_t over_50ms = 0;
  for (const TimeGap& gap : r.files[0].gaps) over_50ms += gap.t_after - gap.t_before > 0.05 ? 1 : 0;
  EXPECT_EQ(over_50ms, 38u);
  EXPECT_EQ(imported->trial.Find(Role::kLinkPosition, "l_sole"), nullptr);
}

TEST(MatRealIcub, WalkingAnalysedWithDefaultsAgreesWithTheIndependentReference) {
  ZMPKIT_SHARED_DATA_OR_SKIP(mat, "icub-diligent/walking.mat");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(TestData("matlab/icub_walking.yaml"), ImportOptions{}, sink);
  ASSERT_TRUE(imported) << Text(sink);
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, "icub_walking.yaml");
  ASSERT_TRUE(analysis) << Text(sink);
  const ZmpAnalysis& a = *analysis;
  ASSERT_EQ(a.feet.size(), 2u);
  EXPECT_EQ(a.feet[0].geometry.sensor, "l_sole_fz");
  EXPECT_EQ(a.feet[0].geometry.sole, "l_sole");
  const std::size_t n = a.t.size();
  const double step = a.dt;

  // Contact: the same intervals as the reference's Schmitt trigger, each boundary within 1.5 steps.
  const auto summary = ReadCsv(TestData("matlab/icub_reference_summary.csv"));
  double least_margin_reference = NAN;
  std::vector<std::pair<double, double>> reference_contacts[2];
  for (const auto& row : summary) {
    if (row[0] == "contact") reference_contacts[row[1] == "left" ? 0 : 1].emplace_back(Number(row[2]), Number(row[3]));
    if (row[0] == "least_margin") least_margin_reference = Number(row[4]);
  }
  for (std::size_t f = 0; f < 2; ++f) {
    const auto& contacts = a.feet[f].contact.contacts;
    ASSERT_EQ(contacts.size(), reference_contacts[f].size()) << "foot " << f;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const double begin = a.t[contacts[i].begin];
      const double end = contacts[i].end < n ? a.t[contacts[i].end] : a.t.back();
      EXPECT_NEAR(begin, reference_contacts[f][i].first, 1.5 * step) << "foot " << f << " contact " << i;
      EXPECT_NEAR(end, reference_contacts[f][i].second, 1.5 * step) << "foot " << f << " contact " << i;
    }
  }

  // The net ZMP and each foot's (assumed) CoP, interpolated onto the reference's stamps, away from
  // contact changes (both neighbours in the reference's contact state).
  const auto rows = ReadCsv(TestData("matlab/icub_reference.csv"));
  ASSERT_GT(rows.size(), 200u);
  const auto at = [&](const SeriesRows& p, double t, double& x, double& y) {
    const auto k = static_cast<std::size_t>(std::upper_bound(a.t.begin(), a.t.end(), t) - a.t.begin());
    if (k == 0 || k >= n) return false;
    const double w = (t - a.t[k - 1]) / (a.t[k] - a.t[k - 1]);
    const auto i0 = static_cast<Eigen::Index>(k - 1), i1 = static_cast<Eigen::Index>(k);
    x = p(0, i0) + w * (p(0, i1) - p(0, i0));
    y = p(1, i0) + w * (p(1, i1) - p(1, i0));
    return std::isfinite(x) && std::isfinite(y);
  };
  const auto in_contact = [&](std::size_t f, double t) {
    const auto k = static_cast<std::size_t>(std::upper_bound(a.t.begin(), a.t.end(), t) - a.t.begin());
    return k > 0 && k < n && a.feet[f].contact.in_contact[k - 1] && a.feet[f].contact.in_contact[k];
  };
  double sum2 = 0, worst = 0, foot_sum2 = 0;
  std::size_t compared = 0, foot_compared = 0;
  for (const auto& row : rows) {
    const double t = Number(row[0]);
    const bool left = row[1] == "1", right = row[2] == "1";
    if (left != in_contact(0, t) || right != in_contact(1, t)) continue;  // near a change of contact
    double x = 0, y = 0;
    if (std::isfinite(Number(row[3])) && at(a.actual.exact.p, t, x, y)) {
      const double d = std::hypot(x - Number(row[3]), y - Number(row[4]));
      sum2 += d * d, worst = std::max(worst, d), ++compared;
    }
    for (std::size_t f = 0; f < 2; ++f) {
      if (!(f == 0 ? left : right) || !at(a.feet[f].cop.exact.p, t, x, y)) continue;
      const double d = std::hypot(x - Number(row[5 + 2 * f]), y - Number(row[6 + 2 * f]));
      foot_sum2 += d * d, ++foot_compared;
    }
  }
  ASSERT_GT(compared, 180u);
  ASSERT_GT(foot_compared, 250u);
  const double rms = std::sqrt(sum2 / static_cast<double>(compared));
  const double foot_rms = std::sqrt(foot_sum2 / static_cast<double>(foot_compared));
  EXPECT_LT(rms, 0.01 * kSoleLength) << "net ZMP RMS " << rms << " m over " << compared;
  EXPECT_LT(worst, 0.01 * kWalkTravel) << "net ZMP worst " << worst << " m";
  EXPECT_LT(foot_rms, 0.01 * kSoleLength) << "per-foot CoP RMS " << foot_rms << " m over " << foot_compared;

  // The least margin of the net ZMP to the support polygon.
  const std::vector<double>* margin = nullptr;
  for (const auto& [name, values] : a.margins) {
    if (name == "zmp_actual") margin = &values;
  }
  ASSERT_NE(margin, nullptr);
  double least = INFINITY;
  for (double m : *margin) {
    if (std::isfinite(m)) least = std::min(least, m);
  }
  ASSERT_TRUE(std::isfinite(least_margin_reference));
  EXPECT_NEAR(least, least_margin_reference, 0.01 * kSoleLength);
  EXPECT_GT(least, 0.0);  // the net ZMP never leaves the support polygon

  // The logged sole positions against the kinematics: a constant 10.5 mm (the logged foot frame sits
  // 10.5 mm above the URDF's l_sole/r_sole), reported, not hidden.
  ASSERT_EQ(a.logged_links.checks.size(), 2u);
  for (const auto& check : a.logged_links.checks) EXPECT_NEAR(check.rms_m, 0.0105, 0.0005) << check.link;
}

}  // namespace
}  // namespace zmpkit
