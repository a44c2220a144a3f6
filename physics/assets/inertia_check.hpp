#pragma once
// Plausibility of a rigid body's mass and inertia, as robot descriptions get
// them wrong: a tensor that is not positive definite, principal moments that
// violate the triangle inequality, or moments no body of that mass and size
// can have.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hemuro::physics {

struct InertiaCheckInput {
  double mass = 0.0;                                  // [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre of mass [kg m^2]
  double reach = 0.0; // largest distance of the body's collision geometry from its centre of mass [m]; 0: unknown
};

// How far above mass * reach^2 (the most any body of that mass and reach can
// have) the largest principal moment may be before it is reported.
inline constexpr double inertia_size_tolerance = 10.0;

// The problems found, each a sentence; empty when the inertia is plausible.
std::vector<std::string> check_inertia(const InertiaCheckInput& body);

} // namespace hemuro::physics
