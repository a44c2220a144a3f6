#pragma once
// Bounds on what the asset loaders (URDF, meshes, SDF worlds) accept, so that a
// hostile or broken file ends in a LoadError naming it instead of a crash, a
// hang or an exhausted machine. Every loader takes its limits from here; the
// figures are stated in docs/scenario-format.md, "Limits" / "Assets".

#include <cstddef>
#include <cstdint>

namespace hemuro::physics {

struct AssetLimits {
  // Any XML file (URDF, SDF world, model.sdf) [bytes] and how deeply its elements may nest.
  std::uintmax_t max_xml_bytes = 64ull << 20;
  std::size_t max_xml_depth = 256;
  // URDF: links and joints.
  std::size_t max_urdf_links = 10'000;
  // Meshes: a binary STL is read by hemuro itself (about 30 bytes of memory per triangle);
  // other formats go through assimp, which needs far more per triangle, hence their smaller bound.
  std::uintmax_t max_binary_stl_bytes = 1ull << 30;      // room for 21 million triangles
  std::uintmax_t max_other_mesh_bytes = 256ull << 20;
  std::size_t max_mesh_triangles = 20'000'000;           // one mesh file
  std::size_t max_world_triangles = 40'000'000;          // all collision meshes of a world (distinct meshes)
  // SDF worlds: model instances (nested ones included) and distinct models parsed by libsdformat.
  std::size_t max_world_models = 100'000;
  // Coordinates: a size or scale must be finite and positive; a position farther than this
  // from the origin is absurd (warned about, kept out of the extent) [m].
  double absurd_distance = 1.0e5;
};

// The limits every loader uses unless a caller passes others (tests pass smaller ones).
inline const AssetLimits& default_asset_limits() {
  static const AssetLimits limits;
  return limits;
}

} // namespace hemuro::physics
