#include "runtime/asset_cache.hpp"

#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/world_loader.hpp"

#include <filesystem>

namespace hemuro::runtime {

namespace fs = std::filesystem;

AssetCache::AssetCache() : meshes_(std::make_shared<physics::MeshLoader>()) {}
AssetCache::~AssetCache() = default;

template <class T, class Load>
std::shared_ptr<const T> AssetCache::once(Loads<T>& loads, const std::string& key, Load load) {
  std::promise<std::shared_ptr<const T>> promise;
  std::shared_future<std::shared_ptr<const T>> result;
  {
    std::lock_guard lock{mutex_};
    auto [it, fresh] = loads.try_emplace(key);
    if (fresh) it->second = promise.get_future().share();
    else return it->second.get();  // rethrows what its load threw
    result = it->second;
  }
  try {
    promise.set_value(load());
  } catch (...) {
    promise.set_exception(std::current_exception());
  }
  return result.get();
}

std::shared_ptr<const physics::StaticWorld> AssetCache::world(const config::WorldSpec& spec) {
  std::string key = spec.file + "|" + spec.waypoints;
  for (const auto& p : spec.model_paths) key += "|" + p;
  return once(worlds_, key, [&] {
    physics::WorldLoadOptions options;
    for (const auto& p : spec.model_paths) options.model_paths.emplace_back(p);
    if (!spec.waypoints.empty()) options.waypoints_file = fs::path(spec.waypoints);
    options.meshes = meshes_;
    return physics::load_world(spec.file, options);
  });
}

std::shared_ptr<const physics::RobotGeometry> AssetCache::urdf(const std::string& file) {
  return once(urdfs_, file, [&] {
    const fs::path urdf = file;
    return physics::load_urdf(urdf, {urdf.parent_path(), urdf.parent_path().parent_path()}, *meshes_);
  });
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
