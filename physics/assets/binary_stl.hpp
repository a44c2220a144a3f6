#pragma once
// Binary STL read in bounded memory: 50-byte triangle records streamed in
// blocks, identical vertices joined by their exact bit pattern.

#include "physics/asset_limits.hpp"
#include "physics/shapes.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>

namespace hemuro::physics {

// Whether a file of `size` bytes whose header records `count` triangles is a binary STL.
bool is_binary_stl(const std::filesystem::path& file, std::uintmax_t size);

// Throws LoadError naming the file for a truncated file, more triangles than
// limits.max_mesh_triangles or a non-finite vertex.
std::shared_ptr<TriangleMesh> read_binary_stl(const std::filesystem::path& file, const AssetLimits& limits);

} // namespace hemuro::physics
