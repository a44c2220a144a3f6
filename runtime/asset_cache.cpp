#include "runtime/asset_cache.hpp"

#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/world_loader.hpp"

#include <filesystem>

namespace hemuro::runtime {

namespace fs = std::filesystem;

AssetCache::AssetCache() : meshes_(std::make_shared<physics::MeshLoader>()) {}
AssetCache::~AssetCache() = default;

std::shared_ptr<const physics::StaticWorld> AssetCache::world(const config::WorldSpec& spec) {
  std::string key = spec.file + "|" + spec.waypoints;
  for (const auto& p : spec.model_paths) key += "|" + p;
  std::lock_guard lock{mutex_};
  if (auto it = worlds_.find(key); it != worlds_.end()) return it->second;
  physics::WorldLoadOptions options;
  for (const auto& p : spec.model_paths) options.model_paths.emplace_back(p);
  if (!spec.waypoints.empty()) options.waypoints_file = fs::path(spec.waypoints);
  options.meshes = meshes_;
  auto loaded = physics::load_world(spec.file, options);
  worlds_.emplace(key, loaded);
  return loaded;
}

std::shared_ptr<const physics::RobotGeometry> AssetCache::urdf(const std::string& file) {
  std::lock_guard lock{mutex_};
  if (auto it = urdfs_.find(file); it != urdfs_.end()) return it->second;
  const fs::path urdf = file;
  auto loaded = physics::load_urdf(urdf, {urdf.parent_path(), urdf.parent_path().parent_path()}, *meshes_);
  urdfs_.emplace(file, loaded);
  return loaded;
}

std::size_t AssetCache::world_loads() const {
  std::lock_guard lock{mutex_};
  return worlds_.size();
}

std::size_t AssetCache::urdf_loads() const {
  std::lock_guard lock{mutex_};
  return urdfs_.size();
}

} // namespace hemuro::runtime
