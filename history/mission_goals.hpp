#pragma once
// A mission's goals as its mission_submitted event carries them (in `detail`),
// so that whoever reads the history (the dashboard, a replay) can draw where a
// mission leads: a JSON array, `[{"name":"Room01","at":[10.5,5.5,0]}, ...]`.

#include "planning/decomposition.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::history {

std::string goals_detail(const std::vector<planning::Goal>& goals);

// nullopt when `detail` is not such an array (a history written before goals were recorded).
std::optional<std::vector<planning::Goal>> goals_of_detail(std::string_view detail);

} // namespace hemuro::history
