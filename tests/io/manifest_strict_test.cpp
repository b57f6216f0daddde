// Strict manifests (issue #18): unknown keys at their line and column with the nearest valid key,
// components mapped by name, wrench pairs, frames, column selections, fixed joints; the sample
// trials and zmpkit's own export read under the strict rules.

#include <cmath>

#include <gtest/gtest.h>

#include "io/io_test_util.h"
#include "io/manifest.h"
#include "io/manifest_keys.h"
#include "support/test_paths.h"
#include "zmpkit/io/export.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {
namespace {

using testing::AllText;
using testing::FreshDir;
using testing::WriteFile;

std::string Robot() { return testing::Samples("robot/zmpbot.wrl").string(); }

TEST(ManifestKeys, EditDistanceCountsTranspositionsOnce) {
  EXPECT_EQ(io::EditDistance("rpy_units", "rpy_unit"), 1u);
  EXPECT_EQ(io::EditDistance("rpy_uint", "rpy_unit"), 1u);  // a transposition
  EXPECT_EQ(io::EditDistance("", "abc"), 3u);
  EXPECT_EQ(io::EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(io::NearestKey("rpy_units", io::kSensorKeys), "rpy_unit");
  EXPECT_EQ(io::NearestKey("transltion", io::kSensorKeys), "translation");
  EXPECT_EQ(io::NearestKey("colour", io::kSensorKeys), "");  // nothing near: no guess
}

TEST(ManifestStrict, UnknownKeyIsAnErrorAtItsLineAndColumnNamingTheNearest) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,x,y,z\n0,1,2,3\n0.01,1,2,3\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\n"
            "sensors:\n"
            "  - name: lfsensor\n"
            "    link: LLEG_ANKLE_R\n"
            "    rpy: [0, 0, 90]\n"
            "    rpy_units: deg\n"
            "files:\n"
            "  - path: a.csv\n"
            "    time: t\n"
            "    channels:\n"
            "      - {role: base_position, columns: [x, y, z], unit: m}\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  const std::string text = AllText(sink);
  EXPECT_NE(text.find("trial.yaml:6:5: error: unknown key \"rpy_units\" in a sensor (did you mean \"rpy_unit\"?)"),
            std::string::npos) << text;
}

TEST(ManifestStrict, UnknownKeysAtEveryLevel) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,x,y,z\n0,1,2,3\n0.01,1,2,3\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\n"
            "nmae: x\n"
            "settings: {gravty: 9.8}\n"
            "files:\n"
            "  - path: a.csv\n"
            "    hedaer: true\n"
            "    time: {column: t, unti: s}\n"
            "    channels:\n"
            "      - {role: base_position, columns: [x, y, z], units: m}\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  const std::string text = AllText(sink);
  for (const char* expected : {"trial.yaml:2:1: error: unknown key \"nmae\" in the manifest (did you mean \"name\"?)",
                               "trial.yaml:3:12: error: unknown key \"gravty\" in 'settings' (did you mean \"gravity\"?)",
                               "trial.yaml:6:5: error: unknown key \"hedaer\" in a file entry (did you mean \"header\"?)",
                               "unknown key \"unti\" in 'time' (did you mean \"unit\"?)",
                               "unknown key \"units\" in a channel (did you mean \"unit\"?)"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  }
}

TEST(ManifestStrict, RpyUnitOtherThanRadOrDegIsAnError) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,x\n0,1\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\nsensors:\n  - {name: s, link: L, rpy: [0, 0, 1], rpy_unit: grad}\n"
            "files:\n  - path: a.csv\n    time: t\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  EXPECT_NE(AllText(sink).find("rpy_unit \"grad\", expected rad or deg"), std::string::npos) << AllText(sink);
}

// The same log written with its columns in two orders gives the same trial, bit for bit.
std::optional<ImportedTrial> ReadOrdered(const std::string& rpy_header, const std::string& rpy_rows0,
                                         const std::string& rpy_rows1, const std::string& quat_header,
                                         const std::string& quat_row, const std::string& force_header,
                                         const std::string& force_row, CollectingSink& sink) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t," + rpy_header + "," + quat_header + "," + force_header + "\n0," + rpy_rows0 + "," +
                               quat_row + "," + force_row + "\n0.01," + rpy_rows1 + "," + quat_row + "," + force_row + "\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n"
            "      - {role: base_rpy, columns: {match: \"r?\"}}\n"
            "      - {role: base_quaternion, columns: {regex: \"q[wxyz]\"}}\n"
            "      - {role: foot_force, qualifier: s, columns: {match: \"f?\"}}\n"
            "      - {role: foot_moment, qualifier: s, columns: {match: \"m?\"}}\n");
  return ImportTrial(dir, {}, sink);
}

