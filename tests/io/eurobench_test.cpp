// The Eurobench humanoid layout: the real REEM-C trials of ../shared/data/eurobench-reemc imported
// and analysed with default settings against numbers computed without zmpkit
// (tests/io/eurobench_reference.py -> tests/data/io/eurobench/reference_<trial>.json); the base's
// Euler rates against finite differences of the rotation; gait events; broken inputs.

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/eurobench/euler_rates.h"
#include "io/eurobench/gait_events.h"
#include "io/io_test_util.h"
#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using testing::AllText;
using testing::FreshDir;
using testing::WriteFile;

nlohmann::json Reference(const std::string& trial) {
  std::ifstream in(testing::TestData("io/eurobench/reference_" + trial + ".json"));
  return nlohmann::json::parse(in);
}

// Within 1 % of the reference, the scale of a position being the sole's length (0.21 m): 2.1 mm.
constexpr double kSoleLength = 0.21;
double Tolerance(double reference, double scale) { return 0.01 * std::max(std::abs(reference), scale); }

bool HasNote(const ImportReport& report, const std::string& needle) {
  for (const std::string& note : report.notes) {
    if (note.find(needle) != std::string::npos) return true;
  }
  return false;
}

TEST(EurobenchImport, RealTrial16_1) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "eurobench-reemc/16_1");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(folder, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const ImportReport& report = imported->report;
  EXPECT_EQ(report.format, "eurobench");
  ASSERT_EQ(report.files.size(), 6u);  // pos, vel, acc, trq, ftl, ftr
  EXPECT_EQ(report.files[0].rows_kept, 1009u);
  EXPECT_EQ(report.time_base.method, "resampled");
  EXPECT_EQ(report.time_base.samples_logged, 1009u);
  EXPECT_EQ(imported->trial.size(), 1008u);
  EXPECT_TRUE(HasNote(report, "102 columns named <x>_joint matched")) << AllText(sink);
  EXPECT_TRUE(HasNote(report, "72 of 102 joints never move"));
  EXPECT_TRUE(HasNote(report, "ftl.csv: force_z < 0 in 324 of 1009 rows"));
  EXPECT_TRUE(HasNote(report, "ftr.csv: force_z < 0 in 320 of 1009 rows"));
  EXPECT_TRUE(HasNote(report, "acc.csv: the six base columns are zero in every row"));
  EXPECT_TRUE(HasNote(report, "model's links sum to 68.62 kg"));
  EXPECT_TRUE(HasNote(report, "the only one in a folder beside the trial's"));
  EXPECT_TRUE(report.missing_joints.empty());
  const Trial& trial = imported->trial;
  EXPECT_DOUBLE_EQ(trial.settings().gravity, 9.81);
  ASSERT_TRUE(trial.Find(Role::kFootForce, "ftl"));
  EXPECT_EQ(trial.Find(Role::kFootForce, "ftl")->frame, "world_at_sensor");
  EXPECT_TRUE(trial.Find(Role::kJointVelocities));
  EXPECT_TRUE(trial.Find(Role::kJointAccelerations));
  EXPECT_TRUE(trial.Find(Role::kBaseLinearVelocity));
  EXPECT_TRUE(trial.Find(Role::kBaseAngularVelocity));
  EXPECT_FALSE(trial.Find(Role::kBaseLinearAcceleration));  // all zero in acc.csv: not logged
  EXPECT_TRUE(trial.Find(Role::kOther, "acc_base"));
  // The feet: sensors at sole_pos on the foot links, soles of 4 corners, sides from robot.yaml.
  const RobotModel& model = *trial.model();
  const Sensor* ftl = model.FindSensor("ftl");
  ASSERT_TRUE(ftl);
  EXPECT_EQ(model.links[static_cast<std::size_t>(ftl->link)].name, "leg_left_6_link");
  EXPECT_EQ(ftl->side, "left");
  EXPECT_TRUE(ftl->X_LS.p.isApprox(Eigen::Vector3d(0.12, 0, 0)));
  const Sole* sole = model.FindSoleOnLink(ftl->link);
  ASSERT_TRUE(sole);
  EXPECT_EQ(sole->polygon_F.size(), 4u);
  // The sole frame's z is the link's -x (the link's origin above the sole, x_L pointing down).
  EXPECT_TRUE(sole->X_LF.R.col(2).isApprox(-Eigen::Vector3d::UnitX()));
}

