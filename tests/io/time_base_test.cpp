// Irregular time bases and angles on import: a log whose steps are not uniform is resampled onto a
// uniform grid (or its stamps shifted onto one within a tolerance), each channel by its kind: roll,
// pitch and yaw unwrapped, quaternions slerped, discrete values held; gaps stay gaps.

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "io/assemble.h"
#include "io/io_test_util.h"
#include "support/test_paths.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

using testing::AllText;
using testing::FreshDir;
using testing::WriteFile;

constexpr double kPi = std::numbers::pi;

// An angle wrapped into (-π, π], as loggers write yaw.
double Wrapped(double angle) { return std::remainder(angle, 2 * kPi); }

// Irregular stamps: 10 ms steps with a deterministic jitter of up to ±`jitter` s.
double Stamp(int k, double jitter) { return 0.01 * k + jitter * std::sin(1.7 * k + 0.3); }

const Channel& Need(const Trial& trial, Role role, std::string_view qualifier = {}) {
  const Channel* channel = trial.Find(role, qualifier);
  if (channel == nullptr) throw std::runtime_error("missing channel " + std::string(ToString(role)));
  return *channel;
}

// A base turning at a constant rate through yaw = π, on irregular stamps; the base moving at a
// constant velocity; a contact flag switching once. Closed forms in the test.
constexpr double kYaw0 = 2.9, kYawRate = 1.3, kVx = 0.4;
double YawAt(double t) { return kYaw0 + kYawRate * t; }

std::filesystem::path WriteTurningTrial(const std::filesystem::path& dir, double jitter, const std::string& settings,
                                        int gap_at = -1) {
  std::string csv = "t,x,y,z,roll,pitch,yaw,qw,qx,qy,qz,contact\n";
  for (int k = 0; k < 80; ++k) {
    if (gap_at >= 0 && k > gap_at && k < gap_at + 6) continue;  // five stamps missing: a gap
    const double t = Stamp(k, jitter);
    const double yaw = YawAt(t);
    // Every other quaternion with the opposite sign: one rotation, two spellings.
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    csv += fmt::format("{:.17g},{:.17g},0.1,0.8,0,0,{:.17g},{:.17g},0,0,{:.17g},{}\n", t, kVx * t, Wrapped(yaw),
                       sign * std::cos(yaw / 2), sign * std::sin(yaw / 2), t < 0.4 ? 1 : 0);
  }
  WriteFile(dir / "turn.csv", csv);
  return WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nname: turn\n" + settings +
                                           "files:\n  - path: turn.csv\n    time: {column: t}\n    channels:\n"
                                           "      - {role: base_position, columns: [x, y, z]}\n"
                                           "      - {role: base_rpy, columns: [roll, pitch, yaw]}\n"
                                           "      - {role: base_quaternion, columns: [qw, qx, qy, qz]}\n"
                                           "      - {role: planned_contact, qualifier: left, columns: [contact]}\n");
}

TEST(AngleUnwrap, WholeTurnsRemovedNaNSkipped) {
  std::vector<double> a = {3.0, -3.0, NAN, 3.1, -3.1, 3.2 - 6 * kPi};
  UnwrapAngles(a);
  EXPECT_DOUBLE_EQ(a[0], 3.0);
  EXPECT_NEAR(a[1], 2 * kPi - 3.0, 1e-15);
  EXPECT_TRUE(std::isnan(a[2]));
  EXPECT_NEAR(a[3], 3.1, 1e-15);  // against the last finite value
  EXPECT_NEAR(a[4], 2 * kPi - 3.1, 1e-15);
  EXPECT_NEAR(a[5], 3.2, 1e-14);  // three turns at once
}

TEST(AngleUnwrap, SlerpTakesTheShortArcWhateverTheSigns) {
  const Eigen::Vector4d q0(std::cos(0.2), 0, 0, std::sin(0.2));       // yaw 0.4
  const Eigen::Vector4d q1(-std::cos(0.5), 0, 0, -std::sin(0.5));     // yaw 1.0, spelled negative
  const Eigen::Vector4d q = SlerpWxyz(q0, q1, 0.25);                   // yaw 0.55
  const Eigen::Matrix3d R = QuaternionWxyzToRotation(q(0), q(1), q(2), q(3));
  EXPECT_LT((R - RpyToRotation(0, 0, 0.55)).norm(), 1e-14);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
}

