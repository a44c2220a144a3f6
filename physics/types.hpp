#pragma once
// Basic geometric types of the physics layer. Units: metres, radians, seconds;
// frames: world frame unless a field says otherwise. Z is up.

#include <Eigen/Geometry>

namespace hemuro::physics {

using Vec3 = Eigen::Vector3d;

// Planar pose of a robot base plus its height above the world origin.
struct Pose {
  Vec3 position = Vec3::Zero(); // world frame [m]
  double yaw = 0.0;             // heading about +Z [rad]
};

} // namespace hemuro::physics