TEST(EurobenchImport, RealFallTrialHasItsOwnFtTimeColumn) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "eurobench-reemc/12_fall_mid");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(folder / "pos.csv", {}, sink);  // a file of the folder
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->report.format, "eurobench");
  EXPECT_EQ(imported->report.files[0].rows_kept, 302u);
  EXPECT_EQ(imported->trial.size(), 301u);
  EXPECT_TRUE(HasNote(imported->report, "ftl.csv: its own time column"));
  EXPECT_TRUE(HasNote(imported->report, "73 of 102 joints never move"));
}

// zmpkit's default analysis against the reference numbers, every one within 1 % (positions: 1 %
// of the larger of the value and the sole's length; sample counts: 1 % of the count).
void CompareWithReference(const std::string& trial_name) {
  const fs::path folder = testing::SharedData("eurobench-reemc/" + trial_name);
  if (folder.empty()) GTEST_SKIP() << "../shared/data/eurobench-reemc is not beside this checkout";
  const nlohmann::json ref = Reference(trial_name);
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(folder, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, folder.string());
  ASSERT_TRUE(analysis) << AllText(sink);
  const std::size_t n = analysis->t.size();
  ASSERT_EQ(n, ref["samples"].get<std::size_t>());
  ASSERT_EQ(analysis->feet.size(), 2u);
  const ZmpSeries* zmp = analysis->FindZmp("zmp_actual");
  ASSERT_TRUE(zmp);
  const std::vector<double>* margin = nullptr;
  for (const auto& [name, values] : analysis->margins) {
    if (name == "zmp_actual") margin = &values;
  }
  ASSERT_TRUE(margin);
  for (const FootAnalysis& foot : analysis->feet) {
    SCOPED_TRACE(foot.geometry.sensor);
    const nlohmann::json& r = ref["feet"][foot.geometry.sensor];
    std::size_t samples = 0;
    double sx = 0.0, sy = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!foot.contact.in_contact[k]) continue;
      ++samples, sx += foot.cop.exact.p(0, static_cast<Eigen::Index>(k)), sy += foot.cop.exact.p(1, static_cast<Eigen::Index>(k));
    }
    const double ref_samples = r["contact_samples"].get<double>();
    EXPECT_NEAR(static_cast<double>(samples), ref_samples, 0.01 * ref_samples);
    EXPECT_EQ(foot.contact.contacts.size(), r["contact_intervals"].size());
    EXPECT_NEAR(sx / static_cast<double>(samples), r["cop_mean"][0].get<double>(), Tolerance(r["cop_mean"][0], kSoleLength));
    EXPECT_NEAR(sy / static_cast<double>(samples), r["cop_mean"][1].get<double>(), Tolerance(r["cop_mean"][1], kSoleLength));
  }
  // Phases.
  std::map<std::string, double> phases;
  for (const Phase p : analysis->phase) {
    phases[p == Phase::kDouble ? "double" : p == Phase::kSingleLeft ? "single_left" : p == Phase::kSingleRight ? "single_right" : "flight"] += 1;
  }
  for (const auto& [name, count] : ref["phase_samples"].items()) {
    EXPECT_NEAR(phases[name], count.get<double>(), 0.01 * count.get<double>() + 0.5) << name;
  }
  // Sample by sample at the checkpoints: per-foot CoP, net ZMP, margin.
  std::size_t compared = 0;
  for (const nlohmann::json& row : ref["checkpoints"]) {
    const std::size_t k = row["sample"].get<std::size_t>();
    const auto kk = static_cast<Eigen::Index>(k);
    SCOPED_TRACE(::testing::Message() << "sample " << k);
    for (const FootAnalysis& foot : analysis->feet) {
      const nlohmann::json& cop = row[foot.geometry.sensor];
      if (cop.is_null() || !foot.contact.in_contact[k]) continue;
      EXPECT_NEAR(foot.cop.exact.p(0, kk), cop[0].get<double>(), Tolerance(cop[0], kSoleLength));
      EXPECT_NEAR(foot.cop.exact.p(1, kk), cop[1].get<double>(), Tolerance(cop[1], kSoleLength));
    }
    if (!row["zmp"][0].is_number()) continue;
    EXPECT_NEAR(zmp->p(0, kk), row["zmp"][0].get<double>(), Tolerance(row["zmp"][0], kSoleLength));
    EXPECT_NEAR(zmp->p(1, kk), row["zmp"][1].get<double>(), Tolerance(row["zmp"][1], kSoleLength));
    EXPECT_NEAR((*margin)[k], row["margin"].get<double>(), 0.01 * kSoleLength);
    ++compared;
  }
  EXPECT_GE(compared, 30u);
  // The least margin, where, and the mean.
  std::size_t least = 0;
  double mean = 0.0;
  std::size_t defined = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite((*margin)[k])) continue;
    if (!std::isfinite((*margin)[least]) || (*margin)[k] < (*margin)[least]) least = k;
    mean += (*margin)[k], ++defined;
  }
  const double ref_least = ref["margin_least"].get<double>();
  EXPECT_NEAR((*margin)[least], ref_least, 0.01 * std::abs(ref_least));
  EXPECT_EQ(least, ref["margin_least_sample"].get<std::size_t>());
  EXPECT_NEAR(mean / static_cast<double>(defined), ref["margin_mean"].get<double>(), 0.01 * std::abs(ref["margin_mean"].get<double>()));
  EXPECT_EQ(zmp->undefined, ref["zmp_undefined"].get<std::size_t>());
}

