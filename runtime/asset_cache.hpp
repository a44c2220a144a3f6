#pragma once
// Worlds and robot bodies loaded once for many runs (a batch): keyed by the
// files they come from, shared read-only (std::shared_ptr<const ...>) by
// every run and thread. Thread-safe: different files load at the same time,
// a second asker of a file being loaded waits for it.

#include "config/scenario.hpp"
#include "physics/compiled_world.hpp"
#include "physics/robot_geometry.hpp"

#include <cstddef>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace hemuro::physics {
class MeshLoader;
}

namespace hemuro::runtime {

class AssetCache {
public:
  AssetCache();
  ~AssetCache();

  struct World {
    std::shared_ptr<const physics::CompiledWorld> world;
    bool from_cache = false;            // read from its compiled form on disk
    std::filesystem::path cache_file;   // that form's file ("" when none)
  };
  // The world a scenario names (its file, model paths and waypoints file), loaded on first use,
  // through the compiled-world cache on disk unless HEMURO_CACHE_DIR=off. Throws physics::LoadError.
  World world(const config::WorldSpec& spec);
  // A URDF's collision geometry, loaded on first use; `package://` is looked up in `package_paths`,
  // beside the file and on ROS_PACKAGE_PATH (physics::robot_package_paths); a xacro is expanded with
  // `xacro_args`. Throws physics::LoadError.
  std::shared_ptr<const physics::RobotGeometry> urdf(const std::string& file,
                                                     const std::vector<std::string>& package_paths = {},
                                                     const std::map<std::string, std::string>& xacro_args = {});

  std::size_t world_loads() const;  // worlds read from their files
  std::size_t urdf_loads() const;   // URDFs read from their files

private:
  template <class T>
  using Loads = std::map<std::string, std::shared_future<T>>;
  template <class T, class Load>
  T once(Loads<T>& loads, const std::string& key, Load load);

  mutable std::mutex mutex_;
  std::shared_ptr<physics::MeshLoader> meshes_;  // thread-safe itself
  Loads<World> worlds_;
  Loads<std::shared_ptr<const physics::RobotGeometry>> urdfs_;
};

} // namespace hemuro::runtime
