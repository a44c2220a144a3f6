#pragma once
// Human-readable summaries of loaded assets, printed by `hemuro check-model`
// and `hemuro check-world` (in the spirit of check_urdf and gz sdf -k).

#include "physics/robot_geometry.hpp"
#include "physics/static_world.hpp"

#include <string>

namespace hemuro::physics {

// Links (mass, collision shapes), joints (type, parent -> child), the link tree,
// total mass, triangles, extent, footprint radius and the warnings.
std::string describe(const RobotGeometry& robot);

// Shapes (kind, origin, triangles, bounds), extent, named positions and the warnings.
std::string describe(const StaticWorld& world);

} // namespace hemuro::physics
