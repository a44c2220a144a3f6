#pragma once
// The world_sources module (libhemuro_world_sources.so, modules/module.hpp): worlds read from their
// SDF files (libsdformat) and meshes read through assimp. The `hemuro` command opens it only when it
// reads a world from its source (a compiled world, world_cache.hpp, needs neither library) or a mesh
// other than binary STL (world_sources_front.cpp); its entry is world_sources_module.cpp.

#include "physics/asset_limits.hpp"
#include "physics/shapes.hpp"
#include "physics/static_world.hpp"
#include "physics/world_loader.hpp"

#include <filesystem>
#include <memory>

namespace hemuro::physics {

struct WorldSourcesModule {
  std::shared_ptr<const StaticWorld> (*load_world)(const std::filesystem::path& file, const WorldLoadOptions& options);
  std::shared_ptr<TriangleMesh> (*import_with_assimp)(const std::filesystem::path& file, const AssetLimits& limits);
};

} // namespace hemuro::physics
