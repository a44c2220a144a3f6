// Every conversation's messages survive CAF's binary serialization, actor
// handles included: what a distributed run will put on the wire.

#include "protocols/charging.hpp"
#include "protocols/contract_net.hpp"
#include "protocols/directory.hpp"
#include "protocols/logging.hpp"
#include "protocols/registry.hpp"
#include "protocols/robot_modules.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/binary_deserializer.hpp>
#include <caf/binary_serializer.hpp>
#include <caf/event_based_actor.hpp>
#include <caf/typed_event_based_actor.hpp>
#include <caf/send.hpp>

#include <gtest/gtest.h>

using namespace hemuro;

namespace {

struct Wire : ::testing::Test {
  caf::actor_system_config cfg;
  std::unique_ptr<caf::actor_system> sys;

  void SetUp() override {
    proto::register_protocols(cfg);
    sys = std::make_unique<caf::actor_system>(cfg);
  }

  template <class T>
  T round_trip(T value) {
    std::vector<char> buf;
    caf::binary_serializer out{*sys, buf};
    EXPECT_FALSE(out(value)) << "serialize";
    T back;
    caf::binary_deserializer in{*sys, buf};
    EXPECT_FALSE(in(back)) << "deserialize";
    return back;
  }
};

class Owner : public proto::MissionInitiator::base {
public:
  using proto::MissionInitiator::base::base;
  behavior_type make_behavior() override {
    return {[](const proto::Proposal&) {}, [](const proto::Refusal&) {}, [](const proto::Confirm&) {},
            [](const proto::InformDone&) {}, [](const proto::Failure&) {}};
  }
};

} // namespace

TEST_F(Wire, CallForProposalsKeepsItsOfferAndItsOwnerHandle) {
  auto owner = sys->spawn<Owner>();
  proto::CallForProposals cfp;
  cfp.offer = {"M07", "deliverSmallSample", {{"Room01", {10.5, 5.5, 0}}, {"Reception", {0, 2, 0}}}, 100.0,
               {planning::Category::ugv}, {"p3dx"}};
  cfp.auction = 3;
  cfp.owner_name = "CStation1";
  cfp.owner = owner;
  cfp.bid_window = 5.0;
  const auto back = round_trip(cfp);
  EXPECT_EQ(back.offer.mission, "M07");
  ASSERT_EQ(back.offer.goals.size(), 2u);
  EXPECT_EQ(back.offer.goals[1].name, "Reception");
  EXPECT_EQ(back.offer.goals[0].position, (planning::Position{10.5, 5.5, 0}));
  EXPECT_EQ(back.offer.categories, (std::vector<planning::Category>{planning::Category::ugv}));
  EXPECT_EQ(back.offer.models, (std::vector<std::string>{"p3dx"}));
  EXPECT_EQ(back.auction, 3u);
  EXPECT_EQ(back.owner, owner) << "the handle comes back as the same actor";
  caf::anon_send_exit(owner, caf::exit_reason::user_shutdown);
}

TEST_F(Wire, EnumsAndNumbersComeBackExactly) {
  const auto failure = round_trip(proto::Failure{"M1", 2, "Thor", proto::FailureReason::battery_depleted, "0 %"});
  EXPECT_EQ(failure.reason, proto::FailureReason::battery_depleted);
  EXPECT_EQ(failure.detail, "0 %");
  const auto event = round_trip(proto::MissionEvent{"M1", proto::MissionEventKind::reallocated, 4, "inspectPlace", "CS1",
                                                    "Zeus", 50.0, 12.25, 0.0, proto::FailureReason::stuck, "why"});
  EXPECT_EQ(event.kind, proto::MissionEventKind::reallocated);
  EXPECT_DOUBLE_EQ(event.estimated, 12.25);
  const auto status = round_trip(proto::AgentStatus{"Thor", proto::RobotStatus::charging, {1, 2, 0}, 0.5, 42.5, "", 9.0});
  EXPECT_EQ(status.status, proto::RobotStatus::charging);
  EXPECT_DOUBLE_EQ(status.battery, 42.5);
  const auto update = round_trip(proto::MotionUpdate{"Hermes", {1, 2, 1.5}, 0.25, true, 30.0, 12.0, 0.0, 0.0, 40.0});
  EXPECT_TRUE(update.airborne);
  EXPECT_DOUBLE_EQ(update.airborne_time, 12.0);
}

TEST_F(Wire, ChargingAndModuleMessages) {
  proto::ChargeAccept accept;
  accept.request = "Thor#2";
  accept.spot_name = "CStation1/Spot3";
  accept.spot_position = {8, 14, 0};
  accept.reserved_until = 120.5;
  const auto back = round_trip(accept);
  EXPECT_EQ(back.spot_name, "CStation1/Spot3");
  EXPECT_DOUBLE_EQ(back.reserved_until, 120.5);
  EXPECT_FALSE(back.spot) << "a null handle stays null";
  proto::ExecuteMission exec;
  exec.offer.mission = "Thor#2";
  exec.charging = true;
  exec.reservation = accept;
  EXPECT_EQ(round_trip(exec).reservation.spot_position, (planning::Position{8, 14, 0}));
}
