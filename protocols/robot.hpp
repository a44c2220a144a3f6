#pragma once
// A robot agent's public face: every conversation other actors hold with a
// robot goes to this one handle, which stays valid while the agent restarts
// its modules behind it.

#include "protocols/charging.hpp"
#include "protocols/contract_net.hpp"
#include "protocols/faults.hpp"
#include "protocols/task_module.hpp"
#include "protocols/world.hpp"

namespace hemuro::proto {

using RobotPublic = MissionParticipant::extend_with<TaskModule, ChargingClient, MotionSubscriber, FaultTarget>;

} // namespace hemuro::proto