TEST(ManifestStrict, VectorComponentsMapByNameInAnyOrder) {
  CollectingSink sink_a, sink_b;
  const auto a = ReadOrdered("rx,ry,rz", "0.1,0.2,0.3", "0.4,0.5,0.6", "qw,qx,qy,qz", "1,0,0,0", "fx,fy,fz,mx,my,mz",
                             "1,2,3,4,5,6", sink_a);
  const auto b = ReadOrdered("rz,ry,rx", "0.3,0.2,0.1", "0.6,0.5,0.4", "qx,qy,qz,qw", "0,0,0,1", "mz,fz,my,fy,mx,fx",
                             "6,3,5,2,4,1", sink_b);
  ASSERT_TRUE(a) << AllText(sink_a);
  ASSERT_TRUE(b) << AllText(sink_b);
  for (const Role role : {Role::kBaseRpy, Role::kBaseQuaternion}) {
    const Channel* x = a->trial.Find(role);
    const Channel* y = b->trial.Find(role);
    ASSERT_TRUE(x && y);
    EXPECT_EQ(x->series.component_names(), y->series.component_names());
    EXPECT_EQ(x->series.values(), y->series.values()) << ToString(role);
  }
  EXPECT_EQ(a->trial.Find(Role::kBaseRpy)->series.component_names(), (std::vector<std::string>{"roll", "pitch", "yaw"}));
  EXPECT_EQ(b->trial.Find(Role::kBaseRpy)->series.value(0, 1), 0.4);  // roll from the column rx
  EXPECT_EQ(b->trial.Find(Role::kBaseQuaternion)->series.value(0, 0), 1.0);  // w first
  for (const Role role : {Role::kFootForce, Role::kFootMoment}) {
    EXPECT_EQ(a->trial.Find(role, "s")->series.values(), b->trial.Find(role, "s")->series.values()) << ToString(role);
  }
  EXPECT_EQ(b->trial.Find(Role::kFootMoment, "s")->series.value(2, 0), 6.0);
}

TEST(ManifestStrict, ExplicitComponentsThatNameNoAxisAreAnError) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,a,b,c\n0,1,2,3\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n"
            "      - {role: base_rpy, columns: [a, b, c], components: [roll, roll, yaw]}\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  EXPECT_NE(AllText(sink).find("trial.yaml:6: error: components \"roll\" and \"roll\" of base_rpy both name roll"),
            std::string::npos) << AllText(sink);
}

TEST(ManifestStrict, UnnamedComponentsAreTakenInOrderWithAWarning) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,a,b,c\n0,1,2,3\n");
  WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n"
                                "      - {role: base_rpy, columns: [a, b, c]}\n");
  CollectingSink sink;
  const auto imported = ImportTrial(dir, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_NE(AllText(sink).find("warning: base_rpy: the column names (a, b, c) do not say which is which"),
            std::string::npos) << AllText(sink);
  EXPECT_EQ(imported->trial.Find(Role::kBaseRpy)->series.value(2, 0), 3.0);
}

TEST(ManifestStrict, ForceWithoutMomentIsAnError) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,fx,fy,fz,mx,my,mz\n0,1,2,3,4,5,6\n");
  WriteFile(dir / "trial.yaml",
            "zmpkit_trial: 1\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n"
            "      - {role: foot_force, qualifier: lf, columns: [fx, fy, fz]}\n"
            "      - {role: foot_moment, qualifier: rf, columns: [mx, my, mz]}\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  const std::string text = AllText(sink);
  EXPECT_NE(text.find("trial.yaml:6: error: foot_force of sensor \"lf\" without its foot_moment"), std::string::npos) << text;
  EXPECT_NE(text.find("trial.yaml:7: error: foot_moment of sensor \"rf\" without its foot_force"), std::string::npos) << text;
}

TEST(ManifestStrict, FramesAreCheckedForTheirRole) {
  struct Case {
    std::string channel;
    std::string error;  // empty: accepted
  };
  const std::vector<Case> cases = {
      {"{role: base_position, frame: W, columns: [x, y, z]}", ""},
      {"{role: base_position, frame: B, columns: [x, y, z]}", "frame \"B\" for base_position: zmpkit reads it in world only"},
      {"{role: joint_positions, frame: W, columns: [x]}", "joint_positions take no 'frame'"},
      {"{role: other, qualifier: o, frame: B, columns: [x]}", ""},
      {"{role: foot_force, qualifier: s, frame: wrist, columns: [x, y, z]}\n      - {role: foot_moment, qualifier: s, columns: [a, b, c]}",
       "wrench frame \"wrist\" of s, expected sensor"},
      {"{role: foot_force, qualifier: s, frame: world_at_sensor, columns: [x, y, z]}\n      - {role: foot_moment, qualifier: s, frame: world_at_sensor, columns: [a, b, c]}",
       ""},
  };
  for (const Case& c : cases) {
    const auto dir = FreshDir();
    WriteFile(dir / "a.csv", "t,x,y,z,a,b,c\n0,1,2,3,4,5,6\n");
    WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n      - " + c.channel + "\n");
    CollectingSink sink;
    const bool read = ImportTrial(dir, {}, sink).has_value();
    if (c.error.empty()) {
      EXPECT_TRUE(read) << c.channel << "\n" << AllText(sink);
    } else {
      EXPECT_FALSE(read) << c.channel;
      EXPECT_NE(AllText(sink).find(c.error), std::string::npos) << c.channel << "\n" << AllText(sink);
    }
  }
}

