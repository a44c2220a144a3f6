// The battery manager's accounting: drain by odometer (UGV) and by airborne
// time (UAV), fixed step costs, and the low-threshold crossing.

#include "actors/charging_station.hpp"
#include "actors/robot_modules.hpp"
#include "config/model_file.hpp"

#include "virtual_run.hpp"

#include <caf/event_based_actor.hpp>
#include <gtest/gtest.h>

using namespace hemuro;

namespace {

// Records the levels the battery reports to its agent.
class FakeHost : public proto::ModuleHost::base {
public:
  FakeHost(caf::actor_config& cfg, std::shared_ptr<std::vector<double>> levels)
    : proto::ModuleHost::base(cfg), levels_(std::move(levels)) {}
  behavior_type make_behavior() override {
    return {
      [](const proto::ExecutionProgress&) {}, [](const proto::ExecutionEnded&) {},
      [](const proto::ConsumeEnergy&) {},     [this](const proto::BatteryLevel& b) { levels_->push_back(b.level); },
      [](const proto::ChargeNeeded&) {},      [](const proto::ChargeFinished&) {},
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
      [this](const proto::ChargeDelivered& m) { send(*battery_, m); },
      [this](const proto::ChargeComplete& m) { send(*battery_, m); },
    };
  }

private:
  std::shared_ptr<proto::BatteryModule> battery_;
};

struct BatteryTest : ::testing::Test {
  test_support::VirtualRun run;
  std::shared_ptr<std::vector<double>> levels = std::make_shared<std::vector<double>>();

  proto::BatteryModule battery(const std::string& model_file, double level, double check_period = 1000.0) {
    auto model = std::make_shared<planning::RobotModel>(
      config::load_robot_model(std::string{HEMURO_SOURCE_DIR} + "/models/" + model_file));
    auto host = run.keep(run.sys().spawn<FakeHost>(levels));
    actors::BatteryConfig c;
    c.robot = actors::RobotIdentity{"R1", model, {0, 0, 0}};
    c.host = host;
    c.initial_level = level;
    c.check_period = check_period;  // by default no periodic check inside these tests
    auto slot = std::make_shared<proto::BatteryModule>();
    c.client = run.keep(run.sys().spawn<ChargingRelay>(slot));
    *slot = run.keep(actors::spawn_battery_manager(run.sys(), run.env, c));
    return *slot;
  }

  static proto::MotionUpdate at(double driven, double driving_time, double airborne_time = 0.0, double flown = 0.0) {
    proto::MotionUpdate u;
    u.robot_name = "R1";
    u.odometer = driven + flown;
    u.driving_distance = driven;
    u.driving_time = driving_time;
    u.airborne_time = airborne_time;
    return u;
  }
};

} // namespace

TEST_F(BatteryTest, GenericRobotDrainsByTheMetreOfItsDriveTask) {
  auto b = battery("generic_ugv.yaml", 60.0);
  caf::anon_send(b, at(2.0, 2.0));  // baseline: whatever was driven before counts not
  caf::anon_send(b, at(12.0, 12.0));
  caf::anon_send(b, proto::ConsumeEnergy{1.0, "pickUp"});
  run.run_until(1.0);
  ASSERT_GE(levels->size(), 2u);
  EXPECT_NEAR((*levels)[0], 60.0 - 10.0 * 0.39683, 1e-9) << "10 m at the model's 0.39683 %/m";
  EXPECT_NEAR(levels->back(), 60.0 - 10.0 * 0.39683 - 1.0, 1e-9);
}

TEST_F(BatteryTest, RosbotDrainsPerSecondOfDrivingAsTheRosBatterySimulatorDid) {
  auto b = battery("rosbot2.yaml", 60.0);
  caf::anon_send(b, at(0.0, 0.0));
  caf::anon_send(b, at(10.0, 20.0));  // 10 m in 20 s
  run.run_until(1.0);
  ASSERT_FALSE(levels->empty());
  EXPECT_NEAR(levels->back(), 60.0 - 20.0 * 0.199, 1e-9) << "not the 0.99 % its bids estimate for 10 m";
}

TEST_F(BatteryTest, UavDrainsPerSecondOfFlight) {
  auto b = battery("clover.yaml", 100.0);
  caf::anon_send(b, at(0.0, 0.0));
  caf::anon_send(b, at(0.0, 0.0, 30.0, 24.0));
  run.run_until(1.0);
  ASSERT_FALSE(levels->empty());
  EXPECT_NEAR(levels->back(), 100.0 - 30.0 * 0.333, 1e-9) << "the Clover flies no drive task: only airborne time drains";
}

TEST_F(BatteryTest, CrossingTheLowThresholdAsksForAChargingSpotAtOnce) {
  auto b = battery("generic_ugv.yaml", 31.0);
  caf::anon_send(b, at(0.0, 0.0));
  caf::anon_send(b, at(3.0, 3.0));  // 1.19 %: down to 29.8 %
  run.run_until(2.0);
  EXPECT_EQ(run.record->charging_requests, 1u) << "well before the periodic check";
}

TEST_F(BatteryTest, AReservationNobodyUsesLapsesAndTheRobotAsksAgain) {
  actors::StationConfig station;
  station.name = "CS";
  station.spots = {planning::SpotSpec{"Spot1", {0, 0, 0}, {planning::Category::ugv}, {}, 0}};
  station.arrival_margin = 5.0;
  run.keep(actors::spawn_charging_station(run.sys(), run.env, station));
  run.run_until(0.1);
  auto b = battery("generic_ugv.yaml", 31.0, 20.0);
  caf::anon_send(b, at(0.0, 0.0));
  caf::anon_send(b, at(3.0, 3.0));  // crosses 30 %: a request, a reservation, and then no one docks
  run.run_until(400.0);
  EXPECT_GE(run.record->charging_granted, 2u) << "a spot was reserved, and again after the lapse";
  EXPECT_GE(run.record->charging_aborted, run.record->charging_granted - 1) << "every reservation but the last lapsed";
  EXPECT_GE(run.record->charging_requests, 2u);
}
