#pragma once
// Compiled worlds on disk: a world compiled once to a compact binary form
// (collision shapes and triangles, named positions, warnings, the occupancy
// grids and distance fields the runs built) and loaded next time without
// libsdformat or assimp. An entry is found by a key of the world file and the
// options that decide what it loads, and used only when every input file
// still has the content (size and 64-bit hash) it had when compiled, with the
// same format version; it is written atomically (a temporary file, then a
// rename), so a reader never sees a partial one. A damaged or stale entry is
// a miss, never an error: the world is loaded from source and compiled again.
// docs/worlds.md, "Compiled worlds".

#include "physics/compiled_world.hpp"
#include "physics/world_loader.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace hemuro::physics {

constexpr std::uint32_t kCompiledWorldFormat = 2; // 2: maps of polygon footprints

// <cache folder>/worlds, or nullopt when HEMURO_CACHE_DIR is "off".
std::optional<std::filesystem::path> world_cache_folder();

struct CompiledWorldLoad {
  std::shared_ptr<CompiledWorld> world;
  bool from_cache = false;
  std::filesystem::path cache_file; // the entry read or written ("" when none could be written)
};

// The world from its entry in `folder` when one is current, else from source
// (then the entry is written). Throws LoadError as load_world does.
CompiledWorldLoad load_compiled_world(const std::filesystem::path& file, const WorldLoadOptions& options,
                                      const std::filesystem::path& folder);

// Where the entry of `file` loaded with `options` lives in `folder`.
std::filesystem::path compiled_world_file(const std::filesystem::path& file, const WorldLoadOptions& options,
                                          const std::filesystem::path& folder);

// Writes `world` (with every grid it holds now) as the entry `cache_file`; false when it cannot.
bool store_compiled_world(const CompiledWorld& world, const std::filesystem::path& cache_file);

// The binary form itself; decode returns null for anything that is not a current, intact entry
// or whose inputs changed.
std::string encode_compiled_world(const CompiledWorld& world);
std::shared_ptr<CompiledWorld> decode_compiled_world(const std::string& bytes);

// The 64-bit content hash used for the inputs (not cryptographic).
std::uint64_t content_hash(const std::string& bytes);

} // namespace hemuro::physics
