#pragma once
// Planned path lengths for one robot body over a compiled world, without a run:
// read-only and thread-safe, so that a robot prices its bids itself and every run
// and thread of a process shares what it derives (the compiled world's maps and
// goal distance fields). The kinematic backend's paths are straight lines; the
// Bullet backend's ground paths are the grid planner's routes down shared goal
// fields, the same lengths World::estimate_path gives; flights through geometry
// are the world's to estimate (nothing here).

#include "physics/body.hpp"
#include "physics/compiled_world.hpp"
#include "physics/world.hpp"

#include <memory>
#include <optional>

namespace hemuro::physics {

class RouteOracle {
public:
  virtual ~RouteOracle() = default;
  // The length from -> to (a ground robot when !airborne); nothing: only a World can tell.
  virtual std::optional<PathEstimate> estimate(const Vec3& from, const Vec3& to, bool airborne) const = 0;
};

enum class Backend { kinematic, bullet };

std::shared_ptr<const RouteOracle> make_route_oracle(std::shared_ptr<const CompiledWorld> world, const BodySpec& body,
                                                     Backend backend, BulletOptions options = {});

} // namespace hemuro::physics
