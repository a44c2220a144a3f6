#include "physics/mesh_loader.hpp"

#include "physics/load_error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <spdlog/spdlog.h>

#include <fstream>
#include <system_error>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, TriangleMesh& out,
                 std::size_t& skipped_primitives) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  const bool mirrored = transform.Determinant() < 0;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto first = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) {
        ++skipped_primitives; // points and lines carry no collision surface
        continue;
      }
      std::array<std::uint32_t, 3> t{first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]};
      if (mirrored) std::swap(t[1], t[2]);
      out.triangles.push_back(t);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    append_node(scene, *node.mChildren[c], transform, out, skipped_primitives);
}

std::shared_ptr<TriangleMesh> import(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw LoadError(file.string(), "", "mesh file does not exist");
  if (!fs::is_regular_file(file, ec)) throw LoadError(file.string(), "", "mesh path is not a regular file");
  if (!std::ifstream(file, std::ios::binary).good()) throw LoadError(file.string(), "", "mesh file cannot be read");

  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true); // as Gazebo places it
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Only positions matter for collision: without the other components, vertices join by position.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_RemoveComponent | aiProcess_Triangulate |
                                                              aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw LoadError(file.string(), "", std::string("assimp cannot read the mesh: ") + importer.GetErrorString());

  auto mesh = std::make_shared<TriangleMesh>();
  std::size_t skipped = 0;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), *mesh, skipped);
  if (skipped > 0) spdlog::warn("{}: ignored {} point/line primitives", file.string(), skipped);
  if (mesh->triangles.empty()) throw LoadError(file.string(), "", "mesh holds no triangles");
  return mesh;
}

} // namespace

std::shared_ptr<const TriangleMesh> scale_mesh(const TriangleMesh& mesh, const Vec3& scale) {
  auto out = std::make_shared<TriangleMesh>(mesh);
  const Eigen::Vector3f s = scale.cast<float>();
  for (auto& v : out->vertices) v = v.cwiseProduct(s);
  if (scale.prod() < 0)
    for (auto& t : out->triangles) std::swap(t[1], t[2]);
  return out;
}

std::shared_ptr<const TriangleMesh> read_mesh(const fs::path& file, const Vec3& scale) {
  auto mesh = import(file);
  if (scale == Vec3::Ones()) return mesh;
  return scale_mesh(*mesh, scale);
}

std::shared_ptr<const TriangleMesh> MeshLoader::unscaled(const std::string& file) {
  if (auto it = files_.find(file); it != files_.end()) return it->second;
  std::shared_ptr<const TriangleMesh> mesh = import(file);
  files_.emplace(file, mesh);
  return mesh;
}

std::shared_ptr<const TriangleMesh> MeshLoader::load(const fs::path& file, const Vec3& scale) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(file, ec);
  const std::string name = (ec ? file.lexically_normal() : canonical).string();
  const Key key{name, scale.x(), scale.y(), scale.z()};

  std::lock_guard lock(mutex_);
  if (auto it = scaled_.find(key); it != scaled_.end()) {
    ++hits_;
    return it->second;
  }
  auto base = unscaled(name);
  auto mesh = scale == Vec3::Ones() ? base : scale_mesh(*base, scale);
  scaled_.emplace(key, mesh);
  return mesh;
}

std::size_t MeshLoader::files_read() const {
  std::lock_guard lock(mutex_);
  return files_.size();
}

std::size_t MeshLoader::meshes_cached() const {
  std::lock_guard lock(mutex_);
  return scaled_.size();
}

std::size_t MeshLoader::cache_hits() const {
  std::lock_guard lock(mutex_);
  return hits_;
}

} // namespace hemuro::physics
