#include "physics/navigation/ground_navigation.hpp"

namespace hemuro::physics {
namespace {

class StraightNavigation final : public GroundNavigation {
public:
  using GroundNavigation::map_for;
  MapId map_for(const Footprint&, double, double) override { return 0; }

  GridPath route(MapId, const Vec2& from, const Vec2& to) override {
    GridPath path;
    path.found = true;
    path.points = {from, to};
    path.length = (to - from).norm();
    return path;
  }

  PathEstimate estimate(MapId, const Vec2& from, const Vec2& to) override {
    PathEstimate estimate;
    estimate.reachable = true;
    estimate.length = (to - from).norm();
    return estimate;
  }
};

} // namespace

std::unique_ptr<GroundNavigation> make_straight_navigation() { return std::make_unique<StraightNavigation>(); }

} // namespace hemuro::physics
