#pragma once
// Sizes of collision shapes placed in a frame: axis-aligned bounds, planar
// reach from an axis and reach from a point. Planes are unbounded and have none.

#include "physics/shapes.hpp"

#include <vector>

namespace hemuro::physics {

// Bounds of `shape` placed at frame * shape.pose, in the frame's parent [m]; empty for a plane.
Eigen::AlignedBox3d shape_bounds(const Shape& shape, const Eigen::Isometry3d& frame = Eigen::Isometry3d::Identity());

// Largest distance of any point of the placed shape from the parent frame's Z axis [m]; 0 for a plane.
double planar_reach(const Shape& shape, const Eigen::Isometry3d& frame = Eigen::Isometry3d::Identity());

// Points whose convex hull contains the placed shape projected to the parent frame's XY plane; none for a plane.
void planar_points(const Shape& shape, std::vector<Eigen::Vector2d>& out,
                   const Eigen::Isometry3d& frame = Eigen::Isometry3d::Identity());

// Largest distance of any point of the placed shape from `centre` (parent frame) [m]; 0 for a plane.
double reach_from(const Shape& shape, const Vec3& centre, const Eigen::Isometry3d& frame = Eigen::Isometry3d::Identity());

} // namespace hemuro::physics
