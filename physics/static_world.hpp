#pragma once
// A world as loaded once from its description: static collision geometry and
// named positions. Runs share it read-only; what changes lives in a World.

#include "physics/shapes.hpp"

#include <map>
#include <string>
#include <vector>

namespace hemuro::physics {

struct StaticWorld {
  std::string name;                       // e.g. "hospital"
  std::string source_file;                // the SDF/.world file it was loaded from ("" for the empty world)
  std::vector<Shape> shapes;              // static geometry; Shape::pose is in the world frame
  std::map<std::string, Vec3> waypoints;  // named positions, world frame [m] (floor height for ground goals)
  Eigen::AlignedBox3d extent;             // bounds of all non-plane shapes [m]; empty for the empty world
  std::vector<std::string> warnings;      // what was tolerated while loading
  std::vector<std::string> input_files;   // every file it was read from: world, included models, meshes, waypoints

  std::size_t triangle_count() const;
};

// The empty plane: a floor at z = 0 and the given waypoints.
std::shared_ptr<const StaticWorld> make_empty_world(std::map<std::string, Vec3> waypoints);

} // namespace hemuro::physics
