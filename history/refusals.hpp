#pragma once
// The robots' reasons for not taking a mission, as a mission_unallocated event
// carries them (in `detail`): a JSON array,
// `[{"robot":"Thor","kind":"unreachable","reason":"step 1 'moveBaseGoal' cannot reach Room01: ..."}, ...]`.

#include "planning/refusal.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::history {

std::string refusals_detail(const std::vector<planning::RobotRefusal>& refusals);

// nullopt when `detail` is not such an array.
std::optional<std::vector<planning::RobotRefusal>> refusals_of_detail(std::string_view detail);

} // namespace hemuro::history
