// The pieces of distributed runs that need no other process: node addresses, node faults and their
// draws, scenario digests, the middleman's settings, the launcher's relay (on loopback), and the BASP
// guard's checks of a frame.

#include "cluster/address.hpp"
#include "cluster/basp_frame.hpp"
#include "cluster/middleman.hpp"
#include "cluster/node_chaos.hpp"
#include "cluster/node_faults.hpp"
#include "cluster/scenario_digest.hpp"
#include "config/scenario.hpp"
#include "protocols/cluster.hpp"
#include "protocols/registry.hpp"
#include "runtime/prepared_run.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/binary_serializer.hpp>
#include <caf/io/middleman.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace hemuro {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(Address, ParsesHostAndPortWithLoopbackByDefault) {
  auto a = cluster::parse_address("--listen", "4242", true);
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 4242);
  a = cluster::parse_address("--join", "10.1.2.3:7", false);
  EXPECT_EQ(a.host, "10.1.2.3");
  EXPECT_EQ(a.port, 7);
  a = cluster::parse_address("--join", "[::1]:65535", false);
  EXPECT_EQ(a.host, "::1");
  EXPECT_EQ(a.port, 65535);
  EXPECT_EQ(cluster::to_string(a), "[::1]:65535");
  EXPECT_EQ(cluster::parse_address("--listen", "0", true).port, 0);
  EXPECT_TRUE(cluster::is_loopback("127.0.0.1"));
  EXPECT_TRUE(cluster::is_loopback("localhost"));
  EXPECT_FALSE(cluster::is_loopback("0.0.0.0"));
}

TEST(Address, BadAddressesNameTheOptionAndTheFault) {
  EXPECT_EQ(error_of([] { cluster::parse_address("--join", "host:0", false); }),
            "--join 'host:0': port '0' is not a number from 1 to 65535");
  EXPECT_EQ(error_of([] { cluster::parse_address("--join", "host:99999", false); }),
            "--join 'host:99999': port '99999' is not a number from 1 to 65535");
  EXPECT_EQ(error_of([] { cluster::parse_address("--listen", "host:http", true); }),
            "--listen 'host:http': port 'http' is not a number from 0 to 65535");
  EXPECT_EQ(error_of([] { cluster::parse_address("--join", ":80", false); }), "--join ':80': the host is empty");
  EXPECT_EQ(error_of([] { cluster::parse_address("--join", "", false); }), "--join '': expected [HOST:]PORT");
  EXPECT_EQ(error_of([] { cluster::parse_address("--join", "::1:80", false); }),
            "--join '::1:80': an IPv6 host goes in brackets: [::1]:PORT");
  EXPECT_EQ(error_of([] { cluster::parse_address("--join", "a b:80", false); }),
            "--join 'a b:80': the host holds a character no host name or address has");
}

const std::string node_fault_forms =
  "expected 'kill NODE at T', 'stop NODE at T [for D]' or 'cut NODE at T [for D]'";

TEST(NodeFaults, ParseKillAndStop) {
  auto f = cluster::parse_node_fault("kill node1 at 8.5");
  EXPECT_EQ(f.kind, cluster::NodeFault::Kind::kill);
  EXPECT_EQ(f.node, "node1");
  EXPECT_DOUBLE_EQ(f.at, 8.5);
  f = cluster::parse_node_fault("stop node2 at 3 for 10");
  EXPECT_EQ(f.kind, cluster::NodeFault::Kind::stop);
  EXPECT_DOUBLE_EQ(f.duration, 10.0);
  EXPECT_EQ(error_of([] { cluster::parse_node_fault("explode node1 at 3"); }),
            "--node-fault 'explode node1 at 3': unknown node fault 'explode' (kill, stop, cut)");
  EXPECT_EQ(error_of([] { cluster::parse_node_fault("kill node1 at soon"); }),
            "--node-fault 'kill node1 at soon': the time 'soon' is not a time in seconds from 0 to 1e7");
  EXPECT_EQ(error_of([] { cluster::parse_node_fault("kill node1 at 3 for 4"); }),
            "--node-fault 'kill node1 at 3 for 4': " + node_fault_forms);
}

