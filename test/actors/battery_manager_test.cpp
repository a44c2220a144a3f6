// Batteries: the world drains them by each model's spec (per metre and per
// second driven, per second airborne) and by the steps' fixed costs, and
// charges them at a spot; the battery manager reads the level from the world
// and asks for a charging spot as soon as the level crosses the threshold.

#include "actors/charging_station.hpp"
#include "actors/robot_modules.hpp"
#include "config/model_file.hpp"

#include "virtual_run.hpp"

#include <caf/event_based_actor.hpp>
#include <gtest/gtest.h>

using namespace hemuro;

namespace {

std::shared_ptr<const planning::RobotModel> model(const std::string& file) {
  return std::make_shared<planning::RobotModel>(
    config::load_robot_model(std::string{HEMURO_SOURCE_DIR} + "/models/" + file));
}

// Records the levels the world reports.
class Subscriber : public proto::MotionSubscriber::base {
public:
  Subscriber(caf::actor_config& cfg, std::shared_ptr<std::vector<double>> levels)
    : proto::MotionSubscriber::base(cfg), levels_(std::move(levels)) {}
  behavior_type make_behavior() override {
    return {[this](const proto::MotionUpdate& u) { levels_->push_back(u.battery); }};
  }

private:
  std::shared_ptr<std::vector<double>> levels_;
};

// A one-robot world whose robot drives `distance` metres east at the model's speed.
struct WorldBattery {
  std::shared_ptr<physics::World> world = physics::make_kinematic_world(physics::make_empty_world({}));
  std::unique_ptr<test_support::VirtualRun> run;
  std::shared_ptr<std::vector<double>> levels = std::make_shared<std::vector<double>>();
  proto::WorldService service;

  WorldBattery(const std::string& model_file, double level, double speed = 1.0) {
    physics::BodySpec body;
    body.limits.max_speed = speed;
    body.limits.max_accel = 100.0;
    body.drive = model_file == "clover.yaml" ? physics::DriveKind::quadrotor : physics::DriveKind::unicycle;
    world->add_robot("R1", body, physics::Pose{});
    run = std::make_unique<test_support::VirtualRun>(1, world, std::vector<actors::RobotBattery>{{model(model_file), level}});
    service = run->env.services.world;
    auto sub = run->keep(run->sys().spawn<Subscriber>(levels));
    caf::anon_send(service, proto::Attach{"R1", sub});
    run->run_until(0.01);
  }

  void move(proto::MoveKind kind, proto::Position target) {
    caf::anon_send(service, proto::MoveCommand{"R1", kind, target, 1.0, 600.0});
  }
};

} // namespace

TEST(WorldBatteries, GenericRobotDrainsByTheMetreOfItsDriveTask) {
  WorldBattery w{"generic_ugv.yaml", 60.0};
  w.move(proto::MoveKind::navigate, {10, 0, 0});
  w.run->run_until(60.0);
  ASSERT_FALSE(w.levels->empty());
  EXPECT_NEAR(w.levels->back(), 60.0 - 10.0 * 0.39683, 0.05) << "10 m at the model's 0.39683 %/m";
  caf::anon_send(w.service, proto::DrainBattery{"R1", 1.0, "pickUp"});
  w.run->run_until(61.0);
  EXPECT_NEAR(w.levels->back(), 60.0 - 10.0 * 0.39683 - 1.0, 0.05) << "a step's fixed cost";
}

TEST(WorldBatteries, RosbotDrainsPerSecondOfDrivingAsTheRosBatterySimulatorDid) {
  WorldBattery w{"rosbot2.yaml", 60.0, 0.5};
  w.move(proto::MoveKind::navigate, {10, 0, 0});
  w.run->run_until(60.0);
  ASSERT_FALSE(w.levels->empty());
  const double seconds = 20.0;  // 10 m at 0.5 m/s
  EXPECT_NEAR(w.levels->back(), 60.0 - seconds * 0.199, 0.3) << "not the 0.99 % its bids estimate for 10 m";
}

TEST(WorldBatteries, UavDrainsPerSecondOfFlight) {
  WorldBattery w{"clover.yaml", 100.0};
  w.move(proto::MoveKind::take_off, {0, 0, 1.0});
  w.run->run_until(30.0);
  ASSERT_FALSE(w.levels->empty());
  EXPECT_LT(w.levels->back(), 100.0 - 25.0 * 0.333) << "hovering drains as flying does";
}

TEST(WorldBatteries, ChargingFillsUpToFullAndNoFurther) {
  WorldBattery w{"generic_ugv.yaml", 95.0};
  auto reading = std::make_shared<proto::BatteryReading>();
  w.run->sys().spawn([s = w.service, reading](caf::event_based_actor* me) {
    me->request(s, caf::infinite, proto::ChargeBattery{"R1", 10.0}).then([reading](const proto::BatteryReading& r) {
      *reading = r;
    });
  });
  w.run->run_until(1.0);
  EXPECT_DOUBLE_EQ(reading->level, 100.0);
  EXPECT_DOUBLE_EQ(reading->added, 5.0);
  caf::anon_send(w.service, proto::DrainBattery{"R1", 150.0, "a sudden loss"});
  w.run->run_until(2.0);
  EXPECT_DOUBLE_EQ(w.levels->back(), 0.0) << "never below 0 %";
}

