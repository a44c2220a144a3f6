#include "planning/atomic_task.hpp"

#include <array>
#include <utility>

namespace hemuro::planning {

namespace {
constexpr std::array<std::pair<ActionKind, std::string_view>, 10> action_names{{
  {ActionKind::drive, "drive"},       {ActionKind::fly, "fly"},   {ActionKind::fly_home, "fly_home"},
  {ActionKind::drive_home, "drive_home"},
  {ActionKind::take_off, "take_off"}, {ActionKind::land, "land"}, {ActionKind::arm, "arm"},
  {ActionKind::disarm, "disarm"},     {ActionKind::timed, "timed"}, {ActionKind::charge, "charge"},
}};
} // namespace

std::string_view to_string(ActionKind a) {
  for (const auto& [kind, name] : action_names)
    if (kind == a) return name;
  return "?";
}

std::optional<ActionKind> parse_action(std::string_view text) {
  for (const auto& [kind, name] : action_names)
    if (name == text) return kind;
  return std::nullopt;
}

} // namespace hemuro::planning