TEST(NodeFaults, ParseCutsForGoodAndForAWhile) {
  auto f = cluster::parse_node_fault("cut node2 at 9.5");
  EXPECT_EQ(f.kind, cluster::NodeFault::Kind::cut);
  EXPECT_EQ(f.node, "node2");
  EXPECT_DOUBLE_EQ(f.at, 9.5);
  EXPECT_DOUBLE_EQ(f.duration, 0.0);
  EXPECT_EQ(cluster::kind_name(f), "cut");
  f = cluster::parse_node_fault("cut node1 at 3 for 20");
  EXPECT_DOUBLE_EQ(f.duration, 20.0);
  EXPECT_EQ(cluster::kind_name(f), "cut-for");
  EXPECT_EQ(cluster::kind_name(cluster::parse_node_fault("stop node1 at 3 for 2")), "stop-for");
  EXPECT_EQ(cluster::kind_name(cluster::parse_node_fault("kill node1 at 3")), "kill");
  EXPECT_EQ(error_of([] { cluster::parse_node_fault("cut node1 at 3 for 0"); }),
            "--node-fault 'cut node1 at 3 for 0': the duration must be > 0");
  EXPECT_EQ(error_of([] { cluster::parse_node_fault("cut node1 at 3 for"); }),
            "--node-fault 'cut node1 at 3 for': " + node_fault_forms);
}

TEST(Middleman, NodesOpenNoAutomaticConnectionsThatWouldBypassTheRelay) {
  caf::actor_system_config cfg;
  cluster::configure_middleman(cfg);
  EXPECT_FALSE(caf::get_or(cfg, "middleman.enable-automatic-connections", true));
}

TEST(NodeChaos, SchedulesAreSeededNeverLoseEveryNodeAndStayInTheHorizon) {
  EXPECT_EQ(cluster::draw_node_faults(7, 3, 3, 60.0, 10.0), cluster::draw_node_faults(7, 3, 3, 60.0, 10.0));
  EXPECT_TRUE(cluster::draw_node_faults(7, 3, 1, 60.0, 10.0).empty()) << "one robots node: losing it leaves no robot";
  std::map<std::string, int> targets, kinds;
  for (std::size_t run = 0; run < 300; ++run) {
    const auto faults = cluster::draw_node_faults(1, run, 3, 60.0, 10.0);
    ASSERT_GE(faults.size(), 1u);
    ASSERT_LE(faults.size(), 2u);
    std::set<std::string> nodes;
    for (const auto& text : faults) {
      const auto f = cluster::parse_node_fault(text);  // every drawn fault is one --node-fault takes
      EXPECT_GE(f.at, 1.0);
      EXPECT_LE(f.at, 60.0);
      EXPECT_TRUE(nodes.insert(f.node).second) << "two faults on " << f.node;
      ++targets[f.node];
      ++kinds[cluster::kind_name(f)];
    }
  }
  EXPECT_EQ(targets.size(), 3u) << "every robots node is drawn sometimes";
  EXPECT_EQ(kinds.size(), 5u) << "kill, stop, stop-for, cut, cut-for";
}

// With an owners node, about half the schedules also kill or stop it (never cut: it is not relayed);
// the robots nodes' draws stay those of a run without it.
TEST(NodeChaos, AnOwnersNodeIsKilledOrStoppedInAboutHalfTheSchedules) {
  std::map<std::string, int> kinds;
  int with_owners = 0;
  for (std::size_t run = 0; run < 300; ++run) {
    const auto plain = cluster::draw_node_faults(4, run, 2, 60.0, 10.0);
    const auto faults = cluster::draw_node_faults(4, run, 2, 60.0, 10.0, true);
    ASSERT_GE(faults.size(), plain.size());
    EXPECT_TRUE(std::equal(plain.begin(), plain.end(), faults.begin())) << "run " << run;
    for (std::size_t i = plain.size(); i < faults.size(); ++i) {
      const auto f = cluster::parse_node_fault(faults[i]);
      EXPECT_EQ(f.node, "owners");
      EXPECT_NE(f.kind, cluster::NodeFault::Kind::cut) << faults[i];
      ++kinds[cluster::kind_name(f)];
    }
    with_owners += faults.size() > plain.size();
  }
  EXPECT_GT(with_owners, 100);
  EXPECT_LT(with_owners, 200);
  EXPECT_EQ(kinds.size(), 3u) << "kill, stop, stop-for";
}

