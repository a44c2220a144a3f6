#pragma once
// Follows every <include> of an SDF world before libsdformat reads it: each
// URI resolved (Gazebo's built-in models where nothing else serves it), each
// included file checked against AssetLimits, an unknown or self-recursive
// include reported naming the file that has it (libsdformat 12 drops both
// silently inside included models).

#include "physics/asset_limits.hpp"
#include "physics/uri_resolver.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hemuro::physics {

struct IncludeWalk {
  std::map<std::string, std::filesystem::path> resolved; // include URI as written -> folder or file
  std::vector<std::filesystem::path> files;             // every XML file read, the world first
  std::size_t includes = 0;                             // <include> elements followed
  // Includes that nothing serves: libsdformat reports those of the world file itself, and
  // drops those inside included models without a word.
  struct Unresolved {
    std::filesystem::path file;
    std::string element, reason;
  };
  std::vector<Unresolved> unresolved;
};

// Throws LoadError(including file, "<include> at XML line N", ...) for a self-recursive include.
// Malformed XML is left for libsdformat to report.
IncludeWalk walk_includes(const std::filesystem::path& world_file, const UriResolver& resolver,
                          const AssetLimits& limits);

// The SDF file of a model folder: the first <sdf> of its model.config, else model.sdf.
std::filesystem::path model_sdf_file(const std::filesystem::path& folder);

} // namespace hemuro::physics