TEST(WorldBatteries, AStalledRobotResumesItsMotionAfterwards) {
  WorldBattery w{"generic_ugv.yaml", 100.0};
  w.move(proto::MoveKind::navigate, {20, 0, 0});
  w.run->run_until(5.0);
  const double before = w.world->robot(0).pose.position.x();
  caf::anon_send(w.service, proto::StallRobot{"R1", 10.0});
  w.run->run_until(14.0);
  EXPECT_NEAR(w.world->robot(0).pose.position.x(), before, 0.2) << "stuck for 10 s";
  w.run->run_until(60.0);
  EXPECT_NEAR(w.world->robot(0).pose.position.x(), 20.0, 0.2) << "then on to its goal";
}

namespace {

// The battery manager's host: records what it is told.
class FakeHost : public proto::ModuleHost::base {
public:
  FakeHost(caf::actor_config& cfg, std::shared_ptr<std::vector<double>> levels)
    : proto::ModuleHost::base(cfg), levels_(std::move(levels)) {}
  behavior_type make_behavior() override {
    return {
      [](const proto::ExecutionProgress&) {},
      [](const proto::ExecutionEnded&) {},
      [this](const proto::BatteryLevel& b) { levels_->push_back(b.level); },
      [](const proto::ChargeNeeded&) {},
      [](const proto::ChargeFinished&) {},
    };
  }

private:
  std::shared_ptr<std::vector<double>> levels_;
};

// Stands in for the agent between stations and the battery manager: forwards the charging client's messages.
class ChargingRelay : public proto::ChargingClient::base {
public:
  ChargingRelay(caf::actor_config& cfg, std::shared_ptr<proto::BatteryModule> battery)
    : proto::ChargingClient::base(cfg), battery_(std::move(battery)) {}
  behavior_type make_behavior() override {
    return {
      [this](const proto::ChargeBid& m) { send(*battery_, m); },
      [this](const proto::ChargeRefusal& m) { send(*battery_, m); },
      [this](const proto::ChargeAccept& m) { send(*battery_, m); },
      [this](const proto::ChargeComplete& m) { send(*battery_, m); },
    };
  }

private:
  std::shared_ptr<proto::BatteryModule> battery_;
};

struct BatteryTest : ::testing::Test {
  test_support::VirtualRun run;
  std::shared_ptr<std::vector<double>> levels = std::make_shared<std::vector<double>>();

  proto::BatteryModule battery(double level, double check_period = 1000.0) {
    auto host = run.keep(run.sys().spawn<FakeHost>(levels));
    actors::BatteryConfig c;
    c.robot = actors::RobotIdentity{"R1", model("generic_ugv.yaml"), {0, 0, 0}};
    c.host = host;
    c.initial_level = level;
    c.check_period = check_period;  // by default no periodic check inside these tests
    auto slot = std::make_shared<proto::BatteryModule>();
    c.client = run.keep(run.sys().spawn<ChargingRelay>(slot));
    *slot = run.keep(actors::spawn_battery_manager(run.sys(), run.env, c));
    return *slot;
  }

  static proto::MotionUpdate at(double battery) {
    proto::MotionUpdate u;
    u.robot_name = "R1";
    u.battery = battery;
    return u;
  }
};

} // namespace

TEST_F(BatteryTest, TheLevelIsWhatTheWorldSays) {
  auto b = battery(60.0);
  caf::anon_send(b, at(55.5));
  run.run_until(1.0);
  ASSERT_FALSE(levels->empty());
  EXPECT_DOUBLE_EQ(levels->back(), 55.5);
}

TEST_F(BatteryTest, CrossingTheLowThresholdAsksForAChargingSpotAtOnce) {
  auto b = battery(31.0);
  caf::anon_send(b, at(31.0));
  caf::anon_send(b, at(29.8));
  run.run_until(2.0);
  EXPECT_EQ(run.count(history::Kind::charge_requested), 1u) << "well before the periodic check";
}

TEST_F(BatteryTest, AReservationNobodyUsesLapsesAndTheRobotAsksAgain) {
  actors::StationConfig station;
  station.name = "CS";
  station.spots = {planning::SpotSpec{"Spot1", {0, 0, 0}, {planning::Category::ugv}, {}, 0}};
  station.arrival_margin = 5.0;
  run.keep(actors::spawn_charging_station(run.sys(), run.env, station));
  run.run_until(0.1);
  auto b = battery(31.0, 20.0);
  caf::anon_send(b, at(31.0));
  caf::anon_send(b, at(29.8));  // crosses 30 %: a request, a reservation, and then no one docks
  run.run_until(400.0);
  const auto reserved = run.count(history::Kind::spot_reserved);
  EXPECT_GE(reserved, 2u) << "a spot was reserved, and again after the lapse";
  EXPECT_GE(run.count(history::Kind::spot_released), reserved - 1) << "every reservation but the last was released";
  EXPECT_GE(run.count(history::Kind::charge_requested), 2u);
}
