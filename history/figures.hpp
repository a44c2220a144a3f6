#pragma once
// Figures read off a run's history.

#include "history/event.hpp"

#include <map>
#include <string>

namespace hemuro::history {

// Per robot: the battery it spent [%], the sum of every drop of its level
// between consecutive events that carry one (charging is not subtracted).
std::map<std::string, double> energy_used(const History& history);

} // namespace hemuro::history