// Stops and cuts for a while straddle the connection timeout in wall time, whatever the factor.
TEST(NodeChaos, PausesAreDrawnInWallSecondsAroundTheConnectionTimeout) {
  for (const double factor : {5.0, 20.0}) {
    bool shorter = false, longer = false;
    for (std::size_t run = 0; run < 300; ++run)
      for (const auto& text : cluster::draw_node_faults(2, run, 2, 60.0, factor)) {
        const auto f = cluster::parse_node_fault(text);
        if (f.duration <= 0) continue;
        const double wall = f.duration / factor;
        EXPECT_GE(wall, 0.5 - 1e-2) << text;
        EXPECT_LE(wall, 4.0 + 1e-2) << text;
        shorter = shorter || wall < 1.5;
        longer = longer || wall > 2.0;
      }
    EXPECT_TRUE(shorter && longer) << "factor " << factor;
  }
}

// A run that cannot even start counts as a failing schedule and is kept, with several runs at once.
TEST(NodeChaos, FailingRunsAreCountedAndKeptInOrder) {
  cluster::NodeChaosOptions o;
  o.program = std::filesystem::path(HEMURO_SOURCE_DIR) / "no-such-program";
  o.scenario = "scenarios/empty.yaml";
  o.deal = {{"Robo0"}, {"Robo1"}};
  o.runs = 5;
  o.jobs = 3;
  o.out = std::filesystem::temp_directory_path() / "hemuro-node-chaos-test";
  std::size_t seen = 0;
  const auto report = cluster::run_node_chaos(o, [&](const cluster::NodeChaosRun& r) {
    ++seen;
    EXPECT_FALSE(r.ok());
  });
  EXPECT_EQ(seen, 5u);
  EXPECT_EQ(report.runs, 5u);
  EXPECT_EQ(report.violations, 5u);
  ASSERT_EQ(report.failures.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(report.failures[i].index, i);
    ASSERT_FALSE(report.failures[i].violations.empty());
    EXPECT_NE(report.failures[i].violations[0].find("before it listened"), std::string::npos)
      << report.failures[i].violations[0];
    EXPECT_TRUE(std::filesystem::is_directory(report.failures[i].kept));
  }
  std::filesystem::remove_all(o.out);
}

TEST(ScenarioDigest, SameScenarioSameDigestAndDifferentSettingsDiffer) {
  const auto a = runtime::prepare_run("scenarios/hospital.yaml");
  const auto b = runtime::prepare_run("scenarios/hospital.yaml");
  const auto c = runtime::prepare_run("scenarios/hospital.yaml", {{"robots", "4"}});
  EXPECT_EQ(cluster::scenario_digest(a.scenario), cluster::scenario_digest(b.scenario));
  EXPECT_NE(cluster::scenario_digest(a.scenario), cluster::scenario_digest(c.scenario));
  EXPECT_EQ(cluster::scenario_digest(a.scenario).size(), 16u);
}

// A header as CAF's own serializer writes it.
std::vector<char> basp_bytes(caf::io::basp::header h) {
  std::vector<char> buf;
  caf::binary_serializer sink{nullptr, buf};
  EXPECT_FALSE(sink(h));
  return buf;
}

std::string problem_of(const caf::io::basp::header& h, bool first = false, std::size_t limit = 1000) {
  const auto bytes = basp_bytes(h);
  return cluster::basp_header_problem(bytes.data(), std::get<caf::io::basp::header>(cluster::read_basp_header(bytes.data())),
                                      limit, first);
}

