// Supervisors: one for one and all for one restarts, restart intensity and
// escalation, and faults routed down the tree by name.

#include "actors/supervisor.hpp"

#include "virtual_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <map>

using namespace hemuro;
using ::testing::HasSubstr;

namespace {

using Starts = std::shared_ptr<std::map<std::string, int>>;

// A child that counts its starts and crashes (or hangs up) when a fault reaches it.
class Worker : public actors::ActorBase<proto::FaultTarget> {
public:
  Worker(caf::actor_config& cfg, actors::Environment env, std::string name, Starts starts)
    : ActorBase(cfg, std::move(env), actors::ActorKind::agent, name), starts_(std::move(starts)) {
    ++(*starts_)[name];
  }
  behavior_type make_behavior() override {
    return {[](const proto::InjectFault& f) { crash(f); }};
  }

private:
  Starts starts_;
};

// A child whose every start fails as one that no restart can mend (an unreadable journal header).
class Doomed : public actors::ActorBase<proto::FaultTarget> {
public:
  Doomed(caf::actor_config& cfg, actors::Environment env, std::string name, Starts starts)
    : ActorBase(cfg, std::move(env), actors::ActorKind::owner, name), starts_(std::move(starts)) {
    ++(*starts_)[name];
  }
  behavior_type make_behavior() override { throw actors::PermanentFault("journal/X.journal: not a hemuro journal"); }

private:
  Starts starts_;
};

actors::ChildSpec worker(const actors::Environment& env, std::string name, Starts starts) {
  return {name, actors::Restart::permanent, false, [env, name, starts](caf::actor_system& sys, std::uint32_t) {
            return caf::actor_cast<caf::actor>(actors::spawn_counted<Worker>(sys, env, name, starts));
          }};
}

actors::SupervisorSpec spec(std::string name, actors::Strategy strategy, int intensity = 3) {
  actors::SupervisorSpec s;
  s.name = std::move(name);
  s.strategy = strategy;
  s.intensity = intensity;
  s.period = 60.0;
  s.restart_delay = 1.0;
  return s;
}

proto::InjectFault crash(std::string target) { return {std::move(target), proto::FaultKind::crash, 0.0, "test"}; }
proto::InjectFault kill(std::string target) { return {std::move(target), proto::FaultKind::kill, 0.0, "test"}; }

struct SupervisorTest : ::testing::Test {
  test_support::VirtualRun run;
  Starts starts = std::make_shared<std::map<std::string, int>>();
};

} // namespace

TEST_F(SupervisorTest, OneForOneRestartsOnlyTheChildThatCrashed) {
  auto s = spec("pair", actors::Strategy::one_for_one);
  s.children = {worker(run.env, "A", starts), worker(run.env, "B", starts)};
  auto sup = run.keep(actors::spawn_supervisor(run.sys(), run.env, s));
  run.run_until(1.0);
  caf::anon_send(sup, crash("A"));
  run.run_until(1.5);
  EXPECT_EQ((*starts)["A"], 1) << "not before the restart delay";
  run.run_until(3.0);
  EXPECT_EQ((*starts)["A"], 2);
  EXPECT_EQ((*starts)["B"], 1);
  EXPECT_EQ(run.count(history::Kind::actor_down), 1u);
  EXPECT_EQ(run.count(history::Kind::actor_restarted), 1u);
}

TEST_F(SupervisorTest, AllForOneRestartsEveryChild) {
  auto s = spec("station", actors::Strategy::all_for_one);
  s.children = {worker(run.env, "A", starts), worker(run.env, "B", starts), worker(run.env, "C", starts)};
  auto sup = run.keep(actors::spawn_supervisor(run.sys(), run.env, s));
  run.run_until(1.0);
  caf::anon_send(sup, kill("B"));
  run.run_until(3.0);
  EXPECT_EQ((*starts)["A"], 2);
  EXPECT_EQ((*starts)["B"], 2);
  EXPECT_EQ((*starts)["C"], 2);
  caf::anon_send(sup, crash("C"));
  run.run_until(5.0);
  EXPECT_EQ((*starts)["A"], 3) << "and again: the supervisor still knows all of them";
}

TEST_F(SupervisorTest, TooManyRestartsEscalateToTheParentWhichRestartsTheSubtree) {
  auto inner = spec("inner", actors::Strategy::one_for_one, 2);
  inner.children = {worker(run.env, "A", starts)};
  auto outer = spec("outer", actors::Strategy::one_for_one, 5);
  outer.children = {{"inner", actors::Restart::permanent, true, [env = run.env, inner](caf::actor_system& sys, std::uint32_t) {
                       return caf::actor_cast<caf::actor>(actors::spawn_supervisor(sys, env, inner));
                     }}};
  auto sup = run.keep(actors::spawn_supervisor(run.sys(), run.env, outer));
  run.run_until(1.0);
  for (int i = 0; i < 3; ++i) {
    caf::anon_send(sup, crash("A"));  // routed through "inner"
    run.run_until(run.now() + 2.0);
  }
  // Two restarts were allowed; the third crash made "inner" give up, and "outer" started it afresh.
  EXPECT_THAT(run.log(), HasSubstr("[inner] A went down too often"));
  EXPECT_THAT(run.log(), HasSubstr("[outer] inner went down"));
  EXPECT_EQ((*starts)["A"], 4) << "the first start, two restarts, and the fresh subtree";
  caf::anon_send(sup, crash("A"));
  run.run_until(run.now() + 2.0);
  EXPECT_EQ((*starts)["A"], 5) << "the fresh subtree restarts its child again";
}

