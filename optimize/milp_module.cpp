// The milp module's entry (optimize/milp_module.hpp).
#include "optimize/milp_module.hpp"

#include "modules/module_entry.hpp"
#include "optimize/milp_schedule.hpp"

namespace {
const hemuro::optimize::MilpModule table{&hemuro::optimize::make_milp_solver};
}

HEMURO_MODULE_ENTRY(table)
