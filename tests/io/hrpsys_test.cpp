// hrpsys SequencePlayer files and DataLogger logs: inline data with known poses, and the real
// SampleRobot walk from ../shared/data.

#include <cmath>

#include <gtest/gtest.h>

#include "io/io_test_util.h"
#include "support/test_paths.h"
#include "zmpkit/core/units.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {
namespace {

using testing::AllText;
using testing::FreshDir;
using testing::WriteFile;

TEST(HrpsysSeqplay, ZmpGoesFromTheWaistFrameToWorld) {
  const auto dir = FreshDir();
  // Base at (1, 2, 0.7), yawed by 90 degrees: a base-frame ZMP (0.1, 0, -0.7) is (1, 2.1, 0) in world.
  WriteFile(dir / "w.pos", "0.0 0.1 0.2 \n0.002 0.1 0.2 \n");
  WriteFile(dir / "w.waist", "0.0 1 2 0.7 0 0 1.5707963267948966 \n0.002 1 2 0.7 0 0 1.5707963267948966 \n");
  WriteFile(dir / "w.zmp", "0.0 0.1 0 -0.7 \n0.002 0.1 0 -0.7 \n");
  CollectingSink sink;
  auto imported = ImportTrial(dir / "w", {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const Trial& trial = imported->trial;
  EXPECT_EQ(imported->report.format, "hrpsys_seqplay");
  const Channel* zmp = trial.Find(Role::kPlannedZmp);
  ASSERT_TRUE(zmp);
  EXPECT_EQ(zmp->frame, "W");
  EXPECT_NEAR(zmp->series.value(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(zmp->series.value(1, 1), 2.1, 1e-12);
  EXPECT_NEAR(zmp->series.value(2, 1), 0.0, 1e-12);
  ASSERT_TRUE(trial.Find(Role::kJointPositions));
  EXPECT_EQ(trial.Find(Role::kJointPositions)->series.component_names(), (std::vector<std::string>{"q0", "q1"}));
  EXPECT_EQ(trial.time().stamp_ns[1], 2'000'000);
}

TEST(HrpsysSeqplay, SampleRobotWalkZmpOnTheFloorAndOnTheSupportSide) {
  ZMPKIT_SHARED_DATA_OR_SKIP(pos, "hrpsys-samplerobot-walk/samplerobot-gopos000.pos");
  ZMPKIT_SHARED_DATA_OR_SKIP(wrl, "openhrp3-samplerobot/sample1.wrl");
  CollectingSink sink;
  ImportOptions options;
  options.model = wrl;
  auto imported = ImportTrial(pos, options, sink);
  if (!imported) {  // the VRML loader may not read sample1.wrl yet: the ZMP checks need no model
    ADD_FAILURE() << "with the model: " << AllText(sink);
    sink.Clear();
    imported = ImportTrial(pos, {}, sink);
  }
  ASSERT_TRUE(imported) << AllText(sink);
  const Trial& trial = imported->trial;
  EXPECT_EQ(trial.size(), 1999u);
  EXPECT_EQ(sink.error_count(), 0u) << AllText(sink);
  const Channel* zmp = trial.Find(Role::kPlannedZmp);
  ASSERT_TRUE(zmp);
  const std::string left = trial.model() ? "lfsensor" : "contact0";
  const std::string right = trial.model() ? "rfsensor" : "contact1";
  const Channel* contact_l = trial.Find(Role::kPlannedContact, left);
  const Channel* contact_r = trial.Find(Role::kPlannedContact, right);
  ASSERT_TRUE(contact_l && contact_r);
  if (trial.model()) {
    const Channel* q = trial.Find(Role::kJointPositions);
    ASSERT_EQ(q->series.components(), 29u);
    EXPECT_EQ(q->series.component_names()[0], trial.model()->CoordinateNames()[0]);
  }
  double max_z = 0;
  int left_only = 0, right_only = 0;
  for (std::size_t k = 0; k < trial.size(); ++k) {
    ASSERT_TRUE(zmp->series.sample_valid(k)) << k;
    max_z = std::max(max_z, std::abs(zmp->series.value(2, k)));
    const bool l = contact_l->series.value(0, k) > 0.5, r = contact_r->series.value(0, k) > 0.5;
    const double y = zmp->series.value(1, k);
    if (l && !r) {
      ++left_only;
      EXPECT_NEAR(y, 0.09, 0.02) << "t = " << trial.time().t[k];
    }
    if (r && !l) {
      ++right_only;
      EXPECT_NEAR(y, -0.09, 0.02) << "t = " << trial.time().t[k];
    }
  }
  EXPECT_LT(max_z, 0.2e-3);
  EXPECT_GT(left_only, 100);
  EXPECT_GT(right_only, 100);
  ASSERT_EQ(imported->report.files.size(), 4u);
  for (const FileReport& f : imported->report.files) {
    EXPECT_EQ(f.rows_kept, 1999u) << f.path;
    EXPECT_NEAR(f.rate_hz, 500, 1e-6) << f.path;
    EXPECT_TRUE(f.gaps.empty()) << f.path;
  }
}

// A DataLogger log: ports with their own row counts and start times, an instance name with
// parentheses, base-relative ZMP, an unknown port.
TEST(HrpsysDataLogger, AlignsPortsByStampAndConvertsZmp) {
  const auto dir = FreshDir();
  WriteFile(dir / "log.SampleRobot(Robot)0_q", "1.000000 0.1 0.2 \n1.005000 0.1 0.2 \n1.010000 0.1 0.2 \n1.015000 0.3 0.4 \n");
  WriteFile(dir / "log.SampleRobot(Robot)0_rfsensor", "1.005000 0 0 100 1 2 3 \n1.010000 0 0 200 1 2 3 \n");
  WriteFile(dir / "log.sh_basePosOut", "0.995000 0 0 0.7 \n1.005000 0 0 0.7 \n1.015000 0 0 0.7 \n");
  WriteFile(dir / "log.sh_baseRpyOut", "0.995000 0 0 0 \n1.015000 0 0 0 \n");
  WriteFile(dir / "log.sh_zmpOut", "1.000000 0.01 0.02 -0.7 \n1.010000 0.03 0.04 -0.7 \n");
  WriteFile(dir / "log.abc_contactStates", "1.000000 1 0 \n1.010000 0 1 \n");
  WriteFile(dir / "log.kf_rpy", "1.000000 0 0 0 \n");
  CollectingSink sink;
  auto imported = ImportTrial(dir / "log.SampleRobot(Robot)0_q", {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->report.format, "hrpsys_datalogger");
  const Trial& trial = imported->trial;
  ASSERT_EQ(trial.size(), 4u);  // the joint-angle port leads
  const Channel* force = trial.Find(Role::kFootForce, "rfsensor");
  ASSERT_TRUE(force);
  EXPECT_FALSE(force->series.valid(2, 0));  // before the sensor's first stamp: missing, not zero
  EXPECT_EQ(force->series.value(2, 1), 100);
  EXPECT_EQ(force->series.value(2, 2), 200);
  const Channel* zmp = trial.Find(Role::kPlannedZmp);
  ASSERT_TRUE(zmp);
  EXPECT_NEAR(zmp->series.value(0, 1), 0.02, 1e-12);  // linear between the two zmp stamps
  EXPECT_NEAR(zmp->series.value(2, 1), 0.0, 1e-12);   // base z 0.7 + (-0.7)
  const Channel* contact = trial.Find(Role::kPlannedContact, "ee0");
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->series.value(0, 1), 1);  // held, not interpolated
  bool listed = false;
  for (const std::string& u : imported->report.unknown) listed = listed || u.find("kf_rpy") != std::string::npos;
  EXPECT_TRUE(listed);
  bool hold = false;
  for (const Resampling& r : imported->report.resamplings) hold = hold || (r.channel == "planned_contact:ee0" && r.method == "hold");
  EXPECT_TRUE(hold);
}

TEST(HrpsysDataLogger, PortMapOverridesAndIgnores) {
  const auto dir = FreshDir();
  WriteFile(dir / "log.RobotHardware0_q", "0.000000 0.1 \n0.005000 0.1 \n");
  WriteFile(dir / "log.st_zmp", "0.000000 0 0 0 \n0.005000 0 0 0 \n");
  WriteFile(dir / "log.sh_qOut", "0.000000 0.2 \n0.005000 0.2 \n");
  CollectingSink sink;
  ImportOptions options;
  options.port_roles = {{"st_zmp", "ignore"}, {"sh_qOut", "joint_velocities"}};
  auto imported = ImportTrial(dir, options, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_TRUE(imported->trial.Find(Role::kJointVelocities));
  EXPECT_FALSE(imported->trial.Find(Role::kOther, "zmp_B:st_zmp"));
}

}  // namespace
}  // namespace zmpkit