TEST_F(SupervisorTest, FaultsFindTheirTargetByNameThroughNestedSupervisors) {
  auto fleet = spec("fleet", actors::Strategy::one_for_one);
  fleet.children = {worker(run.env, "Thor", starts)};
  auto owners = spec("owners", actors::Strategy::one_for_one);
  owners.children = {worker(run.env, "Thor/owner", starts)};
  auto root = spec("scenario", actors::Strategy::one_for_one);
  auto nested = [env = run.env](actors::SupervisorSpec s) {
    return actors::ChildSpec{s.name, actors::Restart::permanent, true, [env, s](caf::actor_system& sys, std::uint32_t) {
                               return caf::actor_cast<caf::actor>(actors::spawn_supervisor(sys, env, s));
                             }};
  };
  root.children = {nested(fleet), nested(owners)};
  auto sup = run.keep(actors::spawn_supervisor(run.sys(), run.env, root));
  run.run_until(1.0);
  caf::anon_send(sup, crash("Thor/owner"));
  run.run_until(3.0);
  EXPECT_EQ((*starts)["Thor/owner"], 2) << "the owner of Thor, not a part of the robot Thor";
  EXPECT_EQ((*starts)["Thor"], 1);
  caf::anon_send(sup, kill("Thor"));
  run.run_until(5.0);
  EXPECT_EQ((*starts)["Thor"], 2);
}

// A standby (an owner hosted on another node) is held back until its flag is cleared and the tree is
// told; it then starts, is restarted as any child, and a supervisor restarted later starts it at once.
TEST_F(SupervisorTest, AStandbyStartsOnlyWhenReleasedAndStaysStartedAcrossRestarts) {
  auto standby = std::make_shared<std::atomic<bool>>(true);
  auto inner = spec("owners", actors::Strategy::one_for_one, 1);
  inner.children = {worker(run.env, "A", starts), worker(run.env, "B", starts)};
  inner.children[1].standby = standby;
  auto outer = spec("scenario", actors::Strategy::one_for_one, 5);
  outer.children = {{"owners", actors::Restart::permanent, true, [env = run.env, inner](caf::actor_system& sys, std::uint32_t) {
                       return caf::actor_cast<caf::actor>(actors::spawn_supervisor(sys, env, inner));
                     }}};
  auto sup = run.keep(actors::spawn_supervisor(run.sys(), run.env, outer));
  run.run_until(1.0);
  EXPECT_EQ((*starts)["A"], 1);
  EXPECT_EQ((*starts)["B"], 0) << "held back while its flag is set";
  caf::anon_send(sup, actors::release_atom::value);
  run.run_until(2.0);
  EXPECT_EQ((*starts)["B"], 0) << "told, but its flag is still set";
  standby->store(false);
  caf::anon_send(sup, actors::release_atom::value);
  run.run_until(3.0);
  EXPECT_EQ((*starts)["B"], 1) << "released through the nested supervisor";
  caf::anon_send(sup, actors::release_atom::value);
  run.run_until(4.0);
  EXPECT_EQ((*starts)["B"], 1) << "a second release starts nothing twice";
  caf::anon_send(sup, crash("B"));
  run.run_until(6.0);
  EXPECT_EQ((*starts)["B"], 2) << "restarted as any child";
  for (int i = 0; i < 2; ++i) {  // "owners" gives up, and "scenario" starts it afresh
    caf::anon_send(sup, crash("A"));
    run.run_until(run.now() + 2.0);
  }
  EXPECT_THAT(run.log(), HasSubstr("[scenario] owners went down"));
  EXPECT_EQ((*starts)["B"], 3) << "the fresh subtree starts the released standby at once";
}

// A permanent fault is not restarted, not by its supervisor nor by any above it: each gives up at once
// with the fault's message, which reaches the root (and so the run's end), said once.
TEST_F(SupervisorTest, APermanentFaultEscalatesToTheRootAtOnceInsteadOfCrashLooping) {
  auto inner = spec("owners", actors::Strategy::one_for_one, 100);
  inner.children = {{"X/owner", actors::Restart::permanent, false, [env = run.env, starts = starts](caf::actor_system& sys, std::uint32_t) {
                       return caf::actor_cast<caf::actor>(actors::spawn_counted<Doomed>(sys, env, "X/owner", starts));
                     }},
                    worker(run.env, "A", starts)};
  auto outer = spec("scenario", actors::Strategy::one_for_one, 100);
  outer.children = {{"owners", actors::Restart::permanent, true, [env = run.env, inner](caf::actor_system& sys, std::uint32_t) {
                       return caf::actor_cast<caf::actor>(actors::spawn_supervisor(sys, env, inner));
                     }}};
  run.keep(actors::spawn_supervisor(run.sys(), run.env, outer));
  run.run_until(30.0);
  EXPECT_EQ((*starts)["X/owner"], 1) << "never restarted, though the intensity allows 100 restarts";
  EXPECT_EQ((*starts)["A"], 1) << "its sibling ends with the tree, not restarted either";
  EXPECT_THAT(run.log(), HasSubstr("[owners] X/owner: journal/X.journal: not a hemuro journal; a restart cannot mend it"));
  std::size_t said = 0;
  for (std::size_t at = 0; (at = run.log().find("cannot mend", at)) != std::string::npos; ++at) ++said;
  EXPECT_EQ(said, 1u) << "one message";
  bool root_down = false;
  for (const auto& e : run.history())
    root_down |= e.kind == history::Kind::actor_down && e.name == "scenario" && e.reason.find("not a hemuro journal") != std::string::npos;
  EXPECT_TRUE(root_down) << "the root gives up with the fault's message";
}