// The case: yaw crossing π on an irregular time base. Linear interpolation of the wrapped
// values would swing the base through a whole turn between two samples; resampled as angles, the
// pose is the closed form's to rounding.
TEST(IrregularTimeBase, YawCrossingPiResampledAsAnglesOntoTheMedianGrid) {
  const std::filesystem::path dir = FreshDir();
  const std::filesystem::path manifest = WriteTurningTrial(dir, 0.0014, "");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(manifest, ImportOptions{}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const TimeBaseChange& change = imported->report.time_base;
  EXPECT_EQ(change.method, "resampled");
  EXPECT_EQ(change.samples_logged, 80u);
  EXPECT_GT(change.irregular_steps, 40u);
  EXPECT_LT(change.min_step_s, 0.0085);
  EXPECT_GT(change.max_step_s, 0.0115);
  EXPECT_EQ(change.masked_in_gaps, 0u);
  // The note reaches the user as a diagnostic and stays in the report.
  EXPECT_NE(AllText(sink).find("resampled onto a uniform"), std::string::npos) << AllText(sink);
  ASSERT_FALSE(imported->report.notes.empty());

  const Trial& trial = imported->trial;
  const std::vector<double>& t = trial.time().t;
  ASSERT_EQ(t.size(), change.samples);
  const double h = t[1] - t[0];
  EXPECT_NEAR(h, change.median_step_s, 1e-15);
  for (std::size_t k = 1; k < t.size(); ++k) ASSERT_NEAR(t[k] - t[k - 1], h, 1e-12);
  EXPECT_TRUE(trial.time().stamp_ns.empty());

  const Series& rpy = Need(trial, Role::kBaseRpy).series;
  const Series& quat = Need(trial, Role::kBaseQuaternion).series;
  const Series& p = Need(trial, Role::kBasePosition).series;
  const Series& contact = Need(trial, Role::kPlannedContact, "left").series;
  bool crossed = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k > 0) {
      ASSERT_LT(std::abs(rpy.value(2, k) - rpy.value(2, k - 1)), 0.05) << "yaw jumps at " << t[k];
    }
    crossed = crossed || rpy.value(2, k) > kPi;
    const Eigen::Matrix3d R_closed = RpyToRotation(0, 0, YawAt(t[k]));
    const Eigen::Matrix3d R_rpy = RpyToRotation(rpy.value(0, k), rpy.value(1, k), rpy.value(2, k));
    const Eigen::Matrix3d R_quat = QuaternionWxyzToRotation(quat.value(0, k), quat.value(1, k), quat.value(2, k), quat.value(3, k));
    ASSERT_LT((R_rpy - R_closed).norm(), 1e-12) << t[k];
    ASSERT_LT((R_quat - R_closed).norm(), 1e-12) << t[k];
    ASSERT_NEAR(p.value(0, k), kVx * t[k], 1e-12);
    // Held, never blended: the flag is 0 or 1, and the last logged value at or before t.
    ASSERT_TRUE(contact.value(0, k) == 0.0 || contact.value(0, k) == 1.0);
  }
  EXPECT_TRUE(crossed);
  bool saw_angle = false, saw_slerp = false, saw_hold = false;
  for (const Resampling& r : imported->report.resamplings) {
    saw_angle = saw_angle || (r.channel == "base_rpy" && r.method == "angle");
    saw_slerp = saw_slerp || (r.channel == "base_quaternion" && r.method == "slerp");
    saw_hold = saw_hold || (r.channel == "planned_contact:left" && r.method == "hold");
  }
  EXPECT_TRUE(saw_angle && saw_slerp && saw_hold);
}

TEST(IrregularTimeBase, AskedRateResamplesEvenAUniformLog) {
  const std::filesystem::path dir = FreshDir();
  const std::filesystem::path manifest = WriteTurningTrial(dir, 0.0, "");
  ImportOptions options;
  CollectingSink sink;
  std::optional<ImportedTrial> as_logged = ImportTrial(manifest, options, sink);
  ASSERT_TRUE(as_logged) << AllText(sink);
  EXPECT_EQ(as_logged->report.time_base.method, "as logged");
  EXPECT_EQ(as_logged->trial.size(), 80u);
  EXPECT_TRUE(as_logged->report.notes.empty() || as_logged->report.notes[0].find("time base") == std::string::npos);
  options.resample_hz = 50.0;
  std::optional<ImportedTrial> resampled = ImportTrial(manifest, options, sink);
  ASSERT_TRUE(resampled) << AllText(sink);
  EXPECT_EQ(resampled->report.time_base.method, "resampled");
  EXPECT_EQ(resampled->trial.size(), 40u);  // 0 .. 0.78 s every 20 ms
  EXPECT_NEAR(resampled->trial.time().t[39], 0.78, 1e-12);
  EXPECT_NEAR(Need(resampled->trial, Role::kBasePosition).series.value(0, 39), kVx * 0.78, 1e-12);
}

