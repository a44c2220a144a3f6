#pragma once
// Collision geometry shared by worlds and robots. Immutable once loaded, shared
// by std::shared_ptr<const ...> between any number of runs.

#include "physics/types.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hemuro::physics {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;               // mesh frame, scaled to metres
  std::vector<std::array<std::uint32_t, 3>> triangles; // indices into vertices
};

enum class ShapeKind { box, cylinder, sphere, plane, mesh };

struct Shape {
  ShapeKind kind = ShapeKind::box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); // shape frame in its parent frame
  // box: full extents (x, y, z); cylinder: (radius, radius, length along local Z);
  // sphere: (radius, radius, radius); plane: normal (x, y, z) with offset in `plane_offset`.
  Vec3 size = Vec3::Zero();
  double plane_offset = 0.0;                  // plane: n . p = offset [m]
  std::shared_ptr<const TriangleMesh> mesh;   // mesh only, already scaled
  std::string origin;                         // where it came from, e.g. "model 'ShelfD_01' / link 'link' / collision 'c0'"
};

} // namespace hemuro::physics
