// The RBDL Lua model loader: small hand-written models (Lua locals, helper functions, loops, a
// require'd module, multi-axis joints, prismatic axes, floating bases as one 6-axis joint and as
// six virtual frames) checked against the same chains composed here with plain Eigen; hostile
// files that the sandbox must stop with an error, quickly; broken models that must each give
// one clear error naming the frame; and the real REEM-C model of the Eurobench data, whose mass
// and CoM are computed here independently (the file run by a plain Lua state of the test's own,
// its frames composed with Eigen).

#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <lua.hpp>

#include "support/diagnostics_text.h"
#include "support/test_paths.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

using ::zmpkit::testing::TestData;
using ::zmpkit::testing::AllDiagnostics;
using ::zmpkit::testing::FindDiagnostic;
using ::zmpkit::testing::LineOf;

constexpr double kTol = 1e-12;

// Plain rigid motions, written out here rather than taken from zmpkit.
Eigen::Matrix3d Rot(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}
Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}
Eigen::Isometry3d Rotation(int axis, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Rot(axis, angle);
  return X;
}
Eigen::Isometry3d ToIsometry(const RigidTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = X.R;
  out.translation() = X.p;
  return out;
}

void ExpectPose(const RigidTransform& actual, const Eigen::Isometry3d& expected, const std::string& what) {
  EXPECT_LT((actual.R - expected.linear()).cwiseAbs().maxCoeff(), 1e-12) << what;
  EXPECT_LT((actual.p - expected.translation()).cwiseAbs().maxCoeff(), 1e-12) << what;
}

std::vector<double> RandomQ(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  std::vector<double> q(static_cast<std::size_t>(n));
  for (double& v : q) v = angle(rng);
  return q;
}

// ---- small_biped.lua: locals, functions, loops, split joints, a prismatic axis ---------------

class RbdlLuaSmallBiped : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = TestData("models/rbdl_lua/small_biped.lua");
    model_ = LoadRobotModel(path_, {}, sink_);
    ASSERT_TRUE(model_) << AllDiagnostics(sink_);
  }
  std::filesystem::path path_;
  CollectingSink sink_;
  std::optional<RobotModel> model_;
};

TEST_F(RbdlLuaSmallBiped, DetectedByExtensionAndStructurallySound) {
  CollectingSink sink;
  EXPECT_EQ(DetectModelFormat(path_, sink), ModelFormat::kRbdlLua);
  EXPECT_EQ(CheckModelInvariants(*model_), "");
  EXPECT_EQ(sink_.error_count(), 0u) << AllDiagnostics(sink_);
  EXPECT_EQ(model_->name, "small_biped");
}

TEST_F(RbdlLuaSmallBiped, SixAxisRootIsTheFloatingBase) {
  ASSERT_TRUE(model_->floating_base());
  EXPECT_EQ(model_->links[0].name, "pelvis");
  EXPECT_DOUBLE_EQ(model_->links[0].mass, 6.0);
  const Diagnostic* note = FindDiagnostic(sink_, Severity::kNote, "floating base 'pelvis'");
  ASSERT_NE(note, nullptr) << AllDiagnostics(sink_);
  EXPECT_EQ(note->line, LineOf(path_, "name = \"pelvis\""));
  EXPECT_NE(note->message.find("X_WB = T(pelvis_tx, pelvis_ty, pelvis_tz) · Rz(pelvis_rz) · Ry(pelvis_ry) · Rx(pelvis_rx)"),
            std::string::npos)
      << note->message;
}

