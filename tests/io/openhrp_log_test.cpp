// OpenHRP-era `.log` with a `%` header, and the GrxUI CSV export.

#include <gtest/gtest.h>

#include "io/io_test_util.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

using testing::AllText;
using testing::FreshDir;
using testing::WriteFile;

TEST(OpenHrpLog, PercentHeaderLabelsAt200Hz) {
  const auto path = WriteFile(FreshDir() / "walk.log",
                              "% JA0 JA1 FX0 FY0 FZ0 MX0 MY0 MZ0 zmpX zmpY zmpZ waistX waistY waistZ waistR waistP waistY\n"
                              "0.1 0.2 0 0 300 1 2 3 0.01 0.02 -0.7 0 0 0.7 0 0 0\n"
                              "0.1 0.2 0 0 310 1 2 3 0.02 0.03 -0.7 0 0 0.7 0 0 0\n");
  CollectingSink sink;
  auto imported = ImportTrial(path, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->report.format, "openhrp_log");
  const Trial& trial = imported->trial;
  ASSERT_EQ(trial.size(), 2u);
  EXPECT_EQ(trial.time().t[1], 1.0 / 200);
  EXPECT_EQ(trial.Find(Role::kFootForce, "fsensor0")->series.value(2, 1), 310);
  const Channel* zmp = trial.Find(Role::kPlannedZmp);
  ASSERT_TRUE(zmp);
  EXPECT_NEAR(zmp->series.value(2, 0), 0.0, 1e-12);
  EXPECT_EQ(trial.Find(Role::kJointPositions)->series.components(), 2u);
  EXPECT_EQ(trial.Find(Role::kBasePosition)->series.components(), 3u);
  EXPECT_EQ(trial.Find(Role::kBaseRpy)->series.component_names(), (std::vector<std::string>{"roll", "pitch", "yaw"}));
}

// Found by fuzz_openhrp_log: an index too long for size_t threw std::out_of_range out of the importer.
TEST(OpenHrpLog, SensorIndexTooLongForAnIntegerNamesItsOwnSensor) {
  const std::string index = "123456789012345678901234567890";
  const auto path = WriteFile(FreshDir() / "walk.log", "% FX" + index + " FY" + index + " FZ" + index + "\n0 0 300\n0 0 310\n");
  CollectingSink sink;
  auto imported = ImportTrial(path, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const Channel* force = imported->trial.Find(Role::kFootForce, "fsensor" + index);
  ASSERT_TRUE(force) << AllText(sink);
  EXPECT_EQ(force->series.value(2, 1), 310);  // (component, sample)
}

TEST(GrxuiCsv, HeaderLinesNamesRowAxisAngleRoot) {
  const auto path = WriteFile(FreshDir() / "robot.csv",
                              "Software Version, 0.3.1.0\nHeader Size[byte], 200\nSimulation Total Time[s], 1.0\n"
                              "Simulation Start Time[s], 0.0\nSimulation End Time[s], 1.0\nTime Step[s], 0.001\n"
                              "Integration Method, 0\nRecord Size[byte], 100\n"
                              "time,WAIST.translation[0],WAIST.translation[1],WAIST.translation[2],WAIST.rotation[0],"
                              "WAIST.rotation[1],WAIST.rotation[2],WAIST.rotation[3],RLEG_HIP_R.angle,RLEG_HIP_R.jointTorque,"
                              "rfsensor.force[0],rfsensor.force[1],rfsensor.force[2],rfsensor.torque[0],rfsensor.torque[1],rfsensor.torque[2]\n"
                              "0.000,0,0,0.7,0,0,1,1.5707963267948966,0.1,5,0,0,300,1,2,3\n"
                              "0.001,0,0,0.7,0,0,1,1.5707963267948966,0.2,5,0,0,310,1,2,3\n");
  CollectingSink sink;
  auto imported = ImportTrial(path, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->report.format, "grxui_csv");
  const Trial& trial = imported->trial;
  EXPECT_NEAR(trial.Find(Role::kBaseRpy)->series.value(2, 0), kPi / 2, 1e-12);
  EXPECT_EQ(trial.Find(Role::kJointPositions)->series.component_names()[0], "RLEG_HIP_R");
  EXPECT_EQ(trial.Find(Role::kFootForce, "rfsensor")->series.value(2, 1), 310);
  EXPECT_EQ(trial.Find(Role::kFootMoment, "rfsensor")->series.value(2, 1), 3);
}

}  // namespace
}  // namespace zmpkit
