#include "physics/assets/assimp_import.hpp"

#include "physics/assets/collada_fix.hpp"
#include "physics/assets/file_guard.hpp"
#include "physics/assets/importer_guard.hpp"
#include "physics/load_error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <array>
#include <utility>
#include <vector>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void too_many_triangles(const fs::path& file, std::size_t count, const AssetLimits& limits) {
  throw LoadError(file.string(), "",
                  fmt::format("mesh has more than {} triangles ({} so far), the limit for one collision mesh; "
                              "decimate it (e.g. MeshLab's quadric edge collapse, Blender's Decimate modifier)",
                              limits.max_mesh_triangles, count));
}

// Every node's meshes in the scene frame, walked without recursion (a hostile file may nest deeply).
void append_scene(const fs::path& file, const aiScene& scene, TriangleMesh& out, std::size_t& skipped_primitives,
                  const AssetLimits& limits) {
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> open{{scene.mRootNode, aiMatrix4x4()}};
  while (!open.empty()) {
    auto [node, parent] = open.back();
    open.pop_back();
    const aiMatrix4x4 transform = parent * node->mTransformation;
    const bool mirrored = transform.Determinant() < 0;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene.mNumMeshes)
        throw LoadError(file.string(), fmt::format("node '{}'", node->mName.C_Str()), "refers to a mesh that does not exist");
      const aiMesh& mesh = *scene.mMeshes[node->mMeshes[m]];
      const std::string where = fmt::format("mesh {} '{}'", node->mMeshes[m], mesh.mName.C_Str());
      if (out.triangles.size() + mesh.mNumFaces > limits.max_mesh_triangles)
        too_many_triangles(file, out.triangles.size() + mesh.mNumFaces, limits);
      const auto first = static_cast<std::uint32_t>(out.vertices.size());
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D p = transform * mesh.mVertices[v];
        const Eigen::Vector3f point(p.x, p.y, p.z);
        if (!point.allFinite())
          throw LoadError(file.string(), fmt::format("{} / vertex {}", where, v),
                          "vertex is not finite (NaN or infinity); re-export the mesh");
        out.vertices.push_back(point);
      }
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) {
          ++skipped_primitives; // points and lines carry no collision surface
          continue;
        }
        std::array<std::uint32_t, 3> t{};
        for (int corner = 0; corner < 3; ++corner) {
          if (face.mIndices[corner] >= mesh.mNumVertices)
            throw LoadError(file.string(), fmt::format("{} / face {}", where, f),
                            fmt::format("vertex index {} is out of range (the mesh has {} vertices)",
                                        face.mIndices[corner], mesh.mNumVertices));
          t[corner] = first + face.mIndices[corner];
        }
        if (mirrored) std::swap(t[1], t[2]);
        out.triangles.push_back(t);
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) open.emplace_back(node->mChildren[c], transform);
  }
}

} // namespace

std::shared_ptr<TriangleMesh> import_with_assimp(const fs::path& file, const AssetLimits& limits) {
  check_file(file, limits.max_other_mesh_bytes, "mesh");
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true); // as Gazebo places it
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Only positions matter for collision: without the other components, vertices join by position.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_RemoveComponent | aiProcess_Triangulate |
                         aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;
  const aiScene* scene = nullptr;
  if (lower_extension(file) == ".dae") {
    std::string xml = read_text_file(file, limits.max_other_mesh_bytes, "mesh");
    if (const std::size_t fixed = strip_collada_color_whitespace(xml))
      spdlog::debug("{}: {} <color> values with leading whitespace normalised (assimp 5.2 bug)", file.string(), fixed);
    check_collada_arrays(file.string(), xml);
    scene = importer.ReadFileFromMemory(xml.data(), xml.size(), flags, "dae");
  } else if (lower_extension(file) == ".ply") {
    const std::string bytes = read_text_file(file, limits.max_other_mesh_bytes, "mesh");
    check_ply(file.string(), bytes, limits.max_mesh_triangles);
    scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, "ply");
  } else {
    scene = importer.ReadFile(file.string(), flags);
  }
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw LoadError(file.string(), "", std::string("assimp cannot read the mesh: ") + importer.GetErrorString());

  auto mesh = std::make_shared<TriangleMesh>();
  std::size_t skipped = 0;
  append_scene(file, *scene, *mesh, skipped, limits);
  if (skipped > 0) spdlog::warn("{}: ignored {} point/line primitives", file.string(), skipped);
  return mesh;
}

} // namespace hemuro::physics
