#pragma once
// Bullet collision shapes: those of a StaticWorld, built once per compiled
// world and shared read-only by every run that uses it, and those of a robot body.

#include "physics/body.hpp"
#include "physics/compiled_world.hpp"
#include "physics/static_world.hpp"

#include <memory>
#include <vector>

class btCollisionShape;
class btTriangleIndexVertexArray;

namespace hemuro::physics {

class StaticScene {
public:
  struct Entry {
    const btCollisionShape* shape = nullptr;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); // world frame
    bool floor = false;           // a plane: never an obstacle, never counted as a contact
    std::size_t shape_index = 0;  // into StaticWorld::shapes
  };

  // The scene of `world`, built on its first use and kept by it.
  static std::shared_ptr<const StaticScene> of(const CompiledWorld& world);

  explicit StaticScene(std::shared_ptr<const StaticWorld> world);
  ~StaticScene();
  StaticScene(const StaticScene&) = delete;
  StaticScene& operator=(const StaticScene&) = delete;

  const StaticWorld& world() const { return *world_; }
  const std::vector<Entry>& entries() const { return entries_; }

private:
  std::shared_ptr<const StaticWorld> world_;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> meshes_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<Entry> entries_;
};

// A robot's collision shape in its pose frame (origin on the floor under the
// base, +X forward): the URDF's collision primitives, moving meshes as convex
// hulls, or a cylinder of radius x height; lifted so that its lowest point is
// `floor_clearance` above the pose.
struct RobotShape {
  std::unique_ptr<btCollisionShape> shape;
  std::vector<std::unique_ptr<btCollisionShape>> parts;
  double top = 0.0; // [m] highest point above the pose
};
RobotShape make_robot_shape(const BodySpec& body, double floor_clearance);
// RobotShape::top without building the shape.
double robot_top(const BodySpec& body, double floor_clearance);

} // namespace hemuro::physics
