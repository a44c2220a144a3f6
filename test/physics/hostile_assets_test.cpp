// Broken and hostile robot descriptions and meshes (issue 9): each ends in a
// LoadError naming the file and the element, never a crash, a hang, a bare
// library message or a misleading warning; large legitimate ones load within
// AssetLimits. Every input is generated here, big ones at run time.

#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace hemuro::physics {
namespace {

using test::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

template <typename Load>
LoadError error_of(Load load) {
  try {
    load();
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError";
  return LoadError("", "", "");
}

std::string urdf(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "\n</robot>\n"; }
std::string box_link(const std::string& name) {
  return "<link name=\"" + name + "\"><collision><geometry><box size=\"1 1 1\"/></geometry></collision></link>\n";
}
std::string fixed_joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/></joint>\n";
}

LoadError urdf_error(const ScratchDir& dir, const std::string& text) {
  const fs::path file = dir.write("robot.urdf", text);
  LoadError e = error_of([&] { load_urdf(file, {}); });
  EXPECT_EQ(e.file(), file.string());
  return e;
}

struct Triangle {
  std::array<float, 9> v;
};
std::string binary_stl(const std::vector<Triangle>& triangles) {
  std::string out(80, '\0');
  const auto count = static_cast<std::uint32_t>(triangles.size());
  out.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles) {
    const float normal[3] = {0, 0, 1};
    out.append(reinterpret_cast<const char*>(normal), 12);
    out.append(reinterpret_cast<const char*>(t.v.data()), 36);
    out.append(2, '\0');
  }
  return out;
}

const char* ply_out_of_range = R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 1 0
3 0 1 99999
)";

// ---- meshes

