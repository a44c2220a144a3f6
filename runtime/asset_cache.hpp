#pragma once
// Worlds and robot bodies loaded once for many runs (a batch): keyed by the
// files they come from, shared read-only (std::shared_ptr<const ...>) by
// every run and thread. Thread-safe: different files load at the same time,
// a second asker of a file being loaded waits for it.

#include "config/scenario.hpp"
#include "physics/robot_geometry.hpp"
#include "physics/static_world.hpp"

#include <cstddef>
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

  // The world a scenario names (its file, model paths and waypoints file), loaded on first use.
  // Throws physics::LoadError.
  std::shared_ptr<const physics::StaticWorld> world(const config::WorldSpec& spec);
  // A URDF's collision geometry, loaded on first use. Throws physics::LoadError.
  std::shared_ptr<const physics::RobotGeometry> urdf(const std::string& file);

  std::size_t world_loads() const;  // worlds read from their files
  std::size_t urdf_loads() const;   // URDFs read from their files

private:
  template <class T>
  using Loads = std::map<std::string, std::shared_future<std::shared_ptr<const T>>>;
  template <class T, class Load>
  std::shared_ptr<const T> once(Loads<T>& loads, const std::string& key, Load load);

  mutable std::mutex mutex_;
  std::shared_ptr<physics::MeshLoader> meshes_;  // thread-safe itself
  Loads<physics::StaticWorld> worlds_;
  Loads<physics::RobotGeometry> urdfs_;
};

} // namespace hemuro::runtime
