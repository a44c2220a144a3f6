// The fleet supervisor restarts a crashed robot agent from its last status.

#include "actors/fleet_supervisor.hpp"
#include "config/model_file.hpp"

#include "virtual_run.hpp"

#include <caf/event_based_actor.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro;
using ::testing::HasSubstr;

TEST(FleetSupervisor, RestartsACrashedAgentWithItsLastBatteryLevel) {
  std::shared_ptr<physics::World> world = physics::make_kinematic_world(physics::make_empty_world({}));
  world->add_robot("R1", physics::BodySpec{}, physics::Pose{});
  hemuro::test_support::VirtualRun run{1, world};
  auto model = std::make_shared<planning::RobotModel>(
    config::load_robot_model(std::string{HEMURO_SOURCE_DIR} + "/models/generic_ugv.yaml"));
  actors::RobotAgentConfig robot;
  robot.robot = actors::RobotIdentity{"R1", model, {0, 0, 0}};
  robot.initial.name = "R1";
  robot.initial.model = model->name;
  robot.initial.battery = 64.0;
  actors::FleetConfig fleet;
  fleet.robots = {robot};
  fleet.restart_delay = 1.0;
  run.keep(actors::spawn_fleet_supervisor(run.sys(), run.env, fleet));
  run.run_until(3.0);
  // Crash the agent through the directory's entry for it.
  auto entries = std::make_shared<std::vector<proto::RobotEntry>>();
  auto asker = run.sys().spawn([d = run.env.services.directory, entries](caf::event_based_actor* me) {
    me->request(d, caf::infinite, proto::FindRobots{}).then([entries](const std::vector<proto::RobotEntry>& e) { *entries = e; });
  });
  run.run_until(4.0);
  ASSERT_EQ(entries->size(), 1u);
  caf::anon_send(entries->front().robot, proto::InjectFault{"agent", "test"});
  run.run_until(10.0);
  const std::string log = run.log();
  EXPECT_THAT(log, HasSubstr("[Supervisor] R1 went down"));
  EXPECT_THAT(log, HasSubstr("[Supervisor] Restarting R1 at 64.000000 % battery"));
  EXPECT_THAT(log, HasSubstr("[Directory] Robot R1 went down"));
  caf::anon_send_exit(asker, caf::exit_reason::user_shutdown);
}
