// Charging stations and spots: offers, reservation, expiry, release, charging.

#include "actors/charging_station.hpp"
#include "config/model_file.hpp"

#include "fakes.hpp"
#include "virtual_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro;
using namespace hemuro::test_support;
using ::testing::HasSubstr;

namespace {

// A world with robot r1 at 75 % battery, for the spot to charge.
std::shared_ptr<physics::World> world_with_r1() {
  auto world = physics::make_kinematic_world(physics::make_empty_world({}));
  world->add_robot("r1", physics::BodySpec{}, physics::Pose{});
  return world;
}

std::vector<actors::RobotBattery> r1_battery() {
  auto model = std::make_shared<planning::RobotModel>(
    config::load_robot_model(std::string{HEMURO_SOURCE_DIR} + "/models/generic_ugv.yaml"));
  return {{model, 75.0}};
}

struct StationTest : ::testing::Test {
  VirtualRun run{1, world_with_r1(), r1_battery()};
  Journal journal = std::make_shared<std::vector<Received>>();
  std::shared_ptr<proto::ChargeAccept> accepted = std::make_shared<proto::ChargeAccept>();
  proto::ChargingStation station;

  void SetUp() override {
    actors::StationConfig c;
    c.name = "CS";
    c.position = {0, 0, 0};
    c.spots = {planning::SpotSpec{"Spot1", {0, 0, 0}, {planning::Category::ugv}, {}, 0},
               planning::SpotSpec{"Spot2", {1, 0, 0}, {planning::Category::uav}, {}, 0}};
    c.arrival_margin = 10.0;
    c.charge_tick = 1.0;
    station = run.keep(actors::spawn_charging_station(run.sys(), run.env, c));
    run.run_until(0.0);
  }

  proto::ChargingClient client() { return run.keep(spawn_fake_charging_client(run.sys(), run.origin(), journal, accepted)); }

  void ask(const proto::ChargingClient& who, std::string request, planning::Category cat = planning::Category::ugv) {
    caf::anon_send(station, proto::ChargeRequest{request, request, who, cat, "generic_ugv", {5, 0, 0}});
  }
  void award(const proto::ChargingClient& who, std::string request, std::string spot, double eta) {
    caf::anon_send(station, proto::ChargeAward{request, request, who, spot, eta});
  }
  bool has(const std::string& what) {
    for (const auto& r : *journal)
      if (r.what == what) return true;
    return false;
  }
};

} // namespace

TEST_F(StationTest, OffersTheNearestCompatibleFreeSpot) {
  auto c = client();
  ask(c, "r1");
  ask(c, "r2", planning::Category::uav);
  run.run_until(0.1);
  EXPECT_TRUE(has("bid r1 CS/Spot1"));
  EXPECT_TRUE(has("bid r2 CS/Spot2"));
}

TEST_F(StationTest, ReservesOnAwardAndRefusesWhenFull) {
  auto a = client();
  auto b = client();
  ask(a, "r1");
  ask(b, "r2");
  run.run_until(0.1);
  award(a, "r1", "CS/Spot1", 20.0);
  run.run_until(0.2);
  EXPECT_TRUE(has("accept r1 CS/Spot1"));
  EXPECT_NEAR(accepted->reserved_until, 30.1, 1e-9) << "awarded at 0.1 s: ETA 20 s plus the 10 s margin";
  award(b, "r2", "CS/Spot1", 20.0);
  run.run_until(0.3);
  EXPECT_TRUE(has("refusal r2 spot taken meanwhile"));
  ask(b, "r3");
  run.run_until(0.4);
  EXPECT_TRUE(has("refusal r3 no free spot for ugv/generic_ugv"));
}

TEST_F(StationTest, ReservationExpiresWhenTheRobotNeverArrives) {
  auto a = client();
  ask(a, "r1");
  run.run_until(0.1);
  award(a, "r1", "CS/Spot1", 5.0);
  run.run_until(14.9);
  ask(a, "r2");
  run.run_until(14.95);
  EXPECT_TRUE(has("refusal r2 no free spot for ugv/generic_ugv")) << "still reserved before 0.1 + 5 + 10 s";
  run.run_until(15.2);
  ask(a, "r3");
  run.run_until(15.3);
  EXPECT_TRUE(has("bid r3 CS/Spot1")) << "free again after the expiry";
  caf::anon_send(accepted->spot, proto::ChargeArrived{"r1", "late", a, 10.0});
  run.run_until(15.4);
  EXPECT_TRUE(has("ended r1")) << "a late robot is told its reservation is gone";
}

TEST_F(StationTest, SpotIsReleasedWhenItsRobotGoesDown) {
  auto a = client();
  ask(a, "r1");
  run.run_until(0.1);
  award(a, "r1", "CS/Spot1", 100.0);
  run.run_until(0.2);
  ASSERT_TRUE(has("accept r1 CS/Spot1"));
  caf::anon_send_exit(a, caf::exit_reason::kill);
  run.run_until(0.3);
  auto b = client();
  ask(b, "r2");
  run.run_until(0.4);
  EXPECT_TRUE(has("bid r2 CS/Spot1"));
}

TEST_F(StationTest, ChargesAtTheRateUntilFullThenFreesTheSpot) {
  auto a = client();
  ask(a, "r1");
  run.run_until(0.1);
  award(a, "r1", "CS/Spot1", 5.0);
  run.run_until(0.2);
  caf::anon_send(accepted->spot, proto::ChargeArrived{"r1", "r1", a, 10.0});
  run.run_until(10.0);
  EXPECT_DOUBLE_EQ(first_time(journal, "complete r1"), 3.2) << "10 %/s from 75 %: full after the third tick";
  double battery = -1;
  for (const auto& e : run.history())
    if (e.kind == history::Kind::robot_sample && e.robot == "r1") battery = e.battery;
  EXPECT_DOUBLE_EQ(battery, 100.0) << "the energy went into the robot's battery in the world";
  ask(a, "r2");
  run.run_until(10.1);
  EXPECT_TRUE(has("bid r2 CS/Spot1"));
}