TEST(EurobenchAnalyze, RealTrial16_1MatchesTheIndependentReference) { CompareWithReference("16_1"); }
TEST(EurobenchAnalyze, RealFallTrialMatchesTheIndependentReference) { CompareWithReference("12_fall_mid"); }

// ω and α from the z-y-x rates against finite differences of R(t) = Rz Ry Rx along a smooth path.
TEST(EurobenchEulerRates, MatchFiniteDifferencesOfTheRotation) {
  const auto angles = [](double t) { return Eigen::Vector3d(0.7 * std::sin(t), 0.4 * std::cos(1.3 * t), -0.3 + 0.5 * t * t); };
  const auto rates = [](double t) { return Eigen::Vector3d(0.7 * std::cos(t), -0.52 * std::sin(1.3 * t), 1.0 * t); };
  const auto accs = [](double t) { return Eigen::Vector3d(-0.7 * std::sin(t), -0.676 * std::cos(1.3 * t), 1.0); };
  const auto R = [&](double t) {
    const Eigen::Vector3d a = angles(t);
    return RpyToRotation(a[2], a[1], a[0]);
  };
  const auto omega_fd = [&](double t) {
    const double h = 1e-6;
    const Eigen::Matrix3d W = (R(t + h) - R(t - h)) / (2 * h) * R(t).transpose();
    return Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
  };
  for (double t : {0.0, 0.4, 1.1, 2.5}) {
    const Eigen::Vector3d w = io::eurobench::AngularVelocityFromZyxRates(angles(t), rates(t));
    EXPECT_LT((w - omega_fd(t)).norm(), 1e-7) << t;
    const double h = 1e-4;
    const Eigen::Vector3d alpha_fd =
        (io::eurobench::AngularVelocityFromZyxRates(angles(t + h), rates(t + h)) -
         io::eurobench::AngularVelocityFromZyxRates(angles(t - h), rates(t - h))) / (2 * h);
    EXPECT_LT((io::eurobench::AngularAccelerationFromZyxRates(angles(t), rates(t), accs(t)) - alpha_fd).norm(), 1e-6) << t;
  }
}

