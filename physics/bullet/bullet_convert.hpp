#pragma once
// Conversions between the physics layer's Eigen types and Bullet's (single precision).

#include "physics/types.hpp"

#include <LinearMath/btTransform.h>

namespace hemuro::physics::detail {

inline btVector3 to_bt(const Vec3& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }
inline Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

inline btTransform to_bt(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.rotation();
  const btMatrix3x3 basis(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)), btScalar(r(1, 0)), btScalar(r(1, 1)),
                          btScalar(r(1, 2)), btScalar(r(2, 0)), btScalar(r(2, 1)), btScalar(r(2, 2)));
  return btTransform(basis, to_bt(Vec3(pose.translation())));
}

// A planar pose: yaw about +Z at the position.
inline btTransform to_bt(const Pose& pose) {
  return btTransform(btQuaternion(btVector3(0, 0, 1), btScalar(pose.yaw)), to_bt(pose.position));
}

} // namespace hemuro::physics::detail
