#pragma once
// A world as the runs use it: the StaticWorld, plus what is derived from it
// once and shared read-only by every run of the process: occupancy grids and
// distance fields per robot slab, the inflated maps per robot footprint, and the
// backend's collision scene. It replaces caches that used to be function
// statics; the prepared run holds it, and the world cache (world_cache.hpp)
// stores it on disk. Derived parts are built on first use, under a lock.

#include "physics/asset_limits.hpp"
#include "physics/static_world.hpp"

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

namespace hemuro::physics {

class OccupancyGrid;
struct GroundMap;
class StaticScene;
class GoalField;
class RoadMap;
class RoadField;

// A horizontal slice of the world that a ground robot's body sweeps [m].
struct SlabSpec {
  double z_min = 0.05, z_max = 0.3, resolution = 0.05, padding = 0.5;
};

struct SlabGrids {
  SlabSpec slab;
  std::shared_ptr<const OccupancyGrid> obstacles;     // static geometry in the slab
  std::shared_ptr<const std::vector<float>> distance; // [m] from each cell centre to the nearest obstacle cell
};

class CompiledWorld {
public:
  explicit CompiledWorld(std::shared_ptr<const StaticWorld> world);
  ~CompiledWorld();
  CompiledWorld(const CompiledWorld&) = delete;
  CompiledWorld& operator=(const CompiledWorld&) = delete;

  const StaticWorld& world() const { return *world_; }
  const std::shared_ptr<const StaticWorld>& world_ptr() const { return world_; }

  // The grids of `slab`: stored ones, or rasterised now and kept. Throws LoadError
  // naming the world when the grid would exceed max_grid_cells.
  std::shared_ptr<const SlabGrids> slab_grids(const SlabSpec& slab) const;
  // The map of a robot whose free cells keep `clearance` [m] off the geometry in `slab`; with a `polygon`
  // (a footprint, convex, counter-clockwise, pose frame), of a robot that keeps the polygon `clearance` off it.
  std::shared_ptr<const GroundMap> ground_map(const SlabSpec& slab, double clearance, double snap_distance,
                                              const std::vector<Eigen::Vector2d>& polygon = {}) const;
  // The distance field of `goal` (a cell of `map`, one of this world's maps), built by `build` on first
  // use and kept for every run and thread, the least recently used dropped past max_field_bytes. Two
  // threads asking for the same field at once build it once.
  std::shared_ptr<const GoalField> goal_field(const std::shared_ptr<const GroundMap>& map, int x, int y,
                                              const std::function<std::shared_ptr<const GoalField>()>& build) const;
  // The road map of a large `map` (navigation/road_map.hpp), built by `build` on first use and kept.
  std::shared_ptr<const RoadMap> road_map(const std::shared_ptr<const GroundMap>& map,
                                          const std::function<std::shared_ptr<const RoadMap>()>& build) const;
  // The road field of the goal cell (x, y) over `roads`, kept like goal fields (in the same budget).
  std::shared_ptr<const RoadField> road_field(const std::shared_ptr<const RoadMap>& roads, int x, int y,
                                              const std::function<std::shared_ptr<const RoadField>()>& build) const;
  // The backend's scene, built by `build` on first use and kept.
  std::shared_ptr<const StaticScene> scene(const std::function<std::shared_ptr<const StaticScene>()>& build) const;

  // What the world cache stores and restores.
  std::vector<std::shared_ptr<const SlabGrids>> all_slab_grids() const;
  void add_slab_grids(std::shared_ptr<const SlabGrids> grids);
  struct MapSpec {
    SlabSpec slab;
    double clearance = 0.0, snap_distance = 0.0;
    std::vector<Eigen::Vector2d> polygon; // empty: a round footprint
  };
  std::vector<MapSpec> all_map_specs() const;

  static constexpr std::size_t max_grid_cells = 64'000'000; // one slab: 1 byte + 4 bytes of distance per cell
  static constexpr std::size_t max_field_bytes = 512u << 20; // goal fields kept at once

private:
  using SlabKey = std::tuple<long, long, long, long>;              // z_min, z_max, resolution, padding [um]
  using MapKey = std::tuple<SlabKey, long, long, std::vector<long>>; // + clearance, snap, polygon [um]
  static SlabKey key_of(const SlabSpec& slab);

  std::shared_ptr<const StaticWorld> world_;
  mutable std::mutex mutex_;
  mutable std::map<SlabKey, std::shared_ptr<const SlabGrids>> grids_;
  mutable std::map<MapKey, std::pair<MapSpec, std::shared_ptr<const GroundMap>>> maps_;
  mutable std::shared_ptr<const StaticScene> scene_;
  mutable std::map<const GroundMap*, std::shared_ptr<const RoadMap>> roads_;
  // Goal and road fields, by what they lie on (a map or a road map) and their goal cell.
  using AnyField = std::shared_ptr<const void>;
  AnyField field(const void* over, int x, int y, const std::function<std::pair<AnyField, std::size_t>()>& build) const;
  template <typename Field>
  std::shared_ptr<const Field> typed_field(const void* over, int x, int y,
                                           const std::function<std::shared_ptr<const Field>()>& build) const;
  struct FieldSlot {
    std::shared_future<AnyField> field;
    std::uint64_t last_use = 0;
    std::size_t bytes = 0;
  };
  using FieldKey = std::tuple<const void*, int, int>;
  mutable std::mutex field_mutex_;
  mutable std::map<FieldKey, FieldSlot> fields_;
  mutable std::size_t field_bytes_ = 0;
  mutable std::uint64_t field_uses_ = 0;
};

// A world compiled on the spot, with nothing derived yet.
std::shared_ptr<const CompiledWorld> compile_world(std::shared_ptr<const StaticWorld> world);

} // namespace hemuro::physics
