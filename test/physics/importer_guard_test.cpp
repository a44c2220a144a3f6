// The checks that keep malformed PLY and Collada files away from assimp's importers,
// which hang, crash or abort on them (issue 9): each gives a LoadError naming the file
// and the line, well-formed files pass, and every fuzzer finding loads as an error.

#include "physics/assets/importer_guard.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace hemuro::physics {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
const std::string triangle = header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

LoadError ply_error(const std::string& bytes) {
  try {
    check_ply("m.ply", bytes, 1000);
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError for:\n" << bytes;
  return LoadError("", "", "");
}

std::string binary_triangle(bool little, int last_index) {
  std::string out = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
                    " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* value, std::size_t n) {
    unsigned char bytes[8];
    std::memcpy(bytes, value, n);
    for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<char>(bytes[little ? i : n - 1 - i]));
  };
  const float coords[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (float c : coords) put(&c, 4);
  out.push_back(3);
  const int indices[3] = {0, 1, last_index};
  for (int i : indices) put(&i, 4);
  return out;
}

TEST(PlyCheck, WellFormedAsciiAndBinaryFilesPass) {
  EXPECT_NO_THROW(check_ply("m.ply", triangle, 1000));
  EXPECT_NO_THROW(check_ply("m.ply", binary_triangle(true, 2), 1000));
  EXPECT_NO_THROW(check_ply("m.ply", binary_triangle(false, 2), 1000));
  std::ifstream in(test::source_dir() / "test/fuzz/corpus/mesh/tetra.ply", std::ios::binary);
  const std::string tetra{std::istreambuf_iterator<char>(in), {}};
  ASSERT_GT(tetra.size(), 1u);
  EXPECT_NO_THROW(check_ply("tetra.ply", tetra.substr(1), 1000)); // a fuzz seed: its first byte picks the format
}

TEST(PlyCheck, HeaderErrorsNameTheLine) {
  EXPECT_THAT(ply_error("plx\n").what(), HasSubstr("does not start with 'ply'"));
  const LoadError before = ply_error("ply\nformat ascii 1.0\nproperty float x\nend_header\n");
  EXPECT_EQ(before.element(), "line 3");
  EXPECT_THAT(before.message(), HasSubstr("'property' before any 'element'"));
  EXPECT_THAT(ply_error(std::string("ply\nformat ascii 1\0\0 \n", 21)).message(), HasSubstr("not printable"));
  EXPECT_THAT(ply_error("ply\nformat ascii 1.0\nelement vertex 3\n").message(), HasSubstr("without 'end_header'"));
  EXPECT_THAT(ply_error("ply\nformat ascii 1.0\nelement vertex 2000\nend_header\n").message(), HasSubstr("limit of 1000"));
  EXPECT_THAT(ply_error("ply\nformat ebcdic 1.0\nend_header\n").message(), HasSubstr("unknown format"));
  EXPECT_THAT(ply_error("ply\nelement vertex 1\nend_header\n").message(), HasSubstr("before any 'format'"));
  EXPECT_THAT(ply_error("ply\nformat ascii 1.0\nproperty\n").message(), HasSubstr("before any 'element'"));
}

TEST(PlyCheck, BodyErrorsNameTheLineAndTheElement) {
  const LoadError range = ply_error(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_EQ(range.element(), "line 13");
  EXPECT_THAT(range.message(), HasSubstr("vertex index 3 is out of range (the file has 3 vertices)"));
  EXPECT_THAT(ply_error(header + "0 0 0\n1 0 0\n").message(), HasSubstr("ends after 2 of the 3 'vertex' instances"));
  EXPECT_THAT(ply_error(header + "0 0 0\n1 p 0\n0 1 0\n3 0 1 2\n").message(), HasSubstr("'p' is not a number"));
  EXPECT_THAT(ply_error(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n").message(), HasSubstr("ends before property"));
  EXPECT_THAT(ply_error(header + "0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n").message(), HasSubstr("1 values more"));
  EXPECT_THAT(ply_error(header + "0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n").message(), HasSubstr("not a number"));
  EXPECT_THAT(ply_error(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n").message(), HasSubstr("not a whole number"));
  EXPECT_THAT(ply_error(binary_triangle(true, 3)).message(), HasSubstr("out of range"));
  EXPECT_THAT(ply_error(binary_triangle(false, -1)).message(), HasSubstr("out of range"));
  const std::string cut = binary_triangle(true, 2);
  EXPECT_THAT(ply_error(cut.substr(0, cut.size() - 2)).message(), HasSubstr("ends inside face 0"));
}

TEST(ColladaCheck, NumericArraysHoldNumbersOnly) {
  EXPECT_NO_THROW(check_collada_arrays("m.dae", "<float_array count=\"3\">1.5 -2e3 0</float_array><p>0 1 2</p>"
                                                "<param name=\"X\"/><phong/><vcount>3</vcount>"));
  try {
    check_collada_arrays("m.dae", "<mesh>\n<triangles>\n<p>0 p 2</p>");
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "m.dae");
    EXPECT_EQ(e.element(), "line 3");
    EXPECT_THAT(e.message(), HasSubstr("<p> holds 'p'"));
  }
  EXPECT_THROW(check_collada_arrays("m.dae", "<float_array>1 nan</float_array>"), LoadError);
  EXPECT_THROW(check_collada_arrays("m.dae", "<int_array>1 2.5</int_array>"), LoadError);
  EXPECT_THROW(check_collada_arrays("m.dae", "<p>1 2"), LoadError);
}

// The fuzzer's findings (test/fuzz/corpus/mesh/mesh_*.bin: the first byte picks the format)
// end in a LoadError through the mesh loader, not in a hang, crash or abort.
TEST(ImporterGuard, EveryFuzzerFindingIsALoadError) {
  const char* extensions[] = {"stl", "dae", "obj", "ply"};
  std::size_t findings = 0;
  for (const auto& entry : fs::directory_iterator(test::source_dir() / "test/fuzz/corpus/mesh")) {
    if (entry.path().filename().string().rfind("mesh_", 0) != 0) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    ASSERT_GT(bytes.size(), 1u);
    test::ScratchDir dir;
    const auto file = dir.write(std::string("finding.") + extensions[static_cast<unsigned char>(bytes[0]) % 4], bytes.substr(1));
    EXPECT_THROW(read_mesh(file), LoadError) << entry.path().filename();
    ++findings;
  }
  EXPECT_EQ(findings, 5u);
}

} // namespace
} // namespace hemuro::physics
