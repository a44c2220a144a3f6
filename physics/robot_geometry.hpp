#pragma once
// A robot body as loaded once from its URDF: links, joints and collision
// shapes at the zero joint configuration. Immutable and shared.

#include "physics/shapes.hpp"

#include <string>
#include <vector>

namespace hemuro::physics {

struct LinkGeometry {
  std::string name;
  double mass = 0.0;                              // [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); // about the link's centre of mass [kg m^2]
  std::vector<Shape> collisions;                  // Shape::pose is in the robot's root-link frame
};

struct JointGeometry {
  std::string name;
  std::string type;   // "fixed", "continuous", "revolute", "prismatic", "floating", "planar"
  std::string parent; // link names
  std::string child;
};

struct RobotGeometry {
  std::string name;                 // the URDF's robot name
  std::string source_file;
  std::string root_link;
  std::vector<LinkGeometry> links;  // in file order
  std::vector<JointGeometry> joints;
  double total_mass = 0.0;          // [kg]
  Eigen::AlignedBox3d extent;       // of all collision shapes, root-link frame [m]
  double footprint_radius = 0.0;    // max planar distance of any collision point from the root origin [m]
  std::vector<Eigen::Vector2d> footprint; // the collision shapes projected to the floor: their convex hull, counter-clockwise, root-link frame [m]
  std::vector<std::string> warnings;
};

} // namespace hemuro::physics
