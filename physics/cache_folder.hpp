#pragma once
// Where hemuro keeps what it derives from its inputs and may throw away at any
// time: compiled worlds and the files of Gazebo's built-in models. The first of
//   $HEMURO_CACHE_DIR, $XDG_CACHE_HOME/hemuro, $HOME/.cache/hemuro, <temp dir>/hemuro-cache.

#include <filesystem>
#include <string>

namespace hemuro::physics {

std::filesystem::path default_cache_folder();

// Writes `content` to `file` through a temporary file in the same folder and a rename,
// so that a reader never sees a partial file. Returns false (and leaves no temporary
// file) when the folder cannot be written.
bool write_file_atomically(const std::filesystem::path& file, const std::string& content);

} // namespace hemuro::physics
