// `hemuro check`'s look at the work (runtime/work_check.hpp) on the hospital: the shipped scenarios
// pass; a goal in a wall, outside the world or cut off, a charging spot in a wall and a base nobody can
// reach are each one problem naming the entry, the place and every robot tried.

#include "runtime/prepared_run.hpp"
#include "runtime/work_check.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

using namespace hemuro;
using ::testing::HasSubstr;

namespace {

const std::filesystem::path source = HEMURO_SOURCE_DIR;

runtime::PreparedRun hospital(int robots = 4) {
  return runtime::prepare_run((source / "scenarios/hospital.yaml").string(), {{"robots", std::to_string(robots)}});
}

std::string messages(const std::vector<runtime::WorkProblem>& problems) {
  std::string out;
  for (const auto& p : problems) out += std::string{p.error.what()} + "\n";
  return out;
}

TEST(WorkCheck, TheShippedScenariosHaveNoProblem) {
  EXPECT_EQ(messages(runtime::check_work(hospital())), "");
  EXPECT_EQ(messages(runtime::check_work(hospital(2))), "");
  for (const char* file : {"scenarios/warehouse.yaml", "scenarios/warehouse_ugv.yaml", "scenarios/empty.yaml"})
    EXPECT_EQ(messages(runtime::check_work(runtime::prepare_run((source / file).string()))), "") << file;
}

TEST(WorkCheck, AGoalInAWallNamesTheMissionTheGoalAndEveryRobotTried) {
  auto run = hospital();
  auto& goal = run.scenario.missions[2].goals[0];  // deliverSmallSample: Room01, then Reception
  goal.name.clear();
  goal.value = {10, 3, 0};  // Room01's south wall
  const auto problems = runtime::check_work(run);
  ASSERT_EQ(problems.size(), 1u) << messages(problems);
  EXPECT_EQ(problems[0].error.entry(), "missions[2].goals[0]");
  EXPECT_THAT(problems[0].error.message(),
              HasSubstr("goal 1 (10.00, 3.00) of mission M03 (deliverSmallSample): no robot that can do "
                        "deliverSmallSample reaches it: p3dx (Afrodite, Athena): goal (10.00, 3.00) is closer than"));
  EXPECT_THAT(problems[0].error.message(), HasSubstr("; rosbot2 (Thor, Zeus): goal (10.00, 3.00) is closer than"));
  EXPECT_DOUBLE_EQ(problems[0].at.x, 10);
}

TEST(WorkCheck, AGoalOutsideTheWorldSaysWhereTheWorldIs) {
  auto run = hospital();
  run.scenario.missions[0].goals[0].value = {42, 7, 0};
  const auto problems = runtime::check_work(run);
  ASSERT_EQ(problems.size(), 1u) << messages(problems);
  EXPECT_THAT(problems[0].error.message(),
              HasSubstr("goal 1 'BigRoom01' at (42.00, 7.00) of mission M01 (inspectPlace): lies outside the world, "
                        "whose geometry spans x -12.60..12.60"));
}

TEST(WorkCheck, AGoalThatNoFreeCellsLeadToIsUnreachable) {
  auto run = hospital();
  run.scenario.missions[0].goals[0].value = {11.4, 3.6, 0};  // inside the closed mesh of Room01's bed
  EXPECT_THAT(messages(runtime::check_work(run)), HasSubstr("no path from (-2.00, 7.00) to (11.40, 3.60): no free cells connect them"));
}

TEST(WorkCheck, OnlyTheRobotsThatMayDoTheMissionAreTried) {
  auto run = hospital();
  auto& mission = run.scenario.missions[0];
  mission.models = {"rosbot2"};
  mission.goals[0].value = {10, 3, 0};
  const auto text = messages(runtime::check_work(run));
  EXPECT_THAT(text, HasSubstr("no robot that can do inspectPlace reaches it: rosbot2 (Thor, Zeus): goal"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("p3dx")));
  mission.models.clear();
  mission.assign = "Afrodite";
  EXPECT_THAT(messages(runtime::check_work(run)), HasSubstr("reaches it: p3dx (Afrodite): goal"));
}

TEST(WorkCheck, ARepeatedMissionIsOneProblemNamingItsRounds) {
  auto run = runtime::prepare_run((source / "scenarios/hospital.yaml").string(), {{"rounds", "4"}});
  for (auto& m : run.scenario.missions)
    if (m.goals[0].entry == "missions[0].goals[0]") m.goals[0].value = {42, 7, 0};
  const auto problems = runtime::check_work(run);
  ASSERT_EQ(problems.size(), 1u) << messages(problems);
  EXPECT_THAT(problems[0].error.message(), HasSubstr("of missions M01, M09, M17 and 1 more (inspectPlace)"));
}

TEST(WorkCheck, AChargingSpotInAWallIsAProblemOfTheRobotsItCharges) {
  auto run = hospital();
  run.scenario.stations[0].spots[0].spec.position = {10, 3, 0};
  const auto text = messages(runtime::check_work(run));
  EXPECT_THAT(text, HasSubstr("charging spot CStation1/Spot1 (10.00, 3.00): no robot it charges reaches it: p3dx "
                              "(Afrodite, Athena): goal (10.00, 3.00) is closer than"));
}

TEST(WorkCheck, ARobotsBaseMustBeReachedFromItsStart) {
  auto run = hospital();
  config::PositionRef base;
  base.entry = "robots[1].base";
  base.value = {11.4, 3.6, 0};
  run.scenario.robots[1].base = base;
  EXPECT_THAT(messages(runtime::check_work(run)),
              HasSubstr("robots[1].base: base (11.40, 3.60) of robot 'Thor': the robot never reaches it: rosbot2 (Thor): "
                        "no path from (4.00, 7.00)"));
}

TEST(WorkCheck, AStartOutsideTheWorldIsAProblemOfTheKinematicBackendToo) {
  auto run = runtime::prepare_run((source / "scenarios/empty.yaml").string());
  EXPECT_EQ(messages(runtime::check_work(run)), "");  // the empty plane has no edge
  auto hospital_run = hospital();
  hospital_run.backend = "kinematic";
  hospital_run.scenario.robots[0].start.value = {42, 7, 0};
  hospital_run.scenario.missions[0].goals[0].value = {10, 3, 0};  // a wall: the kinematic backend drives through
  EXPECT_EQ(messages(runtime::check_work(hospital_run)).find("missions[0]"), std::string::npos);
  EXPECT_THAT(messages(runtime::check_work(hospital_run)), HasSubstr("robot 'Afrodite' (p3dx) starts at (42.00, 7.00): lies outside the world"));
}

} // namespace
