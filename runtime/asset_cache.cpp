#include "runtime/asset_cache.hpp"

#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/uri_resolver.hpp"
#include "physics/world_cache.hpp"
#include "physics/world_loader.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

namespace hemuro::runtime {

namespace fs = std::filesystem;

AssetCache::AssetCache() : meshes_(std::make_shared<physics::MeshLoader>()) {}
AssetCache::~AssetCache() = default;

template <class T, class Load>
T AssetCache::once(Loads<T>& loads, const std::string& key, Load load) {
  std::promise<T> promise;
  std::shared_future<T> result;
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

AssetCache::World AssetCache::world(const config::WorldSpec& spec) {
  std::string key = spec.file + "|" + spec.waypoints;
  for (const auto& p : spec.model_paths) key += "|" + p;
  return once(worlds_, key, [&] {
    physics::WorldLoadOptions options;
    for (const auto& p : spec.model_paths) options.model_paths.emplace_back(p);
    if (!spec.waypoints.empty()) options.waypoints_file = fs::path(spec.waypoints);
    options.meshes = meshes_;
    if (const auto folder = physics::world_cache_folder()) {
      auto loaded = physics::load_compiled_world(spec.file, options, *folder);
      // Loaded from its file, the loader logged the world's warnings; from the cache, they are said again.
      if (loaded.from_cache)
        for (const auto& w : loaded.world->world().warnings) spdlog::warn("{}: {}", spec.file, w);
      return World{std::move(loaded.world), loaded.from_cache, loaded.cache_file};
    }
    return World{physics::compile_world(physics::load_world(spec.file, options)), false, {}};
  });
}

std::shared_ptr<const physics::RobotGeometry> AssetCache::urdf(const std::string& file,
                                                               const std::vector<std::string>& package_paths,
                                                               const std::map<std::string, std::string>& xacro_args) {
  std::string key = file;
  for (const auto& p : package_paths) key += "|" + p;
  for (const auto& [name, value] : xacro_args) key += "|" + name + ":=" + value;
  return once(urdfs_, key, [&] {
    const fs::path urdf = file;
    const auto paths = physics::robot_package_paths(urdf, {package_paths.begin(), package_paths.end()});
    return std::shared_ptr<const physics::RobotGeometry>{physics::load_urdf(urdf, paths, *meshes_, xacro_args)};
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
