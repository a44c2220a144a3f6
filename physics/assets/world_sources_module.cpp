// The world_sources module's entry (physics/assets/world_sources_module.hpp).
#include "physics/assets/world_sources_module.hpp"

#include "modules/module_entry.hpp"
#include "physics/assets/assimp_import.hpp"

namespace {
const hemuro::physics::WorldSourcesModule table{&hemuro::physics::load_world, &hemuro::physics::import_with_assimp};
}

HEMURO_MODULE_ENTRY(table)
