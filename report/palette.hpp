#pragma once
// One meaning per colour, in the reports and on the dashboard (the scene carries these to the page,
// web/scene.hpp): what a robot does, how a mission ended, and each robot's own colour. Robot colours
// avoid the state colours (no red, no green), so a robot's line is never read as a state.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace hemuro::report::colours {

inline constexpr const char* travel = "#6baed6";       // a step on the way
inline constexpr const char* task = "#fd8d3c";         // a task step (a pick-up, a picture)
inline constexpr const char* charging = "#74c476";     // charging at a spot, a trip to charge
inline constexpr const char* charging_frame = "#238b45";  // stations on the map, a trip to charge's frame
inline constexpr const char* idle = "#f3f3f3";
inline constexpr const char* running = "#9ecae1";      // a mission under way (its steps not recorded)
inline constexpr const char* completed = "#08519c";    // a mission completed
inline constexpr const char* given_back = "#d62728";   // a mission given back or failed; the low-battery line
inline constexpr const char* emergency = "#6a3d9a";    // an emergency landing
inline constexpr const char* waited = "#fdd0a2";       // waiting for a place another robot held
inline constexpr const char* near_miss = "#e7298a";    // two robots too close

// Every state colour by name, as the page reads them.
std::vector<std::pair<std::string, std::string>> states();

// The i-th robot's colour (in scenario order), distinct from the others' for the first dozen and
// spread over the hues beyond; never a state colour.
std::string robot(std::size_t i);

// The stroke pattern of the k-th robot of the same model (0: solid), so that robots whose battery
// lines lie on top of each other can still be told apart.
std::string dashes(std::size_t k);

} // namespace hemuro::report::colours
