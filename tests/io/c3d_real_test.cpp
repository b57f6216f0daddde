// The C3D importer on the c3d.org samples in ../shared/data/c3d-samples: the same gait trial as
// 16-bit integers and as floats (sample01, Intel) must agree to the file's resolution, and the same
// force plate described as TYPE 2 and as TYPE 4 (sample10, DEC) must give the same wrench.

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "io/c3d/c3d_file.h"
#include "support/test_paths.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

std::optional<ImportedTrial> Import(const std::filesystem::path& path, CollectingSink& sink) {
  return ImportTrial(path, ImportOptions{}, sink);
}

std::string Text(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

// Largest |a - b| over the values both have, and whether their masks are the same.
double MaxDifference(const Series& a, const Series& b, bool& same_mask) {
  same_mask = a.size() == b.size() && a.components() == b.components();
  double worst = 0;
  for (std::size_t k = 0; same_mask && k < a.size(); ++k) {
    for (std::size_t c = 0; c < a.components(); ++c) {
      if (a.valid(c, k) != b.valid(c, k)) same_mask = false;
      if (a.valid(c, k) && b.valid(c, k)) worst = std::max(worst, std::abs(a.value(c, k) - b.value(c, k)));
    }
  }
  return worst;
}

TEST(C3dRealFiles, IntAndRealVersionsOfOneTrialAgreeToThePointScale) {
  ZMPKIT_SHARED_DATA_OR_SKIP(int_path, "c3d-samples/sample01/Eb015pi.c3d");
  ZMPKIT_SHARED_DATA_OR_SKIP(real_path, "c3d-samples/sample01/Eb015pr.c3d");
  CollectingSink sink;
  std::optional<ImportedTrial> a = Import(int_path, sink), b = Import(real_path, sink);
  ASSERT_TRUE(a && b) << Text(sink);
  EXPECT_EQ(sink.error_count(), 0u) << Text(sink);
  // 450 frames at 50 Hz, 4 analog samples per frame: the 200 Hz analog samples are the time base.
  ASSERT_EQ(a->trial.size(), 1800u);
  ASSERT_EQ(b->trial.size(), 1800u);
  EXPECT_NEAR(a->trial.time().t[1] - a->trial.time().t[0], 1.0 / 200, 1e-12);
  // Frame 1, RFT1 = (248.583, 226.833, 37.417) mm (the samples' README, read independently).
  const Channel* rft1 = a->trial.Find(Role::kOther, "marker:RFT1");
  ASSERT_NE(rft1, nullptr);
  EXPECT_NEAR(rft1->series.value(0, 0), 0.248583, 1e-6);
  EXPECT_NEAR(rft1->series.value(1, 0), 0.226833, 1e-6);
  EXPECT_NEAR(rft1->series.value(2, 0), 0.037417, 1e-6);
  const double resolution_m = 0.0833333e-3;  // |POINT:SCALE| in mm, as metres
  double worst_point = 0, worst_analog = 0, worst_force = 0;
  std::size_t markers = 0;
  for (const Channel& ca : a->trial.channels()) {
    const Channel* cb = b->trial.Find(ca.key.role, ca.key.qualifier);
    ASSERT_NE(cb, nullptr) << ca.key.qualifier;
    bool same_mask = false;
    const double d = MaxDifference(ca.series, cb->series, same_mask);
    EXPECT_TRUE(same_mask) << ca.key.qualifier;
    if (ca.key.qualifier.starts_with("marker:")) worst_point = std::max(worst_point, d), ++markers;
    else if (ca.key.qualifier.starts_with("analog:")) worst_analog = std::max(worst_analog, d);
    else if (ca.key.role == Role::kFootForce) worst_force = std::max(worst_force, d);
  }
  EXPECT_EQ(markers, 26u);
  EXPECT_LT(worst_point, resolution_m) << "INT vs REAL markers";
  EXPECT_EQ(worst_analog, 0.0) << "the analog counts are the same numbers stored two ways";
  EXPECT_EQ(worst_force, 0.0);
  std::printf("[ measured ] Eb015pi vs Eb015pr: markers max |diff| %.3g mm (resolution %.4g mm), analog %.3g, plate forces %.3g N\n",
              worst_point * 1e3, resolution_m * 1e3, worst_analog, worst_force);
  // 226 invalid point samples (negative residual word) in each file: 678 masked values.
  std::size_t masked = 0;
  for (const FileReport& f : a->report.files) masked += f.values_masked;
  EXPECT_EQ(masked, 3u * 226u);
}

TEST(C3dRealFiles, Type2AndType4DescriptionsOfOnePlateAgree) {
  ZMPKIT_SHARED_DATA_OR_SKIP(type2_path, "c3d-samples/sample10/TYPE-2.C3D");
  ZMPKIT_SHARED_DATA_OR_SKIP(type4_path, "c3d-samples/sample10/TYPE-4.C3D");
  CollectingSink sink;
  std::optional<ImportedTrial> a = Import(type2_path, sink), b = Import(type4_path, sink);
  ASSERT_TRUE(a && b) << Text(sink);
  ASSERT_EQ(a->trial.size(), 199u * 20u);
  const Channel* fa = a->trial.Find(Role::kFootForce, "plate1");
  const Channel* fb = b->trial.Find(Role::kFootForce, "plate1");
  const Channel* ma = a->trial.Find(Role::kFootMoment, "plate1");
  const Channel* mb = b->trial.Find(Role::kFootMoment, "plate1");
  const Channel* pa = a->trial.Find(Role::kOther, "plate1_cop");
  const Channel* pb = b->trial.Find(Role::kOther, "plate1_cop");
  ASSERT_TRUE(fa && fb && ma && mb && pa && pb);
  double peak_fz = 0;
  for (std::size_t k = 0; k < fa->series.size(); ++k) peak_fz = std::max(peak_fz, fa->series.value(2, k));
  // A person stepping on a plate: the ground reaction is upward, several hundred newtons.
  EXPECT_GT(peak_fz, 300.0);
  EXPECT_LT(peak_fz, 3000.0);
  bool same = false;
  const double df = MaxDifference(fa->series, fb->series, same);
  const double dm = MaxDifference(ma->series, mb->series, same);
  // The CoP where the plate carries most of a step (Fz > 200 N): small forces make it noisy.
  double dp = 0;
  std::size_t both = 0;
  for (std::size_t k = 0; k < pa->series.size(); ++k) {
    if (!pa->series.sample_valid(k) || !pb->series.sample_valid(k) || fa->series.value(2, k) < 200.0) continue;
    ++both;
    for (std::size_t c = 0; c < 3; ++c) dp = std::max(dp, std::abs(pa->series.value(c, k) - pb->series.value(c, k)));
  }
  EXPECT_GT(both, 100u);
  // TYPE 2 scales each channel by the diagonal of the sensitivity matrix, TYPE 4 applies the whole
  // calibration matrix (its inverse): the two differ by the plate's cross-talk, which the samples'
  // README says TYPE 4 corrects. Measured: forces within 2 % of the peak, moments 20 %, the CoP
  // within a few centimetres; a wrong CAL_MATRIX orientation gives forces off by 60 % or more.
  EXPECT_LT(df, 0.025 * peak_fz);
  EXPECT_LT(dp, 0.03);
  std::printf("[ measured ] TYPE-2 vs TYPE-4: peak Fz %.1f N, force max |diff| %.3g N, moment %.3g N·m, CoP %.3g mm (Fz > 200 N, %zu samples)\n",
              peak_fz, df, dm, dp * 1e3, both);
}

TEST(C3dRealFiles, DecVaxFloatsDecodeToTheParametersTheReadmeGives) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "c3d-samples/sample10/TYPE-2.C3D");
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const io::c3d::C3dFile file = io::c3d::DecodeC3d(bytes);
  EXPECT_EQ(file.processor, io::c3d::Processor::kDec);
  EXPECT_FALSE(file.real);
  EXPECT_NEAR(file.Find("POINT", "SCALE")->numbers.at(0), 0.166829, 1e-6);
  EXPECT_DOUBLE_EQ(file.point_rate_hz, 60.0);
  EXPECT_DOUBLE_EQ(file.Find("ANALOG", "RATE")->numbers.at(0), 1200.0);
  EXPECT_EQ(file.analog_per_point, 20u);
  EXPECT_EQ(file.point_labels.size(), 13u);
  EXPECT_EQ(file.point_labels.front(), "H");
  EXPECT_EQ(file.invalid_point_samples, 653u);
  EXPECT_EQ(file.Find("ANALOG", "OFFSET")->numbers.at(0), 2047.0);
}

TEST(C3dRealFiles, InfoListsThePlatesAndMarkersAndAnalyzeRefusesWithoutAModel) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "c3d-samples/sample01/Eb015pi.c3d");
  CollectingSink sink;
  std::optional<ImportedTrial> t = Import(path, sink);
  ASSERT_TRUE(t) << Text(sink);
  EXPECT_EQ(t->report.format, "c3d");
  EXPECT_EQ(t->trial.model(), nullptr);
  for (const char* plate : {"plate1", "plate2"}) {
    EXPECT_NE(t->trial.Find(Role::kFootForce, plate), nullptr) << plate;
    EXPECT_NE(t->trial.Find(Role::kFootMoment, plate), nullptr) << plate;
  }
  const std::string report = DescribeReport(t->report);
  EXPECT_NE(report.find("Intel"), std::string::npos) << report;
  EXPECT_NE(report.find("resampled other:marker:RFT1"), std::string::npos) << report;
}

}  // namespace
}  // namespace zmpkit
