#pragma once
// The `faults:` and `supervision:` sections of a scenario file
// (docs/scenario-format.md), read into Scenario::faults and ::supervision.

#include "config/scenario.hpp"
#include "config/yaml_entry.hpp"

namespace hemuro::config {

void read_faults(const Entry& section, Scenario& scenario);
void read_supervision(const Entry& section, Scenario& scenario);

// What the scenario offers to break.
FaultTargets fault_targets(const Scenario& scenario);

// Fails naming the fault when one of the schedule's faults names nothing of the scenario.
void check_fault_targets(const Scenario& scenario);

} // namespace hemuro::config