TEST(HostileMesh, PlyFaceIndexOutOfRangeIsAnErrorNotACrash) {
  ScratchDir dir;
  const auto file = dir.write("bad.ply", ply_out_of_range);
  const LoadError e = error_of([&] { read_mesh(file); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_THAT(e.message(), HasSubstr("out of range"));
}

TEST(HostileMesh, PlyAsAUrdfCollisionNamesTheUrdfTheLinkAndTheMesh) {
  ScratchDir dir;
  dir.write("bad.ply", ply_out_of_range);
  const LoadError e = urdf_error(
    dir, urdf("<link name=\"base\"><collision><geometry><mesh filename=\"bad.ply\"/></geometry></collision></link>"));
  EXPECT_EQ(e.element(), "link 'base' / collision 0 / mesh");
  EXPECT_THAT(e.message(), AllOf(HasSubstr("bad.ply"), HasSubstr("out of range")));
}

TEST(HostileMesh, NonFiniteVerticesAreRejectedInBinaryStlAndThroughAssimp) {
  ScratchDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto stl = dir.write("nan.stl", binary_stl({{{0, 0, 0, 1, 0, 0, 0, 1, 0}}, {{0, 0, 0, nan, 0, 0, 0, 1, 0}}}));
  const LoadError a = error_of([&] { read_mesh(stl); });
  EXPECT_EQ(a.element(), "triangle 1");
  EXPECT_THAT(a.message(), HasSubstr("not finite"));

  const auto obj = dir.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
  const LoadError b = error_of([&] { read_mesh(obj); });
  EXPECT_EQ(b.file(), obj.string());
  EXPECT_THAT(b.message(), HasSubstr("not finite"));
}

TEST(HostileMesh, ZeroOrNonFiniteScaleIsRejected) {
  ScratchDir dir;
  const auto stl = dir.write("t.stl", binary_stl({{{0, 0, 0, 1, 0, 0, 0, 1, 0}}}));
  EXPECT_THAT(error_of([&] { read_mesh(stl, Vec3(0, 1, 1)); }).message(), HasSubstr("non-zero"));
  EXPECT_THAT(error_of([&] { read_mesh(stl, Vec3(1, NAN, 1)); }).message(), HasSubstr("finite"));
  const LoadError e = urdf_error(dir, urdf("<link name=\"base\"><collision><geometry><mesh filename=\"t.stl\" "
                                           "scale=\"0 1 1\"/></geometry></collision></link>"));
  EXPECT_EQ(e.element(), "link 'base' / collision 0 / mesh");
}

TEST(HostileMesh, TruncatedBinaryStlIsAnError) {
  ScratchDir dir;
  std::string text = binary_stl({{{0, 0, 0, 1, 0, 0, 0, 1, 0}}, {{0, 0, 0, 1, 0, 0, 0, 1, 0}}});
  // Claims 1000 triangles: not a binary STL by its size, and not valid ASCII STL either.
  const std::uint32_t claimed = 1000;
  std::memcpy(text.data() + 80, &claimed, 4);
  const auto file = dir.write("short.stl", text);
  const LoadError e = error_of([&] { read_mesh(file); });
  EXPECT_EQ(e.file(), file.string());
}

TEST(HostileMesh, MoreTrianglesThanTheLimitIsAnErrorWithTheFix) {
  // The same limit as a 10-million-triangle STL against the default (bench_world_load measures that one).
  ScratchDir dir;
  std::vector<Triangle> many;
  for (int i = 0; i < 2000; ++i) many.push_back({{float(i), 0, 0, float(i) + 1, 0, 0, float(i), 1, 0}});
  const auto file = dir.write("many.stl", binary_stl(many));
  AssetLimits limits;
  limits.max_mesh_triangles = 1000;
  const LoadError e = error_of([&] { read_mesh(file, Vec3::Ones(), limits); });
  EXPECT_THAT(e.message(), AllOf(HasSubstr("2000 triangles"), HasSubstr("limit of 1000"), HasSubstr("decimate")));
  limits.max_mesh_triangles = 2000;
  EXPECT_EQ(read_mesh(file, Vec3::Ones(), limits)->triangles.size(), 2000u);
}

TEST(HostileMesh, LargeBinaryStlLoadsWithJoinedVertices) {
  // A 200 x 200 grid of squares: 80,000 triangles sharing 40,401 vertices.
  ScratchDir dir;
  std::vector<Triangle> grid;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const float a = float(x), b = float(y);
      grid.push_back({{a, b, 0, a + 1, b, 0, a + 1, b + 1, 0}});
      grid.push_back({{a, b, 0, a + 1, b + 1, 0, a, b + 1, 0}});
    }
  const auto mesh = read_mesh(dir.write("grid.stl", binary_stl(grid)));
  EXPECT_EQ(mesh->triangles.size(), 80000u);
  EXPECT_EQ(mesh->vertices.size(), 201u * 201u);
  for (const auto& t : mesh->triangles)
    for (auto i : t) ASSERT_LT(i, mesh->vertices.size());
}

TEST(HostileMesh, OversizedFileIsRefusedBeforeReading) {
  ScratchDir dir;
  const auto file = dir.write("big.obj", std::string(4096, '#'));
  AssetLimits limits;
  limits.max_other_mesh_bytes = 1024;
  limits.max_binary_stl_bytes = 1024;
  EXPECT_THAT(error_of([&] { read_mesh(file, Vec3::Ones(), limits); }).message(), HasSubstr("more than the limit"));
}

// ---- URDFs

TEST(HostileUrdf, NestedAMillionDeepIsAnErrorNotAStackOverflow) {
  ScratchDir dir;
  std::string text = "<robot name=\"r\"><link name=\"a\">";
  for (int i = 0; i < 1000000; ++i) text += "<x>";
  for (int i = 0; i < 1000000; ++i) text += "</x>";
  text += "</link></robot>";
  const LoadError e = urdf_error(dir, text);
  EXPECT_EQ(e.element(), "XML line 1");
  EXPECT_THAT(e.message(), HasSubstr("nest more than 256 deep"));
}

TEST(HostileUrdf, JointCycleThroughTheRootNamesAJoint) {
  ScratchDir dir;
  const LoadError e = urdf_error(dir, urdf(box_link("a") + box_link("b") + fixed_joint("j1", "a", "b") +
                                           fixed_joint("j2", "b", "a")));
  EXPECT_THAT(e.element(), HasSubstr("joint '"));
  EXPECT_THAT(e.message(), HasSubstr("cycle"));
}

TEST(HostileUrdf, RootWithACycleBelowItNamesTheLinkWithTwoParents) {
  ScratchDir dir;
  const LoadError e = urdf_error(dir, urdf(box_link("root") + box_link("a") + box_link("b") +
                                           fixed_joint("j0", "root", "a") + fixed_joint("j1", "a", "b") +
                                           fixed_joint("j2", "b", "a")));
  EXPECT_EQ(e.element(), "joint 'j2' (XML line 8)");
  EXPECT_THAT(e.message(), HasSubstr("link 'a' already has the parent joint 'j0'"));
}

TEST(HostileUrdf, DetachedJointCycleIsNamedNotMapAt) {
  ScratchDir dir;
  const LoadError e = urdf_error(dir, urdf(box_link("root") + box_link("b") + box_link("c") +
                                           fixed_joint("j1", "b", "c") + fixed_joint("j2", "c", "b")));
  EXPECT_THAT(e.element(), HasSubstr("joint 'j"));
  EXPECT_THAT(e.message(), AllOf(HasSubstr("cycle"), HasSubstr("not connected to the root link 'root'")));
}

TEST(HostileUrdf, UrdfdomsOwnErrorsAreNotDiscarded) {
  ScratchDir dir;
  const std::string box = "<collision><geometry><box size=\"1 1 1\"/></geometry></collision>";
  struct Case {
    std::string link_body, expected;
  } cases[] = {
    {"<inertial><mass value=\"heavy\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>" + box,
     "heavy"},
    {"<collision><geometry><sphere/></geometry></collision>", "radius"},
    {"<collision><origin xyz=\"nan 0 0\"/><geometry><box size=\"1 1 1\"/></geometry></collision>", "nan"},
    {"<collision><geometry><box size=\"inf 1 1\"/></geometry></collision>", "inf"},
    {"<inertial><mass value=\"1\"/><inertia ixx=\"nan\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>" + box,
     "ixx"},
    {"<collision><geometry><mesh filename=\"m.stl\" scale=\"1 nan 1\"/></geometry></collision>", "nan"},
  };
  for (const auto& c : cases) {
    const LoadError e = urdf_error(dir, urdf("<link name=\"base\">" + c.link_body + "</link>"));
    EXPECT_THAT(e.message(), AllOf(HasSubstr("urdfdom"), HasSubstr(c.expected), HasSubstr("base"))) << c.link_body;
    EXPECT_THAT(e.message(), ::testing::Not(HasSubstr("no <collision>")));
  }
}

TEST(HostileUrdf, NegativeOrZeroSizesAreErrors) {
  ScratchDir dir;
  EXPECT_THAT(urdf_error(dir, urdf("<link name=\"base\"><collision><geometry><box size=\"-1 1 1\"/></geometry></collision></link>"))
                .element(),
              "link 'base' / collision 0 / box");
  EXPECT_THAT(urdf_error(dir, urdf("<link name=\"base\"><collision><geometry><cylinder radius=\"0\" length=\"1\"/>"
                                   "</geometry></collision></link>"))
                .message(),
              HasSubstr("finite and positive"));
}

TEST(HostileUrdf, MoreLinksThanTheLimit) {
  ScratchDir dir;
  std::string body = box_link("l0");
  for (int i = 1; i <= 10000; ++i) body += box_link("l" + std::to_string(i)) + fixed_joint("j" + std::to_string(i), "l0", "l" + std::to_string(i));
  EXPECT_THAT(urdf_error(dir, urdf(body)).message(), HasSubstr("more than the limit of 10000"));
}

TEST(HostileUrdf, AVisualOnlyMeshNeverBlocksALoad) {
  ScratchDir dir;
  const auto file = dir.write("robot.urdf", urdf("<link name=\"base\"><visual><geometry><mesh filename=\"package://nowhere/"
                                                 "missing.dae\"/></geometry></visual>"
                                                 "<collision><geometry><box size=\"1 1 1\"/></geometry></collision></link>"));
  const auto robot = load_urdf(file, {});
  ASSERT_EQ(robot->links.size(), 1u);
  EXPECT_EQ(robot->links[0].collisions.size(), 1u);
}

} // namespace
} // namespace hemuro::physics
