#pragma once
// Reads collision meshes (STL ascii and binary, Collada, OBJ) with assimp into
// TriangleMesh: triangulated, identical vertices joined, every node's
// transformation applied (which for Collada includes its <unit meter=...>, so
// the result is in metres), then an extra per-axis scale.

#include "physics/shapes.hpp"

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

namespace hemuro::physics {

// Reads `file` once, uncached. Throws LoadError naming the file when it is
// missing, unreadable, rejected by assimp or holds no triangles.
std::shared_ptr<const TriangleMesh> read_mesh(const std::filesystem::path& file, const Vec3& scale = Vec3::Ones());

// A cache of meshes by (file, scale), so that a world with many identical
// shelves reads each file once. Thread-safe.
class MeshLoader {
public:
  std::shared_ptr<const TriangleMesh> load(const std::filesystem::path& file, const Vec3& scale = Vec3::Ones());

  std::size_t files_read() const;     // distinct files read through assimp
  std::size_t meshes_cached() const;  // distinct (file, scale) pairs
  std::size_t cache_hits() const;     // loads answered from the cache

private:
  using Key = std::tuple<std::string, double, double, double>;
  std::shared_ptr<const TriangleMesh> unscaled(const std::string& file);

  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> files_;
  std::map<Key, std::shared_ptr<const TriangleMesh>> scaled_;
  std::size_t hits_ = 0;
};

// The mesh scaled per axis in its own frame (a negative determinant flips the winding).
std::shared_ptr<const TriangleMesh> scale_mesh(const TriangleMesh& mesh, const Vec3& scale);

} // namespace hemuro::physics
