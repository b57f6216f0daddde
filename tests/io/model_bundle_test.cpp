// The files of a robot model and their copy beside a trial (zmpkit/io/model_bundle.h): each
// format's references found by the loader's own rules, the copy laid out so the references still
// resolve, and the copy loading as the same model from its new place.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_runner.h"  // FreshTempDir
#include "support/test_paths.h"
#include "zmpkit/io/model_bundle.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;

RobotModel Load(const fs::path& path) {
  CollectingSink sink;
  std::optional<RobotModel> model = LoadRobotModel(path, ModelLoadOptions{}, sink);
  EXPECT_TRUE(model) << path << (sink.diagnostics().empty() ? "" : ": " + Format(sink.diagnostics().front()));
  return model ? std::move(*model) : RobotModel{};
}

// The files relative to `root`, as a set.
std::set<std::string> Relative(const std::vector<fs::path>& files, const fs::path& root) {
  std::set<std::string> out;
  for (const fs::path& file : files) out.insert(file.lexically_relative(fs::absolute(root).lexically_normal()).generic_string());
  return out;
}

std::vector<std::string> MeshPaths(const RobotModel& model) {
  std::vector<std::string> out;
  for (const Link& link : model.links) {
    for (const VisualShape& shape : link.visuals) if (!shape.mesh_path.empty()) out.push_back(shape.mesh_path);
  }
  return out;
}

// Bundles `model` into a fresh folder; the copy must load with the same links, mass and soles.
RobotModel BundleAndReload(const RobotModel& model, const std::string& name, fs::path& copied) {
  const fs::path dir = testing::FreshTempDir("bundle_" + name);
  CollectingSink sink;
  const std::optional<fs::path> path = BundleModel(model, dir, sink);
  EXPECT_TRUE(path) << (sink.diagnostics().empty() ? "" : Format(sink.diagnostics().back()));
  if (!path) return {};
  copied = *path;
  EXPECT_EQ(copied.string().rfind((dir / "model").string(), 0), 0u) << copied;
  RobotModel reloaded = Load(copied);
  EXPECT_EQ(reloaded.links.size(), model.links.size());
  EXPECT_DOUBLE_EQ(reloaded.TotalMass(), model.TotalMass());
  EXPECT_EQ(reloaded.soles.size(), model.soles.size());
  return reloaded;
}

TEST(ModelBundle, VrmlInlinesAreFoundAndCopiedBesideTheirIncluder) {
  const fs::path folder = testing::TestData("models/vrml");
  const RobotModel model = Load(folder / "def_use_inline.wrl");
  EXPECT_EQ(Relative(ModelFiles(model), folder), (std::set<std::string>{"def_use_inline.wrl", "parts/box_part.wrl"}));
  fs::path copied;
  BundleAndReload(model, "vrml", copied);
  EXPECT_EQ(copied.filename(), "def_use_inline.wrl");
  EXPECT_EQ(copied.parent_path().filename(), "vrml");  // the shared folder keeps its name
  EXPECT_TRUE(fs::is_regular_file(copied.parent_path() / "parts/box_part.wrl"));
}

TEST(ModelBundle, UrdfPackageMeshesAreCopiedAndResolveToTheCopy) {
  const fs::path package = testing::TestData("models/urdf/zmpkit_test_description");
  const RobotModel model = Load(package / "urdf/small_biped.urdf");
  ASSERT_FALSE(MeshPaths(model).empty());
  EXPECT_EQ(Relative(ModelFiles(model), package), (std::set<std::string>{"urdf/small_biped.urdf", "meshes/foot.stl"}));
  fs::path copied;
  const RobotModel reloaded = BundleAndReload(model, "urdf_mesh", copied);
  // package://zmpkit_test_description/... finds the copied package folder, not the original.
  const fs::path bundled_package = copied.parent_path().parent_path();
  EXPECT_EQ(bundled_package.filename(), "zmpkit_test_description");
  ASSERT_EQ(MeshPaths(reloaded).size(), MeshPaths(model).size());
  for (const std::string& mesh : MeshPaths(reloaded)) {
    EXPECT_EQ(mesh, (bundled_package / "meshes/foot.stl").lexically_normal().string());
    EXPECT_TRUE(fs::is_regular_file(mesh));
  }
}

