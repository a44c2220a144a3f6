#pragma once
// What the page may ask of a run, read from a request body (JSON) and checked
// against the scene before anything reaches the run: bad input gets a message
// naming the field and what is wrong, and changes nothing. A task the robots
// run of their own accord (scene.internal_tasks: charging, emergency landing) is
// no mission; a deadline is from min_deadline to max_deadline.
//
//   add a mission:    {"task": "inspectPlace", "goals": ["Room01"], "deadline": 160, "owner": "CStation1"}
//   cancel a mission: {"owner": "CStation1", "mission": "W1"}
//   pause or resume:  {"paused": true}

#include "planning/mission.hpp"
#include "web/scene.hpp"

#include <string>
#include <string_view>
#include <variant>

namespace hemuro::web {

struct AddMission {
  std::string owner;
  planning::MissionSpec spec;    // its id still to be given (offer.mission is empty)
};

struct CancelMission {
  std::string owner;
  std::string mission;
};

struct SetPaused {
  bool paused = false;
};

struct BadRequest {
  std::string message;
};

inline constexpr std::size_t max_request_body = 16 * 1024;  // [bytes]
inline constexpr double min_deadline = 1.0;                  // [s] less leaves no time for any step
inline constexpr double max_deadline = 1e6;                  // [s]

std::variant<AddMission, BadRequest> parse_add_mission(std::string_view body, const Scene& scene);
std::variant<CancelMission, BadRequest> parse_cancel_mission(std::string_view body, const Scene& scene);
std::variant<SetPaused, BadRequest> parse_set_paused(std::string_view body);

} // namespace hemuro::web
