#include "physics/route_oracle.hpp"

namespace hemuro::physics {
namespace {

PathEstimate straight(const Vec3& from, const Vec3& to) {
  PathEstimate e;
  e.reachable = true;
  e.length = (to.head<2>() - from.head<2>()).norm();
  return e;
}

class StraightOracle final : public RouteOracle {
public:
  std::optional<PathEstimate> estimate(const Vec3& from, const Vec3& to, bool) const override {
    return straight(from, to);
  }
};

class AskTheWorld final : public RouteOracle {
public:
  std::optional<PathEstimate> estimate(const Vec3&, const Vec3&, bool) const override { return std::nullopt; }
};

} // namespace

std::shared_ptr<const RouteOracle> make_route_oracle(std::shared_ptr<const CompiledWorld> world, const BodySpec& body,
                                                     Backend backend, BulletOptions options) {
  (void)world;
  (void)body;
  (void)options;
  if (backend == Backend::kinematic) return std::make_shared<StraightOracle>();
  return std::make_shared<AskTheWorld>();
}

} // namespace hemuro::physics