TEST(ModelBundle, UrdfSolesInTheRsdfFolderTravelWithIt) {
  const fs::path layout = testing::TestData("models/urdf/rsdf_layout");
  const RobotModel model = Load(layout / "urdf/stepper.urdf");
  ASSERT_EQ(model.soles.size(), 2u);
  EXPECT_EQ(Relative(ModelFiles(model), layout),
            (std::set<std::string>{"urdf/stepper.urdf", "rsdf/stepper/left.rsdf", "rsdf/stepper/right.rsdf"}));
  fs::path copied;
  const RobotModel reloaded = BundleAndReload(model, "urdf_rsdf", copied);
  for (const Sole& sole : reloaded.soles) EXPECT_EQ(sole.origin.rfind("rsdf", 0), 0u) << sole.origin;
}

TEST(ModelBundle, MjcfMeshFilesUnderTheCompilersMeshdirAreCopied) {
  // An MJCF naming a mesh file through <compiler meshdir>, made here: a closed tetrahedron as binary
  // STL (MuJoCo's compiler reads no ASCII STL and needs a volume), faces counter-clockwise from outside.
  const fs::path dir = testing::FreshTempDir("bundle_mjcf_source");
  fs::create_directories(dir / "robot/assets");
  std::ofstream stl(dir / "robot/assets/foot.stl", std::ios::binary);
  const float faces[4][9] = {{0, 0, 0, 0, 100, 0, 100, 0, 0}, {0, 0, 0, 100, 0, 0, 0, 0, 100},
                             {0, 0, 0, 0, 0, 100, 0, 100, 0}, {100, 0, 0, 0, 100, 0, 0, 0, 100}};
  const std::string header(80, ' ');
  const std::uint32_t count = 4;
  stl.write(header.data(), 80).write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& face : faces) {
    const float normal[3] = {0, 0, 0};
    const std::uint16_t attributes = 0;
    stl.write(reinterpret_cast<const char*>(normal), sizeof normal).write(reinterpret_cast<const char*>(face), sizeof face);
    stl.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  stl.close();
  // The leg's mass properties are explicit: zmpkit's MJCF reader computes the inertia of primitive
  // geoms only, and asks for an <inertial> where a mesh geom would have to give it.
  std::ofstream(dir / "robot/one.xml") << R"(<mujoco model="one">
  <compiler meshdir="assets"/>
  <asset><mesh name="foot" file="foot.stl" scale="0.001 0.001 0.001"/></asset>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1" mass="2"/>
      <body name="leg" pos="0 0 -0.2">
        <joint name="hip" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 -0.05" mass="1" diaginertia="0.01 0.01 0.01"/>
        <geom type="mesh" mesh="foot"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)";
  const RobotModel model = Load(dir / "robot/one.xml");
  EXPECT_EQ(Relative(ModelFiles(model), dir / "robot"), (std::set<std::string>{"one.xml", "assets/foot.stl"}));
  fs::path copied;
  BundleAndReload(model, "mjcf", copied);
  EXPECT_TRUE(fs::is_regular_file(copied.parent_path() / "assets/foot.stl"));
}

TEST(ModelBundle, TheRealJvrc1UrdfTravelsWithItsSoleFiles) {
  ZMPKIT_SHARED_DATA_OR_SKIP(urdf, "jvrc1/jvrc1.urdf");
  const RobotModel model = Load(urdf);
  EXPECT_EQ(Relative(ModelFiles(model), urdf.parent_path()),
            (std::set<std::string>{"jvrc1.urdf", "L_ANKLE_P_S.rsdf", "R_ANKLE_P_S.rsdf"}));
  fs::path copied;
  const RobotModel reloaded = BundleAndReload(model, "jvrc1", copied);
  EXPECT_EQ(reloaded.soles.size(), 2u);
}

TEST(ModelBundle, AModelWhoseFileIsGoneIsAnError) {
  RobotModel model = Load(testing::Samples("robot/zmpbot.wrl"));
  model.source_path = (fs::path(testing::FreshTempDir("bundle_gone")) / "gone.wrl").string();
  CollectingSink sink;
  EXPECT_FALSE(BundleModel(model, testing::FreshTempDir("bundle_gone_out"), sink));
  ASSERT_TRUE(sink.has_errors());
  EXPECT_NE(Format(sink.diagnostics().front()).find("gone.wrl"), std::string::npos);
}

}  // namespace
}  // namespace zmpkit
