#pragma once
// Loads a robot's collision geometry from a URDF at the zero joint
// configuration. Implausible inertias, links without collision and missing
// inertials are tolerated with warnings (RobotGeometry::warnings, and logged);
// malformed XML, no links, an unknown package or a missing mesh throw LoadError.

#include "physics/robot_geometry.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace hemuro::physics {

class MeshLoader;

// package_paths: directories searched for package://pkg/... (D/pkg, or D itself named pkg).
std::shared_ptr<const RobotGeometry> load_urdf(const std::filesystem::path& file,
                                               const std::vector<std::filesystem::path>& package_paths);

// The same, reading meshes through a shared cache.
std::shared_ptr<const RobotGeometry> load_urdf(const std::filesystem::path& file,
                                               const std::vector<std::filesystem::path>& package_paths,
                                               MeshLoader& meshes);

} // namespace hemuro::physics