TEST(ManifestStrict, ColumnsByGlobRegexAndRange) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,leg_l_hip_joint,leg_l_knee_joint,arm_joint,leg_r_hip_joint\n0,1,2,3,4\n");
  const auto read = [&](const std::string& columns, CollectingSink& sink) {
    WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n"
                                  "      - {role: joint_positions, columns: " + columns + "}\n");
    return ImportTrial(dir, {}, sink);
  };
  const std::vector<std::string> legs = {"leg_l_hip_joint", "leg_l_knee_joint", "leg_r_hip_joint"};
  for (const std::string& columns : {std::string("{match: \"leg_*_joint\"}"), std::string("{regex: \"leg_[lr]_.*\"}")}) {
    CollectingSink sink;
    const auto imported = read(columns, sink);
    ASSERT_TRUE(imported) << columns << AllText(sink);
    EXPECT_EQ(imported->trial.Find(Role::kJointPositions)->series.component_names(), legs) << columns;
    EXPECT_EQ(imported->trial.Find(Role::kJointPositions)->series.value(2, 0), 4.0);
  }
  for (const std::string& columns : {std::string("2-4"), std::string("{range: 2-4}")}) {
    CollectingSink sink;
    const auto imported = read(columns, sink);
    ASSERT_TRUE(imported) << columns << AllText(sink);
    EXPECT_EQ(imported->trial.Find(Role::kJointPositions)->series.component_names(),
              (std::vector<std::string>{"leg_l_hip_joint", "leg_l_knee_joint", "arm_joint"}));
  }
  const std::vector<std::pair<std::string, std::string>> errors = {
      {"{match: \"knee*\"}", "match \"knee*\" selects no column of"},
      {"{regex: \"(\"}", "regex \"(\" is not a regular expression"},
      {"3-9", "column range 3-9 of"},
      {"4-2", "column range \"4-2\", expected first-last"},
      {"{match: \"a\", regex: \"b\"}", "a column selection is one of"},
      {"1-2", "column 1 of"},  // the time column, selected twice
  };
  for (const auto& [columns, error] : errors) {
    CollectingSink sink;
    EXPECT_FALSE(read(columns, sink)) << columns;
    EXPECT_NE(AllText(sink).find(error), std::string::npos) << columns << "\n" << AllText(sink);
  }
}

TEST(ManifestStrict, SampleTrialsAndTheirExportsReadStrictly) {
  for (const char* name : {"sway", "walk4-open", "walk4-stabilized", "walk8-push"}) {
    CollectingSink sink;
    const auto imported = ImportTrial(testing::Samples(std::string("trials/") + name), {}, sink);
    ASSERT_TRUE(imported) << name << "\n" << AllText(sink);
    EXPECT_EQ(sink.error_count(), 0u) << AllText(sink);
    const auto out = FreshDir();
    ASSERT_TRUE(ExportTrial(imported->trial, out, sink)) << AllText(sink);
    CollectingSink again;
    EXPECT_TRUE(io::ReadManifest(out / "trial.yaml", again)) << name << "\n" << AllText(again);
    EXPECT_TRUE(ImportTrial(out, {}, again)) << name << "\n" << AllText(again);
  }
}

// zmpbot's joints, all but the two ankle rolls of the left leg.
std::string JointColumns() {
  return "LLEG_HIP_Y,LLEG_HIP_R,LLEG_HIP_P,LLEG_KNEE_P,LLEG_ANKLE_P,RLEG_HIP_Y,RLEG_HIP_R,RLEG_HIP_P,RLEG_KNEE_P,"
         "RLEG_ANKLE_P,RLEG_ANKLE_R,HEAD_LAMP";
}