TEST_F(RbdlLuaSmallBiped, MultiAxisJointsSplitInRbdlOrder) {
  // hip: 3 axes (z, x, y) → 3 joints; knee: 1; ankle: 2 (y, x); torso: 1 prismatic; head: 1.
  const std::vector<std::string> expected = {
      "left_hip_0",  "left_hip_1",  "left_hip_2",  "left_knee",  "left_ankle_0",  "left_ankle_1",
      "right_hip_0", "right_hip_1", "right_hip_2", "right_knee", "right_ankle_0", "right_ankle_1",
      "torso",       "head"};
  EXPECT_EQ(model_->CoordinateNames(), expected);
  // Intermediate links are massless and named after their joint; the frame's own link is last.
  const int hip0 = model_->FindLink("left_hip_0");
  const int hip1 = model_->FindLink("left_hip_1");
  const int hip = model_->FindLink("left_hip");
  ASSERT_GE(hip0, 0);
  ASSERT_GE(hip1, 0);
  ASSERT_GE(hip, 0);
  EXPECT_EQ(model_->links[hip1].parent, hip0);
  EXPECT_EQ(model_->links[hip].parent, hip1);
  EXPECT_EQ(model_->links[hip0].mass, 0.0);
  EXPECT_EQ(model_->links[hip].mass, 1.5);
  EXPECT_EQ(model_->links[hip].joint.name, "left_hip_2");
  EXPECT_TRUE(model_->links[hip0].joint.axis_J.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(model_->links[hip1].joint.axis_J.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(model_->links[hip].joint.axis_J.isApprox(Eigen::Vector3d::UnitY()));
  const int torso = model_->FindLink("torso");
  ASSERT_GE(torso, 0);
  EXPECT_EQ(model_->links[torso].joint.type, JointType::kPrismatic);
  EXPECT_TRUE(model_->links[torso].joint.axis_J.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(model_->links[model_->FindLink("left_knee")].joint.type, JointType::kRevolute);
  EXPECT_NEAR(model_->TotalMass(), 6.0 + 2 * (1.5 + 1.0 + 0.5) + 10.0 + 2.0, kTol);
}

TEST_F(RbdlLuaSmallBiped, KinematicsMatchTheChainComposedWithEigen) {
  const std::vector<double> q = RandomQ(model_->nq(), 7);
  RigidTransform X_WB;
  X_WB.R = Rot(2, 0.3) * Rot(1, -0.2) * Rot(0, 0.1);
  X_WB.p = Eigen::Vector3d(0.4, -0.1, 0.9);
  KinematicsData data = MakeKinematicsData(*model_);
  CalcForwardKinematics(*model_, X_WB, q, data);
  const Eigen::Isometry3d W_B = ToIsometry(X_WB);
  // left leg: hip at (0, 0.09, -0.05), z x y; knee 0.30 below, y; ankle 0.28 below, y then x.
  const Eigen::Isometry3d left_ankle = W_B * Translation(0, 0.09, -0.05) * Rotation(2, q[0]) * Rotation(0, q[1]) *
                                       Rotation(1, q[2]) * Translation(0, 0, -0.30) * Rotation(1, q[3]) *
                                       Translation(0, 0, -0.28) * Rotation(1, q[4]) * Rotation(0, q[5]);
  ExpectPose(data.X_WL[model_->FindLink("left_ankle")], left_ankle, "left_ankle");
  const Eigen::Isometry3d right_knee = W_B * Translation(0, -0.09, -0.05) * Rotation(2, q[6]) * Rotation(0, q[7]) *
                                       Rotation(1, q[8]) * Translation(0, 0, -0.30) * Rotation(1, q[9]);
  ExpectPose(data.X_WL[model_->FindLink("right_knee")], right_knee, "right_knee");
  // torso slides along z by q[12]; the head's joint frame is turned +90° about x (E = Rx(90°)^T),
  // so its joint turns about the torso's -y.
  const Eigen::Isometry3d torso = W_B * Translation(0, 0, 0.1) * Translation(0, 0, q[12]);
  ExpectPose(data.X_WL[model_->FindLink("torso")], torso, "torso");
  const Eigen::Isometry3d head = torso * Translation(0, 0, 0.45) * Rotation(0, std::numbers::pi / 2) * Rotation(2, q[13]);
  ExpectPose(data.X_WL[model_->FindLink("head")], head, "head");
  const Eigen::Vector3d p_Whead_com = head * Eigen::Vector3d(0.0, 0.05, 0.0);
  EXPECT_LT((data.p_WLcom[model_->FindLink("head")] - p_Whead_com).norm(), 1e-12);
}

TEST_F(RbdlLuaSmallBiped, UnusedKeysAreNotedOncePerKind) {
  const Diagnostic* visuals = FindDiagnostic(sink_, Severity::kNote, "frames' key 'visuals'");
  ASSERT_NE(visuals, nullptr) << AllDiagnostics(sink_);
  EXPECT_EQ(visuals->line, LineOf(path_, "name = \"head\""));
  EXPECT_NE(FindDiagnostic(sink_, Severity::kNote, "'configuration'"), nullptr);
}

// ---- virtual_chain.lua: six virtual frames, require, a named Euler joint ---------------------

TEST(RbdlLuaVirtualChain, SixVirtualFramesMakeTheFloatingBase) {
  const auto path = TestData("models/rbdl_lua/virtual_chain.lua");
  CollectingSink sink;
  const auto model = LoadRobotModel(path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  ASSERT_TRUE(model->floating_base());
  EXPECT_EQ(model->links[0].name, "trunk");
  EXPECT_EQ(model->FindLink("virtual_1"), -1);
  EXPECT_EQ(model->CoordinateNames(), (std::vector<std::string>{"arm_0", "arm_1", "arm_2"}));
  EXPECT_NEAR(model->TotalMass(), 22.0, kTol);
  const Diagnostic* note = FindDiagnostic(sink, Severity::kNote, "from the virtual frames 'virtual_1'");
  ASSERT_NE(note, nullptr) << AllDiagnostics(sink);
  EXPECT_NE(note->message.find("(trunk_ty, trunk_tx, trunk_tz, trunk_rz, trunk_rx, trunk_ry)"), std::string::npos);
  EXPECT_NE(note->message.find("Rz(trunk_rz) · Rx(trunk_rx) · Ry(trunk_ry)"), std::string::npos);

  // JointTypeEulerZYX: rotations about z, y, x in that order, at the arm's joint frame.
  const std::vector<double> q = {0.4, -0.7, 1.1};
  KinematicsData data = MakeKinematicsData(*model);
  CalcForwardKinematics(*model, RigidTransform::Identity(), q, data);
  const Eigen::Isometry3d arm = Translation(0, 0.2, 0.5) * Rotation(2, q[0]) * Rotation(1, q[1]) * Rotation(0, q[2]);
  ExpectPose(data.X_WL[model->FindLink("arm")], arm, "arm");
}

TEST(RbdlLuaVirtualChain, TranslationXyzThenSphericalIsTheFloatingBase) {
  const auto path = TestData("models/rbdl_lua/translation_spherical.lua");
  CollectingSink sink;
  const auto model = LoadRobotModel(path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  ASSERT_TRUE(model->floating_base());
  EXPECT_EQ(model->links[0].name, "pelvis");
  EXPECT_EQ(model->CoordinateNames(), (std::vector<std::string>{"thigh"}));
  const Diagnostic* note = FindDiagnostic(sink, Severity::kNote, "floating base 'pelvis'");
  ASSERT_NE(note, nullptr) << AllDiagnostics(sink);
  EXPECT_NE(note->message.find("quaternion"), std::string::npos) << note->message;
  EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
}

// ---- fixed_arm.lua: a welded root, named types, a flat 6-vector, a spherical joint ------------

TEST(RbdlLuaFixedArm, FixedRootAndNamedJointTypes) {
  const auto path = TestData("models/rbdl_lua/fixed_arm.lua");
  CollectingSink sink;
  const auto model = LoadRobotModel(path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  EXPECT_FALSE(model->floating_base());
  EXPECT_EQ(model->links[0].name, "base");
  EXPECT_EQ(model->links[0].joint.type, JointType::kFixed);
  EXPECT_EQ(model->CoordinateNames(),
            (std::vector<std::string>{"shoulder", "elbow", "wrist_0", "wrist_1", "wrist_2"}));
  const Diagnostic* spherical = FindDiagnostic(sink, Severity::kWarning, "JointTypeSpherical");
  ASSERT_NE(spherical, nullptr) << AllDiagnostics(sink);
  EXPECT_EQ(spherical->channel, "wrist");
  EXPECT_EQ(spherical->line, LineOf(path, "name = \"wrist\""));

  const std::vector<double> q = RandomQ(model->nq(), 3);
  KinematicsData data = MakeKinematicsData(*model);
  CalcForwardKinematics(*model, RigidTransform::Identity(), q, data);
  const Eigen::Isometry3d wrist = Translation(0.1, 0.2, 0.3) * Translation(0, 0, 0.1) * Rotation(1, q[0]) *
                                  Translation(0, 0, 0.3) * Rotation(1, q[1]) * Translation(0, 0, 0.25) *
                                  Rotation(2, q[2]) * Rotation(1, q[3]) * Rotation(0, q[4]);
  ExpectPose(data.X_WL[model->FindLink("wrist")], wrist, "wrist");
}

// ---- the sandbox and broken models ----------------------------------------------------------

struct BrokenCase {
  std::string file;
  std::string fragment;  // in the error's message
  std::string line_marker;  // the error's line holds this text ("" for no line)
  std::string channel;      // the frame named, "" for none
};

void PrintTo(const BrokenCase& c, std::ostream* os) { *os << c.file; }

class RbdlLuaBroken : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(RbdlLuaBroken, OneClearErrorQuickly) {
  const BrokenCase& c = GetParam();
  const auto path = TestData("models/rbdl_lua/broken/" + c.file);
  CollectingSink sink;
  const auto start = std::chrono::steady_clock::now();
  const auto model = LoadRobotModel(path, {}, sink);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_FALSE(model);
  EXPECT_LT(seconds, 20.0) << "the sandbox took too long";
  const Diagnostic* error = FindDiagnostic(sink, Severity::kError, c.fragment);
  ASSERT_NE(error, nullptr) << AllDiagnostics(sink);
  EXPECT_EQ(error->path, path.string());
  EXPECT_EQ(error->line, c.line_marker.empty() ? 0 : LineOf(path, c.line_marker)) << Format(*error);
  EXPECT_EQ(error->channel, c.channel);
  EXPECT_EQ(sink.error_count(), 1u) << AllDiagnostics(sink);
}

INSTANTIATE_TEST_SUITE_P(
    Files, RbdlLuaBroken,
    ::testing::Values(
        BrokenCase{"infinite_loop.lua", "Lua instructions, the sandbox's limit", "while true", ""},
        BrokenCase{"pcall_loop.lua", "Lua instructions, the sandbox's limit", "pcall(function", ""},
        BrokenCase{"memory_bomb.lua", "the sandbox's memory limit", "", ""},
        BrokenCase{"string_churn.lua", "allocated more than 256 MiB in all, the sandbox's limit", "", ""},
        BrokenCase{"io_open.lua", "global 'io'", "io.open", ""},
        BrokenCase{"os_execute.lua", "global 'os'", "os.execute", ""},
        BrokenCase{"dofile.lua", "global 'dofile'", "dofile(", ""},
        BrokenCase{"require_parent.lua", "require '../x'", "require \"../x\"", ""},
        BrokenCase{"binary_load.lua", "binary chunk", "assert(f", ""},
        BrokenCase{"pattern_bomb.lua", "too costly for the sandbox", "s:find", ""},
        BrokenCase{"c_loops.lua", "table.move of more elements", "local t = table.move", ""},
        BrokenCase{"syntax_error.lua", "'}' expected", "parent = \"ROOT\"", ""},
        BrokenCase{"runtime_error.lua", "attempt to get length of a nil value", "#frames", ""},
        BrokenCase{"returns_nothing.lua", "return model", "", ""},
        BrokenCase{"unknown_parent.lua", "its parent 'bsae' is no frame above it", "name = \"arm\"", "arm"},
        BrokenCase{"negative_mass.lua", "its mass is -1.5 kg", "name = \"arm\"", "arm"},
        BrokenCase{"asymmetric_inertia.lua", "not symmetric", "name = \"arm\"", "arm"},
        BrokenCase{"bad_rotation.lua", "joint_frame.E is not a rotation", "name = \"arm\"", "arm"},
        BrokenCase{"helical.lua", "helical axis", "name = \"screw\"", "screw"},
        BrokenCase{"unknown_joint_type.lua", "'JointTypeWobbly'", "name = \"base\"", "base"}),
    [](const ::testing::TestParamInfo<BrokenCase>& param) {
      return param.param.file.substr(0, param.param.file.find('.'));
    });

TEST(RbdlLuaSandbox, OsExecuteRanNothing) {
  std::filesystem::remove("/tmp/zmpkit_rbdl_lua_sandbox_escaped");
  CollectingSink sink;
  EXPECT_FALSE(LoadRobotModel(TestData("models/rbdl_lua/broken/os_execute.lua"), {}, sink));
  EXPECT_FALSE(std::filesystem::exists("/tmp/zmpkit_rbdl_lua_sandbox_escaped"));
}

// Errors inside a require'd module name the module's file and line; print() becomes a note.
TEST(RbdlLuaSandbox, ModuleErrorsNameTheModuleAndPrintIsANote) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "zmpkit_rbdl_lua_module_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "main.lua") << "print('hello', 42)\nlocal m = require 'parts.broken'\nreturn m\n";
    std::filesystem::create_directories(dir / "parts");
    std::ofstream(dir / "parts" / "broken.lua") << "local x = 1\nerror('no legs here')\n";
  }
  CollectingSink sink;
  EXPECT_FALSE(LoadRobotModel(dir / "main.lua", {}, sink));
  const Diagnostic* error = FindDiagnostic(sink, Severity::kError, "no legs here");
  ASSERT_NE(error, nullptr) << AllDiagnostics(sink);
  EXPECT_EQ(error->path, (dir / "parts/broken.lua").string());
  EXPECT_EQ(error->line, 2);
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote, "the model printed: hello\t42"), nullptr) << AllDiagnostics(sink);
  std::filesystem::remove_all(dir);
}

// ---- the real REEM-C model (Eurobench) -----------------------------------------------------

struct LuaFrame {
  std::string name;
  std::string parent;
  Eigen::Vector3d r{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d E{Eigen::Matrix3d::Identity()};
  double mass{0.0};
  Eigen::Vector3d com{Eigen::Vector3d::Zero()};
};

// Reads `t[key]` (a list of numbers) at the top of the stack into `out`, if present.
bool ReadNumbers(lua_State* L, const char* key, double* out, int n) {
  lua_getfield(L, -1, key);
  const bool present = lua_istable(L, -1);
  for (int i = 0; present && i < n; ++i) {
    lua_rawgeti(L, -1, i + 1);
    out[i] = lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return present;
}

// The frames of an RBDL Lua file, read by a plain Lua state (not zmpkit's sandbox).
std::vector<LuaFrame> ReadFramesWithPlainLua(const std::filesystem::path& path) {
  std::vector<LuaFrame> frames;
  lua_State* L = luaL_newstate();
  luaL_openlibs(L);
  EXPECT_EQ(luaL_dofile(L, path.c_str()), LUA_OK) << lua_tostring(L, -1);
  lua_getfield(L, -1, "frames");
  const lua_Integer n = luaL_len(L, -1);
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_rawgeti(L, -1, i);
    LuaFrame f;
    lua_getfield(L, -1, "name");
    f.name = lua_tostring(L, -1);
    lua_pop(L, 1);
    lua_getfield(L, -1, "parent");
    f.parent = lua_tostring(L, -1);
    lua_pop(L, 1);
    lua_getfield(L, -1, "joint_frame");
    if (lua_istable(L, -1)) {
      ReadNumbers(L, "r", f.r.data(), 3);
      lua_getfield(L, -1, "E");
      if (lua_istable(L, -1)) {
        for (int row = 0; row < 3; ++row) {
          lua_rawgeti(L, -1, row + 1);
          for (int col = 0; col < 3; ++col) {
            lua_rawgeti(L, -1, col + 1);
            f.E(row, col) = lua_tonumber(L, -1);
            lua_pop(L, 1);
          }
          lua_pop(L, 1);
        }
      }
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
    lua_getfield(L, -1, "body");
    if (lua_istable(L, -1)) {
      lua_getfield(L, -1, "mass");
      f.mass = lua_tonumber(L, -1);
      lua_pop(L, 1);
      ReadNumbers(L, "com", f.com.data(), 3);
    }
    lua_pop(L, 1);
    frames.push_back(f);
    lua_pop(L, 1);
  }
  lua_close(L);
  return frames;
}

TEST(RbdlLuaReemc, LoadsWithTheFilesMassAndCom) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "eurobench-reemc/model/reemc.lua");
  CollectingSink sink;
  const auto model = LoadRobotModel(path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(sink.error_count(), 0u);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  ASSERT_TRUE(model->floating_base());
  EXPECT_EQ(model->links[0].name, "base_link");
  EXPECT_EQ(model->links.size(), 103u);
  EXPECT_EQ(model->nq(), 102);  // the 102 joint columns of the trials' pos.csv
  EXPECT_EQ(model->CoordinateNames().front(), "leg_left_1_link");
  EXPECT_EQ(model->CoordinateNames().back(), "head_2_link");
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote,
                           "(base_link_tx, base_link_ty, base_link_tz, base_link_rz, base_link_ry, base_link_rx)"),
            nullptr)
      << AllDiagnostics(sink);

  // The mass: every `mass = <number>` of the file, summed here.
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string contents = text.str();
  static const std::regex mass_pattern(R"(mass\s*=\s*([-+0-9.eE]+))");
  double file_mass = 0.0;
  int masses = 0;
  for (std::sregex_iterator it(contents.begin(), contents.end(), mass_pattern), end; it != end; ++it) {
    file_mass += std::stod((*it)[1].str());
    ++masses;
  }
  EXPECT_EQ(masses, 103);
  EXPECT_NEAR(model->TotalMass(), file_mass, 1e-9);
  EXPECT_NEAR(model->TotalMass(), 68.61622, 1e-9);  // the file's 103 masses, summed exactly

  // The CoM at q = 0 with the base at the origin: the frames composed here with Eigen.
  const std::vector<LuaFrame> frames = ReadFramesWithPlainLua(path);
  ASSERT_EQ(frames.size(), 103u);
  std::map<std::string, Eigen::Isometry3d> X_W;
  X_W["ROOT"] = Eigen::Isometry3d::Identity();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (const LuaFrame& f : frames) {
    ASSERT_TRUE(X_W.count(f.parent)) << f.name;
    Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
    X_PJ.linear() = f.E.transpose();  // p_child = E (p_parent - r)
    X_PJ.translation() = f.r;
    X_W[f.name] = X_W[f.parent] * X_PJ;
    moment += f.mass * (X_W[f.name] * f.com);
    mass += f.mass;
  }
  const Eigen::Vector3d p_WCom = moment / mass;
  KinematicsData data = MakeKinematicsData(*model);
  const std::vector<double> q(static_cast<std::size_t>(model->nq()), 0.0);
  CalcForwardKinematics(*model, RigidTransform::Identity(), q, data);
  // zmpkit re-orthonormalizes the file's E (rounded to 6 decimals, off by up to 7e-7): hence
  // a tolerance of a micrometre rather than 1e-12.
  EXPECT_LT((data.p_WCom - p_WCom).norm(), 1e-6) << data.p_WCom.transpose() << " vs " << p_WCom.transpose();
  EXPECT_NEAR(data.total_mass, mass, 1e-9);
}

}  // namespace
}  // namespace zmpkit
