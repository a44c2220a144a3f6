#pragma once
// Gazebo's built-in models that nearly every published world includes, known
// without the user supplying them: model://ground_plane (a plane at z = 0) and
// model://sun (a light, no collision). A model of the same name on a search
// path takes precedence, as in Gazebo.

#include <filesystem>
#include <optional>
#include <string>

namespace hemuro::physics {

// The folder of the built-in model `name`, written on first use under the cache
// folder; nullopt for any other name (or when no folder can be written).
std::optional<std::filesystem::path> builtin_model(const std::string& name);

} // namespace hemuro::physics
