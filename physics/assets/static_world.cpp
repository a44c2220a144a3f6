#include "physics/static_world.hpp"

namespace hemuro::physics {

std::size_t StaticWorld::triangle_count() const {
  std::size_t count = 0;
  for (const auto& shape : shapes)
    if (shape.kind == ShapeKind::mesh && shape.mesh) count += shape.mesh->triangles.size();
  return count;
}

std::shared_ptr<const StaticWorld> make_empty_world(std::map<std::string, Vec3> waypoints) {
  auto world = std::make_shared<StaticWorld>();
  world->name = "empty";
  Shape floor;
  floor.kind = ShapeKind::plane;
  floor.size = Vec3::UnitZ();
  floor.plane_offset = 0.0;
  floor.origin = "floor";
  world->shapes.push_back(std::move(floor));
  world->waypoints = std::move(waypoints);
  return world;
}

} // namespace hemuro::physics
