#pragma once
// A robot's own view of itself, as it reports it to the directory.

#include <cstdint>
#include <string_view>

namespace hemuro::planning {

enum class RobotStatus : std::uint8_t {
  available,   // may bid
  reserved,    // confirmed an award, waiting for start
  executing,   // running a mission
  charging,    // running its charging sequence
  failure      // out of service (battery depleted, repeated crashes)
};

constexpr std::string_view to_string(RobotStatus s) {
  switch (s) {
    case RobotStatus::available: return "available";
    case RobotStatus::reserved: return "reserved";
    case RobotStatus::executing: return "executing";
    case RobotStatus::charging: return "charging";
    case RobotStatus::failure: return "failure";
  }
  return "?";
}

} // namespace hemuro::planning
