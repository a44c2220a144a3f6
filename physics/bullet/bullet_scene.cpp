#include "physics/bullet/bullet_scene.hpp"

#include "physics/bullet/bullet_convert.hpp"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <spdlog/spdlog.h>

#include <map>

namespace hemuro::physics {
namespace {

using detail::to_bt;

constexpr double kHullMargin = 0.002;     // [m] Bullet adds this around convex hulls
constexpr int kMaxHullVertices = 64;      // moving meshes are reduced to hulls this small

std::unique_ptr<btCollisionShape> convex_primitive(const Shape& shape) {
  switch (shape.kind) {
  case ShapeKind::box:
    return std::make_unique<btBoxShape>(to_bt(Vec3(shape.size / 2.0)));
  case ShapeKind::cylinder:
    return std::make_unique<btCylinderShapeZ>(btVector3(btScalar(shape.size.x()), btScalar(shape.size.x()),
                                                        btScalar(shape.size.z() / 2.0)));
  case ShapeKind::sphere:
    return std::make_unique<btSphereShape>(btScalar(shape.size.x()));
  default:
    return nullptr;
  }
}

} // namespace

std::shared_ptr<const StaticScene> StaticScene::of(const CompiledWorld& world) {
  return world.scene([&] { return std::make_shared<const StaticScene>(world.world_ptr()); });
}

StaticScene::StaticScene(std::shared_ptr<const StaticWorld> world) : world_(std::move(world)) {
  std::map<const TriangleMesh*, const btCollisionShape*> mesh_shapes; // repeated models share one BVH
  for (std::size_t i = 0; i < world_->shapes.size(); ++i) {
    const Shape& shape = world_->shapes[i];
    Entry entry;
    entry.pose = shape.pose;
    entry.shape_index = i;
    switch (shape.kind) {
    case ShapeKind::plane: {
      const double norm = shape.size.norm();
      if (norm < 1e-12) continue;
      shapes_.push_back(std::make_unique<btStaticPlaneShape>(to_bt(Vec3(shape.size / norm)),
                                                             btScalar(shape.plane_offset / norm)));
      entry.floor = true;
      break;
    }
    case ShapeKind::mesh: {
      if (!shape.mesh || shape.mesh->triangles.empty()) continue;
      auto known = mesh_shapes.find(shape.mesh.get());
      if (known != mesh_shapes.end()) {
        entry.shape = known->second;
        entries_.push_back(entry);
        continue;
      }
      const TriangleMesh& mesh = *shape.mesh;
      btIndexedMesh indexed;
      indexed.m_numTriangles = static_cast<int>(mesh.triangles.size());
      indexed.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(mesh.triangles.data());
      indexed.m_triangleIndexStride = sizeof(mesh.triangles[0]);
      indexed.m_numVertices = static_cast<int>(mesh.vertices.size());
      indexed.m_vertexBase = reinterpret_cast<const unsigned char*>(mesh.vertices.data());
      indexed.m_vertexStride = sizeof(mesh.vertices[0]);
      indexed.m_vertexType = PHY_FLOAT;
      auto array = std::make_unique<btTriangleIndexVertexArray>();
      array->addIndexedMesh(indexed, PHY_INTEGER);
      shapes_.push_back(std::make_unique<btBvhTriangleMeshShape>(array.get(), true, true));
      meshes_.push_back(std::move(array));
      mesh_shapes[shape.mesh.get()] = shapes_.back().get();
      break;
    }
    default:
      shapes_.push_back(convex_primitive(shape));
      break;
    }
    entry.shape = shapes_.back().get();
    entries_.push_back(entry);
  }
}

StaticScene::~StaticScene() = default;

RobotShape make_robot_shape(const BodySpec& body, double floor_clearance) {
  RobotShape out;
  auto compound = std::make_unique<btCompoundShape>(true, 0);
  const RobotGeometry* geometry = body.geometry.get();
  bool any = false;
  if (geometry && !geometry->extent.isEmpty()) {
    const double lift = floor_clearance - geometry->extent.min().z();
    Eigen::Isometry3d raise = Eigen::Isometry3d::Identity();
    raise.translation().z() = lift;
    for (const LinkGeometry& link : geometry->links) {
      for (const Shape& shape : link.collisions) {
        std::unique_ptr<btCollisionShape> part;
        if (shape.kind == ShapeKind::mesh) {
          if (!shape.mesh || shape.mesh->vertices.empty()) continue;
          btConvexHullShape full;
          for (const Eigen::Vector3f& v : shape.mesh->vertices) full.addPoint(btVector3(v.x(), v.y(), v.z()), false);
          full.recalcLocalAabb();
          full.setMargin(0);
          auto hull = std::make_unique<btConvexHullShape>();
          if (shape.mesh->vertices.size() > kMaxHullVertices) {
            btShapeHull reducer(&full);
            reducer.buildHull(0);
            for (int i = 0; i < reducer.numVertices(); ++i) hull->addPoint(reducer.getVertexPointer()[i], false);
          } else {
            for (int i = 0; i < full.getNumPoints(); ++i) hull->addPoint(full.getUnscaledPoints()[i], false);
          }
          hull->recalcLocalAabb();
          hull->setMargin(btScalar(kHullMargin));
          part = std::move(hull);
        } else {
          part = convex_primitive(shape);
        }
        if (!part) continue;
        compound->addChildShape(to_bt(raise * shape.pose), part.get());
        out.parts.push_back(std::move(part));
        any = true;
      }
    }
  }
  out.top = robot_top(body, floor_clearance);
  if (!any) {
    const double length = std::max(body.height - floor_clearance, 0.01);
    auto cylinder = std::make_unique<btCylinderShapeZ>(
      btVector3(btScalar(body.radius), btScalar(body.radius), btScalar(length / 2.0)));
    btTransform centre = btTransform::getIdentity();
    centre.setOrigin(btVector3(0, 0, btScalar(floor_clearance + length / 2.0)));
    compound->addChildShape(centre, cylinder.get());
    out.parts.push_back(std::move(cylinder));
  }
  out.shape = std::move(compound);
  return out;
}

double robot_top(const BodySpec& body, double floor_clearance) {
  const RobotGeometry* geometry = body.geometry.get();
  bool any = false;
  if (geometry && !geometry->extent.isEmpty())
    for (const LinkGeometry& link : geometry->links)
      for (const Shape& shape : link.collisions)
        any = any || (shape.kind == ShapeKind::mesh ? shape.mesh && !shape.mesh->vertices.empty()
                                                    : shape.kind != ShapeKind::plane);
  if (any) return geometry->extent.max().z() + floor_clearance - geometry->extent.min().z();
  return floor_clearance + std::max(body.height - floor_clearance, 0.01);
}

} // namespace hemuro::physics
