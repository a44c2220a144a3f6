#pragma once
// hemuro's own face on a middleware: missions added and cancelled from outside, mission and agent
// status published, all through the run's RunControl (runtime/run_control.hpp), and so through the
// owners' intake (protocols/intake.hpp, FindOwner then SubmitMission / WithdrawMission / ListMissions),
// exactly as the dashboard's requests. On ROS 1 (ros/ros1), topics of std_msgs/String holding JSON:
//
//   /hemuro/add_mission    in   {"task": "inspectPlace", "goals": ["Room01"], "deadline": 160,
//                                "owner": "CStation1", "id": "door_check"}       (id optional: R1, R2, ...)
//   /hemuro/cancel_mission in   {"owner": "CStation1", "mission": "door_check"}
//   /hemuro/answers        out  {"request": "add" | "cancel", "mission", "accepted", "reason"}, one per request
//   /hemuro/missions       out  latched, every status period: [{"owner", "mission", "task", "phase", "executor",
//                               "auction", "reallocations", "end_reason"}]
//   /hemuro/agents         out  latched, every status period: [{"robot", "model", "x", "y", "yaw", "battery",
//                               "mission", "time"}]: each robot's latest sample and what it executes (the history)
//
// Requests are checked as the dashboard's are (web/page_requests.hpp); a bad one is answered with
// accepted false and the reason, and changes nothing; one whose owner is not up (the run's first
// moments, a restarting owner) is asked again for up to 5 s. The interface runs on a thread of its own.

#include "history/event.hpp"
#include "ros/middleware.hpp"
#include "runtime/run_control.hpp"
#include "web/scene.hpp"

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace hemuro::ros_bridge {

struct MissionInterfaceOptions {
  double poll_period = 0.05;   // [s] wall, between looks at the channel
  double status_period = 1.0;  // [s] wall, between status publications
};

class MissionInterface {
public:
  MissionInterface(std::unique_ptr<MissionChannel> channel, web::Scene scene,
                   std::shared_ptr<runtime::RunControl> control, MissionInterfaceOptions options = {});
  ~MissionInterface();  // stops the thread
  MissionInterface(const MissionInterface&) = delete;
  MissionInterface& operator=(const MissionInterface&) = delete;

private:
  void loop();

  std::unique_ptr<MissionChannel> channel_;
  web::Scene scene_;
  std::shared_ptr<runtime::RunControl> control_;
  MissionInterfaceOptions options_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The status documents the interface publishes.
std::string missions_json(const std::vector<runtime::OwnedMission>& missions);
std::string agents_json(const history::History& history, const web::Scene& scene);

} // namespace hemuro::ros_bridge
