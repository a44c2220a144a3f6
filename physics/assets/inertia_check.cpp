#include "physics/assets/inertia_check.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <cmath>

namespace hemuro::physics {

std::vector<std::string> check_inertia(const InertiaCheckInput& body) {
  std::vector<std::string> problems;
  if (!(body.mass > 0)) problems.push_back(fmt::format("mass {:g} kg is not positive", body.mass));

  const Eigen::Matrix3d& i = body.inertia;
  if (!i.allFinite()) {
    problems.push_back("inertia has non-finite entries");
    return problems;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(i);
  const Eigen::Vector3d moments = solver.eigenvalues(); // ascending
  const double scale = std::max(moments.cwiseAbs().maxCoeff(), 1e-300);
  if (moments[0] <= 1e-12 * scale) {
    problems.push_back(fmt::format("inertia is not positive definite (principal moments {:g}, {:g}, {:g} kg m^2)",
                                   moments[0], moments[1], moments[2]));
    return problems;
  }
  // Ascending order: only the largest can exceed the sum of the other two.
  if (moments[2] > (moments[0] + moments[1]) * (1 + 1e-6))
    problems.push_back(fmt::format(
        "principal moments {:g}, {:g}, {:g} kg m^2 violate the triangle inequality", moments[0], moments[1],
        moments[2]));

  if (body.mass > 0 && body.reach > 0) {
    const double most = body.mass * body.reach * body.reach;
    if (moments[2] > inertia_size_tolerance * most)
      problems.push_back(fmt::format(
          "largest principal moment {:g} kg m^2 is {:.3g} times the most a body of {:g} kg within {:.3g} m of "
          "its centre of mass can have ({:g} kg m^2)",
          moments[2], moments[2] / most, body.mass, body.reach, most));
  }
  return problems;
}

} // namespace hemuro::physics
