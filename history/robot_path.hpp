#pragma once
// The path a robot follows, as its robot_path event carries it (in `detail`), so
// that whoever reads the history (the dashboard, a replay) can draw the way the
// run planned, around walls: a JSON array of [x, y, z] waypoints [m], to the
// centimetre, without the points that lie within `path_tolerance` of the line
// through their neighbours. `[]`: the robot follows no path any more.

#include "planning/position.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::history {

inline constexpr double path_tolerance = 0.05; // [m]

std::string path_detail(const std::vector<planning::Position>& points);

// nullopt when `detail` is not such an array.
std::optional<std::vector<planning::Position>> path_of_detail(std::string_view detail);

} // namespace hemuro::history
