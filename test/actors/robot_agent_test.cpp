// A real robot agent and its modules against a scripted owner, on the
// virtual clock in an empty kinematic world.

#include "actors/charging_station.hpp"
#include "actors/robot_agent.hpp"
#include "config/model_file.hpp"

#include "fakes.hpp"
#include "virtual_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro;
using namespace hemuro::test_support;
using ::testing::HasSubstr;

namespace {

std::shared_ptr<planning::RobotModel> generic_model() {
  return std::make_shared<planning::RobotModel>(
    config::load_robot_model(std::string{HEMURO_SOURCE_DIR} + "/models/generic_ugv.yaml"));
}

std::shared_ptr<physics::World> world_with(const std::string& robot, const physics::Vec3& at) {
  auto world = physics::make_kinematic_world(physics::make_empty_world({}));
  physics::BodySpec body;
  body.model = "generic_ugv";
  body.limits.max_speed = 1.0;
  body.limits.max_yaw_rate = 2.0;
  body.limits.arrival_tolerance = 0.1;
  world->add_robot(robot, body, physics::Pose{at, 0.0});
  return world;
}

proto::MissionOffer offer(std::string id, std::string task, std::vector<proto::Goal> goals, double deadline) {
  return proto::MissionOffer{std::move(id), std::move(task), std::move(goals), deadline, {}, {}};
}

struct AgentTest : ::testing::Test {
  std::shared_ptr<planning::RobotModel> model = generic_model();
  VirtualRun run{1, world_with("R1", {0, 0, 0}), {{model, 100.0}}};
  Journal journal = std::make_shared<std::vector<Received>>();
  proto::MissionInitiator owner = run.keep(spawn_fake_owner(run.sys(), run.origin(), journal));

  proto::RobotPublic agent(double battery = 100.0) {
    caf::anon_send(run.env.services.world, proto::DrainBattery{"R1", 100.0 - battery, "the test's start level"});
    run.run_until(0.0);
    actors::RobotAgentConfig c;
    c.robot = actors::RobotIdentity{"R1", model, {0, 0, 0}};
    c.initial.name = "R1";
    c.initial.model = model->name;
    c.initial.battery = battery;
    c.bid = planning::BidParams{0.5, 0.0, 30.0};
    c.bid_latency_min = 0.01;
    c.bid_latency_max = 0.05;
    c.battery_rule.low_threshold = 30.0;
    auto h = run.keep(actors::spawn_robot_agent(run.sys(), run.env, c));
    run.run_until(0.0);
    return h;
  }

  void cfp(const proto::RobotPublic& r, const proto::MissionOffer& o, std::uint32_t auction = 1) {
    caf::anon_send(r, proto::CallForProposals{o, auction, "Owner", owner, 5.0});
  }
  void accept(const proto::RobotPublic& r, const proto::MissionOffer& o, std::uint32_t auction = 1) {
    caf::anon_send(r, proto::AcceptProposal{o, auction, "Owner", owner});
  }
  void start(const proto::RobotPublic& r, const std::string& mission, std::uint32_t auction = 1) {
    caf::send_as(owner, r, proto::StartMission{mission, auction});
  }
  // Awards `o` (auction 1) at the current time, expects the confirmation half a second later, starts it.
  void award_and_start(const proto::RobotPublic& r, const proto::MissionOffer& o) {
    accept(r, o);
    run.run_until(run.now() + 0.5);
    ASSERT_EQ(count(journal, "confirm " + o.mission + " #1"), 1);
    start(r, o.mission);
  }
  std::string first_starting(const std::string& prefix) {
    for (const auto& r : *journal)
      if (r.what.rfind(prefix, 0) == 0) return r.what;
    return {};
  }
};

} // namespace

TEST_F(AgentTest, ProposesWithinTheBidWindow) {
  auto r = agent();
  cfp(r, offer("M1", "inspectPlace", {{"B", {10, 0, 0}}}, 50.0));
  run.run_until(1.0);
  const double t = first_time(journal, "proposal M1 #1");
  EXPECT_GE(t, 0.01);
  EXPECT_LE(t, 0.05) << "the seeded latency stays inside [min, max]";
}

TEST_F(AgentTest, RefusesTasksItsModelCannotDo) {
  auto r = agent();
  cfp(r, offer("M1", "inspectArea", {{"B", {10, 0, 0}}}, 50.0));
  run.run_until(1.0);
  EXPECT_THAT(first_starting("refusal M1 #1"), HasSubstr("cannot do task 'inspectArea'"));
}

