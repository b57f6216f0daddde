// COLLADA meshes against closed forms: a cube in millimetres as quads, a triangle placed by a node
// tree (translate, rotate, matrix, scale, instance_node), polygons fanned, geometries without a scene,
// and the files that must be refused with the line at fault.
#include "render/collada_mesh.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "render/tessellate.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::render {
namespace {

class ColladaMeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("zmpkit_collada_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path dir_;
};

std::string Document(const std::string& body, const std::string& unit = "") {
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "  <asset>" + unit + "<up_axis>Y_UP</up_axis></asset>\n" + body + "</COLLADA>\n";
}

// A geometry of `positions` (x y z ...) and one primitive element `primitive`.
std::string Geometry(const std::string& id, const std::string& positions, int count, const std::string& primitive) {
  return "<geometry id=\"" + id + "\"><mesh>\n"
         "<source id=\"" + id + "-pos\"><float_array id=\"" + id + "-arr\" count=\"" + std::to_string(3 * count) +
         "\">" + positions + "</float_array>\n"
         "<technique_common><accessor source=\"#" + id + "-arr\" count=\"" + std::to_string(count) +
         "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
         "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
         "<vertices id=\"" + id + "-vtx\"><input semantic=\"POSITION\" source=\"#" + id + "-pos\"/></vertices>\n" +
         primitive + "\n</mesh></geometry>\n";
}

Eigen::Vector3f Min(const Mesh3D& mesh) {
  Eigen::Vector3f m = mesh.positions.front();
  for (const Eigen::Vector3f& p : mesh.positions) m = m.cwiseMin(p);
  return m;
}
Eigen::Vector3f Max(const Mesh3D& mesh) {
  Eigen::Vector3f m = mesh.positions.front();
  for (const Eigen::Vector3f& p : mesh.positions) m = m.cwiseMax(p);
  return m;
}

// The cube [0, 1000]^3 mm as six quads in a <polylist> with a second input (normals) per vertex:
// read in metres, 12 triangles, every face outwards, the URDF scale applied after the unit.
TEST_F(ColladaMeshTest, CubeInMillimetresAsQuads) {
  const std::string positions = "0 0 0 1000 0 0 1000 1000 0 0 1000 0 0 0 1000 1000 0 1000 1000 1000 1000 0 1000 1000";
  // Each face's corners counter-clockwise seen from outside; every vertex "v n" (n unused, 0).
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  std::string p;
  for (const auto& face : faces)
    for (const int v : face) p += std::to_string(v) + " 0 ";
  const std::string primitive =
      "<source id=\"n\"><float_array id=\"n-arr\" count=\"3\">0 0 1</float_array></source>"
      "<polylist count=\"6\"><input semantic=\"VERTEX\" source=\"#cube-vtx\" offset=\"0\"/>"
      "<input semantic=\"NORMAL\" source=\"#n\" offset=\"1\"/><vcount>4 4 4 4 4 4</vcount><p>" + p + "</p></polylist>";
  const std::string scene =
      "<library_visual_scenes><visual_scene id=\"s\"><node id=\"cube-node\"><instance_geometry url=\"#cube\"/>"
      "</node></visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#s\"/></scene>\n";
  const auto path = Write("cube.dae", Document("<library_geometries>" + Geometry("cube", positions, 8, primitive) +
                                                   "</library_geometries>\n" + scene,
                                               "<unit name=\"millimeter\" meter=\"0.001\"/>"));
  std::string why;
  const std::optional<Mesh3D> mesh = ReadColladaMesh(path, {1.0, 2.0, 1.0}, why);
  ASSERT_TRUE(mesh) << why;
  EXPECT_EQ(mesh->triangles(), 12u);
  EXPECT_TRUE(Min(*mesh).isApprox(Eigen::Vector3f::Zero()));
  EXPECT_TRUE(Max(*mesh).isApprox(Eigen::Vector3f(1.0f, 2.0f, 1.0f)));  // metres, y scaled by 2
  const Eigen::Vector3f centre(0.5f, 1.0f, 0.5f);
  for (std::size_t t = 0; t < mesh->indices.size(); t += 3) {
    const std::uint32_t a = mesh->indices[t];
    EXPECT_GT(mesh->normals[a].dot(mesh->positions[a] - centre), 0.0f) << "triangle " << t / 3 << " faces inwards";
  }
}

// One triangle, placed twice: by a node with translate then rotate (applied in that order to the
// triangle: rotate first, then translate), and by an instance of a node whose <matrix> is row-major
// and holds a scale. Up_axis Y_UP is not applied (as RViz and Gazebo do).
TEST_F(ColladaMeshTest, NodeTransformsApplyDownTheTree) {
  const std::string triangle = "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#tri-vtx\" offset=\"0\"/>"
                               "<p>0 1 2</p></triangles>";
  const std::string nodes =
      "<library_nodes><node id=\"scaled\"><matrix>2 0 0 10  0 2 0 20  0 0 2 30  0 0 0 1</matrix>"
      "<instance_geometry url=\"#tri\"/></node></library_nodes>\n"
      "<library_visual_scenes><visual_scene id=\"s\">"
      "<node id=\"outer\"><translate>1 0 0</translate><rotate>0 0 1 90</rotate>"
      "<node id=\"inner\"><instance_geometry url=\"#tri\"/></node></node>"
      "<node id=\"second\"><instance_node url=\"#scaled\"/></node>"
      "</visual_scene></library_visual_scenes>\n";
  const auto path = Write("tree.dae", Document("<library_geometries>" + Geometry("tri", "0 0 0 1 0 0 0 1 0", 3, triangle) +
                                                   "</library_geometries>\n" + nodes));
  std::string why;
  const std::optional<Mesh3D> mesh = ReadColladaMesh(path, Eigen::Vector3d::Ones(), why);
  ASSERT_TRUE(mesh) << why;
  ASSERT_EQ(mesh->triangles(), 2u);
  const auto& p = mesh->positions;
  // Rotated 90° about z: (1,0,0) -> (0,1,0), (0,1,0) -> (-1,0,0); then moved by +1 in x.
  EXPECT_LT((p[mesh->indices[0]] - Eigen::Vector3f(1, 0, 0)).norm(), 1e-6f);
  EXPECT_LT((p[mesh->indices[1]] - Eigen::Vector3f(1, 1, 0)).norm(), 1e-6f);
  EXPECT_LT((p[mesh->indices[2]] - Eigen::Vector3f(0, 0, 0)).norm(), 1e-6f);
  // Scaled by 2 and moved by (10, 20, 30).
  EXPECT_LT((p[mesh->indices[3]] - Eigen::Vector3f(10, 20, 30)).norm(), 1e-6f);
  EXPECT_LT((p[mesh->indices[4]] - Eigen::Vector3f(12, 20, 30)).norm(), 1e-6f);
  EXPECT_LT((p[mesh->indices[5]] - Eigen::Vector3f(10, 22, 30)).norm(), 1e-6f);
}

// No visual scene: every geometry once, untransformed; a <polygons> pentagon fanned into 3 triangles.
TEST_F(ColladaMeshTest, GeometriesWithoutASceneAndPolygons) {
  const std::string pentagon = "<polygons count=\"1\"><input semantic=\"VERTEX\" source=\"#pent-vtx\" offset=\"0\"/>"
                               "<p>0 1 2 3 4</p></polygons>";
  const std::string triangle = "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#tri-vtx\" offset=\"0\"/>"
                               "<p>0 1 2</p></triangles>";
  const auto path = Write(
      "loose.DAE", Document("<library_geometries>" + Geometry("pent", "0 0 0 2 0 0 3 1 0 1 3 0 -1 1 0", 5, pentagon) +
                            Geometry("tri", "0 0 5 1 0 5 0 1 5", 3, triangle) + "</library_geometries>\n"));
  VisualShape shape;  // through ShapeMesh, as the 3-D scene reads a URDF's mesh: the extension in any case
  shape.kind = VisualShape::Kind::kMesh;
  shape.size = Eigen::Vector3d::Ones();
  shape.mesh_path = path.string();
  std::string why;
  const std::optional<Mesh3D> mesh = ShapeMesh(shape, why);
  ASSERT_TRUE(mesh) << why;
  EXPECT_EQ(mesh->triangles(), 4u);
  double area = 0.0;  // the pentagon's by the shoelace formula: 7; the triangle's 0.5
  for (std::size_t t = 0; t < mesh->indices.size(); t += 3) {
    const Eigen::Vector3f a = mesh->positions[mesh->indices[t]], b = mesh->positions[mesh->indices[t + 1]],
                          c = mesh->positions[mesh->indices[t + 2]];
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  EXPECT_NEAR(area, 7.5, 1e-5);
  EXPECT_FLOAT_EQ(Max(*mesh).z(), 5.0f);
}

// What must be refused, each with the file, the line at fault and what was expected.
TEST_F(ColladaMeshTest, BadFilesAreRefusedWithTheLine) {
  const std::string triangle = "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#tri-vtx\" offset=\"0\"/>\n"
                               "<p>0 1 3</p></triangles>";
  const std::string good_geometry = Geometry("tri", "0 0 0 1 0 0 0 1 0", 3, triangle);
  struct Case {
    std::string name, text, expected;
  };
  const std::string full = Document("<library_geometries>" + good_geometry + "</library_geometries>\n");
  const Case cases[] = {
      {"index.dae", full, "index 3 of 3 positions"},
      {"truncated.dae", full.substr(0, full.size() / 2), "not XML"},
      {"root.dae", "<?xml version=\"1.0\"?>\n<robot/>\n", ":2: the root element is <robot>, not <COLLADA>"},
      {"count.dae",
       Document("<library_geometries>" +
                Geometry("tri", "0 0 0 1 0 0 0 1 0", 3,
                         "<triangles count=\"2\"><input semantic=\"VERTEX\" source=\"#tri-vtx\" offset=\"0\"/>"
                         "<p>0 1 2</p></triangles>") +
                "</library_geometries>\n"),
       "<p> has 3 indices; triangles of count 2 needs 6"},
      {"url.dae",
       Document("<library_geometries>" + good_geometry + "</library_geometries>\n<library_visual_scenes>"
                "<visual_scene id=\"s\"><node><instance_geometry url=\"#nothing\"/></node></visual_scene>"
                "</library_visual_scenes>\n"),
       "the geometry '#nothing' names no element"},
      {"cycle.dae",
       Document("<library_nodes><node id=\"a\"><instance_node url=\"#a\"/></node></library_nodes>"
                "<library_visual_scenes><visual_scene id=\"s\"><node><instance_node url=\"#a\"/></node>"
                "</visual_scene></library_visual_scenes>\n"),
       "a cycle of <instance_node>"},
      {"unit.dae", Document("<library_geometries>" + good_geometry + "</library_geometries>\n", "<unit meter=\"0\"/>"),
       "is not a positive length"},
      {"words.dae",
       Document("<library_geometries>" + Geometry("tri", "0 0 0 1 zero 0 0 1 0", 3, triangle) +
                "</library_geometries>\n"),
       "a <float_array> word that is not a number"},
  };
  for (const Case& c : cases) {
    const auto path = Write(c.name, c.text);
    std::string why;
    EXPECT_FALSE(ReadColladaMesh(path, Eigen::Vector3d::Ones(), why)) << c.name;
    EXPECT_NE(why.find(path.string()), std::string::npos) << c.name << ": " << why;
    EXPECT_NE(why.find(c.expected), std::string::npos) << c.name << ": " << why;
  }
  // The index error names the <p>'s line: the document's line 8 (the <p> after the input's line).
  std::string why;
  ReadColladaMesh(dir_ / "index.dae", Eigen::Vector3d::Ones(), why);
  EXPECT_NE(why.find("index.dae:9:"), std::string::npos) << why;
  EXPECT_FALSE(ReadColladaMesh(dir_ / "absent.dae", Eigen::Vector3d::Ones(), why));
  EXPECT_NE(why.find("cannot read the mesh file"), std::string::npos) << why;
}

}  // namespace
}  // namespace zmpkit::render
