#pragma once
// Loads a world's static collision geometry from an SDF/.world file with
// libsdformat 12, plus its named positions from a YAML file beside it.

#include "physics/static_world.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace hemuro::physics {

class MeshLoader;

struct WorldLoadOptions {
  // Searched in order for model://NAME (Gazebo's GAZEBO_MODEL_PATH convention: P/NAME/...).
  // After them, <world dir>/models and <world dir>/../models are searched when they exist.
  std::vector<std::filesystem::path> model_paths;
  // Named positions; default: <world stem>.waypoints.yaml beside the world file, when it exists.
  std::optional<std::filesystem::path> waypoints_file;
  // Mesh cache shared between loads; null: one for this load only.
  std::shared_ptr<MeshLoader> meshes;
};

// Every collision of every model (nested ones too) as a Shape posed in the world
// frame. Throws LoadError naming the file and element for malformed SDF, an
// unresolvable model:// or mesh, or a bad waypoints file; tolerable problems
// (such as invalid inertia on static models) become StaticWorld::warnings.
std::shared_ptr<const StaticWorld> load_world(const std::filesystem::path& file, const WorldLoadOptions& options = {});

} // namespace hemuro::physics