TEST_F(AgentTest, RefusesWhenTheDeadlineIsTooShort) {
  auto r = agent();
  cfp(r, offer("M1", "inspectPlace", {{"B", {10, 0, 0}}}, 5.0));
  run.run_until(1.0);
  EXPECT_THAT(first_starting("refusal M1 #1"), HasSubstr("deadline 5.00 s"));
}

TEST_F(AgentTest, ConfirmedReservationLapsesWithoutStart) {
  auto r = agent();
  const auto m1 = offer("M1", "inspectPlace", {{"B", {10, 0, 0}}}, 50.0);
  accept(r, m1);
  run.run_until(0.5);
  ASSERT_EQ(count(journal, "confirm M1 #1"), 1);
  cfp(r, offer("M2", "inspectPlace", {{"C", {0, 10, 0}}}, 50.0));
  run.run_until(1.0);
  EXPECT_THAT(first_starting("refusal M2 #1"), HasSubstr("busy: reserved M1"));
  run.run_until(4.1);  // twice the 2 s award window
  cfp(r, offer("M2", "inspectPlace", {{"C", {0, 10, 0}}}, 50.0), 2);
  run.run_until(5.0);
  EXPECT_EQ(count(journal, "proposal M2 #2"), 1) << "available again once the reservation lapsed";
}

TEST_F(AgentTest, ExecutesAStartedMissionAndReportsDone) {
  auto r = agent();
  const auto m1 = offer("M1", "inspectPlace", {{"B", {10, 0, 0}}}, 50.0);
  award_and_start(r, m1);
  run.run_until(40);
  const double done = first_time(journal, "done M1 #1");
  // 10 m at about 1 m/s (seeded +-5 % speed) plus a 1 s picture (+-10 %).
  EXPECT_GT(done, 0.5 + 10.0 / 1.05 + 0.9);
  EXPECT_LT(done, 0.5 + 10.0 / 0.95 + 1.1 + 0.5);
  EXPECT_NEAR(run.world().robot(0).pose.position.x(), 10.0, 0.1);
}

// A restored owner whose journal lost the completion asks again: the robot still knows the outcome it
// reported and its owner acknowledged (and does not say "unknown", which would have the mission run again).
TEST_F(AgentTest, AnAcknowledgedOutcomeIsStillAnsweredWhenTheOwnerAsks) {
  auto r = agent();
  award_and_start(r, offer("M1", "inspectPlace", {{"B", {10, 0, 0}}}, 50.0));
  run.run_until(40);
  ASSERT_GE(count(journal, "done M1 #1"), 1) << "reported (again every report period until acknowledged)";
  caf::send_as(owner, r, proto::OutcomeAck{"M1", 1});
  run.run_until(41);
  caf::anon_send(r, proto::QueryMission{"M1", 1, "Owner", owner});
  run.run_until(42);
  EXPECT_EQ(count(journal, "state M1 #1 succeeded"), 1);
  caf::anon_send(r, proto::QueryMission{"M7", 1, "Owner", owner});
  run.run_until(43);
  EXPECT_EQ(count(journal, "state M7 #1 unknown"), 1);
}

TEST_F(AgentTest, StartWithoutReservationIsAnsweredWithFailure) {
  auto r = agent();
  start(r, "M9", 3);
  run.run_until(0.5);
  EXPECT_THAT(first_starting("failure M9 #3"), HasSubstr("cancelled"));
}

TEST_F(AgentTest, RelativeDeadlinePassingDuringExecutionIsATimeout) {
  // The model promises twice the speed it drives at: the bid fits the deadline, the execution does not.
  model->atomic_tasks.at("goTo").estimate_speed = 2.0;
  auto r = agent();
  const auto m1 = offer("M1", "inspectPlace", {{"B", {10, 0, 0}}}, 8.0);
  award_and_start(r, m1);
  run.run_until(20);
  EXPECT_DOUBLE_EQ(first_time(journal, "failure M1 #1 timeout"), 8.5);
  EXPECT_LT(run.world().robot(0).pose.position.x(), 9.0) << "stopped on the way";
}

