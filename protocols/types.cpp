#include "protocols/types.hpp"

namespace hemuro::proto {

std::string_view to_string(FailureReason r) {
  switch (r) {
    case FailureReason::low_battery: return "low_battery";
    case FailureReason::timeout: return "timeout";
    case FailureReason::failure: return "failure";
    case FailureReason::unreachable: return "unreachable";
    case FailureReason::stuck: return "stuck";
    case FailureReason::preempted: return "preempted";
    case FailureReason::cancelled: return "cancelled";
    case FailureReason::executor_lost: return "executor_lost";
    case FailureReason::battery_depleted: return "battery_depleted";
    case FailureReason::owner_timeout: return "owner_timeout";
  }
  return "?";
}

std::string_view to_string(RobotStatus s) {
  switch (s) {
    case RobotStatus::available: return "available";
    case RobotStatus::reserved: return "reserved";
    case RobotStatus::executing: return "executing";
    case RobotStatus::charging: return "charging";
    case RobotStatus::failure: return "failure";
  }
  return "?";
}

} // namespace hemuro::proto
