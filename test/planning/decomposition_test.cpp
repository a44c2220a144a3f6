#include "planning/decomposition.hpp"

#include "test_models.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro::planning;
using hemuro::planning::fixtures::add_task;
using ::testing::HasSubstr;

namespace {

Goal goal(std::string name, double x, double y) { return Goal{std::move(name), Position{x, y, 0}}; }

} // namespace

TEST(Decomposition, DeliverSampleBindsGoalsInOrder) {
  const RobotModel model = fixtures::generic_robot();
  auto result = decompose(model, {"deliverSmallSample", {goal("Room01", 10.5, 5.5), goal("Reception", 0, 2)}}, {});
  ASSERT_TRUE(std::holds_alternative<Plan>(result)) << std::get<DecompositionError>(result).reason;
  const Plan& plan = std::get<Plan>(result);
  ASSERT_EQ(plan.steps.size(), 4u);
  EXPECT_EQ(plan.steps[0].spec.name, "goTo");
  EXPECT_EQ(plan.steps[0].goal->name, "Room01");
  EXPECT_EQ(plan.steps[1].spec.name, "pickUp");
  EXPECT_FALSE(plan.steps[1].goal.has_value());
  EXPECT_EQ(plan.steps[2].goal->name, "Reception");
  EXPECT_EQ(plan.steps[3].spec.name, "dropOff");
}

TEST(Decomposition, RepeatedGroupConsumesFiveGoalsAndFliesHome) {
  const RobotModel model = fixtures::clover();
  std::vector<Goal> areas;
  for (int i = 0; i < 5; ++i) areas.push_back(goal("Area0" + std::to_string(i + 1), -1, -7 + 3 * i));
  auto result = decompose(model, {"inspectArea", areas}, Position{5.5, -9, 0});
  ASSERT_TRUE(std::holds_alternative<Plan>(result)) << std::get<DecompositionError>(result).reason;
  const Plan& plan = std::get<Plan>(result);
  ASSERT_EQ(plan.steps.size(), 14u);
  EXPECT_EQ(plan.steps[1].altitude, 2.0);
  EXPECT_EQ(plan.steps[10].goal->name, "Area05");
  EXPECT_EQ(plan.steps[12].spec.action, ActionKind::fly_home);
  EXPECT_EQ(plan.steps[12].goal->position, (Position{5.5, -9, 0}));
}

TEST(Decomposition, UnknownTaskIsRejectedWithTheModelName) {
  auto result = decompose(fixtures::generic_robot(), {"inspectArea", {}}, {});
  ASSERT_TRUE(std::holds_alternative<DecompositionError>(result));
  EXPECT_EQ(std::get<DecompositionError>(result).reason, "model 'generic_ugv' cannot do task 'inspectArea'");
}

TEST(Decomposition, TooFewGoalsIsRejected) {
  auto result = decompose(fixtures::generic_robot(), {"deliverSmallSample", {goal("Room01", 1, 1)}}, {});
  ASSERT_TRUE(std::holds_alternative<DecompositionError>(result));
  EXPECT_THAT(std::get<DecompositionError>(result).reason, HasSubstr("needs 2 goals"));
  EXPECT_THAT(std::get<DecompositionError>(result).reason, HasSubstr("got 1"));
}

TEST(Decomposition, TooManyGoalsIsRejected) {
  auto result = decompose(fixtures::generic_robot(), {"inspectPlace", {goal("A", 1, 1), goal("B", 2, 2)}}, {});
  ASSERT_TRUE(std::holds_alternative<DecompositionError>(result));
  EXPECT_THAT(std::get<DecompositionError>(result).reason, HasSubstr("needs 1 goal for"));
}

TEST(Consistency, AcceptsEveryDeclaredTaskOfTheReferenceModels) {
  for (const RobotModel& model : {fixtures::generic_robot(), fixtures::clover()})
    for (const auto& [name, spec] : model.tasks) EXPECT_EQ(check_consistency(model, spec), std::nullopt) << name;
}

TEST(Consistency, RejectsAnAtomicTaskTheModelLacks) {
  RobotModel model = fixtures::generic_robot();
  add_task(model, "scan", {"goTo", "scanShelf"});
  auto why = check_consistency(model, model.tasks.at("scan"));
  ASSERT_TRUE(why);
  EXPECT_EQ(*why, "task 'scan' step 2 'scanShelf' is not an atomic task of model 'generic_ugv'");
}

TEST(Consistency, RejectsFlightBeforeTakeOff) {
  RobotModel model = fixtures::clover();
  add_task(model, "bad", {"arm", "goTo", "land"});
  auto why = check_consistency(model, model.tasks.at("bad"));
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("step 2 'goTo' flies before takeOff"));
}

TEST(Consistency, RejectsTakeOffBeforeArm) {
  RobotModel model = fixtures::clover();
  add_task(model, "bad", {"takeOff", "land"});
  auto why = check_consistency(model, model.tasks.at("bad"));
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("takes off before arm"));
}

TEST(Consistency, RejectsEndingAirborne) {
  RobotModel model = fixtures::clover();
  add_task(model, "bad", {"arm", "takeOff", "goTo"});
  auto why = check_consistency(model, model.tasks.at("bad"));
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("ends airborne"));
}

TEST(Consistency, RejectsFlightStepsOnAGroundRobot) {
  RobotModel model = fixtures::generic_robot();
  AtomicTaskSpec lift;
  lift.name = "takeOff";
  lift.action = ActionKind::take_off;
  model.atomic_tasks["takeOff"] = lift;
  add_task(model, "hop", {"takeOff"});
  auto why = check_consistency(model, model.tasks.at("hop"));
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("not a UAV"));
}

