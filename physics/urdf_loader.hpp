#pragma once
// Loads a robot's collision geometry from a URDF at the zero joint
// configuration. Implausible inertias, links without collision and missing
// inertials are tolerated with warnings (RobotGeometry::warnings, and logged);
// malformed XML, no links, an unknown package or a missing mesh throw LoadError.
// A .xacro file, or a URDF that uses xacro, is expanded first (physics/xacro.hpp);
// a name that still holds ${...} or $(...) is a LoadError, never a link.

#include "physics/robot_geometry.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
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

// The same, with the values of the xacro's arguments ($(arg name), over its xacro:arg defaults).
std::shared_ptr<const RobotGeometry> load_urdf(const std::filesystem::path& file,
                                               const std::vector<std::filesystem::path>& package_paths,
                                               MeshLoader& meshes, const std::map<std::string, std::string>& xacro_args);

} // namespace hemuro::physics