TEST(IrregularTimeBase, JitterWithinTheToleranceIsShiftedOtherwiseResampled) {
  const std::filesystem::path dir = FreshDir();
  // Stamps up to 0.3 ms off a 100 Hz grid.
  const std::filesystem::path manifest = WriteTurningTrial(dir, 0.0003, "");
  ImportOptions options;
  options.time_jitter_tolerance_s = 0.0005;
  CollectingSink sink;
  std::optional<ImportedTrial> shifted = ImportTrial(manifest, options, sink);
  ASSERT_TRUE(shifted) << AllText(sink);
  const TimeBaseChange& change = shifted->report.time_base;
  EXPECT_EQ(change.method, "shifted");
  EXPECT_EQ(shifted->trial.size(), 80u);
  EXPECT_GT(change.max_shift_s, 0.0002);
  EXPECT_LE(change.max_shift_s, 0.0005);
  EXPECT_NEAR(change.rate_hz, 100.0, 0.1);
  EXPECT_NE(AllText(sink).find("shifted onto a uniform"), std::string::npos);
  // The values are the logged ones, now at the grid's stamps.
  const Series& x = Need(shifted->trial, Role::kBasePosition).series;
  for (int k = 0; k < 80; ++k) ASSERT_EQ(x.value(0, static_cast<std::size_t>(k)), std::stod(fmt::format("{:.17g}", kVx * Stamp(k, 0.0003))));
  for (const Resampling& r : shifted->report.resamplings) EXPECT_EQ(r.method, "shifted") << r.channel;

  // A tighter tolerance: resampled, and the note says why it was not shifted.
  options.time_jitter_tolerance_s = 0.0001;
  CollectingSink sink2;
  std::optional<ImportedTrial> resampled = ImportTrial(manifest, options, sink2);
  ASSERT_TRUE(resampled);
  EXPECT_EQ(resampled->report.time_base.method, "resampled");
  EXPECT_NE(AllText(sink2).find("not shifted"), std::string::npos) << AllText(sink2);
}

