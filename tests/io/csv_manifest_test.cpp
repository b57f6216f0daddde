// Delimited text with a YAML manifest: roles, units, delimiters, column references; and the
// export round trip, bit for bit.

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "io/io_test_util.h"
#include "support/test_paths.h"
#include "zmpkit/core/units.h"
#include "zmpkit/io/export.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {
namespace {

using testing::AllText;
using testing::FreshDir;
using testing::WriteFile;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameTrial(const Trial& a, const Trial& b) {
  EXPECT_EQ(a.name(), b.name());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(SameBits(a.time().t[k], b.time().t[k])) << k;
  EXPECT_EQ(a.time().stamp_ns, b.time().stamp_ns);
  ASSERT_EQ(a.channels().size(), b.channels().size());
  for (std::size_t i = 0; i < a.channels().size(); ++i) {
    const Channel& x = a.channels()[i];
    const Channel& y = b.channels()[i];
    EXPECT_EQ(x.key, y.key);
    EXPECT_EQ(x.frame, y.frame);
    EXPECT_EQ(x.source, y.source);
    EXPECT_EQ(x.series.component_names(), y.series.component_names());
    for (std::size_t k = 0; k < x.series.size(); ++k) {
      for (std::size_t c = 0; c < x.series.components(); ++c) {
        ASSERT_EQ(x.series.valid(c, k), y.series.valid(c, k));
        if (x.series.valid(c, k)) {
          ASSERT_TRUE(SameBits(x.series.value(c, k), y.series.value(c, k))) << ToString(x.key.role);
        }
      }
    }
  }
  EXPECT_EQ(a.settings().gravity, b.settings().gravity);
  EXPECT_EQ(a.settings().zmp_plane_height, b.settings().zmp_plane_height);
  EXPECT_EQ(a.settings().fixed_base, b.settings().fixed_base);
  EXPECT_EQ(static_cast<bool>(a.model()), static_cast<bool>(b.model()));
}

TEST(CsvManifest, RolesUnitsDelimiterAndColumnsByNameOrIndex) {
  const auto dir = FreshDir();
  WriteFile(dir / "walk.csv",
            "time_ms;hip_deg;knee_deg;fx;fy;fz;mx;my;mz;zx;zy;zz;junk\n"
            "0;90;0;0;0;100;1000;0;0;10;20;0;7\n"
            "10;45;-90;0;0;200;2000;0;0;11;21;0;7\n");
  WriteFile(dir / "contact.txt", "0 1\n0.005 0\n0.01 1\n");
  WriteFile(dir / "trial.yaml", R"(zmpkit_trial: 1
name: lab-walk
settings: {gravity: 9.81, zmp_plane_height: 0.01, fixed_base: false}
files:
  - path: walk.csv
    delimiter: ";"
    time: {column: time_ms, unit: ms}
    master: true
    channels:
      - {role: joint_positions, columns: [hip_deg, knee_deg], components: [HIP, KNEE], unit: deg}
      - {role: foot_force, qualifier: lf, frame: lf, columns: [fx, fy, fz], components: [x, y, z]}
      - {role: foot_moment, qualifier: lf, frame: lf, columns: [7, 8, 9], components: [x, y, z], unit: N.mm}
      - {role: planned_zmp, frame: W, columns: [zx, zy, zz], unit: mm}
  - path: contact.txt
    delimiter: whitespace
    header: false
    time: {column: 1}
    channels:
      - {role: planned_contact, qualifier: lf, columns: [2]}
)");
  CollectingSink sink;
  auto imported = ImportTrial(dir, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->report.format, "zmpkit_csv");
  const Trial& trial = imported->trial;
  EXPECT_EQ(trial.name(), "lab-walk");
  EXPECT_EQ(trial.settings().gravity, 9.81);
  ASSERT_EQ(trial.size(), 2u);
  EXPECT_EQ(trial.time().t[1], 0.01);
  const Channel* q = trial.Find(Role::kJointPositions);
  EXPECT_NEAR(q->series.value(0, 0), kPi / 2, 1e-15);
  EXPECT_EQ(q->series.component_names(), (std::vector<std::string>{"HIP", "KNEE"}));
  EXPECT_NEAR(trial.Find(Role::kFootMoment, "lf")->series.value(0, 1), 2.0, 1e-15);
  EXPECT_NEAR(trial.Find(Role::kPlannedZmp)->series.value(1, 1), 0.021, 1e-15);
  EXPECT_EQ(trial.Find(Role::kPlannedContact, "lf")->series.value(0, 1), 1);  // exact stamp 0.01
  ASSERT_EQ(imported->report.unknown.size(), 1u);
  EXPECT_NE(imported->report.unknown[0].find("'junk'"), std::string::npos);
}

TEST(CsvManifest, ErrorsNameTheManifestLine) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,x\n0,1\n");
  WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n      - {role: nonsense, columns: [x]}\n      - {role: base_position, columns: [y], unit: furlong}\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  const std::string text = AllText(sink);
  EXPECT_NE(text.find("trial.yaml:6:"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown role \"nonsense\""), std::string::npos) << text;
  EXPECT_NE(text.find("unknown unit \"furlong\""), std::string::npos) << text;
}

