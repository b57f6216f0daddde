// The logged-derivative roles in a manifest (--derivatives): components by name in any column order,
// units converted, frames checked at their line.
#include <cmath>

#include <gtest/gtest.h>

#include "io/io_test_util.h"
#include "zmpkit/core/units.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

using testing::AllText;
using testing::FreshDir;
using testing::WriteFile;

TEST(ManifestDerivatives, NewRolesReadByComponentNameInAnyOrder) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv",
            "t,wz,wx,wy,vy,vz,vx,gz,gy,gx,ax,az,ay,alz,aly,alx,lx,ly,lz\n"
            "0,3,1,2,20,30,10,0.3,0.2,0.1,1,3,2,9,8,7,4,5,6\n"
            "0.01,3,1,2,20,30,10,0.3,0.2,0.1,1,3,2,9,8,7,4,5,6\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\n"
            "files:\n"
            "  - path: a.csv\n"
            "    time: t\n"
            "    channels:\n"
            "      - {role: base_angular_velocity, frame: B, columns: [wz, wx, wy], unit: deg/s}\n"
            "      - {role: base_linear_velocity, frame: W, columns: [vy, vz, vx], unit: mm/s}\n"
            "      - {role: imu_angular_velocity, qualifier: imu, columns: [gz, gy, gx]}\n"
            "      - {role: imu_linear_acceleration, qualifier: imu, columns: [ax, az, ay], unit: g0}\n"
            "      - {role: base_angular_acceleration, frame: W, columns: [alz, aly, alx], components: [z, y, x],"
            " unit: rad/s2}\n"
            "      - {role: base_linear_acceleration, columns: [lx, ly, lz], components: [ax, ay, az]}\n");
  CollectingSink sink;
  const std::optional<ImportedTrial> imported = ImportTrial(dir, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const Trial& trial = imported->trial;
  const auto expect = [&](Role role, const std::string& qualifier, Eigen::Vector3d xyz) {
    const Channel* c = trial.Find(role, qualifier);
    ASSERT_NE(c, nullptr) << ToString(role);
    ASSERT_EQ(c->series.components(), 3u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(c->series.value(i, 1), xyz(static_cast<Eigen::Index>(i)), 1e-12) << ToString(role) << " " << i;
  };
  expect(Role::kBaseAngularVelocity, "", Eigen::Vector3d(1, 2, 3) * kPi / 180);
  expect(Role::kBaseLinearVelocity, "", Eigen::Vector3d(0.01, 0.02, 0.03));
  expect(Role::kImuAngularVelocity, "imu", Eigen::Vector3d(0.1, 0.2, 0.3));
  expect(Role::kImuLinearAcceleration, "imu", Eigen::Vector3d(1, 2, 3) * kStandardGravity);
  expect(Role::kBaseAngularAcceleration, "", Eigen::Vector3d(7, 8, 9));
  expect(Role::kBaseLinearAcceleration, "", Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(trial.Find(Role::kBaseAngularVelocity)->frame, "B");
}

TEST(ManifestDerivatives, AWrongFrameIsAnErrorAtItsLine) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,x,y,z\n0,1,2,3\n0.01,1,2,3\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\n"
            "files:\n"
            "  - path: a.csv\n"
            "    time: t\n"
            "    channels:\n"
            "      - {role: base_linear_velocity, frame: B, columns: [x, y, z]}\n"
            "      - role: base_angular_velocity\n"
            "        frame: lfsensor\n"
            "        columns: [x, y, z]\n"
            "      - {role: imu_angular_velocity, qualifier: imu, frame: W, columns: [x, y, z]}\n"
            "      - {role: joint_accelerations, frame: W, columns: [x]}\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  const std::string text = AllText(sink);
  for (const char* expected : {"trial.yaml:6:", "frame \"B\" for base_linear_velocity: zmpkit reads it in world only",
                               "trial.yaml:8:16: error: frame \"lfsensor\" for base_angular_velocity: expected W (world) or B",
                               "trial.yaml:10:", "frame \"W\" for imu_angular_velocity: an IMU's readings are in its own frame",
                               "trial.yaml:11:", "joint_accelerations take no 'frame'"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  }
}

TEST(ManifestDerivatives, AComponentThatIsNoAxisIsAnError) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,a,b,q\n0,1,2,3\n0.01,1,2,3\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n"
            "      - {role: base_linear_velocity, columns: [a, b, q], components: [vx, vy, speed]}\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  EXPECT_NE(AllText(sink).find("component \"speed\" of base_linear_velocity is none of x, y, z"), std::string::npos)
      << AllText(sink);
}

}  // namespace
}  // namespace zmpkit
