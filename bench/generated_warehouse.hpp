#pragma once
// The generated 100 m x 100 m warehouse of bench_scale (and of the tests that measure the ground
// planner at that scale): walls all round, rows of shelves 1 m deep and 8 m long every 5 m, with a
// cross aisle every 10 m.

#include "physics/static_world.hpp"

#include <memory>
#include <string>

namespace hemuro::bench {

constexpr double kWarehouseSide = 100.0;  // [m]
constexpr double kWarehouseRowPitch = 5.0; // [m] shelf rows every 5 m, aisles between

inline std::shared_ptr<const physics::StaticWorld> generated_warehouse() {
  auto w = std::make_shared<physics::StaticWorld>();
  w->name = "generated_warehouse";
  physics::Shape floor;
  floor.kind = physics::ShapeKind::plane;
  floor.size = physics::Vec3::UnitZ();
  floor.origin = "floor";
  w->shapes.push_back(floor);
  w->extent.setEmpty();
  const auto box = [&](const physics::Vec3& low, const physics::Vec3& high, std::string origin) {
    physics::Shape shape;
    shape.kind = physics::ShapeKind::box;
    shape.size = high - low;
    shape.pose.translation() = (low + high) / 2.0;
    shape.origin = std::move(origin);
    w->extent.extend(low);
    w->extent.extend(high);
    w->shapes.push_back(std::move(shape));
  };
  constexpr double wall = 0.2, height = 3.0;
  box({-wall, -wall, 0}, {kWarehouseSide + wall, 0, height}, "south wall");
  box({-wall, kWarehouseSide, 0}, {kWarehouseSide + wall, kWarehouseSide + wall, height}, "north wall");
  box({-wall, 0, 0}, {0, kWarehouseSide, height}, "west wall");
  box({kWarehouseSide, 0, 0}, {kWarehouseSide + wall, kWarehouseSide, height}, "east wall");
  for (double y = kWarehouseRowPitch; y < kWarehouseSide - 1e-9; y += kWarehouseRowPitch)
    for (double x = 5.0; x < kWarehouseSide; x += 10.0)
      box({x - 4.0, y - 0.5, 0.0}, {x + 4.0, y + 0.5, 2.0},
          "shelf at (" + std::to_string(x) + ", " + std::to_string(y) + ")");
  return w;
}

} // namespace hemuro::bench
