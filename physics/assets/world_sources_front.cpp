// load_world() and import_with_assimp() in the `hemuro` command: from the world_sources module
// (physics/assets/world_sources_module.hpp), so that libsdformat and assimp (and the regular
// expressions their static initialisers compile) are loaded only by a process that reads a world's
// source files or a mesh through assimp, never by a run of a compiled world.
#include "physics/assets/world_sources_module.hpp"

#include "modules/module.hpp"
#include "physics/assets/assimp_import.hpp"
#include "physics/load_error.hpp"

namespace hemuro::physics {

namespace {

// The module, or a LoadError naming the file that needs it.
const WorldSourcesModule& world_sources(const std::filesystem::path& file, const char* what) {
  try {
    return modules::table<WorldSourcesModule>("world_sources", what);
  } catch (const modules::ModuleError& e) {
    throw LoadError(file.string(), "", e.what());
  }
}

} // namespace

std::shared_ptr<const StaticWorld> load_world(const std::filesystem::path& file, const WorldLoadOptions& options) {
  return world_sources(file, "reading an SDF world (libsdformat)").load_world(file, options);
}

std::shared_ptr<TriangleMesh> import_with_assimp(const std::filesystem::path& file, const AssetLimits& limits) {
  return world_sources(file, "reading a mesh through assimp").import_with_assimp(file, limits);
}

} // namespace hemuro::physics