TEST_F(AgentTest, GoingLowMidMissionRedirectsItAndCharges) {
  actors::StationConfig station;
  station.name = "CS1";
  station.position = {0, 2, 0};
  station.spots = {planning::SpotSpec{"Spot1", {0, 2, 0}, {planning::Category::ugv}, {}, 0}};
  run.keep(actors::spawn_charging_station(run.sys(), run.env, station));
  auto r = agent(33.0);
  // 40 m at 0.39683 %/m is 15.9 %: enough to bid from 33 %, not to stay above 30 %.
  const auto m1 = offer("M1", "inspectPlace", {{"Far", {40, 0, 0}}}, 100.0);
  award_and_start(r, m1);
  run.run_until(200);
  const std::string failure = first_starting("failure M1 #1");
  EXPECT_THAT(failure, HasSubstr("low_battery"));
  EXPECT_EQ(count(journal, "done M1 #1"), 0);
  EXPECT_EQ(run.count(history::Kind::charge_requested), 1u);
  std::size_t full = 0;
  for (const auto& e : run.history()) full += e.kind == history::Kind::charge_ended && e.ok;
  EXPECT_EQ(full, 1u);
  EXPECT_NEAR(run.world().robot(0).pose.position.y(), 2.0, 0.15) << "it drove to the spot";
}

TEST_F(AgentTest, DirectTaskIsAcceptedWhenAvailableAndReported) {
  auto r = agent();
  caf::anon_send(r, proto::AddTask{offer("T1", "inspectPlace", {{"B", {5, 0, 0}}}, 50.0), 1, "Owner", owner});
  run.run_until(30);
  EXPECT_GT(first_time(journal, "done T1 #1"), 5.0);
}

TEST_F(AgentTest, EmergencyPreemptsTheRunningMission) {
  auto r = agent();
  const auto m1 = offer("M1", "inspectPlace", {{"Far", {30, 0, 0}}}, 100.0);
  award_and_start(r, m1);
  run.run_until(5.0);
  caf::anon_send(r, proto::AddEmergency{offer("E1", "measureTemperature", {{"Here", {0, 3, 0}}}, 60.0), 1, "Owner", owner});
  run.run_until(60);
  EXPECT_DOUBLE_EQ(first_time(journal, "failure M1 #1 preempted"), 5.0);
  EXPECT_GT(first_time(journal, "done E1 #1"), 5.0);
  EXPECT_EQ(count(journal, "done M1 #1"), 0);
}

TEST_F(AgentTest, CrashedExecutorIsRestartedAndItsMissionReportedFailed) {
  auto r = agent();
  const auto m1 = offer("M1", "inspectPlace", {{"Far", {30, 0, 0}}}, 100.0);
  award_and_start(r, m1);
  run.run_until(5.0);
  caf::anon_send(r, proto::InjectFault{"R1/executor", proto::FaultKind::crash, 0.0, "test"});
  run.run_until(6.0);
  EXPECT_THAT(first_starting("failure M1 #1"), HasSubstr("failure"));
  EXPECT_THAT(run.log(), HasSubstr("[R1] The executor crashed")) << run.log();
  // The new executor runs the next mission.
  const auto m2 = offer("M2", "inspectPlace", {{"B", {0, 4, 0}}}, 100.0);
  award_and_start(r, m2);
  run.run_until(60);
  EXPECT_GT(first_time(journal, "done M2 #1"), 7.0);
}

TEST_F(AgentTest, RestartedBatteryManagerKeepsTheLevel) {
  auto r = agent(20.0);
  cfp(r, offer("M1", "inspectPlace", {{"B", {5, 0, 0}}}, 50.0));
  run.run_until(1.0);
  EXPECT_THAT(first_starting("refusal M1 #1"), HasSubstr("battery 20.00 %"));
  caf::anon_send(r, proto::InjectFault{"R1/battery", proto::FaultKind::crash, 0.0, "test"});
  run.run_until(2.0);
  cfp(r, offer("M1", "inspectPlace", {{"B", {5, 0, 0}}}, 50.0), 2);
  run.run_until(3.0);
  EXPECT_THAT(first_starting("refusal M1 #2"), HasSubstr("battery 20.00 %")) << "not reset to a fresh battery";
}

TEST_F(AgentTest, ModuleCrashingTooOftenTakesTheAgentDown) {
  auto r = agent();
  for (int i = 0; i < 6; ++i) {
    caf::anon_send(r, proto::InjectFault{"R1/bidder", proto::FaultKind::crash, 0.0, "test"});
    run.run_until(1.0 + i);
  }
  EXPECT_THAT(run.log(), HasSubstr("[R1] The bidder crashed too often; giving up"));
  EXPECT_THAT(run.log(), HasSubstr("[Directory] Robot R1 went down"));
}