TEST(IrregularTimeBase, GapsStayGapsMaskedAndCounted) {
  const std::filesystem::path dir = FreshDir();
  const std::filesystem::path manifest = WriteTurningTrial(dir, 0.0014, "", 30);  // stamps 31-35 missing
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(manifest, ImportOptions{}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const TimeBaseChange& change = imported->report.time_base;
  EXPECT_EQ(change.method, "resampled");
  // The gap runs from stamp 30 to stamp 36, about 60 ms: five or six grid samples inside it.
  EXPECT_GE(change.masked_in_gaps, 5u);
  EXPECT_LE(change.masked_in_gaps, 6u);
  const Trial& trial = imported->trial;
  const Series& yaw = Need(trial, Role::kBaseRpy).series;
  std::size_t masked = 0;
  for (std::size_t k = 0; k < trial.size(); ++k) {
    const double tk = trial.time().t[k];
    const bool inside = tk > Stamp(30, 0.0014) && tk < Stamp(36, 0.0014);
    EXPECT_EQ(!yaw.valid(2, k), inside) << tk;
    masked += yaw.valid(2, k) ? 0 : 1;
  }
  EXPECT_EQ(masked, change.masked_in_gaps);
  for (const Resampling& r : imported->report.resamplings) EXPECT_EQ(r.masked, change.masked_in_gaps) << r.channel;
}

TEST(IrregularTimeBase, ManifestSettingsAndTheirErrors) {
  const std::filesystem::path dir = FreshDir();
  CollectingSink sink;
  std::optional<ImportedTrial> imported =
      ImportTrial(WriteTurningTrial(dir, 0.0003, "settings: {time_jitter_tolerance: 0.0005}\n"), ImportOptions{}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->report.time_base.method, "shifted");
  imported = ImportTrial(WriteTurningTrial(dir, 0.0, "settings: {resample_hz: 25}\n"), ImportOptions{}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->trial.size(), 20u);
  // The command line wins over the manifest.
  ImportOptions options;
  options.resample_hz = 50.0;
  imported = ImportTrial(WriteTurningTrial(dir, 0.0, "settings: {resample_hz: 25}\n"), options, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->trial.size(), 40u);
  CollectingSink bad;
  EXPECT_FALSE(ImportTrial(WriteTurningTrial(dir, 0.0, "settings: {resample_hz: -5}\n"), ImportOptions{}, bad));
  EXPECT_NE(AllText(bad).find("trial.yaml:3"), std::string::npos) << AllText(bad);
  EXPECT_NE(AllText(bad).find("resample_hz"), std::string::npos) << AllText(bad);
}

// Real data: a REEM-C walk logged at ~50 Hz with steps of 19.4-20.6 ms, `;`-separated. The test's
// manifest points at the shared file by its absolute path.
TEST(IrregularTimeBase, EurobenchReemcFootWrenchOntoItsMedianRate) {
  ZMPKIT_SHARED_DATA_OR_SKIP(csv, "eurobench-reemc/16_1/ftl.csv");
  const std::filesystem::path dir = FreshDir();
  const std::filesystem::path manifest =
      WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nname: reemc\nfiles:\n  - path: " +
                                        std::filesystem::absolute(csv).string() +
                                        "\n    delimiter: \";\"\n    time: {column: time}\n    channels:\n"
                                        "      - {role: foot_force, qualifier: left, columns: [force_x, force_y, force_z]}\n"
                                        "      - {role: foot_moment, qualifier: left, columns: [torque_x, torque_y, torque_z]}\n");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(manifest, ImportOptions{}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const TimeBaseChange& change = imported->report.time_base;
  EXPECT_EQ(change.method, "resampled");
  EXPECT_EQ(change.samples_logged, 1009u);
  EXPECT_EQ(change.irregular_steps, 107u);  // counted independently from the file (steps off the mean by > 1 %)
  EXPECT_NEAR(change.median_step_s, 0.020002126693725586, 1e-15);
  EXPECT_NEAR(change.min_step_s, 0.019414901733398438, 1e-12);
  EXPECT_NEAR(change.max_step_s, 0.020566940307617188, 1e-12);
  EXPECT_EQ(change.samples, 1008u);  // floor(20.15967 s / 20.002 ms) + 1
  EXPECT_EQ(change.masked_in_gaps, 0u);
  const Trial& trial = imported->trial;
  EXPECT_EQ(trial.size(), 1008u);
  // The first row is kept as logged (t = 0: fz 170.2 N), the last grid sample is inside the log.
  EXPECT_DOUBLE_EQ(Need(trial, Role::kFootForce, "left").series.value(2, 0), 170.2);
  EXPECT_EQ(Need(trial, Role::kFootForce, "left").series.masked_count(), 0u);
  EXPECT_LE(trial.time().t.back(), 20.15967082977295);
}

// A grid is refused when it would be mostly one gap (a clock that jumped) or hold more samples
// than the limit; a long pause that leaves most of the grid logged is resampled as usual.
TEST(IrregularTimeBase, GridsFarLongerThanTheLogAreRefusedWithTheNumbers) {
  std::vector<double> t;
  for (int k = 0; k < 5000; ++k) t.push_back(0.001 * k + (k % 7 == 0 ? 2e-4 : 0.0));  // 5 s at 1 kHz, jittered
  std::vector<double> paused = t;
  for (double& stamp : paused) {
    if (stamp > 2.5) stamp += 60.0;  // a minute's pause halfway: 65000 grid samples for 5000 logged (13x)
  }
  TimeBaseChange change;
  std::string note, error;
  const auto grid = io::PlanTimeBase(paused, ImportOptions{}, change, note, error);
  ASSERT_TRUE(grid) << error;
  EXPECT_EQ(change.method, "resampled");
  EXPECT_NEAR(static_cast<double>(grid->size()), 65000.0, 2.0);
  EXPECT_GT(change.masked_in_gaps, 59000u);

  std::vector<double> jumped = t;
  for (double& stamp : jumped) {
    if (stamp > 2.5) stamp += 3600.0;  // an hour: 3.6 million grid samples, 720x the log
  }
  EXPECT_FALSE(io::PlanTimeBase(jumped, ImportOptions{}, change, note, error));
  EXPECT_NE(error.find("over 16 times the 5000 the log holds"), std::string::npos) << error;
  EXPECT_NE(error.find("follows stamp #2501 of 5000, t = 2.5 s"), std::string::npos) << error;

  ImportOptions absurd;
  absurd.resample_hz = 1e8;  // 5 s at 100 MHz: 5e8 samples
  EXPECT_FALSE(io::PlanTimeBase(t, absurd, change, note, error));
  EXPECT_NE(error.find("more than the 50000000 allowed"), std::string::npos) << error;
  absurd.resample_hz = 1e4;  // 10x the log's rate: 50000 samples, fine
  const auto fine = io::PlanTimeBase(t, absurd, change, note, error);
  ASSERT_TRUE(fine) << error;
  EXPECT_EQ(fine->size(), 49989u);  // 0.2 ms .. 4.999 s every 0.1 ms
}

}  // namespace
}  // namespace zmpkit
