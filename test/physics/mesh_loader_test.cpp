#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

namespace hemuro::physics {
namespace {

using test::ScratchDir;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

Eigen::AlignedBox3d bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v.cast<double>());
  return box;
}

void expect_box(const Eigen::AlignedBox3d& box, const Vec3& min, const Vec3& max, double tolerance = 1e-4) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box.min()[i], min[i], tolerance) << "min axis " << i;
    EXPECT_NEAR(box.max()[i], max[i], tolerance) << "max axis " << i;
  }
}

// A tetrahedron with corners at the origin and 1000 mm along each axis.
const char* ascii_stl = R"(solid tetra
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1000 0
  vertex 1000 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1000 0 0
  vertex 0 0 1000
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1000
  vertex 0 1000 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 1000 0 0
  vertex 0 1000 0
  vertex 0 0 1000
 endloop
endfacet
endsolid tetra
)";

std::string binary_stl() {
  const float corners[4][3][3] = {{{0, 0, 0}, {0, 2, 0}, {2, 0, 0}},
                                  {{0, 0, 0}, {2, 0, 0}, {0, 0, 3}},
                                  {{0, 0, 0}, {0, 0, 3}, {0, 2, 0}},
                                  {{2, 0, 0}, {0, 2, 0}, {0, 0, 3}}};
  std::string out(80, ' ');
  const std::uint32_t count = 4;
  out.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& tri : corners) {
    const float normal[3] = {0, 0, 0};
    out.append(reinterpret_cast<const char*>(normal), 12);
    out.append(reinterpret_cast<const char*>(tri), 36);
    out.append(2, '\0');
  }
  return out;
}

// A unit square as one quad on top of a 1 x 1 x 1 cube's corner points.
const char* quad_obj = R"(# two quads sharing an edge
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
f 1 2 3 4
f 1 2 6 5
)";

TEST(MeshLoader, AsciiStlWithAScaleVector) {
  ScratchDir dir;
  const auto file = dir.write("tetra_mm.stl", ascii_stl);
  const auto mesh = read_mesh(file, Vec3(0.001, 0.002, 0.001));
  EXPECT_EQ(mesh->triangles.size(), 4u);
  EXPECT_EQ(mesh->vertices.size(), 4u); // identical vertices joined
  expect_box(bounds(*mesh), Vec3::Zero(), Vec3(1, 2, 1));
}

TEST(MeshLoader, BinaryStl) {
  ScratchDir dir;
  const auto mesh = read_mesh(dir.write("tetra.stl", binary_stl()));
  EXPECT_EQ(mesh->triangles.size(), 4u);
  EXPECT_EQ(mesh->vertices.size(), 4u);
  expect_box(bounds(*mesh), Vec3::Zero(), Vec3(2, 2, 3));
}

TEST(MeshLoader, ObjQuadsAreTriangulated) {
  ScratchDir dir;
  const auto mesh = read_mesh(dir.write("quads.obj", quad_obj));
  EXPECT_EQ(mesh->triangles.size(), 4u);
  expect_box(bounds(*mesh), Vec3::Zero(), Vec3(1, 1, 1));
  for (const auto& t : mesh->triangles)
    for (auto i : t) EXPECT_LT(i, mesh->vertices.size());
}

TEST(MeshLoader, ColladaUnitAndNestedNodeTransformsGiveMetres) {
  const auto mesh = read_mesh(test::fixtures_dir() / "meshes" / "box_cm_nested.dae");
  EXPECT_EQ(mesh->triangles.size(), 12u);
  // Z_UP is kept as written (Gazebo ignores the up axis); without that the box would lie along -y.
  expect_box(bounds(*mesh), Vec3(0.5, -1, 0), Vec3(1.5, 1, 0.5));
}

TEST(MeshLoader, NegativeScaleMirrorsAndKeepsTheWindingOutward) {
  ScratchDir dir;
  const auto file = dir.write("tetra_mm.stl", ascii_stl);
  const auto plain = read_mesh(file, Vec3::Constant(0.001));
  const auto mirrored = read_mesh(file, Vec3(-0.001, 0.001, 0.001));
  expect_box(bounds(*mirrored), Vec3(-1, 0, 0), Vec3(0, 1, 1));
  ASSERT_EQ(plain->triangles.size(), mirrored->triangles.size());
  EXPECT_EQ(plain->triangles[0][1], mirrored->triangles[0][2]);
}

TEST(MeshLoader, CachesByFileAndScale) {
  ScratchDir dir;
  const auto file = dir.write("tetra_mm.stl", ascii_stl);
  MeshLoader loader;
  const auto a = loader.load(file, Vec3::Constant(0.001));
  const auto b = loader.load(dir.path() / "." / "tetra_mm.stl", Vec3::Constant(0.001));
  const auto c = loader.load(file, Vec3::Constant(0.002));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(loader.files_read(), 1u);
  EXPECT_EQ(loader.meshes_cached(), 2u);
  EXPECT_EQ(loader.cache_hits(), 1u);
  expect_box(bounds(*c), Vec3::Zero(), Vec3(2, 2, 2));
}

TEST(MeshLoader, ErrorsNameTheFile) {
  ScratchDir dir;
  const auto missing = dir.path() / "missing.stl";
  const auto garbage = dir.write("garbage.dae", "this is not collada");
  const auto empty = dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  for (const auto& [file, words] : std::vector<std::pair<fs::path, std::string>>{
           {missing, "does not exist"}, {garbage, "assimp"}, {empty, ""}}) {
    try {
      read_mesh(file);
      ADD_FAILURE() << "no LoadError for " << file;
    } catch (const LoadError& e) {
      EXPECT_EQ(e.file(), file.string());
      EXPECT_THAT(e.message(), HasSubstr(words));
      EXPECT_THAT(std::string(e.what()), HasSubstr(file.filename().string()));
    }
  }
}

TEST(MeshLoader, RealWarehouseShelfIsInMetres) {
  HEMURO_REQUIRE_REALDATA("small_warehouse");
  const auto models = test::realdata_dir() / "small_warehouse" / "models";
  const auto shelf = read_mesh(models / "aws_robomaker_warehouse_ShelfD_01" / "meshes" /
                               "aws_robomaker_warehouse_ShelfD_01_collision.DAE");
  EXPECT_EQ(shelf->triangles.size(), 48u);
  // A pallet-rack shelf of 3.92 x 0.88 x 2.64 m standing on the floor (the file is in centimetres).
  const auto box = bounds(*shelf);
  EXPECT_NEAR(box.sizes().x(), 3.918, 0.01);
  EXPECT_NEAR(box.sizes().y(), 0.880, 0.01);
  EXPECT_NEAR(box.sizes().z(), 2.613, 0.01);
  EXPECT_NEAR(box.min().z(), 0.029, 0.01);
  const auto walls = read_mesh(models / "aws_robomaker_warehouse_WallB_01" / "meshes" /
                               "aws_robomaker_warehouse_WallB_01_collision.DAE");
  EXPECT_NEAR(bounds(*walls).sizes().x(), 13.98, 0.02);
  EXPECT_NEAR(bounds(*walls).sizes().y(), 20.91, 0.02);
}

} // namespace
} // namespace hemuro::physics
