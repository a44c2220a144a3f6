#include "physics/compiled_world.hpp"

#include "physics/load_error.hpp"
#include "physics/navigation/grid_planner.hpp"
#include "physics/navigation/occupancy_grid.hpp"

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
                                                           double snap_distance) const {
  const auto grids = slab_grids(slab);
  std::lock_guard lock(mutex_);
  auto& entry = maps_[{key_of(slab), micrometres(clearance), micrometres(snap_distance)}];
  if (!entry.second) {
    entry.first = MapSpec{slab, clearance, snap_distance};
    entry.second = GroundMap::build(grids->obstacles, grids->distance, clearance, snap_distance);
  }
  return entry.second;
}

std::shared_ptr<const GoalField> CompiledWorld::goal_field(
  const std::shared_ptr<const GroundMap>& map, int x, int y,
  const std::function<std::shared_ptr<const GoalField>()>& build) const {
  const FieldKey key{map.get(), x, y};
  std::promise<std::shared_ptr<const GoalField>> promise;
  std::shared_future<std::shared_ptr<const GoalField>> mine;
  {
    std::lock_guard lock(field_mutex_);
    auto [it, fresh] = fields_.try_emplace(key);
    it->second.last_use = ++field_uses_;
    if (!fresh) {
      auto field = it->second.field;
      return field.get();  // waits while another thread builds it
    }
    mine = promise.get_future().share();
    it->second.field = mine;
  }
  std::shared_ptr<const GoalField> field;
  try {
    field = build();
  } catch (...) {
    std::lock_guard lock(field_mutex_);
    fields_.erase(key);
    promise.set_exception(std::current_exception());
    throw;
  }
  promise.set_value(field);
  std::lock_guard lock(field_mutex_);
  if (auto it = fields_.find(key); it != fields_.end()) {
    it->second.bytes = field->bytes();
    field_bytes_ += it->second.bytes;
  }
  // Runs that still use a dropped field keep it alive; the next asker builds it again.
  while (field_bytes_ > max_field_bytes && fields_.size() > 1) {
    auto oldest = fields_.end();
    for (auto it = fields_.begin(); it != fields_.end(); ++it)
      if (it->second.bytes > 0 && (oldest == fields_.end() || it->second.last_use < oldest->second.last_use)) oldest = it;
    if (oldest == fields_.end()) break;
    field_bytes_ -= oldest->second.bytes;
    fields_.erase(oldest);
  }
  return field;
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
