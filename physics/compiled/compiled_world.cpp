#include "physics/compiled_world.hpp"

#include "physics/load_error.hpp"
#include "physics/navigation/grid_planner.hpp"
#include "physics/navigation/occupancy_grid.hpp"
#include "physics/navigation/road_map.hpp"

#include <fmt/format.h>

#include <cmath>

namespace hemuro::physics {

namespace {
long micrometres(double metres) { return std::lround(metres * 1e6); }
} // namespace

CompiledWorld::CompiledWorld(std::shared_ptr<const StaticWorld> world) : world_(std::move(world)) {}
CompiledWorld::~CompiledWorld() = default;

CompiledWorld::SlabKey CompiledWorld::key_of(const SlabSpec& s) {
  return {micrometres(s.z_min), micrometres(s.z_max), micrometres(s.resolution), micrometres(s.padding)};
}

std::shared_ptr<const SlabGrids> CompiledWorld::slab_grids(const SlabSpec& slab) const {
  std::lock_guard lock(mutex_);
  auto& grids = grids_[key_of(slab)];
  if (grids) return grids;
  const Eigen::AlignedBox3d& extent = world_->extent;
  if (!extent.isEmpty()) {
    const double cells = std::ceil((extent.sizes().x() + 2 * slab.padding) / slab.resolution) *
                         std::ceil((extent.sizes().y() + 2 * slab.padding) / slab.resolution);
    if (!(cells <= double(max_grid_cells)))
      throw LoadError(world_->source_file, "occupancy grid",
                      fmt::format("the world's extent of {:.1f} x {:.1f} m needs {:.0f} cells of {} m, more than the "
                                  "limit of {}",
                                  extent.sizes().x(), extent.sizes().y(), cells, slab.resolution, max_grid_cells));
  }
  SlabRaster raster;
  raster.z_min = slab.z_min;
  raster.z_max = slab.z_max;
  raster.resolution = slab.resolution;
  raster.padding = slab.padding;
  auto built = std::make_shared<SlabGrids>();
  built->slab = slab;
  auto obstacles = std::make_shared<const OccupancyGrid>(rasterise_slab(*world_, raster));
  built->distance = std::make_shared<const std::vector<float>>(obstacle_distance(*obstacles));
  built->obstacles = std::move(obstacles);
  grids = std::move(built);
  return grids;
}

std::shared_ptr<const GroundMap> CompiledWorld::ground_map(const SlabSpec& slab, double clearance,
                                                           double snap_distance,
                                                           const std::vector<Eigen::Vector2d>& polygon) const {
  const auto grids = slab_grids(slab);
  std::vector<long> corners;
  for (const auto& p : polygon) corners.insert(corners.end(), {micrometres(p.x()), micrometres(p.y())});
  std::lock_guard lock(mutex_);
  auto& entry = maps_[{key_of(slab), micrometres(clearance), micrometres(snap_distance), std::move(corners)}];
  if (!entry.second) {
    entry.first = MapSpec{slab, clearance, snap_distance, polygon};
    entry.second = polygon.empty()
                     ? GroundMap::build(grids->obstacles, grids->distance, clearance, snap_distance)
                     : GroundMap::build(grids->obstacles, grids->distance, Footprint::hull(polygon), clearance, snap_distance);
  }
  return entry.second;
}

template <typename Field>
std::shared_ptr<const Field> CompiledWorld::typed_field(const void* over, int x, int y,
                                                        const std::function<std::shared_ptr<const Field>()>& build) const {
  return std::static_pointer_cast<const Field>(field(over, x, y, [&] {
    auto built = build();
    const std::size_t bytes = built->bytes();
    return std::make_pair(AnyField(std::move(built)), bytes);
  }));
}

std::shared_ptr<const GoalField> CompiledWorld::goal_field(
  const std::shared_ptr<const GroundMap>& map, int x, int y,
  const std::function<std::shared_ptr<const GoalField>()>& build) const {
  return typed_field<GoalField>(map.get(), x, y, build);
}

std::shared_ptr<const RoadField> CompiledWorld::road_field(
  const std::shared_ptr<const RoadMap>& roads, int x, int y,
  const std::function<std::shared_ptr<const RoadField>()>& build) const {
  return typed_field<RoadField>(roads.get(), x, y, build);
}

CompiledWorld::AnyField CompiledWorld::field(const void* over, int x, int y,
                                             const std::function<std::pair<AnyField, std::size_t>()>& build) const {
  const FieldKey key{over, x, y};
  std::promise<AnyField> promise;
  {
    std::lock_guard lock(field_mutex_);
    auto [it, fresh] = fields_.try_emplace(key);
    it->second.last_use = ++field_uses_;
    if (!fresh) {
      auto found = it->second.field;
      return found.get();  // waits while another thread builds it
    }
    it->second.field = promise.get_future().share();
  }
  std::pair<AnyField, std::size_t> built;
  try {
    built = build();
  } catch (...) {
    std::lock_guard lock(field_mutex_);
    fields_.erase(key);
    promise.set_exception(std::current_exception());
    throw;
  }
  promise.set_value(built.first);
  std::lock_guard lock(field_mutex_);
  if (auto it = fields_.find(key); it != fields_.end()) {
    it->second.bytes = built.second;
    field_bytes_ += built.second;
  }
  // Runs that still use a dropped field keep it alive; the next asker builds it again. Past the budget, the
  // least recently used go until an eighth of it is free, so that the scan for them is rare.
  if (field_bytes_ <= max_field_bytes) return built.first;
  while (field_bytes_ > max_field_bytes - max_field_bytes / 8 && fields_.size() > 1) {
    auto oldest = fields_.end();
    for (auto it = fields_.begin(); it != fields_.end(); ++it)
      if (it->second.bytes > 0 && (oldest == fields_.end() || it->second.last_use < oldest->second.last_use)) oldest = it;
    if (oldest == fields_.end()) break;
    field_bytes_ -= oldest->second.bytes;
    fields_.erase(oldest);
  }
  return built.first;
}

std::shared_ptr<const RoadMap> CompiledWorld::road_map(const std::shared_ptr<const GroundMap>& map,
                                                       const std::function<std::shared_ptr<const RoadMap>()>& build) const {
  std::lock_guard lock(mutex_);
  auto& roads = roads_[map.get()];
  if (!roads) roads = build();
  return roads;
}

std::shared_ptr<const StaticScene> CompiledWorld::scene(
  const std::function<std::shared_ptr<const StaticScene>()>& build) const {
  std::lock_guard lock(mutex_);
  if (!scene_) scene_ = build();
  return scene_;
}

std::vector<std::shared_ptr<const SlabGrids>> CompiledWorld::all_slab_grids() const {
  std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<const SlabGrids>> out;
  for (const auto& [key, grids] : grids_)
    if (grids) out.push_back(grids);
  return out;
}

void CompiledWorld::add_slab_grids(std::shared_ptr<const SlabGrids> grids) {
  std::lock_guard lock(mutex_);
  grids_[key_of(grids->slab)] = std::move(grids);
}

std::vector<CompiledWorld::MapSpec> CompiledWorld::all_map_specs() const {
  std::lock_guard lock(mutex_);
  std::vector<MapSpec> out;
  for (const auto& [key, entry] : maps_) out.push_back(entry.first);
  return out;
}

std::shared_ptr<const CompiledWorld> compile_world(std::shared_ptr<const StaticWorld> world) {
  return std::make_shared<const CompiledWorld>(std::move(world));
}

} // namespace hemuro::physics
