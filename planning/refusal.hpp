#pragma once
// Why a robot declined a call for proposals or an award, as a closed set: the
// robot names the kind with its words (proto::Refusal), the owner's book keeps
// the latest of each robot per mission, and a mission that nobody bids for is
// explained by them (history's mission_unallocated) and ended when every robot
// is incapable or cannot reach it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hemuro::planning {

enum class RefusalKind : std::uint8_t {
  incapable,    // never: its model lacks the task, or the mission's filters exclude it
  unreachable,  // a goal cannot be reached on the world's grid from where it is (nor from anywhere it can go)
  battery,      // not enough battery for it now (it may charge)
  deadline,     // it cannot finish within the relative deadline
  busy,         // it holds other work, is charging or out of service now
  other,        // anything else (a module unavailable, a decomposition error)
};

std::string_view to_string(RefusalKind kind);
std::optional<RefusalKind> parse_refusal_kind(std::string_view text);

// Kinds that hold for good: waiting does not change them.
inline bool permanent(RefusalKind kind) { return kind == RefusalKind::incapable || kind == RefusalKind::unreachable; }

// One robot's latest answer for a mission.
struct RobotRefusal {
  std::string robot;
  RefusalKind kind = RefusalKind::other;
  std::string reason;   // the robot's words
  friend bool operator==(const RobotRefusal&, const RobotRefusal&) = default;
};

} // namespace hemuro::planning
