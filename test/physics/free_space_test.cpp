// A ground robot's free space (physics/free_space.hpp) in the project's hospital: what the planner
// can reach from a start, what it cannot and why, and the raster that `hemuro check --plan` draws.

#include "physics/compiled_world.hpp"
#include "physics/free_space.hpp"
#include "test/physics/project_assets.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hemuro::physics {
namespace {

using ::testing::HasSubstr;

class FreeSpace : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    hospital_ = compile_world(test::project_world("hospital"));
    p3dx_ = ground_free_space(hospital_, test::project_body("p3dx"));
  }
  static Vec3 at(const std::string& name) { return hospital_->world().waypoints.at(name); }

  static inline std::shared_ptr<const CompiledWorld> hospital_;
  static inline std::shared_ptr<const GroundFreeSpace> p3dx_;
};

const Vec3 start{-2, 7, 0};        // Afrodite's, in the lobby
const Vec3 in_the_wall{10, 3, 0};  // Room01's south wall, 0.2 m thick
const Vec3 on_the_bed{11.4, 3.6, 0};  // inside the closed mesh of Room01's bed

TEST_F(FreeSpace, EveryNamedPositionOfTheHospitalIsReachedFromTheLobby) {
  for (const auto& [name, p] : hospital_->world().waypoints) EXPECT_EQ(p3dx_->route_problem(start, p), "") << name;
}

TEST_F(FreeSpace, AGoalInAWallIsTooCloseToTheGeometry) {
  EXPECT_THAT(p3dx_->route_problem(start, in_the_wall), HasSubstr("goal (10.00, 3.00) is closer than"));
}

TEST_F(FreeSpace, AGoalOnFreeCellsThatNoFreeCellLeadsToIsCutOff) {
  const auto bed = p3dx_->region_of(on_the_bed);
  ASSERT_GE(bed, 0) << "the inside of the bed's mesh is free on the grid";
  EXPECT_NE(bed, p3dx_->region_of(start));
  EXPECT_EQ(p3dx_->route_problem(start, on_the_bed),
            "no path from (-2.00, 7.00) to (11.40, 3.60): no free cells connect them");
}

TEST_F(FreeSpace, AGoalOutsideTheGridIsOutsideTheMap) {
  EXPECT_THAT(p3dx_->route_problem(start, {42, 7, 0}), HasSubstr("goal (42.00, 7.00) is outside the map"));
}

TEST_F(FreeSpace, TheRasterNumbersTheFreeRegionsAndMarksTheGeometryAndItsMargin) {
  const FreeSpaceRaster& r = p3dx_->raster();
  ASSERT_EQ(r.cells.size(), static_cast<std::size_t>(r.width) * r.height);
  EXPECT_GT(r.regions, 2);  // the building, the padding outside it, the insides of closed meshes
  EXPECT_GT(r.clearance, 0.25);
  const auto cell = [&](const Vec3& p) {
    return r.cells[static_cast<std::size_t>((p.y() - r.y0) / r.resolution) * r.width +
                   static_cast<std::size_t>((p.x() - r.x0) / r.resolution)];
  };
  EXPECT_EQ(cell(start), p3dx_->region_of(start));
  EXPECT_LT(cell(in_the_wall), 0);
  EXPECT_EQ(cell({10, 3.05, 0}) == FreeSpaceRaster::obstacle || cell({10, 2.95, 0}) == FreeSpaceRaster::obstacle, true);
  EXPECT_EQ(cell({10, 3.3, 0}), FreeSpaceRaster::margin);  // 0.2 m off the wall's face: within the p3dx's clearance
}

TEST_F(FreeSpace, ARobotThatStandsTooCloseToAWallStartsFromTheNearestFreeCell) {
  const Vec3 near_wall{10, 3.4, 0};  // 0.3 m from the wall's face, less than the clearance, within snapping reach
  EXPECT_EQ(p3dx_->region_of(near_wall), p3dx_->region_of(at("Room01")));
}

} // namespace
} // namespace hemuro::physics