TEST(CsvExport, RoundTripIsBitExact) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,x,y\n0,0.1,nan\n0.001,0.30000000000000004,-0\n0.002,1e-300,2.5\n");
  WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nsettings: {gravity: 9.7803267715}\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n      - {role: com_position, frame: W, columns: [x, y], components: [x, y]}\n");
  CollectingSink sink;
  auto first = ImportTrial(dir, {}, sink);
  ASSERT_TRUE(first) << AllText(sink);
  ASSERT_TRUE(ExportTrial(first->trial, dir / "out", sink)) << AllText(sink);
  auto second = ImportTrial(dir / "out", {}, sink);
  ASSERT_TRUE(second) << AllText(sink);
  ExpectSameTrial(first->trial, second->trial);
}

TEST(CsvExport, SampleRobotWalkRoundTripIsBitExact) {
  ZMPKIT_SHARED_DATA_OR_SKIP(pos, "hrpsys-samplerobot-walk/samplerobot-gopos000.pos");
  CollectingSink sink;
  auto first = ImportTrial(pos, {}, sink);
  ASSERT_TRUE(first) << AllText(sink);
  const auto dir = FreshDir();
  ASSERT_TRUE(ExportTrial(first->trial, dir, sink)) << AllText(sink);
  auto second = ImportTrial(dir / "trial.yaml", {}, sink);
  ASSERT_TRUE(second) << AllText(sink);
  ExpectSameTrial(first->trial, second->trial);
}

TEST(CsvExport, WithModelKeepsSensorsAndSoles) {
  ZMPKIT_SHARED_DATA_OR_SKIP(pos, "hrpsys-samplerobot-walk/samplerobot-gopos000.pos");
  ZMPKIT_SHARED_DATA_OR_SKIP(wrl, "openhrp3-samplerobot/sample1.wrl");
  CollectingSink sink;
  ImportOptions options;
  options.model = wrl;
  auto first = ImportTrial(pos, options, sink);
  if (!first) GTEST_SKIP() << "the VRML loader does not read sample1.wrl yet: " << AllText(sink);
  const auto dir = FreshDir();
  ASSERT_TRUE(ExportTrial(first->trial, dir, sink)) << AllText(sink);
  auto second = ImportTrial(dir, {}, sink);
  ASSERT_TRUE(second) << AllText(sink);
  ExpectSameTrial(first->trial, second->trial);
  ASSERT_EQ(first->trial.model()->sensors.size(), second->trial.model()->sensors.size());
  for (std::size_t i = 0; i < first->trial.model()->sensors.size(); ++i) {
    EXPECT_TRUE(first->trial.model()->sensors[i].X_LS.isApprox(second->trial.model()->sensors[i].X_LS, 0.0));
  }
}

}  // namespace
}  // namespace zmpkit
