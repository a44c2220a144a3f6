#include "physics/mesh_loader.hpp"

#include "physics/assets/binary_stl.hpp"
#include "physics/assets/assimp_import.hpp"
#include "physics/assets/file_guard.hpp"
#include "physics/load_error.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <system_error>
#include <utility>
#include <vector>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

std::shared_ptr<TriangleMesh> import(const fs::path& file, const AssetLimits& limits) {
  const std::uintmax_t size = check_file(file, std::max(limits.max_binary_stl_bytes, limits.max_other_mesh_bytes), "mesh");
  auto mesh = lower_extension(file) == ".stl" && is_binary_stl(file, size) ? read_binary_stl(file, limits)
                                                                            : import_with_assimp(file, limits);
  if (mesh->triangles.empty()) throw LoadError(file.string(), "", "mesh holds no triangles");
  return mesh;
}

} // namespace

void check_mesh_scale(const Vec3& scale, const std::string& file, const std::string& element) {
  if (!scale.allFinite() || (scale.array() == 0.0).any())
    throw LoadError(file, element,
                    fmt::format("mesh scale ({}, {}, {}) must be finite and non-zero on every axis", scale.x(),
                                scale.y(), scale.z()));
}

std::shared_ptr<const TriangleMesh> scale_mesh(const TriangleMesh& mesh, const Vec3& scale) {
  auto out = std::make_shared<TriangleMesh>(mesh);
  const Eigen::Vector3f s = scale.cast<float>();
  for (auto& v : out->vertices) v = v.cwiseProduct(s);
  if (scale.prod() < 0)
    for (auto& t : out->triangles) std::swap(t[1], t[2]);
  return out;
}

std::shared_ptr<const TriangleMesh> read_mesh(const fs::path& file, const Vec3& scale, const AssetLimits& limits) {
  check_mesh_scale(scale, file.string(), "scale");
  auto mesh = import(file, limits);
  if (scale == Vec3::Ones()) return mesh;
  return scale_mesh(*mesh, scale);
}

std::shared_ptr<const TriangleMesh> MeshLoader::unscaled(const std::string& file) {
  if (auto it = files_.find(file); it != files_.end()) return it->second;
  std::shared_ptr<const TriangleMesh> mesh = import(file, limits_);
  files_.emplace(file, mesh);
  return mesh;
}

std::shared_ptr<const TriangleMesh> MeshLoader::load(const fs::path& file, const Vec3& scale) {
  check_mesh_scale(scale, file.string(), "scale");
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
