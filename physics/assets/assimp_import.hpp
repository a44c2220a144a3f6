#pragma once
// Meshes in every format but binary STL, through assimp (mesh_loader.hpp reads binary STL itself). In the
// `hemuro` command this is the world_sources module's (modules/module.hpp), so that assimp is loaded only
// by a process that reads such a mesh.

#include "physics/asset_limits.hpp"
#include "physics/shapes.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <string>

namespace hemuro::physics {

// Throws LoadError naming the file as read_mesh does (mesh_loader.hpp).
std::shared_ptr<TriangleMesh> import_with_assimp(const std::filesystem::path& file, const AssetLimits& limits);

// ".dae" for Mesh.DAE.
inline std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

} // namespace hemuro::physics
