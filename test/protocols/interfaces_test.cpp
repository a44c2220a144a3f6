// Every type of every typed interface in protocols/ is registered with CAF
// and survives its binary serializer with every field set: what a distributed
// run puts on the wire. Types are found from the interfaces themselves, so a
// message added to a protocol is covered without touching this test.

#include "protocols/charging.hpp"
#include "protocols/cluster.hpp"
#include "protocols/contract_net.hpp"
#include "protocols/directory.hpp"
#include "protocols/faults.hpp"
#include "protocols/intake.hpp"
#include "protocols/logging.hpp"
#include "protocols/registry.hpp"
#include "protocols/robot.hpp"
#include "protocols/robot_modules.hpp"
#include "protocols/task_module.hpp"
#include "protocols/trace.hpp"
#include "protocols/world.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/binary_deserializer.hpp>
#include <caf/binary_serializer.hpp>
#include <caf/rtti_pair.hpp>
#include <caf/uniform_type_info_map.hpp>

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <type_traits>
#include <typeindex>

using namespace hemuro;

namespace {

template <class T, class = void>
struct is_inspectable_struct : std::false_type {};

// Sets every field to something other than its default, through the types' own inspect overloads.
class Filler {
public:
  using result_type = void;
  static constexpr bool reads_state = false;
  static constexpr bool writes_state = true;

  template <class... Ts>
  void operator()(Ts&&... xs) {
    (fill(xs), ...);
  }

private:
  template <class T>
  void fill(T& x) {
    if constexpr (caf::meta::is_annotation<T>::value) {
    } else if constexpr (std::is_same_v<T, bool>) {
      x = true;
    } else if constexpr (std::is_enum_v<T>) {
      x = static_cast<T>(1);
    } else if constexpr (std::is_arithmetic_v<T>) {
      x = static_cast<T>(7);
    } else if constexpr (std::is_same_v<T, std::string>) {
      x = "value\twith\nodd bytes";
    } else if constexpr (caf::is_typed_actor<T>::value || std::is_same_v<T, caf::actor>) {
      // handles stay invalid: a null handle is what a test can compare
    } else if constexpr (caf::detail::is_list_like<T>::value) {
      typename T::value_type item{};
      fill(item);
      x.push_back(item);
    } else {
      inspect(*this, x);
    }
  }
};

struct Coverage {
  std::set<std::type_index> checked;
  std::size_t interfaces = 0;
};

class Wire : public ::testing::Test {
protected:
  void SetUp() override {
    proto::register_protocols(cfg_);
    sys_ = std::make_unique<caf::actor_system>(cfg_);
  }

  template <class T>
  void check(const char* interface) {
    if constexpr (caf::is_atom_constant<T>::value || std::is_void_v<T>) {
      return;
    } else {
      if (!coverage_.checked.insert(typeid(T)).second) return;
      const std::string& name = sys_->types().portable_name(caf::make_rtti_pair<T>());
      // CAF answers "???" for a type it was never told about, and makes no value of it
      // (its built-in types, such as bool, it knows by number).
      const bool builtin = caf::type_nr<T>::value != 0;
      EXPECT_TRUE(builtin || (!name.empty() && name != "???" && sys_->types().make_value(typeid(T))))
        << typeid(T).name() << " (in " << interface << ") is not registered";
      T value{};
      Filler fill;
      fill(value);
      std::vector<char> sent, back_bytes;
      caf::binary_serializer out{*sys_, sent};
      ASSERT_FALSE(out(value)) << name << ": serialize";
      T back{};
      caf::binary_deserializer in{*sys_, sent};
      ASSERT_FALSE(in(back)) << name << ": deserialize";
      caf::binary_serializer again{*sys_, back_bytes};
      ASSERT_FALSE(again(back)) << name << ": serialize again";
      EXPECT_EQ(sent, back_bytes) << name << " (in " << interface << ") changed on its way through the wire";
    }
  }

  template <class... Is, class... Os>
  void check_signature(caf::typed_mpi<caf::detail::type_list<Is...>, caf::output_tuple<Os...>>*, const char* interface) {
    (check<Is>(interface), ...);
    (check<Os>(interface), ...);
  }

  template <class Handle>
  void check_interface(const char* interface) {
    ++coverage_.interfaces;
    check_all(static_cast<typename Handle::signatures*>(nullptr), interface);
  }

  template <class... Sigs>
  void check_all(caf::detail::type_list<Sigs...>*, const char* interface) {
    (check_signature(static_cast<Sigs*>(nullptr), interface), ...);
  }

  caf::actor_system_config cfg_;
  std::unique_ptr<caf::actor_system> sys_;
  Coverage coverage_;
};

} // namespace

TEST_F(Wire, EveryTypeOfEveryInterfaceIsRegisteredAndRoundTrips) {
  check_interface<proto::MissionInitiator>("MissionInitiator");
  check_interface<proto::MissionParticipant>("MissionParticipant");
  check_interface<proto::MissionOwner>("MissionOwner");
  check_interface<proto::TaskModule>("TaskModule");
  check_interface<proto::ChargingClient>("ChargingClient");
  check_interface<proto::ChargingSpot>("ChargingSpot");
  check_interface<proto::ChargingStation>("ChargingStation");
  check_interface<proto::SpotObserver>("SpotObserver");
  check_interface<proto::Directory>("Directory");
  check_interface<proto::WorldService>("WorldService");
  check_interface<proto::MotionSubscriber>("MotionSubscriber");
  check_interface<proto::Logger>("Logger");
  check_interface<proto::Recorder>("Recorder");
  check_interface<proto::FaultTarget>("FaultTarget");
  check_interface<proto::RobotPublic>("RobotPublic");
  check_interface<proto::BidderModule>("BidderModule");
  check_interface<proto::ExecutorModule>("ExecutorModule");
  check_interface<proto::BatteryModule>("BatteryModule");
  check_interface<proto::StatusReporterModule>("StatusReporterModule");
  check_interface<proto::ModuleHost>("ModuleHost");
  check_interface<proto::NodeAgent>("NodeAgent");
  check_interface<proto::NodeHub>("NodeHub");
  EXPECT_EQ(coverage_.interfaces, 22u);
  EXPECT_GE(coverage_.checked.size(), 70u) << "every message type of every conversation";
}

TEST_F(Wire, FilledValuesReallyDifferFromDefaults) {
  // The filler is what makes the round trip meaningful: it must reach nested fields.
  proto::CallForProposals filled{};
  Filler fill;
  fill(filled);
  EXPECT_EQ(filled.offer.goals.size(), 1u);
  EXPECT_EQ(filled.offer.goals[0].position.x, 7.0);
  EXPECT_EQ(filled.owner_name, "value\twith\nodd bytes");
  EXPECT_EQ(filled.auction, 7u);
  history::Event e{};
  fill(e);
  EXPECT_EQ(e.kind, static_cast<history::Kind>(1));
  EXPECT_TRUE(e.ok);
}
