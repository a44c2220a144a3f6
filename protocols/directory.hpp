#pragma once
// The directory replaces the original's UDP broadcast: who is there, what
// they are, where they are and how they are doing.
//
//   robot   --RegisterRobot------> directory   reply true, or false when the name is taken by another live agent
//   station --RegisterStation----> directory   reply true / false; repeated every refresh period
//   owner   --RegisterOwner------> directory   reply true / false; repeated every refresh period
//   robot   --AgentStatus--------> directory   every status period (1 s): status, pose, battery, mission,
//                                               and its entry, so that a restarted directory learns it again
//   owner   --FindRobots---------> directory   reply RobotEntries: alive and not in failure, by category
//   owner   --FindCandidates-----> directory   reply one CandidateList per query: the k best robots for a
//                                               mission (capable by its filters, accepting work, nearest
//                                               by distance plus wait), from a spatial index of the
//                                               statuses; k = 0: every live robot that passes the filters
//   robot   --FindStations-------> directory   reply StationEntries
//   robot   --FindOwner----------> directory   reply the owner of that name (empty when unknown): where a
//                                               robot reports an outcome once its owner has restarted
//   anyone  --DirectorySnapshot--> directory   reply the latest status of every robot (dashboard, reports)
//   supervisor --LastStatus-------> directory   reply the last status of a robot, also of one that went down
//                                               (empty when never seen): a restarted agent resumes from it
// The directory monitors everything registered and drops what goes down.
// What it knows is soft state, refreshed by statuses and re-registrations:
// a restarted directory is whole again within a refresh period.
// Requesters bound every request with a timeout.

#include "protocols/charging.hpp"
#include "protocols/intake.hpp"
#include "protocols/robot.hpp"

namespace hemuro::proto {

struct RobotEntry {
  std::string name;
  Category category = Category::ugv;
  std::string model;
  RobotPublic robot;
};

struct StationEntry {
  std::string name;
  Position position;
  ChargingStation station;
};

struct OwnerEntry {
  std::string name;
  MissionOwner owner;
};

struct RegisterRobot {
  RobotEntry entry;
};

struct RegisterStation {
  StationEntry entry;
};

struct RegisterOwner {
  OwnerEntry entry;
};

struct AgentStatus {
  std::string name;
  RobotStatus status = RobotStatus::available;
  Position position;
  double yaw = 0.0;
  double battery = 0.0;     // [%]
  std::string mission;      // "" when none
  double time = 0.0;        // [s] simulated, when the robot reported it
  RobotEntry entry;         // who reports: registers it again after a restart of the directory
  bool accepting = true;    // it takes new work now, or into its queue
  double free_at = 0.0;     // [s] when it expects to have done the missions it holds
};

struct FindRobots {
  std::vector<Category> categories;  // empty: every category
};

struct FindStations {};

// One mission's call: whom to offer it to.
struct CandidateQuery {
  std::string mission;
  Position near;                       // its first goal [m]
  std::vector<Category> categories;    // its filters; empty: any
  std::vector<std::string> models;
  std::uint32_t k = 0;                 // 0: every live robot that passes the filters
};

struct FindCandidates {
  std::vector<CandidateQuery> queries;
};

struct CandidateList {
  std::string mission;
  std::vector<RobotEntry> robots;      // best first (k > 0), by name (k = 0)
  std::uint32_t capable = 0;           // live robots that pass the filters, accepting or not
};

struct DirectorySnapshot {};

struct LastStatus {
  std::string name;
};

struct FindOwner {
  std::string name;
};

using Directory = caf::typed_actor<
  caf::replies_to<RegisterRobot>::with<bool>, caf::replies_to<RegisterStation>::with<bool>,
  caf::replies_to<RegisterOwner>::with<bool>, caf::replies_to<FindOwner>::with<std::vector<OwnerEntry>>,
  caf::reacts_to<AgentStatus>, caf::replies_to<FindRobots>::with<std::vector<RobotEntry>>,
  caf::replies_to<FindStations>::with<std::vector<StationEntry>>,
  caf::replies_to<FindCandidates>::with<std::vector<CandidateList>>,
  caf::replies_to<DirectorySnapshot>::with<std::vector<AgentStatus>>,
  caf::replies_to<LastStatus>::with<std::vector<AgentStatus>>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, RobotEntry& x) {
  return f(caf::meta::type_name("RobotEntry"), x.name, x.category, x.model, x.robot);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, StationEntry& x) {
  return f(caf::meta::type_name("StationEntry"), x.name, x.position, x.station);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, OwnerEntry& x) {
  return f(caf::meta::type_name("OwnerEntry"), x.name, x.owner);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, RegisterOwner& x) {
  return f(caf::meta::type_name("RegisterOwner"), x.entry);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, FindOwner& x) {
  return f(caf::meta::type_name("FindOwner"), x.name);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, RegisterRobot& x) {
  return f(caf::meta::type_name("RegisterRobot"), x.entry);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, RegisterStation& x) {
  return f(caf::meta::type_name("RegisterStation"), x.entry);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, AgentStatus& x) {
  return f(caf::meta::type_name("AgentStatus"), x.name, x.status, x.position, x.yaw, x.battery, x.mission, x.time,
           x.entry, x.accepting, x.free_at);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, CandidateQuery& x) {
  return f(caf::meta::type_name("CandidateQuery"), x.mission, x.near, x.categories, x.models, x.k);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, FindCandidates& x) {
  return f(caf::meta::type_name("FindCandidates"), x.queries);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, CandidateList& x) {
  return f(caf::meta::type_name("CandidateList"), x.mission, x.robots, x.capable);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, FindRobots& x) {
  return f(caf::meta::type_name("FindRobots"), x.categories);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, FindStations&) {
  return f(caf::meta::type_name("FindStations"));
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, DirectorySnapshot&) {
  return f(caf::meta::type_name("DirectorySnapshot"));
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, LastStatus& x) {
  return f(caf::meta::type_name("LastStatus"), x.name);
}

} // namespace hemuro::proto