TEST(EurobenchGaitEvents, ContactFromHeelStrikeToToeOff) {
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  std::vector<std::string> notes;
  io::eurobench::FootEvents starts_down{{0.0, 0.45}, {0.2}};
  EXPECT_EQ(io::eurobench::ContactOnStamps(starts_down, t, "left", notes),
            (std::vector<double>{1, 1, 0, 0, 0, 1, 1}));
  io::eurobench::FootEvents lifts_first{{0.3}, {0.1, 0.55}};
  EXPECT_EQ(io::eurobench::ContactOnStamps(lifts_first, t, "right", notes),
            (std::vector<double>{1, 0, 0, 1, 1, 1, 0}));
  EXPECT_TRUE(notes.empty());
  io::eurobench::FootEvents late{{0.0, 0.7}, {0.3}};
  io::eurobench::ContactOnStamps(late, t, "left", notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("1 of the left foot's events lie outside"), std::string::npos);
}

// A small trial folder in the layout: two joints, the base, both feet, a robot.yaml and a model.
// In a folder of its own when `nested`, so that no other test's robot.yaml is beside it.
fs::path SmallTrial(bool nested = false) {
  const fs::path dir = nested ? FreshDir() / "trial" : FreshDir();
  fs::create_directories(dir);
  const std::string header = "time;base_link_tx;base_link_ty;base_link_tz;base_link_rz;base_link_ry;base_link_rx;hip_joint\n";
  std::string pos = header, ft = "time;force_x;force_y;force_z;torque_x;torque_y;torque_z\n";
  for (int k = 0; k < 5; ++k) {
    pos += fmt::format("{};0;0;0.5;0;0;0;0\n", 0.01 * k);
    ft += fmt::format("{};0;0;100;1;2;0\n", 0.01 * k);
  }
  WriteFile(dir / "pos.csv", pos);
  WriteFile(dir / "ftl.csv", ft);
  WriteFile(dir / "ftr.csv", ft);
  WriteFile(dir / "robot.yaml",
            "robotmodel: 'small.lua'\nbase_link: ['base_link_tx', 'base_link_ty', 'base_link_tz', 'base_link_rz', "
            "'base_link_ry', 'base_link_rx']\nfoot_l: 'hip_joint'\nfoot_r: 'base_link'\n"
            "sole_shape_l: [[0.1, 0.05, 0], [0.1, -0.05, 0], [-0.1, -0.05, 0], [-0.1, 0.05, 0]]\n"
            "sole_shape_r: [[0.1, 0.05, 0], [0.1, -0.05, 0], [-0.1, -0.05, 0], [-0.1, 0.05, 0]]\n"
            "sole_pos: [0, 0, -0.5]\n");
  WriteFile(dir / "small.lua",
            "return { frames = {\n"
            " { name = \"base_link\", parent = \"ROOT\", body = { mass = 10, com = {0, 0, 0}, inertia = {{1,0,0},{0,1,0},{0,0,1}} },\n"
            "   joint = { {0,0,0,1,0,0}, {0,0,0,0,1,0}, {0,0,0,0,0,1}, {0,0,1,0,0,0}, {0,1,0,0,0,0}, {1,0,0,0,0,0} } },\n"
            " { name = \"hip_link\", parent = \"base_link\", body = { mass = 1, com = {0, 0, 0}, inertia = {{1,0,0},{0,1,0},{0,0,1}} },\n"
            "   joint = { {0,1,0,0,0,0} }, joint_frame = { r = {0, 0.1, 0} } },\n"
            "} }\n");
  return dir;
}

TEST(EurobenchImport, SmallTrialAndItsCoP) {
  const fs::path dir = SmallTrial();
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(dir, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_EQ(imported->report.format, "eurobench");
  EXPECT_TRUE(HasNote(imported->report, "robot: ")) << AllText(sink);
  EXPECT_TRUE(HasNote(imported->report, "in the trial's folder"));
  // Another table in the folder is read as what it is, not as the trial.
  WriteFile(dir / "notes.csv", "time;x\n0;1\n0.01;2\n");
  CollectingSink other_sink;
  const std::optional<ImportedTrial> other = ImportTrial(dir / "notes.csv", {}, other_sink);
  ASSERT_TRUE(other) << AllText(other_sink);
  EXPECT_EQ(other->report.format, "delimited");
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, dir.string());
  ASSERT_TRUE(analysis) << AllText(sink);
  // Sensor at the floor (base 0.5 up, sole_pos 0.5 down), world axes: CoP = p + (-M_y, M_x) / F_z.
  const FootAnalysis& left = analysis->feet[0];
  EXPECT_EQ(left.geometry.sensor, "ftl");
  EXPECT_NEAR(left.cop.exact.p(0, 2), -2.0 / 100.0, 1e-9);
  EXPECT_NEAR(left.cop.exact.p(1, 2), 0.1 + 1.0 / 100.0, 1e-9);
}

