#include "protocols/registry.hpp"

#include "protocols/charging.hpp"
#include "protocols/contract_net.hpp"
#include "protocols/directory.hpp"
#include "protocols/faults.hpp"
#include "protocols/logging.hpp"
#include "protocols/robot_modules.hpp"
#include "protocols/task_module.hpp"
#include "protocols/world.hpp"

#include <caf/actor_system_config.hpp>

namespace hemuro::proto {

void register_protocols(caf::actor_system_config& cfg) {
  // shared values
  cfg.add_message_type<Position>("hemuro::Position")
    .add_message_type<Goal>("hemuro::Goal")
    .add_message_type<MissionOffer>("hemuro::MissionOffer");
  // contract_net.hpp
  cfg.add_message_type<CallForProposals>("hemuro::CallForProposals")
    .add_message_type<Proposal>("hemuro::Proposal")
    .add_message_type<Refusal>("hemuro::Refusal")
    .add_message_type<AcceptProposal>("hemuro::AcceptProposal")
    .add_message_type<RejectProposal>("hemuro::RejectProposal")
    .add_message_type<Confirm>("hemuro::Confirm")
    .add_message_type<StartMission>("hemuro::StartMission")
    .add_message_type<InformDone>("hemuro::InformDone")
    .add_message_type<Failure>("hemuro::Failure")
    .add_message_type<CancelMission>("hemuro::CancelMission");
  // task_module.hpp
  cfg.add_message_type<AddTask>("hemuro::AddTask")
    .add_message_type<TaskAck>("hemuro::TaskAck")
    .add_message_type<AddEmergency>("hemuro::AddEmergency");
  // charging.hpp
  cfg.add_message_type<ChargeRequest>("hemuro::ChargeRequest")
    .add_message_type<ChargeBid>("hemuro::ChargeBid")
    .add_message_type<ChargeRefusal>("hemuro::ChargeRefusal")
    .add_message_type<ChargeAward>("hemuro::ChargeAward")
    .add_message_type<ChargeAccept>("hemuro::ChargeAccept")
    .add_message_type<ChargeArrived>("hemuro::ChargeArrived")
    .add_message_type<ChargeDelivered>("hemuro::ChargeDelivered")
    .add_message_type<ChargeComplete>("hemuro::ChargeComplete")
    .add_message_type<ChargeAbort>("hemuro::ChargeAbort")
    .add_message_type<ReserveSpot>("hemuro::ReserveSpot")
    .add_message_type<SpotReserved>("hemuro::SpotReserved")
    .add_message_type<SpotChanged>("hemuro::SpotChanged");
  // world.hpp
  cfg.add_message_type<MotionUpdate>("hemuro::MotionUpdate")
    .add_message_type<Attach>("hemuro::Attach")
    .add_message_type<AttachAck>("hemuro::AttachAck")
    .add_message_type<LegQuery>("hemuro::LegQuery")
    .add_message_type<LegPlan>("hemuro::LegPlan")
    .add_message_type<PlanLegs>("hemuro::PlanLegs")
    .add_message_type<LegPlans>("hemuro::LegPlans")
    .add_message_type<MoveCommand>("hemuro::MoveCommand")
    .add_message_type<MotionDone>("hemuro::MotionDone")
    .add_message_type<StopMotion>("hemuro::StopMotion");
  // directory.hpp
  cfg.add_message_type<RobotEntry>("hemuro::RobotEntry")
    .add_message_type<StationEntry>("hemuro::StationEntry")
    .add_message_type<RegisterRobot>("hemuro::RegisterRobot")
    .add_message_type<RegisterStation>("hemuro::RegisterStation")
    .add_message_type<AgentStatus>("hemuro::AgentStatus")
    .add_message_type<FindRobots>("hemuro::FindRobots")
    .add_message_type<FindStations>("hemuro::FindStations")
    .add_message_type<DirectorySnapshot>("hemuro::DirectorySnapshot")
    .add_message_type<LastStatus>("hemuro::LastStatus");
  // faults.hpp
  cfg.add_message_type<InjectFault>("hemuro::InjectFault");
  // logging.hpp
  cfg.add_message_type<LogLine>("hemuro::LogLine")
    .add_message_type<MissionEvent>("hemuro::MissionEvent")
    .add_message_type<ChargingEvent>("hemuro::ChargingEvent");
  // robot_modules.hpp
  cfg.add_message_type<RobotSnapshot>("hemuro::RobotSnapshot")
    .add_message_type<EstimateOffer>("hemuro::EstimateOffer")
    .add_message_type<BidEstimate>("hemuro::BidEstimate")
    .add_message_type<ExecuteMission>("hemuro::ExecuteMission")
    .add_message_type<ExecutionProgress>("hemuro::ExecutionProgress")
    .add_message_type<ExecutionEnded>("hemuro::ExecutionEnded")
    .add_message_type<AbortExecution>("hemuro::AbortExecution")
    .add_message_type<ChargingDone>("hemuro::ChargingDone")
    .add_message_type<ConsumeEnergy>("hemuro::ConsumeEnergy")
    .add_message_type<MissionEnergy>("hemuro::MissionEnergy")
    .add_message_type<BatteryLevel>("hemuro::BatteryLevel")
    .add_message_type<Docked>("hemuro::Docked")
    .add_message_type<CancelCharge>("hemuro::CancelCharge")
    .add_message_type<ChargeNeeded>("hemuro::ChargeNeeded")
    .add_message_type<ChargeFinished>("hemuro::ChargeFinished");
}

} // namespace hemuro::proto