TEST(ManifestStrict, MissingJointsAreListedAndHeldOnlyWhenAsked) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t," + JointColumns() + "\n0,0,0,0,0,0,0,0,0,0,0,0,7\n0.01,0,0,0,0,0,0,0,0,0,0,0,7\n");
  const auto manifest = [&](const std::string& extra) {
    WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nrobot: " + Robot() + "\n" + extra +
                                      "settings: {fixed_base: true}\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n"
                                      "      - {role: joint_positions, columns: {regex: \"[LR]LEG_.*|HEAD_LAMP\"}}\n");
  };
  manifest("");
  {
    CollectingSink sink;
    const auto imported = ImportTrial(dir, {}, sink);
    ASSERT_TRUE(imported) << AllText(sink);
    EXPECT_EQ(imported->report.missing_joints, (std::vector<std::string>{"LLEG_ANKLE_R"}));
    EXPECT_EQ(imported->report.unmatched_joints, (std::vector<std::string>{"HEAD_LAMP"}));
    EXPECT_TRUE(imported->report.held_joints.empty());
    EXPECT_NE(AllText(sink).find("1 logged joint position match no joint of the model 'zmpbot' (not used): HEAD_LAMP"),
              std::string::npos) << AllText(sink);
    EXPECT_NE(DescribeReport(imported->report).find("model joints not in the log (1): LLEG_ANKLE_R"), std::string::npos);
  }
  {
    CollectingSink sink;
    ImportOptions options;
    options.missing_joints = ImportOptions::MissingJoints::kZero;
    const auto imported = ImportTrial(dir, options, sink);
    ASSERT_TRUE(imported) << AllText(sink);
    EXPECT_NE(AllText(sink).find("warning: 1 of the model's joints are not in the log and are held fixed: LLEG_ANKLE_R = 0"),
              std::string::npos) << AllText(sink);
    const Series& q = imported->trial.Find(Role::kJointPositions)->series;
    ASSERT_EQ(q.component_names().back(), "LLEG_ANKLE_R");
    EXPECT_EQ(q.value(q.components() - 1, 1), 0.0);
  }
  manifest("fixed_joints: {LLEG_ANKLE_R: 0.25, NO_SUCH_JOINT: 1}\n");
  {
    CollectingSink sink;
    const auto imported = ImportTrial(dir, {}, sink);
    ASSERT_TRUE(imported) << AllText(sink);
    EXPECT_EQ(imported->report.held_joints, (std::vector<std::string>{"LLEG_ANKLE_R = 0.25"}));
    const Series& q = imported->trial.Find(Role::kJointPositions)->series;
    EXPECT_EQ(q.value(q.components() - 1, 0), 0.25);
    EXPECT_NE(AllText(sink).find("fixed_joints names \"NO_SUCH_JOINT\", which the model 'zmpbot' does not have"),
              std::string::npos) << AllText(sink);
  }
}

TEST(ManifestStrict, SideMustBeLeftOrRight) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,x\n0,1\n");
  WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nsensors:\n  - {name: s, link: L, side: port}\nfiles:\n  - path: a.csv\n    time: t\n");
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial(dir, {}, sink));
  EXPECT_NE(AllText(sink).find("trial.yaml:3:30: error: side \"port\", expected left or right"), std::string::npos)
      << AllText(sink);
}

TEST(ManifestStrict, ASideReachesTheModelAndSurvivesExport) {
  const auto dir = FreshDir();
  WriteFile(dir / "a.csv", "t,x\n0,1\n0.01,1\n");
  WriteFile(dir / "trial.yaml", "zmpkit_trial: 1\nrobot: " + Robot() +
                                    "\nsensors:\n  - {name: lfsensor, link: LLEG_ANKLE_R, translation: [0, 0, -0.06], side: right}\n"
                                    "soles:\n  - {name: left, link: LLEG_ANKLE_R, side: left}\n"
                                    "settings: {fixed_base: true}\nfiles:\n  - path: a.csv\n    time: t\n    channels:\n"
                                    "      - {role: other, qualifier: x, columns: [x]}\n");
  CollectingSink sink;
  const auto imported = ImportTrial(dir, ImportOptions{}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const Sensor* sensor = imported->trial.model()->FindSensor("lfsensor");
  ASSERT_NE(sensor, nullptr);
  EXPECT_EQ(sensor->side, "right");
  EXPECT_EQ(sensor->side_origin, "manifest trial.yaml:4");
  const auto out = FreshDir() / "export";
  ASSERT_TRUE(ExportTrial(imported->trial, out, sink)) << AllText(sink);
  const auto again = ImportTrial(out, ImportOptions{}, sink);
  ASSERT_TRUE(again) << AllText(sink);
  EXPECT_EQ(again->trial.model()->FindSensor("lfsensor")->side, "right");
  EXPECT_EQ(again->trial.model()->soles[0].side, "left");
}

}  // namespace
}  // namespace zmpkit