TEST(EurobenchImport, AManifestOverridesTheSensorAndTheModel) {
  const fs::path dir = SmallTrial(true);
  const fs::path manifest = dir.parent_path() / "trial.yaml";
  WriteFile(manifest, "zmpkit_trial: 1\nformat: eurobench\npath: trial\nrobot: trial/small.lua\n"
                      "sensors:\n  - {name: ftl, link: hip_link, translation: [0, 0, -0.4], side: left}\n");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(manifest, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_TRUE(HasNote(imported->report, "sensor ftl as the manifest gives it")) << AllText(sink);
  const Sensor* ftl = imported->trial.model()->FindSensor("ftl");
  ASSERT_TRUE(ftl);
  EXPECT_TRUE(ftl->X_LS.p.isApprox(Eigen::Vector3d(0, 0, -0.4)));
  const Sensor* ftr = imported->trial.model()->FindSensor("ftr");  // robot.yaml's
  ASSERT_TRUE(ftr);
  EXPECT_TRUE(ftr->X_LS.p.isApprox(Eigen::Vector3d(0, 0, -0.5)));
}

TEST(EurobenchImport, BrokenInputsNameTheFileAndLine) {
  {
    const fs::path dir = SmallTrial();
    fs::remove(dir / "ftr.csv");
    CollectingSink sink;
    ImportOptions options;
    options.format = "eurobench";
    EXPECT_FALSE(ImportTrial(dir, options, sink));
    EXPECT_NE(AllText(sink).find("ftr.csv: error: missing"), std::string::npos) << AllText(sink);
  }
  {
    const fs::path dir = SmallTrial();
    WriteFile(dir / "ftl.csv", "time;force_x;force_y;fz;torque_x;torque_y;torque_z\n0;0;0;1;0;0;0\n");
    CollectingSink sink;
    ImportOptions options;
    options.format = "eurobench";
    EXPECT_FALSE(ImportTrial(dir, options, sink));
    EXPECT_NE(AllText(sink).find("ftl.csv:1:"), std::string::npos) << AllText(sink);
    EXPECT_NE(AllText(sink).find("no column \"force_z\""), std::string::npos) << AllText(sink);
    // Nor is the folder detected as the layout any more.
    CollectingSink detect;
    const std::optional<ImportedTrial> other = ImportTrial(dir, {}, detect);
    EXPECT_TRUE(!other || other->report.format != "eurobench");
  }
  {
    const fs::path dir = SmallTrial();
    WriteFile(dir / "pos.csv",
              "time;base_link_tx;base_link_ty;base_link_tz;base_link_rz;base_link_ry;base_link_rx;hip_joint\n"
              "0;0;0;0.5;0;0;0;0\n0.01;0;0;0.5;0;0\n");
    CollectingSink sink;
    EXPECT_FALSE(ImportTrial(dir, {}, sink));
    EXPECT_NE(AllText(sink).find("pos.csv:3:"), std::string::npos) << AllText(sink);
  }
  {
    const fs::path dir = SmallTrial();
    WriteFile(dir / "robot.yaml", "robotmodel: 'small.lua'\nfoot_l: 'hip_joint'\nfoot_r: 'base_link'\nsole_pos: [0, 0]\n");
    CollectingSink sink;
    EXPECT_FALSE(ImportTrial(dir, {}, sink));
    EXPECT_NE(AllText(sink).find("robot.yaml:4:"), std::string::npos) << AllText(sink);
  }
  {
    const fs::path dir = SmallTrial();
    WriteFile(dir / "robot.yaml", (std::string)"robotmodel: 'none.lua'\nfoot_l: a\nfoot_r: b\nsole_pos: [0, 0, 0]\n"
                                  "sole_shape_l: [[0,0,0],[1,0,0],[0,1,0]]\nsole_shape_r: [[0,0,0],[1,0,0],[0,1,0]]\n");
    CollectingSink sink;
    EXPECT_FALSE(ImportTrial(dir, {}, sink));
    EXPECT_NE(AllText(sink).find("robot.yaml:1: error: robotmodel \"none.lua\" not found"), std::string::npos) << AllText(sink);
  }
  {
    const fs::path dir = SmallTrial();
    WriteFile(dir / "gaitEvents.yaml", "l_heel_strike: [0.0, x]\n");
    CollectingSink sink;
    EXPECT_FALSE(ImportTrial(dir, {}, sink));
    EXPECT_NE(AllText(sink).find("gaitEvents.yaml:1:"), std::string::npos) << AllText(sink);
  }
  {
    const fs::path dir = SmallTrial(true);
    fs::remove(dir / "robot.yaml");
    CollectingSink sink;
    EXPECT_FALSE(ImportTrial(dir, {}, sink));
    EXPECT_NE(AllText(sink).find("no robot.yaml"), std::string::npos) << AllText(sink);
  }
}

TEST(EurobenchImport, GaitEventsBecomePlannedContacts) {
  const fs::path dir = SmallTrial();
  WriteFile(dir / "gaitEvents.yaml", "l_heel_strike:\n- 0.0\n- 0.03\nl_toe_off:\n- 0.015\nr_heel_strike:\n- 0.0\nr_toe_off: []\n");
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(dir, {}, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  const Channel* left = imported->trial.Find(Role::kPlannedContact, "ftl");
  const Channel* right = imported->trial.Find(Role::kPlannedContact, "ftr");
  ASSERT_TRUE(left && right);
  std::vector<double> l, r;
  for (std::size_t k = 0; k < left->series.size(); ++k) l.push_back(left->series.value(0, k)), r.push_back(right->series.value(0, k));
  EXPECT_EQ(l, (std::vector<double>{1, 1, 0, 1, 1}));
  EXPECT_EQ(r, (std::vector<double>{1, 1, 1, 1, 1}));
}

TEST(EurobenchImport, RealTrialWithGaitEventsGetsPlannedContacts) {
  // tests/data/io/eurobench/gaitEvents_16_1.yaml: 16_1's force contacts written as eb_hum_bench's
  // gait events (eurobench_reference.py). The trial's files are linked, not copied, into a fresh
  // folder beside it; robot.yaml is then given with --model.
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "eurobench-reemc/16_1");
  const fs::path dir = FreshDir();
  for (const char* file : {"pos.csv", "vel.csv", "acc.csv", "trq.csv", "ftl.csv", "ftr.csv"}) {
    fs::create_symlink(fs::absolute(folder / file), dir / file);
  }
  fs::copy_file(testing::TestData("io/eurobench/gaitEvents_16_1.yaml"), dir / "gaitEvents.yaml");
  ImportOptions options;
  options.model = folder.parent_path() / "model" / "robot.yaml";
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(dir, options, sink);
  ASSERT_TRUE(imported) << AllText(sink);
  EXPECT_TRUE(HasNote(imported->report, "(given by --model)"));
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, dir.string());
  ASSERT_TRUE(analysis) << AllText(sink);
  for (const FootAnalysis& foot : analysis->feet) {
    const Channel* planned = imported->trial.Find(Role::kPlannedContact, foot.geometry.sensor);
    ASSERT_TRUE(planned) << foot.geometry.sensor;
    std::size_t agree = 0;
    for (std::size_t k = 0; k < planned->series.size(); ++k) {
      agree += (planned->series.value(0, k) == 1.0) == (foot.contact.in_contact[k] != 0);
    }
    // Planned on pos.csv's stamps, held onto the grid: they may differ by a sample at an event.
    EXPECT_GE(static_cast<double>(agree), 0.98 * static_cast<double>(planned->series.size())) << foot.geometry.sensor;
  }
}

}  // namespace
}  // namespace zmpkit
