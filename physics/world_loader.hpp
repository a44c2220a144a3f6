#pragma once
// Loads a world's static collision geometry from an SDF/.world file with
// libsdformat 12, plus its named positions from a YAML file beside it.

#include "physics/asset_limits.hpp"
#include "physics/static_world.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace hemuro::physics {

class MeshLoader;

struct WorldLoadOptions {
  // Searched in order for model://NAME (Gazebo's GAZEBO_MODEL_PATH convention: P/NAME/...).
  // After them: GAZEBO_MODEL_PATH, GZ_SIM_RESOURCE_PATH, IGN_GAZEBO_RESOURCE_PATH (and
  // ROS_PACKAGE_PATH for package://), then <world dir>/models and <world dir>/../models when
  // they exist; Gazebo's built-in sun and ground_plane when nothing else serves them.
  std::vector<std::filesystem::path> model_paths;
  // Named positions; default: <world stem>.waypoints.yaml beside the world file, when it exists.
  std::optional<std::filesystem::path> waypoints_file;
  // Mesh cache shared between loads (it carries the AssetLimits); null: one for this load only.
  std::shared_ptr<MeshLoader> meshes;
  bool use_environment = true;
  // Models that differ only in name and pose are read by libsdformat once (world_instancing.hpp).
  bool share_repeated_models = true;
};

// Every collision of every model (nested ones too) as a Shape posed in the world
// frame. Throws LoadError naming the file and element for malformed SDF, an
// unresolvable or self-recursive include, failing collision meshes (all of them
// in one error) or a bad waypoints file; tolerable problems (invalid inertia on
// static models, a reserved world name, absurd poses) become StaticWorld::warnings.
std::shared_ptr<const StaticWorld> load_world(const std::filesystem::path& file, const WorldLoadOptions& options = {});

} // namespace hemuro::physics