TEST(Consistency, RejectsChargingAndDisarmingInTheAir) {
  RobotModel model = fixtures::clover();
  AtomicTaskSpec charge;
  charge.name = "chargeBattery";
  charge.action = ActionKind::charge;
  model.atomic_tasks["chargeBattery"] = charge;
  add_task(model, "airCharge", {"arm", "takeOff", "chargeBattery", "land"});
  add_task(model, "airDisarm", {"arm", "takeOff", "disarm", "land"});
  EXPECT_THAT(check_consistency(model, model.tasks.at("airCharge")).value_or(""), HasSubstr("charges while airborne"));
  EXPECT_THAT(check_consistency(model, model.tasks.at("airDisarm")).value_or(""), HasSubstr("disarms while airborne"));
}

TEST(Consistency, DecomposeRefusesAnInconsistentDeclaration) {
  RobotModel model = fixtures::clover();
  add_task(model, "bad", {"arm", "goTo", "land"});
  auto result = decompose(model, {"bad", {goal("A", 1, 1)}}, {});
  ASSERT_TRUE(std::holds_alternative<DecompositionError>(result));
  EXPECT_THAT(std::get<DecompositionError>(result).reason, HasSubstr("flies before takeOff"));
}

TEST(Decomposition, GroundGoToBasisReturnsToTheBaseWithoutConsumingAGoal) {
  RobotModel model = fixtures::generic_robot();
  AtomicTaskSpec home;
  home.name = "goToBasis";
  home.action = ActionKind::drive_home;
  home.cost_per_m = 0.1;
  home.estimate_speed = 0.2;
  model.atomic_tasks["goToBasis"] = home;
  add_task(model, "inspectOnce", {"goTo", "takePicture", "goToBasis"});
  auto result = decompose(model, {"inspectOnce", {goal("A", 1, 1)}}, Position{4, 7, 0});
  ASSERT_TRUE(std::holds_alternative<Plan>(result)) << std::get<DecompositionError>(result).reason;
  EXPECT_EQ(std::get<Plan>(result).steps[2].goal->position, (Position{4, 7, 0}));
}

std::vector<std::string> step_names(const std::variant<Plan, DecompositionError>& result) {
  std::vector<std::string> out;
  if (auto* err = std::get_if<DecompositionError>(&result)) {
    ADD_FAILURE() << err->reason;
    return out;
  }
  for (const auto& s : std::get<Plan>(result).steps) out.push_back(s.spec.name);
  return out;
}

TEST(Decomposition, AnAirborneStartIsDeclaredAndChecked) {
  RobotModel model = fixtures::clover();
  model.tasks["emergencyLanding"] = DecompositionSpec{"emergencyLanding", {"land"}, true};
  EXPECT_EQ(check_consistency(model, model.tasks.at("emergencyLanding")), std::nullopt);
  EXPECT_EQ(step_names(decompose(model, {"emergencyLanding", {}}, {}, true)), (std::vector<std::string>{"land"}));
  model.tasks["land"] = DecompositionSpec{"land", {"land"}, false};
  EXPECT_THAT(check_consistency(model, model.tasks.at("land")).value_or(""), HasSubstr("lands while not airborne"));
}

TEST(Decomposition, ALandedRobotSkipsATasksOpeningLanding) {
  RobotModel model = fixtures::clover();
  model.tasks["emergencyLanding"] = DecompositionSpec{"emergencyLanding", {"land"}, true};
  EXPECT_TRUE(step_names(decompose(model, {"emergencyLanding", {}}, {}, false)).empty());
}

TEST(Decomposition, AnAirborneRobotEntersAGroundTaskAfterItsTakeOff) {
  const RobotModel model = fixtures::clover();
  const auto steps = step_names(decompose(model, {"checkPosition", {goal("A", 1, 1)}}, {}, true));
  EXPECT_EQ(steps, (std::vector<std::string>{"goTo", "goToBasis", "land"}));
}

TEST(Decomposition, AnAirborneRobotLandsFirstWhereAGroundTaskNeedsTheGround) {
  RobotModel model = fixtures::clover();
  add_task(model, "pictureThenFly", {"arm", "takePicture", "takeOff", "goTo", "land"});
  const auto steps = step_names(decompose(model, {"pictureThenFly", {goal("A", 1, 1)}}, {}, true));
  EXPECT_EQ(steps, (std::vector<std::string>{"land", "disarm", "arm", "takePicture", "takeOff", "goTo", "land"}));
}

TEST(Decomposition, TheLandingTaskIsMadeOfTheModelsOwnSteps) {
  const RobotModel model = fixtures::clover();
  const auto spec = landing_spec(model);
  ASSERT_TRUE(spec);
  EXPECT_TRUE(spec->starts_airborne);
  EXPECT_EQ(check_consistency(model, *spec), std::nullopt);
  EXPECT_EQ(step_names(decompose(model, {land_at_task, {goal("Base", 0, 0)}}, {}, true)),
            (std::vector<std::string>{"goTo", "land", "disarm"}));
  EXPECT_FALSE(landing_spec(fixtures::generic_robot())) << "a UGV never lands";
  EXPECT_TRUE(std::holds_alternative<DecompositionError>(
    decompose(fixtures::generic_robot(), {land_at_task, {goal("Base", 0, 0)}}, {}, false)));
}