TEST(BaspFrame, ReadsTheHeaderAsCafWritesItInNetworkOrder) {
  using caf::io::basp::message_type;
  const caf::io::basp::header h{message_type::direct_message, 0, 0x01020304, 0x1122334455667788, 5, 6};
  const auto bytes = basp_bytes(h);
  ASSERT_EQ(bytes.size(), cluster::basp_header_size);
  EXPECT_EQ(bytes[0], 2);
  EXPECT_EQ(std::vector<char>(bytes.begin() + 4, bytes.begin() + 8), (std::vector<char>{1, 2, 3, 4}));
  EXPECT_EQ(std::get<caf::io::basp::header>(cluster::read_basp_header(bytes.data())), h);
}

TEST(BaspFrame, NamesWhatIsWrongWithAHeader) {
  using caf::io::basp::message_type;
  EXPECT_EQ(problem_of({message_type::direct_message, 0, 10, 0, 5, 6}), "");
  EXPECT_EQ(problem_of({message_type::direct_message, 0, 1001, 0, 5, 6}), "a payload of 1001 bytes claimed (limit 1000)");
  EXPECT_EQ(problem_of({static_cast<message_type>(9), 0, 10, 0, 5, 6}), "unknown operation 0x09");
  EXPECT_EQ(problem_of({message_type::direct_message, 0x80, 10, 0, 5, 6}), "unknown flags 0x80");
  EXPECT_EQ(problem_of({message_type::direct_message, 0, 0, 0, 5, 6}), "a header BASP refuses (operation direct_message)");
  EXPECT_EQ(problem_of({message_type::direct_message, 0, 10, 0, 5, 6}, true),
            "its first frame is direct_message, not a client handshake");
  EXPECT_EQ(problem_of({message_type::client_handshake, 0, 999, 3, 0, 0}, true), "");
  EXPECT_EQ(problem_of({message_type::client_handshake, 0, 70000, 3, 0, 0}, true, 1 << 20),
            "a payload of 70000 bytes claimed (limit 65536)");
  auto bytes = basp_bytes({message_type::heartbeat, 0, 0, 0, 0, 0});
  bytes[1] = 7;
  EXPECT_EQ(cluster::basp_header_problem(bytes.data(), std::get<caf::io::basp::header>(cluster::read_basp_header(bytes.data())),
                                         1000, false),
            "padding bytes not zero");
}

TEST(BaspFrame, ReadsTheTypeNamesOfAMessageAndKnowsTheAnnouncedOnes) {
  caf::actor_system_config cfg;
  cfg.load<caf::io::middleman>();
  proto::register_protocols(cfg);
  caf::actor_system sys{cfg};
  std::vector<char> payload;
  caf::binary_serializer sink{sys, payload};
  std::vector<caf::strong_actor_ptr> stages;
  auto msg = caf::make_message(proto::JoinNode{}, std::string{"x"});
  ASSERT_FALSE(sink(stages, msg));
  const caf::io::basp::header h{caf::io::basp::message_type::direct_message, 0, static_cast<std::uint32_t>(payload.size()), 0, 1, 2};
  const auto names = cluster::basp_message_types(h, payload.data(), payload.size());
  ASSERT_TRUE(std::holds_alternative<std::vector<std::string>>(names)) << std::get<std::string>(names);
  EXPECT_EQ(std::get<std::vector<std::string>>(names), (std::vector<std::string>{"hemuro::JoinNode", "@str"}));
  const auto known = cluster::known_type_names(sys.config());
  EXPECT_EQ(cluster::unknown_type(std::get<std::vector<std::string>>(names), known), std::nullopt);
  EXPECT_EQ(cluster::unknown_type({"@str", "evil::Type"}, known), "evil::Type");
  const std::vector<char> garbage(40, '\x7f');
  EXPECT_TRUE(std::holds_alternative<std::string>(cluster::basp_message_types(h, garbage.data(), garbage.size())));
}

} // namespace
} // namespace hemuro
