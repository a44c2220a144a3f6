#pragma once
// Reads collision meshes (STL ascii and binary, Collada, OBJ, PLY, ...) into
// TriangleMesh: triangulated, identical vertices joined, every node's
// transformation applied (which for Collada includes its <unit meter=...>, so
// the result is in metres), then an extra per-axis scale. Binary STL is read
// by hemuro itself (a tenth of assimp's memory); the rest through assimp,
// validated (aiProcess_ValidateDataStructure) and checked again here: face
// indices in range, every vertex finite, counts within AssetLimits.

#include "physics/asset_limits.hpp"
#include "physics/shapes.hpp"

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

namespace hemuro::physics {

// Reads `file` once, uncached. Throws LoadError naming the file (and, where it
// helps, the fix) when it is missing, unreadable, too large, rejected by assimp,
// holds no triangles, an out-of-range index or a non-finite vertex, or when
// `scale` has a zero or non-finite component.
std::shared_ptr<const TriangleMesh> read_mesh(const std::filesystem::path& file, const Vec3& scale = Vec3::Ones(),
                                              const AssetLimits& limits = default_asset_limits());

// A cache of meshes by (file, scale), so that a world with many identical
// shelves reads each file once. Thread-safe.
class MeshLoader {
public:
  explicit MeshLoader(AssetLimits limits = default_asset_limits()) : limits_(limits) {}

  std::shared_ptr<const TriangleMesh> load(const std::filesystem::path& file, const Vec3& scale = Vec3::Ones());

  const AssetLimits& limits() const { return limits_; }
  std::size_t files_read() const;     // distinct files read
  std::size_t meshes_cached() const;  // distinct (file, scale) pairs
  std::size_t cache_hits() const;     // loads answered from the cache

private:
  using Key = std::tuple<std::string, double, double, double>;
  std::shared_ptr<const TriangleMesh> unscaled(const std::string& file);

  AssetLimits limits_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> files_;
  std::map<Key, std::shared_ptr<const TriangleMesh>> scaled_;
  std::size_t hits_ = 0;
};

// The mesh scaled per axis in its own frame (a negative determinant flips the winding).
std::shared_ptr<const TriangleMesh> scale_mesh(const TriangleMesh& mesh, const Vec3& scale);

// Throws LoadError(file, element, ...) unless every component of `scale` is finite and non-zero.
void check_mesh_scale(const Vec3& scale, const std::string& file, const std::string& element);

} // namespace hemuro::physics
