#include "history/event.hpp"

#include <array>

namespace hemuro::history {

namespace {

constexpr std::array<std::string_view, 35> kind_names{
  "run_started",     "run_ended",        "mission_submitted", "mission_offered",  "mission_awarded",
  "mission_started", "mission_reallocated", "mission_completed", "mission_failed", "mission_cancelled",
  "mission_open",    "mission_unallocated", "execution_began",  "execution_step",    "execution_ended",  "robot_status",
  "robot_sample",    "charge_requested", "spot_reserved",     "spot_occupied",    "spot_released",
  "charge_ended",    "actor_down",       "actor_restarted",   "fault_injected",   "step_opened",
  "step_closed",     "robot_path",       "near_miss",         "place_waited",     "run_resumed",
  "out_of_reach",    "robot_final",      "reservation_lapsed", "?"};

static_assert(static_cast<std::size_t>(Kind::reservation_lapsed) + 2 == kind_names.size());

} // namespace

std::string_view to_string(Kind kind) {
  const auto i = static_cast<std::size_t>(kind);
  return i + 1 < kind_names.size() ? kind_names[i] : kind_names.back();
}

std::optional<Kind> parse_kind(std::string_view text) {
  for (std::size_t i = 0; i + 1 < kind_names.size(); ++i)
    if (kind_names[i] == text) return static_cast<Kind>(i);
  return std::nullopt;
}

} // namespace hemuro::history
