#pragma once
// Atomic tasks (thesis Definition 3.4.7). Their names and parameters are data,
// declared per robot model in its model file; what each does is one of a
// closed set of actions that the executor implements.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hemuro::planning {

enum class ActionKind : std::uint8_t {
  drive,     // ground motion to the next goal (goTo, moveBaseGoal); consumes a goal
  fly,       // airborne straight-line flight to the next goal (goTo, navigate); consumes a goal
  fly_home,  // airborne flight to the robot's base (goToBasis)
  drive_home,// ground motion to the robot's base (a UGV's goToBasis)
  take_off,  // climb to the step's altitude; needs armed and landed
  land,      // descend to the surface below; needs airborne
  arm,       // start motors; needs disarmed
  disarm,    // stop motors; needs landed
  timed,     // a fixed-cost, fixed-duration action in place (pickUp, takePicture, ...)
  charge     // wait at a charging spot until full (chargeBattery); needs landed
};

std::string_view to_string(ActionKind a);
std::optional<ActionKind> parse_action(std::string_view text);

inline bool consumes_goal(ActionKind a) { return a == ActionKind::drive || a == ActionKind::fly; }
inline bool is_travel(ActionKind a) {
  return a == ActionKind::drive || a == ActionKind::fly || a == ActionKind::fly_home || a == ActionKind::drive_home;
}
inline bool goes_home(ActionKind a) { return a == ActionKind::fly_home || a == ActionKind::drive_home; }

struct AtomicTaskSpec {
  std::string name;               // as the model file names it, e.g. "moveBaseGoal"
  ActionKind action = ActionKind::timed;
  double cost = 0.0;              // [battery %] fixed part of the energy cost
  double duration = 0.0;          // [s] fixed part of the duration
  double cost_per_m = 0.0;        // [battery %/m] drive: per metre of path; take_off: per metre climbed
  double estimate_speed = 0.0;    // [m/s] travel actions: speed assumed by estimates
  double altitude = 0.0;          // [m] take_off: height above the floor to climb to
  std::string message;            // logged when the step starts, e.g. "Picking up Sample."
};

} // namespace hemuro::planning
