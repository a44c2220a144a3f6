#pragma once
// Named positions stored beside a world, as YAML:
//   waypoints:
//     Reception: [0.0, 2.0, 0.0]   # x, y, z in the world frame [m]

#include "physics/types.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace hemuro::physics {

// Throws LoadError naming the file and the entry (e.g. "waypoints/Reception")
// when the file is missing, is not YAML, or an entry is not three finite numbers.
std::map<std::string, Vec3> load_waypoints(const std::filesystem::path& file);

// Where a world's waypoints live by default: <stem>.waypoints.yaml beside it.
std::filesystem::path default_waypoints_file(const std::filesystem::path& world_file);

} // namespace hemuro::physics
