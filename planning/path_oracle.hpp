#pragma once
// The planned length of a robot's legs, as a read-only oracle that the robot
// holds (over the run's compiled world, shared by every run and thread of the
// process), so that a bid is priced inside the robot without asking the world.
// Where the oracle cannot tell (a flight through meshed geometry), the robot
// asks the world as before. Pure interface.

#include "planning/estimate.hpp"

#include <optional>

namespace hemuro::planning {

class PathOracle {
public:
  virtual ~PathOracle() = default;
  // The length of `leg` for the robot that holds the oracle; nothing: ask the world.
  virtual std::optional<LegLength> length(const Leg& leg) const = 0;
};

// Every leg's length, or nothing when one of them needs the world.
std::optional<std::vector<LegLength>> oracle_lengths(const PathOracle& oracle, const std::vector<Leg>& legs);

} // namespace hemuro::planning
