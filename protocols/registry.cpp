#include "protocols/registry.hpp"

#include "protocols/charging.hpp"
#include "protocols/cluster.hpp"
#include "protocols/contract_net.hpp"
#include "protocols/directory.hpp"
#include "protocols/faults.hpp"
#include "protocols/intake.hpp"
#include "protocols/logging.hpp"
#include "protocols/robot_modules.hpp"
#include "protocols/task_module.hpp"
#include "protocols/trace.hpp"
#include "protocols/world.hpp"

#include <caf/actor_system_config.hpp>

namespace hemuro::proto {

void register_protocols(caf::actor_system_config& cfg) {
  // shared values
  cfg.add_message_type<Position>("hemuro::Position")
    .add_message_type<Goal>("hemuro::Goal")
    .add_message_type<MissionOffer>("hemuro::MissionOffer")
    .add_message_type<MissionSpec>("hemuro::MissionSpec");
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
    .add_message_type<OutcomeAck>("hemuro::OutcomeAck")
    .add_message_type<CancelMission>("hemuro::CancelMission")
    .add_message_type<QueryMission>("hemuro::QueryMission")
    .add_message_type<MissionState>("hemuro::MissionState");
  // intake.hpp
  cfg.add_message_type<SubmitMission>("hemuro::SubmitMission")
    .add_message_type<WithdrawMission>("hemuro::WithdrawMission")
    .add_message_type<IntakeAnswer>("hemuro::IntakeAnswer")
    .add_message_type<ListMissions>("hemuro::ListMissions")
    .add_message_type<MissionEntry>("hemuro::MissionEntry")
    .add_message_type<std::vector<MissionEntry>>("std::vector<hemuro::MissionEntry>");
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
    .add_message_type<StopMotion>("hemuro::StopMotion")
    .add_message_type<DrainBattery>("hemuro::DrainBattery")
    .add_message_type<ChargeBattery>("hemuro::ChargeBattery")
    .add_message_type<BatteryReading>("hemuro::BatteryReading")
    .add_message_type<StallRobot>("hemuro::StallRobot");
  // directory.hpp
  cfg.add_message_type<RobotEntry>("hemuro::RobotEntry")
    .add_message_type<StationEntry>("hemuro::StationEntry")
    .add_message_type<OwnerEntry>("hemuro::OwnerEntry")
    .add_message_type<RegisterRobot>("hemuro::RegisterRobot")
    .add_message_type<RegisterStation>("hemuro::RegisterStation")
    .add_message_type<RegisterOwner>("hemuro::RegisterOwner")
    .add_message_type<AgentStatus>("hemuro::AgentStatus")
    .add_message_type<FindRobots>("hemuro::FindRobots")
    .add_message_type<FindStations>("hemuro::FindStations")
    .add_message_type<FindOwner>("hemuro::FindOwner")
    .add_message_type<DirectorySnapshot>("hemuro::DirectorySnapshot")
    .add_message_type<LastStatus>("hemuro::LastStatus")
    .add_message_type<CandidateQuery>("hemuro::CandidateQuery")
    .add_message_type<FindCandidates>("hemuro::FindCandidates")
    .add_message_type<CandidateList>("hemuro::CandidateList")
    .add_message_type<std::vector<CandidateList>>("std::vector<hemuro::CandidateList>")
    .add_message_type<std::vector<RobotEntry>>("std::vector<hemuro::RobotEntry>")
    .add_message_type<std::vector<StationEntry>>("std::vector<hemuro::StationEntry>")
    .add_message_type<std::vector<OwnerEntry>>("std::vector<hemuro::OwnerEntry>")
    .add_message_type<std::vector<AgentStatus>>("std::vector<hemuro::AgentStatus>");
  // cluster.hpp
  cfg.add_message_type<EndNode>("hemuro::EndNode")
    .add_message_type<NodeCounts>("hemuro::NodeCounts")
    .add_message_type<JoinNode>("hemuro::JoinNode")
    .add_message_type<NodeWelcome>("hemuro::NodeWelcome")
    .add_message_type<StartOwners>("hemuro::StartOwners")
    .add_message_type<JournalAppend>("hemuro::JournalAppend")
    .add_message_type<JournalRead>("hemuro::JournalRead")
    .add_message_type<JournalAnswer>("hemuro::JournalAnswer");
  // faults.hpp
  cfg.add_message_type<InjectFault>("hemuro::InjectFault");
  // logging.hpp
  cfg.add_message_type<LogLine>("hemuro::LogLine");
  // trace.hpp
  cfg.add_message_type<history::Event>("hemuro::HistoryEvent")
    .add_message_type<history::History>("hemuro::History")
    .add_message_type<Trace>("hemuro::Trace")
    .add_message_type<GetHistory>("hemuro::GetHistory");
  // robot_modules.hpp
  cfg.add_message_type<RobotSnapshot>("hemuro::RobotSnapshot")
    .add_message_type<EstimateOffer>("hemuro::EstimateOffer")
    .add_message_type<BidEstimate>("hemuro::BidEstimate")
    .add_message_type<ExecuteMission>("hemuro::ExecuteMission")
    .add_message_type<ExecutionProgress>("hemuro::ExecutionProgress")
    .add_message_type<ExecutionEnded>("hemuro::ExecutionEnded")
    .add_message_type<AbortExecution>("hemuro::AbortExecution")
    .add_message_type<ChargingDone>("hemuro::ChargingDone")
    .add_message_type<MissionEnergy>("hemuro::MissionEnergy")
    .add_message_type<BatteryLevel>("hemuro::BatteryLevel")
    .add_message_type<Docked>("hemuro::Docked")
    .add_message_type<CancelCharge>("hemuro::CancelCharge")
    .add_message_type<ChargeNeeded>("hemuro::ChargeNeeded")
    .add_message_type<ChargeFinished>("hemuro::ChargeFinished");
}

} // namespace hemuro::proto
